"""SO(3) Jacobians (issue 12 item 2): Jr, Jl and their inverses, derived.

Jr(phi) = sum_n (-[phi]x)^n / (n+1)!  and  Jl(phi) = sum_n [phi]x^n / (n+1)!,
summed like exp (derive/rodrigues.py): with [phi]x = theta W, the computed
powers of W (W^(2m+1) = odd(m) W, W^(2m) = even(m) W^2) split each series
into I, W and W^2 parts, summed by SymPy.  The inverse is solved for in the
commutative algebra of polynomials in W modulo the computed W^3 = beta W.
Proven: the coefficients are the safe coefficient functions below,
Jl(phi) = Jr(-phi), Jr Jr^-1 = I, Jl Jl^-1 = I, and
d/de exp(phi + e d)|_0 = exp(phi) [Jr(phi) d]x (exp(phi + d) = exp(phi) exp(Jr d) + O(d^2)).

The evaluation forms registered (derive/kernels_so3.py) collect I + a P + b P^2
(P = [phi]x, P^2 = phi phi^T - theta^2 I) as s I + b phi phi^T + a P with
s = 1 - b theta^2 computed as its own coefficient (no cancellation near pi).
"""
from types import SimpleNamespace

import sympy as sp

from . import series
from .matpoly import as_matrix, at
from .proof import LEDGER as L, DerivationError, prove
from .rodrigues import M, PS, WS, exp_series, theta
from .rounding import BITS, CANCELLATION_LIMIT
from .so3 import skew, vec

t = series.t
h = t / 2
# Term counts: the smallest with no cancellation (amplification <= CANCELLATION_LIMIT)
# above the f64 and f32 switch points; tests/test_so3_jacobians.py checks one fewer cancels.
N_TSINC3, N_COTC = 9, 13
TSINC3 = series.safe_coefficient("(t-sin(t))/t^3", (t - sp.sin(t)) / t**3, n_terms=N_TSINC3)
COTC = series.safe_coefficient("(1-(t/2)cot(t/2))/t^2", (1 - h * sp.cos(h) / sp.sin(h)) / t**2,
                               form=(1 - h / sp.tan(h)) / t**2, n_terms=N_COTC)
HALF_COT = series.safe_coefficient("(t/2)cot(t/2)", h * sp.cos(h) / sp.sin(h), form=h / sp.tan(h))
COEFFICIENTS = (TSINC3, COTC, HALF_COT)
CLOSED = {"s": series.SINC, "a": series.COSC, "b": TSINC3, "g": HALF_COT, "c": COTC}

phi = vec("phi")
P = skew(phi)
I3 = sp.eye(3)


def _check_forms():
    for c in COEFFICIENTS:
        if c.form is not None:
            prove(f"{c.name} = {sp.sstr(c.form)} (evaluation form above the switch)", c.form, c.closed)
        for p in BITS:
            if c.bounds(p).amplification > CANCELLATION_LIMIT:
                raise DerivationError(f"{c.name}: evaluation form cancels above the {p} switch")


def _series_jacobian(sign):
    """sum_n (sign theta W)^n / (n+1)! as (1, c_W, c_W2), summed by SymPy."""
    ex = exp_series()
    odd = sp.Sum(sign ** (2 * M + 1) * ex.odd * theta ** (2 * M + 1) / sp.factorial(2 * M + 2), (M, 0, sp.oo))
    even = sp.Sum(ex.even * theta ** (2 * M) / sp.factorial(2 * M + 1), (M, 1, sp.oo))
    return odd, even, sp.simplify(odd.doit()), sp.simplify(even.doit())


def _inverse(cw, cw2, beta):
    """(x, y) with (1 + cw W + cw2 W^2)(1 + x W + y W^2) = 1 modulo W^3 = beta W."""
    x, y = sp.symbols("x y")
    prod = sp.rem(sp.expand((1 + cw * WS + cw2 * WS**2) * (1 + x * WS + y * WS**2)), WS**3 - beta * WS, WS)
    eqs = [sp.expand(prod).coeff(WS, n) - (1 if n == 0 else 0) for n in range(3)]
    sol = sp.solve(eqs[1:], [x, y], dict=True)
    if len(sol) != 1 or sp.simplify(eqs[0].subs(sol[0])) != 0:
        raise DerivationError(f"Jacobian inverse: no unique solution {sol}")
    return sp.simplify(sol[0][x]), sp.simplify(sol[0][y])


def _in_phi(c1, c2):
    """1 + c1 W + c2 W^2 with W = [phi]x / theta, as a polynomial in P and its matrix."""
    poly = 1 + c1 / theta * PS + c2 / theta**2 * PS**2
    return poly, at(poly, PS, P)


def derive():
    """Not cached: every run records its steps and identities in the (reset) ledger."""
    L.section("SO(3) Jacobians (issue 12)",
              "$J_r(\\phi) = \\sum_n (-[\\phi]_\\times)^n/(n+1)!$, $J_l(\\phi) = \\sum_n [\\phi]_\\times^n/(n+1)!$, "
              "summed over the computed powers of $W = [\\phi]_\\times/\\theta$ as for (21); the inverse "
              "solved for modulo $W^3 = -W$.")
    ex = exp_series()
    out = {}
    for name, sign in (("Jr", -1), ("Jl", 1)):
        so, se, c1, c2 = _series_jacobian(sign)
        L.step("-", f"${name}$: series of the odd powers, summed by SymPy", c1, so)
        L.step("-", f"${name}$: series of the even powers", c2, se)
        x, y = _inverse(c1, c2, ex.beta)
        poly, mat = _in_phi(c1, c2)
        ipoly, imat = _in_phi(x, y)
        Pm = sp.MatrixSymbol("[\\phi]_\\times", 3, 3)
        L.step("-", f"${name}$ with $W = [\\phi]_\\times/\\theta$", as_matrix(poly, PS, Pm), sp.MatrixSymbol(f"J_{name[1]}", 3, 3))
        L.step("-", f"${name}^{{-1}}$, solved for", as_matrix(ipoly, PS, Pm), sp.MatrixSymbol(f"J_{name[1]}^{{-1}}", 3, 3))
        out[name], out[name + "_inv"] = (c1 / theta, c2 / theta**2, mat), (x / theta, y / theta**2, imat)
    _prove(out)
    _check_forms()
    return SimpleNamespace(**out)


def _closed(key):
    return CLOSED[key].closed.subs(t, theta)


def _prove(out):
    th2 = [theta**2 - phi.dot(phi)]
    gens = [*phi, theta]
    a, b, c = _closed("a"), _closed("b"), _closed("c")
    prove("Jr: coefficients are -(1-cos t)/t^2 and (t-sin t)/t^3", sp.Matrix(out["Jr"][:2]), sp.Matrix([-a, b]))
    prove("Jl: coefficients are (1-cos t)/t^2 and (t-sin t)/t^3", sp.Matrix(out["Jl"][:2]), sp.Matrix([a, b]))
    prove("Jr^-1: coefficients are 1/2 and (1-(t/2)cot(t/2))/t^2", sp.Matrix(out["Jr_inv"][:2]),
          sp.Matrix([sp.Rational(1, 2), c]))
    prove("Jl^-1: coefficients are -1/2 and (1-(t/2)cot(t/2))/t^2", sp.Matrix(out["Jl_inv"][:2]),
          sp.Matrix([-sp.Rational(1, 2), c]))
    neg = dict(zip(phi, -phi))
    prove("Jl(phi) = Jr(-phi)", out["Jl"][2], out["Jr"][2].xreplace(neg))
    prove("Jl^-1(phi) = Jr^-1(-phi)", out["Jl_inv"][2], out["Jr_inv"][2].xreplace(neg))
    for n in ("Jr", "Jl"):
        prove(f"{n} {n}^-1 = I", (out[n][2] * out[n + "_inv"][2]).applyfunc(sp.expand), I3,
              constraints=th2, gens=gens)
    prove_exp_first_order(out["Jr"][2])
    L.step("-", "Proven: the coefficients are the safe coefficient functions, $J_l(\\phi) = J_r(-\\phi)$, "
                "$J_r J_r^{-1} = J_l J_l^{-1} = I$ (modulo $\\theta^2 = \\phi^T\\phi$), and "
                "$\\frac{d}{d\\epsilon}\\exp(\\phi + \\epsilon\\delta)|_0 = \\exp(\\phi)[J_r(\\phi)\\delta]_\\times$")
    L.step("-", "Switch points of the new coefficient functions (as for (25); term counts the smallest "
                "without cancellation above the switch)", series.switch_table(COEFFICIENTS))
    L.step("-", "Their error bounds at each switch", series.bounds_table(COEFFICIENTS))


def exp_matrix():
    """exp([phi]x) = I + sin t/t P + (1-cos t)/t^2 P^2 from the summed series (21), t a symbol."""
    ex = exp_series()
    return at(1 + ex.c_odd / theta * PS + ex.c_even / theta**2 * PS**2, PS, P)


def prove_exp_first_order(Jr):
    """d/de exp(phi + e d) at e = 0 (chain rule through theta = |phi|) = exp(phi) [Jr d]x."""
    d = vec("delta")
    R = exp_matrix()
    dR = sum((R.diff(phi[i]) * d[i] for i in range(3)), sp.zeros(3, 3)) + R.diff(theta) * phi.dot(d) / theta
    prove("d/de exp(phi + e delta)|0 = exp(phi) [Jr(phi) delta]x", dR, R * skew(Jr * d),
          constraints=[theta**2 - phi.dot(phi)], gens=[*phi, *d, theta])
