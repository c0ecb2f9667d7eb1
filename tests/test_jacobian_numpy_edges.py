"""The NumPy fallback's Jacobians at their edge points, single row and batch:
at phi = 0 the derivative of sqrt(|phi|^2) (0/0 there) is computed only in the
arms that use it (derive/jacobian._sink), so no FP warning and no
ZeroDivisionError of the pure-Python single-row path; at gimbal lock the
documented NaN comes back as in a batch (Python floats raise on x / 0)."""
import warnings

import numpy as np
import pytest

from attitude import _numpy as N


def _skew(e):
    return np.array([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]], float)


@pytest.mark.parametrize("name, sign", [("so3_right_jacobian_jacobian", -0.5), ("so3_left_jacobian_jacobian", 0.5)])
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_so3_jacobian_derivative_at_zero(name, sign, dtype):
    """Jr(phi) = I - [phi]x / 2 + O(phi^2), Jl(phi) = I + [phi]x / 2 + ...: d/dphi_k at 0 is
    -+[e_k]x / 2 (J rows = the 9 entries of Jr, row-major; columns = phi_k)."""
    want = np.stack([sign * _skew(np.eye(3)[k]).ravel() for k in range(3)], axis=1)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        single = np.asarray(getattr(N, name)(np.zeros(3, dtype)))
        batch = np.asarray(getattr(N, name)(np.zeros((5, 3), dtype)))
    np.testing.assert_allclose(single.reshape(9, 3), want, rtol=0, atol=4 * np.finfo(dtype).eps)
    np.testing.assert_array_equal(batch, np.broadcast_to(single, batch.shape))


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_extraction_jacobian_at_lock_is_nan_single_and_batch(dtype):
    """quat_to_euler_zyx at pitch 90 deg: the whole J NaN (documented), the same in a batch."""
    h = np.sqrt(0.5)
    q = np.array([h, 0.0, h, 0.0], dtype)            # a 90 degree turn about y: zyx gimbal lock
    with np.errstate(invalid="ignore", divide="ignore"):
        single = np.asarray(N.quat_to_euler_zyx_jacobian(q))
        batch = np.asarray(N.quat_to_euler_zyx_jacobian(np.stack([q, q])))
    assert single.shape == (3, 4) and np.isnan(single).all()
    assert np.isnan(batch).all()
