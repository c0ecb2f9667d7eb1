"""First-order rounding-error bound of evaluating an expression in floating point.

Every operation's result r_i is perturbed to r_i + e_i with |e_i| at most half
an ulp of r_i (+ - * / sqrt: correctly rounded) or LIBM_ULP ulp (sin, cos,
atan, atan2 from libm); literals that are not representable are rounded too,
multiplication by a power of two is exact, and equal subexpressions are
computed once (as after common-subexpression elimination).  The bound is
sum_i |dF/de_i| |e_i|max in ulps of F; the amplification of e_i is
|dF/de_i| |r_i| / |F|, and a form whose every rounding error is amplified at
most CANCELLATION_LIMIT times is called free of cancellation (1 - cos t for
small t amplifies the rounding of cos t by 2/t^2).
"""
from dataclasses import dataclass

import mpmath
import sympy as sp

BITS = {"f64": 53, "f32": 24}
LIBM_ULP = 1                 # sin, cos, atan, atan2 of every target (the C library's own: <= 0.75, elementary.c.j2)
CANCELLATION_LIMIT = 4
LIBM = (sp.sin, sp.cos, sp.tan, sp.atan, sp.atan2, sp.asin, sp.acos)
DPS = 60


def ulp(x, precision):
    """ulp of the `precision` binade that holds x (x != 0)."""
    _, e = mpmath.frexp(mpmath.mpf(x))            # |x| = m 2^e, 1/2 <= m < 1
    return mpmath.ldexp(1, int(e) - BITS[precision])


def half_ulp(x, precision):
    return ulp(x, precision) / 2


def representable(value, precision):
    with mpmath.workdps(DPS):
        exact = mpmath.mpf(sp.N(value, DPS))
    with mpmath.workprec(BITS[precision]):
        return +exact == exact


def _is_power_of_two(c):
    c = abs(sp.Rational(c))
    return c != 0 and (c.p & (c.p - 1)) == 0 and (c.q & (c.q - 1)) == 0


class _Perturbation:
    """expr rewritten with one error symbol per rounded operation."""

    def __init__(self, precision):
        self.precision, self.ops, self.memo = precision, [], {}

    def rounded(self, value, libm=False):
        e = sp.Symbol(f"_e{len(self.ops)}")
        self.ops.append((e, value, libm))
        return value + e

    def product(self, factors):
        acc = factors[0]
        for f in factors[1:]:
            acc = self.rounded(acc * f)
        return acc

    def walk(self, x):
        if x not in self.memo:
            self.memo[x] = self._walk(x)
        return self.memo[x]

    def _walk(self, x):
        if x.is_Symbol:
            return x
        if x.is_Number or x.is_NumberSymbol:
            return x if representable(x, self.precision) else self.rounded(x)
        if x.is_Add:
            args = [self.walk(a) for a in x.args]
            acc = args[0]
            for a in args[1:]:
                acc = self.rounded(acc + a)
            return acc
        if x.is_Mul:
            return self._mul(x)
        if x.is_Pow:
            return self._pow(self.walk(x.base), x.exp)
        if isinstance(x, LIBM):
            return self.rounded(x.func(*[self.walk(a) for a in x.args]), libm=True)
        raise NotImplementedError(f"rounding model of {x.func}")

    def _mul(self, x):
        coeff, rest = x.as_coeff_Mul()
        num, den = [], []
        for f in sp.Mul.make_args(rest):
            if f.is_Pow and f.exp.is_Rational and f.exp < 0:
                den.append(self.walk(sp.Pow(f.base, -f.exp)))
            else:
                num.append(self.walk(f))
        if not _is_power_of_two(coeff):
            num.insert(0, self.walk(sp.Abs(coeff)))
        out = self.product(num) if num else sp.Integer(1)
        if den:
            out = self.rounded(out / self.product(den))
        return coeff * out if _is_power_of_two(coeff) else (out if coeff > 0 else -out)

    def _pow(self, b, exp):
        if exp == sp.Rational(1, 2):
            return self.rounded(sp.sqrt(b))
        if exp.is_Integer and exp > 0:
            return self.product([b] * int(exp))
        if exp.is_Rational and exp < 0:
            return self.rounded(1 / self._pow(b, -exp))
        if exp.is_Rational and exp.q == 2:
            return self._pow(self.rounded(sp.sqrt(b)), sp.Integer(exp.p))
        raise NotImplementedError(f"rounding model of x**{exp}")


@dataclass(frozen=True)
class RoundingBound:
    ulps: float            # first-order bound on |computed - exact|, in ulps of the value
    amplification: float   # largest relative amplification of one rounding error


class RoundingModel:
    """Bound of `expr` (in the one symbol `var`) evaluated in `precision`."""

    def __init__(self, expr, var, precision):
        self.expr, self.var, self.precision = expr, var, precision
        pert = _Perturbation(precision)
        perturbed = pert.walk(expr)
        zero = {e: 0 for e, _, _ in pert.ops}
        self.terms = [(sp.lambdify(var, sp.diff(perturbed, e).subs(zero), "mpmath"),
                       sp.lambdify(var, value.subs(zero), "mpmath"), libm)
                      for e, value, libm in pert.ops]
        self.f = sp.lambdify(var, expr, "mpmath")

    def at(self, x):
        with mpmath.workdps(DPS):
            x = mpmath.mpf(x)                      # floats convert exactly
            f = self.f(x)
            total, amp = mpmath.mpf(0), mpmath.mpf(0)
            for grad, value, libm in self.terms:
                g, r = abs(grad(x)), abs(value(x))
                total += g * half_ulp(r, self.precision) * (2 * LIBM_ULP if libm else 1)
                amp = max(amp, g * r / abs(f))
            return RoundingBound(float(total / ulp(f, self.precision)), float(amp))

    def worst(self, points):
        bounds = [self.at(x) for x in points]
        return RoundingBound(max(b.ulps for b in bounds), max(b.amplification for b in bounds))
