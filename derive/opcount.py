"""Operation counts of a lowered Program, counted exactly as the C emitter
prints it (derive/emit_c.py builds its expressions from the same `c_sum` /
`c_product` forms below, and tests/test_c.py re-counts the printed text).

The printed form of an expression:
* a sum: terms in SymPy order, positive ones first; n terms = n - 1 additions
  (binary + or -); a leading negative term is a unary minus unless it is a
  number or has a numeric coefficient other than -1 (then the literal is negative);
* a product: coefficient literal (if not 1), the factors, then "/" and the
  denominator; k numerator factors = k - 1 multiplications, a denominator of
  m factors = m - 1 multiplications + 1 division; x**n contributes n factors,
  x**-n n denominator factors, x**(1/2) = sqrt(x), x**(-1/2) = 1/sqrt(x);
  coefficient -1 is a negation, not a multiplication;
* with `double_as_add`, 2*s (the integer 2 times one symbol) prints as (s + s):
  one addition;
* numeric subexpressions (pi/2, 2*pi) are literals: no operations.

Select: every if / else-if condition is a branch; the worst case takes, per
operation kind, the maximum over the arms of (conditions evaluated to reach
the arm + its body), so it bounds every path.  CallK: one call plus the
callee's counts (of the same precision).
"""
from collections import Counter
from dataclasses import dataclass

import sympy as sp

from .emit_common import ProgramWalker, ordered_terms
from .lower import lower

KEYS = ("mul", "add", "neg", "div", "sqrt", "trans", "cmp", "branch", "call", "abs")
MEANING = {"mul": "multiplications", "add": "additions and subtractions (binary + -)",
           "neg": "negations (unary -)", "div": "divisions", "sqrt": "square roots",
           "trans": "transcendental calls (sin, cos, atan2, ...)", "cmp": "comparisons in conditions",
           "branch": "if / else-if conditions", "call": "calls of other generated functions",
           "abs": "absolute values (fabs)"}
TRANSCENDENTAL = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log"}
RELATIONS = (sp.StrictLessThan, sp.LessThan, sp.StrictGreaterThan, sp.GreaterThan)


def is_literal(e):
    """A numeric subexpression: printed as one literal."""
    return bool(getattr(e, "is_number", False)) and not isinstance(e, sp.logic.boolalg.BooleanAtom)


def is_negative(term):
    """Sign of a sum's term as printed (numeric value or coefficient)."""
    if is_literal(term):
        return bool(term < 0)
    return bool(term.as_coeff_Mul()[0] < 0)


@dataclass(frozen=True)
class Sum:
    lead: sp.Expr        # printed as is (may carry its own sign)
    rest: tuple          # ((sign '+'/'-', term printed positive), ...)


def c_sum(expr):
    """The printed order of a sum: first term, then (+/-, |term|) pairs."""
    terms = list(ordered_terms(expr))
    pos = [t for t in terms if not is_negative(t)]
    neg = [t for t in terms if is_negative(t)]
    if not pos:
        nums = [t for t in neg if is_literal(t)]
        if nums:                      # -1.0 - x: a negative literal leads
            neg.remove(nums[0])
            neg.insert(0, nums[0])
        lead, rest = neg[0], [("-", -t) for t in neg[1:]]
    else:
        lead, rest = pos[0], [("+", t) for t in pos[1:]] + [("-", -t) for t in neg]
    return Sum(lead, tuple(rest))


@dataclass(frozen=True)
class Product:
    coeff: sp.Expr       # numeric coefficient (sympy number, maybe symbolic like 2*pi)
    num: tuple           # numerator factors (powers expanded)
    den: tuple           # denominator factors
    doubled: bool = False   # printed as (s + s)


def c_product(expr, double_as_add=False):
    """Numerator / denominator split of a product or power as printed."""
    coeff, num, den = sp.Integer(1), [], []
    for f in (expr.args if isinstance(expr, sp.Mul) else (expr,)):
        if is_literal(f):
            coeff *= f
        elif isinstance(f, sp.Pow) and f.exp.is_Integer:
            n = int(f.exp)
            (num if n > 0 else den).extend([f.base] * abs(n))
        elif isinstance(f, sp.Pow) and f.exp == sp.Rational(-1, 2):
            den.append(sp.sqrt(f.base))
        elif isinstance(f, sp.Pow) and f.exp != sp.S.Half:
            raise ValueError(f"power {f} has no pow()-free C form")
        else:
            num.append(f)
    doubled = (double_as_add and coeff == 2 and coeff.is_Integer and len(num) == 1 and not den
               and isinstance(num[0], sp.Symbol))
    return Product(coeff, tuple(num), tuple(den), doubled)


def count_expr(expr, double_as_add=False):
    """Operations of one expression (or condition) as printed."""
    c = Counter()
    _count(sp.sympify(expr), double_as_add, c)
    return c


def _count(e, daa, c):
    if is_literal(e) or isinstance(e, (sp.Symbol, sp.logic.boolalg.BooleanAtom)):
        return
    if isinstance(e, sp.Add):
        s = c_sum(e)
        c["add"] += len(s.rest)
        for t in (s.lead, *(t for _, t in s.rest)):
            _count(t, daa, c)
    elif isinstance(e, (sp.Mul, sp.Pow)):
        _count_product(e, daa, c)
    elif isinstance(e, RELATIONS):
        c["cmp"] += 1
        _count(e.lhs, daa, c)
        _count(e.rhs, daa, c)
    elif isinstance(e, (sp.And, sp.Or, sp.Not)):
        for a in e.args:
            _count(a, daa, c)
    elif isinstance(e, sp.Abs):
        c["abs"] += 1
        _count(e.args[0], daa, c)
    elif isinstance(e, sp.Function) and e.func.__name__ in TRANSCENDENTAL:
        c["trans"] += 1
        for a in e.args:
            _count(a, daa, c)
    else:
        raise ValueError(f"no C form for {e!r} ({type(e).__name__})")


def _count_product(e, daa, c):
    p = c_product(e, daa)
    if p.doubled:
        c["add"] += 1
        return
    if isinstance(e, sp.Pow) and e.exp == sp.S.Half:
        c["sqrt"] += 1
        _count(e.base, daa, c)
        return
    coeff = p.coeff
    if coeff == -1 and p.num:
        c["neg"] += 1
    n_num = len(p.num) + (0 if abs(coeff) == 1 or not p.num else 1)
    c["mul"] += max(n_num - 1, 0) + max(len(p.den) - 1, 0)
    c["div"] += 1 if p.den else 0
    for f in (*p.num, *p.den):
        _count(f, daa, c)


def _add(total, part):
    for k, v in part.items():
        total[k] += v


def _count_select(st, daa, worst):
    conds, paths, bodies = Counter(), [], []
    for arm in st.arms:
        if arm.cond is not sp.true:
            _add(conds, count_expr(arm.cond, daa))
            conds["branch"] += 1
        body = Counter()
        for e in (*(a.expr for a in arm.body), *arm.values):
            _add(body, count_expr(e, daa))
        bodies.append(body)
        paths.append(conds + body)
    if not worst:
        return sum(bodies, Counter(conds))
    return Counter({k: max(p[k] for p in paths) for k in KEYS})


class _Counter(ProgramWalker):
    """Sums the operations of a Program's statements (derive/emit_common.py)."""

    def __init__(self, registry, double_as_add, precision, worst, cache, lowered):
        self.reg, self.daa, self.precision, self.worst = registry, double_as_add, precision, worst
        self.cache, self.lowered = cache, lowered
        self.total = Counter()

    def assign(self, st):
        _add(self.total, count_expr(st.expr, self.daa))

    def select(self, st):
        _add(self.total, _count_select(st, self.daa, self.worst))

    def call(self, st):
        self.total["call"] += 1
        for a in st.args:
            _add(self.total, count_expr(a, self.daa))
        if self.worst:
            _add(self.total, callee_count(st.kernel, self.reg, self.precision, self.cache, self.lowered))

    def outputs(self, outputs):
        for exprs in outputs.values():
            for e in exprs:
                _add(self.total, count_expr(e, self.daa))
        return {k: int(self.total[k]) for k in KEYS}


def count(program, registry, double_as_add=False, precision="f64", worst=True, _cache=None, lowered=None):
    """Counts of `program` (a lowered kernel of `registry`).  worst=True: the
    worst-case path with callees included (what opcount.json reports);
    worst=False: every printed operation once, callees excluded (the text of
    the function itself, for the printer cross-check).  `lowered`: the
    pipeline's {(name, precision): Program} (callees are lowered if absent)."""
    cache = {} if _cache is None else _cache
    return _Counter(registry, double_as_add, precision, worst, cache, lowered or {}).walk(program)[1]


def callee_count(name, registry, precision, cache, lowered=None):
    key = (name, precision)
    if key not in cache:
        k = registry[name]
        prog = (lowered or {}).get(key) or lower(k, precision)
        cache[key] = count(prog, registry, k.double_as_add, precision, True, cache, lowered)
    return cache[key]


def count_all(registry, lowered):
    """{name: {precision: worst-case counts}} of every lowered kernel."""
    cache, out = {}, {}
    for (name, p), prog in lowered.items():
        out.setdefault(name, {})[p] = count(prog, registry, registry[name].double_as_add, p, True, cache, lowered)
    return out


def describe(counts):
    """'12 mul, 11 add, 3 neg' (non-zero counts, fixed order)."""
    parts = [f"{counts[k]} {k}" for k in KEYS if counts.get(k)]
    return ", ".join(parts) if parts else "none"
