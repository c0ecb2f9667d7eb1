"""The block path of the extension's loops (all operands contiguous: whole
blocks of ATT_BLOCK rows, gathered, checked and computed in loops over the
block's rows that the compiler vectorises) against its row path (any other
strides, and the rows after the last whole block): the same bits for every
kernel and precision, renormalised unit inputs included; a bad row anywhere in
a block raises the error naming it; flags raised by the arms a vectorised
kernel evaluates but does not take give no warning."""
import re
import warnings

import numpy as np
import pytest

from attitude import _compiled, _numpy
from test_ufunc import DT, NAMES, ROOT, _batch, compiled, ext  # noqa: F401 (fixtures)

BLOCK = int(re.search(r"#define ATT_BLOCK (\d+)", (ROOT / "generated/ext/_attitude_ufunc.h").read_text())[1])
ROWS = 2 * BLOCK + 5                    # two whole blocks and a tail


def _strided(x):
    """The values of x in a view whose rows (or last axis) are not contiguous: the row path."""
    wide = np.zeros((*x.shape[:-1], 2 * x.shape[-1]) if x.ndim > 1 else 2 * len(x), x.dtype)
    view = wide[..., ::2]
    view[...] = x
    assert not view.flags.c_contiguous
    return view


def _assert_blocks_match_rows(gufunc, xs, what):
    """Contiguous operands (blocks and tail) give the bits of strided ones (row by row)."""
    with np.errstate(all="ignore"):
        fast = gufunc(*xs)
        slow = gufunc(*[_strided(x) for x in xs])
    np.testing.assert_array_equal(fast.view(np.uint8), np.ascontiguousarray(slow).view(np.uint8), err_msg=what)


def _off_unit(k, xs, prec):
    """Every other row of each unit input scaled by 1 + 1e-6 (within tolerance: renormalised)."""
    spec = getattr(_numpy, f"_SPEC_{k.name}")
    xs = [x.copy() for x in xs]
    for i in spec.unit:
        xs[i][::2] *= DT[prec](1 + 1e-6)
    return xs


@pytest.mark.filterwarnings("error")
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_block_path_gives_the_bits_of_the_row_path(registry, ext, prec):
    """Every kernel on 2 blocks + 5 rows: contiguous (blocks and tail) == strided
    (row by row), bitwise, without a warning (dcm_to_quat's untaken arms take
    square roots of negative numbers), also where unit inputs are renormalised."""
    for name in NAMES:
        k, xs = _batch(registry[name], prec, seed=4, rows=ROWS)
        for args in (xs, _off_unit(k, xs, prec)):
            gufunc = getattr(ext, name)
            fast = gufunc(*args)
            slow = gufunc(*[_strided(x) for x in args])
            np.testing.assert_array_equal(fast.view(np.uint8), np.ascontiguousarray(slow).view(np.uint8),
                                          err_msg=f"{name} {prec}")


@pytest.mark.parametrize("row", [0, BLOCK - 1, BLOCK + 7, 2 * BLOCK + 2])
def test_a_bad_row_in_any_block_is_named(compiled, row):
    """The row path takes over from the block holding the bad row: the error is
    the NumPy package's, naming that row (in a block, at its edge, in the tail)."""
    rng = np.random.default_rng(5)
    q = rng.normal(size=(ROWS, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    R = compiled["quat_to_dcm"](q)
    for name, x, bad in (("quat_to_dcm", q, 2.0), ("dcm_to_quat", R, np.nan), ("dcm_to_quat", R, 1.01)):
        x = x.copy()
        x[row] *= bad
        with pytest.raises(ValueError) as want:
            getattr(_numpy, name)(x)
        with pytest.raises(ValueError) as got:
            compiled[name](x)
        assert str(got.value) == str(want.value) and f"at index ({row},)" in str(got.value)


@pytest.mark.filterwarnings("error")
def test_untaken_arms_raise_no_warning_at_the_singular_point(ext):
    """d Jr / d phi at phi = 0 for a block of zero rotation vectors: the closed-form
    arms divide 0 / 0, the series arm is taken; same bits as the row path (-[e_k]x / 2)."""
    phi = np.zeros((ROWS, 3))
    fast = ext.so3_right_jacobian_jacobian(phi)
    np.testing.assert_array_equal(fast, ext.so3_right_jacobian_jacobian(_strided(phi)))
    skew = np.array([[[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]] for e in np.eye(3)])
    np.testing.assert_array_equal(fast[0].reshape(3, 3, 3), -0.5 * np.moveaxis(skew, 0, -1))


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_sin_cos_beyond_the_cores_range_in_a_block(registry, ext, prec):
    """Kernels whose block loops call the attv_ twins (sin / cos the branch-free cores,
    NaN beyond |x| <= 2^25 / 4096): one row of a block with its free inputs scaled far
    beyond that range; the block is computed again row by row, so contiguous ==
    strided bitwise, every row."""
    from derive.emit_ext import sincos_use
    vector = [n for n, (_, v) in sincos_use(registry).items() if v]
    assert len(vector) > 100 and {"rotvec_to_dcm", "rotvec_to_quat", "euler_zyx_to_quat"} <= set(vector)
    scale = DT[prec](1e9 if prec == "f64" else 1e5)
    for name in vector:
        k, xs = _batch(registry[name], prec, seed=6, rows=ROWS)
        spec = getattr(_numpy, f"_SPEC_{name}")
        free = [i for i in range(len(xs)) if i not in spec.unit and i not in spec.rotation and xs[i].ndim]
        if not free:
            continue
        for i in free:
            xs[i][BLOCK + 3] *= scale
        _assert_blocks_match_rows(getattr(ext, name), xs, f"{name} {prec}")


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_block_path_on_the_edge_sets(registry, ext, prec):
    """Every kernel on its kinds' edge sets (zero angle, pi, gimbal lock, quarter turns,
    tiny and huge scales: every arm of the branches the twins rewrite, derive/hoist.py),
    cycled to fill two blocks and a tail: contiguous == strided, bitwise."""
    from derive.kinds import kernel_inputs
    for name in NAMES:
        k = registry[name]
        cols = kernel_inputs(k, n=16, seed=8, precision=prec)
        take = np.arange(max(ROWS, len(cols[0]) + BLOCK + 5)) % len(cols[0])     # every row, two blocks or more
        xs = [np.ascontiguousarray(c[take], DT[prec]) for c in cols]
        _assert_blocks_match_rows(getattr(ext, name), xs, f"{name} {prec}")
