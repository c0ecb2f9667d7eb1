"""Seed section III, quaternions: equations (26)-(34).

Inside a check the seed's letters are bound locally to the shared symbols
(`k, v = AXIS_K, VEC_V`), so the formulas read as in the seed.
"""
import math

import numpy as np
import sympy as sp

from derive.so3 import pure, quat_conj, quat_mul

from .decide import AuditError, check, equation, must_hold, result, verdict
from .symbols import (AXIS_LMN, COS_HALF, COS_T, DIR_L, DIR_M, DIR_N, EYE3, PHI, PSI, Q_EQ29,
                      Q_FROM_AXIS_ANGLE, QUAT, QUAT_P, QUAT_R, R_EQ2, R_EQ27, R_SANDWICH, SIN_HALF,
                      SIN_T, SKEW_LMN, THETA, V_ROT_EQ1, VEC_V, fixed_dcm, seed_dcm, sequence_dcm,
                      sequence_quat)


@equation(26, "Rotation matrix action")
def rotation_matrix_action():
    return result("definition", "Defines R through v_rot = R v. Checked: "
                  + must_hold(26, "R of (2) applied to v reproduces (1)", R_EQ2 * VEC_V, V_ROT_EQ1))


@equation(27, "Half-angle Rodrigues")
def half_angle_rodrigues():
    WL, ct, st = SKEW_LMN, COS_T, SIN_T
    r = [check(27, "line 1 = line 2 (half-angle formulas)", EYE3 + st * WL + (1 - ct) * WL**2, R_EQ27,
               ["lmn"])]
    return result(*verdict(r))


def seed28_matrices():
    l, m, n, sh = DIR_L, DIR_M, DIR_N, SIN_HALF
    S1 = sp.Matrix([[0, -n * sh, m * sh], [n * sh, 0, -l * sh], [-m * sh, l * sh, 0]])
    S2 = sh**2 * sp.Matrix([[-(m**2 + n**2), l, l], [l, -(l**2 + n**2), m * n],
                            [l, m * n, -(m**2 + l**2)]])
    return S1, S2


@equation(28, "Half-angle DCM (expanded)")
def half_angle_dcm():
    l, m, n, t, WL, ct, st, ch, sh = DIR_L, DIR_M, DIR_N, THETA, SKEW_LMN, COS_T, SIN_T, COS_HALF, SIN_HALF
    S1, S2 = seed28_matrices()
    F2 = sh**2 * sp.Matrix([[-(m**2 + n**2), l * m, l * n], [l * m, -(l**2 + n**2), m * n],
                            [l * n, m * n, -(m**2 + l**2)]])
    pt = {l: 1, m: 0, n: 0, t: sp.pi}
    r = [check(28, "first matrix: 2cos(theta/2)[...] = 2 sin(theta/2)cos(theta/2) w^", 2 * ch * S1,
               2 * sh * ch * WL),
         check(28, "second matrix: 2[...] = 2 sin^2(theta/2) (w w^T - I)", 2 * S2,
               2 * sh**2 * (AXIS_LMN * AXIS_LMN.T - EYE3), ["lmn"], pt),
         check(28, "R_b^R as written vs (27)", EYE3 + 2 * ch * S1 + 2 * S2, R_EQ27, ["lmn"], pt)]
    vd, d = verdict(r, ["The off-diagonal entries (1,2),(2,1) should be lm and (1,3),(3,1) ln, "
                        "not l (only (2,3),(3,2) = mn are right)."])
    corr = EYE3 + 2 * ch * S1 + 2 * F2
    return result(vd, d, corrected=(r"\mathbf{R}_b^R = \mathbf{I} + 2\cos\frac{\theta}{2}" + sp.latex(S1)
                                    + "+ 2" + sp.latex(F2)),
                  _verify=" ".join([must_hold(28, "corrected vs (27)", corr, R_EQ27, ["lmn"]),
                                    must_hold(28, "corrected vs line 1 of (27)", corr,
                                              EYE3 + st * WL + (1 - ct) * WL**2, ["lmn"])]))


@equation(29, "Quaternion from axis-angle")
def quaternion_from_axis_angle():
    return result("definition", "Defines q from the axis (l, m, n) and the angle theta. Checked: "
                  + must_hold(29, "q0^2+q1^2+q2^2+q3^2 = 1 (the line after (29))", Q_EQ29.dot(Q_EQ29), 1,
                              ["lmn"]))


@equation(30, "Quaternion as scalar + vector")
def quaternion_scalar_vector():
    one = sp.Matrix([1, 0, 0, 0])
    return result("definition", "Q written as cos(theta/2) + w sin(theta/2). Checked: " + " ".join([
        must_hold(30, "components of Q = cos(theta/2) 1 + sin(theta/2) (0, w)", Q_EQ29,
                  COS_HALF * one + SIN_HALF * pure(AXIS_LMN)),
        must_hold(30, "Q (x) Q* = 1 (unit quaternion)", quat_mul(Q_EQ29, quat_conj(Q_EQ29)), one, ["lmn"])]))


Q_X90 = {QUAT[0]: sp.sqrt(2) / 2, QUAT[1]: sp.sqrt(2) / 2, QUAT[2]: 0, QUAT[3]: 0}


def audit_quaternion_dcm(eq):
    S = seed_dcm()
    pt29 = {DIR_L: 1, DIR_M: 0, DIR_N: 0, THETA: sp.pi / 2}
    r = [check(eq, "as written vs the DCM of q (x) v (x) q* (Hamilton)", S, R_SANDWICH, ["q"], Q_X90),
         check(eq, "as written with (29) vs Rodrigues (27)", S.xreplace(Q_FROM_AXIS_ANGLE), R_EQ27,
               ["lmn"], pt29)]
    det = sp.simplify(S.xreplace(Q_X90).det())
    vd, d = verdict(r, [f"At that q (90 deg about x) the matrix as written has det = {det}: "
                        "a reflection, not a rotation. Entry (2,3) must be 2(q2 q3 - q0 q1)."])
    F = fixed_dcm()
    return result(vd, d, corrected=r"\mathbf{R}_b^R = " + sp.latex(F) if eq == 31 else
                  r"\mathbf{C}_b^n = " + sp.latex(F),
                  _verify=" ".join([
                      must_hold(eq, "corrected = DCM of q (x) v (x) q* (no constraint needed)", F, R_SANDWICH),
                      must_hold(eq, "corrected with (29) = (27)", F.xreplace(Q_FROM_AXIS_ANGLE), R_EQ27,
                                ["lmn"])]))


@equation(31, "Quaternion DCM")
def quaternion_dcm():
    return audit_quaternion_dcm(31)


@equation(32, "Quaternion product")
def quaternion_product():
    p4, r4 = QUAT_P, QUAT_R
    a0, av, b0, bv = p4[0], p4[1:, 0], r4[0], r4[1:, 0]
    vecform = sp.Matrix([a0 * b0 - av.dot(bv)]).col_join(a0 * bv + b0 * av + av.cross(bv))
    p0, p1, p2, p3 = p4
    L = sp.Matrix([[p0, -p1, -p2, -p3], [p1, p0, -p3, p2], [p2, p3, p0, -p1], [p3, -p2, p1, p0]])
    H = quat_mul(p4, r4)
    return result(*verdict([check(32, "vector form vs Hamilton product (sympy.Quaternion)", vecform, H),
                            check(32, "matrix form vs Hamilton product", L * r4, H)],
                           ["(q_{i1} read as component i of q_1.)"]))


@equation(33, "Quaternion sandwich rotation")
def quaternion_sandwich():
    v = VEC_V
    sw = quat_mul(quat_mul(Q_EQ29, pure(v)), quat_conj(Q_EQ29))
    r = [check(33, "scalar part of Q (x) r_b (x) Q* = 0", sw[0], 0),
         check(33, "vector part = R r_b with R from (27)", sw[1:, 0], R_EQ27 * v, ["lmn"]),
         check(33, "vector part = corrected (31) R(Q) r_b", sw[1:, 0],
               fixed_dcm().xreplace(Q_FROM_AXIS_ANGLE) * v)]
    return result(*verdict(r, ["(r_b is written v here.)"]))


def seed34_angles(qq, atan):
    q0, q1, q2, q3 = qq
    return (atan(2 * (q0 * q1 + q2 * q3), q0**2 - q1**2 - q2**2 + q3**2),
            math.asin(2 * (q0 * q2 - q1 * q3)),
            atan(2 * (q0 * q3 + q1 * q2), q0**2 + q1**2 - q2**2 - q3**2))


def zyx_quat_numeric(angles):
    qq = sequence_quat("zyx", [sp.Float(x, 30) for x in angles[::-1]])
    return [float(x) for x in qq]


@equation(34, "Euler angles from quaternion")
def euler_from_quaternion():
    q, t, phi, psi, ct, st = QUAT, THETA, PHI, PSI, COS_T, SIN_T
    qz = sequence_quat("zyx", (psi, t, phi))
    q0, q1, q2, q3 = qz
    Rz = sequence_dcm("zyx", (psi, t, phi))
    parts = [(2 * (q0 * q1 + q2 * q3), ct * sp.sin(phi), Rz[2, 1], "roll numerator"),
             (q0**2 - q1**2 - q2**2 + q3**2, ct * sp.cos(phi), Rz[2, 2], "roll denominator"),
             (2 * (q0 * q2 - q1 * q3), st, -Rz[2, 0], "arcsin argument"),
             (2 * (q0 * q3 + q1 * q2), ct * sp.sin(psi), Rz[1, 0], "yaw numerator"),
             (q0**2 + q1**2 - q2**2 - q3**2, ct * sp.cos(psi), Rz[0, 0], "yaw denominator")]
    for e, want, entry, name in parts:
        must_hold(34, f"{name} at q = qz(psi) qy(theta) qx(phi)", e, want)
        must_hold(34, f"{name} = its entry of Rz(psi) Ry(theta) Rx(phi)", entry, want)
    d = ["At q = qz(psi) (x) qy(theta) (x) qx(phi) (so3.axis_quat, Hamilton) the two numerators, two "
         "denominators and the arcsin argument reduce (modulo the half-angle relations) to "
         "cos(theta)sin(phi), cos(theta)cos(phi), sin(theta), cos(theta)sin(psi), cos(theta)cos(psi), "
         "which are the entries R32, R33, -R31, R21, R11 of Rz(psi) Ry(theta) Rx(phi) (expanded).",
         must_hold(34, "DCM of that q = Rz(psi) Ry(theta) Rx(phi)", R_SANDWICH.xreplace(dict(zip(q, qz))),
                   Rz)]
    ang = (2.5, 0.3, -2.0)                          # roll, pitch, yaw
    qn = zyx_quat_numeric(ang)
    seed = seed34_angles(qn, lambda y, x: math.atan(y / x))
    fix = seed34_angles(qn, math.atan2)
    R = lambda e: np.array(sequence_dcm("zyx", [sp.Float(x) for x in e[::-1]]).evalf(), dtype=float)
    dist = np.abs(R(seed) - R(ang)).max()
    grid = [(r_, p_, y_) for r_ in np.linspace(-3.0, 3.0, 7) for p_ in (-1.2, 0.0, 1.2)
            for y_ in np.linspace(-3.0, 3.0, 7)]
    worst = max(max(abs(got - want) for got, want in zip(seed34_angles(zyx_quat_numeric(g), math.atan2), g))
                for g in grid)
    if not (dist > 0.1 and worst < 1e-12):
        raise AuditError("eq. (34): numeric check")
    f6 = lambda xs: "(" + ", ".join(f"{x:.6f}" for x in xs) + ")"
    d.append(f"So (34) inverts the intrinsic z-y-x sequence R = Rz(psi) Ry(theta) Rx(phi): numerator "
             "and denominator are cos(theta) (sin, cos) of the angle, so arctan(num/den) = angle only "
             "when den > 0, i.e. |roll| < pi/2 resp. |yaw| < pi/2 (with |pitch| < pi/2). "
             f"Counterexample: (roll, pitch, yaw) = {f6(ang)}, q = {f6(qn)}; (34) as written gives "
             f"{f6(seed)}, whose DCM differs from the true one by {dist:.6f} (max entry); "
             f"atan2 gives {f6(fix)}.")
    return result("fails", " ".join(d),
                  corrected=r"\begin{bmatrix}\phi\\\theta\\\psi\end{bmatrix} = \begin{bmatrix}"
                  r"\operatorname{atan2}\left(2(q_0q_1+q_2q_3),\ q_0^2-q_1^2-q_2^2+q_3^2\right)\\"
                  r"\arcsin[2(q_0q_2-q_1q_3)]\\"
                  r"\operatorname{atan2}\left(2(q_0q_3+q_1q_2),\ q_0^2+q_1^2-q_2^2-q_3^2\right)\end{bmatrix}",
                  _verify=("atan2 form: with den = cos(theta) cos(angle), num = cos(theta) sin(angle) "
                           "(verified above) and cos(theta) > 0, atan2(num, den) = angle on (-pi, pi]; "
                           f"numerically the atan2 form recovers all {len(grid)} grid triples (roll, yaw "
                           f"in [-3, 3], pitch in {{-1.2, 0, 1.2}}) to < 1e-12."))
