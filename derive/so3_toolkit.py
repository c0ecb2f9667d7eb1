"""The identities behind the everyday attitude tools (issue 12 item 4): the
relative rotation of two quaternions, the geodesic angle of a DCM from its
skew part and trace, and the minimal rotation between two directions.  Each is
proven here (ledger section of its own); derive/kernels/so3_tools.py builds the
kernels on them.  The nearest rotation (dcm_orthonormalize) is derived in
derive/polar.py."""
from types import SimpleNamespace

import sympy as sp

from .proof import LEDGER as L, prove
from .rodrigues import exp_series, theta
from .so3 import quat_conj, quat_mul, vec


def _quat_dcm(R_hom):
    qs = sp.symbols("q0:4", real=True)
    return lambda x: R_hom.subs(dict(zip(qs, x)), simultaneous=True)


def prove_relative(R_hom):
    """R(q0* (x) q1) = R(q0)^T R(q1) for the homogeneous R(q) (no unit condition needed)."""
    a, b = vec("a", 4), vec("b", 4)
    Rq = _quat_dcm(R_hom)
    prove("R(q0* (x) q1) = R(q0)^T R(q1)", Rq(quat_mul(quat_conj(a), b)).applyfunc(sp.expand),
          (Rq(a).T * Rq(b)).applyfunc(sp.expand), eq=32)


def vee_of_skew_part(A):
    return sp.Matrix([A[2, 1] - A[1, 2], A[0, 2] - A[2, 0], A[1, 0] - A[0, 1]])


def prove_dcm_angle():
    """vee(M - M^T) = 2 sin(t) w and tr M - 1 = 2 cos(t) for M = exp(t [w]x), |w| = 1."""
    ex = exp_series()
    th, w = theta, ex.w
    R_exp = sp.eye(3) + ex.c_odd * ex.W + ex.c_even * ex.W2
    prove("vee(R - R^T) of exp(theta [w]x) is 2 sin(theta) w", vee_of_skew_part(R_exp), 2 * sp.sin(th) * w, eq=21,
          constraints=[w.dot(w) - 1], gens=list(w))
    prove("trace(exp(theta [w]x)) - 1 is 2 cos(theta)", R_exp.trace() - 1, 2 * sp.cos(th), eq=21,
          constraints=[w.dot(w) - 1], gens=list(w))


def prove_two_vectors(R_hom):
    """q = [qw, u x w / (2 qw)] with qw^2 = (1 + u.w)/2 rotates the unit u onto the
    unit w and has |q| = 1; the far branch's qw; the half-turns used when u = -w."""
    u, w, qw = vec("u"), vec("w"), sp.Symbol("qw", real=True)
    uc, c = u.cross(w), u.dot(w)
    Rq = _quat_dcm(R_hom)
    unit = [u.dot(u) - 1, w.dot(w) - 1, qw**2 - (1 + c) / 2]
    Q = sp.Matrix([2 * qw**2, *uc])                  # 2 qw q
    prove("R(q) u = w for q = [qw, u x w/(2 qw)], qw^2 = (1 + u.w)/2", Rq(Q) * u - Q.dot(Q) * w,
          sp.zeros(3, 1), constraints=unit, gens=[*u, *w, qw])
    prove("|q| = 1 for q = [qw, u x w/(2 qw)]", Q.dot(Q), 4 * qw**2, constraints=unit, gens=[*u, *w, qw])
    prove("(|u x w| / sqrt(2 (1 - u.w)))^2 = (1 + u.w)/2", uc.dot(uc) / (2 * (1 - c)), (1 + c) / 2,
          constraints=unit[:2], gens=[*u, *w])
    for i in range(3):
        p = u.cross(sp.eye(3)[:, i])
        prove(f"R([0, u x e{i}]) u = -|u x e{i}|^2 u", Rq([0, *p]) * u, -p.dot(p) * u)


def derive(R_hom):
    L.section("SO(3) toolkit: relative rotation, geodesic angle, two-vector alignment (issue 12)")
    prove_relative(R_hom)
    prove_dcm_angle()
    prove_two_vectors(R_hom)
    L.step("-", "Proven: $R(q_0^*\\otimes q_1) = R(q_0)^T R(q_1)$; for $M = \\exp(\\theta[\\omega]_\\times)$, "
                "$\\operatorname{vee}(M - M^T) = 2\\sin\\theta\\,\\omega$ and $\\operatorname{tr} M - 1 = 2\\cos\\theta$ "
                "(so $\\theta = \\operatorname{atan2}$ of their norms, accurate near 0 and $\\pi$); "
                "$q = [q_w, u\\times w/(2q_w)]$, $q_w^2 = (1 + u\\cdot w)/2$, is a unit quaternion with $R(q)u = w$")
    return SimpleNamespace(R_hom=R_hom)
