"""Proving identities and recording the derivation for docs/derivations.md.

`prove` is the only way a derivation asserts something: it simplifies
lhs - rhs (optionally modulo polynomial side conditions such as |k| = 1 or
c^2 + s^2 = 1, via a Groebner-basis reduction) and raises DerivationError,
naming the identity, when the difference is not identically zero.
"""
from dataclasses import dataclass, field
from functools import lru_cache

import sympy as sp


class DerivationError(RuntimeError):
    """A derivation step or identity check did not hold."""


@dataclass
class Step:
    """One line of the derivation.  A displayed formula is kept as the SymPy
    objects it is rendered from (`lhs`, `rhs`), never as typed LaTeX; `table`
    is a Markdown table of computed values."""
    eq: str            # seed equation label, e.g. "21" or "-"
    text: str
    lhs: object = None
    rhs: object = None
    table: str = ""

    @property
    def latex(self):
        return render(self.lhs, self.rhs)


def _is_sympy(obj):
    return isinstance(obj, (sp.Basic, sp.MatrixBase))


def render(lhs, rhs):
    """LaTeX of `lhs = rhs`; rhs may be a tuple of terms (e.g. a matrix and an O term)."""
    if rhs is None:
        return ""
    terms = rhs if isinstance(rhs, tuple) else (rhs,)
    body = " + ".join(sp.latex(t) for t in terms)
    return f"{sp.latex(lhs)} = {body}" if lhs is not None else body


@dataclass
class Section:
    title: str
    intro: str = ""
    steps: list = field(default_factory=list)


@dataclass
class Identity:
    name: str
    eq: str
    latex: str


class Ledger:
    """Collects sections (for the docs) and proven identities (for the report)."""

    def __init__(self):
        self.reset()

    def reset(self):
        self.sections = []
        self.identities = []

    def section(self, title, intro=""):
        self.sections.append(Section(title, intro))
        return self

    def step(self, eq, text, expr=None, lhs=None):
        """Record a step; `expr` (and `lhs`) must be SymPy objects (a tuple of
        them for a sum of terms), or `expr` a Markdown table string."""
        if isinstance(expr, str):
            if not expr.lstrip().startswith("|"):
                raise TypeError(f"step '{text[:40]}': a displayed formula must be a SymPy object, not LaTeX text")
            self.sections[-1].steps.append(Step(str(eq), text, table=expr))
            return expr
        parts = (expr if isinstance(expr, tuple) else (expr,)) if expr is not None else ()
        if not all(_is_sympy(o) for o in (*parts, *([lhs] if lhs is not None else []))):
            raise TypeError(f"step '{text[:40]}': lhs and expr must be SymPy objects")
        self.sections[-1].steps.append(Step(str(eq), text, lhs, expr))
        return expr


LEDGER = Ledger()


@lru_cache(maxsize=None)
def _basis(constraints, gens):
    return list(sp.groebner(constraints, *gens, order="grevlex").exprs)


def _trig_to_poly(e):
    """Replace sin/cos of rational multiples of each angle symbol by
    polynomials in S = sin(y), C = cos(y) of a common sub-angle y; returns
    (expr, constraints, gens).  None if other functions are present."""
    atoms = e.atoms(sp.sin, sp.cos)
    if not atoms or e.atoms(sp.Function) - atoms:
        return None
    angles = {}
    for f in atoms:
        arg = f.args[0]
        syms = arg.free_symbols
        if len(syms) != 1:
            return None
        a = next(iter(syms))
        coeff = sp.simplify(arg / a)
        if not coeff.is_Rational:
            return None
        angles.setdefault(a, set()).add(coeff.q)
    cons, gens = [], []
    for a, dens in sorted(angles.items(), key=lambda kv: str(kv[0])):
        y = sp.Dummy(f"y_{a}")
        S, C = sp.symbols(f"S_{a} C_{a}", real=True)
        e = e.subs(a, sp.ilcm(1, *dens) * y)
        e = sp.expand_trig(e).subs({sp.sin(y): S, sp.cos(y): C})
        cons.append(S**2 + C**2 - 1)
        gens += [S, C]
    return e, cons, gens


def _is_zero(e, constraints, gens):
    e = sp.sympify(e)
    if e == 0:
        return True
    poly = _trig_to_poly(sp.expand(e))
    if poly is not None:
        e, tc, tg = poly
        constraints, gens = list(constraints) + tc, list(gens) + tg
    if constraints:
        num = sp.expand(sp.numer(sp.together(sp.expand(e))))
        basis = _basis(tuple(constraints), tuple(gens))
        rem = sp.reduced(num, basis, *gens, order="grevlex")[1]
        return sp.simplify(rem) == 0 if rem != 0 else True
    if e.has(sp.sin, sp.cos, sp.tan, sp.atan2, sp.atan, sp.asin, sp.acos):
        e2 = sp.trigsimp(sp.expand_trig(sp.expand(e)))
        if e2 == 0:
            return True
        return sp.simplify(e2) == 0
    return sp.simplify(e) == 0


def prove(name, lhs, rhs, *, eq="-", constraints=(), gens=(), ledger=LEDGER):
    """Raise DerivationError(name) unless lhs == rhs identically.

    Matrices are compared entry by entry.  `constraints` are polynomials g with
    g == 0 (e.g. k0**2 + k1**2 + k2**2 - 1) in the generators `gens`.
    """
    lhs_m = lhs if isinstance(lhs, sp.MatrixBase) else sp.Matrix([lhs])
    rhs_m = rhs if isinstance(rhs, sp.MatrixBase) else sp.Matrix([rhs])
    if lhs_m.shape != rhs_m.shape:
        raise DerivationError(f"identity '{name}' (eq. {eq}): shapes {lhs_m.shape} and {rhs_m.shape} differ")
    for idx, d in enumerate(lhs_m - rhs_m):
        if not _is_zero(d, list(constraints), list(gens)):
            raise DerivationError(
                f"identity '{name}' (eq. {eq}) does not hold: entry {idx} of lhs - rhs "
                f"simplifies to {sp.simplify(d)}")
    ledger.identities.append(Identity(name, str(eq), f"{sp.latex(lhs)} = {sp.latex(rhs)}"))
    return True


def first_failure(lhs, rhs, constraints=(), gens=()):
    """None if lhs == rhs identically, else (index, simplified difference).
    Used by the audit, which reports failures instead of raising."""
    lhs_m = lhs if isinstance(lhs, sp.MatrixBase) else sp.Matrix([lhs])
    rhs_m = rhs if isinstance(rhs, sp.MatrixBase) else sp.Matrix([rhs])
    if lhs_m.shape != rhs_m.shape:
        return ("shape", f"{lhs_m.shape} vs {rhs_m.shape}")
    for idx, d in enumerate(lhs_m - rhs_m):
        if not _is_zero(d, list(constraints), list(gens)):
            return (idx, sp.simplify(d))
    return None
