"""Safe evaluation of coefficient functions that look singular at 0.

For an even function f(t) (sin t / t, (1 - cos t)/t^2, sin(t/2)/t, ...) we
take its Maclaurin series in t^2 with SymPy and keep N terms.  The switch
point u_s (on u = t^2) is the largest u, rounded down to 3 significant
digits, at which the first omitted term is at most half an ulp OF THE VALUE
(the binade of the smallest |f| on [0, u_s], not that of f(0)); the actual
truncation error there is checked in mpmath.  Below the switch the
polynomial is used; above it an evaluation form of f that is free of
cancellation (derive/rounding.py): the closed form itself when it is, else
an equal form that is (2 sin^2(t/2)/t^2 for (1 - cos t)/t^2, proven equal
during the derivation).  Both bounds per switch (truncation + Horner
rounding below, rounding of the evaluation form above) are tabulated in
docs/derivations.md; a form with cancellation is a DerivationError.
"""
from dataclasses import dataclass, field
from fractions import Fraction

import mpmath
import sympy as sp

from .parallel import table
from .proof import DerivationError
from .registry import threshold
from .rounding import BITS, CANCELLATION_LIMIT, RoundingModel, half_ulp, ulp

N_TERMS = 3   # keep t^0, t^2, t^4: exact first and second derivatives at 0
DPS = 60

t = sp.Symbol("t", positive=True)
u = sp.Symbol("u", nonnegative=True)   # u = t^2


@dataclass(frozen=True)
class SwitchBounds:
    truncation: float      # |f - poly| at the switch, ulps of f
    poly: float            # rounding of the Horner polynomial on [u_s/256, u_s], ulps
    form: float            # rounding of the evaluation form on [u_s, min(1, 256 u_s)], ulps
    amplification: float   # largest amplification of one rounding error in the form
    closed: float          # rounding of the closed form (differs from `form` if it was rejected)
    closed_amplification: float


KNOWN = table("series coefficients", {})   # name -> SafeCoefficient, every one made (derive/jacobian_series.py
#                                             finds their polynomials)


@dataclass(frozen=True)
class SafeCoefficient:
    name: str
    closed: sp.Expr          # f(t), the definition
    coeffs: tuple            # c_0 .. c_N  (c_N is the first omitted term)
    thresholds: dict         # precision -> threshold on u = t^2 (float)
    form: sp.Expr = None     # evaluation form above the switch (None: the closed form)
    _bounds: dict = field(default_factory=dict, compare=False, repr=False)
    _mpmath: dict = field(default_factory=dict, compare=False, repr=False)   # lambdified once

    def __post_init__(self):
        KNOWN[self.name] = self

    def __getstate__(self):     # pickled without its caches (lambdified functions do not pickle)
        return {**self.__dict__, "_bounds": {}, "_mpmath": {}}

    def _mp(self, which):
        """f (closed form in t) or its Taylor polynomial (in u), as an mpmath function."""
        if which not in self._mpmath:
            var, expr = (t, self.closed) if which == "closed" else (u, self.poly(u))
            self._mpmath[which] = sp.lambdify(var, expr, "mpmath")
        return self._mpmath[which]

    @property
    def evaluation_form(self):
        return self.closed if self.form is None else self.form

    def poly(self, x2):
        """Taylor polynomial in x2 = t^2 (Horner form, N terms)."""
        acc = sp.Integer(0)
        for c in reversed(self.coeffs[:-1]):
            acc = acc * x2 + c
        return acc

    def closed_in(self, x2):
        """The evaluation form used above the switch, in x2 = t^2."""
        return self.evaluation_form.subs(t, sp.sqrt(x2))

    def truncation(self):
        """Leading truncation term c_N t^(2N)."""
        return self.coeffs[-1] * t ** (2 * (len(self.coeffs) - 1))

    def value(self, x2):
        """f at u = x2 in mpmath (DPS digits)."""
        with mpmath.workdps(DPS):
            x2 = mpmath.mpf(x2)
            if x2 == 0:
                return mpmath.mpf(sp.N(self.coeffs[0], DPS))
            return self._mp("closed")(mpmath.sqrt(x2))

    def truncation_error(self, x2):
        """|f(x2) - poly(x2)| in mpmath."""
        with mpmath.workdps(DPS):
            p = self._mp("poly")(mpmath.mpf(x2))
            return abs(self.value(x2) - p)

    def bounds(self, precision):
        if precision not in self._bounds:
            self._bounds[precision] = _bounds(self, precision)
        return self._bounds[precision]


def _even_coeffs(f, n):
    ser = sp.series(f, t, 0, 2 * n + 2).removeO()
    coeffs = [sp.nsimplify(ser.coeff(t, 2 * i)) for i in range(n + 1)]
    odd = [ser.coeff(t, 2 * i + 1) for i in range(n + 1)]
    if any(c != 0 for c in odd):
        raise ValueError(f"{f} is not even in t")
    return coeffs


def _round_down(x, digits=3):
    """x rounded down to `digits` significant digits (stable text in generated code)."""
    mant, exp = f"{x:.{digits - 1}e}".split("e")
    val = Fraction(mant) * Fraction(10) ** int(exp)
    if float(val) > x:
        val -= Fraction(1, 10 ** (digits - 1)) * Fraction(10) ** int(exp)
    return float(val)


def switch_threshold(coef, precision):
    """Largest u (3 significant digits) with |c_N| u^N <= half an ulp of every
    value of f on [0, u] (f is monotone there: c_1 != 0)."""
    n, c_n = len(coef.coeffs) - 1, abs(coef.coeffs[-1])
    smallest = abs(coef.value(0))
    for _ in range(4):
        h = half_ulp(smallest, precision)
        with mpmath.workdps(DPS):
            u_s = _round_down(float(mpmath.root(h / mpmath.mpf(sp.N(c_n, DPS)), n)))
        smallest_now = min(abs(coef.value(0)), abs(coef.value(u_s)))
        if half_ulp(smallest_now, precision) == h:
            break
        smallest = smallest_now
    else:
        raise DerivationError(f"switch point of {coef.name} ({precision}) does not settle")
    while coef.truncation_error(u_s) > h:     # a same-sign tail outweighs the first omitted term
        u_s = _round_down(u_s * 0.99)
    for x in (u_s, u_s / 2, u_s / 16):
        if coef.truncation_error(x) > h:
            raise DerivationError(f"{coef.name}: truncation {coef.truncation_error(x)} > half ulp {h} at u = {x}")
    return u_s


def safe_coefficient(name, closed, form=None, n_terms=N_TERMS):
    coef = SafeCoefficient(name, closed, tuple(_even_coeffs(closed, n_terms)), {}, form)
    coef.thresholds.update({p: switch_threshold(coef, p) for p in BITS})
    return coef


def switch(name, variable, *coefs):
    """The registry Threshold below which the Taylor polynomials of `coefs` are
    used together: the smallest of their switch points, on `variable` (= t^2)."""
    fs = " and ".join(c.name for c in coefs)
    return threshold(name, {p: min(c.thresholds[p] for c in coefs) for p in BITS},
                     f"{variable}: first omitted term of {fs} at most half an ulp of the value "
                     "(f64 / f32), 3 digits rounded down (derive/series.py)")


def _grid(lo, hi):
    pts = [lo]
    while pts[-1] * 2 <= hi:
        pts.append(pts[-1] * 2)
    return pts


def _bounds(coef, precision):
    u_s = coef.thresholds[precision]
    trunc = coef.truncation_error(u_s) / ulp(coef.value(u_s), precision)
    below = RoundingModel(coef.poly(u), u, precision).worst(_grid(u_s / 256, u_s))
    above_pts = _grid(u_s, min(1.0, 256 * u_s))
    form = RoundingModel(coef.closed_in(u), u, precision).worst(above_pts)
    closed = form if coef.form is None else \
        RoundingModel(coef.closed.subs(t, sp.sqrt(u)), u, precision).worst(above_pts)
    return SwitchBounds(float(trunc), below.ulps, form.ulps, form.amplification,
                        closed.ulps, closed.amplification)


# The coefficient functions the kernels need (t = rotation angle).
SINC = safe_coefficient("sin(t)/t", sp.sin(t) / t)
COSC = safe_coefficient("(1-cos(t))/t^2", (1 - sp.cos(t)) / t**2, form=2 * sp.sin(t / 2) ** 2 / t**2)
HALF_SINC = safe_coefficient("sin(t/2)/t", sp.sin(t / 2) / t)
HALF_COS = safe_coefficient("cos(t/2)", sp.cos(t / 2))
ATANC = safe_coefficient("atan(t)/t", sp.atan(t) / t)
ALL = (SINC, COSC, HALF_SINC, HALF_COS, ATANC)


def record(ledger, prove):
    """Prove the evaluation forms, reject any with cancellation, and add the
    switch-point tables to the ledger (seed eq. 25)."""
    for c in ALL:
        if c.form is not None:
            prove(f"{c.name} = {sp.sstr(c.form)} (evaluation form above the switch)", c.form, c.closed, eq=25)
        for p in BITS:
            b = c.bounds(p)
            if b.amplification > CANCELLATION_LIMIT:
                raise DerivationError(f"{c.name}: the evaluation form {c.evaluation_form} amplifies a rounding "
                                      f"error {b.amplification:.3g}x above the {p} switch (cancellation); "
                                      "use an equal form without cancellation")
    ledger.step(25, "Safe evaluation of the coefficient functions: Maclaurin series by SymPy, "
                    "switch where the first omitted term is at most half an ulp of the value "
                    "(of the smallest $|f|$ below the switch), rounded down to 3 digits. `rotvec_to_quat` "
                    "switches $\\cos(\\theta/2)$ and $\\sin(\\theta/2)/\\theta$ together at the smaller of "
                    "their points, `quat_to_rotvec` uses $\\operatorname{atan}(t)/t$ with $t = |v|/w$", _switch_table())
    ledger.step(25, "Error bounds at each switch (first-order rounding analysis, `derive/rounding.py`: "
                    "$+ - \\times / \\sqrt{}$ correctly rounded, libm within 1 ulp; ulps of the value). "
                    "Below: truncation (mpmath) and Horner rounding; above: rounding of the evaluation "
                    f"form and the largest amplification of one rounding error (at most {CANCELLATION_LIMIT}: "
                    "no cancellation). A closed form that cancels is replaced by a proven-equal form "
                    "(last column: the closed form's own bound)", _bounds_table())


def _switch_table():
    return switch_table(ALL)


def _bounds_table():
    return bounds_table(ALL)


def switch_table(coefficients):
    rows = [f"| ${sp.latex(c.closed)}$ | ${sp.latex(c.evaluation_form)}$ | ${sp.latex(c.poly(t**2))}$ | "
            f"${sp.latex(c.truncation())}$ | {c.thresholds['f64']**0.5:.4g} | {c.thresholds['f32']**0.5:.4g} |"
            for c in coefficients]
    return ("| $f(\\theta)$ | evaluated above the switch as | polynomial used below the switch | "
            "first omitted term | switch $\\theta$, f64 | switch $\\theta$, f32 |\n"
            "|---|---|---|---|---|---|\n" + "\n".join(rows))


def bounds_table(coefficients):
    rows = []
    for c in coefficients:
        for p in BITS:
            b = c.bounds(p)
            closed = "(same)" if c.form is None else f"{b.closed:.3g} (amplification {b.closed_amplification:.3g})"
            rows.append(f"| ${sp.latex(c.closed)}$ | {p} | {c.thresholds[p]**0.5:.4g} | {b.truncation:.3f} | "
                        f"{b.poly:.3f} | {b.form:.3f} | {b.amplification:.3g} | {closed} |")
    return ("| $f(\\theta)$ | precision | switch $\\theta$ | truncation below | Horner rounding below | "
            "evaluation form above | amplification above | closed form above |\n"
            "|---|---|---|---|---|---|---|---|\n" + "\n".join(rows))
