"""Euler-angle kernels for the 12 intrinsic sequences (seed section IV): angles
-> DCM / quaternion, quaternion -> angles (half-sum/half-difference atan2), DCM
-> angles (the entries found by derive/dcm_euler.py), and the rpy / att aliases."""
import sympy as sp

from .. import euler as E
from ..dcm_euler import extraction
from ..registry import Branch, Cases, Domain, Kernel, let
from ..proof import prove
from ..scaling import finite_guard, pairs_and_squares, prove_euler_rescaled, rescale
from .args import (ATT, ATT_KEYS, EULER, GIMBAL_LOCK, GIMBAL_LOCK_SQ, RPY, RPY_KEYS, R_in, R_out, alias,
                   ang_in, angles_out, flat, qnz_in, qunit_out, syms)

LOCK, LOCK_SQ = GIMBAL_LOCK.symbol, GIMBAL_LOCK_SQ.symbol


def _ang_sub():
    return dict(zip(E.ANGLES, syms(ang_in("xyz"))))


def _range(seq):
    return "[0, pi]" if E.is_proper(seq) else "[-pi/2, pi/2]"


def k_euler_to_dcm(seq, R):
    return Kernel(
        name=f"euler_{seq}_to_dcm", inputs=[ang_in(seq)], outputs=[R_out],
        results={"R": flat(R.subs(_ang_sub()))},
        doc=f"DCM of intrinsic {seq}: R_{seq[0]}(a1) R_{seq[1]}(a2) R_{seq[2]}(a3).",
        seed_eq="35" if seq == "zxy" else "- (IV)", domain=Domain.of("angles"), conventions=EULER)


def k_euler_to_quat(seq, q):
    return Kernel(
        name=f"euler_{seq}_to_quat", inputs=[ang_in(seq)], outputs=[qunit_out],
        results={"q": flat(q.subs(_ang_sub()))},
        doc=f"Quaternion of intrinsic {seq}: q_{seq[0]}(a1) (x) q_{seq[1]}(a2) (x) q_{seq[2]}(a3).",
        seed_eq="36" if seq == "zxy" else "- (IV)", domain=Domain.of("angles"), conventions=EULER)


def _wrap(x, target):
    """atan2 results are in [-pi, pi]: map -pi to pi (range (-pi, pi])."""
    return Cases((target,), (Branch(x <= -sp.pi, (x + 2 * sp.pi,), "-pi -> pi"),
                             Branch(sp.true, (x,), "in range")))


def _prove_angle_products(seq, pm, yx, s3):
    """With P = rP (cos s, sin s), M = rM (cos d, sin d): the atan2 arguments are
    rP rM (sin, cos) of s + d and of s3 (s - d)."""
    rP, rM, sg, dl = sp.symbols("r_P r_M sigma delta", positive=True)
    polar = dict(zip(pm, [rP * sp.cos(sg), rP * sp.sin(sg), rM * sp.cos(dl), rM * sp.sin(dl)]))
    got = sp.Matrix(yx).subs(polar)
    want = rP * rM * sp.Matrix([sp.sin(sg + dl), sp.cos(sg + dl),
                                sp.sin(s3 * (sg - dl)), sp.cos(s3 * (sg - dl))])
    prove(f"{seq}: first/third angle atan2 arguments", got, want, eq=34)


def _lock_cases(targets, P1, P2, M1, M2, nP, nM, yx):
    """Gimbal lock when |M| or |P| is below one ulp of the other, else the atan2 pair."""
    y1, x1, y3, x3 = yx
    one, zero = sp.Integer(1), sp.Integer(0)
    return Cases(targets, (
        Branch(nM <= LOCK * nP, (sp.atan2(2 * P1 * P2, P1**2 - P2**2), zero),
               "lock: |M| = 0, first = 2 sigma, third 0", ((P1, one), (P2, zero)), singular=True),
        Branch(nP <= LOCK * nM, (sp.atan2(2 * M1 * M2, M1**2 - M2**2), zero),
               "lock: |P| = 0, first = 2 delta, third 0", ((M1, one), (M2, zero)), singular=True),
        Branch(sp.true, (sp.atan2(y1, x1), sp.atan2(y3, x3)), "regular",
               ((P1, one), (P2, zero), (M1, one), (M2, zero)))))


def k_quat_to_euler(seq):
    q = syms(qnz_in)
    P, M, eps = E.extraction_pairs(seq, q)
    proper = E.is_proper(seq)
    pairs, raw = let(["p1", "p2", "m1", "m2"], [*P, *M])
    norms2, raw_sq = let(["sPr", "sMr"], [raw[0]**2 + raw[1]**2, raw[2]**2 + raw[3]**2])
    total2, (n2r,) = let(["n2r"], [sum(raw_sq)])
    P1, P2, M1, M2, sP, sM = sp.symbols("P1 P2 M1 M2 sP sM", real=True)
    scale, sthr = rescale((P1, P2, M1, M2, sP, sM), q, (*raw, *raw_sq), pairs_and_squares(seq), n2r)
    norms, (nP, nM) = let(["nP", "nM"], [sp.sqrt(sP), sp.sqrt(sM)])
    mid = 2 * sp.atan2(nM, nP) if proper else 2 * sp.atan2(nP, nM) - sp.pi / 2
    middle, (e2,) = let(["e2"], [mid])
    s3 = 1 if proper else eps
    # sigma + delta and s3 (sigma - delta) as single atan2s of P M and conj(P) M (complex
    # products): no sum of two angles of size pi, so no 2 pi wrap rounding.
    yx = (P2 * M1 + P1 * M2, P1 * M1 - P2 * M2, s3 * (P2 * M1 - P1 * M2), P1 * M1 + P2 * M2)
    _prove_angle_products(seq, (P1, P2, M1, M2), yx, s3)
    r1, r3 = sp.symbols("r1 r3", real=True)
    lock = _lock_cases((r1, r3), P1, P2, M1, M2, nP, nM, yx)
    prove_euler_rescaled(seq, q, (P1, P2, M1, M2, sP, sM), {nP: sp.sqrt(sP), nM: sp.sqrt(sM)}, [mid], lock)
    e1, e3 = sp.symbols("e1 e3", real=True)
    return Kernel(
        name=f"quat_to_euler_{seq}", inputs=[qnz_in], outputs=[angles_out(seq)],
        steps=[pairs, norms2, total2, *scale, norms, middle, lock, _wrap(r1, e1), _wrap(r3, e3)],
        results={"angles": [e1, e2, e3]},
        doc=f"Intrinsic {seq} Euler angles of q: first/third in (-pi, pi], middle in {_range(seq)}; "
            "half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
        seed_eq="34 (generalised)" if seq == "zyx" else "- (IV)", domain=Domain.of("nonzero", "q"),
        conventions=EULER, thresholds=(GIMBAL_LOCK, *sthr))


def k_dcm_to_euler(seq):
    Rs, (c3, s3), ex = extraction(seq)
    to_in = dict(zip(Rs, R_in.symbols()))
    ex = {k: v.xreplace(to_in) for k, v in ex.items()}
    outer, (y3, x3, y1, x1) = let(["y3", "x3", "y1", "x1"], [ex["y3"], ex["x3"], ex["y1"], ex["x1"]])
    norm1, (n1,) = let(["n1"], [sp.sqrt(y1**2 + x1**2)])
    mid = sp.atan2(n1, ex["mid"]) if E.is_proper(seq) else sp.atan2(ex["mid"], n1)
    r3, cc, ss, e2 = sp.symbols("r3 c3 s3 e2", real=True)
    one, zero = sp.Integer(1), sp.Integer(0)
    # (c3, s3) = n (cos, sin) of alpha3: the common factor n >= 0 leaves the atan2 below
    # unchanged, so no division; lock when n^2 = x3^2 + y3^2 is below one ulp squared
    # a NaN/Inf entry must not give a plausible attitude: the sum of all nine entries
    # (|sum| <= 3 for a rotation) is NaN or infinite then, and the NaN arm is taken
    total, finite = finite_guard(R_in.symbols(), 9, "sum9")
    third = Cases((r3, cc, ss, e2), (
        Branch(sp.And(finite, y3**2 + x3**2 <= LOCK_SQ), (zero, one, zero, mid),
               "lock: n = 0, third angle 0", singular=True),
        Branch(finite, (sp.atan2(y3, x3), x3, y3, mid), "regular", ((y3, zero), (x3, one))),
        Branch(sp.true, (sp.nan,) * 4, "non-finite entry: NaN")))
    first, (r1,) = let(["r1"], [sp.atan2(ex["yq"], ex["xq"]).xreplace({c3: cc, s3: ss})])
    e1, e3 = sp.symbols("e1 e3", real=True)
    return Kernel(
        name=f"dcm_to_euler_{seq}", inputs=[R_in], outputs=[angles_out(seq)],
        steps=[total, outer, norm1, third, first, _wrap(r1, e1), _wrap(r3, e3)],
        results={"angles": [e1, e2, e3]},
        doc=f"Intrinsic {seq} Euler angles of a DCM: first/third in (-pi, pi], middle in {_range(seq)}; "
            "atan2 of the entries that carry the outer angles (full relative precision near "
            "gimbal lock), the first angle from R R_3(-third) (consistent with the third), "
            "third angle 0 at gimbal lock.",
        seed_eq="35 (inverted)" if seq == "zxy" else "- (IV)", domain=Domain.of("rotation", "R"),
        conventions=EULER, thresholds=(GIMBAL_LOCK_SQ,))


REV = (2, 1, 0)
ALIASES = (   # name, callee, inputs, outputs, callee input order, output order, doc, seed eq., conventions
    ("rpy_to_dcm", "euler_zyx_to_dcm", [RPY], [R_out], REV, range(9),
     "DCM of roll, pitch, yaw (intrinsic zyx).", "34 (inverse)", RPY_KEYS),
    ("rpy_to_quat", "euler_zyx_to_quat", [RPY], [qunit_out], REV, range(4),
     "Quaternion of roll, pitch, yaw.", "34 (inverse)", RPY_KEYS),
    ("quat_to_rpy", "quat_to_euler_zyx", [qnz_in], [RPY], range(4), REV,
     "Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).", "34 (corrected: atan2)",
     RPY_KEYS),
    ("dcm_to_rpy", "dcm_to_euler_zyx", [R_in], [RPY], range(9), REV,
     "Roll, pitch, yaw of a DCM.", "34", RPY_KEYS),
    ("att_to_dcm", "euler_zxy_to_dcm", [ATT], [R_out], (2, 0, 1), range(9),
     "C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).", "35", ATT_KEYS),
    ("dcm_to_att", "dcm_to_euler_zxy", [R_in], [ATT], range(9), (1, 2, 0),
     "Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].", "35 (inverted)",
     ATT_KEYS),
)


def kernels(results):
    out = []
    for seq in E.SEQUENCES:
        d = results["euler"][seq]
        out += [k_euler_to_dcm(seq, d["R"]), k_euler_to_quat(seq, d["q"]), k_quat_to_euler(seq),
                k_dcm_to_euler(seq)]
    return out + [alias(*row) for row in ALIASES]
