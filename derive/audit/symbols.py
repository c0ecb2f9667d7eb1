"""Symbols and objects shared by the audit's sections, named after what they
are in the seed (k: unit axis of section I, w: unit axis of section I.B, ...).

The Euler sequence builders are built here from so3's elementary rotations,
not taken from derive/euler.py, so that the audit's reading of the seed does
not depend on the derivation it cross-checks.
"""
import sympy as sp

from derive.ideal import Relation
from derive.so3 import axis_quat, elementary_rotation, pure, quat_conj, quat_mul, skew, vec

AXIS_K, VEC_V, OMEGA, AXIS_U, VEC_A, VEC_B = (vec(x) for x in "kvwuab")
PHI_VEC = vec("phi")                    # rotation vector, [phi]_x its skew matrix
QUAT, QUAT_P, QUAT_R = vec("q", 4), vec("p", 4), vec("r", 4)
DIR_L, DIR_M, DIR_N = sp.symbols("l m n", real=True)
THETA = sp.Symbol("theta", real=True)  # rotation angle (pitch in (34), (35))
PHI, GAMMA, PSI = sp.symbols("phi gamma psi", real=True)
NORM_B = sp.Symbol("nb", positive=True)  # ||b|| in (38)
EYE3, ZERO3 = sp.eye(3), sp.zeros(3, 3)
AXIS_LMN = sp.Matrix([DIR_L, DIR_M, DIR_N])
SKEW_K, SKEW_W, SKEW_LMN = skew(AXIS_K), skew(OMEGA), skew(AXIS_LMN)
COS_T, SIN_T, COS_HALF, SIN_HALF = sp.cos(THETA), sp.sin(THETA), sp.cos(THETA / 2), sp.sin(THETA / 2)
V_PAR = AXIS_K * AXIS_K.dot(VEC_V)      # (4)
V_PERP = VEC_V - V_PAR                  # (5), first form

UNIT = {  # side condition by name, as the checks' `units` argument names it
    "k": Relation("|k|=1", AXIS_K.dot(AXIS_K) - 1),
    "w": Relation("|w|=1", OMEGA.dot(OMEGA) - 1),
    "u": Relation("|u|=1", AXIS_U.dot(AXIS_U) - 1),
    "lmn": Relation("l^2+m^2+n^2=1", DIR_L**2 + DIR_M**2 + DIR_N**2 - 1),
    "q": Relation("|q|=1", QUAT.dot(QUAT) - 1),
    "phi": Relation("theta^2=|phi|^2", THETA**2 - PHI_VEC.dot(PHI_VEC)),
    "nb": Relation("nb^2=|b|^2", NORM_B**2 - VEC_B.dot(VEC_B)),
}

OMEGA_EZ = {OMEGA[0]: 0, OMEGA[1]: 0, OMEGA[2]: 1}     # test point w = e_z
POINT_K = {AXIS_K[0]: sp.Rational(2, 7), AXIS_K[1]: sp.Rational(3, 7), AXIS_K[2]: sp.Rational(6, 7),
           VEC_V[0]: 1, VEC_V[1]: -2, VEC_V[2]: 3, THETA: sp.pi / 3}   # test point: |k| = 1


def rodrigues(axis, c, s):
    """Eq. (2): c I + (1 - c) k k^T + s [k]x."""
    return c * EYE3 + (1 - c) * axis * axis.T + s * skew(axis)


def sandwich_dcm(qq):
    """DCM of q (x) v (x) q* (Hamilton), read off as the Jacobian in v."""
    return quat_mul(quat_mul(qq, pure(VEC_V)), quat_conj(qq))[1:, 0].jacobian(VEC_V)


# the seed's matrices and quaternions, named by equation
R_EQ2 = rodrigues(AXIS_K, COS_T, SIN_T)
R_EQ21 = EYE3 + SIN_T * SKEW_W + (1 - COS_T) * SKEW_W**2
R_EQ27 = EYE3 + 2 * SIN_HALF * COS_HALF * SKEW_LMN + 2 * SIN_HALF**2 * SKEW_LMN**2
Q_EQ29 = sp.Matrix([COS_HALF, DIR_L * SIN_HALF, DIR_M * SIN_HALF, DIR_N * SIN_HALF])
Q_FROM_AXIS_ANGLE = dict(zip(QUAT, Q_EQ29))
R_SANDWICH = sandwich_dcm(QUAT)


def seed_dcm():
    """The quaternion DCM exactly as printed in (31) and (36)."""
    q0, q1, q2, q3 = QUAT
    return sp.Matrix([
        [q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
        [2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q0 * q1 - q2 * q3)],
        [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2]])


def fixed_dcm():
    """(31) with its one wrong entry (2,3) corrected."""
    M = seed_dcm()
    M[1, 2] = 2 * (QUAT[2] * QUAT[3] - QUAT[0] * QUAT[1])
    return M


V_ROT_EQ1 = COS_T * VEC_V + (1 - COS_T) * AXIS_K.dot(VEC_V) * AXIS_K + SIN_T * AXIS_K.cross(VEC_V)
V_ROT_SPLIT = V_PAR + COS_T * V_PERP + SIN_T * AXIS_K.cross(V_PERP)   # v_par kept, v_perp turned in its plane


def sequence_quat(seq, angles):
    """q_a1(angle1) (x) q_a2(angle2) (x) q_a3(angle3), intrinsic sequence `seq`."""
    out = sp.Matrix([1, 0, 0, 0])
    for ax, ang in zip(seq, angles):
        out = quat_mul(out, axis_quat(ax, ang))
    return out


def sequence_dcm(seq, angles):
    """R_a1(angle1) R_a2(angle2) R_a3(angle3), intrinsic sequence `seq`."""
    R = EYE3
    for ax, ang in zip(seq, angles):
        R = R * elementary_rotation(ax, ang)
    return R
