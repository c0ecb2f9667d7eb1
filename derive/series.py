"""Safe evaluation of coefficient functions that look singular at 0.

For an even function f(t) (sin t / t, (1 - cos t)/t^2, sin(t/2)/t, ...) we
take its Maclaurin series in t^2 with SymPy, keep N terms, and compute the
switch point below which the first omitted term is under half an ulp of f(0)
in the target precision.  Below the threshold the polynomial is used, above
it the closed form (which is then free of 0/0 and of cancellation).
"""
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

# half an ulp of 1.0, relative: 2^-53 (double) and 2^-24 (float)
HALF_ULP = {"f64": sp.Rational(1, 2**53), "f32": sp.Rational(1, 2**24)}
N_TERMS = 3   # keep t^0, t^2, t^4: exact first and second derivatives at 0

t = sp.Symbol("t", positive=True)
u = sp.Symbol("u", nonnegative=True)   # u = t^2


@dataclass(frozen=True)
class SafeCoefficient:
    name: str
    closed: sp.Expr          # f(t)
    coeffs: tuple            # c_0 .. c_N  (c_N is the first omitted term)
    thresholds: dict         # precision -> threshold on u = t^2 (float)

    def poly(self, x2):
        """Taylor polynomial in x2 = t^2 (Horner form, N terms)."""
        acc = sp.Integer(0)
        for c in reversed(self.coeffs[:-1]):
            acc = acc * x2 + c
        return acc

    def closed_in(self, x2):
        return self.closed.subs(t, sp.sqrt(x2))

    def truncation(self):
        """Leading truncation term c_N t^(2N)."""
        return self.coeffs[-1] * t ** (2 * (len(self.coeffs) - 1))


def _even_coeffs(f, n):
    ser = sp.series(f, t, 0, 2 * n + 2).removeO()
    coeffs = [sp.nsimplify(ser.coeff(t, 2 * i)) for i in range(n + 1)]
    odd = [ser.coeff(t, 2 * i + 1) for i in range(n + 1)]
    if any(c != 0 for c in odd):
        raise ValueError(f"{f} is not even in t")
    return coeffs


def switch_threshold(coeffs, precision):
    """Largest u = t^2 with |c_N| u^N <= half_ulp * |c_0|, rounded down to
    3 significant digits (stable text in generated code)."""
    n = len(coeffs) - 1
    bound = HALF_ULP[precision] * abs(coeffs[0]) / abs(coeffs[-1])
    u_max = float(bound) ** (1.0 / n)
    digits = f"{u_max:.2e}"
    mant, exp = digits.split("e")
    val = Fraction(mant) * Fraction(10) ** int(exp)
    if float(val) > u_max:
        val -= Fraction(1, 100) * Fraction(10) ** int(exp)
    out = float(val)
    assert abs(coeffs[-1]) * out ** n <= float(bound) * (1 + 1e-12)
    return out


def safe_coefficient(name, closed, n_terms=N_TERMS):
    coeffs = tuple(_even_coeffs(closed, n_terms))
    ths = {p: switch_threshold(coeffs, p) for p in HALF_ULP}
    return SafeCoefficient(name, closed, coeffs, ths)


# The coefficient functions the kernels need (t = rotation angle).
SINC = safe_coefficient("sin(t)/t", sp.sin(t) / t)
COSC = safe_coefficient("(1-cos(t))/t^2", (1 - sp.cos(t)) / t**2)
HALF_SINC = safe_coefficient("sin(t/2)/t", sp.sin(t / 2) / t)
HALF_COS = safe_coefficient("cos(t/2)", sp.cos(t / 2))
ATANC = safe_coefficient("atan(t)/t", sp.atan(t) / t)
ALL = (SINC, COSC, HALF_SINC, HALF_COS, ATANC)
