"""Seed section IV: Euler-angle DCMs of the 12 intrinsic sequences, their
quaternions, and a gimbal-lock-safe extraction of the angles from q.

R = R_a1(alpha1) R_a2(alpha2) R_a3(alpha3)   (intrinsic, angles in sequence order)
q = q_a1(alpha1) (x) q_a2(alpha2) (x) q_a3(alpha3)
"""
import sympy as sp

from .proof import LEDGER as L, prove
from .so3 import AXES, axis_quat, elementary_rotation, quat_mul

SEQUENCES = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
a1, a2, a3 = ANGLES = sp.symbols("alpha1 alpha2 alpha3", real=True)


def is_proper(seq):
    return seq[0] == seq[2]


def parity(i, j, k):
    """+1 if (i, j, k) is a cyclic permutation of (0, 1, 2), else -1."""
    return 1 if (j - i) % 3 == 1 else -1


def dcm(seq, angles=ANGLES):
    return sp.MatMul(*[elementary_rotation(ax, an) for ax, an in zip(seq, angles)]).doit()


def quat(seq, angles=ANGLES):
    q = axis_quat(seq[0], angles[0])
    for ax, an in zip(seq[1:], angles[1:]):
        q = quat_mul(q, axis_quat(ax, an))
    return q.applyfunc(sp.expand)


def extraction_pairs(seq, q):
    """The two quaternion pairs whose polar angles are the half-sum sigma and
    half-difference delta of the outer angles, and eps (orientation sign).

    Proper Euler (i j i, l the remaining axis):
        P = (w, q_i),            M = (q_j, eps q_l)
    Tait-Bryan (i j k):   with q_k' = eps q_k,
        P = (w + q_j, q_i + q_k'),  M = (w - q_j, q_i - q_k')
    """
    i, j = AXES.index(seq[0]), AXES.index(seq[1])
    w, qi, qj = q[0], q[1 + i], q[1 + j]
    if is_proper(seq):
        l = 3 - i - j
        eps = parity(i, j, l)
        return (w, qi), (qj, eps * q[1 + l]), eps
    k = AXES.index(seq[2])
    eps = parity(i, j, k)
    qk = eps * q[1 + k]
    return (w + qj, qi + qk), (w - qj, qi - qk), eps


def prove_extraction(seq):
    """With q = quat(seq), P = rP (cos sigma, sin sigma), M = rM (cos delta, sin delta),
    sigma = (a1 + eps' a3)/2, delta = (a1 - eps' a3)/2 and rP, rM >= 0 on the canonical
    ranges; SymPy factors the pairs (computed, then checked)."""
    q = quat(seq)
    P, M, eps = extraction_pairs(seq, q)
    s3 = 1 if is_proper(seq) else eps
    sig, dl = (a1 + s3 * a3) / 2, (a1 - s3 * a3) / 2
    c2, s2 = sp.cos(a2 / 2), sp.sin(a2 / 2)
    if is_proper(seq):
        rP, rM = c2, s2                      # a2 in [0, pi]: both >= 0
    else:
        rP, rM = c2 + s2, c2 - s2            # a2 in [-pi/2, pi/2]: both >= 0
    prove(f"{seq}: P = rP (cos sigma, sin sigma)", sp.Matrix(P),
          rP * sp.Matrix([sp.cos(sig), sp.sin(sig)]), eq=34)
    prove(f"{seq}: M = rM (cos delta, sin delta)", sp.Matrix(M),
          rM * sp.Matrix([sp.cos(dl), sp.sin(dl)]), eq=34)
    return rP, rM


def derive_all():
    L.section("Euler angles: the 12 intrinsic sequences (seed IV, eq. 35-37)",
              "$R = R_{a_1}(\\alpha_1)R_{a_2}(\\alpha_2)R_{a_3}(\\alpha_3)$ from the elementary "
              "rotations; $q = q_{a_1}\\otimes q_{a_2}\\otimes q_{a_3}$ with "
              "$q_a(\\alpha) = [\\cos\\frac\\alpha2, \\sin\\frac\\alpha2 e_a]$.")
    out = {}
    for seq in SEQUENCES:
        R, q = dcm(seq), quat(seq)
        rP, rM = prove_extraction(seq)
        out[seq] = {"R": R, "q": q}
        L.step("35", f"Sequence {seq}: DCM", R, sp.MatrixSymbol(f"R_{{{seq}}}", 3, 3))
        L.step("-", f"Sequence {seq}: quaternion", q.T, sp.MatrixSymbol(f"q_{{{seq}}}", 4, 1).T)
    L.step("-", "Extraction (all 12 proven by SymPy): with the pairs $P$, $M$ of "
                "`extraction_pairs`, $P = r_P(\\cos\\sigma, \\sin\\sigma)$, "
                "$M = r_M(\\cos\\delta, \\sin\\delta)$, $\\sigma, \\delta$ the half sum and half "
                "difference of the outer angles. So $\\sigma = \\operatorname{atan2}(P_2, P_1)$, "
                "$\\delta = \\operatorname{atan2}(M_2, M_1)$ and the middle angle is "
                "$2\\operatorname{atan2}(|M|, |P|)$ (proper) or $2\\operatorname{atan2}(|P|, |M|) - \\pi/2$ "
                "(Tait-Bryan). Every angle comes from an atan2 of well-conditioned arguments, "
                "so there is no asin/acos and no NaN when $|q|$ rounds above 1. At gimbal lock "
                "($|M| = 0$ or $|P| = 0$) only $\\sigma$ resp. $\\delta$ is defined; the third angle is set to 0.")
    return out


def identify(matrix, angle_map):
    """Which sequences' DCM equals `matrix` after substituting angle_map
    (sequence-order symbols -> seed symbols)."""
    hits = []
    for seq in SEQUENCES:
        R = dcm(seq, angle_map(seq))
        if all(sp.simplify(e) == 0 for e in (R - matrix)):
            hits.append(seq)
    return hits
