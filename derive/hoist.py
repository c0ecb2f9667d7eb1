"""Select first, call once: the lowered Programs of the extension's vectorised
twins (attv_*, derive/emit_ext.py).

A vectorised loop computes every arm of a branch and blends the values, so each
arm's atan2 (the library's own, some 40 operations) costs every row.  GCC
merges arms that apply a function the same number of times, but not arms that
differ: the Euler extractions' two gimbal-lock arms take one atan2 each and the
regular arm two (five atan2 per row in all).  There `hoist` rewrites the Select
in stages: the arms first compute the function's arguments (an arm that does
not use it passes a harmless constant), the function runs once on the chosen
arguments, and the arms go on with its value (three atan2 per row; the loop
of quat_to_euler_zyx 53 -> 36 ns per row, float 22.5 -> 15.4).  A stage takes
only calls whose arguments need no other such call; the next stage takes the
calls that needed them.

What stays as it is, measured slower merged (bench/ufunc_bound.py loops, 10^5
rows): a Select whose arms that use the function all use it equally often
(the conditions are then evaluated twice for nothing: rotvec_to_quat's sin / cos
15.6 -> 17.9 ns; quat_angle, whose loop does not vectorise, 29 -> 42); sin and
cos elsewhere (so3_right_jacobian_jacobian 103 -> 120); sqrt and division, one
instruction each (dcm_to_quat 15.8 -> 17.9).

The rewrite is print-level: an arm keeps its own expressions, and printing
(derive/emit_c.py TwinBody) shows a merged call as the variable holding its
value.  So every arm, whichever is taken, performs the same operations in the
same order as in the C library: the twins give the same bits (tests/
test_ufunc_blocks.py).
"""
from dataclasses import dataclass

import sympy as sp

from .lower import Program, Select

# the merged functions, each with harmless arguments for an arm that does not call it
# (sin and cos measured slower merged: see above)
DUMMY = {"atan2": (0, 1)}


@dataclass(frozen=True)
class Stage:
    carried: tuple     # temporaries of the arms' `pre` used after this stage (declared before it)
    args: tuple        # argument symbols, assigned by every arm
    pre: tuple         # per arm: (Assigns that the arguments need, argument values)
    calls: tuple       # (result symbol, the call on argument symbols)


@dataclass(frozen=True)
class Hoisted:
    select: Select     # the original: conditions, labels, targets
    stages: tuple
    post: tuple        # per arm: the Assigns left after the stages
    replaced: tuple    # per arm: {call expression in the arm: result symbol}


def _kind(e):
    """The mergeable function an expression applies, or None."""
    name = type(e).__name__
    return name if name in DUMMY else None


def _walk(e, done):
    """Pre-order nodes of e, not entering replaced calls."""
    e = sp.sympify(e)
    if e in done:
        return
    yield e
    for a in e.args:
        yield from _walk(a, done)


def _free(e, done):
    return {n for n in _walk(e, done) if isinstance(n, sp.Symbol)}


class _Arm:
    """One arm's items (its Assigns, then its values) and what is printed so far."""

    def __init__(self, arm):
        self.body = list(arm.body)
        self.values = list(arm.values)
        self.local = {a.target: a for a in self.body}
        self.done = {}          # call expression -> result symbol
        self.printed = set()    # Assign targets printed in an earlier stage

    def items(self):
        """What is still to print: the unprinted Assigns, then the values."""
        return [a.expr for a in self.body if a.target not in self.printed] + self.values

    def closure(self, exprs):
        """Unprinted local temporaries the expressions need, in body order."""
        need, todo = set(), list(exprs)
        while todo:
            for s in _free(todo.pop(), self.done) & set(self.local):
                if s not in need and s not in self.printed:
                    need.add(s)
                    todo.append(self.local[s].expr)
        return [a for a in self.body if a.target in need]

    def leaf(self, site):
        """The call's arguments need no other mergeable call."""
        exprs = list(site.args)
        exprs += [a.expr for a in self.closure(exprs)]
        return not any(_kind(n) for e in exprs for n in _walk(e, self.done))

    def sites(self):
        """{kind: [call expressions, first appearance first]} of the leaf calls."""
        out = {}
        for e in self.items():
            for n in _walk(e, self.done):
                kind = _kind(n)
                if kind and n not in out.get(kind, []) and self.leaf(n):
                    out.setdefault(kind, []).append(n)
        return out


def _slots(lists):
    """Which calls of one function share a slot: per slot, per arm a call or None.
    A call appearing alike in several arms keeps one slot, which an arm without it
    fills with one of its own (the compiler merges equal calls by itself: only a
    slot of different calls gains); the rest pair up in order of appearance."""
    if len({len(l) for l in lists if l}) <= 1:
        return []       # every arm that calls it calls it equally often: the compiler merges those arms itself
    rest = [list(l) for l in lists]
    slots = []
    for e in dict.fromkeys(e for l in lists for e in l):
        arms = [i for i, l in enumerate(lists) if e in l]
        if len(arms) < 2 or any(e not in rest[i] for i in arms):
            continue
        slot = [e if i in arms else None for i in range(len(lists))]
        fill = [i for i in range(len(lists)) if i not in arms and rest[i]]
        for i in arms:
            rest[i].remove(e)       # unfilled: left in the arms, and out of the pairing below
        if fill:
            for i in fill:
                slot[i] = rest[i].pop(0)
            slots.append(slot)
    counts = sorted((len(r) for r in rest), reverse=True)
    for j in range(counts[1] if len(counts) > 1 else 0):
        slots.append([r[j] if len(r) > j else None for r in rest])
    return slots


def _stage(arms, names):
    per_arm = [a.sites() for a in arms]
    slots = [(kind, slot) for kind in DUMMY for slot in _slots([s.get(kind, []) for s in per_arm])]
    if not slots:
        return None
    arg_syms, calls = {}, []
    for kind, sites in slots:
        per_arm_args = [tuple(e.args) if e is not None else DUMMY[kind] for e in sites]
        syms = []
        for k in range(len(DUMMY[kind])):
            key = tuple(sp.sympify(a[k]) for a in per_arm_args)
            if key not in arg_syms:
                arg_syms[key] = sp.Symbol(f"{names}a{len(arg_syms)}", real=True)
            syms.append(arg_syms[key])
        h = sp.Symbol(f"{names}h{len(calls)}", real=True)
        calls.append((h, getattr(sp, kind)(*syms)))
        for arm, e in zip(arms, sites):
            if e is not None:
                arm.done[e] = h
    pre = []
    for i, arm in enumerate(arms):
        values = tuple(key[i] for key in arg_syms)
        body = arm.closure(values)
        arm.printed.update(a.target for a in body)
        pre.append((tuple(body), values))
    return Stage((), tuple(arg_syms.values()), tuple(pre), tuple(calls))


def _carried(stages, post, arms):
    """Stage temporaries referenced after their stage (printed with the final maps:
    a merged call shows as its result and needs none of its argument temporaries)."""
    out = []
    for n, st in enumerate(stages):
        later = []
        for i, arm in enumerate(arms):
            for m in stages[n + 1:]:
                body, values = m.pre[i]
                later += [(i, a.expr) for a in body] + [(i, v) for v in values]
            later += [(i, a.expr) for a in post[i]] + [(i, v) for v in arm.values]
        refs = set().union(*(_free(e, arms[i].done) for i, e in later)) if later else set()
        mine = [a.target for body, _ in st.pre for a in body]
        out.append(Stage(tuple(t for t in mine if t in refs), st.args, st.pre, st.calls))
    return out


def hoist_select(st, prefix):
    if any(a.nan for a in st.arms):       # printed as a blend (emit_c.TwinBody.select)
        return st
    arms = [_Arm(a) for a in st.arms]
    stages = []
    while len(arms) > 1:
        s = _stage(arms, f"{prefix}s{len(stages)}")
        if s is None:
            break
        stages.append(s)
    if not stages:
        return st
    post = [tuple(a for a in arm.body if a.target not in arm.printed) for arm in arms]
    return Hoisted(st, tuple(_carried(stages, post, arms)), tuple(post), tuple(arm.done for arm in arms))


def hoist(program):
    """The Program with each Select rewritten where arms share a function."""
    stmts, n = [], 0
    for st in program.stmts:
        if isinstance(st, Select):
            st = hoist_select(st, f"v{n}")
            n += 1
        stmts.append(st)
    return Program(program.name, stmts, program.outputs, program.precision, program.constants)


def merged_calls(program):
    """How many calls the rewrite merged away (a row of the vectorised twin)."""
    out = 0
    for st in program.stmts:
        if isinstance(st, Hoisted):
            out += sum(len(d) for d in st.replaced) - sum(len(s.calls) for s in st.stages)
    return out

