"""What the NumPy target accepts and how it answers (issue 9 items 6-8, issue 8 §5):

* outputs are C-contiguous (strides of a fresh C array; tobytes in row order);
* masked arrays, bad `tol` and a Python theta beyond the float32 range beside
  float32 inputs are clear errors; a NaN/Inf error names the first bad row;
* the unit-norm policy: ||q| - 1| <= tol (default 1e-3) accepted and used as
  q / |q| (against scipy, which normalises); beyond it an error naming
  quat_normalize and tol=; non-orthonormal DCMs are rejected naming
  dcm_orthonormalize, which is tested against a 50-digit Newton polar iteration,
  scipy.linalg.polar (SVD) and scipy's Rotation.from_matrix."""
import re

import mpmath
import numpy as np
import pytest
import scipy.linalg
from scipy.spatial.transform import Rotation

import attitude as A
from derive import kinds

pytestmark = pytest.mark.filterwarnings("error")

EPS = {np.float64: 2.0 ** -52, np.float32: 2.0 ** -23}


def _c_strides(shape, itemsize):
    out, step = [], itemsize
    for n in reversed(shape):
        out.append(step)
        step *= n
    return tuple(reversed(out))


def _outputs(res):
    return res if isinstance(res, tuple) else (res,)


# ---------------------------------------------------------------- item 6
@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_outputs_are_c_contiguous(registry, dtype):
    for k in registry:
        arrays = [np.asarray(a[:6], dtype) for a in kinds.kernel_inputs(k)]
        for args in (arrays, [a.reshape(2, 3, *a.shape[1:]) for a in arrays], [a[0] for a in arrays]):
            for out in _outputs(getattr(A, k.name)(*args)):
                assert out.flags.c_contiguous and out.flags.owndata | (out.base is not None), k.name
                assert out.strides == _c_strides(out.shape, out.itemsize), (k.name, out.strides)
    R = A.quat_to_dcm(kinds.random_quats(5, seed=3))
    assert R.strides == (72, 24, 8)                   # the (5, 4) example: was (8, 120, 40)
    assert np.frombuffer(R.tobytes()).reshape(5, 3, 3).tolist() == R.tolist()
    assert A.dcm_orthonormalize(np.stack([np.eye(3)] * 4)).flags.c_contiguous


# ---------------------------------------------------------------- item 7
def test_masked_arrays_are_rejected():
    q = np.ma.array([0.6, 0.8, 0.0, 0.0], mask=[0, 1, 0, 0])
    for fn in (A.quat_to_rotvec, A.quat_to_dcm, A.quat_multiply):
        with pytest.raises(TypeError, match="q is a masked array: masks are not supported"):
            fn(q) if fn is not A.quat_multiply else fn([1.0, 0, 0, 0], q)
    with pytest.raises(TypeError, match="masked array"):
        A.quat_to_dcm(np.ma.array(np.tile([1.0, 0, 0, 0], (3, 1))))          # even with no mask set
    with pytest.raises(TypeError, match="masked array"):
        A.dcm_orthonormalize(np.ma.array(np.eye(3)))


@pytest.mark.parametrize("tol", [1e300, np.inf, np.nan, -1e-9, 1.0, 2])
def test_tol_out_of_range(tol):
    for fn, x in ((A.quat_to_dcm, [1.0, 0, 0, 0]), (A.dcm_to_quat, np.eye(3)),
                  (A.quat_rotate, np.tile([1.0, 0, 0, 0], (3, 1)))):
        args = (x, [1.0, 0, 0]) if fn is A.quat_rotate else (x,)
        with pytest.raises(ValueError, match=re.escape("tol must be finite with 0 <= tol < 1")):
            fn(*args, tol=tol)


@pytest.mark.parametrize("tol", ["1e-3", 1e-3j, True, np.bool_(True), [1e-3], np.array([1e-3])])
def test_tol_not_a_real_number(tol):
    with pytest.raises(TypeError, match="tol must be a real number"):
        A.quat_to_dcm([1.0, 0, 0, 0], tol=tol)


def test_tol_accepts_real_scalars():
    for tol in (0, 0.0, 1e-3, np.float32(1e-3), np.int64(0), np.array(0.5)):
        np.testing.assert_array_equal(A.quat_to_dcm([1.0, 0, 0, 0], tol=tol), np.eye(3))


def test_python_theta_beyond_float32_range():
    k32 = np.float32([0, 0, 1])
    for k in (k32, np.stack([k32] * 3)):
        with pytest.raises(ValueError, match=r"theta = 1e\+39 is beyond the float32 range .* float64"):
            A.axis_angle_to_dcm(k, 1e39)
        with pytest.raises(ValueError, match="theta must be finite"):
            A.axis_angle_to_dcm(k, float("inf"))
    assert A.axis_angle_to_dcm(k32, 1e38).dtype == np.float32                # in range: float32
    R = A.axis_angle_to_dcm(k32.astype(np.float64), 1e39)                    # float64 asked: fine
    assert R.dtype == np.float64 and np.all(np.isfinite(R))
    assert A.axis_angle_to_dcm(k32, np.float64(1e39)).dtype == np.float64    # a float64 array decides


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_non_finite_error_names_first_row(dtype):
    q = np.tile(np.array([1.0, 0, 0, 0], dtype), (1000, 1))
    q[137, 2] = np.nan
    q[500, 1] = np.inf
    for fn in (A.quat_to_dcm, A.quat_to_euler_zyx, A.quat_multiply):
        args = ([1.0, 0, 0, 0], q) if fn is A.quat_multiply else (q,)
        with pytest.raises(ValueError, match=re.escape("q must be finite, got [1.0, 0.0, nan, 0.0] at index (137,)")):
            fn(*args)
    q2 = np.tile(np.array([1.0, 0, 0, 0], dtype), (10, 100, 1))
    q2[1, 37, 0] = -np.inf
    with pytest.raises(ValueError, match=re.escape("at index (1, 37)")):
        A.quat_to_rotvec(q2)
    theta = np.zeros(1000, dtype)
    theta[137] = np.nan
    with pytest.raises(ValueError, match=re.escape("theta must be finite, got nan at index (137,)")):
        A.axis_angle_to_quat(np.array([0, 0, 1], dtype), theta)
    R = np.tile(np.eye(3, dtype=dtype), (1000, 1, 1))
    R[137, 2, 1] = np.nan
    for fn in (A.dcm_to_quat, A.dcm_orthonormalize):
        with pytest.raises(ValueError, match=re.escape("R must be finite, got [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], "
                                                       "[0.0, nan, 1.0]] at index (137,)")):
            fn(R)


# ---------------------------------------------------------------- item 8: unit-norm inputs
def _scipy_quat(q):
    return Rotation.from_quat(np.asarray(q, np.float64), scalar_first=True)


@pytest.mark.parametrize("dtype", [np.float64, np.float32])
def test_rounded_quaternions_are_accepted_and_normalised(dtype):
    """The issue's [0.7071, 0, 0, 0.7071] (||q| - 1| = 9.6e-6) and quaternions
    rounded to 3 decimals give the rotation of q / |q|, as scipy does."""
    eps = EPS[dtype]
    q = np.round(kinds.random_quats(200, seed=4), 3)
    q = np.concatenate([[[0.7071, 0, 0, 0.7071]], q]).astype(dtype)
    assert np.abs(np.linalg.norm(q.astype(np.float64), axis=1) - 1).max() > 1e-4
    v = kinds.rng(5).normal(size=(len(q), 3)).astype(dtype)
    R, vr = A.quat_to_dcm(q), A.quat_rotate(q, v)
    np.testing.assert_allclose(R, _scipy_quat(q).as_matrix(), rtol=0, atol=4 * eps)
    np.testing.assert_allclose(vr, _scipy_quat(q).apply(v), rtol=0, atol=8 * eps * np.abs(v).max())
    for i in (0, 17, 100):                                      # single rotations: the same answer
        np.testing.assert_allclose(A.quat_to_dcm(q[i]), R[i], rtol=0, atol=2 * eps)
        np.testing.assert_allclose(A.quat_rotate(q[i], v[i]), vr[i], rtol=0, atol=2 * eps * np.abs(v).max())
    np.testing.assert_allclose(A.quat_to_dcm(q[0]), [[0, -1, 0], [1, 0, 0], [0, 0, 1]], atol=2 * eps)


def test_rounded_axes_are_accepted_and_normalised():
    k = np.round(kinds.AXES[:6] + [0.1, -0.2, 0.05], 3)
    k = np.round(k / np.linalg.norm(k, axis=1, keepdims=True), 3)
    th = np.linspace(-3, 3, 6)
    r = Rotation.from_rotvec(k / np.linalg.norm(k, axis=1, keepdims=True) * th[:, None])
    np.testing.assert_allclose(A.axis_angle_to_dcm(k, th), r.as_matrix(), rtol=0, atol=4e-16 * 4)
    v = np.ones((6, 3))
    np.testing.assert_allclose(A.rodrigues_rotate(k, th, v), r.apply(v), rtol=0, atol=8e-16 * 4)
    np.testing.assert_allclose(A.axis_angle_to_quat(k[2], th[2]), r[2].as_quat(scalar_first=True) *
                               np.sign(r[2].as_quat(scalar_first=True)[0]), rtol=0, atol=4e-16)


def test_non_unit_quaternions_beyond_tol_are_rejected():
    with pytest.raises(ValueError, match=r"\|\|q\| - 1\| = 0.0101 > tol = 0.001 at index \(1,\); normalize it "
                                         r"first \(attitude\.quat_normalize\(q\)\) or pass a larger tol="):
        A.quat_to_dcm([[1.0, 0, 0, 0], [1.0101, 0, 0, 0.0]])
    with pytest.raises(ValueError, match=r"k / np.linalg.norm\(k, axis=-1, keepdims=True\)"):
        A.axis_angle_to_dcm([0, 0, 1.1], 0.3)
    q = [1.0101, 0, 0, 0.0]
    np.testing.assert_array_equal(A.quat_to_dcm(q, tol=0.02), np.eye(3))   # accepted, normalised
    with pytest.raises(ValueError, match="tol = 1e-08"):
        A.quat_to_dcm([1.0, 0, 0, 1e-3], tol=1e-8)


# ---------------------------------------------------------------- item 8: DCMs
def _rounded_dcms(n=500, decimals=4):
    R0 = Rotation.random(n, random_state=6).as_matrix()
    return R0, np.round(R0, decimals)


def _angle(Ra, Rb):
    return (Rotation.from_matrix(Ra).inv() * Rotation.from_matrix(Rb)).magnitude()


def test_rounded_dcm_is_rejected_with_a_pointer():
    """A DCM rounded to 4 decimals (||R^T R - I|| ~ 1e-4) is rejected by default:
    taken as it is, Shepperd's formula returns a non-unit quaternion (|q| - 1 up
    to ~4e-5) whose rotation is up to ~1e-4 rad from the nearest rotation, an error
    that depends on the formula, not the data.  dcm_orthonormalize is named."""
    R0, R4 = _rounded_dcms()
    with pytest.raises(ValueError, match=r"R is not orthonormal: .* > tol = 1e-06 at index \(0,\); use "
                                         r"attitude\.dcm_orthonormalize\(R\) for the nearest rotation, or pass tol="):
        A.dcm_to_quat(R4)
    with pytest.raises(ValueError, match=re.escape("attitude.dcm_orthonormalize(R)")):
        A.dcm_to_rpy(R4[3])
    as_is = A.dcm_to_quat(R4, tol=1e-3)
    assert np.abs(np.linalg.norm(as_is, axis=1) - 1).max() > 1e-5         # why it is not silently taken
    Q = A.dcm_orthonormalize(R4)
    q = A.dcm_to_quat(Q)                                                   # passes the default tol
    np.testing.assert_allclose(np.linalg.norm(q, axis=1), 1, rtol=0, atol=4 * EPS[np.float64])
    nearest = Rotation.from_matrix(R4)                                     # scipy: the nearest rotation
    assert (nearest.inv() * _scipy_quat(q)).magnitude().max() < 1e-14
    assert (nearest.inv() * _scipy_quat(as_is)).magnitude().max() > 1e-5
    assert _angle(Q, R0).max() < 2e-4                                      # what the rounding costs


def _polar_mpmath(R, dps=50, steps=60):
    """Orthogonal polar factor by Newton's iteration X <- (X + X^-T) / 2 at `dps` digits."""
    with mpmath.workdps(dps):
        X = mpmath.matrix(R.tolist())
        for _ in range(steps):
            Xn = (X + mpmath.inverse(X).T) / 2
            if mpmath.mnorm(Xn - X, 1) < mpmath.mpf(10) ** (-dps + 5):
                return Xn
            X = Xn
    raise RuntimeError("Newton polar iteration did not converge")


def _near_rotations():
    r = kinds.rng(7)
    R0 = Rotation.random(12, random_state=8).as_matrix()
    return np.concatenate([
        R0,                                                   # exact rotations: unchanged
        np.round(R0, 4), np.round(R0, 2),                     # rounded data
        R0 + r.normal(scale=1e-3, size=R0.shape),             # noisy
        R0 * 2.5, R0 @ np.diag([1.2, 0.9, 0.7]),              # scaled, stretched
        kinds.exact_quarter_turns()[:4],
    ])


def test_dcm_orthonormalize_against_50_digit_polar():
    R = _near_rotations()
    Q = A.dcm_orthonormalize(R)
    assert Q.shape == R.shape and Q.dtype == np.float64
    worst = 0.0
    for Ri, Qi in zip(R, Q):
        ref = _polar_mpmath(Ri)
        err = max(abs(ref[i, j] - Qi[i, j]) for i in range(3) for j in range(3))
        worst = max(worst, float(err) / EPS[np.float64])
    print(f"\n[dcm_orthonormalize] max error vs the 50-digit polar factor: {worst:.2f} eps")
    assert worst <= 2                                # measured 1.38 (the derived kernel; an SVD: 4.7)
    np.testing.assert_allclose(np.einsum("nji,njk->nik", Q, Q), np.broadcast_to(np.eye(3), Q.shape),
                               rtol=0, atol=4 * EPS[np.float64])
    np.testing.assert_allclose(np.linalg.det(Q), 1, rtol=0, atol=4 * EPS[np.float64])
    np.testing.assert_allclose(Q[:12], R[:12], rtol=0, atol=4 * EPS[np.float64])


def test_dcm_orthonormalize_against_scipy():
    R = _near_rotations()
    Q = A.dcm_orthonormalize(R)
    polar = np.array([scipy.linalg.polar(Ri)[0] for Ri in R])
    np.testing.assert_allclose(Q, polar, rtol=0, atol=8 * EPS[np.float64])      # scipy's SVD: 4.7 eps
    np.testing.assert_allclose(Q, Rotation.from_matrix(R).as_matrix(), rtol=0, atol=8 * EPS[np.float64])
    np.testing.assert_allclose(A.dcm_orthonormalize(R.transpose(0, 2, 1)), Q.transpose(0, 2, 1),
                               rtol=0, atol=2 * EPS[np.float64])


def test_dcm_orthonormalize_batching_dtype_and_errors():
    R = _near_rotations()[:12]
    Q = A.dcm_orthonormalize(R)
    np.testing.assert_array_equal(A.dcm_orthonormalize(R.reshape(3, 4, 3, 3)), Q.reshape(3, 4, 3, 3))
    np.testing.assert_array_equal(A.dcm_orthonormalize(R[5]), Q[5])
    q32 = A.dcm_orthonormalize(R.astype(np.float32))
    assert q32.dtype == np.float32
    np.testing.assert_allclose(q32, Q, rtol=0, atol=8 * EPS[np.float32])
    assert A.dcm_orthonormalize(np.eye(3, dtype=int).tolist()).dtype == np.float64
    assert A.dcm_orthonormalize(np.zeros((0, 3, 3))).shape == (0, 3, 3)
    bad = np.tile(np.eye(3), (4, 1, 1))
    bad[2] = np.diag([1.0, 1.0, -1.0])
    with pytest.raises(ValueError, match=re.escape("det R = -1 <= 0 at index (2,)")):
        A.dcm_orthonormalize(bad)
    with pytest.raises(ValueError, match=re.escape("det R = 0 <= 0")):
        A.dcm_orthonormalize(np.zeros((3, 3)))
    with pytest.raises(ValueError, match=re.escape("R must have shape (..., 3, 3), got (9,)")):
        A.dcm_orthonormalize(np.zeros(9))
    with pytest.raises(TypeError, match="R must be real numbers"):
        A.dcm_orthonormalize(np.eye(3) * 1j)
