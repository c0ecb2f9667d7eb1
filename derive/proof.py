"""Proving identities and recording the derivation for docs/derivations.md.

`prove` is the only way a derivation asserts something: it decides
lhs - rhs = 0 (optionally modulo polynomial side conditions such as |k| = 1)
with the decision procedure of derive/ideal.py, the one the seed audit uses,
and raises DerivationError, naming the identity, when it does not hold.
"""
from contextlib import contextmanager
from dataclasses import dataclass, field

import sympy as sp

from . import ideal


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


def _is_zero(e, constraints, gens):
    """The ideal-membership decision (derive/ideal.py); expressions outside its
    polynomial class (atan2, sqrt, ...) fall back to SymPy's simplify."""
    e = sp.sympify(e)
    if e == 0:
        return True
    try:
        rem = ideal.normal_forms([e], [ideal.Relation("", g) for g in constraints], gens).remainders[0]
    except ideal.IdealError:
        return sp.simplify(sp.trigsimp(sp.expand_trig(sp.expand(e)))) == 0
    return rem == 0 or sp.simplify(rem) == 0


def prove(name, lhs, rhs, *, eq="-", constraints=(), gens=(), ledger=LEDGER):
    """Raise DerivationError(name) unless lhs == rhs identically.

    Matrices are compared entry by entry.  `constraints` are polynomials g with
    g == 0 (e.g. k0**2 + k1**2 + k2**2 - 1) in the generators `gens`.
    """
    lhs_m = lhs if isinstance(lhs, sp.MatrixBase) else sp.Matrix([lhs])
    rhs_m = rhs if isinstance(rhs, sp.MatrixBase) else sp.Matrix([rhs])
    if lhs_m.shape != rhs_m.shape:
        raise DerivationError(f"identity '{name}' (eq. {eq}): shapes {lhs_m.shape} and {rhs_m.shape} differ")
    obligation = (name, str(eq), list(lhs_m - rhs_m), list(constraints), list(gens))
    if _deferred is None:
        decide(obligation)
    else:
        _deferred.append(obligation)
    ledger.identities.append(Identity(name, str(eq), f"{sp.latex(lhs)} = {sp.latex(rhs)}"))
    return True


def decide(obligation):
    """Raise DerivationError naming the identity unless every entry of lhs - rhs is 0."""
    name, eq, diffs, constraints, gens = obligation
    for idx, d in enumerate(diffs):
        if not _is_zero(d, constraints, gens):
            raise DerivationError(
                f"identity '{name}' (eq. {eq}) does not hold: entry {idx} of lhs - rhs "
                f"simplifies to {sp.simplify(d)}")


def decide_all(obligations):
    """decide() each, in order (the first that fails raises); their number."""
    for ob in obligations:
        decide(ob)
    return len(obligations)


# While deferred (derive/__main__.py), prove() records the identity and queues its
# decision, which then runs in a second process beside the rest of the build: a
# derivation never branches on a proof, it only fails, and the build fails as well,
# naming the identity, before anything is installed.
_deferred = None


def take_deferred():
    """Stop queueing; the queued obligations."""
    global _deferred
    out, _deferred = _deferred or [], None
    return out


@contextmanager
def deferring():
    """with deferring() as pending: prove() inside queues its decisions into `pending`
    (it still checks shapes and records the identity at once)."""
    global _deferred
    pending = _deferred = []
    try:
        yield pending
    finally:
        take_deferred()


@dataclass
class Record:
    """What `recorded(fn)` took out of LEDGER and the proof queue, with fn's value."""
    value: object
    steps: list         # appended to the section open when fn started
    sections: list      # opened by fn
    identities: list
    obligations: list   # queued by fn's prove() calls


def recorded(fn, *args, ledger=LEDGER):
    """fn(*args), its ledger entries and queued proofs taken out into a Record, to be
    `replay`ed where fn runs in the serial order: derive/parallel.py runs it in a child
    process beside work that comes before it, and the parent replays after that work."""
    global _deferred
    n_sec, n_id = len(ledger.sections), len(ledger.identities)
    n_steps = len(ledger.sections[-1].steps) if n_sec else 0
    outer, _deferred = _deferred, []
    try:
        value = fn(*args)
        queued = _deferred
    finally:
        _deferred = outer
    rec = Record(value, ledger.sections[n_sec - 1].steps[n_steps:] if n_sec else [], ledger.sections[n_sec:],
                 ledger.identities[n_id:], queued)
    if n_sec:
        del ledger.sections[n_sec - 1].steps[n_steps:]
    del ledger.sections[n_sec:]
    del ledger.identities[n_id:]
    return rec


def replay(rec, ledger=LEDGER):
    """Add a Record's entries here, as if its fn ran now; its value."""
    if rec.steps:
        ledger.sections[-1].steps.extend(rec.steps)
    ledger.sections.extend(rec.sections)
    ledger.identities.extend(rec.identities)
    if _deferred is not None:
        _deferred.extend(rec.obligations)
    else:
        decide_all(rec.obligations)
    return rec.value
