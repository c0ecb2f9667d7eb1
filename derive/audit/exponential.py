"""Seed sections I.B and II, Rodrigues' formula as the exponential map and the
rotation vector: equations (12)-(25).

Inside a check the seed's letters are bound locally to the shared symbols
(`k, v = AXIS_K, VEC_V`), so the formulas read as in the seed.
"""
import mpmath
import numpy as np
import sympy as sp

from derive.so3 import skew, unskew

from .decide import (AuditError, check, check_chain, equation, exp_check, fmt, fmt_point, must_hold,
                     result, verdict)
from .symbols import (COS_T, EYE3, OMEGA, OMEGA_EZ, PHI_VEC, R_EQ2, R_EQ21, SIN_T, SKEW_W, THETA,
                      ZERO3, rodrigues)


@equation(12, "SO(3)")
def rotation_group():
    F = sp.diag(1, 1, -1)
    return result("definition", "Definition of SO(3). Checked: " + " ".join([
        must_hold(12, "R of (2) satisfies R^T R = I", R_EQ2.T * R_EQ2, EYE3, ["k"]),
        must_hold(12, "det R of (2) = 1", R_EQ2.det(), 1, ["k"]),
        must_hold(12, "the reflection diag(1,1,-1) is orthogonal", F.T * F, EYE3)])
        + f" Its det is {F.det()}, so det R = 1 excludes it.")


@equation(13, "so(3)")
def skew_algebra():
    W = SKEW_W
    M = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"M{i}{j}", real=True))
    A = (M - M.T) / 2
    return result("definition", "Definition of so(3). Checked: " + " ".join([
        must_hold(13, "(w^)^T = -w^", W.T, -W),
        must_hold(13, "a general skew A = (M - M^T)/2 equals w^ with w = (A32, A13, A21)",
                  A, skew(unskew(A)))]))


@equation(14, "Exponential map")
def exponential_map():
    w, t, W = OMEGA, THETA, SKEW_W
    pt = {w[0]: sp.Rational(2, 7), w[1]: sp.Rational(3, 7), w[2]: sp.Rational(6, 7), t: sp.Rational(6, 5)}
    num = np.array(R_EQ21.xreplace(pt).evalf(), dtype=float)
    with mpmath.workdps(30):
        A = mpmath.matrix((pt[t] * W.xreplace(pt)).evalf(30).tolist())
        ref = np.array(mpmath.expm(A).tolist(), dtype=float)
    if not np.abs(num - ref).max() < 1e-12:
        raise AuditError("eq. (14): closed form (21) disagrees with mpmath expm")
    return result("definition", "Definition of the exponential map. Checked: "
                  + exp_check(14, R_EQ21, W, ["w"])
                  + f" Numerically, at {fmt_point(pt)}, (21) matches mpmath.expm(theta w^) "
                  "to < 1e-12.")


@equation(15, "Maclaurin series of exp")
def maclaurin_series():
    t, W, ct, st = THETA, SKEW_W, COS_T, SIN_T
    out = []
    for j in range(9):
        sj = sp.diff(st, t, j).subs(t, 0) / sp.factorial(j)
        cj = sp.diff(1 - ct, t, j).subs(t, 0) / sp.factorial(j)
        out.append(check(15, f"theta^{j} coefficient", (EYE3 if j == 0 else ZERO3) + sj * W + cj * W**2,
                         W**j / sp.factorial(j), ["w"]))
    if not all(o[0] for o in out):
        raise AuditError("eq. (15): Taylor coefficients disagree")
    return result("holds", "The displayed terms are the k = 0..3 terms of sum (theta w^)^k/k! "
                  "(the series defining exp). Cross-check: the Taylor coefficients of the closed "
                  "form I + sin(theta) w^ + (1-cos(theta)) (w^)^2 at theta = 0 equal (w^)^j/j! "
                  "for j = 0..8, each reducing to 0 modulo |w|=1.")


OMEGA_OMEGA_T = OMEGA * OMEGA.T


RHS_EQ16 = -EYE3 + SKEW_W * SKEW_W.T          # as written: w^ times the transpose of w^


@equation(16, "Square of the skew matrix")
def skew_square():
    W = SKEW_W
    ok, d = check(16, "(w^)^2 = -I + w^ (w^)^T", W**2, RHS_EQ16, ["w"], OMEGA_EZ)
    return result("holds" if ok else "fails", " ".join([
        must_hold(16, "as written w^ (w^)^T = I - w w^T, so the right side is -w w^T", W * W.T,
                  EYE3 - OMEGA_OMEGA_T, ["w"]),
        d]), corrected=r"{\omega^\wedge}^2 = -\mathbf{I} + \omega\omega^T",
        _verify=must_hold(16, "corrected (w^)^2 = -I + w w^T", W**2, -EYE3 + OMEGA_OMEGA_T, ["w"]))


@equation(17, "Fourth power")
def skew_fourth_power():
    W = SKEW_W
    names = ["(w^)^4", "(w^)^2 (w^)^2", "(-I + w^ (w^)^T)(-I + w^ (w^)^T)", "-I + w^ (w^)^T"]
    r = check_chain(17, names, [W**4, W**2 * W**2, RHS_EQ16 * RHS_EQ16, RHS_EQ16], ["w"], OMEGA_EZ)
    r.append(check(17, "claim (w^)^4 = -I + w^ (w^)^T", W**4, RHS_EQ16, ["w"], OMEGA_EZ))
    alt = check(17, "even with (16) read as -I + w w^T: (-I + w w^T)^2 = -I + w w^T",
                (-EYE3 + OMEGA_OMEGA_T)**2, -EYE3 + OMEGA_OMEGA_T, ["w"], OMEGA_EZ)
    vd, d = verdict(r, [alt[1]])
    return result(vd, d, corrected=r"{\omega^\wedge}^4 = {\omega^\wedge}^2{\omega^\wedge}^2 = "
                  r"(-\mathbf{I} + \omega\omega^T)^2 = \mathbf{I} - \omega\omega^T = -{\omega^\wedge}^2",
                  _verify=" ".join(r[1] for r in check_chain(
                      17, ["(w^)^4", "(-I + w w^T)^2", "I - w w^T", "-(w^)^2"],
                      [W**4, (-EYE3 + OMEGA_OMEGA_T)**2, EYE3 - OMEGA_OMEGA_T, -W**2], ["w"])))


def powers_text(eq, odd):
    """Closed forms (w^)^(2j) = (-1)^(j+1) (w^)^2, (w^)^(2j+1) = (-1)^j w^: the
    induction step rests on (w^)^4 = -(w^)^2 resp. (w^)^3 = -w^; base + n <= 9."""
    W = SKEW_W
    step = must_hold(eq, "induction step uses (w^)^4 = -(w^)^2", W**4, -W**2, ["w"]) if not odd else \
        must_hold(eq, "induction step uses (w^)^3 = -w^", W**3, -W, ["w"])
    base = [must_hold(eq, f"n={2 * j + odd}", W**(2 * j + odd),
                      (-1)**(j + (0 if odd else 1)) * (W if odd else W**2), ["w"]) for j in range(1, 5)]
    return step + " Explicit powers: " + " ".join(base)


@equation(18, "Even powers")
def skew_even_powers():
    W = SKEW_W
    r = [check(18, "(w^)^(2k) = (w^)^2 at k=2", W**4, W**2, ["w"], OMEGA_EZ),
         check(18, "(w^)^2 = -I + w^ (w^)^T", W**2, RHS_EQ16, ["w"], OMEGA_EZ)]
    vd, d = verdict(r)
    return result(vd, d + " Holds only for k = 1.",
                  corrected=r"{\omega^\wedge}^{2k} = (-1)^{k+1}{\omega^\wedge}^2 = (-1)^{k+1}"
                  r"(-\mathbf{I} + \omega\omega^T),\ k \ge 1", _verify=powers_text(18, 0))


@equation(19, "Third power")
def skew_third_power():
    W = SKEW_W
    mid = RHS_EQ16 * W
    r = check_chain(19, ["(w^)^3", "(-I + w^ (w^)^T) w^", "-w^"], [W**3, mid, -W], ["w"], OMEGA_EZ)
    r.append(check(19, "final claim (w^)^3 = -w^", W**3, -W, ["w"], OMEGA_EZ))
    vd, d = verdict(r, [must_hold(19, "the middle expression as written is the zero matrix", mid, ZERO3,
                                  ["w"])
                        + " So the final claim is right but the intermediate step is wrong."])
    return result(vd, d, corrected=r"{\omega^\wedge}^3 = (-\mathbf{I} + \omega\omega^T)\omega^\wedge"
                  r" = -\omega^\wedge",
                  _verify=" ".join(x[1] for x in check_chain(19, ["(w^)^3", "(-I + w w^T) w^", "-w^"],
                                                             [W**3, (-EYE3 + OMEGA_OMEGA_T) * W, -W], ["w"])))


@equation(20, "Odd powers")
def skew_odd_powers():
    W = SKEW_W
    vd, d = verdict([check(20, "(w^)^(2k+1) = -w^ at k=2", W**5, -W, ["w"], OMEGA_EZ)])
    return result(vd, d + " Holds only for k = 1.",
                  corrected=r"{\omega^\wedge}^{2k+1} = (-1)^k\omega^\wedge,\ k \ge 0",
                  _verify=powers_text(20, 1))


@equation(21, "Series summation to Rodrigues")
def series_summation():
    t, W, ct, st = THETA, SKEW_W, COS_T, SIN_T
    j = sp.Symbol("j", integer=True, nonnegative=True)
    odd = sp.simplify(sp.summation((-1)**j * t**(2 * j + 1) / sp.factorial(2 * j + 1), (j, 0, sp.oo)))
    even = sp.simplify(sp.summation((-1)**j * t**(2 * j + 2) / sp.factorial(2 * j + 2), (j, 0, sp.oo)))
    if sp.simplify(odd - st) != 0 or sp.simplify(even - (1 - ct)) != 0:
        raise AuditError("eq. (21): series sums")
    # what the seed's (18)/(20) would have given instead
    s_odd = sp.simplify(t - sp.summation(t**(2 * j + 1) / sp.factorial(2 * j + 1), (j, 1, sp.oo)))
    s_even = sp.simplify(sp.summation(t**(2 * j + 2) / sp.factorial(2 * j + 2), (j, 0, sp.oo)))
    return result("holds", f"sum_j (-1)^j theta^(2j+1)/(2j+1)! = {fmt(odd)} and "
                  f"sum_j (-1)^j theta^(2j+2)/(2j+2)! = {fmt(even)} (sympy.summation). The alternating "
                  "signs are those of the true powers (-1)^j w^ and (-1)^(j+1) (w^)^2 (see corrected "
                  "(18), (20)); " + exp_check(21, R_EQ21, W, ["w"])
                  + f" Note: (21) does NOT follow from (18)/(20) as written, which would give "
                  f"I + {fmt(s_odd)} w^ + {fmt(s_even)} (w^)^2 instead (not a rotation).")


@equation(22, "Rodrigues in the rotation vector")
def rodrigues_in_rotation_vector():
    t, W, ct, st = THETA, SKEW_W, COS_T, SIN_T
    P = t * W
    lhs = EYE3 + st / t * P + (1 - ct) / t**2 * P**2
    return result(*verdict([check(22, "(22) with [phi]x = theta w^ (theta != 0) vs (21)", lhs, R_EQ21)]))


SKEW_PHI = skew(PHI_VEC)


R_EQ24 = EYE3 + SIN_T / THETA * SKEW_PHI + (1 - COS_T) / THETA**2 * SKEW_PHI**2


@equation(23, "Rotation vector")
def rotation_vector():
    w, ph, t, W = OMEGA, PHI_VEC, THETA, SKEW_W
    lhs, rhs = ph, t * W
    if lhs.shape == rhs.shape:
        raise AuditError("eq. (23): expected a shape mismatch")
    return result("fails", f"As written, the left side phi = [phi_x, phi_y, phi_z]^T has shape {lhs.shape} "
                  f"while theta w^ (w^ is the 3x3 skew matrix in the seed's own notation, (13)/(27)) has "
                  f"shape {rhs.shape}: a vector is equated with a matrix. The text ('w^ is unit rotation "
                  "axis') shows the intended meaning phi = theta w.",
                  corrected=r"\phi = \theta\,\omega,\quad [\phi]_\times = \theta\,\omega^\wedge,\quad "
                  r"\theta = \|\phi\|",
                  _verify=" ".join([must_hold(23, "[theta w]x = theta w^", skew(t * w), t * W),
                                    must_hold(23, "|theta w|^2 = theta^2", (t * w).dot(t * w), t**2, ["w"])]))


@equation(24, "DCM from rotation vector")
def dcm_from_rotation_vector():
    ph, t, ct, st = PHI_VEC, THETA, COS_T, SIN_T
    pt = {ph[0]: sp.Rational(2, 7), ph[1]: sp.Rational(3, 7), ph[2]: sp.Rational(6, 7), t: 1}
    r = [check(24, "(24) vs (2) with k = phi/theta", R_EQ24, rodrigues(ph / t, ct, st), ["phi"], pt),
         check(24, "R phi = phi", R_EQ24 * ph, ph, ["phi"], pt),
         check(24, "R^T R = I", R_EQ24.T * R_EQ24, EYE3, ["phi"], pt)]
    return result(*verdict(r, ["Valid for theta = |phi| != 0 (removable singularity at 0)."]))


@equation(25, "Small-angle approximation")
def small_angle_approximation():
    t, ct, st, P = THETA, COS_T, SIN_T, SKEW_PHI
    x = sp.Symbol("theta", positive=True)
    A = sp.series(sp.sin(x) / x, x, 0, 4).removeO()
    B = sp.series((1 - sp.cos(x)) / x**2, x, 0, 4).removeO()
    a0, a2, b0, b2 = A.coeff(x, 0), A.coeff(x, 2), B.coeff(x, 0), B.coeff(x, 2)
    lim = sp.limit((1 - sp.cos(x)) / x**2, x, 0)
    if (a0, lim) != (1, b0) or b0 == 0:
        raise AuditError("eq. (25): series")
    err = R_EQ24 - (EYE3 + P)
    d = [must_hold(25, "R - (I + [phi]x) = (sin(theta)/theta - 1)[phi]x + (1-cos(theta))/theta^2 [phi]x^2",
                   err, (st / t - 1) * P + (1 - ct) / t**2 * P**2),
         must_hold(25, "[phi]x^3 = -theta^2 [phi]x", P**3, -t**2 * P, ["phi"]),
         must_hold(25, "(I + [phi]x)^T (I + [phi]x) - I = -[phi]x^2 (orthogonality defect)",
                   (EYE3 + P).T * (EYE3 + P) - EYE3, -P**2)]
    c3 = -a2  # a2 theta^2 [phi]x = -a2 [phi]x^3
    return result("approximation",
                  f"sympy.series: sin(theta)/theta = {fmt(A)} + O(theta^4), (1-cos(theta))/theta^2 = "
                  f"{fmt(B)} + O(theta^4). The seed's 'first-order' value sin(theta)/theta = 1 is right, "
                  f"but (1-cos(theta))/theta^2 -> {lim} (limit), not 0: dropping it leaves the second-order "
                  f"error {b0} [phi]x^2, which is O(theta^2) (its trace is -|phi|^2). So I + [phi]x is a "
                  "first-order approximation of R (and is orthogonal only to first order). " + " ".join(d),
                  error_term=(rf"\mathbf{{R}} - (\mathbf{{I}} + [\phi]_\times) = {sp.latex(b0)}[\phi]_\times^2"
                              rf" + {sp.latex(c3)}[\phi]_\times^3 + O(\theta^4) = O(\theta^2),"
                              rf"\quad \frac{{1-\cos\theta}}{{\theta^2}} = {sp.latex(b0)} {sp.latex(b2)}"
                              r"\theta^2 + O(\theta^4)").replace("+ -", "- "))
