"""Rotation-vector kernels: phi <-> quaternion with the derived Taylor switch
points (derive/series.py) and the overflow-safe arms (derive/scaling.py); the
DCM ones are compositions (their domain is inherited, never restated)."""
import sympy as sp

from ..registry import Arg, Branch, Call, Cases, Domain, Kernel, Kind, let
from ..scaling import FINITE, prove_rescaled, rescale, rotvec_huge_arm, rotvec_scaled
from ..series import ATANC, HALF_COS, HALF_SINC, switch
from ..so3 import skew
from .args import ROTVEC, R_in, R_out, flat, phi_in, phi_out, qnz_in, syms

ROTVEC_SMALL = switch("rotvec_small", "|phi|^2", HALF_COS, HALF_SINC)
ATAN_SMALL = switch("atan_small", "|v|^2 / w^2", ATANC)


def k_rotvec_to_quat():
    phi = syms(phi_in)
    norm2, (t2,) = let(["t2"], [sum(x * x for x in phi)])
    q = sp.symbols("w x y z", real=True)
    quat = lambda c, s: (c, *[s * x for x in phi])
    closed = quat(HALF_COS.closed_in(t2), HALF_SINC.closed_in(t2))
    scaled, u, mh = rotvec_scaled(phi, t2)
    cases = Cases(q, (
        Branch(t2 < ROTVEC_SMALL.symbol, quat(HALF_COS.poly(t2), HALF_SINC.poly(t2)), "Taylor"),
        Branch(t2 <= FINITE.symbol, closed, "closed form", ((t2, sp.Integer(1)),)),
        Branch(sp.true, rotvec_huge_arm(phi, u, mh, closed), "|phi|^2 overflows (also NaN, inf)",
               ((u[0], sp.Integer(1)), (mh, sp.Integer(1))), rare=True)),
        casadi_arms=(0, 1))    # CasADi: no overflow arm (|phi| > 1.3e154 gives NaN there)
    q_rv = Arg("q", (4,), Kind.UNIT_QUAT, "unit quaternion [w, x, y, z], w = cos(|phi|/2)")
    return Kernel(
        name="rotvec_to_quat", inputs=[phi_in], outputs=[q_rv],
        steps=[norm2, scaled, cases], results={"q": list(q)},
        doc="Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], "
            "Taylor form below the derived switch point.",
        seed_eq="29, 23", domain=Domain.of("finite", "phi"), conventions=ROTVEC,
        thresholds=(ROTVEC_SMALL, FINITE))


def k_rotvec_to_dcm():
    phi = syms(phi_in)
    qs = sp.symbols("qw qx qy qz", real=True)
    Rt = sp.symbols("r0:9", real=True)
    return Kernel(
        name="rotvec_to_dcm", inputs=[phi_in], outputs=[R_out],
        steps=[Call("rotvec_to_quat", tuple(phi), qs), Call("quat_to_dcm", qs, Rt)], results={"R": list(Rt)},
        doc="DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, "
            "evaluated as R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).",
        seed_eq="22, 24, 37", conventions=ROTVEC)


def k_rotvec_to_dcm_small():
    phi = sp.Matrix(syms(phi_in))
    return Kernel(
        name="rotvec_to_dcm_small", inputs=[phi_in], outputs=[R_out],
        results={"R": flat(sp.eye(3) + skew(phi))},
        doc="First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).",
        seed_eq="25 (approximation)", domain=Domain.of("small", "phi"), conventions=ROTVEC)


def k_quat_to_rotvec():
    q = syms(qnz_in)
    a = sp.symbols("a0:4", real=True)
    sign = Cases(a, (Branch(q[0] < 0, tuple(-x for x in q), "w < 0"), Branch(sp.true, tuple(q), "w >= 0")))
    parts2, (ww, vv) = let(["ww", "vv"], [a[0] ** 2, a[1] ** 2 + a[2] ** 2 + a[3] ** 2])
    b, (w2, s2) = sp.symbols("b0:4", real=True), sp.symbols("w2 s2", real=True)
    parts = lambda x: [*x, x[0] ** 2, x[1] ** 2 + x[2] ** 2 + x[3] ** 2]
    norm2, (n2r,) = let(["n2r"], [ww + vv])
    scale, sthr = rescale((*b, w2, s2), a, (*a, ww, vv), parts, n2r)
    f = sp.Symbol("f", real=True)
    small = 2 / b[0] * ATANC.poly(s2 / w2)
    closed = 2 * sp.atan2(sp.sqrt(s2), b[0]) / sp.sqrt(s2)
    taylor = s2 < ATAN_SMALL.symbol * w2
    prove_rescaled("quat_to_rotvec", a, parts, (1, 1, 1, 1, 2, 2), (*b, w2, s2),
                   [b[i] * e for e in (small, closed) for i in (1, 2, 3)], [taylor])
    cases = Cases((f,), (Branch(taylor, (small,), "Taylor", ((b[0], sp.Integer(1)), (w2, sp.Integer(1)))),
                         Branch(sp.true, (closed,), "closed form", ((s2, sp.Integer(1)),))))
    return Kernel(
        name="quat_to_rotvec", inputs=[qnz_in], outputs=[phi_out],
        steps=[sign, parts2, norm2, *scale, cases], results={"phi": [f * b[1], f * b[2], f * b[3]]},
        doc="Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate "
            "near 0 and pi; Taylor form of atan(u)/u below the derived switch point).",
        seed_eq="29, 30 (inverted)", domain=Domain.of("nonzero", "q"), conventions=ROTVEC,
        thresholds=(ATAN_SMALL, *sthr))


def k_dcm_to_rotvec():
    qs = sp.symbols("qw qx qy qz", real=True)
    ph = sp.symbols("p0:3", real=True)
    return Kernel(
        name="dcm_to_rotvec", inputs=[R_in], outputs=[phi_out],
        steps=[Call("dcm_to_quat", tuple(syms(R_in)), qs), Call("quat_to_rotvec", qs, ph)],
        results={"phi": list(ph)}, doc="Rotation vector of a DCM, via the branch-safe quaternion.",
        seed_eq="24 (inverted)", conventions=ROTVEC)


def kernels(results):
    return [k_rotvec_to_quat(), k_rotvec_to_dcm(), k_rotvec_to_dcm_small(), k_quat_to_rotvec(),
            k_dcm_to_rotvec()]
