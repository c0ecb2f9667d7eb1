"""NumPy implementations of the attitude kernels (see the package docstring).

GENERATED FILE: written by `python -m derive` from
templates/python/numpy_module.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the
SymPy derivations in derive/.
Do not edit; change the derivation or the template and regenerate.

Each public function validates its inputs and dispatches to a flat
implementation over one array per input element: `_NAME_f64` / `_NAME_f32`
(if / else chains evaluate each arm only on the rows that take it) or, for a
single rotation, `_NAME_py` over Python floats (float64) or `_NAME_py32` over
np.float32 scalars (float32 arithmetic, the branches of `_NAME_f32`).
"""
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


# ---------------------------------------------------------------- float32 constants
# of the _NAME_py32 implementations: each literal rounded once to float32
_K_0_0 = _f32(0.0)
_K_0_0001984126984126984 = _f32(0.0001984126984126984)
_K_0_00026041666666666666 = _f32(0.00026041666666666666)
_K_0_001388888888888889 = _f32(0.001388888888888889)
_K_0_0026041666666666665 = _f32(0.0026041666666666665)
_K_0_008333333333333333 = _f32(0.008333333333333333)
_K_0_08333333333333333 = _f32(0.08333333333333333)
_K_0_125 = _f32(0.125)
_K_0_16666666666666666 = _f32(0.16666666666666666)
_K_0_2 = _f32(0.2)
_K_0_25 = _f32(0.25)
_K_0_45 = _f32(0.45)
_K_0_49603174603174605 = _f32(0.49603174603174605)
_K_0_5 = _f32(0.5)
_K_0_5010822510822511 = _f32(0.5010822510822511)
_K_0_5142857142857142 = _f32(0.5142857142857142)
_K_0_6666666666666666 = _f32(0.6666666666666666)
_K_0_8761904761904762 = _f32(0.8761904761904762)
_K_0_9865800865800866 = _f32(0.9865800865800866)
_K_1_0 = _f32(1.0)
_K_1_0416666666666667 = _f32(1.0416666666666667)
_K_1_2896825396825398 = _f32(1.2896825396825398)
_K_1_3382536530684679em11 = _f32(1.3382536530684679e-11)
_K_1_35 = _f32(1.35)
_K_1_3954464685812522em19 = _f32(1.3954464685812522e-19)
_K_1_5792207792207793 = _f32(1.5792207792207793)
_K_1_6956709956709957 = _f32(1.6956709956709957)
_K_1_7320508075688772 = _f32(1.7320508075688772)
_K_2_0 = _f32(2.0)
_K_2_038095238095238 = _f32(2.038095238095238)
_K_2_08767569878681em08 = _f32(2.08767569878681e-08)
_K_2_174868698558062em16 = _f32(2.174868698558062e-16)
_K_2_505210838544172em08 = _f32(2.505210838544172e-08)
_K_2_7281746031746033 = _f32(2.7281746031746033)
_K_3_306878306878307em05 = _f32(3.306878306878307e-05)
_K_3_3896802963225827em13 = _f32(3.3896802963225827e-13)
_K_3_4192640692640692 = _f32(3.4192640692640692)
_K_3_534707039629467em21 = _f32(3.534707039629467e-21)
_K_4194304_0 = _f32(4194304.0)
_K_5_284190138687493em10 = _f32(5.284190138687493e-10)
_K_5_5090028283602295em18 = _f32(5.5090028283602295e-18)
_K_6_283185307179586 = _f32(6.283185307179586)
_K_7_647163731819816em13 = _f32(7.647163731819816e-13)
_K_8_22063524662433em18 = _f32(8.22063524662433e-18)
_K_8_267195767195768em07 = _f32(8.267195767195768e-07)
_K_8_586062056277845em15 = _f32(8.586062056277845e-15)
_K_8_953517427037546em23 = _f32(8.953517427037546e-23)
_K_9_0 = _f32(9.0)
_K_m0_008333333333333333 = _f32(-0.008333333333333333)
_K_m0_020833333333333332 = _f32(-0.020833333333333332)
_K_m0_041666666666666664 = _f32(-0.041666666666666664)
_K_m0_08333333333333333 = _f32(-0.08333333333333333)
_K_m0_125 = _f32(-0.125)
_K_m0_16666666666666666 = _f32(-0.16666666666666666)
_K_m0_3333333333333333 = _f32(-0.3333333333333333)
_K_m1_0 = _f32(-1.0)
_K_m1_5707963267948966 = _f32(-1.5707963267948966)
_K_m1_6059043836821613em10 = _f32(-1.6059043836821613e-10)
_K_m2_7557319223985893em06 = _f32(-2.7557319223985893e-06)
_K_m2_8114572543455206em15 = _f32(-2.8114572543455206e-15)
_K_m3_141592653589793 = _f32(-3.141592653589793)


# ---------------------------------------------------------------- switch points
# the derived thresholds of the kernels, float64 and float32 values
# smallest |x|^2 with every term >= eps^2 |x|^2 normal: 2^(emin + 2p) (derive/scaling.py)
_SQ_LO_F64 = 1.8051943758648296e-276
_SQ_LO_F32 = _f32(3.3087225e-24)
# largest |x|^2 with every square, product and sum of up to 8 finite: 2^(emax - 3)
# (derive/scaling.py)
_SQ_HI_F64 = 1.1235582092889474e+307
_SQ_HI_F32 = _f32(2.1267648e+37)
# |phi|^2: first omitted term of cos(t/2) and sin(t/2)/t at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_ROTVEC_SMALL_F64 = 0.000136
_ROTVEC_SMALL_F32 = _f32(0.111)
# largest finite number of the format: |phi|^2 above it has overflowed (derive/scaling.py)
_FINITE_F64 = 1.7976931348623157e+308
_FINITE_F32 = _f32(3.4028235e+38)
# |v|^2 / w^2: first omitted term of atan(t)/t at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_ATAN_SMALL_F64 = 7.29e-06
_ATAN_SMALL_F32 = _f32(0.00593)
# gimbal lock: |M| / |P| (or |P| / |M|) at most one ulp of |P|, 2^(1-p) (2^-52 f64, 2^-23 f32)
_GIMBAL_LOCK_F64 = 2.220446049250313e-16
_GIMBAL_LOCK_F32 = _f32(1.1920929e-07)
# gimbal lock: n^2 (n = cos or sin of the middle angle) at most one ulp squared, 2^(2-2p)
_GIMBAL_LOCK_SQ_F64 = 4.930380657631324e-32
_GIMBAL_LOCK_SQ_F32 = _f32(1.4210855e-14)
# Euler rates: |det J| (cos or sin of the middle angle) at most one ulp of 1, 2^(1-p)
_RATE_LOCK_F64 = 2.220446049250313e-16
_RATE_LOCK_F32 = _f32(1.1920929e-07)
# |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_BORTZ_SMALL_F64 = 2.89
_BORTZ_SMALL_F32 = _f32(11.9)
# |phi|^2: first omitted term of sin(t)/t and (1-cos(t))/t^2 at most half an ulp of the value
# (f64 / f32), 3 digits rounded down (derive/series.py)
_JR_SMALL_F64 = 6.54e-05
_JR_SMALL_F32 = _f32(0.0531)
# |phi|^2: first omitted term of (t-sin(t))/t^3 at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_JR_SERIES_F64 = 2.07
_JR_SERIES_F32 = _f32(17.9)
# |phi|^2: first omitted term of (t/2)cot(t/2) at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_JRINV_SMALL_F64 = 0.000118
_JRINV_SMALL_F32 = _f32(0.0965)
# |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_JRINV_SERIES_F64 = 2.34
_JRINV_SERIES_F32 = _f32(10.7)
# two vectors: |u x w|^2 at most one ulp of 1 squared, 2^(2-2p): no axis in the data
_ANTIPARALLEL_F64 = 4.930380657631324e-32
_ANTIPARALLEL_F32 = _f32(1.4210855e-14)


# ---------------------------------------------------------------- kernels


def _skew_f64(v0, v1, v2):
    return (
        np.full_like(v0, 0),
        -v2,
        v1,
        v2,
        np.full_like(v0, 0),
        -v0,
        -v1,
        v0,
        np.full_like(v0, 0),
    )


_skew_f32 = _skew_f64


def _skew_py(v0, v1, v2):
    return (0, -v2, v1, v2, 0, -v0, -v1, v0, 0,)


def _skew_py32(v0, v1, v2):
    return (_K_0_0, -v2, v1, v2, _K_0_0, -v0, -v1, v0, _K_0_0,)


_SPEC_skew = _Spec(
    inputs=(('v', (3,)),),
    outputs=(('S', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_skew_py, py32=_skew_py32, f64=_skew_f64, f32=_skew_f32)


def skew(v):
    """Skew-symmetric cross-product matrix, [v]x b = v x b.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all v.
    Seed equation: 41.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    v : array_like, shape (..., 3)
        vector

    Returns
    -------
    S : ndarray, shape (..., 3, 3)
        [v]x

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_skew, (v,))


def _rodrigues_rotate_f64(k0, k1, k2, theta, v0, v1, v2):
    c = np.cos(theta)
    s = np.sin(theta)
    d = (1 - c)*(k0*v0 + k1*v1 + k2*v2)
    return (
        c*v0 + d*k0 + s*(k1*v2 - k2*v1),
        c*v1 + d*k1 + s*(-k0*v2 + k2*v0),
        c*v2 + d*k2 + s*(k0*v1 - k1*v0),
    )


_rodrigues_rotate_f32 = _rodrigues_rotate_f64


def _rodrigues_rotate_py(k0, k1, k2, theta, v0, v1, v2):
    c = math.cos(theta)
    s = math.sin(theta)
    d = (1 - c)*(k0*v0 + k1*v1 + k2*v2)
    return (
        c*v0 + d*k0 + s*(k1*v2 - k2*v1),
        c*v1 + d*k1 + s*(-k0*v2 + k2*v0),
        c*v2 + d*k2 + s*(k0*v1 - k1*v0),
    )


def _rodrigues_rotate_py32(k0, k1, k2, theta, v0, v1, v2):
    c = _f32(math.cos(theta))
    s = _f32(math.sin(theta))
    d = (_K_1_0 - c)*(k0*v0 + k1*v1 + k2*v2)
    return (
        c*v0 + d*k0 + s*(k1*v2 - k2*v1),
        c*v1 + d*k1 + s*(-k0*v2 + k2*v0),
        c*v2 + d*k2 + s*(k0*v1 - k1*v0),
    )


_SPEC_rodrigues_rotate = _Spec(
    inputs=(('k', (3,)), ('theta', ()), ('v', (3,))),
    outputs=(('v_rot', (3,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_rodrigues_rotate_py, py32=_rodrigues_rotate_py32, f64=_rodrigues_rotate_f64, f32=_rodrigues_rotate_f32)


def rodrigues_rotate(k, theta, v, *, tol=None):
    """Rotate v by theta about the unit axis k (Rodrigues).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1 (||k| - 1| <= tol, then normalised checked).
    Seed equation: 1, 10.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    k : array_like, shape (..., 3)
        unit rotation axis
    theta : array_like, shape (...)
        rotation angle [rad]
    v : array_like, shape (..., 3)
        vector
    tol : float, optional
        largest accepted ||k| - 1|, 0 <= tol < 1 (default 0.001); an accepted k is used
        as k / |k|.

    Returns
    -------
    v_rot : ndarray, shape (..., 3)
        rotated vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); k not of unit norm (||k| - 1| >
        tol).
    """
    return _run(_SPEC_rodrigues_rotate, (k, theta, v,), tol)


def _axis_angle_to_dcm_f64(k0, k1, k2, theta):
    c = np.cos(theta)
    s = np.sin(theta)
    oc = 1 - c
    zt7 = k1*k2*oc
    zt0 = 1 - oc
    zt1 = k2*s
    zt2 = k0*oc
    zt3 = k1*zt2
    zt4 = k1*s
    zt5 = k2*zt2
    zt6 = k0*s
    return (
        (k0*k0)*oc + zt0,
        -zt1 + zt3,
        zt4 + zt5,
        zt1 + zt3,
        (k1*k1)*oc + zt0,
        -zt6 + zt7,
        -zt4 + zt5,
        zt6 + zt7,
        (k2*k2)*oc + zt0,
    )


_axis_angle_to_dcm_f32 = _axis_angle_to_dcm_f64


def _axis_angle_to_dcm_py(k0, k1, k2, theta):
    c = math.cos(theta)
    s = math.sin(theta)
    oc = 1 - c
    zt7 = k1*k2*oc
    zt0 = 1 - oc
    zt1 = k2*s
    zt2 = k0*oc
    zt3 = k1*zt2
    zt4 = k1*s
    zt5 = k2*zt2
    zt6 = k0*s
    return (
        (k0*k0)*oc + zt0,
        -zt1 + zt3,
        zt4 + zt5,
        zt1 + zt3,
        (k1*k1)*oc + zt0,
        -zt6 + zt7,
        -zt4 + zt5,
        zt6 + zt7,
        (k2*k2)*oc + zt0,
    )


def _axis_angle_to_dcm_py32(k0, k1, k2, theta):
    c = _f32(math.cos(theta))
    s = _f32(math.sin(theta))
    oc = _K_1_0 - c
    zt7 = k1*k2*oc
    zt0 = _K_1_0 - oc
    zt1 = k2*s
    zt2 = k0*oc
    zt3 = k1*zt2
    zt4 = k1*s
    zt5 = k2*zt2
    zt6 = k0*s
    return (
        (k0*k0)*oc + zt0,
        -zt1 + zt3,
        zt4 + zt5,
        zt1 + zt3,
        (k1*k1)*oc + zt0,
        -zt6 + zt7,
        -zt4 + zt5,
        zt6 + zt7,
        (k2*k2)*oc + zt0,
    )


_SPEC_axis_angle_to_dcm = _Spec(
    inputs=(('k', (3,)), ('theta', ())),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_axis_angle_to_dcm_py, py32=_axis_angle_to_dcm_py32, f64=_axis_angle_to_dcm_f64, f32=_axis_angle_to_dcm_f32)


def axis_angle_to_dcm(k, theta, *, tol=None):
    """DCM of the rotation by theta about the unit axis k.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1 (||k| - 1| <= tol, then normalised checked).
    Seed equation: 2.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    k : array_like, shape (..., 3)
        unit rotation axis
    theta : array_like, shape (...)
        rotation angle [rad]
    tol : float, optional
        largest accepted ||k| - 1|, 0 <= tol < 1 (default 0.001); an accepted k is used
        as k / |k|.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); k not of unit norm (||k| - 1| >
        tol).
    """
    return _run(_SPEC_axis_angle_to_dcm, (k, theta,), tol)


def _axis_angle_to_quat_f64(k0, k1, k2, theta):
    zt0 = 0.5*theta
    c = np.cos(zt0)
    s = np.sin(zt0)
    return (c, k0*s, k1*s, k2*s,)


_axis_angle_to_quat_f32 = _axis_angle_to_quat_f64


def _axis_angle_to_quat_py(k0, k1, k2, theta):
    zt0 = 0.5*theta
    c = math.cos(zt0)
    s = math.sin(zt0)
    return (c, k0*s, k1*s, k2*s,)


def _axis_angle_to_quat_py32(k0, k1, k2, theta):
    zt0 = _K_0_5*theta
    c = _f32(math.cos(zt0))
    s = _f32(math.sin(zt0))
    return (c, k0*s, k1*s, k2*s,)


_SPEC_axis_angle_to_quat = _Spec(
    inputs=(('k', (3,)), ('theta', ())),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_axis_angle_to_quat_py, py32=_axis_angle_to_quat_py32, f64=_axis_angle_to_quat_f64, f32=_axis_angle_to_quat_f32)


def axis_angle_to_quat(k, theta, *, tol=None):
    """Quaternion cos(theta/2) + k sin(theta/2).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |k| = 1 (||k| - 1| <= tol, then normalised checked).
    Seed equation: 29, 30.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    k : array_like, shape (..., 3)
        unit rotation axis
    theta : array_like, shape (...)
        rotation angle [rad]
    tol : float, optional
        largest accepted ||k| - 1|, 0 <= tol < 1 (default 0.001); an accepted k is used
        as k / |k|.

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); k not of unit norm (||k| - 1| >
        tol).
    """
    return _run(_SPEC_axis_angle_to_quat, (k, theta,), tol)


def _quat_to_dcm_f64(q0, q1, q2, q3):
    t1 = 2*q1
    t2 = 2*q2
    t3 = 2*q3
    zt6 = q1*t2
    zt7 = q1*t3
    zt8 = q2*t3
    zt0 = q2*t2
    zt1 = q3*t3 - 1
    zt2 = q0*t3
    zt3 = q0*t2
    zt4 = q1*t1
    zt5 = q0*t1
    return (
        -zt0 - zt1,
        -zt2 + zt6,
        zt3 + zt7,
        zt2 + zt6,
        -zt1 - zt4,
        -zt5 + zt8,
        -zt3 + zt7,
        zt5 + zt8,
        -zt0 - zt4 + 1,
    )


_quat_to_dcm_f32 = _quat_to_dcm_f64


_quat_to_dcm_py = _quat_to_dcm_f64


def _quat_to_dcm_py32(q0, q1, q2, q3):
    t1 = _K_2_0*q1
    t2 = _K_2_0*q2
    t3 = _K_2_0*q3
    zt6 = q1*t2
    zt7 = q1*t3
    zt8 = q2*t3
    zt0 = q2*t2
    zt1 = q3*t3 + _K_m1_0
    zt2 = q0*t3
    zt3 = q0*t2
    zt4 = q1*t1
    zt5 = q0*t1
    return (
        -zt0 - zt1,
        -zt2 + zt6,
        zt3 + zt7,
        zt2 + zt6,
        -zt1 - zt4,
        -zt5 + zt8,
        -zt3 + zt7,
        zt5 + zt8,
        -zt0 - zt4 + _K_1_0,
    )


_SPEC_quat_to_dcm = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_quat_to_dcm_py, py32=_quat_to_dcm_py32, f64=_quat_to_dcm_f64, f32=_quat_to_dcm_f32)


def quat_to_dcm(q, *, tol=None):
    """DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1 (||q| - 1| <= tol, then normalised checked).
    Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    tol : float, optional
        largest accepted ||q| - 1|, 0 <= tol < 1 (default 0.001); an accepted q is used
        as q / |q|.

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q not of unit norm (||q| - 1| >
        tol).
    """
    return _run(_SPEC_quat_to_dcm, (q,), tol)


def _quat_multiply_f64(p0, p1, p2, p3, q0, q1, q2, q3):
    return (
        p0*q0 - p1*q1 - p2*q2 - p3*q3,
        p0*q1 + p1*q0 + p2*q3 - p3*q2,
        p0*q2 - p1*q3 + p2*q0 + p3*q1,
        p0*q3 + p1*q2 - p2*q1 + p3*q0,
    )


_quat_multiply_f32 = _quat_multiply_f64


_quat_multiply_py = _quat_multiply_f64


_quat_multiply_py32 = _quat_multiply_f64


_SPEC_quat_multiply = _Spec(
    inputs=(('p', (4,)), ('q', (4,))),
    outputs=(('r', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_quat_multiply_py, py32=_quat_multiply_py32, f64=_quat_multiply_f64, f32=_quat_multiply_f32)


def quat_multiply(p, q):
    """Hamilton product p (x) q.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all p, q.
    Seed equation: 32.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    p : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    r : ndarray, shape (..., 4)
        p (x) q

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_quat_multiply, (p, q,))


def _quat_conjugate_f64(q0, q1, q2, q3):
    return (q0, -q1, -q2, -q3,)


_quat_conjugate_f32 = _quat_conjugate_f64


_quat_conjugate_py = _quat_conjugate_f64


_quat_conjugate_py32 = _quat_conjugate_f64


_SPEC_quat_conjugate = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('qc', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_quat_conjugate_py, py32=_quat_conjugate_py32, f64=_quat_conjugate_f64, f32=_quat_conjugate_f32)


def quat_conjugate(q):
    """Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all q.
    Seed equation: 33.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    qc : ndarray, shape (..., 4)
        q*

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_quat_conjugate, (q,))


def _quat_normalize_f64(q0, q1, q2, q3):
    n2r = (q0*q0) + (q1*q1) + (q2*q2) + (q3*q3)
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # b0, b1, b2, b3, n2: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    b0 = np.empty_like(q0)
    b1 = np.empty_like(q0)
    b2 = np.empty_like(q0)
    b3 = np.empty_like(q0)
    n2 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        n2r_s = n2r[_m]
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        b0[_m] = q0_s
        b1[_m] = q1_s
        b2[_m] = q2_s
        b3[_m] = q3_s
        n2[_m] = n2r_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        b0[_m] = u0_s
        b1[_m] = u1_s
        b2[_m] = u2_s
        b3[_m] = u3_s
        n2[_m] = (u0_s*u0_s) + (u1_s*u1_s) + (u2_s*u2_s) + (u3_s*u3_s)
    inv = (1/np.sqrt(n2))
    return (b0*inv, b1*inv, b2*inv, b3*inv,)


def _quat_normalize_f32(q0, q1, q2, q3):
    n2r = (q0*q0) + (q1*q1) + (q2*q2) + (q3*q3)
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # b0, b1, b2, b3, n2: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    b0 = np.empty_like(q0)
    b1 = np.empty_like(q0)
    b2 = np.empty_like(q0)
    b3 = np.empty_like(q0)
    n2 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        n2r_s = n2r[_m]
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        b0[_m] = q0_s
        b1[_m] = q1_s
        b2[_m] = q2_s
        b3[_m] = q3_s
        n2[_m] = n2r_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        b0[_m] = u0_s
        b1[_m] = u1_s
        b2[_m] = u2_s
        b3[_m] = u3_s
        n2[_m] = (u0_s*u0_s) + (u1_s*u1_s) + (u2_s*u2_s) + (u3_s*u3_s)
    inv = (1/np.sqrt(n2))
    return (b0*inv, b1*inv, b2*inv, b3*inv,)


def _quat_normalize_py(q0, q1, q2, q3):
    n2r = (q0*q0) + (q1*q1) + (q2*q2) + (q3*q3)
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        b0 = q0
        b1 = q1
        b2 = q2
        b3 = q3
        n2 = n2r
    else:  # from the rescaled x
        b0 = u0
        b1 = u1
        b2 = u2
        b3 = u3
        n2 = (u0*u0) + (u1*u1) + (u2*u2) + (u3*u3)
    inv = (1/math.sqrt(n2))
    return (b0*inv, b1*inv, b2*inv, b3*inv,)


def _quat_normalize_py32(q0, q1, q2, q3):
    n2r = (q0*q0) + (q1*q1) + (q2*q2) + (q3*q3)
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        b0 = q0
        b1 = q1
        b2 = q2
        b3 = q3
        n2 = n2r
    else:  # from the rescaled x
        b0 = u0
        b1 = u1
        b2 = u2
        b3 = u3
        n2 = (u0*u0) + (u1*u1) + (u2*u2) + (u3*u3)
    inv = (_K_1_0/_f32(math.sqrt(n2)))
    return (b0*inv, b1*inv, b2*inv, b3*inv,)


_SPEC_quat_normalize = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('qn', (4,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_normalize_py, py32=_quat_normalize_py32, f64=_quat_normalize_f64, f32=_quat_normalize_f32)


def quat_normalize(q):
    """q / |q|.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: 30.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        non-zero quaternion

    Returns
    -------
    qn : ndarray, shape (..., 4)
        q / |q|

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_normalize, (q,))


def _quat_rotate_f64(q0, q1, q2, q3, v0, v1, v2):
    tx = q2*v2 - q3*v1
    ty = -q1*v2 + q3*v0
    tz = q1*v1 - q2*v0
    sx = q0*tx + q2*tz - q3*ty
    sy = q0*ty - q1*tz + q3*tx
    sz = q0*tz + q1*ty - q2*tx
    gx = sx + 0.5*v0
    gy = sy + 0.5*v1
    gz = sz + 0.5*v2
    return ((gx + gx), (gy + gy), (gz + gz),)


_quat_rotate_f32 = _quat_rotate_f64


_quat_rotate_py = _quat_rotate_f64


def _quat_rotate_py32(q0, q1, q2, q3, v0, v1, v2):
    tx = q2*v2 - q3*v1
    ty = -q1*v2 + q3*v0
    tz = q1*v1 - q2*v0
    sx = q0*tx + q2*tz - q3*ty
    sy = q0*ty - q1*tz + q3*tx
    sz = q0*tz + q1*ty - q2*tx
    gx = sx + _K_0_5*v0
    gy = sy + _K_0_5*v1
    gz = sz + _K_0_5*v2
    return ((gx + gx), (gy + gy), (gz + gz),)


_SPEC_quat_rotate = _Spec(
    inputs=(('q', (4,)), ('v', (3,))),
    outputs=(('v_rot', (3,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_quat_rotate_py, py32=_quat_rotate_py32, f64=_quat_rotate_f64, f32=_quat_rotate_f32)


def quat_rotate(q, v, *, tol=None):
    """Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x
    v) + u x (u x v) (one rounding, no intermediate overflow).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1 (||q| - 1| <= tol, then normalised checked).
    Seed equation: 33.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    v : array_like, shape (..., 3)
        vector
    tol : float, optional
        largest accepted ||q| - 1|, 0 <= tol < 1 (default 0.001); an accepted q is used
        as q / |q|.

    Returns
    -------
    v_rot : ndarray, shape (..., 3)
        q (x) v (x) q*

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q not of unit norm (||q| - 1| >
        tol).
    """
    return _run(_SPEC_quat_rotate, (q, v,), tol)


def _dcm_to_quat_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    zt0 = R11 + R22
    sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0
    hp = R00 + 1
    hs = zt0
    hm = 1 - R00
    hd = R11 - R22
    t0 = hp + hs
    t1 = hp - hs
    t2 = hd + hm
    t3 = -hd + hm
    # qw, qx, qy, qz: q0 largest | q1 largest | q2 largest | q3 largest
    _arm = _arms((t0 >= t1) & (t0 >= t2) & (t0 >= t3), (t1 >= t2) & (t1 >= t3), (t2 >= t3),)
    qw = np.empty_like(R00)
    qx = np.empty_like(R00)
    qy = np.empty_like(R00)
    qz = np.empty_like(R00)
    _m = _arm[0]  # q0 largest
    if _m is not None:
        R01_s = R01[_m]
        R02_s = R02[_m]
        R10_s = R10[_m]
        R12_s = R12[_m]
        R20_s = R20[_m]
        R21_s = R21[_m]
        t0_s = t0[_m]
        zt1 = np.sqrt(t0_s)
        zt2 = 0.5/zt1
        qw[_m] = 0.5*zt1
        qx[_m] = zt2*(-R12_s + R21_s)
        qy[_m] = zt2*(R02_s - R20_s)
        qz[_m] = zt2*(-R01_s + R10_s)
    _m = _arm[1]  # q1 largest
    if _m is not None:
        R01_s = R01[_m]
        R02_s = R02[_m]
        R10_s = R10[_m]
        R12_s = R12[_m]
        R20_s = R20[_m]
        R21_s = R21[_m]
        t1_s = t1[_m]
        zt3 = np.sqrt(t1_s)
        zt4 = 0.5/zt3
        qw[_m] = zt4*(-R12_s + R21_s)
        qx[_m] = 0.5*zt3
        qy[_m] = zt4*(R01_s + R10_s)
        qz[_m] = zt4*(R02_s + R20_s)
    _m = _arm[2]  # q2 largest
    if _m is not None:
        R01_s = R01[_m]
        R02_s = R02[_m]
        R10_s = R10[_m]
        R12_s = R12[_m]
        R20_s = R20[_m]
        R21_s = R21[_m]
        t2_s = t2[_m]
        zt5 = np.sqrt(t2_s)
        zt6 = 0.5/zt5
        qw[_m] = zt6*(R02_s - R20_s)
        qx[_m] = zt6*(R01_s + R10_s)
        qy[_m] = 0.5*zt5
        qz[_m] = zt6*(R12_s + R21_s)
    _m = _arm[3]  # q3 largest
    if _m is not None:
        R01_s = R01[_m]
        R02_s = R02[_m]
        R10_s = R10[_m]
        R12_s = R12[_m]
        R20_s = R20[_m]
        R21_s = R21[_m]
        t3_s = t3[_m]
        zt7 = np.sqrt(t3_s)
        zt8 = 0.5/zt7
        qw[_m] = zt8*(-R01_s + R10_s)
        qx[_m] = zt8*(R02_s + R20_s)
        qy[_m] = zt8*(R12_s + R21_s)
        qz[_m] = 0.5*zt7
    # w, x, y, z: w < 0 | w >= 0 | non-finite entry: NaN
    _arm = _arms((qw < 0) & (np.abs(sum9) <= 9), (np.abs(sum9) <= 9),)
    w = np.empty_like(R00)
    x = np.empty_like(R00)
    y = np.empty_like(R00)
    z = np.empty_like(R00)
    _m = _arm[0]  # w < 0
    if _m is not None:
        qw_s = qw[_m]
        qx_s = qx[_m]
        qy_s = qy[_m]
        qz_s = qz[_m]
        w[_m] = -qw_s
        x[_m] = -qx_s
        y[_m] = -qy_s
        z[_m] = -qz_s
    _m = _arm[1]  # w >= 0
    if _m is not None:
        qw_s = qw[_m]
        qx_s = qx[_m]
        qy_s = qy[_m]
        qz_s = qz[_m]
        w[_m] = qw_s
        x[_m] = qx_s
        y[_m] = qy_s
        z[_m] = qz_s
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        w[_m] = np.nan
        x[_m] = np.nan
        y[_m] = np.nan
        z[_m] = np.nan
    return (w, x, y, z,)


_dcm_to_quat_f32 = _dcm_to_quat_f64


def _dcm_to_quat_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    zt0 = R11 + R22
    sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0
    hp = R00 + 1
    hs = zt0
    hm = 1 - R00
    hd = R11 - R22
    t0 = hp + hs
    t1 = hp - hs
    t2 = hd + hm
    t3 = -hd + hm
    if (t0 >= t1) and (t0 >= t2) and (t0 >= t3):  # q0 largest
        zt1 = math.sqrt(t0)
        zt2 = 0.5/zt1
        qw = 0.5*zt1
        qx = zt2*(-R12 + R21)
        qy = zt2*(R02 - R20)
        qz = zt2*(-R01 + R10)
    elif (t1 >= t2) and (t1 >= t3):  # q1 largest
        zt3 = math.sqrt(t1)
        zt4 = 0.5/zt3
        qw = zt4*(-R12 + R21)
        qx = 0.5*zt3
        qy = zt4*(R01 + R10)
        qz = zt4*(R02 + R20)
    elif (t2 >= t3):  # q2 largest
        zt5 = math.sqrt(t2)
        zt6 = 0.5/zt5
        qw = zt6*(R02 - R20)
        qx = zt6*(R01 + R10)
        qy = 0.5*zt5
        qz = zt6*(R12 + R21)
    else:  # q3 largest
        zt7 = math.sqrt(t3)
        zt8 = 0.5/zt7
        qw = zt8*(-R01 + R10)
        qx = zt8*(R02 + R20)
        qy = zt8*(R12 + R21)
        qz = 0.5*zt7
    if (abs(sum9) <= 9) and (qw < 0):  # w < 0
        w = -qw
        x = -qx
        y = -qy
        z = -qz
    elif (abs(sum9) <= 9):  # w >= 0
        w = qw
        x = qx
        y = qy
        z = qz
    else:  # non-finite entry: NaN
        w = math.nan
        x = math.nan
        y = math.nan
        z = math.nan
    return (w, x, y, z,)


def _dcm_to_quat_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    zt0 = R11 + R22
    sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0
    hp = R00 + _K_1_0
    hs = zt0
    hm = _K_1_0 - R00
    hd = R11 - R22
    t0 = hp + hs
    t1 = hp - hs
    t2 = hd + hm
    t3 = -hd + hm
    if (t0 >= t1) and (t0 >= t2) and (t0 >= t3):  # q0 largest
        zt1 = _f32(math.sqrt(t0))
        zt2 = _K_0_5/zt1
        qw = _K_0_5*zt1
        qx = zt2*(-R12 + R21)
        qy = zt2*(R02 - R20)
        qz = zt2*(-R01 + R10)
    elif (t1 >= t2) and (t1 >= t3):  # q1 largest
        zt3 = _f32(math.sqrt(t1))
        zt4 = _K_0_5/zt3
        qw = zt4*(-R12 + R21)
        qx = _K_0_5*zt3
        qy = zt4*(R01 + R10)
        qz = zt4*(R02 + R20)
    elif (t2 >= t3):  # q2 largest
        zt5 = _f32(math.sqrt(t2))
        zt6 = _K_0_5/zt5
        qw = zt6*(R02 - R20)
        qx = zt6*(R01 + R10)
        qy = _K_0_5*zt5
        qz = zt6*(R12 + R21)
    else:  # q3 largest
        zt7 = _f32(math.sqrt(t3))
        zt8 = _K_0_5/zt7
        qw = zt8*(-R01 + R10)
        qx = zt8*(R02 + R20)
        qy = zt8*(R12 + R21)
        qz = _K_0_5*zt7
    if (_f32(abs(sum9)) <= _K_9_0) and (qw < _K_0_0):  # w < 0
        w = -qw
        x = -qx
        y = -qy
        z = -qz
    elif (_f32(abs(sum9)) <= _K_9_0):  # w >= 0
        w = qw
        x = qx
        y = qy
        z = qz
    else:  # non-finite entry: NaN
        w = math.nan
        x = math.nan
        y = math.nan
        z = math.nan
    return (w, x, y, z,)


_SPEC_dcm_to_quat = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_quat_py, py32=_dcm_to_quat_py32, f64=_dcm_to_quat_f64, f32=_dcm_to_quat_f32)


def dcm_to_quat(R, *, tol=None):
    """Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2,
    4y^2, 4z^2), w >= 0; exact at 180 degrees.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: 31 (inverted).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    q : ndarray, shape (..., 4)
        quaternion [w, x, y, z], w >= 0

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_quat, (R,), tol)


def _rotvec_to_quat_f64(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    # u0, u1, u2, mh: |phi|^2 finite: unused | |phi|^2 overflows
    _arm = _arms((t2 <= _FINITE_F64),)
    u0 = np.empty_like(phi0)
    u1 = np.empty_like(phi0)
    u2 = np.empty_like(phi0)
    mh = np.empty_like(phi0)
    _m = _arm[0]  # |phi|^2 finite: unused
    if _m is not None:
        u0[_m] = 0
        u1[_m] = 0
        u2[_m] = 0
        mh[_m] = 0
    _m = _arm[1]  # |phi|^2 overflows
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        zt0 = np.abs(phi0_s)
        zt1 = np.abs(phi1_s)
        zt2 = np.abs(phi2_s)
        zt3 = (1/((0.25*zt0 + 0.25*zt1 + 0.25*zt2)))
        u0[_m] = phi0_s*zt3
        u1[_m] = phi1_s*zt3
        u2[_m] = phi2_s*zt3
        mh[_m] = 0.125*zt0 + 0.125*zt1 + 0.125*zt2
    # w, x, y, z: Taylor | closed form | |phi|^2 overflows (also NaN, inf)
    _arm = _arms((t2 < _ROTVEC_SMALL_F64), (t2 <= _FINITE_F64),)
    w = np.empty_like(phi0)
    x = np.empty_like(phi0)
    y = np.empty_like(phi0)
    z = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        t2_s = t2[_m]
        zt4 = t2_s*(0.00026041666666666666*t2_s - 0.020833333333333332) + 0.5
        w[_m] = t2_s*(0.0026041666666666665*t2_s - 0.125) + 1
        x[_m] = phi0_s*zt4
        y[_m] = phi1_s*zt4
        z[_m] = phi2_s*zt4
    _m = _arm[1]  # closed form
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        t2_s = t2[_m]
        zt5 = np.sqrt(t2_s)
        zt6 = 0.5*zt5
        zt7 = np.sin(zt6)/zt5
        w[_m] = np.cos(zt6)
        x[_m] = phi0_s*zt7
        y[_m] = phi1_s*zt7
        z[_m] = phi2_s*zt7
    _m = _arm[2]  # |phi|^2 overflows (also NaN, inf)
    if _m is not None:
        mh_s = mh[_m]
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        zt8 = np.sqrt((u0_s*u0_s) + (u1_s*u1_s) + (u2_s*u2_s))
        zt9 = mh_s*zt8
        zt10 = np.sin(zt9)/zt8
        w[_m] = np.cos(zt9)
        x[_m] = u0_s*zt10
        y[_m] = u1_s*zt10
        z[_m] = u2_s*zt10
    return (w, x, y, z,)


def _rotvec_to_quat_f32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    # u0, u1, u2, mh: |phi|^2 finite: unused | |phi|^2 overflows
    _arm = _arms((t2 <= _FINITE_F32),)
    u0 = np.empty_like(phi0)
    u1 = np.empty_like(phi0)
    u2 = np.empty_like(phi0)
    mh = np.empty_like(phi0)
    _m = _arm[0]  # |phi|^2 finite: unused
    if _m is not None:
        u0[_m] = 0
        u1[_m] = 0
        u2[_m] = 0
        mh[_m] = 0
    _m = _arm[1]  # |phi|^2 overflows
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        zt0 = np.abs(phi0_s)
        zt1 = np.abs(phi1_s)
        zt2 = np.abs(phi2_s)
        zt3 = (1/((0.25*zt0 + 0.25*zt1 + 0.25*zt2)))
        u0[_m] = phi0_s*zt3
        u1[_m] = phi1_s*zt3
        u2[_m] = phi2_s*zt3
        mh[_m] = 0.125*zt0 + 0.125*zt1 + 0.125*zt2
    # w, x, y, z: Taylor | closed form | |phi|^2 overflows (also NaN, inf)
    _arm = _arms((t2 < _ROTVEC_SMALL_F32), (t2 <= _FINITE_F32),)
    w = np.empty_like(phi0)
    x = np.empty_like(phi0)
    y = np.empty_like(phi0)
    z = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        t2_s = t2[_m]
        zt4 = t2_s*(0.00026041666666666666*t2_s - 0.020833333333333332) + 0.5
        w[_m] = t2_s*(0.0026041666666666665*t2_s - 0.125) + 1
        x[_m] = phi0_s*zt4
        y[_m] = phi1_s*zt4
        z[_m] = phi2_s*zt4
    _m = _arm[1]  # closed form
    if _m is not None:
        phi0_s = phi0[_m]
        phi1_s = phi1[_m]
        phi2_s = phi2[_m]
        t2_s = t2[_m]
        zt5 = np.sqrt(t2_s)
        zt6 = 0.5*zt5
        zt7 = np.sin(zt6)/zt5
        w[_m] = np.cos(zt6)
        x[_m] = phi0_s*zt7
        y[_m] = phi1_s*zt7
        z[_m] = phi2_s*zt7
    _m = _arm[2]  # |phi|^2 overflows (also NaN, inf)
    if _m is not None:
        mh_s = mh[_m]
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        zt8 = np.sqrt((u0_s*u0_s) + (u1_s*u1_s) + (u2_s*u2_s))
        zt9 = mh_s*zt8
        zt10 = np.sin(zt9)/zt8
        w[_m] = np.cos(zt9)
        x[_m] = u0_s*zt10
        y[_m] = u1_s*zt10
        z[_m] = u2_s*zt10
    return (w, x, y, z,)


def _rotvec_to_quat_py(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    if (t2 <= _FINITE_F64):  # |phi|^2 finite: unused
        u0 = 0
        u1 = 0
        u2 = 0
        mh = 0
    else:  # |phi|^2 overflows
        zt0 = abs(phi0)
        zt1 = abs(phi1)
        zt2 = abs(phi2)
        zt3 = (1/((0.25*zt0 + 0.25*zt1 + 0.25*zt2)))
        u0 = phi0*zt3
        u1 = phi1*zt3
        u2 = phi2*zt3
        mh = 0.125*zt0 + 0.125*zt1 + 0.125*zt2
    if (t2 < _ROTVEC_SMALL_F64):  # Taylor
        zt4 = t2*(0.00026041666666666666*t2 - 0.020833333333333332) + 0.5
        w = t2*(0.0026041666666666665*t2 - 0.125) + 1
        x = phi0*zt4
        y = phi1*zt4
        z = phi2*zt4
    elif (t2 <= _FINITE_F64):  # closed form
        zt5 = math.sqrt(t2)
        zt6 = 0.5*zt5
        zt7 = math.sin(zt6)/zt5
        w = math.cos(zt6)
        x = phi0*zt7
        y = phi1*zt7
        z = phi2*zt7
    else:  # |phi|^2 overflows (also NaN, inf)
        zt8 = math.sqrt((u0*u0) + (u1*u1) + (u2*u2))
        zt9 = mh*zt8
        zt10 = math.sin(zt9)/zt8
        w = math.cos(zt9)
        x = u0*zt10
        y = u1*zt10
        z = u2*zt10
    return (w, x, y, z,)


def _rotvec_to_quat_py32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    if (t2 <= _FINITE_F32):  # |phi|^2 finite: unused
        u0 = _K_0_0
        u1 = _K_0_0
        u2 = _K_0_0
        mh = _K_0_0
    else:  # |phi|^2 overflows
        zt0 = _f32(abs(phi0))
        zt1 = _f32(abs(phi1))
        zt2 = _f32(abs(phi2))
        zt3 = (_K_1_0/((_K_0_25*zt0 + _K_0_25*zt1 + _K_0_25*zt2)))
        u0 = phi0*zt3
        u1 = phi1*zt3
        u2 = phi2*zt3
        mh = _K_0_125*zt0 + _K_0_125*zt1 + _K_0_125*zt2
    if (t2 < _ROTVEC_SMALL_F32):  # Taylor
        zt4 = t2*(_K_0_00026041666666666666*t2 + _K_m0_020833333333333332) + _K_0_5
        w = t2*(_K_0_0026041666666666665*t2 + _K_m0_125) + _K_1_0
        x = phi0*zt4
        y = phi1*zt4
        z = phi2*zt4
    elif (t2 <= _FINITE_F32):  # closed form
        zt5 = _f32(math.sqrt(t2))
        zt6 = _K_0_5*zt5
        zt7 = _f32(math.sin(zt6))/zt5
        w = _f32(math.cos(zt6))
        x = phi0*zt7
        y = phi1*zt7
        z = phi2*zt7
    else:  # |phi|^2 overflows (also NaN, inf)
        zt8 = _f32(math.sqrt((u0*u0) + (u1*u1) + (u2*u2)))
        zt9 = mh*zt8
        zt10 = _f32(math.sin(zt9))/zt8
        w = _f32(math.cos(zt9))
        x = u0*zt10
        y = u1*zt10
        z = u2*zt10
    return (w, x, y, z,)


_SPEC_rotvec_to_quat = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_rotvec_to_quat_py, py32=_rotvec_to_quat_py32, f64=_rotvec_to_quat_f64, f32=_rotvec_to_quat_f32)


def rotvec_to_quat(phi):
    """Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|],
    Taylor form below the derived switch point.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.
    Seed equation: 29, 23.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion [w, x, y, z], w = cos(|phi|/2)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rotvec_to_quat, (phi,))


def _rotvec_to_dcm_f64(phi0, phi1, phi2):
    qw, qx, qy, qz = _rotvec_to_quat_f64(phi0, phi1, phi2)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = _quat_to_dcm_f64(qw, qx, qy, qz)
    return (r0, r1, r2, r3, r4, r5, r6, r7, r8,)


def _rotvec_to_dcm_f32(phi0, phi1, phi2):
    qw, qx, qy, qz = _rotvec_to_quat_f32(phi0, phi1, phi2)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = _quat_to_dcm_f64(qw, qx, qy, qz)
    return (r0, r1, r2, r3, r4, r5, r6, r7, r8,)


def _rotvec_to_dcm_py(phi0, phi1, phi2):
    qw, qx, qy, qz = _rotvec_to_quat_py(phi0, phi1, phi2)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = _quat_to_dcm_f64(qw, qx, qy, qz)
    return (r0, r1, r2, r3, r4, r5, r6, r7, r8,)


def _rotvec_to_dcm_py32(phi0, phi1, phi2):
    qw, qx, qy, qz = _rotvec_to_quat_py32(phi0, phi1, phi2)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = _quat_to_dcm_py32(qw, qx, qy, qz)
    return (r0, r1, r2, r3, r4, r5, r6, r7, r8,)


_SPEC_rotvec_to_dcm = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_rotvec_to_dcm_py, py32=_rotvec_to_dcm_py32, f64=_rotvec_to_dcm_f64, f32=_rotvec_to_dcm_f32)


def rotvec_to_dcm(phi):
    """DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2,
    evaluated as R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.
    Seed equation: 22, 24, 37.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rotvec_to_dcm, (phi,))


def _rotvec_to_dcm_small_f64(phi0, phi1, phi2):
    return (
        np.full_like(phi0, 1),
        -phi2,
        phi1,
        phi2,
        np.full_like(phi0, 1),
        -phi0,
        -phi1,
        phi0,
        np.full_like(phi0, 1),
    )


_rotvec_to_dcm_small_f32 = _rotvec_to_dcm_small_f64


def _rotvec_to_dcm_small_py(phi0, phi1, phi2):
    return (1, -phi2, phi1, phi2, 1, -phi0, -phi1, phi0, 1,)


def _rotvec_to_dcm_small_py32(phi0, phi1, phi2):
    return (_K_1_0, -phi2, phi1, phi2, _K_1_0, -phi0, -phi1, phi0, _K_1_0,)


_SPEC_rotvec_to_dcm_small = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_rotvec_to_dcm_small_py, py32=_rotvec_to_dcm_small_py32, f64=_rotvec_to_dcm_small_f64, f32=_rotvec_to_dcm_small_f32)


def rotvec_to_dcm_small(phi):
    """First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: small |phi| (assumed, not checked).
    Seed equation: 25 (approximation).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rotvec_to_dcm_small, (phi,))


def _quat_to_rotvec_f64(q0, q1, q2, q3):
    # a0, a1, a2, a3: w < 0 | w >= 0
    _arm = _arms((q0 < 0),)
    a0 = np.empty_like(q0)
    a1 = np.empty_like(q0)
    a2 = np.empty_like(q0)
    a3 = np.empty_like(q0)
    _m = _arm[0]  # w < 0
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        a0[_m] = -q0_s
        a1[_m] = -q1_s
        a2[_m] = -q2_s
        a3[_m] = -q3_s
    _m = _arm[1]  # w >= 0
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        a0[_m] = q0_s
        a1[_m] = q1_s
        a2[_m] = q2_s
        a3[_m] = q3_s
    ww = (a0*a0)
    vv = (a1*a1) + (a2*a2) + (a3*a3)
    n2r = vv + ww
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        u0[_m] = a0_s
        u1[_m] = a1_s
        u2[_m] = a2_s
        u3[_m] = a3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(a0_s) + 2251799813685248.0*np.abs(a1_s) + 2251799813685248.0*np.abs(a2_s) + 2251799813685248.0*np.abs(a3_s))))
        u0[_m] = a0_s*zt0
        u1[_m] = a1_s*zt0
        u2[_m] = a2_s*zt0
        u3[_m] = a3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        zt1 = (1/((0.25*np.abs(a0_s) + 0.25*np.abs(a1_s) + 0.25*np.abs(a2_s) + 0.25*np.abs(a3_s))))
        u0[_m] = a0_s*zt1
        u1[_m] = a1_s*zt1
        u2[_m] = a2_s*zt1
        u3[_m] = a3_s*zt1
    # b0, b1, b2, b3, w2, s2: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    b0 = np.empty_like(q0)
    b1 = np.empty_like(q0)
    b2 = np.empty_like(q0)
    b3 = np.empty_like(q0)
    w2 = np.empty_like(q0)
    s2 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        vv_s = vv[_m]
        ww_s = ww[_m]
        b0[_m] = a0_s
        b1[_m] = a1_s
        b2[_m] = a2_s
        b3[_m] = a3_s
        w2[_m] = ww_s
        s2[_m] = vv_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        b0[_m] = u0_s
        b1[_m] = u1_s
        b2[_m] = u2_s
        b3[_m] = u3_s
        w2[_m] = (u0_s*u0_s)
        s2[_m] = (u1_s*u1_s) + (u2_s*u2_s) + (u3_s*u3_s)
    # f: Taylor | closed form
    _arm = _arms((s2 < _ATAN_SMALL_F64*w2),)
    f = np.empty_like(q0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        b0_s = b0[_m]
        s2_s = s2[_m]
        w2_s = w2[_m]
        zt2 = s2_s/w2_s
        f[_m] = 2*(zt2*(0.2*zt2 - 0.3333333333333333) + 1)/b0_s
    _m = _arm[1]  # closed form
    if _m is not None:
        b0_s = b0[_m]
        s2_s = s2[_m]
        zt3 = np.sqrt(s2_s)
        f[_m] = 2*np.arctan2(zt3, b0_s)/zt3
    return (b1*f, b2*f, b3*f,)


def _quat_to_rotvec_f32(q0, q1, q2, q3):
    # a0, a1, a2, a3: w < 0 | w >= 0
    _arm = _arms((q0 < 0),)
    a0 = np.empty_like(q0)
    a1 = np.empty_like(q0)
    a2 = np.empty_like(q0)
    a3 = np.empty_like(q0)
    _m = _arm[0]  # w < 0
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        a0[_m] = -q0_s
        a1[_m] = -q1_s
        a2[_m] = -q2_s
        a3[_m] = -q3_s
    _m = _arm[1]  # w >= 0
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        a0[_m] = q0_s
        a1[_m] = q1_s
        a2[_m] = q2_s
        a3[_m] = q3_s
    ww = (a0*a0)
    vv = (a1*a1) + (a2*a2) + (a3*a3)
    n2r = vv + ww
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        u0[_m] = a0_s
        u1[_m] = a1_s
        u2[_m] = a2_s
        u3[_m] = a3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        zt0 = (1/((4194304.0*np.abs(a0_s) + 4194304.0*np.abs(a1_s) + 4194304.0*np.abs(a2_s) + 4194304.0*np.abs(a3_s))))
        u0[_m] = a0_s*zt0
        u1[_m] = a1_s*zt0
        u2[_m] = a2_s*zt0
        u3[_m] = a3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        zt1 = (1/((0.25*np.abs(a0_s) + 0.25*np.abs(a1_s) + 0.25*np.abs(a2_s) + 0.25*np.abs(a3_s))))
        u0[_m] = a0_s*zt1
        u1[_m] = a1_s*zt1
        u2[_m] = a2_s*zt1
        u3[_m] = a3_s*zt1
    # b0, b1, b2, b3, w2, s2: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    b0 = np.empty_like(q0)
    b1 = np.empty_like(q0)
    b2 = np.empty_like(q0)
    b3 = np.empty_like(q0)
    w2 = np.empty_like(q0)
    s2 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        a0_s = a0[_m]
        a1_s = a1[_m]
        a2_s = a2[_m]
        a3_s = a3[_m]
        vv_s = vv[_m]
        ww_s = ww[_m]
        b0[_m] = a0_s
        b1[_m] = a1_s
        b2[_m] = a2_s
        b3[_m] = a3_s
        w2[_m] = ww_s
        s2[_m] = vv_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        b0[_m] = u0_s
        b1[_m] = u1_s
        b2[_m] = u2_s
        b3[_m] = u3_s
        w2[_m] = (u0_s*u0_s)
        s2[_m] = (u1_s*u1_s) + (u2_s*u2_s) + (u3_s*u3_s)
    # f: Taylor | closed form
    _arm = _arms((s2 < _ATAN_SMALL_F32*w2),)
    f = np.empty_like(q0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        b0_s = b0[_m]
        s2_s = s2[_m]
        w2_s = w2[_m]
        zt2 = s2_s/w2_s
        f[_m] = 2*(zt2*(0.2*zt2 - 0.3333333333333333) + 1)/b0_s
    _m = _arm[1]  # closed form
    if _m is not None:
        b0_s = b0[_m]
        s2_s = s2[_m]
        zt3 = np.sqrt(s2_s)
        f[_m] = 2*np.arctan2(zt3, b0_s, dtype=_F64).astype(_F32)/zt3
    return (b1*f, b2*f, b3*f,)


def _quat_to_rotvec_py(q0, q1, q2, q3):
    if (q0 < 0):  # w < 0
        a0 = -q0
        a1 = -q1
        a2 = -q2
        a3 = -q3
    else:  # w >= 0
        a0 = q0
        a1 = q1
        a2 = q2
        a3 = q3
    ww = (a0*a0)
    vv = (a1*a1) + (a2*a2) + (a3*a3)
    n2r = vv + ww
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = a0
        u1 = a1
        u2 = a2
        u3 = a3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(a0) + 2251799813685248.0*abs(a1) + 2251799813685248.0*abs(a2) + 2251799813685248.0*abs(a3))))
        u0 = a0*zt0
        u1 = a1*zt0
        u2 = a2*zt0
        u3 = a3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(a0) + 0.25*abs(a1) + 0.25*abs(a2) + 0.25*abs(a3))))
        u0 = a0*zt1
        u1 = a1*zt1
        u2 = a2*zt1
        u3 = a3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        b0 = a0
        b1 = a1
        b2 = a2
        b3 = a3
        w2 = ww
        s2 = vv
    else:  # from the rescaled x
        b0 = u0
        b1 = u1
        b2 = u2
        b3 = u3
        w2 = (u0*u0)
        s2 = (u1*u1) + (u2*u2) + (u3*u3)
    if (s2 < _ATAN_SMALL_F64*w2):  # Taylor
        zt2 = s2/w2
        f = 2*(zt2*(0.2*zt2 - 0.3333333333333333) + 1)/b0
    else:  # closed form
        zt3 = math.sqrt(s2)
        f = 2*math.atan2(zt3, b0)/zt3
    return (b1*f, b2*f, b3*f,)


def _quat_to_rotvec_py32(q0, q1, q2, q3):
    if (q0 < _K_0_0):  # w < 0
        a0 = -q0
        a1 = -q1
        a2 = -q2
        a3 = -q3
    else:  # w >= 0
        a0 = q0
        a1 = q1
        a2 = q2
        a3 = q3
    ww = (a0*a0)
    vv = (a1*a1) + (a2*a2) + (a3*a3)
    n2r = vv + ww
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = a0
        u1 = a1
        u2 = a2
        u3 = a3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(a0)) + _K_4194304_0*_f32(abs(a1)) + _K_4194304_0*_f32(abs(a2)) + _K_4194304_0*_f32(abs(a3)))))
        u0 = a0*zt0
        u1 = a1*zt0
        u2 = a2*zt0
        u3 = a3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(a0)) + _K_0_25*_f32(abs(a1)) + _K_0_25*_f32(abs(a2)) + _K_0_25*_f32(abs(a3)))))
        u0 = a0*zt1
        u1 = a1*zt1
        u2 = a2*zt1
        u3 = a3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        b0 = a0
        b1 = a1
        b2 = a2
        b3 = a3
        w2 = ww
        s2 = vv
    else:  # from the rescaled x
        b0 = u0
        b1 = u1
        b2 = u2
        b3 = u3
        w2 = (u0*u0)
        s2 = (u1*u1) + (u2*u2) + (u3*u3)
    if (s2 < _ATAN_SMALL_F32*w2):  # Taylor
        zt2 = s2/w2
        f = _K_2_0*(zt2*(_K_0_2*zt2 + _K_m0_3333333333333333) + _K_1_0)/b0
    else:  # closed form
        zt3 = _f32(math.sqrt(s2))
        f = _K_2_0*_f32(math.atan2(zt3, b0))/zt3
    return (b1*f, b2*f, b3*f,)


_SPEC_quat_to_rotvec = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('phi', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_rotvec_py, py32=_quat_to_rotvec_py32, f64=_quat_to_rotvec_f64, f32=_quat_to_rotvec_f32)


def quat_to_rotvec(q):
    """Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate
    near 0 and pi; Taylor form of atan(u)/u below the derived switch point).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: 29, 30 (inverted).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    phi : ndarray, shape (..., 3)
        rotation vector, |phi| <= pi

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_rotvec, (q,))


def _dcm_to_rotvec_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    qw, qx, qy, qz = _dcm_to_quat_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    p0, p1, p2 = _quat_to_rotvec_f64(qw, qx, qy, qz)
    return (p0, p1, p2,)


def _dcm_to_rotvec_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    qw, qx, qy, qz = _dcm_to_quat_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    p0, p1, p2 = _quat_to_rotvec_f32(qw, qx, qy, qz)
    return (p0, p1, p2,)


def _dcm_to_rotvec_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    qw, qx, qy, qz = _dcm_to_quat_py(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    p0, p1, p2 = _quat_to_rotvec_py(qw, qx, qy, qz)
    return (p0, p1, p2,)


def _dcm_to_rotvec_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    qw, qx, qy, qz = _dcm_to_quat_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    p0, p1, p2 = _quat_to_rotvec_py32(qw, qx, qy, qz)
    return (p0, p1, p2,)


_SPEC_dcm_to_rotvec = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_rotvec_py, py32=_dcm_to_rotvec_py32, f64=_dcm_to_rotvec_f64, f32=_dcm_to_rotvec_f32)


def dcm_to_rotvec(R, *, tol=None):
    """Rotation vector of a DCM, via the branch-safe quaternion.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: 24 (inverted).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    phi : ndarray, shape (..., 3)
        rotation vector, |phi| <= pi

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_rotvec, (R,), tol)


def _euler_xyz_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles1)
    zt1 = np.cos(angles2)
    zt2 = np.sin(angles2)
    zt3 = np.sin(angles1)
    zt4 = np.cos(angles0)
    zt9 = zt1*zt4
    zt5 = zt2*zt4
    zt6 = np.sin(angles0)
    zt7 = zt1*zt6
    zt8 = zt2*zt6
    return (
        zt0*zt1,
        -zt0*zt2,
        zt3,
        zt3*zt7 + zt5,
        -zt3*zt8 + zt9,
        -zt0*zt6,
        -zt3*zt9 + zt8,
        zt3*zt5 + zt7,
        zt0*zt4,
    )


_euler_xyz_to_dcm_f32 = _euler_xyz_to_dcm_f64


def _euler_xyz_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles1)
    zt1 = math.cos(angles2)
    zt2 = math.sin(angles2)
    zt3 = math.sin(angles1)
    zt4 = math.cos(angles0)
    zt9 = zt1*zt4
    zt5 = zt2*zt4
    zt6 = math.sin(angles0)
    zt7 = zt1*zt6
    zt8 = zt2*zt6
    return (
        zt0*zt1,
        -zt0*zt2,
        zt3,
        zt3*zt7 + zt5,
        -zt3*zt8 + zt9,
        -zt0*zt6,
        -zt3*zt9 + zt8,
        zt3*zt5 + zt7,
        zt0*zt4,
    )


def _euler_xyz_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles1))
    zt1 = _f32(math.cos(angles2))
    zt2 = _f32(math.sin(angles2))
    zt3 = _f32(math.sin(angles1))
    zt4 = _f32(math.cos(angles0))
    zt9 = zt1*zt4
    zt5 = zt2*zt4
    zt6 = _f32(math.sin(angles0))
    zt7 = zt1*zt6
    zt8 = zt2*zt6
    return (
        zt0*zt1,
        -zt0*zt2,
        zt3,
        zt3*zt7 + zt5,
        -zt3*zt8 + zt9,
        -zt0*zt6,
        -zt3*zt9 + zt8,
        zt3*zt5 + zt7,
        zt0*zt4,
    )


_SPEC_euler_xyz_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyz_to_dcm_py, py32=_euler_xyz_to_dcm_py32, f64=_euler_xyz_to_dcm_f64, f32=_euler_xyz_to_dcm_f32)


def euler_xyz_to_dcm(angles):
    """DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyz_to_dcm, (angles,))


def _euler_xyz_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles0
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt0)
    zt8 = np.cos(zt2)
    zt9 = np.cos(zt4)
    zt10 = zt5*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt8*zt9 + zt6*zt7,
        -zt1*zt10 + zt3*zt7*zt9,
        zt1*zt3*zt9 + zt10*zt7,
    )


_euler_xyz_to_quat_f32 = _euler_xyz_to_quat_f64


def _euler_xyz_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles0
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt0)
    zt8 = math.cos(zt2)
    zt9 = math.cos(zt4)
    zt10 = zt5*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt8*zt9 + zt6*zt7,
        -zt1*zt10 + zt3*zt7*zt9,
        zt1*zt3*zt9 + zt10*zt7,
    )


def _euler_xyz_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles0
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles1
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt0))
    zt8 = _f32(math.cos(zt2))
    zt9 = _f32(math.cos(zt4))
    zt10 = zt5*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt8*zt9 + zt6*zt7,
        -zt1*zt10 + zt3*zt7*zt9,
        zt1*zt3*zt9 + zt10*zt7,
    )


_SPEC_euler_xyz_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyz_to_quat_py, py32=_euler_xyz_to_quat_py32, f64=_euler_xyz_to_quat_f64, f32=_euler_xyz_to_quat_f32)


def euler_xyz_to_quat(angles):
    """Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyz_to_quat, (angles,))


def _quat_to_euler_xyz_f64(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = q1 + q3
    m1 = q0 - q2
    m2 = q1 - q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u2_s
        zt3 = u1_s + u3_s
        zt4 = u0_s - u2_s
        zt5 = u1_s - u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xyz_f32(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = q1 + q3
    m1 = q0 - q2
    m2 = q1 - q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u2_s
        zt3 = u1_s + u3_s
        zt4 = u0_s - u2_s
        zt5 = u1_s - u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xyz_py(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = q1 + q3
    m1 = q0 - q2
    m2 = q1 - q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u2
        zt3 = u1 + u3
        zt4 = u0 - u2
        zt5 = u1 - u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = math.atan2(zt6 + zt7, zt8 - zt9)
        r3 = math.atan2(zt6 - zt7, zt8 + zt9)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_xyz_py32(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = q1 + q3
    m1 = q0 - q2
    m2 = q1 - q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u2
        zt3 = u1 + u3
        zt4 = u0 - u2
        zt5 = u1 - u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt7, zt8 - zt9))
        r3 = _f32(math.atan2(zt6 - zt7, zt8 + zt9))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_xyz = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_xyz_py, py32=_quat_to_euler_xyz_py32, f64=_quat_to_euler_xyz_f64, f32=_quat_to_euler_xyz_f32)


def quat_to_euler_xyz(q):
    """Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xyz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_xyz, (q,))


def _dcm_to_euler_xyz_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R02_s = R02[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R02_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R02_s = R02[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R02_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R20*s3 + R21*c3, R10*s3 + R11*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xyz_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R02_s = R02[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R02_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R02_s = R02[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R02_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R20*s3 + R21*c3, R10*s3 + R11*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xyz_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(R02, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(R02, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R20*s3 + R21*c3, R10*s3 + R11*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_xyz_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(R02, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(R02, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R20*s3 + R21*c3, R10*s3 + R11*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_xyz = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_xyz_py, py32=_dcm_to_euler_xyz_py32, f64=_dcm_to_euler_xyz_f64, f32=_dcm_to_euler_xyz_f32)


def dcm_to_euler_xyz(R, *, tol=None):
    """Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xyz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_xyz, (R,), tol)


def _euler_xzy_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles1)
    zt1 = np.cos(angles2)
    zt2 = np.sin(angles1)
    zt3 = np.sin(angles2)
    zt4 = np.sin(angles0)
    zt5 = zt3*zt4
    zt6 = np.cos(angles0)
    zt9 = zt3*zt6
    zt7 = zt1*zt6
    zt8 = zt1*zt4
    return (
        zt0*zt1,
        -zt2,
        zt0*zt3,
        zt2*zt7 + zt5,
        zt0*zt6,
        zt2*zt9 - zt8,
        zt2*zt8 - zt9,
        zt0*zt4,
        zt2*zt5 + zt7,
    )


_euler_xzy_to_dcm_f32 = _euler_xzy_to_dcm_f64


def _euler_xzy_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles1)
    zt1 = math.cos(angles2)
    zt2 = math.sin(angles1)
    zt3 = math.sin(angles2)
    zt4 = math.sin(angles0)
    zt5 = zt3*zt4
    zt6 = math.cos(angles0)
    zt9 = zt3*zt6
    zt7 = zt1*zt6
    zt8 = zt1*zt4
    return (
        zt0*zt1,
        -zt2,
        zt0*zt3,
        zt2*zt7 + zt5,
        zt0*zt6,
        zt2*zt9 - zt8,
        zt2*zt8 - zt9,
        zt0*zt4,
        zt2*zt5 + zt7,
    )


def _euler_xzy_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles1))
    zt1 = _f32(math.cos(angles2))
    zt2 = _f32(math.sin(angles1))
    zt3 = _f32(math.sin(angles2))
    zt4 = _f32(math.sin(angles0))
    zt5 = zt3*zt4
    zt6 = _f32(math.cos(angles0))
    zt9 = zt3*zt6
    zt7 = zt1*zt6
    zt8 = zt1*zt4
    return (
        zt0*zt1,
        -zt2,
        zt0*zt3,
        zt2*zt7 + zt5,
        zt0*zt6,
        zt2*zt9 - zt8,
        zt2*zt8 - zt9,
        zt0*zt4,
        zt2*zt5 + zt7,
    )


_SPEC_euler_xzy_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzy_to_dcm_py, py32=_euler_xzy_to_dcm_py32, f64=_euler_xzy_to_dcm_f64, f32=_euler_xzy_to_dcm_f32)


def euler_xzy_to_dcm(angles):
    """DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzy_to_dcm, (angles,))


def _euler_xzy_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles0
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt0)
    zt8 = np.cos(zt2)
    zt9 = np.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 - zt6*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
        zt1*zt5*zt8 + zt11*zt7,
    )


_euler_xzy_to_quat_f32 = _euler_xzy_to_quat_f64


def _euler_xzy_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles0
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt0)
    zt8 = math.cos(zt2)
    zt9 = math.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 - zt6*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
        zt1*zt5*zt8 + zt11*zt7,
    )


def _euler_xzy_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles0
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles1
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt0))
    zt8 = _f32(math.cos(zt2))
    zt9 = _f32(math.cos(zt4))
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 - zt6*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
        zt1*zt5*zt8 + zt11*zt7,
    )


_SPEC_euler_xzy_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzy_to_quat_py, py32=_euler_xzy_to_quat_py32, f64=_euler_xzy_to_quat_f64, f32=_euler_xzy_to_quat_f32)


def euler_xzy_to_quat(angles):
    """Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzy_to_quat, (angles,))


def _quat_to_euler_xzy_f64(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 - q2
    m1 = q0 - q3
    m2 = q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u3_s
        zt3 = u1_s - u2_s
        zt4 = u0_s - u3_s
        zt5 = u1_s + u2_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xzy_f32(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 - q2
    m1 = q0 - q3
    m2 = q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u3_s
        zt3 = u1_s - u2_s
        zt4 = u0_s - u3_s
        zt5 = u1_s + u2_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xzy_py(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 - q2
    m1 = q0 - q3
    m2 = q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u3
        zt3 = u1 - u2
        zt4 = u0 - u3
        zt5 = u1 + u2
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = math.atan2(zt6 + zt9, zt7 - zt8)
        r3 = math.atan2(-zt6 + zt9, zt7 + zt8)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_xzy_py32(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 - q2
    m1 = q0 - q3
    m2 = q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u3
        zt3 = u1 - u2
        zt4 = u0 - u3
        zt5 = u1 + u2
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt9, zt7 - zt8))
        r3 = _f32(math.atan2(-zt6 + zt9, zt7 + zt8))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_xzy = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_xzy_py, py32=_quat_to_euler_xzy_py32, f64=_quat_to_euler_xzy_f64, f32=_quat_to_euler_xzy_f32)


def quat_to_euler_xzy(q):
    """Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xzy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_xzy, (q,))


def _dcm_to_euler_xzy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R01_s = R01[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R01_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R01_s = R01[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R01_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*s3 - R12*c3, -R20*s3 + R22*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xzy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R01_s = R01[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R01_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R01_s = R01[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R01_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*s3 - R12*c3, -R20*s3 + R22*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xzy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(-R01, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(-R01, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R10*s3 - R12*c3, -R20*s3 + R22*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_xzy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(-R01, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(-R01, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R10*s3 - R12*c3, -R20*s3 + R22*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_xzy = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_xzy_py, py32=_dcm_to_euler_xzy_py32, f64=_dcm_to_euler_xzy_f64, f32=_dcm_to_euler_xzy_f32)


def dcm_to_euler_xzy(R, *, tol=None):
    """Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xzy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_xzy, (R,), tol)


def _euler_yxz_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles2)
    zt2 = zt0*zt1
    zt3 = np.sin(angles1)
    zt4 = np.sin(angles0)
    zt5 = np.sin(angles2)
    zt9 = zt0*zt5
    zt6 = zt4*zt5
    zt7 = zt1*zt4
    zt8 = np.cos(angles1)
    return (
        zt2 + zt3*zt6,
        zt3*zt7 - zt9,
        zt4*zt8,
        zt5*zt8,
        zt1*zt8,
        -zt3,
        zt3*zt9 - zt7,
        zt2*zt3 + zt6,
        zt0*zt8,
    )


_euler_yxz_to_dcm_f32 = _euler_yxz_to_dcm_f64


def _euler_yxz_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles2)
    zt2 = zt0*zt1
    zt3 = math.sin(angles1)
    zt4 = math.sin(angles0)
    zt5 = math.sin(angles2)
    zt9 = zt0*zt5
    zt6 = zt4*zt5
    zt7 = zt1*zt4
    zt8 = math.cos(angles1)
    return (
        zt2 + zt3*zt6,
        zt3*zt7 - zt9,
        zt4*zt8,
        zt5*zt8,
        zt1*zt8,
        -zt3,
        zt3*zt9 - zt7,
        zt2*zt3 + zt6,
        zt0*zt8,
    )


def _euler_yxz_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles2))
    zt2 = zt0*zt1
    zt3 = _f32(math.sin(angles1))
    zt4 = _f32(math.sin(angles0))
    zt5 = _f32(math.sin(angles2))
    zt9 = zt0*zt5
    zt6 = zt4*zt5
    zt7 = zt1*zt4
    zt8 = _f32(math.cos(angles1))
    return (
        zt2 + zt3*zt6,
        zt3*zt7 - zt9,
        zt4*zt8,
        zt5*zt8,
        zt1*zt8,
        -zt3,
        zt3*zt9 - zt7,
        zt2*zt3 + zt6,
        zt0*zt8,
    )


_SPEC_euler_yxz_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxz_to_dcm_py, py32=_euler_yxz_to_dcm_py32, f64=_euler_yxz_to_dcm_f64, f32=_euler_yxz_to_dcm_f32)


def euler_yxz_to_dcm(angles):
    """DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxz_to_dcm, (angles,))


def _euler_yxz_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt0)
    zt8 = np.cos(zt2)
    zt9 = np.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 + zt6*zt7,
        -zt1*zt5*zt8 + zt11*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
    )


_euler_yxz_to_quat_f32 = _euler_yxz_to_quat_f64


def _euler_yxz_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt0)
    zt8 = math.cos(zt2)
    zt9 = math.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 + zt6*zt7,
        -zt1*zt5*zt8 + zt11*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
    )


def _euler_yxz_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles1
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt0))
    zt8 = _f32(math.cos(zt2))
    zt9 = _f32(math.cos(zt4))
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (
        zt1*zt6 + zt10*zt7,
        zt1*zt10 + zt6*zt7,
        -zt1*zt5*zt8 + zt11*zt7,
        -zt1*zt11 + zt5*zt7*zt8,
    )


_SPEC_euler_yxz_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxz_to_quat_py, py32=_euler_yxz_to_quat_py32, f64=_euler_yxz_to_quat_f64, f32=_euler_yxz_to_quat_f32)


def euler_yxz_to_quat(angles):
    """Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxz_to_quat, (angles,))


def _quat_to_euler_yxz_f64(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 - q3
    m1 = q0 - q1
    m2 = q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u1_s
        zt3 = u2_s - u3_s
        zt4 = u0_s - u1_s
        zt5 = u2_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yxz_f32(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 - q3
    m1 = q0 - q1
    m2 = q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u1_s
        zt3 = u2_s - u3_s
        zt4 = u0_s - u1_s
        zt5 = u2_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yxz_py(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 - q3
    m1 = q0 - q1
    m2 = q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u1
        zt3 = u2 - u3
        zt4 = u0 - u1
        zt5 = u2 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = math.atan2(zt6 + zt9, zt7 - zt8)
        r3 = math.atan2(-zt6 + zt9, zt7 + zt8)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_yxz_py32(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 - q3
    m1 = q0 - q1
    m2 = q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u1
        zt3 = u2 - u3
        zt4 = u0 - u1
        zt5 = u2 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt9, zt7 - zt8))
        r3 = _f32(math.atan2(-zt6 + zt9, zt7 + zt8))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_yxz = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_yxz_py, py32=_quat_to_euler_yxz_py32, f64=_quat_to_euler_yxz_f64, f32=_quat_to_euler_yxz_f32)


def quat_to_euler_yxz(q):
    """Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yxz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_yxz, (q,))


def _dcm_to_euler_yxz_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R12_s = R12[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R12_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R12_s = R12[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R12_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R20*c3 + R21*s3, R00*c3 - R01*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yxz_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R12_s = R12[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R12_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R12_s = R12[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R12_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R20*c3 + R21*s3, R00*c3 - R01*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yxz_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(-R12, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(-R12, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R20*c3 + R21*s3, R00*c3 - R01*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_yxz_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(-R12, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(-R12, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R20*c3 + R21*s3, R00*c3 - R01*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_yxz = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_yxz_py, py32=_dcm_to_euler_yxz_py32, f64=_dcm_to_euler_yxz_f64, f32=_dcm_to_euler_yxz_f32)


def dcm_to_euler_yxz(R, *, tol=None):
    """Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yxz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_yxz, (R,), tol)


def _euler_yzx_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles1)
    zt2 = np.sin(angles0)
    zt3 = np.sin(angles2)
    zt4 = zt2*zt3
    zt5 = np.sin(angles1)
    zt6 = np.cos(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        zt4 - zt5*zt9,
        zt5*zt8 + zt7,
        zt5,
        zt1*zt6,
        -zt1*zt3,
        -zt1*zt2,
        zt5*zt7 + zt8,
        -zt4*zt5 + zt9,
    )


_euler_yzx_to_dcm_f32 = _euler_yzx_to_dcm_f64


def _euler_yzx_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles1)
    zt2 = math.sin(angles0)
    zt3 = math.sin(angles2)
    zt4 = zt2*zt3
    zt5 = math.sin(angles1)
    zt6 = math.cos(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        zt4 - zt5*zt9,
        zt5*zt8 + zt7,
        zt5,
        zt1*zt6,
        -zt1*zt3,
        -zt1*zt2,
        zt5*zt7 + zt8,
        -zt4*zt5 + zt9,
    )


def _euler_yzx_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles1))
    zt2 = _f32(math.sin(angles0))
    zt3 = _f32(math.sin(angles2))
    zt4 = zt2*zt3
    zt5 = _f32(math.sin(angles1))
    zt6 = _f32(math.cos(angles2))
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        zt4 - zt5*zt9,
        zt5*zt8 + zt7,
        zt5,
        zt1*zt6,
        -zt1*zt3,
        -zt1*zt2,
        zt5*zt7 + zt8,
        -zt4*zt5 + zt9,
    )


_SPEC_euler_yzx_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzx_to_dcm_py, py32=_euler_yzx_to_dcm_py32, f64=_euler_yzx_to_dcm_f64, f32=_euler_yzx_to_dcm_f32)


def euler_yzx_to_dcm(angles):
    """DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzx_to_dcm, (angles,))


def _euler_yzx_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles1
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt2)
    zt8 = np.cos(zt4)
    zt9 = np.cos(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt8 + zt6*zt9,
        zt1*zt5*zt7 + zt10*zt9,
        -zt1*zt10 + zt5*zt7*zt9,
    )


_euler_yzx_to_quat_f32 = _euler_yzx_to_quat_f64


def _euler_yzx_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles1
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt2)
    zt8 = math.cos(zt4)
    zt9 = math.cos(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt8 + zt6*zt9,
        zt1*zt5*zt7 + zt10*zt9,
        -zt1*zt10 + zt5*zt7*zt9,
    )


def _euler_yzx_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles2
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles1
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt2))
    zt8 = _f32(math.cos(zt4))
    zt9 = _f32(math.cos(zt0))
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt8 + zt6*zt9,
        zt1*zt5*zt7 + zt10*zt9,
        -zt1*zt10 + zt5*zt7*zt9,
    )


_SPEC_euler_yzx_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzx_to_quat_py, py32=_euler_yzx_to_quat_py32, f64=_euler_yzx_to_quat_f64, f32=_euler_yzx_to_quat_f32)


def euler_yzx_to_quat(angles):
    """Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzx_to_quat, (angles,))


def _quat_to_euler_yzx_f64(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 + q2
    m1 = q0 - q3
    m2 = -q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u3_s
        zt3 = u1_s + u2_s
        zt4 = u0_s - u3_s
        zt5 = -u1_s + u2_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yzx_f32(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 + q2
    m1 = q0 - q3
    m2 = -q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u3_s
        zt3 = u1_s + u2_s
        zt4 = u0_s - u3_s
        zt5 = -u1_s + u2_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yzx_py(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 + q2
    m1 = q0 - q3
    m2 = -q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u3
        zt3 = u1 + u2
        zt4 = u0 - u3
        zt5 = -u1 + u2
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = math.atan2(zt6 + zt7, zt8 - zt9)
        r3 = math.atan2(zt6 - zt7, zt8 + zt9)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_yzx_py32(q0, q1, q2, q3):
    p1 = q0 + q3
    p2 = q1 + q2
    m1 = q0 - q3
    m2 = -q1 + q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u3
        zt3 = u1 + u2
        zt4 = u0 - u3
        zt5 = -u1 + u2
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt7, zt8 - zt9))
        r3 = _f32(math.atan2(zt6 - zt7, zt8 + zt9))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_yzx = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_yzx_py, py32=_quat_to_euler_yzx_py32, f64=_quat_to_euler_yzx_f64, f32=_quat_to_euler_yzx_f32)


def quat_to_euler_yzx(q):
    """Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yzx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_yzx, (q,))


def _dcm_to_euler_yzx_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R10_s = R10[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R10_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R10_s = R10[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R10_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R01*s3 + R02*c3, R21*s3 + R22*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yzx_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R10_s = R10[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R10_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R10_s = R10[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R10_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R01*s3 + R02*c3, R21*s3 + R22*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yzx_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(R10, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(R10, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R01*s3 + R02*c3, R21*s3 + R22*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_yzx_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(R10, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(R10, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R01*s3 + R02*c3, R21*s3 + R22*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_yzx = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_yzx_py, py32=_dcm_to_euler_yzx_py32, f64=_dcm_to_euler_yzx_f64, f32=_dcm_to_euler_yzx_f32)


def dcm_to_euler_yzx(R, *, tol=None):
    """Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yzx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_yzx, (R,), tol)


def _euler_zxy_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles2)
    zt9 = zt0*zt1
    zt2 = np.sin(angles1)
    zt3 = np.sin(angles0)
    zt4 = np.sin(angles2)
    zt5 = zt3*zt4
    zt6 = np.cos(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        -zt3*zt6,
        zt2*zt8 + zt7,
        zt2*zt7 + zt8,
        zt0*zt6,
        -zt2*zt9 + zt5,
        -zt4*zt6,
        zt2,
        zt1*zt6,
    )


_euler_zxy_to_dcm_f32 = _euler_zxy_to_dcm_f64


def _euler_zxy_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles2)
    zt9 = zt0*zt1
    zt2 = math.sin(angles1)
    zt3 = math.sin(angles0)
    zt4 = math.sin(angles2)
    zt5 = zt3*zt4
    zt6 = math.cos(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        -zt3*zt6,
        zt2*zt8 + zt7,
        zt2*zt7 + zt8,
        zt0*zt6,
        -zt2*zt9 + zt5,
        -zt4*zt6,
        zt2,
        zt1*zt6,
    )


def _euler_zxy_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles2))
    zt9 = zt0*zt1
    zt2 = _f32(math.sin(angles1))
    zt3 = _f32(math.sin(angles0))
    zt4 = _f32(math.sin(angles2))
    zt5 = zt3*zt4
    zt6 = _f32(math.cos(angles1))
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        -zt3*zt6,
        zt2*zt8 + zt7,
        zt2*zt7 + zt8,
        zt0*zt6,
        -zt2*zt9 + zt5,
        -zt4*zt6,
        zt2,
        zt1*zt6,
    )


_SPEC_euler_zxy_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxy_to_dcm_py, py32=_euler_zxy_to_dcm_py32, f64=_euler_zxy_to_dcm_f64, f32=_euler_zxy_to_dcm_f32)


def euler_zxy_to_dcm(angles):
    """DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: 35.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxy_to_dcm, (angles,))


def _euler_zxy_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt2)
    zt8 = np.cos(zt0)
    zt9 = np.cos(zt4)
    zt10 = zt3*zt9
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt9 - zt6*zt8,
        zt1*zt10 + zt11*zt8,
        zt1*zt11 + zt10*zt8,
    )


_euler_zxy_to_quat_f32 = _euler_zxy_to_quat_f64


def _euler_zxy_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt2)
    zt8 = math.cos(zt0)
    zt9 = math.cos(zt4)
    zt10 = zt3*zt9
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt9 - zt6*zt8,
        zt1*zt10 + zt11*zt8,
        zt1*zt11 + zt10*zt8,
    )


def _euler_zxy_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles1
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt2))
    zt8 = _f32(math.cos(zt0))
    zt9 = _f32(math.cos(zt4))
    zt10 = zt3*zt9
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt7*zt8*zt9,
        zt1*zt7*zt9 - zt6*zt8,
        zt1*zt10 + zt11*zt8,
        zt1*zt11 + zt10*zt8,
    )


_SPEC_euler_zxy_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxy_to_quat_py, py32=_euler_zxy_to_quat_py32, f64=_euler_zxy_to_quat_f64, f32=_euler_zxy_to_quat_f32)


def euler_zxy_to_quat(angles):
    """Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: 36.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxy_to_quat, (angles,))


def _quat_to_euler_zxy_f64(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 + q3
    m1 = q0 - q1
    m2 = -q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u1_s
        zt3 = u2_s + u3_s
        zt4 = u0_s - u1_s
        zt5 = -u2_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zxy_f32(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 + q3
    m1 = q0 - q1
    m2 = -q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u1_s
        zt3 = u2_s + u3_s
        zt4 = u0_s - u1_s
        zt5 = -u2_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt6 = M1_s*P2_s
        zt7 = M2_s*P1_s
        zt8 = M1_s*P1_s
        zt9 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt7, zt8 - zt9, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt6 - zt7, zt8 + zt9, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zxy_py(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 + q3
    m1 = q0 - q1
    m2 = -q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u1
        zt3 = u2 + u3
        zt4 = u0 - u1
        zt5 = -u2 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = math.atan2(zt6 + zt7, zt8 - zt9)
        r3 = math.atan2(zt6 - zt7, zt8 + zt9)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_zxy_py32(q0, q1, q2, q3):
    p1 = q0 + q1
    p2 = q2 + q3
    m1 = q0 - q1
    m2 = -q2 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u1
        zt3 = u2 + u3
        zt4 = u0 - u1
        zt5 = -u2 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt6 = M1*P2
        zt7 = M2*P1
        zt8 = M1*P1
        zt9 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt7, zt8 - zt9))
        r3 = _f32(math.atan2(zt6 - zt7, zt8 + zt9))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_zxy = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_zxy_py, py32=_quat_to_euler_zxy_py32, f64=_quat_to_euler_zxy_f64, f32=_quat_to_euler_zxy_f32)


def quat_to_euler_zxy(q):
    """Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zxy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_zxy, (q,))


def _dcm_to_euler_zxy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R21_s = R21[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R21_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R21_s = R21[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R21_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*c3 + R12*s3, R00*c3 + R02*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zxy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R21_s = R21[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(R21_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R21_s = R21[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(R21_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*c3 + R12*s3, R00*c3 + R02*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zxy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(R21, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(R21, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R10*c3 + R12*s3, R00*c3 + R02*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_zxy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(R21, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(R21, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R10*c3 + R12*s3, R00*c3 + R02*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_zxy = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_zxy_py, py32=_dcm_to_euler_zxy_py32, f64=_dcm_to_euler_zxy_f64, f32=_dcm_to_euler_zxy_f32)


def dcm_to_euler_zxy(R, *, tol=None):
    """Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: 35 (inverted).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zxy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_zxy, (R,), tol)


def _euler_zyx_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles1)
    zt2 = np.sin(angles0)
    zt3 = np.cos(angles2)
    zt4 = zt2*zt3
    zt5 = np.sin(angles1)
    zt6 = np.sin(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        -zt4 + zt5*zt9,
        zt5*zt8 + zt7,
        zt1*zt2,
        zt5*zt7 + zt8,
        zt4*zt5 - zt9,
        -zt5,
        zt1*zt6,
        zt1*zt3,
    )


_euler_zyx_to_dcm_f32 = _euler_zyx_to_dcm_f64


def _euler_zyx_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles1)
    zt2 = math.sin(angles0)
    zt3 = math.cos(angles2)
    zt4 = zt2*zt3
    zt5 = math.sin(angles1)
    zt6 = math.sin(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        -zt4 + zt5*zt9,
        zt5*zt8 + zt7,
        zt1*zt2,
        zt5*zt7 + zt8,
        zt4*zt5 - zt9,
        -zt5,
        zt1*zt6,
        zt1*zt3,
    )


def _euler_zyx_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles1))
    zt2 = _f32(math.sin(angles0))
    zt3 = _f32(math.cos(angles2))
    zt4 = zt2*zt3
    zt5 = _f32(math.sin(angles1))
    zt6 = _f32(math.sin(angles2))
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (
        zt0*zt1,
        -zt4 + zt5*zt9,
        zt5*zt8 + zt7,
        zt1*zt2,
        zt5*zt7 + zt8,
        zt4*zt5 - zt9,
        -zt5,
        zt1*zt6,
        zt1*zt3,
    )


_SPEC_euler_zyx_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyx_to_dcm_py, py32=_euler_zyx_to_dcm_py32, f64=_euler_zyx_to_dcm_f64, f32=_euler_zyx_to_dcm_f32)


def euler_zyx_to_dcm(angles):
    """DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyx_to_dcm, (angles,))


def _euler_zyx_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles1
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt0)
    zt8 = np.cos(zt2)
    zt9 = np.cos(zt4)
    zt12 = zt8*zt9
    zt10 = zt3*zt9
    zt11 = zt5*zt8
    return (zt1*zt6 + zt12*zt7, zt1*zt12 - zt6*zt7, zt1*zt10 + zt11*zt7, -zt1*zt11 + zt10*zt7,)


_euler_zyx_to_quat_f32 = _euler_zyx_to_quat_f64


def _euler_zyx_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles1
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt0)
    zt8 = math.cos(zt2)
    zt9 = math.cos(zt4)
    zt12 = zt8*zt9
    zt10 = zt3*zt9
    zt11 = zt5*zt8
    return (zt1*zt6 + zt12*zt7, zt1*zt12 - zt6*zt7, zt1*zt10 + zt11*zt7, -zt1*zt11 + zt10*zt7,)


def _euler_zyx_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles2
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles1
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt0))
    zt8 = _f32(math.cos(zt2))
    zt9 = _f32(math.cos(zt4))
    zt12 = zt8*zt9
    zt10 = zt3*zt9
    zt11 = zt5*zt8
    return (zt1*zt6 + zt12*zt7, zt1*zt12 - zt6*zt7, zt1*zt10 + zt11*zt7, -zt1*zt11 + zt10*zt7,)


_SPEC_euler_zyx_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyx_to_quat_py, py32=_euler_zyx_to_quat_py32, f64=_euler_zyx_to_quat_f64, f32=_euler_zyx_to_quat_f32)


def euler_zyx_to_quat(angles):
    """Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyx_to_quat, (angles,))


def _quat_to_euler_zyx_f64(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = -q1 + q3
    m1 = q0 - q2
    m2 = q1 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u2_s
        zt3 = -u1_s + u3_s
        zt4 = u0_s - u2_s
        zt5 = u1_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zyx_f32(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = -q1 + q3
    m1 = q0 - q2
    m2 = q1 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        zt2 = u0_s + u2_s
        zt3 = -u1_s + u3_s
        zt4 = u0_s - u2_s
        zt5 = u1_s + u3_s
        P1[_m] = zt2
        P2[_m] = zt3
        M1[_m] = zt4
        M2[_m] = zt5
        sP[_m] = (zt2*zt2) + (zt3*zt3)
        sM[_m] = (zt4*zt4) + (zt5*zt5)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nP, nM, dtype=_F64).astype(_F32) - 1.5707963267948966
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt9 = M2_s*P1_s
        zt6 = M1_s*P2_s
        zt7 = M1_s*P1_s
        zt8 = M2_s*P2_s
        r1[_m] = np.arctan2(zt6 + zt9, zt7 - zt8, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(-zt6 + zt9, zt7 + zt8, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zyx_py(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = -q1 + q3
    m1 = q0 - q2
    m2 = q1 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u2
        zt3 = -u1 + u3
        zt4 = u0 - u2
        zt5 = u1 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nP, nM) - 1.5707963267948966
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = math.atan2(zt6 + zt9, zt7 - zt8)
        r3 = math.atan2(-zt6 + zt9, zt7 + zt8)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_zyx_py32(q0, q1, q2, q3):
    p1 = q0 + q2
    p2 = -q1 + q3
    m1 = q0 - q2
    m2 = q1 + q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        zt2 = u0 + u2
        zt3 = -u1 + u3
        zt4 = u0 - u2
        zt5 = u1 + u3
        P1 = zt2
        P2 = zt3
        M1 = zt4
        M2 = zt5
        sP = (zt2*zt2) + (zt3*zt3)
        sM = (zt4*zt4) + (zt5*zt5)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nP, nM)) + _K_m1_5707963267948966
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt9 = M2*P1
        zt6 = M1*P2
        zt7 = M1*P1
        zt8 = M2*P2
        r1 = _f32(math.atan2(zt6 + zt9, zt7 - zt8))
        r3 = _f32(math.atan2(-zt6 + zt9, zt7 + zt8))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_zyx = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_zyx_py, py32=_quat_to_euler_zyx_py32, f64=_quat_to_euler_zyx_f64, f32=_quat_to_euler_zyx_f32)


def quat_to_euler_zyx(q):
    """Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: 34 (generalised).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zyx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_zyx, (q,))


def _dcm_to_euler_zyx_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R20_s = R20[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R20_s, n1_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R20_s = R20[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R20_s, n1_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R01*c3 + R02*s3, R11*c3 - R12*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zyx_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R20_s = R20[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(-R20_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R20_s = R20[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(-R20_s, n1_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R01*c3 + R02*s3, R11*c3 - R12*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zyx_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(-R20, n1)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(-R20, n1)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R01*c3 + R02*s3, R11*c3 - R12*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_zyx_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(-R20, n1))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(-R20, n1))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R01*c3 + R02*s3, R11*c3 - R12*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_zyx = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_zyx_py, py32=_dcm_to_euler_zyx_py32, f64=_dcm_to_euler_zyx_f64, f32=_dcm_to_euler_zyx_f32)


def dcm_to_euler_zyx(R, *, tol=None):
    """Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2,
    pi/2]; atan2 of the entries that carry the outer angles (full relative precision
    near gimbal lock), the first angle from R R_3(-third) (consistent with the third),
    third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zyx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_zyx, (R,), tol)


def _euler_xyx_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles1)
    zt1 = np.sin(angles1)
    zt2 = np.sin(angles2)
    zt3 = np.cos(angles2)
    zt4 = np.sin(angles0)
    zt5 = np.cos(angles0)
    zt6 = zt2*zt4
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        -zt0*zt6 + zt3*zt5,
        -zt0*zt8 - zt7,
        -zt1*zt5,
        zt0*zt7 + zt8,
        zt0*zt3*zt5 - zt6,
    )


_euler_xyx_to_dcm_f32 = _euler_xyx_to_dcm_f64


def _euler_xyx_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles1)
    zt1 = math.sin(angles1)
    zt2 = math.sin(angles2)
    zt3 = math.cos(angles2)
    zt4 = math.sin(angles0)
    zt5 = math.cos(angles0)
    zt6 = zt2*zt4
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        -zt0*zt6 + zt3*zt5,
        -zt0*zt8 - zt7,
        -zt1*zt5,
        zt0*zt7 + zt8,
        zt0*zt3*zt5 - zt6,
    )


def _euler_xyx_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles1))
    zt1 = _f32(math.sin(angles1))
    zt2 = _f32(math.sin(angles2))
    zt3 = _f32(math.cos(angles2))
    zt4 = _f32(math.sin(angles0))
    zt5 = _f32(math.cos(angles0))
    zt6 = zt2*zt4
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        -zt0*zt6 + zt3*zt5,
        -zt0*zt8 - zt7,
        -zt1*zt5,
        zt0*zt7 + zt8,
        zt0*zt3*zt5 - zt6,
    )


_SPEC_euler_xyx_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyx_to_dcm_py, py32=_euler_xyx_to_dcm_py32, f64=_euler_xyx_to_dcm_f64, f32=_euler_xyx_to_dcm_f32)


def euler_xyx_to_dcm(angles):
    """DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyx_to_dcm, (angles,))


def _euler_xyx_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = np.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt4)
    zt8 = np.cos(zt0)
    zt9 = np.sin(zt2)
    zt10 = zt1*zt9
    zt11 = zt8*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt5 + zt11*zt7,
        -zt10*zt7 + zt11*zt5,
    )


_euler_xyx_to_quat_f32 = _euler_xyx_to_quat_f64


def _euler_xyx_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = math.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt4)
    zt8 = math.cos(zt0)
    zt9 = math.sin(zt2)
    zt10 = zt1*zt9
    zt11 = zt8*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt5 + zt11*zt7,
        -zt10*zt7 + zt11*zt5,
    )


def _euler_xyx_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles2
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles1
    zt3 = _f32(math.cos(zt2))
    zt4 = _K_0_5*angles0
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt4))
    zt8 = _f32(math.cos(zt0))
    zt9 = _f32(math.sin(zt2))
    zt10 = zt1*zt9
    zt11 = zt8*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt5 + zt11*zt7,
        -zt10*zt7 + zt11*zt5,
    )


_SPEC_euler_xyx_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyx_to_quat_py, py32=_euler_xyx_to_quat_py32, f64=_euler_xyx_to_quat_f64, f32=_euler_xyx_to_quat_f32)


def euler_xyx_to_quat(angles):
    """Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyx_to_quat, (angles,))


def _quat_to_euler_xyx_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u1_s
        M1[_m] = u2_s
        M2[_m] = u3_s
        sP[_m] = (u0_s*u0_s) + (u1_s*u1_s)
        sM[_m] = (u2_s*u2_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xyx_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u1_s
        M1[_m] = u2_s
        M2[_m] = u3_s
        sP[_m] = (u0_s*u0_s) + (u1_s*u1_s)
        sM[_m] = (u2_s*u2_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xyx_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u1
        M1 = u2
        M2 = u3
        sP = (u0*u0) + (u1*u1)
        sM = (u2*u2) + (u3*u3)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_xyx_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u1
        M1 = u2
        M2 = u3
        sP = (u0*u0) + (u1*u1)
        sM = (u2*u2) + (u3*u3)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_xyx = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_xyx_py, py32=_quat_to_euler_xyx_py32, f64=_quat_to_euler_xyx_f64, f32=_quat_to_euler_xyx_f32)


def quat_to_euler_xyx(q):
    """Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xyx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_xyx, (q,))


def _dcm_to_euler_xyx_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R00_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R00_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R21*c3 - R22*s3, R11*c3 - R12*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xyx_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R00_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R00_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R21*c3 - R22*s3, R11*c3 - R12*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xyx_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R00)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R00)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R21*c3 - R22*s3, R11*c3 - R12*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_xyx_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R00))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R00))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R21*c3 - R22*s3, R11*c3 - R12*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_xyx = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_xyx_py, py32=_dcm_to_euler_xyx_py32, f64=_dcm_to_euler_xyx_f64, f32=_dcm_to_euler_xyx_f32)


def dcm_to_euler_xyx(R, *, tol=None):
    """Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xyx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_xyx, (R,), tol)


def _euler_xzx_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles1)
    zt1 = np.sin(angles1)
    zt2 = np.cos(angles2)
    zt3 = np.sin(angles2)
    zt4 = np.cos(angles0)
    zt5 = np.sin(angles0)
    zt6 = zt3*zt5
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        -zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        zt0*zt2*zt4 - zt6,
        -zt0*zt8 - zt7,
        zt1*zt5,
        zt0*zt7 + zt8,
        -zt0*zt6 + zt2*zt4,
    )


_euler_xzx_to_dcm_f32 = _euler_xzx_to_dcm_f64


def _euler_xzx_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles1)
    zt1 = math.sin(angles1)
    zt2 = math.cos(angles2)
    zt3 = math.sin(angles2)
    zt4 = math.cos(angles0)
    zt5 = math.sin(angles0)
    zt6 = zt3*zt5
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        -zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        zt0*zt2*zt4 - zt6,
        -zt0*zt8 - zt7,
        zt1*zt5,
        zt0*zt7 + zt8,
        -zt0*zt6 + zt2*zt4,
    )


def _euler_xzx_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles1))
    zt1 = _f32(math.sin(angles1))
    zt2 = _f32(math.cos(angles2))
    zt3 = _f32(math.sin(angles2))
    zt4 = _f32(math.cos(angles0))
    zt5 = _f32(math.sin(angles0))
    zt6 = zt3*zt5
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (
        zt0,
        -zt1*zt2,
        zt1*zt3,
        zt1*zt4,
        zt0*zt2*zt4 - zt6,
        -zt0*zt8 - zt7,
        zt1*zt5,
        zt0*zt7 + zt8,
        -zt0*zt6 + zt2*zt4,
    )


_SPEC_euler_xzx_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzx_to_dcm_py, py32=_euler_xzx_to_dcm_py32, f64=_euler_xzx_to_dcm_f64, f32=_euler_xzx_to_dcm_f32)


def euler_xzx_to_dcm(angles):
    """DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzx_to_dcm, (angles,))


def _euler_xzx_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = np.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt4)
    zt8 = np.cos(zt0)
    zt9 = np.sin(zt2)
    zt11 = zt7*zt9
    zt10 = zt5*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt1*zt11 - zt10*zt8,
        zt1*zt10 + zt11*zt8,
    )


_euler_xzx_to_quat_f32 = _euler_xzx_to_quat_f64


def _euler_xzx_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = math.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt4)
    zt8 = math.cos(zt0)
    zt9 = math.sin(zt2)
    zt11 = zt7*zt9
    zt10 = zt5*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt1*zt11 - zt10*zt8,
        zt1*zt10 + zt11*zt8,
    )


def _euler_xzx_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles2
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles1
    zt3 = _f32(math.cos(zt2))
    zt4 = _K_0_5*angles0
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt4))
    zt8 = _f32(math.cos(zt0))
    zt9 = _f32(math.sin(zt2))
    zt11 = zt7*zt9
    zt10 = zt5*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt1*zt3*zt7 + zt6*zt8,
        zt1*zt11 - zt10*zt8,
        zt1*zt10 + zt11*zt8,
    )


_SPEC_euler_xzx_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzx_to_quat_py, py32=_euler_xzx_to_quat_py32, f64=_euler_xzx_to_quat_f64, f32=_euler_xzx_to_quat_f32)


def euler_xzx_to_quat(angles):
    """Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzx_to_quat, (angles,))


def _quat_to_euler_xzx_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u1_s
        M1[_m] = u3_s
        M2[_m] = -u2_s
        sP[_m] = (u0_s*u0_s) + (u1_s*u1_s)
        sM[_m] = (u2_s*u2_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xzx_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u1_s
        M1[_m] = u3_s
        M2[_m] = -u2_s
        sP[_m] = (u0_s*u0_s) + (u1_s*u1_s)
        sM[_m] = (u2_s*u2_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_xzx_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u1
        M1 = u3
        M2 = -u2
        sP = (u0*u0) + (u1*u1)
        sM = (u2*u2) + (u3*u3)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_xzx_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u1
        M1 = u3
        M2 = -u2
        sP = (u0*u0) + (u1*u1)
        sM = (u2*u2) + (u3*u3)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_xzx = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_xzx_py, py32=_quat_to_euler_xzx_py32, f64=_quat_to_euler_xzx_f64, f32=_quat_to_euler_xzx_f32)


def quat_to_euler_xzx(q):
    """Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xzx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_xzx, (q,))


def _dcm_to_euler_xzx_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R00_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R00_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R11*s3 - R12*c3, R21*s3 + R22*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xzx_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R00_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R00_s = R00[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R00_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R11*s3 - R12*c3, R21*s3 + R22*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_xzx_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R00)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R00)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R11*s3 - R12*c3, R21*s3 + R22*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_xzx_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R00))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R00))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R11*s3 - R12*c3, R21*s3 + R22*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_xzx = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_xzx_py, py32=_dcm_to_euler_xzx_py32, f64=_dcm_to_euler_xzx_f64, f32=_dcm_to_euler_xzx_f32)


def dcm_to_euler_xzx(R, *, tol=None):
    """Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic xzx angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_xzx, (R,), tol)


def _euler_yxy_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles2)
    zt9 = zt0*zt1
    zt2 = np.cos(angles1)
    zt3 = np.sin(angles0)
    zt4 = np.sin(angles2)
    zt5 = zt3*zt4
    zt6 = np.sin(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        zt3*zt6,
        zt2*zt8 + zt7,
        zt4*zt6,
        zt2,
        -zt1*zt6,
        -zt2*zt7 - zt8,
        zt0*zt6,
        zt2*zt9 - zt5,
    )


_euler_yxy_to_dcm_f32 = _euler_yxy_to_dcm_f64


def _euler_yxy_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles2)
    zt9 = zt0*zt1
    zt2 = math.cos(angles1)
    zt3 = math.sin(angles0)
    zt4 = math.sin(angles2)
    zt5 = zt3*zt4
    zt6 = math.sin(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        zt3*zt6,
        zt2*zt8 + zt7,
        zt4*zt6,
        zt2,
        -zt1*zt6,
        -zt2*zt7 - zt8,
        zt0*zt6,
        zt2*zt9 - zt5,
    )


def _euler_yxy_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles2))
    zt9 = zt0*zt1
    zt2 = _f32(math.cos(angles1))
    zt3 = _f32(math.sin(angles0))
    zt4 = _f32(math.sin(angles2))
    zt5 = zt3*zt4
    zt6 = _f32(math.sin(angles1))
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (
        -zt2*zt5 + zt9,
        zt3*zt6,
        zt2*zt8 + zt7,
        zt4*zt6,
        zt2,
        -zt1*zt6,
        -zt2*zt7 - zt8,
        zt0*zt6,
        zt2*zt9 - zt5,
    )


_SPEC_euler_yxy_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxy_to_dcm_py, py32=_euler_yxy_to_dcm_py32, f64=_euler_yxy_to_dcm_f64, f32=_euler_yxy_to_dcm_f32)


def euler_yxy_to_dcm(angles):
    """DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxy_to_dcm, (angles,))


def _euler_yxy_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = np.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt2)
    zt8 = np.cos(zt4)
    zt9 = np.sin(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
        -zt10*zt9 + zt5*zt7*zt9,
    )


_euler_yxy_to_quat_f32 = _euler_yxy_to_quat_f64


def _euler_yxy_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = math.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt2)
    zt8 = math.cos(zt4)
    zt9 = math.sin(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
        -zt10*zt9 + zt5*zt7*zt9,
    )


def _euler_yxy_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles1
    zt1 = _f32(math.cos(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt2))
    zt8 = _f32(math.cos(zt4))
    zt9 = _f32(math.sin(zt0))
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
        -zt10*zt9 + zt5*zt7*zt9,
    )


_SPEC_euler_yxy_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxy_to_quat_py, py32=_euler_yxy_to_quat_py32, f64=_euler_yxy_to_quat_f64, f32=_euler_yxy_to_quat_f32)


def euler_yxy_to_quat(angles):
    """Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxy_to_quat, (angles,))


def _quat_to_euler_yxy_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u2_s
        M1[_m] = u1_s
        M2[_m] = -u3_s
        sP[_m] = (u0_s*u0_s) + (u2_s*u2_s)
        sM[_m] = (u1_s*u1_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yxy_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u2_s
        M1[_m] = u1_s
        M2[_m] = -u3_s
        sP[_m] = (u0_s*u0_s) + (u2_s*u2_s)
        sM[_m] = (u1_s*u1_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yxy_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u2
        M1 = u1
        M2 = -u3
        sP = (u0*u0) + (u2*u2)
        sM = (u1*u1) + (u3*u3)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_yxy_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u2
        M1 = u1
        M2 = -u3
        sP = (u0*u0) + (u2*u2)
        sM = (u1*u1) + (u3*u3)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_yxy = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_yxy_py, py32=_quat_to_euler_yxy_py32, f64=_quat_to_euler_yxy_f64, f32=_quat_to_euler_yxy_f32)


def quat_to_euler_yxy(q):
    """Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yxy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_yxy, (q,))


def _dcm_to_euler_yxy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R11_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R11_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R20*c3 - R22*s3, R00*c3 + R02*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yxy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R11_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R11_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R20*c3 - R22*s3, R00*c3 + R02*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yxy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R11)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R11)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R20*c3 - R22*s3, R00*c3 + R02*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_yxy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R11))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R11))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R20*c3 - R22*s3, R00*c3 + R02*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_yxy = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_yxy_py, py32=_dcm_to_euler_yxy_py32, f64=_dcm_to_euler_yxy_f64, f32=_dcm_to_euler_yxy_f32)


def dcm_to_euler_yxy(R, *, tol=None):
    """Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yxy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_yxy, (R,), tol)


def _euler_yzy_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.sin(angles0)
    zt1 = np.sin(angles2)
    zt2 = zt0*zt1
    zt3 = np.cos(angles0)
    zt4 = np.cos(angles1)
    zt5 = np.cos(angles2)
    zt6 = np.sin(angles1)
    zt7 = zt0*zt5
    zt8 = zt1*zt3
    return (
        -zt2 + zt3*zt4*zt5,
        -zt3*zt6,
        zt4*zt8 + zt7,
        zt5*zt6,
        zt4,
        zt1*zt6,
        -zt4*zt7 - zt8,
        zt0*zt6,
        -zt2*zt4 + zt3*zt5,
    )


_euler_yzy_to_dcm_f32 = _euler_yzy_to_dcm_f64


def _euler_yzy_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.sin(angles0)
    zt1 = math.sin(angles2)
    zt2 = zt0*zt1
    zt3 = math.cos(angles0)
    zt4 = math.cos(angles1)
    zt5 = math.cos(angles2)
    zt6 = math.sin(angles1)
    zt7 = zt0*zt5
    zt8 = zt1*zt3
    return (
        -zt2 + zt3*zt4*zt5,
        -zt3*zt6,
        zt4*zt8 + zt7,
        zt5*zt6,
        zt4,
        zt1*zt6,
        -zt4*zt7 - zt8,
        zt0*zt6,
        -zt2*zt4 + zt3*zt5,
    )


def _euler_yzy_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.sin(angles0))
    zt1 = _f32(math.sin(angles2))
    zt2 = zt0*zt1
    zt3 = _f32(math.cos(angles0))
    zt4 = _f32(math.cos(angles1))
    zt5 = _f32(math.cos(angles2))
    zt6 = _f32(math.sin(angles1))
    zt7 = zt0*zt5
    zt8 = zt1*zt3
    return (
        -zt2 + zt3*zt4*zt5,
        -zt3*zt6,
        zt4*zt8 + zt7,
        zt5*zt6,
        zt4,
        zt1*zt6,
        -zt4*zt7 - zt8,
        zt0*zt6,
        -zt2*zt4 + zt3*zt5,
    )


_SPEC_euler_yzy_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzy_to_dcm_py, py32=_euler_yzy_to_dcm_py32, f64=_euler_yzy_to_dcm_f64, f32=_euler_yzy_to_dcm_f32)


def euler_yzy_to_dcm(angles):
    """DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzy_to_dcm, (angles,))


def _euler_yzy_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = np.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = np.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt4)
    zt8 = np.cos(zt0)
    zt9 = np.sin(zt2)
    zt10 = zt8*zt9
    zt11 = zt1*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt10*zt5 - zt11*zt7,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt7 + zt11*zt5,
    )


_euler_yzy_to_quat_f32 = _euler_yzy_to_quat_f64


def _euler_yzy_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles2
    zt1 = math.sin(zt0)
    zt2 = 0.5*angles1
    zt3 = math.cos(zt2)
    zt4 = 0.5*angles0
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt4)
    zt8 = math.cos(zt0)
    zt9 = math.sin(zt2)
    zt10 = zt8*zt9
    zt11 = zt1*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt10*zt5 - zt11*zt7,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt7 + zt11*zt5,
    )


def _euler_yzy_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles2
    zt1 = _f32(math.sin(zt0))
    zt2 = _K_0_5*angles1
    zt3 = _f32(math.cos(zt2))
    zt4 = _K_0_5*angles0
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt4))
    zt8 = _f32(math.cos(zt0))
    zt9 = _f32(math.sin(zt2))
    zt10 = zt8*zt9
    zt11 = zt1*zt9
    return (
        -zt1*zt6 + zt3*zt7*zt8,
        zt10*zt5 - zt11*zt7,
        zt1*zt3*zt7 + zt6*zt8,
        zt10*zt7 + zt11*zt5,
    )


_SPEC_euler_yzy_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzy_to_quat_py, py32=_euler_yzy_to_quat_py32, f64=_euler_yzy_to_quat_f64, f32=_euler_yzy_to_quat_f32)


def euler_yzy_to_quat(angles):
    """Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzy_to_quat, (angles,))


def _quat_to_euler_yzy_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u2_s
        M1[_m] = u3_s
        M2[_m] = u1_s
        sP[_m] = (u0_s*u0_s) + (u2_s*u2_s)
        sM[_m] = (u1_s*u1_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yzy_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u2_s
        M1[_m] = u3_s
        M2[_m] = u1_s
        sP[_m] = (u0_s*u0_s) + (u2_s*u2_s)
        sM[_m] = (u1_s*u1_s) + (u3_s*u3_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_yzy_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u2
        M1 = u3
        M2 = u1
        sP = (u0*u0) + (u2*u2)
        sM = (u1*u1) + (u3*u3)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_yzy_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u2
        M1 = u3
        M2 = u1
        sP = (u0*u0) + (u2*u2)
        sM = (u1*u1) + (u3*u3)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_yzy = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_yzy_py, py32=_quat_to_euler_yzy_py32, f64=_quat_to_euler_yzy_f64, f32=_quat_to_euler_yzy_f32)


def quat_to_euler_yzy(q):
    """Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yzy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_yzy, (q,))


def _dcm_to_euler_yzy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R11_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R11_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R00*s3 + R02*c3, -R20*s3 + R22*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yzy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R11_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R11_s = R11[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R11_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R00*s3 + R02*c3, -R20*s3 + R22*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_yzy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R11)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R11)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R00*s3 + R02*c3, -R20*s3 + R22*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_yzy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R11))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R11))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R00*s3 + R02*c3, -R20*s3 + R22*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_yzy = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_yzy_py, py32=_dcm_to_euler_yzy_py32, f64=_dcm_to_euler_yzy_f64, f32=_dcm_to_euler_yzy_f32)


def dcm_to_euler_yzy(R, *, tol=None):
    """Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic yzy angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_yzy, (R,), tol)


def _euler_zxz_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.cos(angles0)
    zt1 = np.cos(angles2)
    zt9 = zt0*zt1
    zt2 = np.cos(angles1)
    zt3 = np.sin(angles0)
    zt4 = np.sin(angles2)
    zt5 = zt3*zt4
    zt6 = zt0*zt4
    zt7 = zt1*zt3
    zt8 = np.sin(angles1)
    return (
        -zt2*zt5 + zt9,
        -zt2*zt7 - zt6,
        zt3*zt8,
        zt2*zt6 + zt7,
        zt2*zt9 - zt5,
        -zt0*zt8,
        zt4*zt8,
        zt1*zt8,
        zt2,
    )


_euler_zxz_to_dcm_f32 = _euler_zxz_to_dcm_f64


def _euler_zxz_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.cos(angles0)
    zt1 = math.cos(angles2)
    zt9 = zt0*zt1
    zt2 = math.cos(angles1)
    zt3 = math.sin(angles0)
    zt4 = math.sin(angles2)
    zt5 = zt3*zt4
    zt6 = zt0*zt4
    zt7 = zt1*zt3
    zt8 = math.sin(angles1)
    return (
        -zt2*zt5 + zt9,
        -zt2*zt7 - zt6,
        zt3*zt8,
        zt2*zt6 + zt7,
        zt2*zt9 - zt5,
        -zt0*zt8,
        zt4*zt8,
        zt1*zt8,
        zt2,
    )


def _euler_zxz_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.cos(angles0))
    zt1 = _f32(math.cos(angles2))
    zt9 = zt0*zt1
    zt2 = _f32(math.cos(angles1))
    zt3 = _f32(math.sin(angles0))
    zt4 = _f32(math.sin(angles2))
    zt5 = zt3*zt4
    zt6 = zt0*zt4
    zt7 = zt1*zt3
    zt8 = _f32(math.sin(angles1))
    return (
        -zt2*zt5 + zt9,
        -zt2*zt7 - zt6,
        zt3*zt8,
        zt2*zt6 + zt7,
        zt2*zt9 - zt5,
        -zt0*zt8,
        zt4*zt8,
        zt1*zt8,
        zt2,
    )


_SPEC_euler_zxz_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxz_to_dcm_py, py32=_euler_zxz_to_dcm_py32, f64=_euler_zxz_to_dcm_f64, f32=_euler_zxz_to_dcm_f32)


def euler_zxz_to_dcm(angles):
    """DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxz_to_dcm, (angles,))


def _euler_zxz_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = np.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt2)
    zt8 = np.cos(zt4)
    zt9 = np.sin(zt0)
    zt10 = zt3*zt8
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt10*zt9 - zt11*zt9,
        zt1*zt10 + zt1*zt11,
    )


_euler_zxz_to_quat_f32 = _euler_zxz_to_quat_f64


def _euler_zxz_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = math.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt2)
    zt8 = math.cos(zt4)
    zt9 = math.sin(zt0)
    zt10 = zt3*zt8
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt10*zt9 - zt11*zt9,
        zt1*zt10 + zt1*zt11,
    )


def _euler_zxz_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles1
    zt1 = _f32(math.cos(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt2))
    zt8 = _f32(math.cos(zt4))
    zt9 = _f32(math.sin(zt0))
    zt10 = zt3*zt8
    zt11 = zt5*zt7
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        zt6*zt9 + zt7*zt8*zt9,
        zt10*zt9 - zt11*zt9,
        zt1*zt10 + zt1*zt11,
    )


_SPEC_euler_zxz_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxz_to_quat_py, py32=_euler_zxz_to_quat_py32, f64=_euler_zxz_to_quat_f64, f32=_euler_zxz_to_quat_f32)


def euler_zxz_to_quat(angles):
    """Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxz_to_quat, (angles,))


def _quat_to_euler_zxz_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u3_s
        M1[_m] = u1_s
        M2[_m] = u2_s
        sP[_m] = (u0_s*u0_s) + (u3_s*u3_s)
        sM[_m] = (u1_s*u1_s) + (u2_s*u2_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zxz_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u3_s
        M1[_m] = u1_s
        M2[_m] = u2_s
        sP[_m] = (u0_s*u0_s) + (u3_s*u3_s)
        sM[_m] = (u1_s*u1_s) + (u2_s*u2_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zxz_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u3
        M1 = u1
        M2 = u2
        sP = (u0*u0) + (u3*u3)
        sM = (u1*u1) + (u2*u2)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_zxz_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u3
        M1 = u1
        M2 = u2
        sP = (u0*u0) + (u3*u3)
        sM = (u1*u1) + (u2*u2)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_zxz = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_zxz_py, py32=_quat_to_euler_zxz_py32, f64=_quat_to_euler_zxz_f64, f32=_quat_to_euler_zxz_f32)


def quat_to_euler_zxz(q):
    """Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zxz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_zxz, (q,))


def _dcm_to_euler_zxz_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R22_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R22_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*c3 - R11*s3, R00*c3 - R01*s3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zxz_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R22_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R22_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(R10*c3 - R11*s3, R00*c3 - R01*s3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zxz_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R22)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R22)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(R10*c3 - R11*s3, R00*c3 - R01*s3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_zxz_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R22))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R22))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(R10*c3 - R11*s3, R00*c3 - R01*s3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_zxz = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_zxz_py, py32=_dcm_to_euler_zxz_py32, f64=_dcm_to_euler_zxz_f64, f32=_dcm_to_euler_zxz_f32)


def dcm_to_euler_zxz(R, *, tol=None):
    """Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zxz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_zxz, (R,), tol)


def _euler_zyz_to_dcm_f64(angles0, angles1, angles2):
    zt0 = np.sin(angles0)
    zt1 = np.sin(angles2)
    zt2 = zt0*zt1
    zt3 = np.cos(angles0)
    zt4 = np.cos(angles1)
    zt5 = np.cos(angles2)
    zt6 = zt0*zt5
    zt7 = zt1*zt3
    zt8 = np.sin(angles1)
    return (
        -zt2 + zt3*zt4*zt5,
        -zt4*zt7 - zt6,
        zt3*zt8,
        zt4*zt6 + zt7,
        -zt2*zt4 + zt3*zt5,
        zt0*zt8,
        -zt5*zt8,
        zt1*zt8,
        zt4,
    )


_euler_zyz_to_dcm_f32 = _euler_zyz_to_dcm_f64


def _euler_zyz_to_dcm_py(angles0, angles1, angles2):
    zt0 = math.sin(angles0)
    zt1 = math.sin(angles2)
    zt2 = zt0*zt1
    zt3 = math.cos(angles0)
    zt4 = math.cos(angles1)
    zt5 = math.cos(angles2)
    zt6 = zt0*zt5
    zt7 = zt1*zt3
    zt8 = math.sin(angles1)
    return (
        -zt2 + zt3*zt4*zt5,
        -zt4*zt7 - zt6,
        zt3*zt8,
        zt4*zt6 + zt7,
        -zt2*zt4 + zt3*zt5,
        zt0*zt8,
        -zt5*zt8,
        zt1*zt8,
        zt4,
    )


def _euler_zyz_to_dcm_py32(angles0, angles1, angles2):
    zt0 = _f32(math.sin(angles0))
    zt1 = _f32(math.sin(angles2))
    zt2 = zt0*zt1
    zt3 = _f32(math.cos(angles0))
    zt4 = _f32(math.cos(angles1))
    zt5 = _f32(math.cos(angles2))
    zt6 = zt0*zt5
    zt7 = zt1*zt3
    zt8 = _f32(math.sin(angles1))
    return (
        -zt2 + zt3*zt4*zt5,
        -zt4*zt7 - zt6,
        zt3*zt8,
        zt4*zt6 + zt7,
        -zt2*zt4 + zt3*zt5,
        zt0*zt8,
        -zt5*zt8,
        zt1*zt8,
        zt4,
    )


_SPEC_euler_zyz_to_dcm = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyz_to_dcm_py, py32=_euler_zyz_to_dcm_py32, f64=_euler_zyz_to_dcm_f64, f32=_euler_zyz_to_dcm_f32)


def euler_zyz_to_dcm(angles):
    """DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyz_to_dcm, (angles,))


def _euler_zyz_to_quat_f64(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = np.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = np.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = np.sin(zt4)
    zt6 = zt3*zt5
    zt7 = np.cos(zt2)
    zt8 = np.cos(zt4)
    zt9 = np.sin(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        -zt10*zt9 + zt5*zt7*zt9,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
    )


_euler_zyz_to_quat_f32 = _euler_zyz_to_quat_f64


def _euler_zyz_to_quat_py(angles0, angles1, angles2):
    zt0 = 0.5*angles1
    zt1 = math.cos(zt0)
    zt2 = 0.5*angles0
    zt3 = math.sin(zt2)
    zt4 = 0.5*angles2
    zt5 = math.sin(zt4)
    zt6 = zt3*zt5
    zt7 = math.cos(zt2)
    zt8 = math.cos(zt4)
    zt9 = math.sin(zt0)
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        -zt10*zt9 + zt5*zt7*zt9,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
    )


def _euler_zyz_to_quat_py32(angles0, angles1, angles2):
    zt0 = _K_0_5*angles1
    zt1 = _f32(math.cos(zt0))
    zt2 = _K_0_5*angles0
    zt3 = _f32(math.sin(zt2))
    zt4 = _K_0_5*angles2
    zt5 = _f32(math.sin(zt4))
    zt6 = zt3*zt5
    zt7 = _f32(math.cos(zt2))
    zt8 = _f32(math.cos(zt4))
    zt9 = _f32(math.sin(zt0))
    zt10 = zt3*zt8
    return (
        -zt1*zt6 + zt1*zt7*zt8,
        -zt10*zt9 + zt5*zt7*zt9,
        zt6*zt9 + zt7*zt8*zt9,
        zt1*zt10 + zt1*zt5*zt7,
    )


_SPEC_euler_zyz_to_quat = _Spec(
    inputs=(('angles', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyz_to_quat_py, py32=_euler_zyz_to_quat_py32, f64=_euler_zyz_to_quat_f64, f32=_euler_zyz_to_quat_f32)


def euler_zyz_to_quat(angles):
    """Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyz_to_quat, (angles,))


def _quat_to_euler_zyz_f64(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64), (n2r < _SQ_LO_F64),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((2251799813685248.0*np.abs(q0_s) + 2251799813685248.0*np.abs(q1_s) + 2251799813685248.0*np.abs(q2_s) + 2251799813685248.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F64) & (n2r <= _SQ_HI_F64),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u3_s
        M1[_m] = u2_s
        M2[_m] = -u1_s
        sP[_m] = (u0_s*u0_s) + (u3_s*u3_s)
        sM[_m] = (u1_s*u1_s) + (u2_s*u2_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F64*nP), (nP <= _GIMBAL_LOCK_F64*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s))
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s))
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zyz_f32(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    # u0, u1, u2, u3: |x|^2 in range | tiny (also 0): x / (2^p m) | huge (also NaN, inf): x / m
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32), (n2r < _SQ_LO_F32),)
    u0 = np.empty_like(q0)
    u1 = np.empty_like(q0)
    u2 = np.empty_like(q0)
    u3 = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        u0[_m] = q0_s
        u1[_m] = q1_s
        u2[_m] = q2_s
        u3[_m] = q3_s
    _m = _arm[1]  # tiny (also 0): x / (2^p m)
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt0 = (1/((4194304.0*np.abs(q0_s) + 4194304.0*np.abs(q1_s) + 4194304.0*np.abs(q2_s) + 4194304.0*np.abs(q3_s))))
        u0[_m] = q0_s*zt0
        u1[_m] = q1_s*zt0
        u2[_m] = q2_s*zt0
        u3[_m] = q3_s*zt0
    _m = _arm[2]  # huge (also NaN, inf): x / m
    if _m is not None:
        q0_s = q0[_m]
        q1_s = q1[_m]
        q2_s = q2[_m]
        q3_s = q3[_m]
        zt1 = (1/((0.25*np.abs(q0_s) + 0.25*np.abs(q1_s) + 0.25*np.abs(q2_s) + 0.25*np.abs(q3_s))))
        u0[_m] = q0_s*zt1
        u1[_m] = q1_s*zt1
        u2[_m] = q2_s*zt1
        u3[_m] = q3_s*zt1
    # P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    _arm = _arms((n2r >= _SQ_LO_F32) & (n2r <= _SQ_HI_F32),)
    P1 = np.empty_like(q0)
    P2 = np.empty_like(q0)
    M1 = np.empty_like(q0)
    M2 = np.empty_like(q0)
    sP = np.empty_like(q0)
    sM = np.empty_like(q0)
    _m = _arm[0]  # |x|^2 in range
    if _m is not None:
        m1_s = m1[_m]
        m2_s = m2[_m]
        p1_s = p1[_m]
        p2_s = p2[_m]
        sMr_s = sMr[_m]
        sPr_s = sPr[_m]
        P1[_m] = p1_s
        P2[_m] = p2_s
        M1[_m] = m1_s
        M2[_m] = m2_s
        sP[_m] = sPr_s
        sM[_m] = sMr_s
    _m = _arm[1]  # from the rescaled x
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        u2_s = u2[_m]
        u3_s = u3[_m]
        P1[_m] = u0_s
        P2[_m] = u3_s
        M1[_m] = u2_s
        M2[_m] = -u1_s
        sP[_m] = (u0_s*u0_s) + (u3_s*u3_s)
        sM[_m] = (u1_s*u1_s) + (u2_s*u2_s)
    nP = np.sqrt(sP)
    nM = np.sqrt(sM)
    e2 = 2*np.arctan2(nM, nP, dtype=_F64).astype(_F32)
    # r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    _arm = _arms((nM <= _GIMBAL_LOCK_F32*nP), (nP <= _GIMBAL_LOCK_F32*nM),)
    r1 = np.empty_like(q0)
    r3 = np.empty_like(q0)
    _m = _arm[0]  # lock: |M| = 0, first = 2 sigma, third 0
    if _m is not None:
        P1_s = P1[_m]
        P2_s = P2[_m]
        r1[_m] = np.arctan2(2*P1_s*P2_s, (P1_s*P1_s) - (P2_s*P2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[1]  # lock: |P| = 0, first = 2 delta, third 0
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        r1[_m] = np.arctan2(2*M1_s*M2_s, (M1_s*M1_s) - (M2_s*M2_s), dtype=_F64).astype(_F32)
        r3[_m] = 0
    _m = _arm[2]  # regular
    if _m is not None:
        M1_s = M1[_m]
        M2_s = M2[_m]
        P1_s = P1[_m]
        P2_s = P2[_m]
        zt2 = M1_s*P2_s
        zt3 = M2_s*P1_s
        zt4 = M1_s*P1_s
        zt5 = M2_s*P2_s
        r1[_m] = np.arctan2(zt2 + zt3, zt4 - zt5, dtype=_F64).astype(_F32)
        r3[_m] = np.arctan2(zt2 - zt3, zt4 + zt5, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(q0)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _quat_to_euler_zyz_py(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F64):  # tiny (also 0): x / (2^p m)
        zt0 = (1/((2251799813685248.0*abs(q0) + 2251799813685248.0*abs(q1) + 2251799813685248.0*abs(q2) + 2251799813685248.0*abs(q3))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (1/((0.25*abs(q0) + 0.25*abs(q1) + 0.25*abs(q2) + 0.25*abs(q3))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F64) and (n2r <= _SQ_HI_F64):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u3
        M1 = u2
        M2 = -u1
        sP = (u0*u0) + (u3*u3)
        sM = (u1*u1) + (u2*u2)
    nP = math.sqrt(sP)
    nM = math.sqrt(sM)
    e2 = 2*math.atan2(nM, nP)
    if (nM <= _GIMBAL_LOCK_F64*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = math.atan2(2*P1*P2, (P1*P1) - (P2*P2))
        r3 = 0
    elif (nP <= _GIMBAL_LOCK_F64*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = math.atan2(2*M1*M2, (M1*M1) - (M2*M2))
        r3 = 0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = math.atan2(zt2 + zt3, zt4 - zt5)
        r3 = math.atan2(zt2 - zt3, zt4 + zt5)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _quat_to_euler_zyz_py32(q0, q1, q2, q3):
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = (p1*p1) + (p2*p2)
    sMr = (m1*m1) + (m2*m2)
    n2r = sMr + sPr
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        u0 = q0
        u1 = q1
        u2 = q2
        u3 = q3
    elif (n2r < _SQ_LO_F32):  # tiny (also 0): x / (2^p m)
        zt0 = (_K_1_0/((_K_4194304_0*_f32(abs(q0)) + _K_4194304_0*_f32(abs(q1)) + _K_4194304_0*_f32(abs(q2)) + _K_4194304_0*_f32(abs(q3)))))
        u0 = q0*zt0
        u1 = q1*zt0
        u2 = q2*zt0
        u3 = q3*zt0
    else:  # huge (also NaN, inf): x / m
        zt1 = (_K_1_0/((_K_0_25*_f32(abs(q0)) + _K_0_25*_f32(abs(q1)) + _K_0_25*_f32(abs(q2)) + _K_0_25*_f32(abs(q3)))))
        u0 = q0*zt1
        u1 = q1*zt1
        u2 = q2*zt1
        u3 = q3*zt1
    if (n2r >= _SQ_LO_F32) and (n2r <= _SQ_HI_F32):  # |x|^2 in range
        P1 = p1
        P2 = p2
        M1 = m1
        M2 = m2
        sP = sPr
        sM = sMr
    else:  # from the rescaled x
        P1 = u0
        P2 = u3
        M1 = u2
        M2 = -u1
        sP = (u0*u0) + (u3*u3)
        sM = (u1*u1) + (u2*u2)
    nP = _f32(math.sqrt(sP))
    nM = _f32(math.sqrt(sM))
    e2 = _K_2_0*_f32(math.atan2(nM, nP))
    if (nM <= _GIMBAL_LOCK_F32*nP):  # lock: |M| = 0, first = 2 sigma, third 0
        r1 = _f32(math.atan2(_K_2_0*P1*P2, (P1*P1) - (P2*P2)))
        r3 = _K_0_0
    elif (nP <= _GIMBAL_LOCK_F32*nM):  # lock: |P| = 0, first = 2 delta, third 0
        r1 = _f32(math.atan2(_K_2_0*M1*M2, (M1*M1) - (M2*M2)))
        r3 = _K_0_0
    else:  # regular
        zt2 = M1*P2
        zt3 = M2*P1
        zt4 = M1*P1
        zt5 = M2*P2
        r1 = _f32(math.atan2(zt2 + zt3, zt4 - zt5))
        r3 = _f32(math.atan2(zt2 - zt3, zt4 + zt5))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_quat_to_euler_zyz = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('angles', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_euler_zyz_py, py32=_quat_to_euler_zyz_py32, f64=_quat_to_euler_zyz_f64, f32=_quat_to_euler_zyz_f32)


def quat_to_euler_zyz(q):
    """Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
    half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zyz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_euler_zyz, (q,))


def _dcm_to_euler_zyz_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R22_s)
    _m = _arm[1]  # regular
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R22_s)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R00*s3 - R01*c3, R10*s3 + R11*c3)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zyz_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = np.sqrt((x1*x1) + (y1*y1))
    # r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    _arm = _arms((np.abs(sum9) <= 9) & ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32), (np.abs(sum9) <= 9),)
    r3 = np.empty_like(R00)
    c3 = np.empty_like(R00)
    s3 = np.empty_like(R00)
    e2 = np.empty_like(R00)
    _m = _arm[0]  # lock: n = 0, third angle 0
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        r3[_m] = 0
        c3[_m] = 1
        s3[_m] = 0
        e2[_m] = np.arctan2(n1_s, R22_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # regular
    if _m is not None:
        R22_s = R22[_m]
        n1_s = n1[_m]
        x3_s = x3[_m]
        y3_s = y3[_m]
        r3[_m] = np.arctan2(y3_s, x3_s, dtype=_F64).astype(_F32)
        c3[_m] = x3_s
        s3[_m] = y3_s
        e2[_m] = np.arctan2(n1_s, R22_s, dtype=_F64).astype(_F32)
    _m = _arm[2]  # non-finite entry: NaN
    if _m is not None:
        r3[_m] = np.nan
        c3[_m] = np.nan
        s3[_m] = np.nan
        e2[_m] = np.nan
    r1 = np.arctan2(-R00*s3 - R01*c3, R10*s3 + R11*c3, dtype=_F64).astype(_F32)
    # e1: -pi -> pi | in range
    _arm = _arms((r1 <= -3.141592653589793),)
    e1 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r1_s = r1[_m]
        e1[_m] = r1_s
    # e3: -pi -> pi | in range
    _arm = _arms((r3 <= -3.141592653589793),)
    e3 = np.empty_like(R00)
    _m = _arm[0]  # -pi -> pi
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s + 6.283185307179586
    _m = _arm[1]  # in range
    if _m is not None:
        r3_s = r3[_m]
        e3[_m] = r3_s
    return (e1, e2, e3,)


def _dcm_to_euler_zyz_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = math.sqrt((x1*x1) + (y1*y1))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F64) and (abs(sum9) <= 9):  # lock: n = 0, third angle 0
        r3 = 0
        c3 = 1
        s3 = 0
        e2 = math.atan2(n1, R22)
    elif (abs(sum9) <= 9):  # regular
        r3 = math.atan2(y3, x3)
        c3 = x3
        s3 = y3
        e2 = math.atan2(n1, R22)
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = math.atan2(-R00*s3 - R01*c3, R10*s3 + R11*c3)
    if (r1 <= -3.141592653589793):  # -pi -> pi
        e1 = r1 + 6.283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= -3.141592653589793):  # -pi -> pi
        e3 = r3 + 6.283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


def _dcm_to_euler_zyz_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = _f32(math.sqrt((x1*x1) + (y1*y1)))
    if ((x3*x3) + (y3*y3) <= _GIMBAL_LOCK_SQ_F32) and (_f32(abs(sum9)) <= _K_9_0):  # lock: n = 0, third angle 0
        r3 = _K_0_0
        c3 = _K_1_0
        s3 = _K_0_0
        e2 = _f32(math.atan2(n1, R22))
    elif (_f32(abs(sum9)) <= _K_9_0):  # regular
        r3 = _f32(math.atan2(y3, x3))
        c3 = x3
        s3 = y3
        e2 = _f32(math.atan2(n1, R22))
    else:  # non-finite entry: NaN
        r3 = math.nan
        c3 = math.nan
        s3 = math.nan
        e2 = math.nan
    r1 = _f32(math.atan2(-R00*s3 - R01*c3, R10*s3 + R11*c3))
    if (r1 <= _K_m3_141592653589793):  # -pi -> pi
        e1 = r1 + _K_6_283185307179586
    else:  # in range
        e1 = r1
    if (r3 <= _K_m3_141592653589793):  # -pi -> pi
        e3 = r3 + _K_6_283185307179586
    else:  # in range
        e3 = r3
    return (e1, e2, e3,)


_SPEC_dcm_to_euler_zyz = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('angles', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_euler_zyz_py, py32=_dcm_to_euler_zyz_py32, f64=_dcm_to_euler_zyz_f64, f32=_dcm_to_euler_zyz_f32)


def dcm_to_euler_zyz(R, *, tol=None):
    """Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi];
    atan2 of the entries that carry the outer angles (full relative precision near
    gimbal lock), the first angle from R R_3(-third) (consistent with the third), third
    angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: - (IV).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angles : ndarray, shape (..., 3)
        intrinsic zyz angles

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_euler_zyz, (R,), tol)


def _rpy_to_dcm_f64(rpy0, rpy1, rpy2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zyx_to_dcm_f64(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


_rpy_to_dcm_f32 = _rpy_to_dcm_f64


def _rpy_to_dcm_py(rpy0, rpy1, rpy2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zyx_to_dcm_py(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


def _rpy_to_dcm_py32(rpy0, rpy1, rpy2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zyx_to_dcm_py32(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


_SPEC_rpy_to_dcm = _Spec(
    inputs=(('rpy', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_rpy_to_dcm_py, py32=_rpy_to_dcm_py32, f64=_rpy_to_dcm_f64, f32=_rpy_to_dcm_f32)


def rpy_to_dcm(rpy):
    """DCM of roll, pitch, yaw (intrinsic zyx).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: 34 (inverse).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    rpy : array_like, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rpy_to_dcm, (rpy,))


def _rpy_to_quat_f64(rpy0, rpy1, rpy2):
    c0, c1, c2, c3 = _euler_zyx_to_quat_f64(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3,)


_rpy_to_quat_f32 = _rpy_to_quat_f64


def _rpy_to_quat_py(rpy0, rpy1, rpy2):
    c0, c1, c2, c3 = _euler_zyx_to_quat_py(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3,)


def _rpy_to_quat_py32(rpy0, rpy1, rpy2):
    c0, c1, c2, c3 = _euler_zyx_to_quat_py32(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3,)


_SPEC_rpy_to_quat = _Spec(
    inputs=(('rpy', (3,)),),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_rpy_to_quat_py, py32=_rpy_to_quat_py32, f64=_rpy_to_quat_f64, f32=_rpy_to_quat_f32)


def rpy_to_quat(rpy):
    """Quaternion of roll, pitch, yaw.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: 34 (inverse).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    rpy : array_like, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rpy_to_quat, (rpy,))


def _quat_to_rpy_f64(q0, q1, q2, q3):
    c0, c1, c2 = _quat_to_euler_zyx_f64(q0, q1, q2, q3)
    return (c2, c1, c0,)


def _quat_to_rpy_f32(q0, q1, q2, q3):
    c0, c1, c2 = _quat_to_euler_zyx_f32(q0, q1, q2, q3)
    return (c2, c1, c0,)


def _quat_to_rpy_py(q0, q1, q2, q3):
    c0, c1, c2 = _quat_to_euler_zyx_py(q0, q1, q2, q3)
    return (c2, c1, c0,)


def _quat_to_rpy_py32(q0, q1, q2, q3):
    c0, c1, c2 = _quat_to_euler_zyx_py32(q0, q1, q2, q3)
    return (c2, c1, c0,)


_SPEC_quat_to_rpy = _Spec(
    inputs=(('q', (4,)),),
    outputs=(('rpy', (3,)),),
    nonzero=(0,), unit=(), rotation=(),
    py=_quat_to_rpy_py, py32=_quat_to_rpy_py32, f64=_quat_to_rpy_f64, f32=_quat_to_rpy_f32)


def quat_to_rpy(q):
    """Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale) (q != 0 checked).
    Seed equation: 34 (corrected: atan2).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]

    Returns
    -------
    rpy : ndarray, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero q (all entries 0).
    """
    return _run(_SPEC_quat_to_rpy, (q,))


def _dcm_to_rpy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zyx_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c2, c1, c0,)


def _dcm_to_rpy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zyx_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c2, c1, c0,)


def _dcm_to_rpy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zyx_py(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c2, c1, c0,)


def _dcm_to_rpy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zyx_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c2, c1, c0,)


_SPEC_dcm_to_rpy = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('rpy', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_rpy_py, py32=_dcm_to_rpy_py32, f64=_dcm_to_rpy_f64, f32=_dcm_to_rpy_f32)


def dcm_to_rpy(R, *, tol=None):
    """Roll, pitch, yaw of a DCM.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: 34.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    rpy : ndarray, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_rpy, (R,), tol)


def _att_to_dcm_f64(att0, att1, att2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zxy_to_dcm_f64(att2, att0, att1)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


_att_to_dcm_f32 = _att_to_dcm_f64


def _att_to_dcm_py(att0, att1, att2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zxy_to_dcm_py(att2, att0, att1)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


def _att_to_dcm_py32(att0, att1, att2):
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zxy_to_dcm_py32(att2, att0, att1)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8,)


_SPEC_att_to_dcm = _Spec(
    inputs=(('att', (3,)),),
    outputs=(('R', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_att_to_dcm_py, py32=_att_to_dcm_py32, f64=_att_to_dcm_f64, f32=_att_to_dcm_f32)


def att_to_dcm(att):
    """C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.
    Seed equation: 35.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    att : array_like, shape (..., 3)
        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma)

    Returns
    -------
    R : ndarray, shape (..., 3, 3)
        rotation matrix

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_att_to_dcm, (att,))


def _dcm_to_att_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zxy_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c1, c2, c0,)


def _dcm_to_att_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zxy_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c1, c2, c0,)


def _dcm_to_att_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zxy_py(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c1, c2, c0,)


def _dcm_to_att_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    c0, c1, c2 = _dcm_to_euler_zxy_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c1, c2, c0,)


_SPEC_dcm_to_att = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('att', (3,)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_to_att_py, py32=_dcm_to_att_py32, f64=_dcm_to_att_f64, f32=_dcm_to_att_f32)


def dcm_to_att(R, *, tol=None):
    """Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: 35 (inverted).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    att : ndarray, shape (..., 3)
        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_to_att, (R,), tol)


def _quat_derivative_f64(q0, q1, q2, q3, omega0, omega1, omega2):
    hx = 0.5*omega0
    hy = 0.5*omega1
    hz = 0.5*omega2
    return (
        -hx*q1 - hy*q2 - hz*q3,
        hx*q0 - hy*q3 + hz*q2,
        hx*q3 + hy*q0 - hz*q1,
        -hx*q2 + hy*q1 + hz*q0,
    )


_quat_derivative_f32 = _quat_derivative_f64


_quat_derivative_py = _quat_derivative_f64


def _quat_derivative_py32(q0, q1, q2, q3, omega0, omega1, omega2):
    hx = _K_0_5*omega0
    hy = _K_0_5*omega1
    hz = _K_0_5*omega2
    return (
        -hx*q1 - hy*q2 - hz*q3,
        hx*q0 - hy*q3 + hz*q2,
        hx*q3 + hy*q0 - hz*q1,
        -hx*q2 + hy*q1 + hz*q0,
    )


_SPEC_quat_derivative = _Spec(
    inputs=(('q', (4,)), ('omega', (3,))),
    outputs=(('qdot', (4,)),),
    nonzero=(), unit=(), rotation=(),
    py=_quat_derivative_py, py32=_quat_derivative_py32, f64=_quat_derivative_f64, f32=_quat_derivative_f32)


def quat_derivative(q, omega):
    """Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from
    q(t + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q|
    = 1.

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body
    frame) [rad/s].
    Domain: all q, omega.
    Seed equation: - (32 applied).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    qdot : ndarray, shape (..., 4)
        dq/dt [1/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_quat_derivative, (q, omega,))


def _dcm_derivative_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2):
    return (
        R01*omega2 - R02*omega1,
        -R00*omega2 + R02*omega0,
        R00*omega1 - R01*omega0,
        R11*omega2 - R12*omega1,
        -R10*omega2 + R12*omega0,
        R10*omega1 - R11*omega0,
        R21*omega2 - R22*omega1,
        -R20*omega2 + R22*omega0,
        R20*omega1 - R21*omega0,
    )


_dcm_derivative_f32 = _dcm_derivative_f64


_dcm_derivative_py = _dcm_derivative_f64


_dcm_derivative_py32 = _dcm_derivative_f64


_SPEC_dcm_derivative = _Spec(
    inputs=(('R', (3, 3)), ('omega', (3,))),
    outputs=(('Rdot', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_dcm_derivative_py, py32=_dcm_derivative_py32, f64=_dcm_derivative_f64, f32=_dcm_derivative_f32)


def dcm_derivative(R, omega):
    """DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t)
    exp([omega]x h) (an attitude R is a rotation; any R is accepted).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all R, omega.
    Seed equation: - (21 applied).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    Rdot : ndarray, shape (..., 3, 3)
        dR/dt [1/s], row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_dcm_derivative, (R, omega,))


def _quat_integrate_f64(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat_f64(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, d0, d1, d2, d3)
    qn0, qn1, qn2, qn3 = _quat_normalize_f64(r0, r1, r2, r3)
    return (qn0, qn1, qn2, qn3,)


def _quat_integrate_f32(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat_f32(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, d0, d1, d2, d3)
    qn0, qn1, qn2, qn3 = _quat_normalize_f32(r0, r1, r2, r3)
    return (qn0, qn1, qn2, qn3,)


def _quat_integrate_py(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat_py(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, d0, d1, d2, d3)
    qn0, qn1, qn2, qn3 = _quat_normalize_py(r0, r1, r2, r3)
    return (qn0, qn1, qn2, qn3,)


def _quat_integrate_py32(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat_py32(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, d0, d1, d2, d3)
    qn0, qn1, qn2, qn3 = _quat_normalize_py32(r0, r1, r2, r3)
    return (qn0, qn1, qn2, qn3,)


_SPEC_quat_integrate = _Spec(
    inputs=(('q', (4,)), ('omega', (3,)), ('dt', ())),
    outputs=(('q_next', (4,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_quat_integrate_py, py32=_quat_integrate_py32, f64=_quat_integrate_f64, f32=_quat_integrate_f32)


def quat_integrate(q, omega, dt, *, tol=None):
    """Exact attitude update for constant body rate omega over dt: q (x) q(omega dt),
    normalised (so a q that drifted off |q| = 1 is brought back; q(phi) as
    rotvec_to_quat: derived Taylor branch below its switch point, finite for every
    finite omega dt, also |omega dt| near 2 pi).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body
    frame) [rad/s].
    Domain: |q| = 1, all finite omega, dt (||q| - 1| <= tol, then normalised checked).
    Seed equation: 25 (extension: exact, not first order).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame
    dt : array_like, shape (...)
        time step [s]
    tol : float, optional
        largest accepted ||q| - 1|, 0 <= tol < 1 (default 0.001); an accepted q is used
        as q / |q|.

    Returns
    -------
    q_next : ndarray, shape (..., 4)
        unit quaternion q (x) exp(omega dt/2)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q not of unit norm (||q| - 1| >
        tol).
    """
    return _run(_SPEC_quat_integrate, (q, omega, dt,), tol)


def _dcm_integrate_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm_f64(phi0, phi1, phi2)
    return (
        D0*R00 + D3*R01 + D6*R02,
        D1*R00 + D4*R01 + D7*R02,
        D2*R00 + D5*R01 + D8*R02,
        D0*R10 + D3*R11 + D6*R12,
        D1*R10 + D4*R11 + D7*R12,
        D2*R10 + D5*R11 + D8*R12,
        D0*R20 + D3*R21 + D6*R22,
        D1*R20 + D4*R21 + D7*R22,
        D2*R20 + D5*R21 + D8*R22,
    )


def _dcm_integrate_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm_f32(phi0, phi1, phi2)
    return (
        D0*R00 + D3*R01 + D6*R02,
        D1*R00 + D4*R01 + D7*R02,
        D2*R00 + D5*R01 + D8*R02,
        D0*R10 + D3*R11 + D6*R12,
        D1*R10 + D4*R11 + D7*R12,
        D2*R10 + D5*R11 + D8*R12,
        D0*R20 + D3*R21 + D6*R22,
        D1*R20 + D4*R21 + D7*R22,
        D2*R20 + D5*R21 + D8*R22,
    )


def _dcm_integrate_py(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm_py(phi0, phi1, phi2)
    return (
        D0*R00 + D3*R01 + D6*R02,
        D1*R00 + D4*R01 + D7*R02,
        D2*R00 + D5*R01 + D8*R02,
        D0*R10 + D3*R11 + D6*R12,
        D1*R10 + D4*R11 + D7*R12,
        D2*R10 + D5*R11 + D8*R12,
        D0*R20 + D3*R21 + D6*R22,
        D1*R20 + D4*R21 + D7*R22,
        D2*R20 + D5*R21 + D8*R22,
    )


def _dcm_integrate_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm_py32(phi0, phi1, phi2)
    return (
        D0*R00 + D3*R01 + D6*R02,
        D1*R00 + D4*R01 + D7*R02,
        D2*R00 + D5*R01 + D8*R02,
        D0*R10 + D3*R11 + D6*R12,
        D1*R10 + D4*R11 + D7*R12,
        D2*R10 + D5*R11 + D8*R12,
        D0*R20 + D3*R21 + D6*R22,
        D1*R20 + D4*R21 + D7*R22,
        D2*R20 + D5*R21 + D8*R22,
    )


_SPEC_dcm_integrate = _Spec(
    inputs=(('R', (3, 3)), ('omega', (3,)), ('dt', ())),
    outputs=(('R_next', (3, 3)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_integrate_py, py32=_dcm_integrate_py32, f64=_dcm_integrate_f64, f32=_dcm_integrate_f32)


def dcm_integrate(R, omega, dt, *, tol=None):
    """Exact attitude update for constant body rate omega over dt: R exp([omega dt]x)
    (rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so an
    orthogonality error of R is carried, not corrected).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: R orthonormal, det R = 1, all finite omega, dt (R a rotation, to tol
    checked).
    Seed equation: 25 (extension: exact, not first order).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame
    dt : array_like, shape (...)
        time step [s]
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    R_next : ndarray, shape (..., 3, 3)
        R exp([omega dt]x), row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_integrate, (R, omega, dt,), tol)


def _euler_xyz_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*zt0 + rates1_s*s3_s
        w1[_m] = c3_s*rates1_s - s3_s*zt0
        w2[_m] = rates0_s*s2_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xyz_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*zt0 + rates1_s*s3_s
        w1[_m] = c3_s*rates1_s - s3_s*zt0
        w2[_m] = rates0_s*s2_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xyz_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*zt0 + rates1*s3
        w1 = c3*rates1 - s3*zt0
        w2 = rates0*s2 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_xyz_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*zt0 + rates1*s3
        w1 = c3*rates1 - s3*zt0
        w2 = rates0*s2 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_xyz_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyz_rates_to_omega_py, py32=_euler_xyz_rates_to_omega_py32, f64=_euler_xyz_rates_to_omega_f64, f32=_euler_xyz_rates_to_omega_f32)


def euler_xyz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyz_rates_to_omega, (angles, rates,))


def _omega_to_euler_xyz_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega1_s + omega0_s*s3_s
        r3[_m] = omega2_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyz_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega1_s + omega0_s*s3_s
        r3[_m] = omega2_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyz_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega1 + omega0*s3
        r3 = omega2 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyz_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega1 + omega0*s3
        r3 = omega2 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_xyz_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_xyz_rates_py, py32=_omega_to_euler_xyz_rates_py32, f64=_omega_to_euler_xyz_rates_f64, f32=_omega_to_euler_xyz_rates_f32)


def omega_to_euler_xyz_rates(angles, omega):
    """Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic xyz angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_xyz_rates, (angles, omega,))


def _euler_xzy_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*zt0 - rates1_s*s3_s
        w1[_m] = -rates0_s*s2_s + rates2_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xzy_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*zt0 - rates1_s*s3_s
        w1[_m] = -rates0_s*s2_s + rates2_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xzy_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*zt0 - rates1*s3
        w1 = -rates0*s2 + rates2
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_xzy_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*zt0 - rates1*s3
        w1 = -rates0*s2 + rates2
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_xzy_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzy_rates_to_omega_py, py32=_euler_xzy_rates_to_omega_py32, f64=_euler_xzy_rates_to_omega_f64, f32=_euler_xzy_rates_to_omega_f32)


def euler_xzy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzy_rates_to_omega, (angles, rates,))


def _omega_to_euler_xzy_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega2_s - omega0_s*s3_s
        r3[_m] = omega1_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzy_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega2_s - omega0_s*s3_s
        r3[_m] = omega1_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzy_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega2 - omega0*s3
        r3 = omega1 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzy_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega2 - omega0*s3
        r3 = omega1 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_xzy_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_xzy_rates_py, py32=_omega_to_euler_xzy_rates_py32, f64=_omega_to_euler_xzy_rates_f64, f32=_omega_to_euler_xzy_rates_f32)


def omega_to_euler_xzy_rates(angles, omega):
    """Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic xzy angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_xzy_rates, (angles, omega,))


def _euler_yxz_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c3_s*zt0 - rates1_s*s3_s
        w2[_m] = -rates0_s*s2_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yxz_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c3_s*zt0 - rates1_s*s3_s
        w2[_m] = -rates0_s*s2_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yxz_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*rates1 + s3*zt0
        w1 = c3*zt0 - rates1*s3
        w2 = -rates0*s2 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_yxz_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*rates1 + s3*zt0
        w1 = c3*zt0 - rates1*s3
        w2 = -rates0*s2 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_yxz_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxz_rates_to_omega_py, py32=_euler_yxz_rates_to_omega_py32, f64=_euler_yxz_rates_to_omega_f64, f32=_euler_yxz_rates_to_omega_f32)


def euler_yxz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxz_rates_to_omega, (angles, rates,))


def _omega_to_euler_yxz_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega0_s - omega1_s*s3_s
        r3[_m] = omega2_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxz_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega0_s - omega1_s*s3_s
        r3[_m] = omega2_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxz_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega0 - omega1*s3
        r3 = omega2 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxz_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega0 - omega1*s3
        r3 = omega2 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_yxz_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_yxz_rates_py, py32=_omega_to_euler_yxz_rates_py32, f64=_omega_to_euler_yxz_rates_f64, f32=_omega_to_euler_yxz_rates_f32)


def omega_to_euler_yxz_rates(angles, omega):
    """Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic yxz angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_yxz_rates, (angles, omega,))


def _euler_yzx_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = rates0_s*s2_s + rates2_s
        w1[_m] = c3_s*zt0 + rates1_s*s3_s
        w2[_m] = c3_s*rates1_s - s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yzx_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = rates0_s*s2_s + rates2_s
        w1[_m] = c3_s*zt0 + rates1_s*s3_s
        w2[_m] = c3_s*rates1_s - s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yzx_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = rates0*s2 + rates2
        w1 = c3*zt0 + rates1*s3
        w2 = c3*rates1 - s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_yzx_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = rates0*s2 + rates2
        w1 = c3*zt0 + rates1*s3
        w2 = c3*rates1 - s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_yzx_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzx_rates_to_omega_py, py32=_euler_yzx_rates_to_omega_py32, f64=_euler_yzx_rates_to_omega_f64, f32=_euler_yzx_rates_to_omega_f32)


def euler_yzx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzx_rates_to_omega, (angles, rates,))


def _omega_to_euler_yzx_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega2_s + omega1_s*s3_s
        r3[_m] = omega0_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzx_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega2_s + omega1_s*s3_s
        r3[_m] = omega0_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzx_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega2 + omega1*s3
        r3 = omega0 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzx_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega2 + omega1*s3
        r3 = omega0 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_yzx_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_yzx_rates_py, py32=_omega_to_euler_yzx_rates_py32, f64=_omega_to_euler_yzx_rates_f64, f32=_omega_to_euler_yzx_rates_f32)


def omega_to_euler_yzx_rates(angles, omega):
    """Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic yzx angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_yzx_rates, (angles, omega,))


def _euler_zxy_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*rates1_s - s3_s*zt0
        w1[_m] = rates0_s*s2_s + rates2_s
        w2[_m] = c3_s*zt0 + rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zxy_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = c3_s*rates1_s - s3_s*zt0
        w1[_m] = rates0_s*s2_s + rates2_s
        w2[_m] = c3_s*zt0 + rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zxy_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*rates1 - s3*zt0
        w1 = rates0*s2 + rates2
        w2 = c3*zt0 + rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_zxy_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = c3*rates1 - s3*zt0
        w1 = rates0*s2 + rates2
        w2 = c3*zt0 + rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_zxy_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxy_rates_to_omega_py, py32=_euler_zxy_rates_to_omega_py32, f64=_euler_zxy_rates_to_omega_f64, f32=_euler_zxy_rates_to_omega_f32)


def euler_zxy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: 35 (extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxy_rates_to_omega, (angles, rates,))


def _omega_to_euler_zxy_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega0_s + omega2_s*s3_s
        r3[_m] = omega1_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxy_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 - zt2
        r2[_m] = c3_s*omega0_s + omega2_s*s3_s
        r3[_m] = omega1_s - s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxy_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega0 + omega2*s3
        r3 = omega1 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxy_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 - zt2
        r2 = c3*omega0 + omega2*s3
        r3 = omega1 - s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_zxy_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_zxy_rates_py, py32=_omega_to_euler_zxy_rates_py32, f64=_omega_to_euler_zxy_rates_f64, f32=_omega_to_euler_zxy_rates_f32)


def omega_to_euler_zxy_rates(angles, omega):
    """Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: 35 (extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic zxy angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_zxy_rates, (angles, omega,))


def _euler_zyx_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = -rates0_s*s2_s + rates2_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c3_s*zt0 - rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zyx_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = c2_s*rates0_s
        w0[_m] = -rates0_s*s2_s + rates2_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c3_s*zt0 - rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zyx_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = c2*rates0
        w0 = -rates0*s2 + rates2
        w1 = c3*rates1 + s3*zt0
        w2 = c3*zt0 - rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_zyx_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = c2*rates0
        w0 = -rates0*s2 + rates2
        w1 = c3*rates1 + s3*zt0
        w2 = c3*zt0 - rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_zyx_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyx_rates_to_omega_py, py32=_euler_zyx_rates_to_omega_py32, f64=_euler_zyx_rates_to_omega_f64, f32=_euler_zyx_rates_to_omega_f32)


def euler_zyx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyx_rates_to_omega, (angles, rates,))


def _omega_to_euler_zyx_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega1_s - omega2_s*s3_s
        r3[_m] = omega0_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyx_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = c2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega1_s - omega2_s*s3_s
        r3[_m] = omega0_s + s2_s*zt1 + s2_s*zt2
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyx_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = c2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega1 - omega2*s3
        r3 = omega0 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyx_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = c2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega1 - omega2*s3
        r3 = omega0 + s2*zt1 + s2*zt2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_zyx_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_zyx_rates_py, py32=_omega_to_euler_zyx_rates_py32, f64=_omega_to_euler_zyx_rates_f64, f32=_omega_to_euler_zyx_rates_f32)


def omega_to_euler_zyx_rates(angles, omega):
    """Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)):
    NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose
    if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic zyx angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_zyx_rates, (angles, omega,))


def _euler_xyx_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c2_s*rates0_s + rates2_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c3_s*zt0 - rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xyx_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c2_s*rates0_s + rates2_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c3_s*zt0 - rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xyx_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = c2*rates0 + rates2
        w1 = c3*rates1 + s3*zt0
        w2 = c3*zt0 - rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_xyx_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = c2*rates0 + rates2
        w1 = c3*rates1 + s3*zt0
        w2 = c3*zt0 - rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_xyx_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xyx_rates_to_omega_py, py32=_euler_xyx_rates_to_omega_py32, f64=_euler_xyx_rates_to_omega_f64, f32=_euler_xyx_rates_to_omega_f32)


def euler_xyx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xyx_rates_to_omega, (angles, rates,))


def _omega_to_euler_xyx_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega1_s - omega2_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega0_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyx_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega2_s*zt0
        zt2 = omega1_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega1_s - omega2_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega0_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyx_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega1 - omega2*s3
        r3 = -c2*zt1 - c2*zt2 + omega0
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_xyx_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega2*zt0
        zt2 = omega1*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega1 - omega2*s3
        r3 = -c2*zt1 - c2*zt2 + omega0
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_xyx_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_xyx_rates_py, py32=_omega_to_euler_xyx_rates_py32, f64=_omega_to_euler_xyx_rates_f64, f32=_omega_to_euler_xyx_rates_f32)


def omega_to_euler_xyx_rates(angles, omega):
    """Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic xyx angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_xyx_rates, (angles, omega,))


def _euler_xzx_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c2_s*rates0_s + rates2_s
        w1[_m] = -c3_s*zt0 + rates1_s*s3_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xzx_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c2_s*rates0_s + rates2_s
        w1[_m] = -c3_s*zt0 + rates1_s*s3_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_xzx_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = c2*rates0 + rates2
        w1 = -c3*zt0 + rates1*s3
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_xzx_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = c2*rates0 + rates2
        w1 = -c3*zt0 + rates1*s3
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_xzx_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_xzx_rates_to_omega_py, py32=_euler_xzx_rates_to_omega_py32, f64=_euler_xzx_rates_to_omega_f64, f32=_euler_xzx_rates_to_omega_f32)


def euler_xzx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_xzx_rates_to_omega, (angles, rates,))


def _omega_to_euler_xzx_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega2_s*s3_s*zt0
        zt1 = c3_s*omega1_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega2_s + omega1_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega0_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzx_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega2_s*s3_s*zt0
        zt1 = c3_s*omega1_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega2_s + omega1_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega0_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzx_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt2 = omega2*s3*zt0
        zt1 = c3*omega1*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega2 + omega1*s3
        r3 = c2*zt1 - c2*zt2 + omega0
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_xzx_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt2 = omega2*s3*zt0
        zt1 = c3*omega1*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega2 + omega1*s3
        r3 = c2*zt1 - c2*zt2 + omega0
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_xzx_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_xzx_rates_py, py32=_omega_to_euler_xzx_rates_py32, f64=_omega_to_euler_xzx_rates_f64, f32=_omega_to_euler_xzx_rates_f32)


def omega_to_euler_xzx_rates(angles, omega):
    """Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic xzx angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_xzx_rates, (angles, omega,))


def _euler_yxy_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c2_s*rates0_s + rates2_s
        w2[_m] = -c3_s*zt0 + rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yxy_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c2_s*rates0_s + rates2_s
        w2[_m] = -c3_s*zt0 + rates1_s*s3_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yxy_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*rates1 + s3*zt0
        w1 = c2*rates0 + rates2
        w2 = -c3*zt0 + rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_yxy_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*rates1 + s3*zt0
        w1 = c2*rates0 + rates2
        w2 = -c3*zt0 + rates1*s3
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_yxy_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yxy_rates_to_omega_py, py32=_euler_yxy_rates_to_omega_py32, f64=_euler_yxy_rates_to_omega_f64, f32=_euler_yxy_rates_to_omega_f32)


def euler_yxy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yxy_rates_to_omega, (angles, rates,))


def _omega_to_euler_yxy_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega0_s*s3_s*zt0
        zt1 = c3_s*omega2_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega0_s + omega2_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega1_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxy_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega0_s*s3_s*zt0
        zt1 = c3_s*omega2_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega0_s + omega2_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega1_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxy_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt2 = omega0*s3*zt0
        zt1 = c3*omega2*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega0 + omega2*s3
        r3 = c2*zt1 - c2*zt2 + omega1
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_yxy_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt2 = omega0*s3*zt0
        zt1 = c3*omega2*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega0 + omega2*s3
        r3 = c2*zt1 - c2*zt2 + omega1
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_yxy_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_yxy_rates_py, py32=_omega_to_euler_yxy_rates_py32, f64=_omega_to_euler_yxy_rates_f64, f32=_omega_to_euler_yxy_rates_f32)


def omega_to_euler_yxy_rates(angles, omega):
    """Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic yxy angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_yxy_rates, (angles, omega,))


def _euler_yzy_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*zt0 - rates1_s*s3_s
        w1[_m] = c2_s*rates0_s + rates2_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yzy_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*zt0 - rates1_s*s3_s
        w1[_m] = c2_s*rates0_s + rates2_s
        w2[_m] = c3_s*rates1_s + s3_s*zt0
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_yzy_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*zt0 - rates1*s3
        w1 = c2*rates0 + rates2
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_yzy_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*zt0 - rates1*s3
        w1 = c2*rates0 + rates2
        w2 = c3*rates1 + s3*zt0
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_yzy_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_yzy_rates_to_omega_py, py32=_euler_yzy_rates_to_omega_py32, f64=_euler_yzy_rates_to_omega_f64, f32=_euler_yzy_rates_to_omega_f32)


def euler_yzy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_yzy_rates_to_omega, (angles, rates,))


def _omega_to_euler_yzy_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega2_s - omega0_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega1_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzy_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega0_s*zt0
        zt2 = omega2_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega2_s - omega0_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega1_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzy_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega2 - omega0*s3
        r3 = -c2*zt1 - c2*zt2 + omega1
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_yzy_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega0*zt0
        zt2 = omega2*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega2 - omega0*s3
        r3 = -c2*zt1 - c2*zt2 + omega1
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_yzy_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_yzy_rates_py, py32=_omega_to_euler_yzy_rates_py32, f64=_omega_to_euler_yzy_rates_f64, f32=_omega_to_euler_yzy_rates_f32)


def omega_to_euler_yzy_rates(angles, omega):
    """Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic yzy angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_yzy_rates, (angles, omega,))


def _euler_zxz_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c3_s*zt0 - rates1_s*s3_s
        w2[_m] = c2_s*rates0_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zxz_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = c3_s*rates1_s + s3_s*zt0
        w1[_m] = c3_s*zt0 - rates1_s*s3_s
        w2[_m] = c2_s*rates0_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zxz_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*rates1 + s3*zt0
        w1 = c3*zt0 - rates1*s3
        w2 = c2*rates0 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_zxz_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = c3*rates1 + s3*zt0
        w1 = c3*zt0 - rates1*s3
        w2 = c2*rates0 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_zxz_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zxz_rates_to_omega_py, py32=_euler_zxz_rates_to_omega_py32, f64=_euler_zxz_rates_to_omega_f64, f32=_euler_zxz_rates_to_omega_f32)


def euler_zxz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zxz_rates_to_omega, (angles, rates,))


def _omega_to_euler_zxz_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega0_s - omega1_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega2_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxz_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt1 = c3_s*omega1_s*zt0
        zt2 = omega0_s*s3_s*zt0
        r1[_m] = zt1 + zt2
        r2[_m] = c3_s*omega0_s - omega1_s*s3_s
        r3[_m] = -c2_s*zt1 - c2_s*zt2 + omega2_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxz_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega0 - omega1*s3
        r3 = -c2*zt1 - c2*zt2 + omega2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_zxz_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt1 = c3*omega1*zt0
        zt2 = omega0*s3*zt0
        r1 = zt1 + zt2
        r2 = c3*omega0 - omega1*s3
        r3 = -c2*zt1 - c2*zt2 + omega2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_zxz_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_zxz_rates_py, py32=_omega_to_euler_zxz_rates_py32, f64=_omega_to_euler_zxz_rates_f64, f32=_omega_to_euler_zxz_rates_f32)


def omega_to_euler_zxz_rates(angles, omega):
    """Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic zxz angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_zxz_rates, (angles, omega,))


def _euler_zyz_rates_to_omega_f64(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = -c3_s*zt0 + rates1_s*s3_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c2_s*rates0_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zyz_rates_to_omega_f32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    # w0, w1, w2: first angle finite | non-finite first angle: NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32),)
    w0 = np.empty_like(angles0)
    w1 = np.empty_like(angles0)
    w2 = np.empty_like(angles0)
    _m = _arm[0]  # first angle finite
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        rates0_s = rates0[_m]
        rates1_s = rates1[_m]
        rates2_s = rates2[_m]
        s2_s = s2[_m]
        s3_s = s3[_m]
        zt0 = rates0_s*s2_s
        w0[_m] = -c3_s*zt0 + rates1_s*s3_s
        w1[_m] = c3_s*rates1_s + s3_s*zt0
        w2[_m] = c2_s*rates0_s + rates2_s
    _m = _arm[1]  # non-finite first angle: NaN
    if _m is not None:
        w0[_m] = np.nan
        w1[_m] = np.nan
        w2[_m] = np.nan
    return (w0, w1, w2,)


def _euler_zyz_rates_to_omega_py(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    if (abs(angles0) <= _FINITE_F64):  # first angle finite
        zt0 = rates0*s2
        w0 = -c3*zt0 + rates1*s3
        w1 = c3*rates1 + s3*zt0
        w2 = c2*rates0 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


def _euler_zyz_rates_to_omega_py32(angles0, angles1, angles2, rates0, rates1, rates2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    if (_f32(abs(angles0)) <= _FINITE_F32):  # first angle finite
        zt0 = rates0*s2
        w0 = -c3*zt0 + rates1*s3
        w1 = c3*rates1 + s3*zt0
        w2 = c2*rates0 + rates2
    else:  # non-finite first angle: NaN
        w0 = math.nan
        w1 = math.nan
        w2 = math.nan
    return (w0, w1, w2,)


_SPEC_euler_zyz_rates_to_omega = _Spec(
    inputs=(('angles', (3,)), ('rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_euler_zyz_rates_to_omega_py, py32=_euler_zyz_rates_to_omega_py32, f64=_euler_zyz_rates_to_omega_f64, f32=_euler_zyz_rates_to_omega_f32)


def euler_zyz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2,
    alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rates.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    rates : array_like, shape (..., 3)
        Euler angle rates in sequence order [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_euler_zyz_rates_to_omega, (angles, rates,))


def _omega_to_euler_zyz_rates_f64(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F64) & (np.abs(dj) > _RATE_LOCK_F64),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega1_s*s3_s*zt0
        zt1 = c3_s*omega0_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega1_s + omega0_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega2_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyz_rates_f32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = np.cos(angles1)
    s2 = np.sin(angles1)
    c3 = np.cos(angles2)
    s3 = np.sin(angles2)
    dj = s2
    # r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    _arm = _arms((np.abs(angles0) <= _FINITE_F32) & (np.abs(dj) > _RATE_LOCK_F32),)
    r1 = np.empty_like(angles0)
    r2 = np.empty_like(angles0)
    r3 = np.empty_like(angles0)
    _m = _arm[0]  # regular
    if _m is not None:
        c2_s = c2[_m]
        c3_s = c3[_m]
        dj_s = dj[_m]
        omega0_s = omega0[_m]
        omega1_s = omega1[_m]
        omega2_s = omega2[_m]
        s3_s = s3[_m]
        zt0 = (1/(dj_s))
        zt2 = omega1_s*s3_s*zt0
        zt1 = c3_s*omega0_s*zt0
        r1[_m] = -zt1 + zt2
        r2[_m] = c3_s*omega1_s + omega0_s*s3_s
        r3[_m] = c2_s*zt1 - c2_s*zt2 + omega2_s
    _m = _arm[1]  # gimbal lock (or non-finite input): NaN
    if _m is not None:
        r1[_m] = np.nan
        r2[_m] = np.nan
        r3[_m] = np.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyz_rates_py(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = math.cos(angles1)
    s2 = math.sin(angles1)
    c3 = math.cos(angles2)
    s3 = math.sin(angles2)
    dj = s2
    if (abs(angles0) <= _FINITE_F64) and (abs(dj) > _RATE_LOCK_F64):  # regular
        zt0 = (1/(dj))
        zt2 = omega1*s3*zt0
        zt1 = c3*omega0*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega1 + omega0*s3
        r3 = c2*zt1 - c2*zt2 + omega2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


def _omega_to_euler_zyz_rates_py32(angles0, angles1, angles2, omega0, omega1, omega2):
    c2 = _f32(math.cos(angles1))
    s2 = _f32(math.sin(angles1))
    c3 = _f32(math.cos(angles2))
    s3 = _f32(math.sin(angles2))
    dj = s2
    if (_f32(abs(angles0)) <= _FINITE_F32) and (_f32(abs(dj)) > _RATE_LOCK_F32):  # regular
        zt0 = (_K_1_0/(dj))
        zt2 = omega1*s3*zt0
        zt1 = c3*omega0*zt0
        r1 = -zt1 + zt2
        r2 = c3*omega1 + omega0*s3
        r3 = c2*zt1 - c2*zt2 + omega2
    else:  # gimbal lock (or non-finite input): NaN
        r1 = math.nan
        r2 = math.nan
        r3 = math.nan
    return (r1, r2, r3,)


_SPEC_omega_to_euler_zyz_rates = _Spec(
    inputs=(('angles', (3,)), ('omega', (3,))),
    outputs=(('rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_euler_zyz_rates_py, py32=_omega_to_euler_zyz_rates_py32, f64=_omega_to_euler_zyz_rates_f64, f32=_omega_to_euler_zyz_rates_f32)


def omega_to_euler_zyz_rates(angles, omega):
    """Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det
    J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 =
    0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi,
    whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite
    elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: - (IV extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    angles : array_like, shape (..., 3)
        Euler angles in sequence order [rad]
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rates : ndarray, shape (..., 3)
        intrinsic zyz angle rates [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_euler_zyz_rates, (angles, omega,))


def _rpy_rates_to_omega_f64(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    c0, c1, c2 = _euler_zyx_rates_to_omega_f64(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (c0, c1, c2,)


def _rpy_rates_to_omega_f32(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    c0, c1, c2 = _euler_zyx_rates_to_omega_f32(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (c0, c1, c2,)


def _rpy_rates_to_omega_py(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    c0, c1, c2 = _euler_zyx_rates_to_omega_py(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (c0, c1, c2,)


def _rpy_rates_to_omega_py32(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    c0, c1, c2 = _euler_zyx_rates_to_omega_py32(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (c0, c1, c2,)


_SPEC_rpy_rates_to_omega = _Spec(
    inputs=(('rpy', (3,)), ('rpy_rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_rpy_rates_to_omega_py, py32=_rpy_rates_to_omega_py32, f64=_rpy_rates_to_omega_f64, f32=_rpy_rates_to_omega_f32)


def rpy_rates_to_omega(rpy, rpy_rates):
    """Body rate of roll, pitch, yaw changing at rpy_rates.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all rpy_rates.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    rpy : array_like, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)
    rpy_rates : array_like, shape (..., 3)
        [roll rate, pitch rate, yaw rate] [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rpy_rates_to_omega, (rpy, rpy_rates,))


def _omega_to_rpy_rates_f64(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zyx_rates_f64(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (c2, c1, c0,)


def _omega_to_rpy_rates_f32(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zyx_rates_f32(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (c2, c1, c0,)


def _omega_to_rpy_rates_py(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zyx_rates_py(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (c2, c1, c0,)


def _omega_to_rpy_rates_py32(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zyx_rates_py32(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (c2, c1, c0,)


_SPEC_omega_to_rpy_rates = _Spec(
    inputs=(('rpy', (3,)), ('omega', (3,))),
    outputs=(('rpy_rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_rpy_rates_py, py32=_omega_to_rpy_rates_py32, f64=_omega_to_rpy_rates_f64, f32=_omega_to_rpy_rates_f32)


def omega_to_rpy_rates(rpy, omega):
    """Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    rpy : array_like, shape (..., 3)
        [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll)
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    rpy_rates : ndarray, shape (..., 3)
        [roll rate, pitch rate, yaw rate] [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_rpy_rates, (rpy, omega,))


def _att_rates_to_omega_f64(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    c0, c1, c2 = _euler_zxy_rates_to_omega_f64(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (c0, c1, c2,)


def _att_rates_to_omega_f32(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    c0, c1, c2 = _euler_zxy_rates_to_omega_f32(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (c0, c1, c2,)


def _att_rates_to_omega_py(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    c0, c1, c2 = _euler_zxy_rates_to_omega_py(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (c0, c1, c2,)


def _att_rates_to_omega_py32(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    c0, c1, c2 = _euler_zxy_rates_to_omega_py32(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (c0, c1, c2,)


_SPEC_att_rates_to_omega = _Spec(
    inputs=(('att', (3,)), ('att_rates', (3,))),
    outputs=(('omega', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_att_rates_to_omega_py, py32=_att_rates_to_omega_py32, f64=_att_rates_to_omega_f64, f32=_att_rates_to_omega_f32)


def att_rates_to_omega(att, att_rates):
    """Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at
    att_rates.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all att_rates.
    Seed equation: 35 (extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    att : array_like, shape (..., 3)
        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma)
    att_rates : array_like, shape (..., 3)
        [pitch rate, roll rate, yaw rate] [rad/s]

    Returns
    -------
    omega : ndarray, shape (..., 3)
        body angular velocity [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_att_rates_to_omega, (att, att_rates,))


def _omega_to_att_rates_f64(att0, att1, att2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zxy_rates_f64(att2, att0, att1, omega0, omega1, omega2)
    return (c1, c2, c0,)


def _omega_to_att_rates_f32(att0, att1, att2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zxy_rates_f32(att2, att0, att1, omega0, omega1, omega2)
    return (c1, c2, c0,)


def _omega_to_att_rates_py(att0, att1, att2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zxy_rates_py(att2, att0, att1, omega0, omega1, omega2)
    return (c1, c2, c0,)


def _omega_to_att_rates_py32(att0, att1, att2, omega0, omega1, omega2):
    c0, c1, c2 = _omega_to_euler_zxy_rates_py32(att2, att0, att1, omega0, omega1, omega2)
    return (c1, c2, c0,)


_SPEC_omega_to_att_rates = _Spec(
    inputs=(('att', (3,)), ('omega', (3,))),
    outputs=(('att_rates', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_omega_to_att_rates_py, py32=_omega_to_att_rates_py32, f64=_omega_to_att_rates_f64, f32=_omega_to_att_rates_f32)


def omega_to_att_rates(att, omega):
    """Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at
    pitch = +-pi/2.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular
    velocity (body frame) [rad/s].
    Domain: all angles, all omega.
    Seed equation: 35 (extension).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    att : array_like, shape (..., 3)
        [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma)
    omega : array_like, shape (..., 3)
        body angular velocity [rad/s], body frame

    Returns
    -------
    att_rates : ndarray, shape (..., 3)
        [pitch rate, roll rate, yaw rate] [rad/s]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_omega_to_att_rates, (att, omega,))


def _rotvec_derivative_f64(phi0, phi1, phi2, omega0, omega1, omega2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    # dc: Taylor | closed form
    _arm = _arms((t2 < _BORTZ_SMALL_F64),)
    dc = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        dc[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.953517427037546e-23*t2_s + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[1]  # closed form
    if _m is not None:
        t2_s = t2[_m]
        zt0 = 0.5*np.sqrt(t2_s)
        dc[_m] = (-zt0/np.tan(zt0) + 1)/t2_s
    return (
        0.5*cx + dc*(-cy*phi2 + cz*phi1) + omega0,
        0.5*cy + dc*(cx*phi2 - cz*phi0) + omega1,
        0.5*cz + dc*(-cx*phi1 + cy*phi0) + omega2,
    )


def _rotvec_derivative_f32(phi0, phi1, phi2, omega0, omega1, omega2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    # dc: Taylor | closed form
    _arm = _arms((t2 < _BORTZ_SMALL_F32),)
    dc = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        dc[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.953517427037546e-23*t2_s + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[1]  # closed form
    if _m is not None:
        t2_s = t2[_m]
        zt0 = 0.5*np.sqrt(t2_s)
        dc[_m] = (-zt0/np.tan(zt0) + 1)/t2_s
    return (
        0.5*cx + dc*(-cy*phi2 + cz*phi1) + omega0,
        0.5*cy + dc*(cx*phi2 - cz*phi0) + omega1,
        0.5*cz + dc*(-cx*phi1 + cy*phi0) + omega2,
    )


def _rotvec_derivative_py(phi0, phi1, phi2, omega0, omega1, omega2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    if (t2 < _BORTZ_SMALL_F64):  # Taylor
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.953517427037546e-23*t2 + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    else:  # closed form
        zt0 = 0.5*math.sqrt(t2)
        dc = (-zt0/math.tan(zt0) + 1)/t2
    return (
        0.5*cx + dc*(-cy*phi2 + cz*phi1) + omega0,
        0.5*cy + dc*(cx*phi2 - cz*phi0) + omega1,
        0.5*cz + dc*(-cx*phi1 + cy*phi0) + omega2,
    )


def _rotvec_derivative_py32(phi0, phi1, phi2, omega0, omega1, omega2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    if (t2 < _BORTZ_SMALL_F32):  # Taylor
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(_K_8_953517427037546em23*t2 + _K_3_534707039629467em21) + _K_1_3954464685812522em19) + _K_5_5090028283602295em18) + _K_2_174868698558062em16) + _K_8_586062056277845em15) + _K_3_3896802963225827em13) + _K_1_3382536530684679em11) + _K_5_284190138687493em10) + _K_2_08767569878681em08) + _K_8_267195767195768em07) + _K_3_306878306878307em05) + _K_0_001388888888888889) + _K_0_08333333333333333
    else:  # closed form
        zt0 = _K_0_5*_f32(math.sqrt(t2))
        dc = (-zt0/_f32(math.tan(zt0)) + _K_1_0)/t2
    return (
        _K_0_5*cx + dc*(-cy*phi2 + cz*phi1) + omega0,
        _K_0_5*cy + dc*(cx*phi2 - cz*phi0) + omega1,
        _K_0_5*cz + dc*(-cx*phi1 + cy*phi0) + omega2,
    )


_SPEC_rotvec_derivative = _Spec(
    inputs=(('phi', (3,)), ('omega', (3,))),
    outputs=(('phi_dot', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_rotvec_derivative_py, py32=_rotvec_derivative_py32, f64=_rotvec_derivative_f64, f32=_rotvec_derivative_f32)


def rotvec_derivative(phi, omega):
    """Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2)
    cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian
    of SO(3) applied to the body rate (derived); Taylor form of the coefficient below
    the derived switch point. Singular at |phi| = 2 pi (the coefficient has a pole:
    about 1/(theta (2 pi - theta)) there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi with |phi| < 2 pi, all omega.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis, |phi| < 2 pi
    omega : array_like, shape (..., 3)
        body angular rate [rad/s] (R^T dR/dt = [omega]x)

    Returns
    -------
    phi_dot : ndarray, shape (..., 3)
        d phi / dt

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_rotvec_derivative, (phi, omega,))


def _coning_rotvec_n1_f64(dtheta00, dtheta01, dtheta02):
    return (dtheta00, dtheta01, dtheta02,)


_coning_rotvec_n1_f32 = _coning_rotvec_n1_f64


_coning_rotvec_n1_py = _coning_rotvec_n1_f64


_coning_rotvec_n1_py32 = _coning_rotvec_n1_f64


_SPEC_coning_rotvec_n1 = _Spec(
    inputs=(('dtheta', (1, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n1_py, py32=_coning_rotvec_n1_py32, f64=_coning_rotvec_n1_f64, f32=_coning_rotvec_n1_f32)


def coning_rotvec_n1(dtheta):
    """Coning-compensated rotation vector from N = 1 gyro angle increments over equal
    subintervals: the plain sum (no coning correction); coning drift per update a^2
    (Omega T/1)^3 1/12 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 1, 3)
        1 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n1, (dtheta,))


def _coning_rotvec_n2_f64(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12):
    cx = 0.6666666666666666*dtheta00
    cy = 0.6666666666666666*dtheta01
    cz = 0.6666666666666666*dtheta02
    return (
        cy*dtheta12 - cz*dtheta11 + dtheta00 + dtheta10,
        -cx*dtheta12 + cz*dtheta10 + dtheta01 + dtheta11,
        cx*dtheta11 - cy*dtheta10 + dtheta02 + dtheta12,
    )


_coning_rotvec_n2_f32 = _coning_rotvec_n2_f64


_coning_rotvec_n2_py = _coning_rotvec_n2_f64


def _coning_rotvec_n2_py32(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12):
    cx = _K_0_6666666666666666*dtheta00
    cy = _K_0_6666666666666666*dtheta01
    cz = _K_0_6666666666666666*dtheta02
    return (
        cy*dtheta12 - cz*dtheta11 + dtheta00 + dtheta10,
        -cx*dtheta12 + cz*dtheta10 + dtheta01 + dtheta11,
        cx*dtheta11 - cy*dtheta10 + dtheta02 + dtheta12,
    )


_SPEC_coning_rotvec_n2 = _Spec(
    inputs=(('dtheta', (2, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n2_py, py32=_coning_rotvec_n2_py32, f64=_coning_rotvec_n2_f64, f32=_coning_rotvec_n2_f32)


def coning_rotvec_n2(dtheta):
    """Coning-compensated rotation vector from N = 2 gyro angle increments over equal
    subintervals: sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived
    for classical coning; coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex
    angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 2, 3)
        2 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n2, (dtheta,))


def _coning_rotvec_n3_f64(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22):
    cx = 0.45*dtheta00 + 1.35*dtheta10
    cy = 0.45*dtheta01 + 1.35*dtheta11
    cz = 0.45*dtheta02 + 1.35*dtheta12
    return (
        cy*dtheta22 - cz*dtheta21 + dtheta00 + dtheta10 + dtheta20,
        -cx*dtheta22 + cz*dtheta20 + dtheta01 + dtheta11 + dtheta21,
        cx*dtheta21 - cy*dtheta20 + dtheta02 + dtheta12 + dtheta22,
    )


_coning_rotvec_n3_f32 = _coning_rotvec_n3_f64


_coning_rotvec_n3_py = _coning_rotvec_n3_f64


def _coning_rotvec_n3_py32(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22):
    cx = _K_0_45*dtheta00 + _K_1_35*dtheta10
    cy = _K_0_45*dtheta01 + _K_1_35*dtheta11
    cz = _K_0_45*dtheta02 + _K_1_35*dtheta12
    return (
        cy*dtheta22 - cz*dtheta21 + dtheta00 + dtheta10 + dtheta20,
        -cx*dtheta22 + cz*dtheta20 + dtheta01 + dtheta11 + dtheta21,
        cx*dtheta21 - cy*dtheta20 + dtheta02 + dtheta12 + dtheta22,
    )


_SPEC_coning_rotvec_n3 = _Spec(
    inputs=(('dtheta', (3, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n3_py, py32=_coning_rotvec_n3_py32, f64=_coning_rotvec_n3_f64, f32=_coning_rotvec_n3_f32)


def coning_rotvec_n3(dtheta):
    """Coning-compensated rotation vector from N = 3 gyro angle increments over equal
    subintervals: sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20)
    derived for classical coning; coning drift per update a^2 (Omega T/3)^7 3/280
    (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 3, 3)
        3 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n3, (dtheta,))


def _coning_rotvec_n4_f64(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32):
    cx = 0.5142857142857142*dtheta00 + 0.8761904761904762*dtheta10 + 2.038095238095238*dtheta20
    cy = 0.5142857142857142*dtheta01 + 0.8761904761904762*dtheta11 + 2.038095238095238*dtheta21
    cz = 0.5142857142857142*dtheta02 + 0.8761904761904762*dtheta12 + 2.038095238095238*dtheta22
    return (
        cy*dtheta32 - cz*dtheta31 + dtheta00 + dtheta10 + dtheta20 + dtheta30,
        -cx*dtheta32 + cz*dtheta30 + dtheta01 + dtheta11 + dtheta21 + dtheta31,
        cx*dtheta31 - cy*dtheta30 + dtheta02 + dtheta12 + dtheta22 + dtheta32,
    )


_coning_rotvec_n4_f32 = _coning_rotvec_n4_f64


_coning_rotvec_n4_py = _coning_rotvec_n4_f64


def _coning_rotvec_n4_py32(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32):
    cx = _K_0_5142857142857142*dtheta00 + _K_0_8761904761904762*dtheta10 + _K_2_038095238095238*dtheta20
    cy = _K_0_5142857142857142*dtheta01 + _K_0_8761904761904762*dtheta11 + _K_2_038095238095238*dtheta21
    cz = _K_0_5142857142857142*dtheta02 + _K_0_8761904761904762*dtheta12 + _K_2_038095238095238*dtheta22
    return (
        cy*dtheta32 - cz*dtheta31 + dtheta00 + dtheta10 + dtheta20 + dtheta30,
        -cx*dtheta32 + cz*dtheta30 + dtheta01 + dtheta11 + dtheta21 + dtheta31,
        cx*dtheta31 - cy*dtheta30 + dtheta02 + dtheta12 + dtheta22 + dtheta32,
    )


_SPEC_coning_rotvec_n4 = _Spec(
    inputs=(('dtheta', (4, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n4_py, py32=_coning_rotvec_n4_py32, f64=_coning_rotvec_n4_f64, f32=_coning_rotvec_n4_f32)


def coning_rotvec_n4(dtheta):
    """Coning-compensated rotation vector from N = 4 gyro angle increments over equal
    subintervals: sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35,
    92/105, 214/105) derived for classical coning; coning drift per update a^2 (Omega
    T/4)^9 1/315 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 4, 3)
        4 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n4, (dtheta,))


def _coning_rotvec_n5_f64(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42):
    cx = 0.49603174603174605*dtheta00 + 1.0416666666666667*dtheta10 + 1.2896825396825398*dtheta20 + 2.7281746031746033*dtheta30
    cy = 0.49603174603174605*dtheta01 + 1.0416666666666667*dtheta11 + 1.2896825396825398*dtheta21 + 2.7281746031746033*dtheta31
    cz = 0.49603174603174605*dtheta02 + 1.0416666666666667*dtheta12 + 1.2896825396825398*dtheta22 + 2.7281746031746033*dtheta32
    return (
        cy*dtheta42 - cz*dtheta41 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40,
        -cx*dtheta42 + cz*dtheta40 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41,
        cx*dtheta41 - cy*dtheta40 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42,
    )


_coning_rotvec_n5_f32 = _coning_rotvec_n5_f64


_coning_rotvec_n5_py = _coning_rotvec_n5_f64


def _coning_rotvec_n5_py32(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42):
    cx = _K_0_49603174603174605*dtheta00 + _K_1_0416666666666667*dtheta10 + _K_1_2896825396825398*dtheta20 + _K_2_7281746031746033*dtheta30
    cy = _K_0_49603174603174605*dtheta01 + _K_1_0416666666666667*dtheta11 + _K_1_2896825396825398*dtheta21 + _K_2_7281746031746033*dtheta31
    cz = _K_0_49603174603174605*dtheta02 + _K_1_0416666666666667*dtheta12 + _K_1_2896825396825398*dtheta22 + _K_2_7281746031746033*dtheta32
    return (
        cy*dtheta42 - cz*dtheta41 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40,
        -cx*dtheta42 + cz*dtheta40 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41,
        cx*dtheta41 - cy*dtheta40 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42,
    )


_SPEC_coning_rotvec_n5 = _Spec(
    inputs=(('dtheta', (5, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n5_py, py32=_coning_rotvec_n5_py32, f64=_coning_rotvec_n5_f64, f32=_coning_rotvec_n5_f32)


def coning_rotvec_n5(dtheta):
    """Coning-compensated rotation vector from N = 5 gyro angle increments over equal
    subintervals: sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252,
    25/24, 325/252, 1375/504) derived for classical coning; coning drift per update a^2
    (Omega T/5)^11 5/5544 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 5, 3)
        5 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n5, (dtheta,))


def _coning_rotvec_n6_f64(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42, dtheta50, dtheta51, dtheta52):
    cx = 0.5010822510822511*dtheta00 + 0.9865800865800866*dtheta10 + 1.5792207792207793*dtheta20 + 1.6956709956709957*dtheta30 + 3.4192640692640692*dtheta40
    cy = 0.5010822510822511*dtheta01 + 0.9865800865800866*dtheta11 + 1.5792207792207793*dtheta21 + 1.6956709956709957*dtheta31 + 3.4192640692640692*dtheta41
    cz = 0.5010822510822511*dtheta02 + 0.9865800865800866*dtheta12 + 1.5792207792207793*dtheta22 + 1.6956709956709957*dtheta32 + 3.4192640692640692*dtheta42
    return (
        cy*dtheta52 - cz*dtheta51 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40 + dtheta50,
        -cx*dtheta52 + cz*dtheta50 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41 + dtheta51,
        cx*dtheta51 - cy*dtheta50 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42 + dtheta52,
    )


_coning_rotvec_n6_f32 = _coning_rotvec_n6_f64


_coning_rotvec_n6_py = _coning_rotvec_n6_f64


def _coning_rotvec_n6_py32(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42, dtheta50, dtheta51, dtheta52):
    cx = _K_0_5010822510822511*dtheta00 + _K_0_9865800865800866*dtheta10 + _K_1_5792207792207793*dtheta20 + _K_1_6956709956709957*dtheta30 + _K_3_4192640692640692*dtheta40
    cy = _K_0_5010822510822511*dtheta01 + _K_0_9865800865800866*dtheta11 + _K_1_5792207792207793*dtheta21 + _K_1_6956709956709957*dtheta31 + _K_3_4192640692640692*dtheta41
    cz = _K_0_5010822510822511*dtheta02 + _K_0_9865800865800866*dtheta12 + _K_1_5792207792207793*dtheta22 + _K_1_6956709956709957*dtheta32 + _K_3_4192640692640692*dtheta42
    return (
        cy*dtheta52 - cz*dtheta51 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40 + dtheta50,
        -cx*dtheta52 + cz*dtheta50 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41 + dtheta51,
        cx*dtheta51 - cy*dtheta50 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42 + dtheta52,
    )


_SPEC_coning_rotvec_n6 = _Spec(
    inputs=(('dtheta', (6, 3)),),
    outputs=(('phi', (3,)),),
    nonzero=(), unit=(), rotation=(),
    py=_coning_rotvec_n6_py, py32=_coning_rotvec_n6_py32, f64=_coning_rotvec_n6_f64, f32=_coning_rotvec_n6_f32)


def coning_rotvec_n6(dtheta):
    """Coning-compensated rotation vector from N = 6 gyro angle increments over equal
    subintervals: sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924,
    2279/2310, 608/385, 3917/2310, 15797/4620) derived for classical coning; coning
    drift per update a^2 (Omega T/6)^13 1/4004 (half-apex angle a, cone frequency Omega,
    update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.
    Seed equation: - (extends 25).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    dtheta : array_like, shape (..., 6, 3)
        6 gyro angle increments over equal subintervals [rad], row i = increment i
        (oldest first)

    Returns
    -------
    phi : ndarray, shape (..., 3)
        attitude-update rotation vector

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_coning_rotvec_n6, (dtheta,))


def _so3_right_jacobian_f64(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = np.sqrt(t2)
    # s, a, b: Taylor | closed form, Taylor | closed form
    _arm = _arms((t2 < _JR_SMALL_F64), (t2 < _JR_SERIES_F64),)
    s = np.empty_like(phi0)
    a = np.empty_like(phi0)
    b = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        s[_m] = t2_s*(0.008333333333333333*t2_s - 0.16666666666666666) + 1
        a[_m] = t2_s*(0.001388888888888889*t2_s - 0.041666666666666664) + 0.5
        b[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.22063524662433e-18*t2_s - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    _m = _arm[1]  # closed form, Taylor
    if _m is not None:
        t2_s = t2[_m]
        tn_s = tn[_m]
        s[_m] = np.sin(tn_s)/tn_s
        a[_m] = 2*(np.sin(0.5*tn_s)*np.sin(0.5*tn_s))/(tn_s*tn_s)
        b[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.22063524662433e-18*t2_s - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    _m = _arm[2]  # closed form
    if _m is not None:
        tn_s = tn[_m]
        zt0 = np.sin(tn_s)
        s[_m] = zt0/tn_s
        a[_m] = 2*(np.sin(0.5*tn_s)*np.sin(0.5*tn_s))/(tn_s*tn_s)
        b[_m] = (tn_s - zt0)/(tn_s*tn_s*tn_s)
    zt5 = b*phi0
    zt6 = b*phi1*phi2
    zt1 = a*phi2
    zt2 = zt5
    zt3 = a*phi1
    zt4 = a*phi0
    return (
        b*(phi0*phi0) + s,
        phi1*zt2 + zt1,
        phi2*zt5 - zt3,
        phi1*zt5 - zt1,
        b*(phi1*phi1) + s,
        zt4 + zt6,
        phi2*zt2 + zt3,
        -zt4 + zt6,
        b*(phi2*phi2) + s,
    )


def _so3_right_jacobian_f32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = np.sqrt(t2)
    # s, a, b: Taylor | closed form, Taylor | closed form
    _arm = _arms((t2 < _JR_SMALL_F32), (t2 < _JR_SERIES_F32),)
    s = np.empty_like(phi0)
    a = np.empty_like(phi0)
    b = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        s[_m] = t2_s*(0.008333333333333333*t2_s - 0.16666666666666666) + 1
        a[_m] = t2_s*(0.001388888888888889*t2_s - 0.041666666666666664) + 0.5
        b[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.22063524662433e-18*t2_s - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    _m = _arm[1]  # closed form, Taylor
    if _m is not None:
        t2_s = t2[_m]
        tn_s = tn[_m]
        s[_m] = np.sin(tn_s)/tn_s
        a[_m] = 2*(np.sin(0.5*tn_s)*np.sin(0.5*tn_s))/(tn_s*tn_s)
        b[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(8.22063524662433e-18*t2_s - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    _m = _arm[2]  # closed form
    if _m is not None:
        tn_s = tn[_m]
        zt0 = np.sin(tn_s)
        s[_m] = zt0/tn_s
        a[_m] = 2*(np.sin(0.5*tn_s)*np.sin(0.5*tn_s))/(tn_s*tn_s)
        b[_m] = (tn_s - zt0)/(tn_s*tn_s*tn_s)
    zt5 = b*phi0
    zt6 = b*phi1*phi2
    zt1 = a*phi2
    zt2 = zt5
    zt3 = a*phi1
    zt4 = a*phi0
    return (
        b*(phi0*phi0) + s,
        phi1*zt2 + zt1,
        phi2*zt5 - zt3,
        phi1*zt5 - zt1,
        b*(phi1*phi1) + s,
        zt4 + zt6,
        phi2*zt2 + zt3,
        -zt4 + zt6,
        b*(phi2*phi2) + s,
    )


def _so3_right_jacobian_py(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = math.sqrt(t2)
    if (t2 < _JR_SMALL_F64):  # Taylor
        s = t2*(0.008333333333333333*t2 - 0.16666666666666666) + 1
        a = t2*(0.001388888888888889*t2 - 0.041666666666666664) + 0.5
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    elif (t2 < _JR_SERIES_F64):  # closed form, Taylor
        s = math.sin(tn)/tn
        a = 2*(math.sin(0.5*tn)*math.sin(0.5*tn))/(tn*tn)
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666
    else:  # closed form
        zt0 = math.sin(tn)
        s = zt0/tn
        a = 2*(math.sin(0.5*tn)*math.sin(0.5*tn))/(tn*tn)
        b = (tn - zt0)/(tn*tn*tn)
    zt5 = b*phi0
    zt6 = b*phi1*phi2
    zt1 = a*phi2
    zt2 = zt5
    zt3 = a*phi1
    zt4 = a*phi0
    return (
        b*(phi0*phi0) + s,
        phi1*zt2 + zt1,
        phi2*zt5 - zt3,
        phi1*zt5 - zt1,
        b*(phi1*phi1) + s,
        zt4 + zt6,
        phi2*zt2 + zt3,
        -zt4 + zt6,
        b*(phi2*phi2) + s,
    )


def _so3_right_jacobian_py32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = _f32(math.sqrt(t2))
    if (t2 < _JR_SMALL_F32):  # Taylor
        s = t2*(_K_0_008333333333333333*t2 + _K_m0_16666666666666666) + _K_1_0
        a = t2*(_K_0_001388888888888889*t2 + _K_m0_041666666666666664) + _K_0_5
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(_K_8_22063524662433em18*t2 + _K_m2_8114572543455206em15) + _K_7_647163731819816em13) + _K_m1_6059043836821613em10) + _K_2_505210838544172em08) + _K_m2_7557319223985893em06) + _K_0_0001984126984126984) + _K_m0_008333333333333333) + _K_0_16666666666666666
    elif (t2 < _JR_SERIES_F32):  # closed form, Taylor
        s = _f32(math.sin(tn))/tn
        a = _K_2_0*(_f32(math.sin(_K_0_5*tn))*_f32(math.sin(_K_0_5*tn)))/(tn*tn)
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(_K_8_22063524662433em18*t2 + _K_m2_8114572543455206em15) + _K_7_647163731819816em13) + _K_m1_6059043836821613em10) + _K_2_505210838544172em08) + _K_m2_7557319223985893em06) + _K_0_0001984126984126984) + _K_m0_008333333333333333) + _K_0_16666666666666666
    else:  # closed form
        zt0 = _f32(math.sin(tn))
        s = zt0/tn
        a = _K_2_0*(_f32(math.sin(_K_0_5*tn))*_f32(math.sin(_K_0_5*tn)))/(tn*tn)
        b = (tn - zt0)/(tn*tn*tn)
    zt5 = b*phi0
    zt6 = b*phi1*phi2
    zt1 = a*phi2
    zt2 = zt5
    zt3 = a*phi1
    zt4 = a*phi0
    return (
        b*(phi0*phi0) + s,
        phi1*zt2 + zt1,
        phi2*zt5 - zt3,
        phi1*zt5 - zt1,
        b*(phi1*phi1) + s,
        zt4 + zt6,
        phi2*zt2 + zt3,
        -zt4 + zt6,
        b*(phi2*phi2) + s,
    )


_SPEC_so3_right_jacobian = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('Jr', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_so3_right_jacobian_py, py32=_so3_right_jacobian_py32, f64=_so3_right_jacobian_f64, f32=_so3_right_jacobian_f32)


def so3_right_jacobian(phi):
    """Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x
    + (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2).
    Evaluated as sin t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived
    Taylor branches. Jr(dtheta) is the tangent Jacobian of q boxplus dtheta w.r.t.
    dtheta (that w.r.t. q is rotvec_to_dcm(-dtheta)).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    Jr : ndarray, shape (..., 3, 3)
        right Jacobian, row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_so3_right_jacobian, (phi,))


def _so3_left_jacobian_f64(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_f64(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_f32(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_f32(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_py(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_py(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_py32(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_py32(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


_SPEC_so3_left_jacobian = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('Jl', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_so3_left_jacobian_py, py32=_so3_left_jacobian_py32, f64=_so3_left_jacobian_f64, f32=_so3_left_jacobian_f32)


def so3_left_jacobian(phi):
    """Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi +
    d) = exp(Jl d) exp(phi) + O(d^2).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    Jl : ndarray, shape (..., 3, 3)
        Left Jacobian of SO(3), row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_so3_left_jacobian, (phi,))


def _so3_right_jacobian_inv_f64(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = np.sqrt(t2)
    # g, c: Taylor | closed form, Taylor | closed form
    _arm = _arms((t2 < _JRINV_SMALL_F64), (t2 < _JRINV_SERIES_F64),)
    g = np.empty_like(phi0)
    c = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        g[_m] = t2_s*(-0.001388888888888889*t2_s - 0.08333333333333333) + 1
        c[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(3.534707039629467e-21*t2_s + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[1]  # closed form, Taylor
    if _m is not None:
        t2_s = t2[_m]
        tn_s = tn[_m]
        zt0 = 0.5*tn_s
        g[_m] = zt0/np.tan(zt0)
        c[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(3.534707039629467e-21*t2_s + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[2]  # closed form
    if _m is not None:
        tn_s = tn[_m]
        zt1 = 0.5*tn_s
        zt2 = zt1/np.tan(zt1)
        g[_m] = zt2
        c[_m] = (1 - zt2)/(tn_s*tn_s)
    zt3 = 0.5*phi2
    zt4 = c*phi0
    zt5 = phi1*zt4
    zt6 = 0.5*phi1
    zt7 = phi2*zt4
    zt8 = 0.5*phi0
    zt9 = c*phi1*phi2
    return (
        c*(phi0*phi0) + g,
        -zt3 + zt5,
        zt6 + zt7,
        zt3 + zt5,
        c*(phi1*phi1) + g,
        -zt8 + zt9,
        -zt6 + zt7,
        zt8 + zt9,
        c*(phi2*phi2) + g,
    )


def _so3_right_jacobian_inv_f32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = np.sqrt(t2)
    # g, c: Taylor | closed form, Taylor | closed form
    _arm = _arms((t2 < _JRINV_SMALL_F32), (t2 < _JRINV_SERIES_F32),)
    g = np.empty_like(phi0)
    c = np.empty_like(phi0)
    _m = _arm[0]  # Taylor
    if _m is not None:
        t2_s = t2[_m]
        g[_m] = t2_s*(-0.001388888888888889*t2_s - 0.08333333333333333) + 1
        c[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(3.534707039629467e-21*t2_s + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[1]  # closed form, Taylor
    if _m is not None:
        t2_s = t2[_m]
        tn_s = tn[_m]
        zt0 = 0.5*tn_s
        g[_m] = zt0/np.tan(zt0)
        c[_m] = t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(t2_s*(3.534707039629467e-21*t2_s + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    _m = _arm[2]  # closed form
    if _m is not None:
        tn_s = tn[_m]
        zt1 = 0.5*tn_s
        zt2 = zt1/np.tan(zt1)
        g[_m] = zt2
        c[_m] = (1 - zt2)/(tn_s*tn_s)
    zt3 = 0.5*phi2
    zt4 = c*phi0
    zt5 = phi1*zt4
    zt6 = 0.5*phi1
    zt7 = phi2*zt4
    zt8 = 0.5*phi0
    zt9 = c*phi1*phi2
    return (
        c*(phi0*phi0) + g,
        -zt3 + zt5,
        zt6 + zt7,
        zt3 + zt5,
        c*(phi1*phi1) + g,
        -zt8 + zt9,
        -zt6 + zt7,
        zt8 + zt9,
        c*(phi2*phi2) + g,
    )


def _so3_right_jacobian_inv_py(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = math.sqrt(t2)
    if (t2 < _JRINV_SMALL_F64):  # Taylor
        g = t2*(-0.001388888888888889*t2 - 0.08333333333333333) + 1
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    elif (t2 < _JRINV_SERIES_F64):  # closed form, Taylor
        zt0 = 0.5*tn
        g = zt0/math.tan(zt0)
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333
    else:  # closed form
        zt1 = 0.5*tn
        zt2 = zt1/math.tan(zt1)
        g = zt2
        c = (1 - zt2)/(tn*tn)
    zt3 = 0.5*phi2
    zt4 = c*phi0
    zt5 = phi1*zt4
    zt6 = 0.5*phi1
    zt7 = phi2*zt4
    zt8 = 0.5*phi0
    zt9 = c*phi1*phi2
    return (
        c*(phi0*phi0) + g,
        -zt3 + zt5,
        zt6 + zt7,
        zt3 + zt5,
        c*(phi1*phi1) + g,
        -zt8 + zt9,
        -zt6 + zt7,
        zt8 + zt9,
        c*(phi2*phi2) + g,
    )


def _so3_right_jacobian_inv_py32(phi0, phi1, phi2):
    t2 = (phi0*phi0) + (phi1*phi1) + (phi2*phi2)
    tn = _f32(math.sqrt(t2))
    if (t2 < _JRINV_SMALL_F32):  # Taylor
        g = t2*(-_K_0_001388888888888889*t2 + _K_m0_08333333333333333) + _K_1_0
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(_K_3_534707039629467em21*t2 + _K_1_3954464685812522em19) + _K_5_5090028283602295em18) + _K_2_174868698558062em16) + _K_8_586062056277845em15) + _K_3_3896802963225827em13) + _K_1_3382536530684679em11) + _K_5_284190138687493em10) + _K_2_08767569878681em08) + _K_8_267195767195768em07) + _K_3_306878306878307em05) + _K_0_001388888888888889) + _K_0_08333333333333333
    elif (t2 < _JRINV_SERIES_F32):  # closed form, Taylor
        zt0 = _K_0_5*tn
        g = zt0/_f32(math.tan(zt0))
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(_K_3_534707039629467em21*t2 + _K_1_3954464685812522em19) + _K_5_5090028283602295em18) + _K_2_174868698558062em16) + _K_8_586062056277845em15) + _K_3_3896802963225827em13) + _K_1_3382536530684679em11) + _K_5_284190138687493em10) + _K_2_08767569878681em08) + _K_8_267195767195768em07) + _K_3_306878306878307em05) + _K_0_001388888888888889) + _K_0_08333333333333333
    else:  # closed form
        zt1 = _K_0_5*tn
        zt2 = zt1/_f32(math.tan(zt1))
        g = zt2
        c = (_K_1_0 - zt2)/(tn*tn)
    zt3 = _K_0_5*phi2
    zt4 = c*phi0
    zt5 = phi1*zt4
    zt6 = _K_0_5*phi1
    zt7 = phi2*zt4
    zt8 = _K_0_5*phi0
    zt9 = c*phi1*phi2
    return (
        c*(phi0*phi0) + g,
        -zt3 + zt5,
        zt6 + zt7,
        zt3 + zt5,
        c*(phi1*phi1) + g,
        -zt8 + zt9,
        -zt6 + zt7,
        zt8 + zt9,
        c*(phi2*phi2) + g,
    )


_SPEC_so3_right_jacobian_inv = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('Jr_inv', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_so3_right_jacobian_inv_py, py32=_so3_right_jacobian_inv_py32, f64=_so3_right_jacobian_inv_f64, f32=_so3_right_jacobian_inv_f32)


def so3_right_jacobian_inv(phi):
    """Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2
    [phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as
    (t/2)cot(t/2) I + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor
    branches. Meant for |phi| < 2 pi (boxminus results have |phi| <= pi): it grows like
    1/(2 pi - |phi|) towards 2 pi and is inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    Jr_inv : ndarray, shape (..., 3, 3)
        inverse right Jacobian, row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_so3_right_jacobian_inv, (phi,))


def _so3_left_jacobian_inv_f64(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_f64(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_inv_f32(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_f32(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_inv_py(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_py(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _so3_left_jacobian_inv_py32(phi0, phi1, phi2):
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_py32(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


_SPEC_so3_left_jacobian_inv = _Spec(
    inputs=(('phi', (3,)),),
    outputs=(('Jl_inv', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_so3_left_jacobian_inv_py, py32=_so3_left_jacobian_inv_py32, f64=_so3_left_jacobian_inv_f64, f32=_so3_left_jacobian_inv_f32)


def so3_left_jacobian_inv(phi):
    """Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 +
    (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k,
    k >= 1.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    phi : array_like, shape (..., 3)
        rotation vector theta*axis

    Returns
    -------
    Jl_inv : ndarray, shape (..., 3, 3)
        Inverse left Jacobian of SO(3), row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_so3_left_jacobian_inv, (phi,))


def _quat_boxplus_f64(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3 = _rotvec_to_quat_f64(dtheta0, dtheta1, dtheta2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_boxplus_f32(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3 = _rotvec_to_quat_f32(dtheta0, dtheta1, dtheta2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_boxplus_py(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3 = _rotvec_to_quat_py(dtheta0, dtheta1, dtheta2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_boxplus_py32(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3 = _rotvec_to_quat_py32(dtheta0, dtheta1, dtheta2)
    r0, r1, r2, r3 = _quat_multiply_f64(q0, q1, q2, q3, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


_SPEC_quat_boxplus = _Spec(
    inputs=(('q', (4,)), ('dtheta', (3,))),
    outputs=(('qp', (4,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_quat_boxplus_py, py32=_quat_boxplus_py32, f64=_quat_boxplus_f64, f32=_quat_boxplus_f32)


def quat_boxplus(q, dtheta, *, tol=None):
    """q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the
    result is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta
    (so3_right_jacobian), rotvec_to_dcm(-dtheta) w.r.t. q.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all finite dtheta, |q| = 1 (||q| - 1| <= tol, then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    dtheta : array_like, shape (..., 3)
        rotation vector increment (body frame)
    tol : float, optional
        largest accepted ||q| - 1|, 0 <= tol < 1 (default 0.001); an accepted q is used
        as q / |q|.

    Returns
    -------
    qp : ndarray, shape (..., 4)
        q (x) exp(dtheta/2)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q not of unit norm (||q| - 1| >
        tol).
    """
    return _run(_SPEC_quat_boxplus, (q, dtheta,), tol)


def _quat_boxminus_f64(q10, q11, q12, q13, q00, q01, q02, q03):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_f64(d0, d1, d2, d3)
    return (p0, p1, p2,)


def _quat_boxminus_f32(q10, q11, q12, q13, q00, q01, q02, q03):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_f32(d0, d1, d2, d3)
    return (p0, p1, p2,)


def _quat_boxminus_py(q10, q11, q12, q13, q00, q01, q02, q03):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_py(d0, d1, d2, d3)
    return (p0, p1, p2,)


def _quat_boxminus_py32(q10, q11, q12, q13, q00, q01, q02, q03):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_py32(d0, d1, d2, d3)
    return (p0, p1, p2,)


_SPEC_quat_boxminus = _Spec(
    inputs=(('q1', (4,)), ('q0', (4,))),
    outputs=(('dtheta', (3,)),),
    nonzero=(), unit=(0, 1), rotation=(),
    py=_quat_boxminus_py, py32=_quat_boxminus_py32, f64=_quat_boxminus_f64, f32=_quat_boxminus_f32)


def quat_boxminus(q1, q0, *, tol=None):
    """q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with
    q0 boxplus dtheta = +-q1.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1 (||q1| - 1| <= tol, then normalised, ||q0| - 1| <= tol,
    then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q1 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q0 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    tol : float, optional
        largest accepted ||q1| - 1|, 0 <= tol < 1 (default 0.001); an accepted q1 is
        used as q1 / |q1|.
    tol : float, optional
        largest accepted ||q0| - 1|, 0 <= tol < 1 (default 0.001); an accepted q0 is
        used as q0 / |q0|.

    Returns
    -------
    dtheta : ndarray, shape (..., 3)
        log(q0* (x) q1), |dtheta| <= pi

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q1 not of unit norm (||q1| - 1| >
        tol); q0 not of unit norm (||q0| - 1| > tol).
    """
    return _run(_SPEC_quat_boxminus, (q1, q0,), tol)


def _dcm_boxplus_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm_f64(dtheta0, dtheta1, dtheta2)
    return (
        R00*e0 + R01*e3 + R02*e6,
        R00*e1 + R01*e4 + R02*e7,
        R00*e2 + R01*e5 + R02*e8,
        R10*e0 + R11*e3 + R12*e6,
        R10*e1 + R11*e4 + R12*e7,
        R10*e2 + R11*e5 + R12*e8,
        R20*e0 + R21*e3 + R22*e6,
        R20*e1 + R21*e4 + R22*e7,
        R20*e2 + R21*e5 + R22*e8,
    )


def _dcm_boxplus_f32(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm_f32(dtheta0, dtheta1, dtheta2)
    return (
        R00*e0 + R01*e3 + R02*e6,
        R00*e1 + R01*e4 + R02*e7,
        R00*e2 + R01*e5 + R02*e8,
        R10*e0 + R11*e3 + R12*e6,
        R10*e1 + R11*e4 + R12*e7,
        R10*e2 + R11*e5 + R12*e8,
        R20*e0 + R21*e3 + R22*e6,
        R20*e1 + R21*e4 + R22*e7,
        R20*e2 + R21*e5 + R22*e8,
    )


def _dcm_boxplus_py(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm_py(dtheta0, dtheta1, dtheta2)
    return (
        R00*e0 + R01*e3 + R02*e6,
        R00*e1 + R01*e4 + R02*e7,
        R00*e2 + R01*e5 + R02*e8,
        R10*e0 + R11*e3 + R12*e6,
        R10*e1 + R11*e4 + R12*e7,
        R10*e2 + R11*e5 + R12*e8,
        R20*e0 + R21*e3 + R22*e6,
        R20*e1 + R21*e4 + R22*e7,
        R20*e2 + R21*e5 + R22*e8,
    )


def _dcm_boxplus_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm_py32(dtheta0, dtheta1, dtheta2)
    return (
        R00*e0 + R01*e3 + R02*e6,
        R00*e1 + R01*e4 + R02*e7,
        R00*e2 + R01*e5 + R02*e8,
        R10*e0 + R11*e3 + R12*e6,
        R10*e1 + R11*e4 + R12*e7,
        R10*e2 + R11*e5 + R12*e8,
        R20*e0 + R21*e3 + R22*e6,
        R20*e1 + R21*e4 + R22*e7,
        R20*e2 + R21*e5 + R22*e8,
    )


_SPEC_dcm_boxplus = _Spec(
    inputs=(('R', (3, 3)), ('dtheta', (3,))),
    outputs=(('Rp', (3, 3)),),
    nonzero=(), unit=(), rotation=(0,),
    py=_dcm_boxplus_py, py32=_dcm_boxplus_py32, f64=_dcm_boxplus_f64, f32=_dcm_boxplus_f32)


def dcm_boxplus(R, dtheta, *, tol=None):
    """R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite dtheta, R orthonormal, det R = 1 (R a rotation, to tol checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    dtheta : array_like, shape (..., 3)
        rotation vector increment (body frame)
    tol : float, optional
        largest accepted ||R^T R - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    Rp : ndarray, shape (..., 3, 3)
        R exp([dtheta]x)

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R not a rotation (det R <= 0 or
        ||R^T R - I|| > tol).
    """
    return _run(_SPEC_dcm_boxplus, (R, dtheta,), tol)


def _dcm_boxminus_f64(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    p0, p1, p2 = _dcm_to_rotvec_f64(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    return (p0, p1, p2,)


def _dcm_boxminus_f32(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    p0, p1, p2 = _dcm_to_rotvec_f32(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    return (p0, p1, p2,)


def _dcm_boxminus_py(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    p0, p1, p2 = _dcm_to_rotvec_py(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    return (p0, p1, p2,)


def _dcm_boxminus_py32(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    p0, p1, p2 = _dcm_to_rotvec_py32(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    return (p0, p1, p2,)


_SPEC_dcm_boxminus = _Spec(
    inputs=(('R1', (3, 3)), ('R0', (3, 3))),
    outputs=(('dtheta', (3,)),),
    nonzero=(), unit=(), rotation=(0, 1),
    py=_dcm_boxminus_py, py32=_dcm_boxminus_py32, f64=_dcm_boxminus_f64, f32=_dcm_boxminus_f32)


def dcm_boxminus(R1, R0, *, tol=None):
    """R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via
    the branch-safe quaternion (dcm_to_rotvec).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1 (R1 a rotation, to
    tol, R0 a rotation, to tol checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R1 : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    R0 : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R1^T R1 - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R1 is used as it is (dcm_orthonormalize
        gives the nearest rotation).
    tol : float, optional
        largest accepted ||R0^T R0 - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R0 is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    dtheta : ndarray, shape (..., 3)
        log(R0^T R1), |dtheta| <= pi

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R1 not a rotation (det R1 <= 0 or
        ||R1^T R1 - I|| > tol); R0 not a rotation (det R0 <= 0 or ||R0^T R0 - I|| >
        tol).
    """
    return _run(_SPEC_dcm_boxminus, (R1, R0,), tol)


def _quat_boxminus_jacobian_q1_f64(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_f64(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_f64(b0, b1, b2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _quat_boxminus_jacobian_q1_f32(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_f32(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_f32(b0, b1, b2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _quat_boxminus_jacobian_q1_py(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_py(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_py(b0, b1, b2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


def _quat_boxminus_jacobian_q1_py32(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_py32(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv_py32(b0, b1, b2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8,)


_SPEC_quat_boxminus_jacobian_q1 = _Spec(
    inputs=(('q1', (4,)), ('q0', (4,))),
    outputs=(('J', (3, 3)),),
    nonzero=(), unit=(0, 1), rotation=(),
    py=_quat_boxminus_jacobian_q1_py, py32=_quat_boxminus_jacobian_q1_py32, f64=_quat_boxminus_jacobian_q1_f64, f32=_quat_boxminus_jacobian_q1_f32)


def quat_boxminus_jacobian_q1(q1, q0, *, tol=None):
    """d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian;
    the same for dcm_boxminus).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1 (||q1| - 1| <= tol, then normalised, ||q0| - 1| <= tol,
    then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q1 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q0 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    tol : float, optional
        largest accepted ||q1| - 1|, 0 <= tol < 1 (default 0.001); an accepted q1 is
        used as q1 / |q1|.
    tol : float, optional
        largest accepted ||q0| - 1|, 0 <= tol < 1 (default 0.001); an accepted q0 is
        used as q0 / |q0|.

    Returns
    -------
    J : ndarray, shape (..., 3, 3)
        tangent Jacobian, row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q1 not of unit norm (||q1| - 1| >
        tol); q0 not of unit norm (||q0| - 1| > tol).
    """
    return _run(_SPEC_quat_boxminus_jacobian_q1, (q1, q0,), tol)


def _quat_boxminus_jacobian_q0_f64(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_f64(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_left_jacobian_inv_f64(b0, b1, b2)
    return (-j0, -j1, -j2, -j3, -j4, -j5, -j6, -j7, -j8,)


def _quat_boxminus_jacobian_q0_f32(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_f32(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_left_jacobian_inv_f32(b0, b1, b2)
    return (-j0, -j1, -j2, -j3, -j4, -j5, -j6, -j7, -j8,)


def _quat_boxminus_jacobian_q0_py(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_py(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_left_jacobian_inv_py(b0, b1, b2)
    return (-j0, -j1, -j2, -j3, -j4, -j5, -j6, -j7, -j8,)


def _quat_boxminus_jacobian_q0_py32(q10, q11, q12, q13, q00, q01, q02, q03):
    b0, b1, b2 = _quat_boxminus_py32(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_left_jacobian_inv_py32(b0, b1, b2)
    return (-j0, -j1, -j2, -j3, -j4, -j5, -j6, -j7, -j8,)


_SPEC_quat_boxminus_jacobian_q0 = _Spec(
    inputs=(('q1', (4,)), ('q0', (4,))),
    outputs=(('J', (3, 3)),),
    nonzero=(), unit=(0, 1), rotation=(),
    py=_quat_boxminus_jacobian_q0_py, py32=_quat_boxminus_jacobian_q0_py32, f64=_quat_boxminus_jacobian_q0_f64, f32=_quat_boxminus_jacobian_q0_f32)


def quat_boxminus_jacobian_q0(q1, q0, *, tol=None):
    """d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian;
    the same for dcm_boxminus).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1 (||q1| - 1| <= tol, then normalised, ||q0| - 1| <= tol,
    then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q1 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q0 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    tol : float, optional
        largest accepted ||q1| - 1|, 0 <= tol < 1 (default 0.001); an accepted q1 is
        used as q1 / |q1|.
    tol : float, optional
        largest accepted ||q0| - 1|, 0 <= tol < 1 (default 0.001); an accepted q0 is
        used as q0 / |q0|.

    Returns
    -------
    J : ndarray, shape (..., 3, 3)
        tangent Jacobian, row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q1 not of unit norm (||q1| - 1| >
        tol); q0 not of unit norm (||q0| - 1| > tol).
    """
    return _run(_SPEC_quat_boxminus_jacobian_q0, (q1, q0,), tol)


def _quat_inverse_rotate_f64(q0, q1, q2, q3, v0, v1, v2):
    c0, c1, c2, c3 = _quat_conjugate_f64(q0, q1, q2, q3)
    o0, o1, o2 = _quat_rotate_f64(c0, c1, c2, c3, v0, v1, v2)
    return (o0, o1, o2,)


_quat_inverse_rotate_f32 = _quat_inverse_rotate_f64


_quat_inverse_rotate_py = _quat_inverse_rotate_f64


def _quat_inverse_rotate_py32(q0, q1, q2, q3, v0, v1, v2):
    c0, c1, c2, c3 = _quat_conjugate_f64(q0, q1, q2, q3)
    o0, o1, o2 = _quat_rotate_py32(c0, c1, c2, c3, v0, v1, v2)
    return (o0, o1, o2,)


_SPEC_quat_inverse_rotate = _Spec(
    inputs=(('q', (4,)), ('v', (3,))),
    outputs=(('v_rot', (3,)),),
    nonzero=(), unit=(0,), rotation=(),
    py=_quat_inverse_rotate_py, py32=_quat_inverse_rotate_py32, f64=_quat_inverse_rotate_f64, f32=_quat_inverse_rotate_f32)


def quat_inverse_rotate(q, v, *, tol=None):
    """Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform
    v_b = C_n^b v_n).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q| = 1 (||q| - 1| <= tol, then normalised checked).
    Seed equation: 33 (inverse).

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    v : array_like, shape (..., 3)
        vector
    tol : float, optional
        largest accepted ||q| - 1|, 0 <= tol < 1 (default 0.001); an accepted q is used
        as q / |q|.

    Returns
    -------
    v_rot : ndarray, shape (..., 3)
        R(q)^T v = q* (x) v (x) q

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q not of unit norm (||q| - 1| >
        tol).
    """
    return _run(_SPEC_quat_inverse_rotate, (q, v,), tol)


def _quat_angle_f64(q00, q01, q02, q03, q10, q11, q12, q13):
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    s = np.sqrt((d1*d1) + (d2*d2) + (d3*d3))
    # ang: finite input | non-finite input: NaN
    _arm = _arms((np.abs(sum8) <= _FINITE_F64),)
    ang = np.empty_like(q00)
    _m = _arm[0]  # finite input
    if _m is not None:
        d0_s = d0[_m]
        s_s = s[_m]
        ang[_m] = 2*np.arctan2(s_s, np.abs(d0_s))
    _m = _arm[1]  # non-finite input: NaN
    if _m is not None:
        ang[_m] = np.nan
    return (ang,)


def _quat_angle_f32(q00, q01, q02, q03, q10, q11, q12, q13):
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    s = np.sqrt((d1*d1) + (d2*d2) + (d3*d3))
    # ang: finite input | non-finite input: NaN
    _arm = _arms((np.abs(sum8) <= _FINITE_F32),)
    ang = np.empty_like(q00)
    _m = _arm[0]  # finite input
    if _m is not None:
        d0_s = d0[_m]
        s_s = s[_m]
        ang[_m] = 2*np.arctan2(s_s, np.abs(d0_s), dtype=_F64).astype(_F32)
    _m = _arm[1]  # non-finite input: NaN
    if _m is not None:
        ang[_m] = np.nan
    return (ang,)


def _quat_angle_py(q00, q01, q02, q03, q10, q11, q12, q13):
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    s = math.sqrt((d1*d1) + (d2*d2) + (d3*d3))
    if (abs(sum8) <= _FINITE_F64):  # finite input
        ang = 2*math.atan2(s, abs(d0))
    else:  # non-finite input: NaN
        ang = math.nan
    return (ang,)


def _quat_angle_py32(q00, q01, q02, q03, q10, q11, q12, q13):
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    s = _f32(math.sqrt((d1*d1) + (d2*d2) + (d3*d3)))
    if (_f32(abs(sum8)) <= _FINITE_F32):  # finite input
        ang = _K_2_0*_f32(math.atan2(s, _f32(abs(d0))))
    else:  # non-finite input: NaN
        ang = math.nan
    return (ang,)


_SPEC_quat_angle = _Spec(
    inputs=(('q0', (4,)), ('q1', (4,))),
    outputs=(('angle', ()),),
    nonzero=(), unit=(0, 1), rotation=(),
    py=_quat_angle_py, py32=_quat_angle_py32, f64=_quat_angle_f64, f32=_quat_angle_f32)


def quat_angle(q0, q1, *, tol=None):
    """Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos
    of a dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for
    non-finite input.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1 (||q0| - 1| <= tol, then normalised, ||q1| - 1| <= tol,
    then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q0 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q1 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    tol : float, optional
        largest accepted ||q0| - 1|, 0 <= tol < 1 (default 0.001); an accepted q0 is
        used as q0 / |q0|.
    tol : float, optional
        largest accepted ||q1| - 1|, 0 <= tol < 1 (default 0.001); an accepted q1 is
        used as q1 / |q1|.

    Returns
    -------
    angle : ndarray, shape (...)
        geodesic distance [rad], in [0, pi]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q0 not of unit norm (||q0| - 1| >
        tol); q1 not of unit norm (||q1| - 1| > tol).
    """
    return _run(_SPEC_quat_angle, (q0, q1,), tol)


def _dcm_angle_f64(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    y0 = -R001*R102 + R002*R101 - R011*R112 + R012*R111 - R021*R122 + R022*R121
    y1 = R000*R102 - R002*R100 + R010*R112 - R012*R110 + R020*R122 - R022*R120
    y2 = -R000*R101 + R001*R100 - R010*R111 + R011*R110 - R020*R121 + R021*R120
    x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 - 1
    y = np.sqrt((y0*y0) + (y1*y1) + (y2*y2))
    # ang: finite input | non-finite input: NaN
    _arm = _arms((np.abs(sum18) <= _FINITE_F64),)
    ang = np.empty_like(R000)
    _m = _arm[0]  # finite input
    if _m is not None:
        x_s = x[_m]
        y_s = y[_m]
        ang[_m] = np.arctan2(y_s, x_s)
    _m = _arm[1]  # non-finite input: NaN
    if _m is not None:
        ang[_m] = np.nan
    return (ang,)


def _dcm_angle_f32(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    y0 = -R001*R102 + R002*R101 - R011*R112 + R012*R111 - R021*R122 + R022*R121
    y1 = R000*R102 - R002*R100 + R010*R112 - R012*R110 + R020*R122 - R022*R120
    y2 = -R000*R101 + R001*R100 - R010*R111 + R011*R110 - R020*R121 + R021*R120
    x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 - 1
    y = np.sqrt((y0*y0) + (y1*y1) + (y2*y2))
    # ang: finite input | non-finite input: NaN
    _arm = _arms((np.abs(sum18) <= _FINITE_F32),)
    ang = np.empty_like(R000)
    _m = _arm[0]  # finite input
    if _m is not None:
        x_s = x[_m]
        y_s = y[_m]
        ang[_m] = np.arctan2(y_s, x_s, dtype=_F64).astype(_F32)
    _m = _arm[1]  # non-finite input: NaN
    if _m is not None:
        ang[_m] = np.nan
    return (ang,)


def _dcm_angle_py(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    y0 = -R001*R102 + R002*R101 - R011*R112 + R012*R111 - R021*R122 + R022*R121
    y1 = R000*R102 - R002*R100 + R010*R112 - R012*R110 + R020*R122 - R022*R120
    y2 = -R000*R101 + R001*R100 - R010*R111 + R011*R110 - R020*R121 + R021*R120
    x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 - 1
    y = math.sqrt((y0*y0) + (y1*y1) + (y2*y2))
    if (abs(sum18) <= _FINITE_F64):  # finite input
        ang = math.atan2(y, x)
    else:  # non-finite input: NaN
        ang = math.nan
    return (ang,)


def _dcm_angle_py32(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    y0 = -R001*R102 + R002*R101 - R011*R112 + R012*R111 - R021*R122 + R022*R121
    y1 = R000*R102 - R002*R100 + R010*R112 - R012*R110 + R020*R122 - R022*R120
    y2 = -R000*R101 + R001*R100 - R010*R111 + R011*R110 - R020*R121 + R021*R120
    x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 + _K_m1_0
    y = _f32(math.sqrt((y0*y0) + (y1*y1) + (y2*y2)))
    if (_f32(abs(sum18)) <= _FINITE_F32):  # finite input
        ang = _f32(math.atan2(y, x))
    else:  # non-finite input: NaN
        ang = math.nan
    return (ang,)


_SPEC_dcm_angle = _Spec(
    inputs=(('R0', (3, 3)), ('R1', (3, 3))),
    outputs=(('angle', ()),),
    nonzero=(), unit=(), rotation=(0, 1),
    py=_dcm_angle_py, py32=_dcm_angle_py32, f64=_dcm_angle_f64, f32=_dcm_angle_f32)


def dcm_angle(R0, R1, *, tol=None):
    """Angle of the rotation R0^T R1: atan2(|vee(M - M^T)|, trace M - 1), M = R0^T R1 (2
    sin and 2 cos of the angle; not acos of the trace: accurate near 0 and pi). NaN for
    non-finite input.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1 (R0 a rotation, to
    tol, R1 a rotation, to tol checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R0 : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    R1 : array_like, shape (..., 3, 3)
        rotation matrix, row-major
    tol : float, optional
        largest accepted ||R0^T R0 - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R0 is used as it is (dcm_orthonormalize
        gives the nearest rotation).
    tol : float, optional
        largest accepted ||R1^T R1 - I||_F, 0 <= tol < 1 (default 1e-06 for float64,
        0.0001 for float32 inputs); an accepted R1 is used as it is (dcm_orthonormalize
        gives the nearest rotation).

    Returns
    -------
    angle : ndarray, shape (...)
        geodesic distance [rad], in [0, pi]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); R0 not a rotation (det R0 <= 0 or
        ||R0^T R0 - I|| > tol); R1 not a rotation (det R1 <= 0 or ||R1^T R1 - I|| >
        tol).
    """
    return _run(_SPEC_dcm_angle, (R0, R1,), tol)


def _quat_slerp_f64(q00, q01, q02, q03, q10, q11, q12, q13, t):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_f64(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat_f64(p0*t, p1*t, p2*t)
    r0, r1, r2, r3 = _quat_multiply_f64(q00, q01, q02, q03, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_slerp_f32(q00, q01, q02, q03, q10, q11, q12, q13, t):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_f32(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat_f32(p0*t, p1*t, p2*t)
    r0, r1, r2, r3 = _quat_multiply_f64(q00, q01, q02, q03, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_slerp_py(q00, q01, q02, q03, q10, q11, q12, q13, t):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_py(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat_py(p0*t, p1*t, p2*t)
    r0, r1, r2, r3 = _quat_multiply_f64(q00, q01, q02, q03, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


def _quat_slerp_py32(q00, q01, q02, q03, q10, q11, q12, q13, t):
    d0, d1, d2, d3 = _quat_multiply_f64(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec_py32(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat_py32(p0*t, p1*t, p2*t)
    r0, r1, r2, r3 = _quat_multiply_f64(q00, q01, q02, q03, e0, e1, e2, e3)
    return (r0, r1, r2, r3,)


_SPEC_quat_slerp = _Spec(
    inputs=(('q0', (4,)), ('q1', (4,)), ('t', ())),
    outputs=(('q', (4,)),),
    nonzero=(), unit=(0, 1), rotation=(),
    py=_quat_slerp_py, py32=_quat_slerp_py32, f64=_quat_slerp_f64, f32=_quat_slerp_f32)


def quat_slerp(q0, q1, t, *, tol=None):
    """Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)),
    the log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for
    tiny and near-180 degree separations); t = 1 gives q1 or -q1 (the same attitude), t
    outside [0, 1] extrapolates (the error grows with |t|).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1, all finite t (||q0| - 1| <= tol, then normalised, ||q1|
    - 1| <= tol, then normalised checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    q0 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    q1 : array_like, shape (..., 4)
        unit quaternion [w, x, y, z]
    t : array_like, shape (...)
        interpolation parameter (0: q0, 1: q1; outside extrapolates)
    tol : float, optional
        largest accepted ||q0| - 1|, 0 <= tol < 1 (default 0.001); an accepted q0 is
        used as q0 / |q0|.
    tol : float, optional
        largest accepted ||q1| - 1|, 0 <= tol < 1 (default 0.001); an accepted q1 is
        used as q1 / |q1|.

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion [w, x, y, z]

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array; tol is not a real
        number.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); tol not in [0, 1); q0 not of unit norm (||q0| - 1| >
        tol); q1 not of unit norm (||q1| - 1| > tol).
    """
    return _run(_SPEC_quat_slerp, (q0, q1, t,), tol)


def _quat_from_two_vectors_f64(a0, a1, a2, b0, b1, b2):
    ma = 0.25*np.abs(a0) + 0.25*np.abs(a1) + 0.25*np.abs(a2)
    zt0 = (1/(ma))
    mb = 0.25*np.abs(b0) + 0.25*np.abs(b1) + 0.25*np.abs(b2)
    zt1 = (1/(mb))
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    ia = (1/np.sqrt((sa0*sa0) + (sa1*sa1) + (sa2*sa2)))
    ib = (1/np.sqrt((sb0*sb0) + (sb1*sb1) + (sb2*sb2)))
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    x0 = u1*w2 - u2*w1
    x1 = -u0*w2 + u2*w0
    x2 = u0*w1 - u1*w0
    c = u0*w0 + u1*w1 + u2*w2
    s2 = (x0*x0) + (x1*x1) + (x2*x2)
    # n0, n1, n2: x smallest | y smallest | z smallest
    _arm = _arms((np.abs(u0) <= np.abs(u1)) & (np.abs(u0) <= np.abs(u2)), (np.abs(u1) <= np.abs(u2)),)
    n0 = np.empty_like(a0)
    n1 = np.empty_like(a0)
    n2 = np.empty_like(a0)
    _m = _arm[0]  # x smallest
    if _m is not None:
        u1_s = u1[_m]
        u2_s = u2[_m]
        n0[_m] = 0
        n1[_m] = u2_s
        n2[_m] = -u1_s
    _m = _arm[1]  # y smallest
    if _m is not None:
        u0_s = u0[_m]
        u2_s = u2[_m]
        n0[_m] = -u2_s
        n1[_m] = 0
        n2[_m] = u0_s
    _m = _arm[2]  # z smallest
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        n0[_m] = u1_s
        n1[_m] = -u0_s
        n2[_m] = 0
    pn = (1/np.sqrt((n0*n0) + (n1*n1) + (n2*n2)))
    # qw: angle <= 90 degrees | angle > 90 degrees
    _arm = _arms((c >= 0),)
    qw = np.empty_like(a0)
    _m = _arm[0]  # angle <= 90 degrees
    if _m is not None:
        c_s = c[_m]
        qw[_m] = np.sqrt(0.5*c_s + 0.5)
    _m = _arm[1]  # angle > 90 degrees
    if _m is not None:
        c_s = c[_m]
        s2_s = s2[_m]
        qw[_m] = np.sqrt(s2_s)/np.sqrt(2 - 2*c_s)
    # qa0, qa1, qa2, qa3: antiparallel | general
    _arm = _arms((c < 0) & (s2 < _ANTIPARALLEL_F64),)
    qa0 = np.empty_like(a0)
    qa1 = np.empty_like(a0)
    qa2 = np.empty_like(a0)
    qa3 = np.empty_like(a0)
    _m = _arm[0]  # antiparallel
    if _m is not None:
        n0_s = n0[_m]
        n1_s = n1[_m]
        n2_s = n2[_m]
        pn_s = pn[_m]
        qa0[_m] = 0
        qa1[_m] = n0_s*pn_s
        qa2[_m] = n1_s*pn_s
        qa3[_m] = n2_s*pn_s
    _m = _arm[1]  # general
    if _m is not None:
        qw_s = qw[_m]
        x0_s = x0[_m]
        x1_s = x1[_m]
        x2_s = x2[_m]
        zt2 = 0.5/qw_s
        qa0[_m] = qw_s
        qa1[_m] = x0_s*zt2
        qa2[_m] = x1_s*zt2
        qa3[_m] = x2_s*zt2
    return (qa0, qa1, qa2, qa3,)


def _quat_from_two_vectors_f32(a0, a1, a2, b0, b1, b2):
    ma = 0.25*np.abs(a0) + 0.25*np.abs(a1) + 0.25*np.abs(a2)
    zt0 = (1/(ma))
    mb = 0.25*np.abs(b0) + 0.25*np.abs(b1) + 0.25*np.abs(b2)
    zt1 = (1/(mb))
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    ia = (1/np.sqrt((sa0*sa0) + (sa1*sa1) + (sa2*sa2)))
    ib = (1/np.sqrt((sb0*sb0) + (sb1*sb1) + (sb2*sb2)))
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    x0 = u1*w2 - u2*w1
    x1 = -u0*w2 + u2*w0
    x2 = u0*w1 - u1*w0
    c = u0*w0 + u1*w1 + u2*w2
    s2 = (x0*x0) + (x1*x1) + (x2*x2)
    # n0, n1, n2: x smallest | y smallest | z smallest
    _arm = _arms((np.abs(u0) <= np.abs(u1)) & (np.abs(u0) <= np.abs(u2)), (np.abs(u1) <= np.abs(u2)),)
    n0 = np.empty_like(a0)
    n1 = np.empty_like(a0)
    n2 = np.empty_like(a0)
    _m = _arm[0]  # x smallest
    if _m is not None:
        u1_s = u1[_m]
        u2_s = u2[_m]
        n0[_m] = 0
        n1[_m] = u2_s
        n2[_m] = -u1_s
    _m = _arm[1]  # y smallest
    if _m is not None:
        u0_s = u0[_m]
        u2_s = u2[_m]
        n0[_m] = -u2_s
        n1[_m] = 0
        n2[_m] = u0_s
    _m = _arm[2]  # z smallest
    if _m is not None:
        u0_s = u0[_m]
        u1_s = u1[_m]
        n0[_m] = u1_s
        n1[_m] = -u0_s
        n2[_m] = 0
    pn = (1/np.sqrt((n0*n0) + (n1*n1) + (n2*n2)))
    # qw: angle <= 90 degrees | angle > 90 degrees
    _arm = _arms((c >= 0),)
    qw = np.empty_like(a0)
    _m = _arm[0]  # angle <= 90 degrees
    if _m is not None:
        c_s = c[_m]
        qw[_m] = np.sqrt(0.5*c_s + 0.5)
    _m = _arm[1]  # angle > 90 degrees
    if _m is not None:
        c_s = c[_m]
        s2_s = s2[_m]
        qw[_m] = np.sqrt(s2_s)/np.sqrt(2 - 2*c_s)
    # qa0, qa1, qa2, qa3: antiparallel | general
    _arm = _arms((c < 0) & (s2 < _ANTIPARALLEL_F32),)
    qa0 = np.empty_like(a0)
    qa1 = np.empty_like(a0)
    qa2 = np.empty_like(a0)
    qa3 = np.empty_like(a0)
    _m = _arm[0]  # antiparallel
    if _m is not None:
        n0_s = n0[_m]
        n1_s = n1[_m]
        n2_s = n2[_m]
        pn_s = pn[_m]
        qa0[_m] = 0
        qa1[_m] = n0_s*pn_s
        qa2[_m] = n1_s*pn_s
        qa3[_m] = n2_s*pn_s
    _m = _arm[1]  # general
    if _m is not None:
        qw_s = qw[_m]
        x0_s = x0[_m]
        x1_s = x1[_m]
        x2_s = x2[_m]
        zt2 = 0.5/qw_s
        qa0[_m] = qw_s
        qa1[_m] = x0_s*zt2
        qa2[_m] = x1_s*zt2
        qa3[_m] = x2_s*zt2
    return (qa0, qa1, qa2, qa3,)


def _quat_from_two_vectors_py(a0, a1, a2, b0, b1, b2):
    ma = 0.25*abs(a0) + 0.25*abs(a1) + 0.25*abs(a2)
    zt0 = (1/(ma))
    mb = 0.25*abs(b0) + 0.25*abs(b1) + 0.25*abs(b2)
    zt1 = (1/(mb))
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    ia = (1/math.sqrt((sa0*sa0) + (sa1*sa1) + (sa2*sa2)))
    ib = (1/math.sqrt((sb0*sb0) + (sb1*sb1) + (sb2*sb2)))
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    x0 = u1*w2 - u2*w1
    x1 = -u0*w2 + u2*w0
    x2 = u0*w1 - u1*w0
    c = u0*w0 + u1*w1 + u2*w2
    s2 = (x0*x0) + (x1*x1) + (x2*x2)
    if (abs(u0) <= abs(u1)) and (abs(u0) <= abs(u2)):  # x smallest
        n0 = 0
        n1 = u2
        n2 = -u1
    elif (abs(u1) <= abs(u2)):  # y smallest
        n0 = -u2
        n1 = 0
        n2 = u0
    else:  # z smallest
        n0 = u1
        n1 = -u0
        n2 = 0
    pn = (1/math.sqrt((n0*n0) + (n1*n1) + (n2*n2)))
    if (c >= 0):  # angle <= 90 degrees
        qw = math.sqrt(0.5*c + 0.5)
    else:  # angle > 90 degrees
        qw = math.sqrt(s2)/math.sqrt(2 - 2*c)
    if (c < 0) and (s2 < _ANTIPARALLEL_F64):  # antiparallel
        qa0 = 0
        qa1 = n0*pn
        qa2 = n1*pn
        qa3 = n2*pn
    else:  # general
        zt2 = 0.5/qw
        qa0 = qw
        qa1 = x0*zt2
        qa2 = x1*zt2
        qa3 = x2*zt2
    return (qa0, qa1, qa2, qa3,)


def _quat_from_two_vectors_py32(a0, a1, a2, b0, b1, b2):
    ma = _K_0_25*_f32(abs(a0)) + _K_0_25*_f32(abs(a1)) + _K_0_25*_f32(abs(a2))
    zt0 = (_K_1_0/(ma))
    mb = _K_0_25*_f32(abs(b0)) + _K_0_25*_f32(abs(b1)) + _K_0_25*_f32(abs(b2))
    zt1 = (_K_1_0/(mb))
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    ia = (_K_1_0/_f32(math.sqrt((sa0*sa0) + (sa1*sa1) + (sa2*sa2))))
    ib = (_K_1_0/_f32(math.sqrt((sb0*sb0) + (sb1*sb1) + (sb2*sb2))))
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    x0 = u1*w2 - u2*w1
    x1 = -u0*w2 + u2*w0
    x2 = u0*w1 - u1*w0
    c = u0*w0 + u1*w1 + u2*w2
    s2 = (x0*x0) + (x1*x1) + (x2*x2)
    if (_f32(abs(u0)) <= _f32(abs(u1))) and (_f32(abs(u0)) <= _f32(abs(u2))):  # x smallest
        n0 = _K_0_0
        n1 = u2
        n2 = -u1
    elif (_f32(abs(u1)) <= _f32(abs(u2))):  # y smallest
        n0 = -u2
        n1 = _K_0_0
        n2 = u0
    else:  # z smallest
        n0 = u1
        n1 = -u0
        n2 = _K_0_0
    pn = (_K_1_0/_f32(math.sqrt((n0*n0) + (n1*n1) + (n2*n2))))
    if (c >= _K_0_0):  # angle <= 90 degrees
        qw = _f32(math.sqrt(_K_0_5*c + _K_0_5))
    else:  # angle > 90 degrees
        qw = _f32(math.sqrt(s2))/_f32(math.sqrt(_K_2_0 - _K_2_0*c))
    if (c < _K_0_0) and (s2 < _ANTIPARALLEL_F32):  # antiparallel
        qa0 = _K_0_0
        qa1 = n0*pn
        qa2 = n1*pn
        qa3 = n2*pn
    else:  # general
        zt2 = _K_0_5/qw
        qa0 = qw
        qa1 = x0*zt2
        qa2 = x1*zt2
        qa3 = x2*zt2
    return (qa0, qa1, qa2, qa3,)


_SPEC_quat_from_two_vectors = _Spec(
    inputs=(('a', (3,)), ('b', (3,))),
    outputs=(('q', (4,)),),
    nonzero=(0, 1), unit=(), rotation=(),
    py=_quat_from_two_vectors_py, py32=_quat_from_two_vectors_py32, f64=_quat_from_two_vectors_f64, f32=_quat_from_two_vectors_f32)


def quat_from_two_vectors(a, b):
    """Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a
    x b|, a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2)
    for c = u.w >= 0 and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation);
    antiparallel (|u x w| below one ulp, c < 0): the half-turn about u x e_i, e_i the
    axis of the smallest |u_i|. a and b are divided by sum |x_i| / 4 first (any finite
    scale down to the smallest normal numbers).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: a != 0 (any finite scale), b != 0 (any finite scale) (a != 0, b != 0
    checked).
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    a : array_like, shape (..., 3)
        non-zero vector
    b : array_like, shape (..., 3)
        non-zero vector

    Returns
    -------
    q : ndarray, shape (..., 4)
        unit quaternion [w, x, y, z], w >= 0, R(q) a/|a| = b/|b|

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row); zero a (all entries 0); zero b (all entries 0).
    """
    return _run(_SPEC_quat_from_two_vectors, (a, b,))


def _dcm_orthonormalize_f64(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    nf2 = (R00*R00) + (R01*R01) + (R02*R02) + (R10*R10) + (R11*R11) + (R12*R12) + (R20*R20) + (R21*R21) + (R22*R22)
    zt0 = 1.7320508075688772*np.sqrt((1/(nf2)))
    xr0 = R00*zt0
    xr1 = R01*zt0
    xr2 = R02*zt0
    xr3 = R10*zt0
    xr4 = R11*zt0
    xr5 = R12*zt0
    xr6 = R20*zt0
    xr7 = R21*zt0
    xr8 = R22*zt0
    det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(-xr3*xr8 + xr5*xr6) + xr2*(xr3*xr7 - xr4*xr6)
    # x0_0, x0_1, x0_2, x0_3, x0_4, x0_5, x0_6, x0_7, x0_8: det R > 0 | det R <= 0 (or non-finite): NaN
    _arm = _arms((det0 > 0),)
    x0_0 = np.empty_like(R00)
    x0_1 = np.empty_like(R00)
    x0_2 = np.empty_like(R00)
    x0_3 = np.empty_like(R00)
    x0_4 = np.empty_like(R00)
    x0_5 = np.empty_like(R00)
    x0_6 = np.empty_like(R00)
    x0_7 = np.empty_like(R00)
    x0_8 = np.empty_like(R00)
    _m = _arm[0]  # det R > 0
    if _m is not None:
        xr0_s = xr0[_m]
        xr1_s = xr1[_m]
        xr2_s = xr2[_m]
        xr3_s = xr3[_m]
        xr4_s = xr4[_m]
        xr5_s = xr5[_m]
        xr6_s = xr6[_m]
        xr7_s = xr7[_m]
        xr8_s = xr8[_m]
        x0_0[_m] = xr0_s
        x0_1[_m] = xr1_s
        x0_2[_m] = xr2_s
        x0_3[_m] = xr3_s
        x0_4[_m] = xr4_s
        x0_5[_m] = xr5_s
        x0_6[_m] = xr6_s
        x0_7[_m] = xr7_s
        x0_8[_m] = xr8_s
    _m = _arm[1]  # det R <= 0 (or non-finite): NaN
    if _m is not None:
        x0_0[_m] = np.nan
        x0_1[_m] = np.nan
        x0_2[_m] = np.nan
        x0_3[_m] = np.nan
        x0_4[_m] = np.nan
        x0_5[_m] = np.nan
        x0_6[_m] = np.nan
        x0_7[_m] = np.nan
        x0_8[_m] = np.nan
    c0_0 = x0_4*x0_8 - x0_5*x0_7
    c0_1 = -x0_3*x0_8 + x0_5*x0_6
    c0_2 = x0_3*x0_7 - x0_4*x0_6
    c0_3 = -x0_1*x0_8 + x0_2*x0_7
    c0_4 = x0_0*x0_8 - x0_2*x0_6
    c0_5 = -x0_0*x0_7 + x0_1*x0_6
    c0_6 = x0_1*x0_5 - x0_2*x0_4
    c0_7 = -x0_0*x0_5 + x0_2*x0_3
    c0_8 = x0_0*x0_4 - x0_1*x0_3
    d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2
    zt1 = 0.5/d0
    x1_0 = c0_0*zt1 + 0.5*x0_0
    x1_1 = c0_1*zt1 + 0.5*x0_1
    x1_2 = c0_2*zt1 + 0.5*x0_2
    x1_3 = c0_3*zt1 + 0.5*x0_3
    x1_4 = c0_4*zt1 + 0.5*x0_4
    x1_5 = c0_5*zt1 + 0.5*x0_5
    x1_6 = c0_6*zt1 + 0.5*x0_6
    x1_7 = c0_7*zt1 + 0.5*x0_7
    x1_8 = c0_8*zt1 + 0.5*x0_8
    c1_0 = x1_4*x1_8 - x1_5*x1_7
    c1_1 = -x1_3*x1_8 + x1_5*x1_6
    c1_2 = x1_3*x1_7 - x1_4*x1_6
    c1_3 = -x1_1*x1_8 + x1_2*x1_7
    c1_4 = x1_0*x1_8 - x1_2*x1_6
    c1_5 = -x1_0*x1_7 + x1_1*x1_6
    c1_6 = x1_1*x1_5 - x1_2*x1_4
    c1_7 = -x1_0*x1_5 + x1_2*x1_3
    c1_8 = x1_0*x1_4 - x1_1*x1_3
    d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2
    zt2 = 0.5/d1
    x2_0 = c1_0*zt2 + 0.5*x1_0
    x2_1 = c1_1*zt2 + 0.5*x1_1
    x2_2 = c1_2*zt2 + 0.5*x1_2
    x2_3 = c1_3*zt2 + 0.5*x1_3
    x2_4 = c1_4*zt2 + 0.5*x1_4
    x2_5 = c1_5*zt2 + 0.5*x1_5
    x2_6 = c1_6*zt2 + 0.5*x1_6
    x2_7 = c1_7*zt2 + 0.5*x1_7
    x2_8 = c1_8*zt2 + 0.5*x1_8
    c2_0 = x2_4*x2_8 - x2_5*x2_7
    c2_1 = -x2_3*x2_8 + x2_5*x2_6
    c2_2 = x2_3*x2_7 - x2_4*x2_6
    c2_3 = -x2_1*x2_8 + x2_2*x2_7
    c2_4 = x2_0*x2_8 - x2_2*x2_6
    c2_5 = -x2_0*x2_7 + x2_1*x2_6
    c2_6 = x2_1*x2_5 - x2_2*x2_4
    c2_7 = -x2_0*x2_5 + x2_2*x2_3
    c2_8 = x2_0*x2_4 - x2_1*x2_3
    d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2
    zt3 = 0.5/d2
    x3_0 = c2_0*zt3 + 0.5*x2_0
    x3_1 = c2_1*zt3 + 0.5*x2_1
    x3_2 = c2_2*zt3 + 0.5*x2_2
    x3_3 = c2_3*zt3 + 0.5*x2_3
    x3_4 = c2_4*zt3 + 0.5*x2_4
    x3_5 = c2_5*zt3 + 0.5*x2_5
    x3_6 = c2_6*zt3 + 0.5*x2_6
    x3_7 = c2_7*zt3 + 0.5*x2_7
    x3_8 = c2_8*zt3 + 0.5*x2_8
    c3_0 = x3_4*x3_8 - x3_5*x3_7
    c3_1 = -x3_3*x3_8 + x3_5*x3_6
    c3_2 = x3_3*x3_7 - x3_4*x3_6
    c3_3 = -x3_1*x3_8 + x3_2*x3_7
    c3_4 = x3_0*x3_8 - x3_2*x3_6
    c3_5 = -x3_0*x3_7 + x3_1*x3_6
    c3_6 = x3_1*x3_5 - x3_2*x3_4
    c3_7 = -x3_0*x3_5 + x3_2*x3_3
    c3_8 = x3_0*x3_4 - x3_1*x3_3
    d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2
    zt4 = 0.5/d3
    x4_0 = c3_0*zt4 + 0.5*x3_0
    x4_1 = c3_1*zt4 + 0.5*x3_1
    x4_2 = c3_2*zt4 + 0.5*x3_2
    x4_3 = c3_3*zt4 + 0.5*x3_3
    x4_4 = c3_4*zt4 + 0.5*x3_4
    x4_5 = c3_5*zt4 + 0.5*x3_5
    x4_6 = c3_6*zt4 + 0.5*x3_6
    x4_7 = c3_7*zt4 + 0.5*x3_7
    x4_8 = c3_8*zt4 + 0.5*x3_8
    c4_0 = x4_4*x4_8 - x4_5*x4_7
    c4_1 = -x4_3*x4_8 + x4_5*x4_6
    c4_2 = x4_3*x4_7 - x4_4*x4_6
    c4_3 = -x4_1*x4_8 + x4_2*x4_7
    c4_4 = x4_0*x4_8 - x4_2*x4_6
    c4_5 = -x4_0*x4_7 + x4_1*x4_6
    c4_6 = x4_1*x4_5 - x4_2*x4_4
    c4_7 = -x4_0*x4_5 + x4_2*x4_3
    c4_8 = x4_0*x4_4 - x4_1*x4_3
    d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2
    zt5 = 0.5/d4
    x5_0 = c4_0*zt5 + 0.5*x4_0
    x5_1 = c4_1*zt5 + 0.5*x4_1
    x5_2 = c4_2*zt5 + 0.5*x4_2
    x5_3 = c4_3*zt5 + 0.5*x4_3
    x5_4 = c4_4*zt5 + 0.5*x4_4
    x5_5 = c4_5*zt5 + 0.5*x4_5
    x5_6 = c4_6*zt5 + 0.5*x4_6
    x5_7 = c4_7*zt5 + 0.5*x4_7
    x5_8 = c4_8*zt5 + 0.5*x4_8
    c5_0 = x5_4*x5_8 - x5_5*x5_7
    c5_1 = -x5_3*x5_8 + x5_5*x5_6
    c5_2 = x5_3*x5_7 - x5_4*x5_6
    c5_3 = -x5_1*x5_8 + x5_2*x5_7
    c5_4 = x5_0*x5_8 - x5_2*x5_6
    c5_5 = -x5_0*x5_7 + x5_1*x5_6
    c5_6 = x5_1*x5_5 - x5_2*x5_4
    c5_7 = -x5_0*x5_5 + x5_2*x5_3
    c5_8 = x5_0*x5_4 - x5_1*x5_3
    d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2
    zt6 = 0.5/d5
    x6_0 = c5_0*zt6 + 0.5*x5_0
    x6_1 = c5_1*zt6 + 0.5*x5_1
    x6_2 = c5_2*zt6 + 0.5*x5_2
    x6_3 = c5_3*zt6 + 0.5*x5_3
    x6_4 = c5_4*zt6 + 0.5*x5_4
    x6_5 = c5_5*zt6 + 0.5*x5_5
    x6_6 = c5_6*zt6 + 0.5*x5_6
    x6_7 = c5_7*zt6 + 0.5*x5_7
    x6_8 = c5_8*zt6 + 0.5*x5_8
    c6_0 = x6_4*x6_8 - x6_5*x6_7
    c6_1 = -x6_3*x6_8 + x6_5*x6_6
    c6_2 = x6_3*x6_7 - x6_4*x6_6
    c6_3 = -x6_1*x6_8 + x6_2*x6_7
    c6_4 = x6_0*x6_8 - x6_2*x6_6
    c6_5 = -x6_0*x6_7 + x6_1*x6_6
    c6_6 = x6_1*x6_5 - x6_2*x6_4
    c6_7 = -x6_0*x6_5 + x6_2*x6_3
    c6_8 = x6_0*x6_4 - x6_1*x6_3
    d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2
    zt7 = 0.5/d6
    x7_0 = c6_0*zt7 + 0.5*x6_0
    x7_1 = c6_1*zt7 + 0.5*x6_1
    x7_2 = c6_2*zt7 + 0.5*x6_2
    x7_3 = c6_3*zt7 + 0.5*x6_3
    x7_4 = c6_4*zt7 + 0.5*x6_4
    x7_5 = c6_5*zt7 + 0.5*x6_5
    x7_6 = c6_6*zt7 + 0.5*x6_6
    x7_7 = c6_7*zt7 + 0.5*x6_7
    x7_8 = c6_8*zt7 + 0.5*x6_8
    c7_0 = x7_4*x7_8 - x7_5*x7_7
    c7_1 = -x7_3*x7_8 + x7_5*x7_6
    c7_2 = x7_3*x7_7 - x7_4*x7_6
    c7_3 = -x7_1*x7_8 + x7_2*x7_7
    c7_4 = x7_0*x7_8 - x7_2*x7_6
    c7_5 = -x7_0*x7_7 + x7_1*x7_6
    c7_6 = x7_1*x7_5 - x7_2*x7_4
    c7_7 = -x7_0*x7_5 + x7_2*x7_3
    c7_8 = x7_0*x7_4 - x7_1*x7_3
    d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2
    zt8 = 0.5/d7
    x8_0 = c7_0*zt8 + 0.5*x7_0
    x8_1 = c7_1*zt8 + 0.5*x7_1
    x8_2 = c7_2*zt8 + 0.5*x7_2
    x8_3 = c7_3*zt8 + 0.5*x7_3
    x8_4 = c7_4*zt8 + 0.5*x7_4
    x8_5 = c7_5*zt8 + 0.5*x7_5
    x8_6 = c7_6*zt8 + 0.5*x7_6
    x8_7 = c7_7*zt8 + 0.5*x7_7
    x8_8 = c7_8*zt8 + 0.5*x7_8
    return (x8_0, x8_1, x8_2, x8_3, x8_4, x8_5, x8_6, x8_7, x8_8,)


_dcm_orthonormalize_f32 = _dcm_orthonormalize_f64


def _dcm_orthonormalize_py(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    nf2 = (R00*R00) + (R01*R01) + (R02*R02) + (R10*R10) + (R11*R11) + (R12*R12) + (R20*R20) + (R21*R21) + (R22*R22)
    zt0 = 1.7320508075688772*math.sqrt((1/(nf2)))
    xr0 = R00*zt0
    xr1 = R01*zt0
    xr2 = R02*zt0
    xr3 = R10*zt0
    xr4 = R11*zt0
    xr5 = R12*zt0
    xr6 = R20*zt0
    xr7 = R21*zt0
    xr8 = R22*zt0
    det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(-xr3*xr8 + xr5*xr6) + xr2*(xr3*xr7 - xr4*xr6)
    if (det0 > 0):  # det R > 0
        x0_0 = xr0
        x0_1 = xr1
        x0_2 = xr2
        x0_3 = xr3
        x0_4 = xr4
        x0_5 = xr5
        x0_6 = xr6
        x0_7 = xr7
        x0_8 = xr8
    else:  # det R <= 0 (or non-finite): NaN
        x0_0 = math.nan
        x0_1 = math.nan
        x0_2 = math.nan
        x0_3 = math.nan
        x0_4 = math.nan
        x0_5 = math.nan
        x0_6 = math.nan
        x0_7 = math.nan
        x0_8 = math.nan
    c0_0 = x0_4*x0_8 - x0_5*x0_7
    c0_1 = -x0_3*x0_8 + x0_5*x0_6
    c0_2 = x0_3*x0_7 - x0_4*x0_6
    c0_3 = -x0_1*x0_8 + x0_2*x0_7
    c0_4 = x0_0*x0_8 - x0_2*x0_6
    c0_5 = -x0_0*x0_7 + x0_1*x0_6
    c0_6 = x0_1*x0_5 - x0_2*x0_4
    c0_7 = -x0_0*x0_5 + x0_2*x0_3
    c0_8 = x0_0*x0_4 - x0_1*x0_3
    d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2
    zt1 = 0.5/d0
    x1_0 = c0_0*zt1 + 0.5*x0_0
    x1_1 = c0_1*zt1 + 0.5*x0_1
    x1_2 = c0_2*zt1 + 0.5*x0_2
    x1_3 = c0_3*zt1 + 0.5*x0_3
    x1_4 = c0_4*zt1 + 0.5*x0_4
    x1_5 = c0_5*zt1 + 0.5*x0_5
    x1_6 = c0_6*zt1 + 0.5*x0_6
    x1_7 = c0_7*zt1 + 0.5*x0_7
    x1_8 = c0_8*zt1 + 0.5*x0_8
    c1_0 = x1_4*x1_8 - x1_5*x1_7
    c1_1 = -x1_3*x1_8 + x1_5*x1_6
    c1_2 = x1_3*x1_7 - x1_4*x1_6
    c1_3 = -x1_1*x1_8 + x1_2*x1_7
    c1_4 = x1_0*x1_8 - x1_2*x1_6
    c1_5 = -x1_0*x1_7 + x1_1*x1_6
    c1_6 = x1_1*x1_5 - x1_2*x1_4
    c1_7 = -x1_0*x1_5 + x1_2*x1_3
    c1_8 = x1_0*x1_4 - x1_1*x1_3
    d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2
    zt2 = 0.5/d1
    x2_0 = c1_0*zt2 + 0.5*x1_0
    x2_1 = c1_1*zt2 + 0.5*x1_1
    x2_2 = c1_2*zt2 + 0.5*x1_2
    x2_3 = c1_3*zt2 + 0.5*x1_3
    x2_4 = c1_4*zt2 + 0.5*x1_4
    x2_5 = c1_5*zt2 + 0.5*x1_5
    x2_6 = c1_6*zt2 + 0.5*x1_6
    x2_7 = c1_7*zt2 + 0.5*x1_7
    x2_8 = c1_8*zt2 + 0.5*x1_8
    c2_0 = x2_4*x2_8 - x2_5*x2_7
    c2_1 = -x2_3*x2_8 + x2_5*x2_6
    c2_2 = x2_3*x2_7 - x2_4*x2_6
    c2_3 = -x2_1*x2_8 + x2_2*x2_7
    c2_4 = x2_0*x2_8 - x2_2*x2_6
    c2_5 = -x2_0*x2_7 + x2_1*x2_6
    c2_6 = x2_1*x2_5 - x2_2*x2_4
    c2_7 = -x2_0*x2_5 + x2_2*x2_3
    c2_8 = x2_0*x2_4 - x2_1*x2_3
    d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2
    zt3 = 0.5/d2
    x3_0 = c2_0*zt3 + 0.5*x2_0
    x3_1 = c2_1*zt3 + 0.5*x2_1
    x3_2 = c2_2*zt3 + 0.5*x2_2
    x3_3 = c2_3*zt3 + 0.5*x2_3
    x3_4 = c2_4*zt3 + 0.5*x2_4
    x3_5 = c2_5*zt3 + 0.5*x2_5
    x3_6 = c2_6*zt3 + 0.5*x2_6
    x3_7 = c2_7*zt3 + 0.5*x2_7
    x3_8 = c2_8*zt3 + 0.5*x2_8
    c3_0 = x3_4*x3_8 - x3_5*x3_7
    c3_1 = -x3_3*x3_8 + x3_5*x3_6
    c3_2 = x3_3*x3_7 - x3_4*x3_6
    c3_3 = -x3_1*x3_8 + x3_2*x3_7
    c3_4 = x3_0*x3_8 - x3_2*x3_6
    c3_5 = -x3_0*x3_7 + x3_1*x3_6
    c3_6 = x3_1*x3_5 - x3_2*x3_4
    c3_7 = -x3_0*x3_5 + x3_2*x3_3
    c3_8 = x3_0*x3_4 - x3_1*x3_3
    d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2
    zt4 = 0.5/d3
    x4_0 = c3_0*zt4 + 0.5*x3_0
    x4_1 = c3_1*zt4 + 0.5*x3_1
    x4_2 = c3_2*zt4 + 0.5*x3_2
    x4_3 = c3_3*zt4 + 0.5*x3_3
    x4_4 = c3_4*zt4 + 0.5*x3_4
    x4_5 = c3_5*zt4 + 0.5*x3_5
    x4_6 = c3_6*zt4 + 0.5*x3_6
    x4_7 = c3_7*zt4 + 0.5*x3_7
    x4_8 = c3_8*zt4 + 0.5*x3_8
    c4_0 = x4_4*x4_8 - x4_5*x4_7
    c4_1 = -x4_3*x4_8 + x4_5*x4_6
    c4_2 = x4_3*x4_7 - x4_4*x4_6
    c4_3 = -x4_1*x4_8 + x4_2*x4_7
    c4_4 = x4_0*x4_8 - x4_2*x4_6
    c4_5 = -x4_0*x4_7 + x4_1*x4_6
    c4_6 = x4_1*x4_5 - x4_2*x4_4
    c4_7 = -x4_0*x4_5 + x4_2*x4_3
    c4_8 = x4_0*x4_4 - x4_1*x4_3
    d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2
    zt5 = 0.5/d4
    x5_0 = c4_0*zt5 + 0.5*x4_0
    x5_1 = c4_1*zt5 + 0.5*x4_1
    x5_2 = c4_2*zt5 + 0.5*x4_2
    x5_3 = c4_3*zt5 + 0.5*x4_3
    x5_4 = c4_4*zt5 + 0.5*x4_4
    x5_5 = c4_5*zt5 + 0.5*x4_5
    x5_6 = c4_6*zt5 + 0.5*x4_6
    x5_7 = c4_7*zt5 + 0.5*x4_7
    x5_8 = c4_8*zt5 + 0.5*x4_8
    c5_0 = x5_4*x5_8 - x5_5*x5_7
    c5_1 = -x5_3*x5_8 + x5_5*x5_6
    c5_2 = x5_3*x5_7 - x5_4*x5_6
    c5_3 = -x5_1*x5_8 + x5_2*x5_7
    c5_4 = x5_0*x5_8 - x5_2*x5_6
    c5_5 = -x5_0*x5_7 + x5_1*x5_6
    c5_6 = x5_1*x5_5 - x5_2*x5_4
    c5_7 = -x5_0*x5_5 + x5_2*x5_3
    c5_8 = x5_0*x5_4 - x5_1*x5_3
    d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2
    zt6 = 0.5/d5
    x6_0 = c5_0*zt6 + 0.5*x5_0
    x6_1 = c5_1*zt6 + 0.5*x5_1
    x6_2 = c5_2*zt6 + 0.5*x5_2
    x6_3 = c5_3*zt6 + 0.5*x5_3
    x6_4 = c5_4*zt6 + 0.5*x5_4
    x6_5 = c5_5*zt6 + 0.5*x5_5
    x6_6 = c5_6*zt6 + 0.5*x5_6
    x6_7 = c5_7*zt6 + 0.5*x5_7
    x6_8 = c5_8*zt6 + 0.5*x5_8
    c6_0 = x6_4*x6_8 - x6_5*x6_7
    c6_1 = -x6_3*x6_8 + x6_5*x6_6
    c6_2 = x6_3*x6_7 - x6_4*x6_6
    c6_3 = -x6_1*x6_8 + x6_2*x6_7
    c6_4 = x6_0*x6_8 - x6_2*x6_6
    c6_5 = -x6_0*x6_7 + x6_1*x6_6
    c6_6 = x6_1*x6_5 - x6_2*x6_4
    c6_7 = -x6_0*x6_5 + x6_2*x6_3
    c6_8 = x6_0*x6_4 - x6_1*x6_3
    d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2
    zt7 = 0.5/d6
    x7_0 = c6_0*zt7 + 0.5*x6_0
    x7_1 = c6_1*zt7 + 0.5*x6_1
    x7_2 = c6_2*zt7 + 0.5*x6_2
    x7_3 = c6_3*zt7 + 0.5*x6_3
    x7_4 = c6_4*zt7 + 0.5*x6_4
    x7_5 = c6_5*zt7 + 0.5*x6_5
    x7_6 = c6_6*zt7 + 0.5*x6_6
    x7_7 = c6_7*zt7 + 0.5*x6_7
    x7_8 = c6_8*zt7 + 0.5*x6_8
    c7_0 = x7_4*x7_8 - x7_5*x7_7
    c7_1 = -x7_3*x7_8 + x7_5*x7_6
    c7_2 = x7_3*x7_7 - x7_4*x7_6
    c7_3 = -x7_1*x7_8 + x7_2*x7_7
    c7_4 = x7_0*x7_8 - x7_2*x7_6
    c7_5 = -x7_0*x7_7 + x7_1*x7_6
    c7_6 = x7_1*x7_5 - x7_2*x7_4
    c7_7 = -x7_0*x7_5 + x7_2*x7_3
    c7_8 = x7_0*x7_4 - x7_1*x7_3
    d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2
    zt8 = 0.5/d7
    x8_0 = c7_0*zt8 + 0.5*x7_0
    x8_1 = c7_1*zt8 + 0.5*x7_1
    x8_2 = c7_2*zt8 + 0.5*x7_2
    x8_3 = c7_3*zt8 + 0.5*x7_3
    x8_4 = c7_4*zt8 + 0.5*x7_4
    x8_5 = c7_5*zt8 + 0.5*x7_5
    x8_6 = c7_6*zt8 + 0.5*x7_6
    x8_7 = c7_7*zt8 + 0.5*x7_7
    x8_8 = c7_8*zt8 + 0.5*x7_8
    return (x8_0, x8_1, x8_2, x8_3, x8_4, x8_5, x8_6, x8_7, x8_8,)


def _dcm_orthonormalize_py32(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    nf2 = (R00*R00) + (R01*R01) + (R02*R02) + (R10*R10) + (R11*R11) + (R12*R12) + (R20*R20) + (R21*R21) + (R22*R22)
    zt0 = _K_1_7320508075688772*_f32(math.sqrt((_K_1_0/(nf2))))
    xr0 = R00*zt0
    xr1 = R01*zt0
    xr2 = R02*zt0
    xr3 = R10*zt0
    xr4 = R11*zt0
    xr5 = R12*zt0
    xr6 = R20*zt0
    xr7 = R21*zt0
    xr8 = R22*zt0
    det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(-xr3*xr8 + xr5*xr6) + xr2*(xr3*xr7 - xr4*xr6)
    if (det0 > _K_0_0):  # det R > 0
        x0_0 = xr0
        x0_1 = xr1
        x0_2 = xr2
        x0_3 = xr3
        x0_4 = xr4
        x0_5 = xr5
        x0_6 = xr6
        x0_7 = xr7
        x0_8 = xr8
    else:  # det R <= 0 (or non-finite): NaN
        x0_0 = math.nan
        x0_1 = math.nan
        x0_2 = math.nan
        x0_3 = math.nan
        x0_4 = math.nan
        x0_5 = math.nan
        x0_6 = math.nan
        x0_7 = math.nan
        x0_8 = math.nan
    c0_0 = x0_4*x0_8 - x0_5*x0_7
    c0_1 = -x0_3*x0_8 + x0_5*x0_6
    c0_2 = x0_3*x0_7 - x0_4*x0_6
    c0_3 = -x0_1*x0_8 + x0_2*x0_7
    c0_4 = x0_0*x0_8 - x0_2*x0_6
    c0_5 = -x0_0*x0_7 + x0_1*x0_6
    c0_6 = x0_1*x0_5 - x0_2*x0_4
    c0_7 = -x0_0*x0_5 + x0_2*x0_3
    c0_8 = x0_0*x0_4 - x0_1*x0_3
    d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2
    zt1 = _K_0_5/d0
    x1_0 = c0_0*zt1 + _K_0_5*x0_0
    x1_1 = c0_1*zt1 + _K_0_5*x0_1
    x1_2 = c0_2*zt1 + _K_0_5*x0_2
    x1_3 = c0_3*zt1 + _K_0_5*x0_3
    x1_4 = c0_4*zt1 + _K_0_5*x0_4
    x1_5 = c0_5*zt1 + _K_0_5*x0_5
    x1_6 = c0_6*zt1 + _K_0_5*x0_6
    x1_7 = c0_7*zt1 + _K_0_5*x0_7
    x1_8 = c0_8*zt1 + _K_0_5*x0_8
    c1_0 = x1_4*x1_8 - x1_5*x1_7
    c1_1 = -x1_3*x1_8 + x1_5*x1_6
    c1_2 = x1_3*x1_7 - x1_4*x1_6
    c1_3 = -x1_1*x1_8 + x1_2*x1_7
    c1_4 = x1_0*x1_8 - x1_2*x1_6
    c1_5 = -x1_0*x1_7 + x1_1*x1_6
    c1_6 = x1_1*x1_5 - x1_2*x1_4
    c1_7 = -x1_0*x1_5 + x1_2*x1_3
    c1_8 = x1_0*x1_4 - x1_1*x1_3
    d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2
    zt2 = _K_0_5/d1
    x2_0 = c1_0*zt2 + _K_0_5*x1_0
    x2_1 = c1_1*zt2 + _K_0_5*x1_1
    x2_2 = c1_2*zt2 + _K_0_5*x1_2
    x2_3 = c1_3*zt2 + _K_0_5*x1_3
    x2_4 = c1_4*zt2 + _K_0_5*x1_4
    x2_5 = c1_5*zt2 + _K_0_5*x1_5
    x2_6 = c1_6*zt2 + _K_0_5*x1_6
    x2_7 = c1_7*zt2 + _K_0_5*x1_7
    x2_8 = c1_8*zt2 + _K_0_5*x1_8
    c2_0 = x2_4*x2_8 - x2_5*x2_7
    c2_1 = -x2_3*x2_8 + x2_5*x2_6
    c2_2 = x2_3*x2_7 - x2_4*x2_6
    c2_3 = -x2_1*x2_8 + x2_2*x2_7
    c2_4 = x2_0*x2_8 - x2_2*x2_6
    c2_5 = -x2_0*x2_7 + x2_1*x2_6
    c2_6 = x2_1*x2_5 - x2_2*x2_4
    c2_7 = -x2_0*x2_5 + x2_2*x2_3
    c2_8 = x2_0*x2_4 - x2_1*x2_3
    d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2
    zt3 = _K_0_5/d2
    x3_0 = c2_0*zt3 + _K_0_5*x2_0
    x3_1 = c2_1*zt3 + _K_0_5*x2_1
    x3_2 = c2_2*zt3 + _K_0_5*x2_2
    x3_3 = c2_3*zt3 + _K_0_5*x2_3
    x3_4 = c2_4*zt3 + _K_0_5*x2_4
    x3_5 = c2_5*zt3 + _K_0_5*x2_5
    x3_6 = c2_6*zt3 + _K_0_5*x2_6
    x3_7 = c2_7*zt3 + _K_0_5*x2_7
    x3_8 = c2_8*zt3 + _K_0_5*x2_8
    c3_0 = x3_4*x3_8 - x3_5*x3_7
    c3_1 = -x3_3*x3_8 + x3_5*x3_6
    c3_2 = x3_3*x3_7 - x3_4*x3_6
    c3_3 = -x3_1*x3_8 + x3_2*x3_7
    c3_4 = x3_0*x3_8 - x3_2*x3_6
    c3_5 = -x3_0*x3_7 + x3_1*x3_6
    c3_6 = x3_1*x3_5 - x3_2*x3_4
    c3_7 = -x3_0*x3_5 + x3_2*x3_3
    c3_8 = x3_0*x3_4 - x3_1*x3_3
    d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2
    zt4 = _K_0_5/d3
    x4_0 = c3_0*zt4 + _K_0_5*x3_0
    x4_1 = c3_1*zt4 + _K_0_5*x3_1
    x4_2 = c3_2*zt4 + _K_0_5*x3_2
    x4_3 = c3_3*zt4 + _K_0_5*x3_3
    x4_4 = c3_4*zt4 + _K_0_5*x3_4
    x4_5 = c3_5*zt4 + _K_0_5*x3_5
    x4_6 = c3_6*zt4 + _K_0_5*x3_6
    x4_7 = c3_7*zt4 + _K_0_5*x3_7
    x4_8 = c3_8*zt4 + _K_0_5*x3_8
    c4_0 = x4_4*x4_8 - x4_5*x4_7
    c4_1 = -x4_3*x4_8 + x4_5*x4_6
    c4_2 = x4_3*x4_7 - x4_4*x4_6
    c4_3 = -x4_1*x4_8 + x4_2*x4_7
    c4_4 = x4_0*x4_8 - x4_2*x4_6
    c4_5 = -x4_0*x4_7 + x4_1*x4_6
    c4_6 = x4_1*x4_5 - x4_2*x4_4
    c4_7 = -x4_0*x4_5 + x4_2*x4_3
    c4_8 = x4_0*x4_4 - x4_1*x4_3
    d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2
    zt5 = _K_0_5/d4
    x5_0 = c4_0*zt5 + _K_0_5*x4_0
    x5_1 = c4_1*zt5 + _K_0_5*x4_1
    x5_2 = c4_2*zt5 + _K_0_5*x4_2
    x5_3 = c4_3*zt5 + _K_0_5*x4_3
    x5_4 = c4_4*zt5 + _K_0_5*x4_4
    x5_5 = c4_5*zt5 + _K_0_5*x4_5
    x5_6 = c4_6*zt5 + _K_0_5*x4_6
    x5_7 = c4_7*zt5 + _K_0_5*x4_7
    x5_8 = c4_8*zt5 + _K_0_5*x4_8
    c5_0 = x5_4*x5_8 - x5_5*x5_7
    c5_1 = -x5_3*x5_8 + x5_5*x5_6
    c5_2 = x5_3*x5_7 - x5_4*x5_6
    c5_3 = -x5_1*x5_8 + x5_2*x5_7
    c5_4 = x5_0*x5_8 - x5_2*x5_6
    c5_5 = -x5_0*x5_7 + x5_1*x5_6
    c5_6 = x5_1*x5_5 - x5_2*x5_4
    c5_7 = -x5_0*x5_5 + x5_2*x5_3
    c5_8 = x5_0*x5_4 - x5_1*x5_3
    d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2
    zt6 = _K_0_5/d5
    x6_0 = c5_0*zt6 + _K_0_5*x5_0
    x6_1 = c5_1*zt6 + _K_0_5*x5_1
    x6_2 = c5_2*zt6 + _K_0_5*x5_2
    x6_3 = c5_3*zt6 + _K_0_5*x5_3
    x6_4 = c5_4*zt6 + _K_0_5*x5_4
    x6_5 = c5_5*zt6 + _K_0_5*x5_5
    x6_6 = c5_6*zt6 + _K_0_5*x5_6
    x6_7 = c5_7*zt6 + _K_0_5*x5_7
    x6_8 = c5_8*zt6 + _K_0_5*x5_8
    c6_0 = x6_4*x6_8 - x6_5*x6_7
    c6_1 = -x6_3*x6_8 + x6_5*x6_6
    c6_2 = x6_3*x6_7 - x6_4*x6_6
    c6_3 = -x6_1*x6_8 + x6_2*x6_7
    c6_4 = x6_0*x6_8 - x6_2*x6_6
    c6_5 = -x6_0*x6_7 + x6_1*x6_6
    c6_6 = x6_1*x6_5 - x6_2*x6_4
    c6_7 = -x6_0*x6_5 + x6_2*x6_3
    c6_8 = x6_0*x6_4 - x6_1*x6_3
    d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2
    zt7 = _K_0_5/d6
    x7_0 = c6_0*zt7 + _K_0_5*x6_0
    x7_1 = c6_1*zt7 + _K_0_5*x6_1
    x7_2 = c6_2*zt7 + _K_0_5*x6_2
    x7_3 = c6_3*zt7 + _K_0_5*x6_3
    x7_4 = c6_4*zt7 + _K_0_5*x6_4
    x7_5 = c6_5*zt7 + _K_0_5*x6_5
    x7_6 = c6_6*zt7 + _K_0_5*x6_6
    x7_7 = c6_7*zt7 + _K_0_5*x6_7
    x7_8 = c6_8*zt7 + _K_0_5*x6_8
    c7_0 = x7_4*x7_8 - x7_5*x7_7
    c7_1 = -x7_3*x7_8 + x7_5*x7_6
    c7_2 = x7_3*x7_7 - x7_4*x7_6
    c7_3 = -x7_1*x7_8 + x7_2*x7_7
    c7_4 = x7_0*x7_8 - x7_2*x7_6
    c7_5 = -x7_0*x7_7 + x7_1*x7_6
    c7_6 = x7_1*x7_5 - x7_2*x7_4
    c7_7 = -x7_0*x7_5 + x7_2*x7_3
    c7_8 = x7_0*x7_4 - x7_1*x7_3
    d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2
    zt8 = _K_0_5/d7
    x8_0 = c7_0*zt8 + _K_0_5*x7_0
    x8_1 = c7_1*zt8 + _K_0_5*x7_1
    x8_2 = c7_2*zt8 + _K_0_5*x7_2
    x8_3 = c7_3*zt8 + _K_0_5*x7_3
    x8_4 = c7_4*zt8 + _K_0_5*x7_4
    x8_5 = c7_5*zt8 + _K_0_5*x7_5
    x8_6 = c7_6*zt8 + _K_0_5*x7_6
    x8_7 = c7_7*zt8 + _K_0_5*x7_7
    x8_8 = c7_8*zt8 + _K_0_5*x7_8
    return (x8_0, x8_1, x8_2, x8_3, x8_4, x8_5, x8_6, x8_7, x8_8,)


_SPEC_dcm_orthonormalize = _Spec(
    inputs=(('R', (3, 3)),),
    outputs=(('Q', (3, 3)),),
    nonzero=(), unit=(), rotation=(),
    py=_dcm_orthonormalize_py, py32=_dcm_orthonormalize_py32, f64=_dcm_orthonormalize_f64, f32=_dcm_orthonormalize_f32)


def dcm_orthonormalize(R):
    """Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q
    H (U V^T of the SVD). Method: X0 = sqrt(3) R / ||R||_F, then 8 Newton steps X <- (X
    + cof(X) / det X) / 2 (= (X + X^-T) / 2), the count derived so that every R with
    sigma_max / sigma_min <= 10 converges to 2^-60 (quadratic: an error e of a singular
    value becomes e^2 / (2 (1 + e))); a drifted or rounded DCM converges in 4.
    Scale-invariant; the nearest rotation of R^T is Q^T. det R <= 0 (a reflection or
    singular matrix has no nearby rotation) and non-finite R are rejected: NaN in C and
    CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R in float64
    first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not
    overflow or underflow.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite R with det R > 0.
    Seed equation: -.

    Batched over leading dimensions (broadcast between inputs), C-contiguous
    results; float32 inputs give float32 results (float32 arithmetic and switch
    points, batched or single, as C _f32), any other input float64.

    Parameters
    ----------
    R : array_like, shape (..., 3, 3)
        matrix near a rotation, row-major, det R > 0

    Returns
    -------
    Q : ndarray, shape (..., 3, 3)
        nearest rotation matrix, row-major

    Raises
    ------
    TypeError
        an input is not real-valued numeric, or a masked array.
    ValueError
        wrong trailing shape, leading shapes that do not broadcast, non-finite values
        (naming the first bad row).
    """
    return _run(_SPEC_dcm_orthonormalize, (R,))
