"""One answer per input (issue 9 item 3): a single rotation, a batch and the C
function of the same precision take the same branches and agree to a few ulp,
and returned angles lie in their documented ranges *as rounded* to the output
precision: first/third angle in (-fl(pi), fl(pi)], middle in [-fl(pi/2),
fl(pi/2)] (Tait-Bryan) or [0, fl(pi)] (proper), fl = round to nearest in that
precision (fl32(pi) = 3.1415927 > pi, so -3.1415927 is out of range in float32).

Inputs: the edge and random sets of derive/kinds.py, the issue's
quaternion, quaternions whose first angle is within 1e-12 of +-pi, and the
PX4-style Euler -> DCM -> Euler round trip at pitch +-90 deg in float32."""

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import attitude as A
import attitude.casadi as C
from derive import kinds
from c_harness import CFunction
from derive.euler import SEQUENCES, is_proper
from derive.registry import Kind

pytestmark = pytest.mark.filterwarnings("error")

DTYPE = {"f64": np.float64, "f32": np.float32}
EPS = {"f64": 2.0 ** -52, "f32": 2.0 ** -23}
AGREE_EPS = 4                 # |a - b| <= 4 eps max(1, |a|), compared directly (no mod 2 pi)
ISSUE_Q = [-0.51711505651474, -5.3324488244075804e-14, 0.855915904045105, 1.8868805443886943e-13]


def _three_ways(clib, k, prec, arrays):
    """(single-rotation calls, one batch call, C calls), each (n, output size)."""
    arrays = [np.asarray(a, DTYPE[prec]) for a in arrays]
    n, fn = len(arrays[0]), getattr(A, k.name)
    batch = np.asarray(fn(*arrays)).reshape(n, -1)
    single = np.array([np.asarray(fn(*[a[i] for a in arrays])).ravel() for i in range(n)])
    c = CFunction(clib, k, prec)
    cout = np.array([c(*[a[i] for a in arrays])[k.outputs[0].name] for i in range(n)])
    return single, batch, cout


def _ulps(a, b, prec, gain=1):
    """gain (per row): a scalar input multiplying an angle (slerp's t) multiplies
    a 1-ulp difference of that angle (libm sin/cos/atan2 differ by an ulp)."""
    if not np.array_equal(np.isnan(a), np.isnan(b)):
        return np.inf                       # NaN in one answer only (np.max would hide it)
    d = np.where(np.isnan(a), 0, np.abs(a - b) / np.maximum(1, np.abs(a)) / gain)
    return float(np.max(d, initial=0)) / EPS[prec]


def _gain(k, arrays):
    """Per row: max(1, |t|) for kernels with a scalar multiplier input (slerp's t);
    for the Euler-rate inverses max(1, |omega| / distance to lock): their terms
    are omega / cos(middle) (Tait-Bryan; sin for proper sequences), which cancel,
    so a 1-ulp difference of sin / cos (NumPy's SIMD loops against libm) becomes
    that many ulp of the result."""
    n = len(arrays[0])
    gain = np.ones((n, 1))
    for a, arg in zip(arrays, k.inputs):
        if arg.kind is Kind.SCALAR:
            gain = np.maximum(gain, np.abs(np.asarray(a, float))[:, None])
    if k.nan_at and any(arg.kind is Kind.EULER for arg in k.inputs) and len(k.inputs) == 2:
        angles, omega = (np.reshape(np.asarray(a, float), (n, 3)) for a in arrays)
        arg = k.inputs[0]
        mid = angles[:, list(arg.order or (0, 1, 2)).index(1)]
        dist = np.abs(np.sin(mid) if is_proper(arg.sequence) else np.cos(mid))
        with np.errstate(divide="ignore"):
            gain = np.maximum(gain, (np.abs(omega).max(axis=1) / dist)[:, None])
    return gain


def _ranges(arg, prec):
    """(lo, hi, lo_open) per angle in sequence order, as rounded to `prec`."""
    fl = DTYPE[prec]
    pi, half = fl(np.pi), fl(np.pi / 2)
    outer = (-pi, pi, True)
    mid = (fl(0), pi, False) if is_proper(arg.sequence) else (-half, half, False)
    return outer, mid, outer


def _assert_in_range(arg, prec, out):
    """Angles of the Euler output `arg` (stored in arg.storage order) in range."""
    a = np.asarray(out).reshape(-1, 3)[:, np.argsort(arg.storage)]
    for j, (lo, hi, lo_open) in enumerate(_ranges(arg, prec)):
        above = a[:, j] > lo if lo_open else a[:, j] >= lo
        bad = ~(above & (a[:, j] <= hi))
        assert not bad.any(), (arg.name, prec, j, a[bad][:3].tolist())


def _near_wrap_quats(seq, n=64):
    """Unit quaternions whose first angle is within 1e-12 of +-pi."""
    r = kinds.rng(11)
    ang = np.column_stack([np.pi * np.sign(r.uniform(-1, 1, n)) + r.uniform(-1e-12, 1e-12, n),
                           r.uniform(0.1, 1.4, n) if not is_proper(seq) else r.uniform(0.2, 2.9, n),
                           r.uniform(-3, 3, n)])
    return Rotation.from_euler(seq.upper(), ang).as_quat(scalar_first=True)


def test_issue_quaternion_float32(clib, registry):
    """The issue's float32 quaternion: single, batch and C all return +fl32(pi)."""
    q = np.float32(ISSUE_Q)
    k = registry["quat_to_euler_zyx"]
    single, batch, c = _three_ways(clib, k, "f32", [np.stack([q, q])])
    assert single[0, 0] == batch[0, 0] == c[0, 0] == np.float32(np.pi), (single[0], batch[0], c[0])
    assert A.quat_to_euler_zyx(q)[0] == np.float32(np.pi)


PX4_ROLL, PX4_YAW = (-120, -60, 0, 60, 120, 180), (-90, 0, 90)


@pytest.mark.parametrize("pitch", [90, -90])
def test_px4_roundtrip_at_gimbal_lock_float32(clib, registry, pitch):
    """rpy_to_dcm -> dcm_to_rpy in float32 at pitch +-90 deg (18 cases each, 36 in
    all): single, batch and C take the lock branch (roll = third angle = 0), agree
    to a few ulp, and give back the same DCM."""
    rpy = np.deg2rad([[r, pitch, y] for r in PX4_ROLL for y in PX4_YAW]).astype(np.float32)
    R = A.rpy_to_dcm(rpy)
    outs = _three_ways(clib, registry["dcm_to_rpy"], "f32", [R])
    for name, got in zip(("single", "batch", "C"), outs):
        assert np.all(got[:, 0] == 0), (name, got[got[:, 0] != 0][:3].tolist())
        assert _ulps(got, outs[1], "f32") <= AGREE_EPS, name
        np.testing.assert_allclose(A.rpy_to_dcm(got), R, rtol=0, atol=8 * EPS["f32"], err_msg=name)
        _assert_in_range(registry["dcm_to_rpy"].outputs[0], "f32", got)


@pytest.mark.parametrize("prec", ["f32", "f64"])
def test_single_batch_and_c_agree(clib, registry, prec):
    """Every function on the edge and random sets: same branch (values compared
    directly, so a 2 pi jump at the wrap fails) and a few ulp."""
    worst = {}
    for k in registry:
        if k.jacobian_of:
            continue    # judged per backend against mpmath in units of their conditioning (test_jacobians)
        xs = kinds.kernel_inputs(k, precision=prec)
        single, batch, c = _three_ways(clib, k, prec, xs)
        gain = _gain(k, xs)
        worst[k.name] = (_ulps(batch, single, prec, gain), _ulps(batch, c, prec, gain))
    bad = {n: w for n, w in worst.items() if max(w) > AGREE_EPS}
    assert not bad, bad


@pytest.mark.parametrize("prec", ["f32", "f64"])
def test_angles_in_range_as_rounded(clib, registry, prec):
    """Angle outputs of every path (and CasADi, in double) lie in the documented
    ranges after rounding, also for inputs whose first angle is within 1e-12 of +-pi."""
    for k in registry:
        out = k.outputs[0]
        if out.kind is not Kind.EULER:
            continue
        sets = [kinds.kernel_inputs(k, precision=prec)]
        if k.inputs[0].kind in (Kind.QUAT, Kind.UNIT_QUAT):
            sets.append([_near_wrap_quats(out.sequence)])
        for arrays in sets:
            for got in _three_ways(clib, k, prec, arrays):
                _assert_in_range(out, prec, got)
            if prec == "f64":                              # CasADi (double precision only)
                fn = getattr(C, k.name)
                _assert_in_range(out, prec, np.array([np.array(fn(*[a[i] for a in arrays])).ravel()
                                                         for i in range(len(arrays[0]))]))


@pytest.mark.parametrize("seq", SEQUENCES)
def test_casadi_agrees_with_c_near_gimbal_lock(clib, registry, seq):
    """Near (not at) lock the first and third angle of a quaternion hang on small
    differences of its components: CasADi must form them from q itself, as C and
    NumPy do, not from a rescaled q/m whose rounding they would inherit (a
    previous version differed by 1.6e-3 rad on
    [-0.41775865909275817, 0.5705065317356286, 0.5705065317356216, 0.41775865909277937])."""
    rng = np.random.default_rng(3)
    lock = np.pi / 2 if not is_proper(seq) else 0.0
    fn = CFunction(clib, registry[f"quat_to_euler_{seq}"], "f64")
    worst = 0.0
    for d in 10.0 ** -np.arange(4, 14):
        angles = [rng.uniform(-3, 3), lock - d if lock else d, rng.uniform(-3, 3)]
        q = Rotation.from_euler(seq.upper(), angles).as_quat(scalar_first=True)
        want = fn(q)["angles"]
        got = np.array(getattr(C, f"quat_to_euler_{seq}")(q)).ravel()
        worst = max(worst, float(np.max(np.abs(got - want))))
    assert worst <= 1e-13, worst


def test_agreement_measure_sees_nan_in_one_answer_only(registry):
    """NaN in one answer only is a disagreement; a NaN in both (lock) is not; the
    Euler-rate gain is |omega| / distance to lock (|omega| / cos(middle), Tait-Bryan)."""
    a, b = np.array([[np.nan, 1.0]]), np.array([[0.0, 1.0]])
    assert _ulps(a, b, "f64") > AGREE_EPS and _ulps(b, a, "f64") > AGREE_EPS
    assert _ulps(a, a.copy(), "f64") == 0
    k = registry["omega_to_euler_zyx_rates"]
    g = _gain(k, [np.array([[0.1, np.pi / 2 - 1e-3, 0.2]]), np.array([[0.0, 2.0, 0.0]])])
    assert np.isclose(g[0, 0], 2.0 / np.sin(1e-3), rtol=1e-9)
