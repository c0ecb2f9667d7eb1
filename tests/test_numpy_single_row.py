"""The NumPy package decides a single row exactly as a batch of it: the unit-norm
check of a float32 quaternion sums its squares in float32 in both paths (the
single-row path summed them in double and rejected, at the float32 bound
(1 + tol)^2, quaternions its batch path and the compiled extension accept)."""
import numpy as np
import pytest

from attitude import _numpy


def _accepts(fn, x):
    try:
        fn(x)
        return True
    except ValueError:
        return False


def _around(v, dt, k=16):
    """k floats of dt either side of dt(v)."""
    x, out = dt(v), []
    lo = hi = x
    for _ in range(k):
        lo, hi = np.nextafter(lo, dt(-np.inf)), np.nextafter(hi, dt(np.inf))
        out += [lo, hi]
    return [x, *out]


@pytest.mark.parametrize("dt", [np.float32, np.float64])
@pytest.mark.parametrize("edge", [1.001, 0.999])
def test_single_row_unit_check_decides_as_batch(dt, edge):
    decided = {True: 0, False: 0}
    for w in _around(edge, dt):
        q = np.array([w, 0, 0, 0], dt)
        single = _accepts(_numpy.quat_to_dcm, q)
        assert single == _accepts(_numpy.quat_to_dcm, np.stack([q, q])), (dt.__name__, float(w))
        decided[single] += 1
    assert decided[True] and decided[False]          # the rows straddle the bound


def test_float32_bound_quaternion_accepted_single_and_batch():
    q = np.array([np.float32(1.001), 0, 0, 0], np.float32)
    assert _accepts(_numpy.quat_to_dcm, q) == _accepts(_numpy.quat_to_dcm, np.stack([q, q]))
    np.testing.assert_array_equal(_numpy.quat_to_dcm(q), _numpy.quat_to_dcm(np.stack([q, q]))[0])
