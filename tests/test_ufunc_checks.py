"""The extension's fused checks decide exactly as the NumPy package at the
tolerance boundaries: unit norm (1 -+ tol)^2 and ||R^T R - I||^2 <= tol^2,
in float64 and float32 (the bounds are rounded to the precision once per
loop, bench/ufunc_bound.py's C floor and the per-row rounding before it must
agree), and the C floor harness of the benchmark computes what the gufunc
computes (it times the extension's own loop and the bare kernel).

Compared with the NumPy package's batch path, which computes |x|^2 in the
input's precision as the C does (its single-row path decides as its batch:
tests/test_numpy_single_row.py)."""
import numpy as np
import pytest

from attitude import _numpy
from test_ufunc import ext  # noqa: F401  (session fixture: the built extension)

DT = {"f64": np.float64, "f32": np.float32}


def _accepts_numpy(name, x):
    """The NumPy package's batch path (two rows; a single row takes its scalar path)."""
    try:
        getattr(_numpy, name)(np.stack([x, x]))
        return True
    except ValueError:
        return False


def _accepts_gufunc(ext, name, x):
    try:
        getattr(ext, name)(x)
        return True
    except ext.DomainError:
        return False


def _around(v, dt, k=12):
    """k floats of dt either side of v (and v rounded to dt)."""
    x = np.array([dt(v)])
    lo, hi = [x], [x]
    for _ in range(k):
        lo.append(np.nextafter(lo[-1], dt(-np.inf)))
        hi.append(np.nextafter(hi[-1], dt(np.inf)))
    return np.concatenate(lo[::-1] + hi[1:])


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_unit_norm_boundary_decided_as_numpy(ext, prec):  # noqa: F811
    dt, tol = DT[prec], _numpy._UNIT_TOL
    seen = set()
    for edge in (1 - tol, 1 + tol):
        for s in _around(edge, dt):
            q = np.array([s, 0, 0, 0], dt)
            got, want = _accepts_gufunc(ext, "quat_to_dcm", q), _accepts_numpy("quat_to_dcm", q)
            assert got == want, (prec, float(s))
            seen.add(want)
    assert seen == {True, False}          # the sweep crosses both bounds


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_rotation_boundary_decided_as_numpy(ext, prec):  # noqa: F811
    dt = DT[prec]
    tol = _numpy._ROTATION_TOL[np.dtype(dt)]
    seen = set()
    # diag(s, 1, 1): ||R^T R - I||_F^2 = (s^2 - 1)^2, at the bound for s^2 = 1 + tol
    for s in _around(np.sqrt(1 + tol), dt, k=40):
        r = np.diag([s, 1, 1]).astype(dt)
        got, want = _accepts_gufunc(ext, "dcm_to_quat", r), _accepts_numpy("dcm_to_quat", r)
        assert got == want, (prec, float(s))
        seen.add(want)
    assert seen == {True, False}


def test_bench_floor_harness_computes_the_gufunc(ext):  # noqa: F811
    import ctypes
    from attitude._compiled import SIGNATURES
    from bench import ufunc_bound
    lib = ufunc_bound.build(["quat_multiply"], SIGNATURES)
    if lib is None:
        pytest.skip("no C compiler")
    rng = np.random.default_rng(4)
    p, q = (rng.normal(size=(50, 4)) for _ in range(2))
    p /= np.linalg.norm(p, axis=1, keepdims=True)
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    for bare in (0, 1):
        y = np.zeros((50, 4))
        ptrs = [ctypes.c_void_p(a.ctypes.data) for a in (p, q, y)]
        lib.bound_quat_multiply_f64(ctypes.c_int(bare), ctypes.c_int(1), ctypes.c_ssize_t(50), *ptrs)
        np.testing.assert_array_equal(y, ext.quat_multiply(p, q))
