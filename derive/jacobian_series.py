"""Taylor arms under differentiation (derive/jacobian.py).

A Taylor arm evaluates a coefficient f(u), u = t^2, by its polynomial P_N(u)
(N terms, derive/series.py) below the switch u_s, where the first omitted term
c_N u^N is at most half an ulp of f.  Its derivative P_N' is the Taylor
polynomial of g = df/du with one term less, and at u_s its truncation N c_N
u^(N-1) is about N / u_s half-ulps of g: far too large.  So the derivative arm
gets its own series of g, derived by SymPy from the closed form (g = f'(t) /
(2 t)), with as many terms as make the truncation at the SAME switch u_s
(both precisions) at most half an ulp of the smallest |g| on [0, u_s]
(checked in mpmath at u_s, u_s / 2, u_s / 16).  The switch point does not
move: above it the closed form's derivative is used; its cancellation for
small u (e.g. (t/2) cos(t/2) - sin(t/2)) multiplies factors of size u in
every Jacobian entry it enters, so relative to the row scale it stays at the
rounding level (measured in tests/test_jacobians.py).

Recognition: a sub-expression of a Cases arm of the Horner shape c0 + x (...)
equal (after expansion) to coef.poly(x) for a SafeCoefficient made anywhere
(series.KNOWN) is replaced by `Taylor(x)` of that coefficient before
differentiating; its derivative is `TaylorDerivative(x)`; afterwards the two
become P_N(x) and the derived series of g.
"""
from functools import lru_cache
import mpmath
import sympy as sp

from .parallel import table
from .proof import DerivationError
from .rounding import BITS, half_ulp
from .series import DPS, KNOWN, _even_coeffs, t

MAX_TERMS = 24   # beyond the primal series


def _horner(coeffs, x):
    acc = sp.Integer(0)
    for c in reversed(coeffs):
        acc = acc * x + c
    return acc


@lru_cache(maxsize=None)
def derivative_coeffs(name):
    """Coefficients of the Taylor polynomial of g = df/du (u = t^2) of the
    SafeCoefficient `name`, enough terms for half an ulp at its switch points:
    k c_k from SymPy's series of f (termwise derivative of the Maclaurin series)."""
    coef = KNOWN[name]
    g_mp = sp.lambdify(t, sp.diff(coef.closed, t) / (2 * t), "mpmath")
    start, extra = len(coef.coeffs) - 1, 4
    while extra <= MAX_TERMS:
        c = _even_coeffs(coef.closed, start + extra + 1)
        for n in range(start, start + extra + 1):
            cs = [k * c[k] for k in range(1, n + 1)]
            p_mp = sp.lambdify(t, _horner(cs, t**2), "mpmath")
            if all(_fits(g_mp, p_mp, coef.thresholds[p], p) for p in BITS):
                return tuple(cs)
        extra *= 2
    raise DerivationError(f"d/du {name}: no series of up to {MAX_TERMS} more terms reaches half an ulp at the switch")


def _fits(g_mp, p_mp, u_s, precision):
    with mpmath.workdps(DPS):
        vals = {x: g_mp(mpmath.sqrt(mpmath.mpf(x))) for x in (u_s, u_s / 2, u_s / 16)}
        g0 = min(abs(v) for v in vals.values())
        return all(abs(v - p_mp(mpmath.sqrt(mpmath.mpf(x)))) <= half_ulp(g0, precision) for x, v in vals.items())


def _classes(name):
    """sympy Function classes Taylor / TaylorDerivative for one coefficient."""
    if name not in _CLASSES:
        deriv = type(f"dTaylor{len(_CLASSES)}", (sp.Function,), {"nargs": 1})
        taylor = type(f"Taylor{len(_CLASSES)}", (sp.Function,),
                      {"nargs": 1, "fdiff": lambda self, argindex=1: deriv(self.args[0])})
        _CLASSES[name] = (taylor, deriv)
    return _CLASSES[name]


_CLASSES = table("Taylor classes", {}, carried=False)   # classes made at run time: they do not pickle


def _argument(add):
    """x of a Horner form c0 + x (c1 + ...): the non-sum factors of the second
    term (None when the sum is not of that shape)."""
    terms = add.as_coeff_Add()[1]
    if not isinstance(terms, sp.Mul):
        return None
    sums = [f for f in terms.args if isinstance(f, sp.Add)]
    if len(sums) != 1:
        return None
    return sp.Mul(*[f for f in terms.args if f is not sums[0]])


def mark(expr):
    """expr with every recognised Taylor polynomial replaced by its marker."""
    if not isinstance(expr, sp.Basic) or not expr.args:
        return expr
    if isinstance(expr, sp.Add):
        const = expr.as_coeff_Add()[0]
        x = _argument(expr)
        for name, coef in sorted(KNOWN.items()):
            if x is not None and const == coef.coeffs[0] and sp.expand(coef.poly(x) - expr) == 0:
                return _classes(name)[0](mark(x))
    return expr.func(*[mark(a) for a in expr.args])


def unmark(expr):
    """Markers -> the coefficient's polynomial and the derived series of g."""
    for name, (taylor, deriv) in _CLASSES.items():
        if expr.has(taylor) or expr.has(deriv):
            coef = KNOWN[name]
            expr = expr.replace(taylor, lambda x, c=coef: c.poly(x))
            expr = expr.replace(deriv, lambda x, n=name: _horner(derivative_coeffs(n), x))
    return expr


def table():
    """Markdown table of the derivative series derived so far (docs/derivations.md)."""
    rows = []
    for name in sorted(_CLASSES):
        coef, cs = KNOWN[name], derivative_coeffs(name)
        rows.append(f"| ${sp.latex(coef.closed)}$ | {len(coef.coeffs) - 1} | {len(coef.coeffs) - 2} | {len(cs)} | "
                    f"${sp.latex(_horner(cs[:3], sp.Symbol('u')))} + \\ldots$ | "
                    f"{coef.thresholds['f64']:.3g} | {coef.thresholds['f32']:.3g} |")
    return ("| $f$ | terms of $f$ | terms of $P_N'$ | terms of $g = df/du$ used | $g$ (first terms) | "
            "switch $u$, f64 | switch $u$, f32 |\n|---|---|---|---|---|---|---|\n" + "\n".join(rows))
