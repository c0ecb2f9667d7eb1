"""Seed sections I and II: Rodrigues' formula, geometrically (eq. 3-11) and
from the so(3) exponential series (eq. 12-22); the rotation vector (23-25)."""
import sympy as sp

from .proof import LEDGER as L, DerivationError, prove
from . import series
from .series import t as t_series
from .so3 import skew, vec

theta = sp.Symbol("theta", real=True)
k = vec("k")
v = vec("v")
UNIT_K = [k.dot(k) - 1]
I3 = sp.eye(3)


def _collect_trig(M, angle):
    """Split M = A0 + cos(angle) A1 + sin(angle) A2 (M linear in cos, sin)."""
    c, s = sp.Symbol("c_"), sp.Symbol("s_")
    Mc = M.subs({sp.cos(angle): c, sp.sin(angle): s}).applyfunc(sp.expand)
    A1 = Mc.applyfunc(lambda e: e.coeff(c))
    A2 = Mc.applyfunc(lambda e: e.coeff(s))
    A0 = (Mc - c * A1 - s * A2).applyfunc(sp.expand)
    return A0, A1, A2


def geometric():
    L.section("Rodrigues' formula, geometric derivation (seed I.A, eq. 3-11)",
              "Unit axis $k$ ($k^Tk = 1$), vector $v$, angle $\\theta$. Every line below is "
              "computed by SymPy; identities are proven modulo $k^Tk = 1$.")
    v_par = k.dot(v) * k                         # projection onto k (eq. 4, 38)
    v_perp = v - v_par                           # eq. 3
    L.step(4, "Parallel part (projection on the unit axis, eq. 38)", v_par, "v_\\parallel")
    prove("v_perp = -k x (k x v)", v_perp, -k.cross(k.cross(v)), eq=5, constraints=UNIT_K, gens=k)
    L.step(5, "Perpendicular part; proven equal to $-k\\times(k\\times v)$", v_perp, "v_\\perp")
    # the rotated perpendicular part stays in the plane spanned by v_perp and k x v_perp
    b2 = k.cross(v_perp)
    prove("|k x v_perp| = |v_perp|", b2.dot(b2), v_perp.dot(v_perp), eq=7, constraints=UNIT_K, gens=k)
    prove("k x v_perp = k x v", b2, k.cross(v), eq=42, constraints=UNIT_K, gens=k)
    prove("v_perp . (k x v_perp) = 0", sp.Matrix([v_perp.dot(b2)]), sp.Matrix([0]), eq=7)
    v_perp_rot = sp.cos(theta) * v_perp + sp.sin(theta) * b2
    v_rot = (v_par + v_perp_rot).applyfunc(sp.expand)          # eq. 8
    L.step(7, "Perpendicular part turned by $\\theta$ in its plane", v_perp_rot, "v_{\\perp,rot}")
    form10 = sp.cos(theta) * v + (1 - sp.cos(theta)) * k.dot(v) * k + sp.sin(theta) * k.cross(v)
    form11 = v + sp.sin(theta) * k.cross(v) + (1 - sp.cos(theta)) * k.cross(k.cross(v))
    prove("Rodrigues vector form (10)", v_rot, form10, eq=10, constraints=UNIT_K, gens=k)
    prove("Rodrigues vector form (11)", v_rot, form11, eq=11, constraints=UNIT_K, gens=k)
    L.step(10, "Collected, this is eq. (10) = (1)", form10, "v_{rot}")
    L.step(11, "and, with $v_\\perp = -k\\times(k\\times v)$, eq. (11)", form11, "v_{rot}")
    R = v_rot.jacobian(v)                                      # v_rot is linear in v
    A0, A1, A2 = _collect_trig(R, theta)
    prove("constant part of R is k k^T", A0, k * k.T, eq=2)
    prove("cos part of R is I - k k^T", A1, I3 - k * k.T, eq=2)
    prove("sin part of R is [k]x", A2, skew(k), eq=2)
    R2 = sp.cos(theta) * I3 + (1 - sp.cos(theta)) * k * k.T + sp.sin(theta) * skew(k)
    L.step(2, "$R = \\partial v_{rot}/\\partial v$ split into constant, $\\cos\\theta$ and "
              "$\\sin\\theta$ parts: $k k^T$, $I - k k^T$, $[k]_\\times$, which is eq. (2)",
           "R = \\cos\\theta\\, I + (1-\\cos\\theta)\\, k k^T + \\sin\\theta\\, [k]_\\times")
    return {"v_rot": v_rot, "R": R2}


def algebraic():
    L.section("Rodrigues' formula from the exponential map (seed I.B, eq. 12-22)",
              "Unit axis $\\omega$, $W = \\omega^\\wedge$. Powers of $W$ are computed and reduced "
              "modulo $\\omega^T\\omega = 1$; the Maclaurin series is summed by SymPy.")
    w = vec("omega")
    unit = [w.dot(w) - 1]
    W = skew(w)
    W2 = (W * W).applyfunc(sp.expand)
    prove("W^2 = -I + w w^T", W2, -I3 + w * w.T, eq=16, constraints=unit, gens=w)
    prove("W^3 = -W", W2 * W, -W, eq=19, constraints=unit, gens=w)
    L.step(16, "Square of the skew matrix, computed; proven equal to $-I + \\omega\\omega^T$ "
               "modulo $\\omega^T\\omega = 1$ (not $-I + \\omega^\\wedge\\omega^{\\wedge T}$ as the seed writes)",
           W2, "W^2")
    L.step(19, "Cube, computed; proven equal to $-W$ modulo $\\omega^T\\omega=1$",
           (W2 * W).applyfunc(sp.factor), "W^3")
    # closed forms for every power: W^(n+2) = -W^n gives, by induction from n = 1, 2,
    j = sp.Symbol("j", integer=True, nonnegative=True)
    even = lambda m: (-1) ** (m + 1) * W2        # W^(2m), m >= 1
    odd = lambda m: (-1) ** m * W                # W^(2m+1), m >= 0
    for m in range(1, 5):                        # base cases and steps checked explicitly
        prove(f"W^{2*m} closed form", W ** (2 * m), even(m), eq=18, constraints=unit, gens=w)
        prove(f"W^{2*m+1} closed form", W ** (2 * m + 1), odd(m), eq=20, constraints=unit, gens=w)
    # induction step, symbolic in m: W^2 * W^(2m) = W^(2m+2) and W^2 * W^(2m+1) = W^(2m+3)
    mm = sp.Symbol("m", integer=True, positive=True)
    prove("induction step, even powers", (W2 * (-1) ** (mm + 1) * W2).applyfunc(sp.expand),
          (-1) ** (mm + 2) * W2, eq=18, constraints=unit, gens=w)
    prove("induction step, odd powers", (W2 * (-1) ** mm * W).applyfunc(sp.expand),
          (-1) ** (mm + 1) * W, eq=20, constraints=unit, gens=w)
    L.step(18, "Even powers (proven: base case and $W^{n+2} = -W^n$)", "W^{2m} = (-1)^{m+1} W^2,\\ m\\ge 1")
    L.step(20, "Odd powers", "W^{2m+1} = (-1)^{m} W,\\ m \\ge 0")
    c_odd = sp.summation((-1) ** j * theta ** (2 * j + 1) / sp.factorial(2 * j + 1), (j, 0, sp.oo))
    c_even = sp.summation((-1) ** (j + 2) * theta ** (2 * j + 2) / sp.factorial(2 * j + 2), (j, 0, sp.oo))
    c_odd, c_even = sp.simplify(c_odd), sp.simplify(c_even)
    if c_odd != sp.sin(theta) or sp.simplify(c_even - (1 - sp.cos(theta))) != 0:
        raise DerivationError(f"series sums (21): got {c_odd}, {c_even}")
    L.step(21, "Series of the odd powers, summed by SymPy", c_odd,
           "\\sum_{m\\ge0} (-1)^m \\tfrac{\\theta^{2m+1}}{(2m+1)!}")
    L.step(21, "Series of the even powers ($m \\ge 1$)", c_even,
           "\\sum_{m\\ge1} (-1)^{m+1} \\tfrac{\\theta^{2m}}{(2m)!}")
    R21 = I3 + c_odd * W + c_even * W2
    L.step(21, "Hence", "R_\\omega(\\theta) = I + \\sin\\theta\\,W + (1-\\cos\\theta)\\,W^2")
    # independent cross-check: SymPy's matrix exponential about the z axis
    Wz = skew(sp.Matrix([0, 0, 1]))
    prove("exp(theta [e_z]x) equals (21)", sp.simplify((theta * Wz).exp()),
          R21.subs({w[0]: 0, w[1]: 0, w[2]: 1}), eq=14)
    Rgeo = sp.cos(theta) * I3 + (1 - sp.cos(theta)) * w * w.T + sp.sin(theta) * W
    prove("(21) equals (2)", R21, Rgeo, eq=21, constraints=unit, gens=w)
    return {"R": R21}


def rotation_vector():
    L.section("Equivalent rotation vector (seed II, eq. 22-25)",
              "$\\phi = \\theta\\omega$, $\\theta = |\\phi|$, so $W = [\\phi]_\\times/\\theta$.")
    phi = vec("phi")
    th = sp.sqrt(phi.dot(phi))
    P = skew(phi)
    w = phi / th
    R21 = I3 + sp.sin(th) * skew(w) + (1 - sp.cos(th)) * skew(w) ** 2
    R24 = I3 + sp.sin(th) / th * P + (1 - sp.cos(th)) / th**2 * P * P
    prove("(21) with W = [phi]x / theta is (22) = (24)", R21.applyfunc(sp.expand), R24.applyfunc(sp.expand), eq=24)
    L.step(24, "Substituting $W = [\\phi]_\\times/\\theta$",
           "R = I + \\frac{\\sin\\theta}{\\theta}[\\phi]_\\times + \\frac{1-\\cos\\theta}{\\theta^2}[\\phi]_\\times^2")
    eps = sp.Symbol("epsilon", positive=True)
    # R(eps*phi) as a series in eps: the small-angle truncation (25) and its error
    f1 = (sp.sin(t_series) / t_series).series(t_series, 0, 6).removeO()
    f2 = ((1 - sp.cos(t_series)) / t_series**2).series(t_series, 0, 6).removeO()
    Rs = I3 + f1.subs(t_series, eps * th) * eps * P + f2.subs(t_series, eps * th) * eps**2 * P * P
    err = (Rs - (I3 + eps * P)).applyfunc(lambda e: sp.series(sp.expand(e), eps, 0, 3).removeO())
    prove("truncation error of (25) is [phi]x^2/2 + O(theta^3)", err, eps**2 * P * P / 2, eq=25)
    L.step(25, "Series of $R(\\epsilon\\phi) - (I + \\epsilon[\\phi]_\\times)$ in $\\epsilon$: the "
               "small-angle form is first order, its error is second order",
           "R - (I + [\\phi]_\\times) = \\tfrac12 [\\phi]_\\times^2 + O(\\theta^3)")
    series.record(L, prove)
    return {"R": R24}


def group_properties(named_dcms):
    """R^T R = I and det R = 1 for every derived DCM (eq. 12).
    named_dcms: list of (name, R, constraints, gens)."""
    L.section("Group properties (seed eq. 12-13)")
    for name, R, cons, gens in named_dcms:
        prove(f"{name}: R^T R = I", (R.T * R).applyfunc(sp.expand), I3, eq=12, constraints=cons, gens=gens)
        prove(f"{name}: det R = 1", sp.expand(R.det(method="berkowitz")), sp.Integer(1), eq=12,
              constraints=cons, gens=gens)
        L.step(12, f"{name}: $R^TR = I$ and $\\det R = 1$ proven")
    W = skew(vec("a"))
    prove("[a]x is skew-symmetric", W.T, -W, eq=13)
    a, b = vec("a"), vec("b")
    e = sp.symbols("e_i e_j e_k")
    det = sp.Matrix([list(e), list(a), list(b)]).det()
    prove("a x b is the determinant expansion", sp.Matrix([det.coeff(x) for x in e]), a.cross(b), eq=40)
    nb = sp.sqrt(b.dot(b))
    prove("projection (a.b/|b|) b/|b| = (a.b^) b^", (a.dot(b) / nb) * b / nb, a.dot(b / nb) * (b / nb), eq=38)
    prove("a x b is orthogonal to a and b", sp.Matrix([a.dot(a.cross(b)), b.dot(a.cross(b))]), sp.zeros(2, 1), eq=39)
    prove("|a x b|^2 = |a|^2 |b|^2 - (a.b)^2 (so |a x b| = |a||b| sin)", sp.Matrix([a.cross(b).dot(a.cross(b))]),
          sp.Matrix([a.dot(a) * b.dot(b) - a.dot(b) ** 2]), eq=39)
    L.step("38-41", "Appendix: projection, cross product as determinant and as $[a]_\\times b$, "
                    "orthogonality and Lagrange's identity $|a\\times b|^2 = |a|^2|b|^2 - (a\\cdot b)^2$ proven")
    prove("a x b = [a]x b = [b]x^T a", a.cross(b), skew(a) * b, eq=41)
    prove("[b]x^T a = a x b", skew(b).T * a, a.cross(b), eq=41)
