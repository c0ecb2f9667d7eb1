"""Seed section IV, the summary: equations (35)-(37).

Inside a check the seed's letters are bound locally to the shared symbols
(`k, v = AXIS_K, VEC_V`), so the formulas read as in the seed.
"""
from itertools import permutations, product

import sympy as sp

from derive.so3 import skew

from .decide import AuditError, check, equation, fmt_point, must_hold, result, verdict
from .quaternion import audit_quaternion_dcm
from .seed import SEED
from .symbols import AXIS_U, EYE3, GAMMA, PHI, PSI, QUAT, THETA, fixed_dcm, sequence_dcm, sequence_quat


# the 12 intrinsic sequences: no axis twice in a row
SEQUENCES = ["".join(s) for s in product("xyz", repeat=3) if s[0] != s[1] != s[2]]


def seed35_matrix():
    c, s = sp.cos, sp.sin
    th, g, y = THETA, GAMMA, PSI
    return sp.Matrix([
        [c(g) * c(y) - s(th) * s(g) * s(y), -c(th) * s(y), s(g) * c(y) + s(th) * c(g) * s(y)],
        [c(g) * s(y) + s(th) * s(g) * c(y), c(th) * c(y), s(g) * s(y) - s(th) * c(g) * c(y)],
        [-c(th) * s(g), s(th), c(th) * c(g)]])


@equation(35, "DCM from Euler angles (section IV)")
def dcm_from_euler_angles():
    t, gam, psi = THETA, GAMMA, PSI
    S = seed35_matrix()
    names = {t: "theta", gam: "gamma", psi: "psi"}
    role = {t: "pitch", gam: "roll", psi: "yaw"}
    pt = {t: sp.Rational(3, 10), gam: sp.Rational(-7, 10), psi: sp.Rational(11, 10)}
    Sn = S.xreplace(pt).evalf(30)
    hits = [(seq, perm) for seq in SEQUENCES for perm in permutations((t, gam, psi))
            if max(abs(e) for e in (sequence_dcm(seq, [pt[x] for x in perm]).evalf(30) - Sn)) < 1e-25]
    if len(hits) != 1:
        raise AuditError(f"eq. (35): expected one matching sequence, got {hits}")
    seq, perm = hits[0]
    ok, d = check(35, f"(35) vs R{seq[0]}({names[perm[0]]}) R{seq[1]}({names[perm[1]]}) "
                  f"R{seq[2]}({names[perm[2]]}), all 9 entries", S, sequence_dcm(seq, perm))
    return result("holds" if ok else "fails",
                  f"Numerical screen of all 12 intrinsic sequences x 6 angle orders at {fmt_point(pt)}: "
                  f"only {seq} with angles ({', '.join(names[x] for x in perm)}) matches. Then exactly: "
                  + d + " So C_b^n = " + " ".join(f"R{ax}({role[x]})" for ax, x in zip(seq, perm))
                  + ", intrinsic "
                  f"{'-'.join(seq)}, with A = [theta (pitch), gamma (roll), psi (yaw)].")


@equation(36, "Quaternion DCM (section IV)")
def quaternion_dcm_section4():
    r = audit_quaternion_dcm(36)
    Q = sequence_quat("zxy", (PSI, THETA, GAMMA))
    same = SEED[31].split("=", 1)[1].replace(" ", "") == SEED[36].split("=", 1)[1].replace(" ", "")
    if not same:
        raise AuditError("eq. (36): transcription differs from (31)")
    extra = " ".join(["The matrix of (36) is, character for character, that of (31).",
                      must_hold(36, "corrected (36) at q = qz(psi) qx(theta) qy(gamma) equals (35)",
                                fixed_dcm().xreplace(dict(zip(QUAT, Q))), seed35_matrix())])
    r["detail"] += " " + extra
    return r


@equation(37, "DCM from rotation vector (section IV)")
def dcm_from_rotation_vector_section4():
    u, q, t, phi = AXIS_U, QUAT, THETA, PHI
    Phi = phi * u
    rod_u = EYE3 + skew(u) * sp.sin(phi) + skew(u)**2 * (1 - sp.cos(phi))
    first = EYE3 + sp.sin(phi) / phi * skew(Phi) + (1 - sp.cos(phi)) / phi**2 * skew(Phi)**2
    qu = sp.Matrix([sp.cos(phi / 2)]).col_join(u * sp.sin(phi / 2))
    r = [check(37, "middle (theta -> phi, [phi]x -> [Phi]x) = right side", first, rod_u),
         check(37, "C_b^n (corrected (36) at q = cos(phi/2) + u sin(phi/2)) = right side",
               fixed_dcm().xreplace(dict(zip(q, qu))), rod_u, ["u"])]
    lit = EYE3 + sp.sin(t) / t * skew(Phi) + (1 - sp.cos(t)) / t**2 * skew(Phi)**2
    pt = {u[0]: 0, u[1]: 0, u[2]: 1, phi: sp.pi / 2, t: sp.pi / 3}
    bad = check(37, "literal reading with theta = pitch of A", lit, rod_u, ["u"], pt)
    if bad[0]:
        raise AuditError("eq. (37): literal reading unexpectedly holds")
    return result(*verdict(r, ["Reading: the seed reuses symbols; in the middle expression theta is the "
                               "rotation angle and [phi]x the skew matrix of the rotation vector "
                               "(section II notation), i.e. theta = phi = |Phi|, [phi]x = [Phi]x = phi [u]x "
                               "(phi != 0). With theta taken as the pitch of A the middle expression is "
                               "different: " + bad[1]]))
