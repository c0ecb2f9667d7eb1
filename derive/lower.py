"""Lowering: a registered Kernel -> a small target-independent program
(common-subexpression-eliminated assignments, if/else chains, calls) for one
precision.  Every emitter prints this; the op counter counts it.

Program  = list of statements
Assign(target, expr)                      target = expr
Select(targets, arms)                     if/else-if/else; each Arm has its own
                                          body (CSE'd Assigns), the values of the
                                          targets, and the CasADi `safe` map
CallK(kernel, args, targets)              call another generated function
The program ends with `outputs`: output name -> list of expressions.
A threshold compared in a condition (a switch point) stays a named symbol
(the kernel's THR_... Symbol); `constants` maps each to its value at the
program's precision, and every target prints it as a named constant
(derive/emit_common.py constant_base).  Elsewhere (a scale factor) it is a
number, folded into the literals it multiplies.

`lower_all` lowers every kernel once per precision; the pipeline hands that
mapping to every target and to the op counter (derive/emit_common.py).
"""
from dataclasses import dataclass, field

import sympy as sp

from .registry import PRECISIONS, Call, Cases, Let


@dataclass(frozen=True)
class Assign:
    target: sp.Symbol
    expr: sp.Expr


@dataclass(frozen=True)
class Arm:
    cond: object
    body: tuple
    values: tuple
    safe: tuple
    label: str
    rare: bool = False     # registry.Branch.rare
    nan: bool = False      # left out of the extension's twin (derive/emit_ext.py): NaN where taken


@dataclass(frozen=True)
class Select:
    targets: tuple
    arms: tuple
    casadi_arms: tuple = ()


@dataclass(frozen=True)
class CallK:
    kernel: str
    args: tuple
    targets: tuple


@dataclass
class Program:
    name: str
    stmts: list
    outputs: dict
    precision: str = "f64"
    constants: dict = field(default_factory=dict)   # threshold Symbol -> float at `precision`


class _Names:
    """Fresh, stable CSE temporaries per kernel: zt0, zt1, ... (named to sort
    after every kernel symbol: SymPy's cse result depends on argument order)."""

    def __init__(self):
        self.n = 0

    def __iter__(self):
        return self

    def __next__(self):
        s = sp.Symbol(f"zt{self.n}", real=True)
        self.n += 1
        return s


def _toposort(repl):
    """Order (symbol, expr) pairs so each comes after the temporaries it uses."""
    pending, done, out = list(repl), set(), []
    temps = {s for s, _ in repl}
    while pending:
        for i, (s, e) in enumerate(pending):
            if not (e.free_symbols & temps) - done:
                out.append(pending.pop(i))
                done.add(s)
                break
        else:
            raise RuntimeError("cyclic CSE replacements")
    return out


def _cse(exprs, names):
    """CSE over a list of expressions -> (assigns, reduced expressions).
    SymPy's cse can miss a product shared by two sums that also share another
    term; re-running it on its own output until nothing changes finds those."""
    if not exprs:
        return [], []
    repl, reduced = sp.cse(list(exprs), symbols=names, order="canonical")
    while True:
        n = len(repl)
        more, red2 = sp.cse([e for _, e in repl] + list(reduced), symbols=names,
                            order="canonical")
        if not more:
            break
        repl = _toposort(more + [(s, e) for (s, _), e in zip(repl, red2[:n])])
        reduced = red2[n:]
    return [Assign(s, e) for s, e in repl], list(reduced)


def _straight(targets, exprs, names):
    """CSE over consecutive Lets; a temporary that uses an earlier Let's target
    is placed after it (dependency order; otherwise temporaries come first)."""
    assigns, reduced = _cse(exprs, names)
    pairs = [(a.target, a.expr) for a in assigns] + list(zip(targets, reduced))
    return [Assign(t, e) for t, e in _toposort(pairs)]


def lower(kernel, precision):
    """Lower `kernel` for precision 'f64' or 'f32' (switch points stay symbols,
    their values in Program.constants; other thresholds become numbers)."""
    thr = {s: sp.Float(v[precision], 17) for s, v in kernel.thresholds.items()}
    sub = lambda e: sp.sympify(e).xreplace(thr)
    constants = {}

    def named(cond):
        cond = sp.sympify(cond)
        constants.update({s: float(thr[s]) for s in sorted(cond.free_symbols & set(thr), key=str)})
        return cond
    names = _Names()
    stmts, pend_t, pend_e = [], [], []

    def flush():
        if pend_t:
            stmts.extend(_straight(pend_t, pend_e, names))
            pend_t.clear()
            pend_e.clear()

    for st in kernel.steps:
        if isinstance(st, Let):
            pend_t.extend(st.targets)
            pend_e.extend(sub(e) for e in st.exprs)
            continue
        flush()
        if isinstance(st, Call):
            stmts.append(CallK(st.kernel, tuple(sub(a) for a in st.args), st.targets))
        elif isinstance(st, Cases):
            arms = []
            for b in st.branches:
                body, vals = _cse([sub(e) for e in b.exprs], names)
                arms.append(Arm(named(b.cond), tuple(body), tuple(vals), b.safe, b.label, b.rare))
            stmts.append(Select(st.targets, tuple(arms), st.casadi_arms))
    flush()
    flat = [sub(e) for a in kernel.outputs for e in kernel.results[a.name]]
    assigns, reduced = _cse(flat, names)
    stmts.extend(assigns)
    outputs, i = {}, 0
    for a in kernel.outputs:
        outputs[a.name] = reduced[i:i + a.size]
        i += a.size
    return Program(kernel.name, stmts, outputs, precision, constants)


def _values_used(kernel):
    """Do threshold values enter the kernel's expressions (not only its conditions)?"""
    thr = set(kernel.thresholds)
    if not thr:
        return False
    exprs = [e for a in kernel.outputs for e in kernel.results[a.name]]
    for st in kernel.steps:
        if isinstance(st, Let):
            exprs += st.exprs
        elif isinstance(st, Call):
            exprs += st.args
        else:
            exprs += [e for b in st.branches for e in b.exprs]
    return any(thr & sp.sympify(e).free_symbols for e in exprs)


def _at_precision(program, kernel, precision):
    """`program` (lowered at another precision) at `precision`: the same
    statements when threshold values enter only conditions (named symbols)."""
    constants = {s: float(sp.Float(kernel.thresholds[s][precision], 17)) for s in program.constants}
    return Program(program.name, list(program.stmts), dict(program.outputs), precision, constants)


def lower_all(registry, precisions=PRECISIONS):
    """{(kernel name, precision): Program} for every kernel and precision (each
    kernel lowered once when its programs differ only in the switch points'
    values: CSE of the same expressions gives the same program)."""
    out = {}
    for k in registry:
        first = out[(k.name, precisions[0])] = lower(k, precisions[0])
        same = not _values_used(k)
        for p in precisions[1:]:
            out[(k.name, p)] = _at_precision(first, k, p) if same else lower(k, p)
    return out
