"""The NumPy target: generated/python/attitude/{__init__,_numpy}.py.

Values of every function against the closed forms: tests/test_accuracy.py.
Here what is specific to NumPy:
* against scipy.spatial.transform.Rotation for every conversion it has
  (random and edge inputs: tiny rotation vectors down to 0 and 1e-300, near
  and at pi, quarter turns, at and within 1e-15..1e-3 of gimbal lock in all
  12 sequences), the rpy / att orderings spelled out by hand;
* batching (two leading dimensions, broadcasting, empty batches), dtype policy
  (float32 in -> float32 out, for every function), the float32 switch points,
  error messages (shape, type, non-finite, zero quaternion, reflection,
  non-orthonormal);
* no floating-point exceptions on the edge sets of derive/kinds.py, with
  unsafe and safe rows mixed in one batch (np.errstate raise; warnings are
  errors in this file);
* round trips with hypothesis; the generated files are what the emitter
  writes (byte-for-byte).
"""
import re
import warnings
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st
from scipy.spatial.transform import Rotation

import attitude as A
from derive.emit_numpy import RUNTIME_ONLY
from derive.registry import Kind
from derive import kinds
from derive.euler import SEQUENCES, is_proper

pytestmark = pytest.mark.filterwarnings("error")

GENERATED = Path(__file__).resolve().parents[1] / "generated" / "python" / "attitude"
EPS = kinds.EPS
DTYPE = kinds.DTYPE


# ---------------------------------------------------------------- inputs
def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def _quats(seq=None):
    """Unit quaternions: random, from tiny and near-pi rotation vectors, quarter
    turns, w < 0, and (for an Euler sequence) at and near its gimbal lock."""
    parts = [kinds.random_quats(24, seed=1),
             kinds.rotvec_quat(kinds.rotvecs_small()),
             kinds.rotvec_quat(kinds.rotvecs_near_pi()),
             Rotation.from_matrix(kinds.exact_quarter_turns()).as_quat(scalar_first=True),
             -kinds.random_quats(6, seed=2)]
    if seq:
        parts.append(Rotation.from_euler(seq.upper(), kinds.lock_angles(seq)).as_quat(scalar_first=True))
    return np.concatenate(parts)


def _dcms(seq=None):
    q = _quats(seq)
    return np.concatenate([Rotation.from_quat(q, scalar_first=True).as_matrix(), kinds.exact_quarter_turns()])


def _rotvecs():
    r = kinds.rng(3)
    rand = _unit(r.normal(size=(24, 3))) * r.uniform(0, np.pi, (24, 1))
    return np.concatenate([rand, kinds.rotvecs_small(), kinds.rotvecs_near_pi(), -kinds.rotvecs_near_pi()[::5]])


def _angles(seq):
    wide = kinds.rng(4).uniform(-7, 7, (12, 3))          # forward functions accept any angles
    return np.concatenate([kinds.random_angles(seq, 24, seed=5), kinds.lock_angles(seq), wide])


def _call(k, arrays):
    fn = getattr(A, k.name)
    return np.asarray(fn(*arrays))


def test_every_kernel_is_exported(registry):
    names = registry.names()
    assert sorted(A.__all__) == A.__all__ == sorted([*names, *RUNTIME_ONLY])
    for n in names:
        assert callable(getattr(A, n)), n


# ---------------------------------------------------------------- scipy
SCIPY_TOL = 8 * EPS["f64"]        # scipy's own rounding is a few eps; mpmath bounds are the tight ones


def _scipy(f, *a, **kw):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")      # scipy's gimbal-lock warning
        return f(*a, **kw)


def _rot_q(q):
    return Rotation.from_quat(q, scalar_first=True)


def _angle_between(r1, r2):
    return (r1.inv() * r2).magnitude()


def _assert_same_rotation(r1, r2, tol=1e-14):
    assert np.max(_angle_between(r1, r2)) < tol


def _assert_quat_close(q1, q2, tol=1e-15):
    d = np.minimum(np.abs(q1 - q2).max(axis=-1), np.abs(q1 + q2).max(axis=-1))
    assert d.max() < tol, d.max()


def test_scipy_quaternion_dcm():
    q = _quats()
    R = A.quat_to_dcm(q)
    np.testing.assert_allclose(R, _rot_q(q).as_matrix(), rtol=0, atol=SCIPY_TOL)
    R = np.concatenate([R, kinds.exact_quarter_turns()])
    _assert_quat_close(A.dcm_to_quat(R), Rotation.from_matrix(R).as_quat(scalar_first=True), SCIPY_TOL)
    assert np.all(A.dcm_to_quat(R)[:, 0] >= 0)


def test_scipy_quaternion_algebra():
    p, q = _quats(), np.roll(_quats(), 3, axis=0)
    _assert_quat_close(A.quat_multiply(p, q), (_rot_q(p) * _rot_q(q)).as_quat(scalar_first=True), SCIPY_TOL)
    _assert_quat_close(A.quat_conjugate(q), _rot_q(q).inv().as_quat(scalar_first=True), SCIPY_TOL)
    v = kinds.rng(8).normal(size=(len(q), 3))
    np.testing.assert_allclose(A.quat_rotate(q, v), _rot_q(q).apply(v), rtol=0, atol=2e-15 * np.abs(v).max())
    raw = q * 3.5
    _assert_quat_close(A.quat_normalize(raw), _rot_q(raw).as_quat(scalar_first=True), SCIPY_TOL)


def test_scipy_axis_angle():
    k = kinds.AXES[np.arange(30) % 6]
    th = kinds.rng(9).uniform(-2 * np.pi, 2 * np.pi, 30)
    th[:4] = [0.0, 1e-300, np.pi, -np.pi]
    r = Rotation.from_rotvec(k * th[:, None])
    np.testing.assert_allclose(A.axis_angle_to_dcm(k, th), r.as_matrix(), rtol=0, atol=1e-15)
    _assert_quat_close(A.axis_angle_to_quat(k, th), r.as_quat(scalar_first=True), 1e-15)
    v = kinds.rng(10).normal(size=(30, 3))
    np.testing.assert_allclose(A.rodrigues_rotate(k, th, v), r.apply(v), rtol=0, atol=4e-15)


def test_scipy_rotation_vectors():
    phi = _rotvecs()
    r = Rotation.from_rotvec(phi)
    _assert_quat_close(A.rotvec_to_quat(phi), r.as_quat(scalar_first=True), 1e-15)
    np.testing.assert_allclose(A.rotvec_to_dcm(phi), r.as_matrix(), rtol=0, atol=1e-15)
    q = _quats()
    got = A.quat_to_rotvec(q)
    assert np.all(np.linalg.norm(got, axis=1) <= np.pi)
    _assert_same_rotation(Rotation.from_rotvec(got), _rot_q(q), 1e-15)
    exp = _rot_q(q).as_rotvec()
    inside = np.linalg.norm(exp, axis=1) < np.pi - 1e-6       # unambiguous: plain values
    np.testing.assert_allclose(got[inside], exp[inside], rtol=4e-15, atol=1e-300)
    R = _dcms()
    _assert_same_rotation(Rotation.from_rotvec(A.dcm_to_rotvec(R)), Rotation.from_matrix(R), 2e-15)
    small = kinds.rotvecs_small()
    np.testing.assert_allclose(A.quat_to_rotvec(kinds.rotvec_quat(small)), small, rtol=4e-16, atol=0)
    np.testing.assert_array_equal(A.rotvec_to_dcm_small(small[:1]), np.eye(3)[None])


@pytest.mark.parametrize("seq", SEQUENCES)
def test_scipy_euler(seq):
    S = seq.upper()
    ang = _angles(seq)
    r = Rotation.from_euler(S, ang)
    np.testing.assert_allclose(getattr(A, f"euler_{seq}_to_dcm")(ang), r.as_matrix(), rtol=0, atol=2e-15)
    _assert_quat_close(getattr(A, f"euler_{seq}_to_quat")(ang), r.as_quat(scalar_first=True), 2e-15)
    q, R = _quats(seq), _dcms(seq)
    for name, x, rx in ((f"quat_to_euler_{seq}", q, _rot_q(q)), (f"dcm_to_euler_{seq}", R, Rotation.from_matrix(R))):
        got = getattr(A, name)(x)
        _assert_same_rotation(Rotation.from_euler(S, got), rx, 4e-15)
        lo, hi = (0, np.pi) if is_proper(seq) else (-np.pi / 2, np.pi / 2)
        assert np.all((got[:, 1] >= lo) & (got[:, 1] <= hi))
        assert np.all((got[:, [0, 2]] > -np.pi) & (got[:, [0, 2]] <= np.pi))
        exp = _scipy(rx.as_euler, S)
        mid = exp[:, 1] if is_proper(seq) else np.abs(exp[:, 1]) - np.pi / 2
        away = np.minimum(np.abs(mid), np.abs(exp[:, 1] - np.pi) if is_proper(seq) else np.inf) > 1e-3
        d = np.abs((got - exp + np.pi) % (2 * np.pi) - np.pi)
        assert d[away].max() < 1e-13
    # at exact lock (exactly representable quarter-turn middle angles) the third angle is 0
    lock = np.array([[0.3, np.pi if is_proper(seq) else np.pi / 2, 0.0]])
    got = getattr(A, f"quat_to_euler_{seq}")(Rotation.from_euler(S, lock).as_quat(scalar_first=True))
    assert got[0, 2] == 0.0


def test_scipy_rpy_att():
    rpy = kinds.random_angles("zyx", 20)[:, ::-1]
    r = Rotation.from_euler("ZYX", rpy[:, ::-1])
    np.testing.assert_allclose(A.rpy_to_dcm(rpy), r.as_matrix(), rtol=0, atol=2e-15)
    _assert_quat_close(A.rpy_to_quat(rpy), r.as_quat(scalar_first=True), 2e-15)
    np.testing.assert_allclose(A.quat_to_rpy(r.as_quat(scalar_first=True)), rpy, rtol=0, atol=1e-14)
    np.testing.assert_allclose(A.dcm_to_rpy(r.as_matrix()), rpy, rtol=0, atol=1e-14)
    zxy = kinds.random_angles("zxy", 20)
    att = zxy[:, [1, 2, 0]]                       # [pitch, roll, yaw]
    r = Rotation.from_euler("ZXY", zxy)
    np.testing.assert_allclose(A.att_to_dcm(att), r.as_matrix(), rtol=0, atol=2e-15)
    np.testing.assert_allclose(A.dcm_to_att(r.as_matrix()), att, rtol=0, atol=1e-14)
    # the conventions document's example: rpy [0.5, 0.5, 0] is att [0.434256, 0.556806, -0.256158]
    np.testing.assert_allclose(A.dcm_to_att(A.rpy_to_dcm([0.5, 0.5, 0.0])), [0.434256, 0.556806, -0.256158], atol=1e-6)


# ---------------------------------------------------------------- batching and dtypes
def test_batched_two_leading_dims(registry):
    for k in registry:
        arrays = [a[:6] for a in kinds.kernel_inputs(k)]
        flat = _call(k, arrays)
        shaped = _call(k, [a.reshape(2, 3, *a.shape[1:]) for a in arrays])
        assert shaped.shape == (2, 3, *k.outputs[0].shape), k.name
        np.testing.assert_allclose(shaped.reshape(flat.shape), flat, rtol=0, atol=1e-15, err_msg=k.name)
        single = np.array([_call(k, [a[i] for a in arrays]) for i in range(6)])
        assert single.shape == flat.shape
        np.testing.assert_allclose(single, flat, rtol=4e-16, atol=4e-16, err_msg=k.name)


def test_broadcasting_and_empty():
    p, q = kinds.random_quats(2, 1)[:, None, :], kinds.random_quats(3, 2)
    r = A.quat_multiply(p, q)
    assert r.shape == (2, 3, 4)
    np.testing.assert_allclose(r[1, 2], A.quat_multiply(p[1, 0], q[2]), atol=1e-16)
    k = kinds.AXES[:5]
    assert A.axis_angle_to_dcm(k, np.linspace(0, 1, 5)).shape == (5, 3, 3)
    assert A.axis_angle_to_dcm(k[0], np.linspace(0, 1, 7)).shape == (7, 3, 3)
    assert A.axis_angle_to_dcm(k, 0.5).shape == (5, 3, 3)
    assert A.rodrigues_rotate(k[0], 0.5, [1.0, 2.0, 3.0]).shape == (3,)
    with pytest.raises(ValueError, match=r"do not broadcast: k \(2, 3\), theta \(3,\)"):
        A.axis_angle_to_dcm(k[:2], np.zeros(3))
    assert A.quat_to_dcm(np.zeros((0, 4))).shape == (0, 3, 3)
    assert A.dcm_to_euler_zyx(np.zeros((2, 0, 3, 3))).shape == (2, 0, 3)
    assert A.quat_to_dcm(np.array([[1.0, 0, 0, 0]])).shape == (1, 3, 3)
    assert A.quat_to_dcm([1, 0, 0, 0]).shape == (3, 3)


def test_dtype_policy(registry):
    for k in registry:
        arrays = [a[:3] for a in kinds.kernel_inputs(k)]
        assert _call(k, [a.astype(np.float32) for a in arrays]).dtype == np.float32, k.name
        assert _call(k, [a[0].astype(np.float32) for a in arrays]).dtype == np.float32, k.name
        assert _call(k, arrays).dtype == np.float64, k.name
        assert _call(k, [a[0].tolist() for a in arrays]).dtype == np.float64, k.name
        if len(arrays) > 1:       # mixed float32 / float64 -> float64
            mixed = [a.astype(np.float32) if i == 0 else a for i, a in enumerate(arrays)]
            assert _call(k, mixed).dtype == np.float64, k.name
    assert A.quat_to_dcm([1, 0, 0, 0]).dtype == np.float64                 # ints
    assert A.quat_to_dcm(np.array([1, 0, 0, 0], np.int32)).dtype == np.float64
    k32 = np.array([0, 0, 1], np.float32)
    assert A.axis_angle_to_dcm(k32, 0.5).dtype == np.float32                # Python scalar: weak
    assert A.axis_angle_to_dcm(k32, np.float64(0.5)).dtype == np.float64


def test_float32_all_the_way(registry):
    """The flat float32 implementations return float32 arrays (no float64
    constant upcasts an intermediate: the public wrapper could not hide it,
    it stacks with casting='no')."""
    from attitude import _numpy as N
    for k in registry:
        cols = [c for a in kinds.kernel_inputs(k) for c in np.reshape(a[:5].astype(np.float32), (5, -1)).T]
        outs = getattr(N, f"_{k.name}_f32")(*cols)
        assert all(o.dtype == np.float32 and o.shape == (5,) for o in outs), k.name


class _Recorder:
    """A module (numpy or math) with its sin and cos calls recorded in `calls`."""

    def __init__(self, module, calls):
        self.module, self.calls = module, calls

    def __getattr__(self, name):
        fn = getattr(self.module, name)
        if name not in ("sin", "cos"):
            return fn
        return lambda *a, **kw: self.calls.append(name) or fn(*a, **kw)


@pytest.mark.parametrize("prec, taylor", [("f32", True), ("f64", False)])
def test_float32_uses_float32_switch_points(monkeypatch, prec, taylor):
    """|phi|^2 = 0.01 lies below the float32 switch point (0.111) and above the
    float64 one (1.36e-4): float32 takes the Taylor arm (no sin/cos call),
    float64 the closed form; observed, not inferred from the accuracy (both
    arms meet it); batched and single calls alike."""
    import math
    from attitude import _numpy as N
    phi = np.array([0.1, 0.0, 0.0], DTYPE[prec])
    exp = [np.cos(0.05), np.sin(0.05), 0, 0]
    for x in (phi, np.stack([phi, phi])):
        calls = []
        with monkeypatch.context() as m:
            m.setattr(N, "np", _Recorder(np, calls))
            m.setattr(N, "math", _Recorder(math, calls))
            got = np.reshape(N.rotvec_to_quat(x), (-1, 4))
        assert (calls == []) == taylor, (prec, x.shape, calls)
        np.testing.assert_allclose(got[0], exp, rtol=0, atol=2 * EPS[prec])


# ---------------------------------------------------------------- errors
def test_shape_errors():
    with pytest.raises(ValueError, match=re.escape("q must have shape (..., 4), got (3,)")):
        A.quat_to_dcm(np.zeros(3))
    with pytest.raises(ValueError, match=re.escape("R must have shape (..., 3, 3), got (4, 4)")):
        A.dcm_to_quat(np.eye(4))
    with pytest.raises(ValueError, match=re.escape("R must have shape (..., 3, 3), got (9,)")):
        A.dcm_to_euler_zyx(np.zeros(9))
    with pytest.raises(ValueError, match=re.escape("phi must have shape (..., 3), got (2, 4)")):
        A.rotvec_to_quat(np.zeros((2, 4)))
    with pytest.raises(ValueError, match=re.escape("v must have shape (..., 3), got ()")):
        A.skew(1.0)


def test_type_errors():
    for bad in ("abcd", [1j, 0, 0, 0], None, [True, False, False, False], {"w": 1}):
        with pytest.raises(TypeError, match="q must be real numbers"):
            A.quat_to_dcm(bad)
    with pytest.raises(TypeError, match="theta must be real numbers"):
        A.axis_angle_to_dcm([0, 0, 1], "x")


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite(bad):
    q = np.array([1.0, 0, 0, bad])
    for x in (q, q.astype(np.float32), np.stack([[1.0, 0, 0, 0], q])):
        with pytest.raises(ValueError, match="q must be finite"):
            A.quat_to_dcm(x)
    with pytest.raises(ValueError, match="theta must be finite"):
        A.axis_angle_to_dcm([0.0, 0.0, 1.0], bad)
    with pytest.raises(ValueError, match="R must be finite"):
        A.dcm_to_quat(np.full((3, 3), bad))


NONZERO_DOMAIN = {"quat_normalize", "quat_to_rotvec", "quat_to_rpy", *(f"quat_to_euler_{s}" for s in SEQUENCES)}


def test_zero_quaternion(registry):
    zero = np.zeros(4)
    quat_in = [k for k in registry if [a.shape for a in k.inputs] == [(4,)]]
    assert NONZERO_DOMAIN <= {k.name for k in quat_in}
    for k in quat_in:
        fn = getattr(A, k.name)
        if k.name in NONZERO_DOMAIN or k.jacobian_of and k.jacobian_of[0] in NONZERO_DOMAIN:
            for x in (zero, zero.astype(np.float32), np.stack([[1.0, 0, 0, 0], zero])):
                with pytest.raises(ValueError, match=r"q must be a non-zero quaternion \(domain q != 0\)"):
                    fn(x)
        elif "q" in k.domain.unit_names:
            with pytest.raises(ValueError, match=r"q must have unit norm"):
                fn(zero)
        else:
            assert np.all(np.isfinite(fn(zero))), k.name           # domain "all q"
    batch = np.tile([1.0, 0, 0, 0], (2, 3, 1))
    batch[1, 2] = 0
    with pytest.raises(ValueError, match=re.escape("at index (1, 2)")):
        A.quat_to_euler_zyx(batch)


DCM_IN = {"dcm_to_quat", "dcm_to_rotvec", "dcm_to_rpy", "dcm_to_att", *(f"dcm_to_euler_{s}" for s in SEQUENCES)}


def test_rotation_checks(registry):
    assert DCM_IN == {k.name for k in registry if [a.kind for a in k.inputs] == [Kind.ROTATION] and not k.jacobian_of}
    refl = np.diag([1.0, 1.0, -1.0])
    scaled = np.eye(3) * 1.001
    for name in sorted(DCM_IN):
        fn = getattr(A, name)
        for R in (refl, refl.astype(np.float32), np.stack([np.eye(3), refl])):
            with pytest.raises(ValueError, match=r"R is not a proper rotation .*det R = -1 <= 0"):
                fn(R)
        with pytest.raises(ValueError, match=r"det R = 0 <= 0"):
            fn(np.zeros((3, 3)))
        with pytest.raises(ValueError, match=re.escape("||R^T R - I|| = 0.00347 > tol = 1e-06")):
            fn(scaled)
        assert np.all(np.isfinite(fn(scaled, tol=1e-2)))
        fn(np.eye(3) * (1 + 1e-8))                                  # inside the default tol
        fn((np.eye(3) * (1 + 1e-5)).astype(np.float32))             # float32 default 1e-4
        with pytest.raises(ValueError, match="> tol = 1e-06"):
            fn((np.eye(3) * (1 + 1e-5)).astype(np.float32), tol=1e-6)
    batch = np.tile(np.eye(3), (2, 2, 1, 1))
    batch[1, 0] *= 1.1
    with pytest.raises(ValueError, match=re.escape("at index (1, 0)")):
        A.dcm_to_quat(batch)
    with pytest.raises(ValueError, match=re.escape("tol must be finite with 0 <= tol < 1")):
        A.dcm_to_quat(np.eye(3), tol=-1.0)


# ---------------------------------------------------------------- floating-point safety
def _edge_batches(k, prec):
    """All edge inputs of k in one batch (unsafe and safe rows together) and a
    few single rows."""
    arrays = kinds.kernel_inputs(k, precision=prec)
    yield arrays
    for i in range(0, len(arrays[0]), 11):
        yield [a[i] for a in arrays]


def test_no_floating_point_exceptions(registry):
    """Every arm runs only on its own rows: no division by zero, invalid
    operation or overflow anywhere; no underflow either (all='raise') unless an
    input is so small that its products legitimately underflow (|phi| = 1e-300;
    float32 DCMs of 1e-15 rotations)."""
    for k in registry:
        if k.jacobian_of and (k.nan_at or any(k.domain.any_scale(a.name) for a in k.inputs)):
            continue    # by design: 0/0 at gimbal lock; any-scale inputs below SQ_LO (derive/jacobian.py)
        for prec in ("f64", "f32"):
            for arrays in _edge_batches(k, prec):
                arrays = [np.asarray(a, DTYPE[prec]) for a in arrays]
                with np.errstate(all="raise", under="ignore"):
                    out = _call(k, arrays)
                assert np.all(np.isfinite(out)) or k.nan_at, k.name  # NaN at lock (Kernel.nan_at)
                fi = np.finfo(DTYPE[prec])      # products of two such inputs may underflow
                tiny = any(np.any((a != 0) & (np.abs(a) < np.sqrt(fi.tiny) / fi.eps)) for a in arrays)
                if not tiny:
                    with np.errstate(all="raise"):
                        _call(k, arrays)


# ---------------------------------------------------------------- round trips
unit = st.floats(-1, 1, allow_nan=False)
quats = st.tuples(unit, unit, unit, unit).filter(lambda q: sum(x * x for x in q) > 0.01)
SETTINGS = settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(st.lists(quats, min_size=1, max_size=5))
def test_roundtrip_quat_dcm(qs):
    q = _unit(np.array(qs))
    q2 = A.dcm_to_quat(A.quat_to_dcm(q))
    _assert_quat_close(q2, q, 8 * EPS["f64"])
    q1 = A.dcm_to_quat(A.quat_to_dcm(q[0]))
    _assert_quat_close(q1, q[0], 8 * EPS["f64"])


@SETTINGS
@given(st.sampled_from(SEQUENCES), st.floats(-np.pi, np.pi), st.floats(0, 1), st.floats(-np.pi, np.pi),
       st.booleans())
def test_roundtrip_euler(seq, a1, t, a3, batch):
    margin = 1e-3                                   # away from gimbal lock
    lo, hi = (0, np.pi) if is_proper(seq) else (-np.pi / 2, np.pi / 2)
    a2 = lo + margin + t * (hi - lo - 2 * margin)
    ang = np.array([a1, a2, a3])
    x = np.stack([ang, ang]) if batch else ang
    got = np.reshape(getattr(A, f"dcm_to_euler_{seq}")(getattr(A, f"euler_{seq}_to_dcm")(x)), (-1, 3))
    d = np.abs((got - ang + np.pi) % (2 * np.pi) - np.pi)
    assert d.max() < 16 * EPS["f64"] / margin


@SETTINGS
@given(st.tuples(unit, unit, unit).filter(lambda v: sum(x * x for x in v) > 0.01),
       st.one_of(st.just(0.0), st.floats(1e-300, np.pi - 1e-6)))
def test_roundtrip_rotvec(axis, angle):
    phi = _unit(np.array(axis)) * angle
    for x in (phi, np.stack([phi, phi])):
        got = A.quat_to_rotvec(A.rotvec_to_quat(x))
        np.testing.assert_allclose(got, x, rtol=0, atol=8 * EPS["f64"] * angle)


# ---------------------------------------------------------------- generated files
def test_generated_files_are_emitter_output(registry, tmp_path):
    from derive import emit_numpy
    emit_numpy.emit(registry, tmp_path)
    assert set(emit_numpy.render(registry)) <= {p.name for p in GENERATED.glob("*.py")}
    for name in emit_numpy.render(registry):
        new = (tmp_path / "python" / "attitude" / name).read_text()
        assert (GENERATED / name).read_text() == new, f"generated/python/attitude/{name} is stale"
    src = (tmp_path / "python" / "attitude" / "_numpy.py").read_text()
    assert "**" not in src.split("# ---------------------------------------------------------------- kernels")[1]


def test_docstrings(registry):
    for k in registry:
        doc = " ".join(getattr(A, k.name).__doc__.split())      # wrapped: compare words
        assert doc.startswith(" ".join(k.doc.split())), k.name
        for part in (k.convention, k.seed_eq, "Parameters", "Returns", *(a.name for a in k.inputs + k.outputs)):
            assert part in doc, (k.name, part)
        assert f"Domain: {k.domain.text}" in doc
    assert "tol : float" in A.dcm_to_quat.__doc__
    assert "Hamilton" in A.__doc__


def test_unit_norm_inputs_are_checked_to_tol():
    """Functions whose domain is |q| = 1 / |k| = 1 reject other norms (no silent
    non-orthogonal DCM), point at the offending row, and accept within tol."""
    with pytest.raises(ValueError, match=r"q must have unit norm .*\|\|q\| - 1\| = 0.00499 > tol = 0.001"):
        A.quat_to_dcm([1.0, 0.0, 0.0, 0.1])
    batch = np.array([[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, 0.5, 0]])
    with pytest.raises(ValueError, match=r"at index \(2,\)"):
        A.quat_rotate(batch, np.ones(3))
    with pytest.raises(ValueError, match=r"k must have unit norm"):
        A.rodrigues_rotate([0.0, 0.0, 2.0], 1.0, [1.0, 0.0, 0.0])
    q = np.array([1.0, 0, 0, 1e-4])                      # |q| - 1 = 5e-9
    np.testing.assert_allclose(A.quat_to_dcm(q, tol=1e-8)[0, 0], 1 - 2e-8, rtol=1e-12)
    q32 = (q / np.linalg.norm(q)).astype(np.float32)
    assert A.quat_to_dcm(np.stack([q32] * 3)).dtype == np.float32   # float32 rounding is within 1e-4
    A.quat_multiply([2.0, 0, 0, 0], [1.0, 0, 0, 0])                # |q| is free for the product
