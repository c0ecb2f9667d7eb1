"""Kernels of the everyday attitude tools (issue 12 item 4): rotation by the
inverse, geodesic angles, slerp, the minimal rotation between two vectors
(identities proven in derive/so3_toolkit.py).  Compositions of registered
kernels where that is the best form."""
import sympy as sp

from ..polar import cofactor
from ..proof import prove
from ..registry import Arg, Branch, Call, Cases, Domain, Kernel, Kind, let, threshold
from ..scaling import FINITE, FORMAT, abs_scale, finite_guard, one_ulp
from .args import HAMILTON, QUAT_DOC, R_in, flat

EQ = "-"
ANTIPARALLEL = threshold("antiparallel", {p: one_ulp(p) ** 2 for p in FORMAT},
                         "two vectors: |u x w|^2 at most one ulp of 1 squared, 2^(2-2p): no axis in the data")
UNIT01 = Domain.of("unit", "q0") & Domain.of("unit", "q1")


def _unit(name):
    return Arg(name, (4,), Kind.UNIT_QUAT, QUAT_DOC)


def _conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def _nan_unless_finite(xs, value, flipped=None, singular=(), safe=()):
    """(sum step, Cases): `value`, or NaN when an input is NaN or infinite
    (atan2(inf, inf) would be a finite angle).  flipped: (condition, value) of
    an arm before it (|w| as w or -w: differentiable branches, no |x|);
    singular: (condition, value, point) arms first, where the angle has no
    derivative (its Jacobian is NaN there, Branch.singular); safe: the CasADi
    safe values of the other arms (CasADi evaluates every arm)."""
    st, finite = finite_guard(xs, FINITE.symbol, f"sum{len(xs)}")
    out = sp.Symbol("ang", real=True)
    arms = [Branch(sp.And(finite, c), (v,), f"{point}: no derivative", safe if v.free_symbols else (), point)
            for c, v, point in singular]
    arms += [Branch(sp.And(finite, flipped[0]), (flipped[1],), "finite input, w < 0", safe)] if flipped else []
    return st, Cases((out,), (*arms, Branch(finite, (value,), "finite input", safe),
                              Branch(sp.true, (sp.nan,), "non-finite input: NaN")))


NO_DERIVATIVE = ("The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a kink "
                 "of |w|, q and -q being one attitude); its Jacobians are NaN exactly there and finite, the "
                 "derivative of the computed relative rotation, everywhere else.")


def k_quat_inverse_rotate():
    q, v = _unit("q"), Arg("v", (3,), Kind.VECTOR, "vector")
    qc, out = sp.symbols("c0:4", real=True), sp.symbols("o0:3", real=True)
    return Kernel(name="quat_inverse_rotate", inputs=[q, v],
                  outputs=[Arg("v_rot", (3,), Kind.VECTOR, "R(q)^T v = q* (x) v (x) q")],
                  steps=[Call("quat_conjugate", tuple(q.symbols()), qc), Call("quat_rotate", (*qc, *v.symbols()), out)],
                  results={"v_rot": list(out)},
                  doc="Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform "
                      "v_b = C_n^b v_n).", seed_eq="33 (inverse)", domain=Domain.of("unit", "q"), conventions=HAMILTON)


def _geodesic(xs, d):
    """(steps, Cases) of the angle 2 atan2(|v|, |w|) of the relative rotation d:
    |v| = sqrt(vv) inside the arms (its derivative vv' / (2 |v|) is formed only
    where it exists), NaN Jacobian exactly at angle 0 (vv = 0) and pi (w = 0)."""
    st, (vv,) = let(["vv"], [d[1]**2 + d[2]**2 + d[3]**2])
    s = sp.sqrt(vv)
    st_fin, guard = _nan_unless_finite(xs, 2 * sp.atan2(s, d[0]), flipped=(d[0] < 0, 2 * sp.atan2(s, -d[0])),
                                       singular=((vv <= 0, sp.Integer(0), "angle 0"),
                                                 (sp.Abs(d[0]) <= 0, 2 * sp.atan2(s, d[0]), "angle pi")),
                                       safe=((vv, sp.Integer(1)),))
    return st_fin, st, guard


def k_quat_angle():
    q0, q1 = _unit("q0"), _unit("q1")
    d = sp.symbols("d0:4", real=True)
    st_fin, st, guard = _geodesic([*q0.symbols(), *q1.symbols()], d)
    return Kernel(name="quat_angle", inputs=[q0, q1],
                  outputs=[Arg("angle", (), Kind.ANGLE, "geodesic distance [rad], in [0, pi]")],
                  steps=[st_fin, Call("quat_multiply", (*_conj(q0.symbols()), *q1.symbols()), d), st, guard],
                  results={"angle": list(guard.targets)},
                  doc="Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a "
                      "dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input. "
                      + NO_DERIVATIVE,
                  seed_eq=EQ, domain=UNIT01, conventions=HAMILTON, thresholds=(FINITE,))


def k_dcm_angle():
    R0, R1 = (Arg(n, (3, 3), Kind.ROTATION, R_in.doc) for n in ("R0", "R1"))
    M = sp.Matrix(3, 3, R0.symbols()).T * sp.Matrix(3, 3, R1.symbols())
    st_m, m = let([f"m{i}" for i in range(9)], flat(M))
    d = sp.symbols("d0:4", real=True)
    st_fin, st, guard = _geodesic([*R0.symbols(), *R1.symbols()], d)
    return Kernel(name="dcm_angle", inputs=[R0, R1],
                  outputs=[Arg("angle", (), Kind.ANGLE, "geodesic distance [rad], in [0, pi]")],
                  steps=[st_fin, st_m, Call("dcm_to_quat", m, d), st, guard], results={"angle": list(guard.targets)},
                  doc="Angle of the rotation M = R0^T R1: 2 atan2(|v|, w) of its quaternion (dcm_to_quat, Shepperd's "
                      "branches: not acos of the trace, and near pi the axis comes from the largest diagonal entry, "
                      "not from the vanishing skew part, so the Jacobian stays accurate there). NaN for non-finite input. "
                      + NO_DERIVATIVE.replace("|w|, q and -q being one attitude", "the angle as a function of R"),
                  seed_eq=EQ, domain=Domain.of("rotation", "R0") & Domain.of("rotation", "R1"),
                  conventions=("dcm",), thresholds=(FINITE,))


def k_quat_slerp():
    q0, q1 = _unit("q0"), _unit("q1")
    tt = Arg("t", (), Kind.SCALAR, "interpolation parameter (0: q0, 1: q1; outside extrapolates)")
    d, ph, e, r = (sp.symbols(f"{n}0:{k}", real=True) for n, k in (("d", 4), ("p", 3), ("e", 4), ("r", 4)))
    t = tt.symbols()[0]
    return Kernel(name="quat_slerp", inputs=[q0, q1, tt], outputs=[Arg("q", (4,), Kind.UNIT_QUAT, QUAT_DOC)],
                  steps=[Call("quat_multiply", (*_conj(q0.symbols()), *q1.symbols()), d),
                         Call("quat_to_rotvec", d, ph), Call("rotvec_to_quat", tuple(t * x for x in ph), e),
                         Call("quat_multiply", (*q0.symbols(), *e), r)],
                  results={"q": list(r)},
                  doc="Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the "
                      "log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and "
                      "near-180 degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] "
                      "extrapolates (the error grows with |t|).", seed_eq=EQ, domain=UNIT01 & Domain.of("finite", "t"),
                  conventions=HAMILTON)


def _perpendicular(u):
    """u x e_i for the axis e_i of the smallest |u_i| (|u x e_i|^2 >= 2/3 for unit u)."""
    p = sp.symbols("n0:3", real=True)
    au = [sp.Abs(x) for x in u]
    cand = [sp.Matrix(u).cross(sp.eye(3)[:, i]) for i in range(3)]
    return p, Cases(p, (Branch(sp.And(au[0] <= au[1], au[0] <= au[2]), tuple(cand[0]), "x smallest"),
                        Branch(au[1] <= au[2], tuple(cand[1]), "y smallest"),
                        Branch(sp.true, tuple(cand[2]), "z smallest")))


def _unit_directions(a, b):
    """a / |a|, b / |b| after dividing by m = sum |x_i| / 4 (derive/scaling.py: no
    overflow or underflow in |.|^2)."""
    A, B = sp.Matrix(a.symbols()), sp.Matrix(b.symbols())
    st_m, (ma, mb) = let(["ma", "mb"], [abs_scale(list(A)), abs_scale(list(B))])
    M = sp.Symbol("M", positive=True)
    prove("two-vector directions: (a / m) / |a / m| = a / |a| for every m > 0 (the scale factor is a constant "
          "of the Jacobian)", A / M / sp.sqrt((A / M).dot(A / M)), A / sp.sqrt(A.dot(A)))
    st_s, sc = let(["sa0", "sa1", "sa2", "sb0", "sb1", "sb2"], [*(A / ma), *(B / mb)])
    As, Bs = sp.Matrix(sc[:3]), sp.Matrix(sc[3:])
    st_n, (ia, ib) = let(["ia", "ib"], [1 / sp.sqrt(As.dot(As)), 1 / sp.sqrt(Bs.dot(Bs))])
    st_u, uw = let(["u0", "u1", "u2", "w0", "w1", "w2"], [*(As * ia), *(Bs * ib)])
    return [st_m, st_s, st_n, st_u], sp.Matrix(uw[:3]), sp.Matrix(uw[3:]), (ma, mb)


def k_quat_from_two_vectors():
    a, b = (Arg(n, (3,), Kind.VECTOR, "non-zero vector") for n in "ab")
    steps, u, w, scale = _unit_directions(a, b)
    st_c, cc = let(["x0", "x1", "x2", "c"], [*u.cross(w), u.dot(w)])
    uc, c = sp.Matrix(cc[:3]), cc[3]
    st_s, (s2,) = let(["s2"], [uc.dot(uc)])
    p, perp = _perpendicular(list(u))
    st_p, (pn,) = let(["pn"], [1 / sp.sqrt(sum(x**2 for x in p))])
    qw = sp.Symbol("qw", real=True)
    half = Cases((qw,), (Branch(c >= 0, (sp.sqrt((1 + c) / 2),), "angle <= 90 degrees", ((c, sp.Integer(1)),)),
                         Branch(sp.true, (sp.sqrt(s2) / sp.sqrt(2 * (1 - c)),), "angle > 90 degrees",
                                ((c, -sp.Integer(1)), (s2, sp.Integer(1))))))
    q = sp.symbols("qa0:4", real=True)
    out = Cases(q, (Branch(sp.And(s2 < ANTIPARALLEL.symbol, c < 0), (sp.Integer(0), *[x * pn for x in p]),
                           "antiparallel"),
                    Branch(sp.true, (qw, *[x / (2 * qw) for x in uc]), "general", ((qw, sp.Integer(1)),))))
    return Kernel(name="quat_from_two_vectors", inputs=[a, b],
                  outputs=[Arg("q", (4,), Kind.UNIT_QUAT, "unit quaternion [w, x, y, z], w >= 0, R(q) a/|a| = b/|b|")],
                  steps=[*steps, st_c, st_s, perp, st_p, half, out], results={"q": list(q)},
                  doc="Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|, "
                      "a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0 "
                      "and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, "
                      "c < 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by "
                      "sum |x_i| / 4 first (any finite scale down to the smallest normal numbers).",
                  seed_eq=EQ, domain=Domain.of("nonzero", "a") & Domain.of("nonzero", "b"), conventions=HAMILTON,
                  scale_factors=scale,
                  thresholds=(ANTIPARALLEL,))


def _newton_step(X, k):
    """X_(k+1) = (X + cof(X) / det X) / 2 as three Let steps; returns (steps, X_(k+1))."""
    st_c, cof = let([f"c{k}_{i}" for i in range(9)], flat(cofactor(X)))
    C = sp.Matrix(3, 3, cof)
    st_d, (d,) = let([f"d{k}"], [X.row(0).dot(C.row(0))])
    nxt = (X + C / d) / 2
    st_x, xs = let([f"x{k + 1}_{i}" for i in range(9)], flat(nxt))
    return [st_c, st_d, st_x], sp.Matrix(3, 3, xs)


def k_dcm_orthonormalize(pol):
    R = Arg("R", (3, 3), Kind.MATRIX, "matrix near a rotation, row-major, det R > 0")
    Rm = sp.Matrix(3, 3, R.symbols())
    st_n, (nf2,) = let(["nf2"], [sum(x**2 for x in Rm)])
    st_x, xr = let([f"xr{i}" for i in range(9)], flat(sp.sqrt(3 / nf2) * Rm))
    st_d, (d0,) = let(["det0"], [cofactor(sp.Matrix(3, 3, xr)).row(0).dot(sp.Matrix(3, 3, xr).row(0))])
    x0 = sp.symbols("x0_0:9", real=True)
    guard = Cases(x0, (Branch(d0 > 0, tuple(xr), "det R > 0"),
                       Branch(sp.true, (sp.nan,) * 9, "det R <= 0 (or non-finite): NaN")))
    X, steps = sp.Matrix(3, 3, x0), [st_n, st_x, st_d, guard]
    Y = sp.Matrix(3, 3, sp.symbols("y0:9", real=True))
    prove("Newton step: X^T (X + cof(X)/det X) det X = (X^T X + I) det X, i.e. cof(X)/det X = X^-T",
          (Y.T * (Y * Y.det() + cofactor(Y))).applyfunc(sp.expand), ((Y.T * Y + sp.eye(3)) * Y.det()).applyfunc(sp.expand))
    for k in range(pol.steps):
        more, X = _newton_step(X, k)
        steps += more
    return Kernel(name="dcm_orthonormalize", inputs=[R],
                  outputs=[Arg("Q", (3, 3), Kind.ROTATION, "nearest rotation matrix, row-major")],
                  steps=steps, results={"Q": flat(X)},
                  doc=f"Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q H (U V^T of "
                      f"the SVD). Method: X0 = sqrt(3) R / ||R||_F, then {pol.steps} Newton steps X <- (X + cof(X) / det X) "
                      f"/ 2 (= (X + X^-T) / 2), the count derived so that every R with sigma_max / sigma_min <= "
                      f"{pol.kappa} converges to 2^-60 (quadratic: an error e of a singular value becomes e^2 / (2 (1 + e))); "
                      "a drifted or rounded DCM converges in 4. Scale-invariant; the nearest rotation of R^T is Q^T. "
                      "det R <= 0 (a reflection or singular matrix has no nearby rotation) and non-finite R are rejected: "
                      "NaN in C and CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R in float64 "
                      "first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not overflow or "
                      "underflow.",
                  seed_eq=EQ, domain=Domain.of("positive_det", "R"), conventions=("dcm",))


def kernels(results):
    """Callees first: quat_conjugate, quat_rotate, quat_multiply, quat_to_rotvec,
    rotvec_to_quat are registered by the families before."""
    return [k_quat_inverse_rotate(), k_quat_angle(), k_dcm_angle(), k_quat_slerp(), k_quat_from_two_vectors(),
            k_dcm_orthonormalize(results["polar"])]
