"""Extension emitter: the CPython module `_attitude_ufunc` (generated/ext/) and
its Python side (generated/python/attitude/_compiled.py, gufuncs.py).

Every kernel becomes a NumPy generalized ufunc with a float64 and a float32
loop (signature from the kernel's Arg shapes, e.g. `(4)->(3,3)`,
`(3),(),(3)->(3)`) whose inner loop calls att_NAME_f64 / att_NAME_f32 of the
generated C, #included into the loops' translation unit so the calls inline.
Three units: _attitude_ufunc.c (module, tables, single-rotation entry) and one
per precision, _attitude_ufunc_f64.c / _f32.c (a parallel build compiles those
at the same time), sharing _attitude_ufunc.h.
Each row goes through one fused check (finite, non-zero, unit norm -> x/|x|,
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

from .emit_common import render as render_template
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


def kernels_context(registry):
    out = []
    for n, k in enumerate(registry):
        _check_fits(k)
        _, nonzero, unit, rotation = _domain(k)
        ops = _operands(k)
        out.append({"name": k.name, "index": n, "signature": _signature(k), "doc": k.doc,
                    "ins": ops[:len(k.inputs)], "outs": ops[len(k.inputs):],
                    "nonzero": nonzero, "unit": unit, "rotation": rotation,
                    "tol": bool(unit or rotation),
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


def render(registry, c_dir):
    """-> {relative path under generated/: text}."""
    from .emit_numpy import F32_TOL, F64_TOL, UNIT_TOL
    ctx = {"kernels": kernels_context(registry),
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


def emit(registry, out_dir):
    out_dir = Path(out_dir)
    files = render(registry, out_dir / "c")
    for rel, text in files.items():
        (out_dir / rel).parent.mkdir(parents=True, exist_ok=True)
        (out_dir / rel).write_text(text)
    return {"files": list(files), "gufuncs": len(registry.names()) * 2,
            "lines": sum(t.count("\n") for rel, t in files.items() if rel.startswith("ext/"))}

