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
(sincos_use).  Each row goes through one fused check (finite, non-zero, unit norm -> x/|x|,
rotation: det and ||R^T R - I||^2) with the NumPy package's criteria and
arithmetic (emit_numpy._domain says which input needs which); a bad row raises
DomainError.  A per-kernel single-rotation entry point does the same without
the ufunc machinery (the < 1 us path of attitude.NAME).

_compiled.py wraps each gufunc as attitude.NAME with the NumPy functions'
type/shape handling (their _load/_tols) and, on any domain error, re-runs the
NumPy function, which raises the exact error naming the row.  The C and
_compiled.py carry one hash of the C they were generated from, so a stale
build is detected and the package falls back to NumPy.
"""
import hashlib
import math
import re
from pathlib import Path

import sympy as sp

from . import emit_c, hoist
from .emit_common import render as render_template
from .lower import CallK, lower_all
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
    memo = {}

    def analyse(k, sourced_inputs):
        key = (k.name, sourced_inputs)
        if key not in memo:
            memo[key] = _nan_flow(k, sourced_inputs, analyse, registry)
        return memo[key]
    out = {}
    for k in registry:
        uses, safe, _ = analyse(k, frozenset())
        out[k.name] = (uses, uses and safe)
    return out


def merged_calls(registry, hoisted):
    """{kernel name: calls the twin merges per row (derive/hoist.py), callees included}."""
    out = {}
    for k in registry:      # callees come first (Registry order)
        prog = hoisted[(k.name, "f64")]
        out[k.name] = hoist.merged_calls(prog) + sum(
            out[st.kernel] for st in prog.stmts if isinstance(st, CallK))
    return out


def twin_users(registry, hoisted, use):
    """{kernel name: its block loops call attv_NAME}: the sin / cos cores are sound
    there (`use`: sincos_use), or the kernel uses no sin / cos and its twin merges calls."""
    merged = merged_calls(registry, hoisted)
    return {k.name: use[k.name][1] or (not use[k.name][0] and merged[k.name] > 0) for k in registry}


def twin_closure(registry, users):
    """The kernels whose twins are emitted: the users and every callee of a twin."""
    need, todo = set(), [n for n, u in users.items() if u]
    while todo:
        n = todo.pop()
        if n not in need:
            need.add(n)
            todo += [st.kernel for st in registry[n].steps if isinstance(st, Call)]
    return need


def _nan_flow(k, sourced_inputs, analyse, registry):
    """(uses sin / cos, NaN-safe, per result element: the NaN sources it carries) of
    kernel k, where the inputs at positions `sourced_inputs` are sources too.  Sources:
    ("in", i), ("trig", argument) for a sin / cos (sin x and cos x: one core), and
    (callee, call index, source) for a callee's own."""
    inputs = k.input_symbols()
    dep = {inputs[i]: frozenset({("in", i)}) for i in sourced_inputs}
    uses, safe = False, True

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
            c_uses, c_safe, c_out = analyse(registry[st.kernel], frozenset(i for i, d in enumerate(arg_deps) if d))
            uses, safe = uses or c_uses, safe and c_safe
            for t, srcs in zip(st.targets, c_out):
                dep[t] = frozenset().union(*(arg_deps[s[1]] if s[0] == "in" else {(st.kernel, n, s)} for s in srcs))
            continue
        arms = [list(st.exprs)] if isinstance(st, Let) else [list(b.exprs) for b in st.branches]
        flat = [e for arm in arms for e in arm]
        uses = uses or any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in flat)
        safe = safe and all(lossless(e) for e in flat)
        arm_deps = [[deps(e) for e in arm] for arm in arms]
        if isinstance(st, Cases):
            cond = frozenset().union(*(deps(b.cond) for b in st.branches))
            safe = safe and all(cond <= d for arm in arm_deps for d in arm)
        for j, t in enumerate(st.targets):
            dep[t] = frozenset().union(*(arm[j] for arm in arm_deps))
    results = [e for a in k.outputs for e in k.results[a.name]]
    uses = uses or any(sp.sympify(e).atoms(sp.sin, sp.cos) for e in results)
    safe = safe and all(lossless(e) for e in results)
    return uses, safe, tuple(deps(e) for e in results)


def kernels_context(registry, hoisted):
    out = []
    use = sincos_use(registry)
    vector = {name: vec for name, (_, vec) in use.items()}
    twin = twin_users(registry, hoisted, use)
    for n, k in enumerate(registry):
        _check_fits(k)
        _, nonzero, unit, rotation = _domain(k)
        ops = _operands(k)
        out.append({"name": k.name, "index": n, "signature": _signature(k), "doc": k.doc,
                    "ins": ops[:len(k.inputs)], "outs": ops[len(k.inputs):],
                    "nonzero": nonzero, "unit": unit, "rotation": rotation,
                    "tol": bool(unit or rotation), "vector": vector[k.name], "twin": twin[k.name],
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
    hoisted = {key: hoist.hoist(prog) for key, prog in lowered.items()}
    kernels = kernels_context(registry, hoisted)
    names = twin_closure(registry, {k["name"]: k["twin"] for k in kernels})
    twins = {p: emit_c.twins(registry, hoisted, p, names) for p in CTYPE}
    own = {p: emit_c.own_functions(twins[p], p) for p in CTYPE}
    ctx = {"kernels": kernels, "own": own, "twins": twins,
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

