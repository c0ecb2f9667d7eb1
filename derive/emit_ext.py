"""Extension emitter: the CPython module `_attitude_ufunc` (generated/ext/) and
its Python side (generated/python/attitude/_compiled.py, gufuncs.py).

Every kernel becomes a NumPy generalized ufunc with a float64 and a float32
loop (signature from the kernel's Arg shapes, e.g. `(4)->(3,3)`,
`(3),(),(3)->(3)`) whose inner loop calls att_NAME_f64 / att_NAME_f32 of the
generated C, #included into the loops' translation unit so the calls inline.
Three units: _attitude_ufunc.c (module, tables, single-rotation entry) and one
per precision, _attitude_ufunc_f64.c / _f32.c (a parallel build compiles those
at the same time), sharing _attitude_ufunc.h.
The block loops (whole blocks of contiguous rows, vectorised) call a kernel's
twin attv_NAME where that pays (twin_users): printed from the Program after
derive/hoist.py (an atan2 that branch arms call differently often runs once),
sin / cos the branch-free cores where a NaN of theirs shows in a result
(sincos_use), the rare arms (registry.Branch.rare: |x|^2 out of range) left out as
NaN where that NaN shows too (plan_twins, rare_use); a block with a NaN result is
computed again row by row by att_NAME.  Each row goes through one fused check
(finite, non-zero, unit norm -> x/|x|, rotation: det and ||R^T R - I||^2) with
the NumPy package's criteria and arithmetic (emit_numpy._domain says which input
needs which); a bad row raises DomainError.  A per-kernel single-rotation entry
point does the same without the ufunc machinery (the < 1 us path of attitude.NAME).

_compiled.py wraps each gufunc as attitude.NAME with the NumPy functions'
type/shape handling (their _load/_tols) and, on any domain error, re-runs the
NumPy function, which raises the exact error naming the row.  The C and
_compiled.py carry one hash of the C they were generated from, so a stale
build is detected and the package falls back to NumPy.
"""
import hashlib
import math
import re
from dataclasses import dataclass, replace
from pathlib import Path

import sympy as sp

from . import emit_c, hoist
from .emit_common import render as render_template
from .lower import Assign, CallK, Select, lower_all
from .registry import Call, Cases, Let
from .emit_numpy import ROUNDING as NUMPY_ROUNDING, _domain

MODULE = "_attitude_ufunc"
HASH_MARK = "@SOURCE_HASH@"
CTYPE = {"f64": "double", "f32": "float"}
NPY = {"f64": "NPY_DOUBLE", "f32": "NPY_FLOAT"}
# |x|^2 - 1 of a unit x after rounding: the NumPy runtime's _ROUNDING, as C hex literals
ROUNDING = {p: v.hex() for p, v in NUMPY_ROUNDING.items()}


def _signature(k):
    part = lambda args: ",".join("(" + ",".join(map(str, a.shape)) + ")" for a in args)
    return f"{part(k.inputs)}->{part(k.outputs)}"


def _operands(k):
    """Inputs then outputs: name, size, shape, and the C expression of each
    element's address (p<j> + i*s<m> + ...) over the gufunc's core strides."""
    nargs = len(k.inputs) + len(k.outputs)
    ops, step = [], nargs
    for j, a in enumerate([*k.inputs, *k.outputs]):
        strides = list(range(step, step + len(a.shape)))
        step += len(a.shape)
        addrs = []
        for e in range(a.size):
            idx, rest = [], e
            for d in reversed(a.shape):
                idx.append(rest % d)
                rest //= d
            terms = [f"{i}*s{s}" if i > 1 else f"s{s}" for i, s in zip(reversed(idx), strides) if i]
            addrs.append(" + ".join([f"p{j}", *terms]))
        used = [s for s in strides if any(re.search(rf"\bs{s}\b", ad) for ad in addrs)]    # a length-1 axis: none
        elem = {s: math.prod(a.shape[d + 1:]) for d, s in enumerate(strides)}
        ops.append({"name": a.name, "size": a.size, "ndim": len(a.shape), "shape": list(a.shape) or [1],
                    "strides": used, "addrs": addrs, "scalar": not a.shape, "index": j,
                    "contiguous": [(j, a.size)] + [(s, elem[s]) for s in used]})
    return ops


def _check_fits(k):
    """_one gathers at most 3 inputs (att_kernel.in_ndim[3])."""
    if len(k.inputs) > 3:
        raise ValueError(f"{k.name}: the extension takes at most 3 inputs, not {len(k.inputs)}")


def sincos_use(registry):
    """{kernel name: (uses sin / cos, itself or in a callee; its block loops may call the
    kernel's attv_ twin, whose sin / cos are the branch-free cores)}.  The second is
    true when a NaN of any one sin / cos (the cores' NaN beyond their own range: the
    block is then recomputed row by row) cannot change a result without making some
    result NaN.  Arithmetic carries a NaN; it could act otherwise only through a
    Max / Min, or through a branch condition, which is allowed when every arm's value
    of every target of that branch carries the same NaN (whichever arm a NaN
    condition picks).  A NaN that reaches no result changes nothing."""
    return {name: (uses, uses and safe) for name, (uses, _, safe) in _nan_sources(registry, False).items()}


def rare_use(registry):
    """{kernel name: (has rare arms, itself or in a callee (registry.Branch.rare), NaN-sound)}:
    sound when a twin whose rare arms are NaN (and sin / cos the cores) cannot change a
    result without making some result NaN (sincos_use's rules; a NaN arm carries every
    NaN its branch's conditions may carry)."""
    return {name: (rare, safe) for name, (_, rare, safe) in _nan_sources(registry, True).items()}


def _nan_sources(registry, rare):
    """{kernel name: (uses sin / cos, has rare arms, NaN-safe)} with the rare arms NaN
    sources (rare) or not."""
    memo = {}

    def analyse(k, sourced_inputs):
        key = (k.name, sourced_inputs)
        if key not in memo:
            memo[key] = _nan_flow(k, sourced_inputs, analyse, registry, rare)
        return memo[key]
    return {k.name: analyse(k, frozenset())[:3] for k in registry}


def merged_calls(registry, hoisted):
    """{kernel name: calls the twin merges per row (derive/hoist.py), callees included}."""
    out = {}
    for k in registry:      # callees come first (Registry order)
        prog = hoisted[(k.name, "f64")]
        out[k.name] = hoist.merged_calls(prog) + sum(
            out[st.kernel] for st in prog.stmts if isinstance(st, CallK))
    return out


def twin_users(registry, hoisted, use, nan_arms=frozenset()):
    """{kernel name: its block loops call attv_NAME}: the sin / cos cores are sound
    there (`use`: sincos_use), or the kernel uses no sin / cos and its twin merges
    calls, or its twin leaves rare arms out (`nan_arms`)."""
    merged = merged_calls(registry, hoisted)
    return {k.name: use[k.name][1] or (not use[k.name][0] and merged[k.name] > 0) or k.name in nan_arms
            for k in registry}


@dataclass
class TwinPlan:
    """What the block loops call: `twin` {name: they call attv_NAME}, `vector` {name:
    they check every block's results for NaN (sin / cos cores or NaN arms in the twin)},
    `names` the twins emitted, `programs` {(name, precision): the twin's Program}."""
    twin: dict
    vector: dict
    names: set
    programs: dict


def plan_twins(registry, lowered):
    """The twins, with every rare arm (registry.Branch.rare) NaN where that is sound
    (rare_use) for the twin and for every twin that calls it, so a block holding such a
    row is recomputed row by row; then derive/hoist.py."""
    use, rare = sincos_use(registry), rare_use(registry)
    plain = {key: hoist.hoist(prog) for key, prog in lowered.items()}
    sound = {name for name, (has, safe) in rare.items() if has and safe}
    wanted = sound
    for _ in range(len(registry.names())):
        twin = twin_users(registry, plain, use, wanted)
        names = twin_closure(registry, twin)
        without = _rare_out(registry, names, sound)
        arms = _nan_arms(registry, without)
        if {n for n in sound if arms[n]} == wanted:
            break
        wanted = {n for n in sound if arms[n]}
    else:
        raise RuntimeError("plan_twins: no fixed point")
    programs = {key: hoist.hoist(_without_rare(lowered[key])) if key[0] in without else prog
                for key, prog in plain.items()}
    vector = {name: twin[name] and (use[name][0] or arms[name]) for name in twin}
    return TwinPlan(twin, vector, names, programs)


def _callees(registry, name):
    return [st.kernel for st in registry[name].steps if isinstance(st, Call)]


def _rare_out(registry, names, sound):
    """The emitted twins (names) that leave their rare arms out: sound ones not called,
    directly or not, by an emitted twin that keeps its own."""
    keep = twin_closure(registry, {n: n not in sound for n in names})
    return (names & sound) - keep


def _nan_arms(registry, without):
    """{name: the twin has a NaN arm, itself or in a callee} (callees come first)."""
    out = {}
    for k in registry:
        own = k.name in without and any(b.rare for st in k.steps if isinstance(st, Cases) for b in st.branches)
        out[k.name] = own or any(out[c] for c in _callees(registry, k.name))
    return out


def _without_rare(program):
    """The Program with every rare arm's values NaN (its body gone), then without the
    statements no result needs any more."""
    stmts = [replace(st, arms=tuple(replace(a, body=(), values=(sp.nan,) * len(st.targets), nan=True) if a.rare
                                    else a for a in st.arms)) if isinstance(st, Select) else st
             for st in program.stmts]
    return replace(program, stmts=_live(stmts, program.outputs))


def _live(stmts, outputs):
    """stmts without those whose targets nothing after them (nor `outputs`) uses."""
    free = lambda es: set().union(*(sp.sympify(e).free_symbols for e in es))
    need, out = free(e for es in outputs.values() for e in es), []
    for st in reversed(stmts):
        if isinstance(st, Assign):
            targets, uses = (st.target,), free([st.expr])
        elif isinstance(st, Select):
            targets = st.targets
            uses = free([e for a in st.arms for e in (a.cond, *a.values, *(b.expr for b in a.body))])
        else:
            targets, uses = st.targets, free(st.args)
        if need & set(targets):
            out.append(st)
            need |= uses
    return list(reversed(out))


def twin_closure(registry, users):
    """The kernels whose twins are emitted: the users and every callee of a twin
    (`users`: {name: bool}), directly or not."""
    need, todo = set(), [n for n, u in users.items() if u]
    while todo:
        n = todo.pop()
        if n not in need:
            need.add(n)
            todo += _callees(registry, n)
    return need


def _nan_flow(k, sourced_inputs, analyse, registry, rare=False):
    """(uses sin / cos, has rare arms, NaN-safe, per result element: the NaN sources it
    carries) of kernel k, where the inputs at positions `sourced_inputs` are sources too.
    Sources: ("in", i), ("trig", argument) for a sin / cos (sin x and cos x: one core),
    ("rare", step) for a rare arm (if `rare`: it is NaN), and (callee, call index,
    source) for a callee's own."""
    inputs = k.input_symbols()
    dep = {inputs[i]: frozenset({("in", i)}) for i in sourced_inputs}
    uses, has_rare, safe = False, False, True

    def deps(e):
        e = sp.sympify(e)
        own = {("trig", str(a.args[0])) for a in e.atoms(sp.sin, sp.cos)}
        return frozenset(own).union(*(dep.get(x, frozenset()) for x in e.free_symbols))

    def lossless(e):
        lossy = sp.sympify(e).atoms(sp.Max, sp.Min, sp.Piecewise, sp.sign, sp.Heaviside, sp.floor, sp.ceiling)
        return not any(deps(a) for m in lossy for a in m.args)

    for n, st in enumerate(k.steps):
        if isinstance(st, Call):
            arg_deps = [deps(a) for a in st.args]
            c_uses, c_rare, c_safe, c_out = analyse(registry[st.kernel], frozenset(i for i, d in enumerate(arg_deps) if d))
            uses, has_rare, safe = uses or c_uses, has_rare or c_rare, safe and c_safe
            for t, srcs in zip(st.targets, c_out):
                dep[t] = frozenset().union(*(arg_deps[s[1]] if s[0] == "in" else {(st.kernel, n, s)} for s in srcs))
            continue
        if isinstance(st, Let):
            uses = uses or any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in st.exprs)
            safe = safe and all(lossless(e) for e in st.exprs)
            dep.update((t, deps(e)) for t, e in zip(st.targets, st.exprs))
            continue
        nan = [rare and b.rare for b in st.branches]
        has_rare = has_rare or any(nan)
        kept = [e for b, x in zip(st.branches, nan) if not x for e in b.exprs]
        uses = uses or any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in kept)
        safe = safe and all(lossless(e) for e in kept)
        cond = frozenset().union(*(deps(b.cond) for b in st.branches))
        arm_deps = [[cond | {("rare", n)}] * len(st.targets) if x else [deps(e) for e in b.exprs]
                    for b, x in zip(st.branches, nan)]
        safe = safe and _nan_picks_carry(st, arm_deps, deps, lossless)
        for j, t in enumerate(st.targets):
            dep[t] = frozenset().union(*(arm[j] for arm in arm_deps))
    results = [e for a in k.outputs for e in k.results[a.name]]
    uses = uses or any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in results)
    safe = safe and all(lossless(e) for e in results)
    return uses, has_rare, safe, tuple(deps(e) for e in results)


def _nan_picks_carry(st, arm_deps, deps, lossless):
    """Whichever arm of Cases st a NaN in its conditions lets it take, every target's
    value there carries that NaN (arm_deps: per arm, per target, the sources carried).
    A comparison with a NaN operand is false, != true (IEEE), so for each source the
    arms whose condition is then false are not taken, and none after one then true."""
    for s in frozenset().union(*(deps(b.cond) for b in st.branches)):
        for b, arm in zip(st.branches, arm_deps):
            cond = sp.sympify(b.cond)
            nan = {a: sp.true if isinstance(a, sp.Ne) else sp.false
                   for a in cond.atoms(sp.core.relational.Relational) if s in deps(a) and lossless(a)}
            cond = cond.xreplace(nan)
            if cond is sp.false:
                continue
            if not all(s in d for d in arm):
                return False
            if cond is sp.true:
                break
    return True


def kernels_context(registry, plan):
    out = []
    for n, k in enumerate(registry):
        _check_fits(k)
        _, nonzero, unit, rotation = _domain(k)
        ops = _operands(k)
        out.append({"name": k.name, "index": n, "signature": _signature(k), "doc": k.doc,
                    "ins": ops[:len(k.inputs)], "outs": ops[len(k.inputs):],
                    "nonzero": nonzero, "unit": unit, "rotation": rotation,
                    "tol": bool(unit or rotation), "vector": plan.vector[k.name], "twin": plan.twin[k.name],
                    "nsteps": len(k.inputs) + len(k.outputs) + sum(len(a.shape) for a in [*k.inputs, *k.outputs])})
    return out


def source_hash(c_dir, ext_text):
    """sha256 over the C library the extension includes and its own text (its units
    concatenated, hash mark blank)."""
    h = hashlib.sha256()
    for name in ("attitude.h", "attitude_f64.c", "attitude_f32.c"):
        h.update((Path(c_dir) / name).read_bytes())
    h.update(ext_text.encode())
    return h.hexdigest()[:16]


def render(registry, c_dir, lowered=None):
    """-> {relative path under generated/: text}."""
    from .emit_numpy import F32_TOL, F64_TOL, UNIT_TOL
    lowered = lowered or lower_all(registry)
    plan = plan_twins(registry, lowered)
    kernels = kernels_context(registry, plan)
    twins = {p: emit_c.twins(registry, plan.programs, p, plan.names) for p in CTYPE}
    own = {p: emit_c.own_functions(twins[p], p) for p in CTYPE}
    nan_if = {p: any("att__nan_if_" in line for f in twins[p] for line in f["body"]) for p in CTYPE}
    ctx = {"kernels": kernels, "own": own, "twins": twins, "nan_if": nan_if,
           "max_in_size": max(a.size for k in registry for a in k.inputs), "module": MODULE, "ctype": CTYPE, "npy": NPY,
           "f64_tol": repr(F64_TOL), "f32_tol": repr(F32_TOL), "unit_tol": repr(UNIT_TOL),
           "rounding": ROUNDING, "hash": HASH_MARK}
    units = {f"ext/{MODULE}.h": render_template("ext/ufunc.h.j2", **ctx),
             f"ext/{MODULE}.c": render_template("ext/ufunc.c.j2", **ctx),
             **{f"ext/{MODULE}_{p}.c": render_template("ext/ufunc_prec.c.j2", p=p, **ctx) for p in CTYPE}}
    digest = source_hash(c_dir, "".join(units.values()))
    ctx["hash"] = digest
    return {**{rel: text.replace(HASH_MARK, digest) for rel, text in units.items()},
            "python/attitude/_compiled.py": render_template("ext/compiled.py.j2", **ctx),
            "python/attitude/gufuncs.py": render_template("ext/gufuncs.py.j2", **ctx),
            "python/attitude/_backend.py": render_template("ext/backend.py.j2", **ctx)}


def emit(registry, out_dir, lowered=None):
    out_dir = Path(out_dir)
    files = render(registry, out_dir / "c", lowered)
    for rel, text in files.items():
        (out_dir / rel).parent.mkdir(parents=True, exist_ok=True)
        (out_dir / rel).write_text(text)
    return {"files": list(files), "gufuncs": len(registry.names()) * 2,
            "lines": sum(t.count("\n") for rel, t in files.items() if rel.startswith("ext/"))}

