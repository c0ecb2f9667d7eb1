"""SymPy printers of the NumPy emitter (derive/emit_numpy.py): one per kind of
flat implementation.

* ArrayPrinter: (n,) float64 arrays (np.sin, np.arctan2, ...);
* Float32ArrayPrinter: (n,) float32 arrays, atan2 and friends in double,
  rounded once;
* ScalarPrinter: Python floats (math.sin, ...);
* Float32ScalarPrinter: np.float32 scalars, literals as float32 constants
  `_K_...`, `math` results rounded once by `_f32(...)`.

All print float literals as repr(float), x**2 as x*x and comparisons infix.
"""
import io
import tokenize

import sympy as sp
from sympy.printing.numpy import NumPyPrinter
from sympy.printing.precedence import PRECEDENCE
from sympy.printing.pycode import PythonCodePrinter

from .emit_common import OrderedTerms


class _Numbers(OrderedTerms):
    """Shared by the printers: float literals, x**2 as x*x, infix comparisons,
    thresholds by their module constant names (`constants`: Symbol -> name)."""
    double_as_add = False
    sqrt = "sqrt"
    constants = {}

    def _print_Symbol(self, e):
        return self.constants.get(e) or super()._print_Symbol(e)

    def _sqrt(self, arg):
        return f"{self.sqrt}({arg})"

    def _one(self):
        return "1"

    def _print_Rational(self, e):
        return repr(float(e))

    _print_Half = _print_Rational

    def _print_Integer(self, e):
        return str(int(e))

    def _print_Float(self, e):
        return repr(float(e))

    def _print_NumberSymbol(self, e):
        return repr(float(e))

    _print_Pi = _print_NumberSymbol

    def _print_Pow(self, e, rational=False):
        base, ex = e.base, e.exp
        if ex == sp.S.Half:
            return self._sqrt(self._print(base))
        if ex == -sp.S.Half:
            return f"({self._one()}/{self._sqrt(self._print(base))})"
        if ex.is_Integer and 1 <= abs(ex) <= 4:
            b = self.parenthesize(base, PRECEDENCE["Mul"], strict=True)
            p = "*".join([b] * abs(int(ex)))
            return f"({p})" if ex > 0 else f"({self._one()}/({p}))"
        return super()._print_Pow(e, rational=rational)

    def _print_Relational(self, e):
        return f"({self._print(e.lhs)} {e.rel_op} {self._print(e.rhs)})"

    def _print_Mul(self, e):
        if self.double_as_add and len(e.args) == 2 and e.args[0] == 2:
            s = self.parenthesize(e.args[1], PRECEDENCE["Add"], strict=True)
            return f"({s} + {s})"
        return super()._print_Mul(e)


class ArrayPrinter(_Numbers, NumPyPrinter):
    """SymPy -> NumPy source over (n,) arrays (np.sin, np.arctan2, ...)."""
    sqrt = "np.sqrt"

    def _module_format(self, fqn, register=True):
        return "np." + fqn[len("numpy."):] if fqn.startswith("numpy.") else fqn

    def _print_And(self, e):
        return " & ".join(self._print(a) for a in e.args)

    def _print_Or(self, e):
        return "(" + " | ".join(self._print(a) for a in e.args) + ")"

    def _print_Not(self, e):
        return f"(~{self._print(e.args[0])})"

    def _print_Abs(self, e):
        return f"np.abs({self._print(e.args[0])})"

    def _print_Max(self, e):
        out = self._print(e.args[-1])
        for a in reversed(e.args[:-1]):
            out = f"np.maximum({self._print(a)}, {out})"
        return out


ANGLE_FUNCTIONS = {"atan2", "atan", "asin", "acos"}     # results compared with -pi (the wrap)


class Float32ArrayPrinter(ArrayPrinter):
    """ArrayPrinter for float32 columns: inverse trigonometric functions are
    evaluated in double and rounded once (np.arctan2(y, x, dtype=_F64).astype(_F32)),
    as a correctly rounded atan2f gives; NumPy's own float32 atan2 can be an ulp
    off (and differs between CPUs), which moves an angle across the -pi wrap.
    sin and cos stay float32 loops (no branch follows them; double costs 30x)."""

    def _print(self, expr, **kwargs):
        text = super()._print(expr, **kwargs)
        if isinstance(expr, sp.Function) and type(expr).__name__ in ANGLE_FUNCTIONS:
            assert text.endswith(")"), text
            return f"{text[:-1]}, dtype=_F64).astype(_F32)"
        return text


class ScalarPrinter(_Numbers, PythonCodePrinter):
    """SymPy -> Python source over floats (math.sin, math.atan2, ...)."""
    sqrt = "math.sqrt"


def const_name(value):
    """Module-level name of the float32 constant of a literal: _K_m3_14159..."""
    text = repr(float(value)).replace("-", "m").replace("+", "p").replace(".", "_")
    return "_K_" + text


class Float32ScalarPrinter(ScalarPrinter):
    """SymPy -> Python source over np.float32 scalars: literals become the float32
    constants `_K_...` (recorded in `consts`, literal -> name), `math` calls and
    square roots are rounded once to float32 by `_f32(...)`; the arithmetic
    between np.float32 scalars is float32 arithmetic in every NumPy version."""

    def __init__(self, consts):
        super().__init__()
        self.consts = consts

    def _number(self, e):
        value = float(e)
        self.consts[repr(value)] = const_name(value)
        return const_name(value)

    _print_Rational = _print_Half = _print_Integer = _print_Float = _number
    _print_Zero = _print_One = _print_NegativeOne = _number
    _print_NumberSymbol = _print_Pi = _print_Exp1 = _number

    def _one(self):
        return self._number(sp.S.One)

    def _sqrt(self, arg):
        return f"_f32(math.sqrt({arg}))"

    def _print(self, expr, **kwargs):
        text = super()._print(expr, **kwargs)
        return f"_f32({text})" if isinstance(expr, sp.Function) else text


def check_float32_source(name, text):
    """A py32 implementation may hold no bare number (it would promote to float64
    under NumPy 1.x value-based casting): every literal is a _K_ constant."""
    toks = tokenize.generate_tokens(io.StringIO(text).readline)
    bare = [t.string for t in toks if t.type == tokenize.NUMBER]
    if bare:
        raise ValueError(f"{name}: bare literals {bare} in a float32 scalar implementation")


_FOLDED = {}


def fold(e):
    """Constants -> float literals: pi/2, 2*pi, 1/384 each become one Float
    (exponents stay exact, so x**(1/2) still prints as sqrt).  Memoised: each
    expression is printed by four printers, mostly in both precisions."""
    e = sp.sympify(e)
    out = _FOLDED.get(e)
    if out is None:
        out = _FOLDED[e] = _fold(e)
    return out


def _fold(e):
    if isinstance(e, sp.Expr) and e.is_number:
        return e if e.is_Integer or e is sp.nan else sp.Float(e.evalf(30), 30)
    if isinstance(e, sp.Pow):
        return sp.Pow(fold(e.base), e.exp)
    if not e.args:
        return e
    return e.func(*[fold(a) for a in e.args])
