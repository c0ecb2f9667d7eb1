"""Runtime of the generated NumPy module attitude/_numpy.py: input loading,
validation (shapes, finiteness, unit norm, rotation), batching, arm selection.

Static code, not a template: derive/emit_numpy.py copies everything below the
marker line verbatim into generated/python/attitude/_numpy.py (after that
file's docstring, before the kernels), and reads the default tolerances
(_ROTATION_TOL, _UNIT_TOL) from here for the docs it writes.  This file is
importable and lintable on its own.
"""
# ---- copied verbatim into the generated module below this line ----
import math
import sys

import numpy as np

_F64, _F32 = np.dtype(np.float64), np.dtype(np.float32)
_f32 = np.float32
_ROTATION_TOL = {_F64: 1e-06, _F32: 0.0001}   # ||R^T R - I||_F accepted as is
_UNIT_TOL = 0.001            # ||x| - 1| accepted; such x is used as x / |x|
_ROUNDING = {_F64: 4 * 2.0 ** -52, _F32: 4 * 2.0 ** -23}   # |x|^2 - 1 of a unit x after rounding
_WEAK = (int, float)      # Python scalars do not decide the precision
_ALL = slice(None)
_CHUNK = 8192             # rows per pass: the temporaries of a pass stay in cache


class _Spec:
    """What a public function needs to know about its kernel."""

    def __init__(self, inputs, outputs, nonzero, unit, rotation, py, py32, f64, f32):
        self.inputs, self.outputs = inputs, outputs
        self.sizes = [math.prod(s) for _, s in inputs]
        self.out_sizes = [math.prod(s) for _, s in outputs]
        self.nonzero, self.unit, self.rotation = nonzero, unit, rotation
        self.py, self.py32, self.f64, self.f32 = py, py32, f64, f32


def _shape_text(shape):
    return "(" + ", ".join(["...", *map(str, shape)]) + ")" if shape else "(...)"


def _at(bad, lead, start=0):
    """' at index (i, j)' of the first True in the mask `bad` of rows start, ..."""
    if not lead:
        return ""
    i = start + int(np.argmax(bad))
    return f" at index {tuple(int(j) for j in np.unravel_index(i, lead))}"


def _masked(x):
    """Is x a numpy.ma masked array? (No import: without numpy.ma there is none.)"""
    ma = sys.modules.get("numpy.ma")
    return ma is not None and isinstance(x, ma.MaskedArray)


def _load(spec, args):
    """Numeric arrays with the right trailing shapes -> (arrays, dtype, leading shape)."""
    arrays, leads, weak, strong, wide = [], [], [], False, False
    for (name, shape), x in zip(spec.inputs, args):
        if _masked(x):
            raise TypeError(f"{name} is a masked array: masks are not supported (the masked "
                            f"values would be used); pass {name}.filled(value) or the unmasked rows")
        a = np.asarray(x)
        if a.dtype.kind not in "iuf":
            raise TypeError(f"{name} must be real numbers, got dtype {a.dtype}")
        nd = len(shape)
        if a.ndim < nd or a.shape[a.ndim - nd:] != shape:
            raise ValueError(f"{name} must have shape {_shape_text(shape)}, got {a.shape}")
        if type(x) in _WEAK:
            weak.append(len(arrays))
        else:
            strong = True
            wide = wide or a.dtype != _F32
        arrays.append(a)
        leads.append(a.shape[:a.ndim - nd])
    if len(leads) == 1:
        lead = leads[0]
    else:
        try:
            lead = np.broadcast_shapes(*leads)
        except ValueError:
            got = ", ".join(f"{n} {a.shape}" for (n, _), a in zip(spec.inputs, arrays))
            raise ValueError(f"leading dimensions do not broadcast: {got}") from None
    dt = _F32 if strong and not wide else _F64
    if dt is _F32:
        for i in weak:
            arrays[i] = _weak_to_f32(spec.inputs[i][0], arrays[i])
    return arrays, dt, lead


def _weak_to_f32(name, a):
    """A Python scalar beside float32 arrays is rounded to float32; a finite one
    beyond the float32 range is an error (it would become inf)."""
    with np.errstate(over="ignore"):
        b = a.astype(_F32)
    if np.isinf(b) and np.isfinite(a):
        raise ValueError(f"{name} = {a.item()!r} is beyond the float32 range of the other (float32) "
                         f"inputs; pass float64 inputs to compute in float64")
    return b


def _tols(tol, dt):
    """(unit-norm tol, rotation tol): the defaults, or the one validated `tol`."""
    if tol is None:
        return _UNIT_TOL, _ROTATION_TOL[dt]
    t = np.asarray(tol)
    if t.ndim != 0 or t.dtype.kind not in "iuf" or _masked(tol):
        raise TypeError(f"tol must be a real number, got {tol!r}")
    t = float(t)
    if not 0 <= t < 1:
        raise ValueError(f"tol must be finite with 0 <= tol < 1 (tol >= 1 would accept zero "
                         f"quaternions and singular matrices), got {t!r}")
    return t, t


def _check_finite(name, a, nd):
    """Reject nan / inf, naming the first offending element of the leading shape."""
    ok = np.isfinite(a)
    if ok.all():
        return
    lead = a.shape[:a.ndim - nd]
    bad = ~ok.reshape(*lead, -1).all(axis=-1).ravel()
    at = _at(bad, lead)
    row = a[np.unravel_index(int(np.argmax(bad)), lead)] if lead else a
    raise ValueError(f"{name} must be finite, got {row.tolist()}{at}")


def _rotation_errors(r0, r1, r2, r3, r4, r5, r6, r7, r8):
    """det R and ||R^T R - I||_F of a row-major R (floats or arrays)."""
    det = r0 * (r4 * r8 - r5 * r7) - r1 * (r3 * r8 - r5 * r6) + r2 * (r3 * r7 - r4 * r6)
    g00 = r0 * r0 + r3 * r3 + r6 * r6 - 1
    g11 = r1 * r1 + r4 * r4 + r7 * r7 - 1
    g22 = r2 * r2 + r5 * r5 + r8 * r8 - 1
    g01 = r0 * r1 + r3 * r4 + r6 * r7
    g02 = r0 * r2 + r3 * r5 + r6 * r8
    g12 = r1 * r2 + r4 * r5 + r7 * r8
    sq = g00 * g00 + g11 * g11 + g22 * g22 + 2 * (g01 * g01 + g02 * g02 + g12 * g12)
    return det, sq


def _check_rotation(name, cols, lead, tol, start=0):
    """Reject reflections / singular matrices, then non-orthonormal ones."""
    det, sq = _rotation_errors(*cols)
    if isinstance(det, float):
        det, sq = np.array([det]), np.array([sq])
    if det.min(initial=1.0) > 0 and sq.max(initial=0.0) <= tol * tol:
        return                                      # the common case: two reductions
    bad = det <= 0
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"{name} is not a proper rotation (reflection or singular): "
                         f"det {name} = {det[i]:.6g} <= 0{_at(bad, lead, start)}")
    bad = ~(sq <= tol * tol)
    if bad.any():
        i = int(np.argmax(bad))
        err = math.sqrt(sq[i])
        raise ValueError(f"{name} is not orthonormal: ||{name}^T {name} - I|| = {err:.3g} "
                         f"> tol = {tol:g}{_at(bad, lead, start)}; use attitude.dcm_orthonormalize"
                         f"({name}) for the nearest rotation, or pass tol= to accept it as it is")


def _normalize_hint(name):
    if name in ("q", "p"):
        return f"attitude.quat_normalize({name})"
    return f"{name} / np.linalg.norm({name}, axis=-1, keepdims=True)"


def _check_unit(name, sq, lead, tol, start=0):
    """Reject inputs whose norm differs from 1 by more than tol (sq = |x|^2;
    compared as max(0, 1 - tol)^2 <= sq <= (1 + tol)^2, no square root per row)."""
    sq = np.asarray(sq).reshape(-1)
    lo, hi = (1 - tol) ** 2, (1 + tol) ** 2
    if sq.min(initial=1.0) >= lo and sq.max(initial=1.0) <= hi:
        return                                      # the common case: two reductions
    bad = ~((sq >= lo) & (sq <= hi))
    if bad.any():
        i = int(np.argmax(bad))
        dev = abs(math.sqrt(sq[i]) - 1)
        raise ValueError(f"{name} must have unit norm (domain |{name}| = 1): ||{name}| - 1| = "
                         f"{dev:.3g} > tol = {tol:g}{_at(bad, lead, start)}; normalize it first "
                         f"({_normalize_hint(name)}) or pass a larger tol= (accepted inputs are "
                         f"normalised)")


def _unit_row(vals, sq):
    """An accepted unit-norm input (Python floats) as x / |x| (unchanged when
    |x|^2 is 1 to rounding)."""
    if abs(sq - 1) <= _ROUNDING[_F64]:
        return vals
    n = math.sqrt(sq)
    return [v / n for v in vals]


def _square_norm32(vals):
    """|x|^2 of np.float32 scalars in float32, summed in the order of the batch's
    einsum (so a single row is accepted or rejected exactly as in a batch)."""
    sq = vals[0] * vals[0]
    for v in vals[1:]:
        sq = sq + v * v
    return sq


def _unit_row32(vals):
    """The same in float32 arithmetic on np.float32 scalars (as the batches)."""
    sq = _square_norm32(vals)
    if abs(float(sq) - 1) <= _ROUNDING[_F32]:
        return vals
    n = _f32(math.sqrt(sq))
    return [v / n for v in vals]


def _unit_block(block, sq, dt):
    """Columns (size, rows) of accepted unit-norm inputs as x / |x|."""
    r = _ROUNDING[dt]
    if sq.min(initial=1.0) >= 1 - r and sq.max(initial=1.0) <= 1 + r:
        return block
    fix = np.abs(sq - 1) > r
    block = block.copy()
    block[:, fix] /= np.sqrt(sq[fix])
    return block


def _zero_message(name, bad, lead, start=0):
    return (f"{name} must be a non-zero quaternion (domain {name} != 0), got {name} = 0"
            f"{_at(bad, lead, start)}")


def _run(spec, args, tol=None):
    arrays, dt, lead = _load(spec, args)
    if math.prod(lead) == 1:
        return _run_one(spec, arrays, lead, tol, dt)
    return _run_many(spec, arrays, dt, lead, tol)


def _run_one(spec, arrays, lead, tol, dt):
    """A single rotation without the array machinery: Python floats through
    `_NAME_py` (float64) or np.float32 scalars through `_NAME_py32` (float32
    arithmetic, float32 switch points: the result of the float32 batch)."""
    flat, args = [], []
    for (name, _), a in zip(spec.inputs, arrays):
        if a.dtype is not dt:
            a = a.astype(dt)
        vals = a.ravel().tolist()
        if not all(map(math.isfinite, vals)):
            raise ValueError(f"{name} must be finite, got {vals}")
        flat.append(vals)
        args.append(vals if dt is _F64 else list(a.ravel()))
    for i in spec.nonzero:
        if not any(flat[i]):
            raise ValueError(_zero_message(spec.inputs[i][0], True, ()))
    if spec.rotation or spec.unit:
        unit_tol, rotation_tol = _tols(tol, dt)
        for i in spec.unit:
            sq = sum(v * v for v in flat[i]) if dt is _F64 else _square_norm32(args[i])
            _check_unit(spec.inputs[i][0], sq, (), unit_tol)
            args[i] = _unit_row(args[i], sq) if dt is _F64 else _unit_row32(args[i])
        for i in spec.rotation:
            _check_rotation(spec.inputs[i][0], flat[i], (), rotation_tol)
    impl = spec.py if dt is _F64 else spec.py32
    with np.errstate(over="ignore", under="ignore"):   # float32 scalars: the kernels rescale
        res = np.array(impl(*[v for vals in args for v in vals]), dt)
    if len(spec.outputs) == 1:
        return res.reshape(lead + spec.outputs[0][1])
    parts, i = [], 0
    for (_, shape), size in zip(spec.outputs, spec.out_sizes):
        parts.append(res[i:i + size].reshape(lead + shape))
        i += size
    return parts[0] if len(parts) == 1 else tuple(parts)


def _run_many(spec, arrays, dt, lead, tol):
    """Any batch, in chunks of _CHUNK rows (temporaries stay in cache): one
    (rows,) column per input element; each output is a C-contiguous array
    filled column by column."""
    n = math.prod(lead)
    mats = []
    for (name, shape), size, a in zip(spec.inputs, spec.sizes, arrays):
        a = a.astype(dt, copy=False)
        _check_finite(name, a, len(shape))
        # one contiguous (size, n) block per input: each element column is contiguous
        mats.append(np.ascontiguousarray(np.broadcast_to(a, lead + shape).reshape(n, size).T))
    if spec.rotation or spec.unit:
        unit_tol, rotation_tol = _tols(tol, dt)
    impl = spec.f32 if dt is _F32 else spec.f64
    outs = [np.empty((n, size), dt) for size in spec.out_sizes]
    columns = [o[:, j] for o in outs for j in range(o.shape[1])]
    for start in range(0, n, _CHUNK):
        stop = min(start + _CHUNK, n)
        blocks = [m[:, start:stop] for m in mats]
        if spec.nonzero or spec.unit or spec.rotation:
            with np.errstate(under="ignore"):       # squares of tiny entries: harmless here
                for i in spec.nonzero:
                    bad = ~blocks[i].any(axis=0)
                    if bad.any():
                        raise ValueError(_zero_message(spec.inputs[i][0], bad, lead, start))
                for i in spec.unit:
                    sq = np.einsum("ji,ji->i", blocks[i], blocks[i])
                    _check_unit(spec.inputs[i][0], sq, lead, unit_tol, start)
                    blocks[i] = _unit_block(blocks[i], sq, dt)
                for i in spec.rotation:
                    _check_rotation(spec.inputs[i][0], list(blocks[i]), lead, rotation_tol, start)
        with np.errstate(over="ignore", under="ignore"):   # |x|^2 out of range: the kernels rescale
            cols = impl(*[c for b in blocks for c in b])
        for out, col in zip(columns, cols):
            np.copyto(out[start:stop], col, casting="no")
    parts = tuple(o.reshape(lead + shape) for o, (_, shape) in zip(outs, spec.outputs))
    return parts[0] if len(parts) == 1 else parts


def _arms(*conds):
    """Row selectors of an if / elif ... / else chain over (n,) conditions: arm k
    takes the rows where condition k is the first that holds.  Each selector is
    None (no row), _ALL (every row) or an index array."""
    out, rest = [], None
    for k, c in enumerate(conds):
        take = c if rest is None else rest & c
        if not take.any():
            out.append(None)
        elif take.all():
            return out + [_ALL] + [None] * (len(conds) - k)
        else:
            out.append(np.flatnonzero(take))
        rest = ~c if rest is None else rest & ~c
    out.append(None if not rest.any() else _ALL if rest.all() else np.flatnonzero(rest))
    return out

