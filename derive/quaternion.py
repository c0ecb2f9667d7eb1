"""Seed section III: quaternions from Rodrigues by the half-angle
substitution (eq. 26-31), the Hamilton product (32), the sandwich product
(33) and Euler angles from q (34)."""
import sympy as sp

from .matpoly import as_matrix, at, decompose
from .proof import LEDGER as L, prove
from .so3 import elementary_rotation, pure, quat_conj, quat_mul, skew, vec

q = vec("q", 4)
UNIT_Q = [q.dot(q) - 1]
I3 = sp.eye(3)
WS, QS = sp.symbols("W_s Q_s", commutative=True)   # stand-ins for omega^ and [q_v]x (polynomials of one matrix)


def half_angle(R_rodrigues, theta, axis):
    """(27)-(31): substitute theta = 2 alpha into (21), then
    q0 = cos(alpha), q_v = axis * sin(alpha)."""
    L.section("Quaternion from Rodrigues by the half-angle substitution (seed III, eq. 26-31)",
              "Start from (21) with unit axis $\\omega = [l, m, n]^T$; SymPy expands the "
              "double-angle functions of $\\theta = 2\\alpha$.")
    alpha = sp.Symbol("alpha", real=True)
    unit = [axis.dot(axis) - 1]
    R27 = R_rodrigues.subs(theta, 2 * alpha).applyfunc(sp.expand_trig)
    W = skew(axis)
    # coordinates of (21) over I, W, W^2, solved for, then written in alpha = theta/2
    coords = decompose(R_rodrigues, [I3, W, W * W], unit, axis)
    c0, c1, c2 = [sp.expand_trig(sp.trigsimp(c.subs(theta, 2 * alpha))) for c in coords]
    r27 = c0 + c1 * WS + c2 * WS**2
    R27_half = at(r27, WS, W)
    prove("(21) at theta = 2 alpha is (27)", R27, R27_half, eq=27, constraints=unit, gens=axis)
    Om = sp.MatrixSymbol("\\omega^\\wedge", 3, 3)
    L.step(27, "Double-angle form ($\\theta = 2\\alpha$) of the coordinates of (21) over $I$, "
               "$\\omega^\\wedge$, $(\\omega^\\wedge)^2$", as_matrix(r27, WS, Om), sp.MatrixSymbol("R", 3, 3))
    L.step(28, "The last matrix of (28), computed (its off-diagonal entries are products $lm$, $ln$, $mn$)",
           (c2 * W * W).applyfunc(sp.expand), as_matrix(c2 * WS**2, WS, Om))
    # q0 = cos(alpha), q_i = axis_i sin(alpha): every sin(alpha)*axis_i becomes q_i
    qv = sp.Matrix(q[1:])
    r29 = r27.subs(WS, QS / sp.sin(alpha)).subs(sp.cos(alpha), q[0])
    R_q = at(r29, QS, skew(qv))
    R29 = R27_half.subs({axis[i]: q[i + 1] / sp.sin(alpha) for i in range(3)}).subs(sp.cos(alpha), q[0])
    prove("(27) with q0 = cos a, q_v = w sin a", R29.applyfunc(sp.expand), R_q.applyfunc(sp.expand), eq=29)
    R_inhom = R29.applyfunc(sp.expand)
    L.step(29, "Substituting (29), $\\omega^\\wedge = [q_v]_\\times/\\sin\\alpha$ and $\\cos\\alpha = q_0$, gives",
           as_matrix(r29, QS, sp.MatrixSymbol("[q_{v}]_\\times", 3, 3)), sp.MatrixSymbol("R", 3, 3))
    # homogeneous form: replace the 1 on the diagonal by |q|^2 (unit quaternion)
    R_hom = (R_inhom + (q.dot(q) - 1) * I3).applyfunc(sp.expand)
    L.step(31, "Expanded, with $1 = q^Tq$ on the diagonal: the DCM of a unit quaternion "
               "(entry (2,3) has the opposite sign to the seed's)", R_hom, sp.MatrixSymbol("R(q)", 3, 3))
    return {"R_hom": R_hom, "R_inhom": R_inhom}


def product_and_sandwich(R_hom):
    L.section("Quaternion product and rotation of vectors (seed eq. 32-33)")
    p = vec("p", 4)
    pq = quat_mul(p, q)
    Lp = pq.jacobian(q)                           # p (x) q = L(p) q
    vec_form = sp.Matrix([p[0] * q[0] - sp.Matrix(p[1:]).dot(sp.Matrix(q[1:]))]).col_join(
        p[0] * sp.Matrix(q[1:]) + q[0] * sp.Matrix(p[1:]) + sp.Matrix(p[1:]).cross(sp.Matrix(q[1:])))
    prove("Hamilton product, scalar/vector form (32)", pq, vec_form, eq=32)
    prove("Hamilton product, matrix form (32)", Lp * q, pq, eq=32)
    L.step(32, "Product from $i^2=j^2=k^2=ijk=-1$ (SymPy Quaternion); left-multiplication matrix "
               "$L(p) = \\partial(p\\otimes q)/\\partial q$", Lp, sp.MatrixSymbol("L(p)", 4, 4))
    v = vec("v")
    sandwich = quat_mul(quat_mul(q, pure(v)), quat_conj(q)).applyfunc(sp.expand)
    prove("scalar part of q v q* is 0", sandwich[0], sp.Integer(0), eq=33)
    R_sand = sp.Matrix(sandwich[1:]).jacobian(v)
    prove("q v q* = R(q) v (homogeneous DCM)", R_sand, R_hom, eq=33)
    L.step(33, "$q\\otimes[0,v]\\otimes q^*$ has zero scalar part and vector part $R(q)v$, "
               "with exactly the matrix of (31) as derived above (no unit-norm condition needed "
               "for the homogeneous form, up to the factor $|q|^2$)")
    return {"product": pq, "L": Lp, "sandwich": sandwich}


def euler_from_quaternion(R_hom):
    """(34): invert the DCM of the z-y-x sequence, then substitute R(q)."""
    L.section("Euler angles from the quaternion (seed eq. 34)",
              "Eq. (34) is the inverse of the intrinsic z-y-x sequence "
              "$R = R_z(\\psi) R_y(\\theta) R_x(\\phi)$ (roll $\\phi$, pitch $\\theta$, yaw $\\psi$).")
    ph, th, ps = sp.symbols("phi theta psi", real=True)
    R = elementary_rotation("z", ps) * elementary_rotation("y", th) * elementary_rotation("x", ph)
    L.step(34, "DCM of the z-y-x sequence", R, sp.MatMul(*[sp.MatrixSymbol(f"R_{{{a}}}({sp.latex(x)})", 3, 3)
                                                         for a, x in (("z", ps), ("y", th), ("x", ph))]))
    prove("R20 = -sin(pitch)", R[2, 0], -sp.sin(th), eq=34)
    prove("(R21, R22) = cos(pitch) (sin roll, cos roll)", sp.Matrix([R[2, 1], R[2, 2]]),
          sp.cos(th) * sp.Matrix([sp.sin(ph), sp.cos(ph)]), eq=34)
    prove("(R10, R00) = cos(pitch) (sin yaw, cos yaw)", sp.Matrix([R[1, 0], R[0, 0]]),
          sp.cos(th) * sp.Matrix([sp.sin(ps), sp.cos(ps)]), eq=34)
    L.step(34, "Hence, for $\\cos\\theta > 0$, "
               "$\\phi = \\operatorname{atan2}(R_{21}, R_{22})$, $\\theta = -\\arcsin R_{20}$, "
               "$\\psi = \\operatorname{atan2}(R_{10}, R_{00})$; substituting $R(q)$:",
           sp.Matrix([sp.atan2(R_hom[2, 1], R_hom[2, 2]), -sp.asin(R_hom[2, 0]),
                      sp.atan2(R_hom[1, 0], R_hom[0, 0])]), sp.Matrix([ph, th, ps]))
    L.step(34, "$\\arctan(a/b)$ equals $\\operatorname{atan2}(a, b)$ only for $b > 0$, i.e. "
               "$|\\phi| < \\pi/2$ resp. $|\\psi| < \\pi/2$; elsewhere it is off by $\\pm\\pi$, "
               "so the seed's arctan form is wrong for half of all attitudes. The generated code "
               "uses a gimbal-lock-safe half-angle method instead (see Euler section).")
    return {"zyx": R}
