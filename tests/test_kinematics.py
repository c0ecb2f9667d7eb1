"""Attitude kinematics (issue 11 items 1-3) against independent references:
mpmath closed forms of the constant-rate motion (q0 (x) [cos(t/2), sin(t/2) u],
R0 expm), mpmath numerical differentiation of products of elementary rotations
(Euler rates), scipy Rotation.  Errors in units of the precision's eps; C in both
precisions, NumPy (batched) and CasADi."""
import casadi as ca
import mpmath as mp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import attitude as N
import attitude.casadi as C
from c_harness import CFunction
from derive.euler import SEQUENCES, is_proper
from derive.kinds import mp_euler_dcm, random_angles, random_quats

EPS = {"f64": np.finfo(np.float64).eps, "f32": float(np.finfo(np.float32).eps)}
DT = np.float32(1 / 400)
TWO_PI_NEAR = [2 * np.pi - 1e-3, 2 * np.pi - 1e-9, 2 * np.pi, 2 * np.pi + 1e-7]


@pytest.fixture(autouse=True)
def _digits():
    """The mpmath references at 40 digits, locally (not mpmath's global precision at import)."""
    with mp.workdps(40):
        yield


# ---------------------------------------------------------------- references (mpmath)
def mp_qmul(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def mp_exp_quat(w, t):
    """[cos(|w| t / 2), sin(|w| t / 2) w / |w|] at 40 digits."""
    w = [mp.mpf(float(x)) for x in w]
    n = mp.sqrt(sum(x * x for x in w))
    if n == 0:
        return [mp.mpf(1), mp.mpf(0), mp.mpf(0), mp.mpf(0)]
    a = n * mp.mpf(float(t)) / 2
    return [mp.cos(a), *(mp.sin(a) * x / n for x in w)]


def ref_integrate(q, w, dt):
    q = [mp.mpf(float(x)) for x in q]
    r = mp_qmul(q, mp_exp_quat(w, dt))
    n = mp.sqrt(sum(x * x for x in r))
    return np.array([float(x / n) for x in r])


def ref_dcm_integrate(R, w, dt):
    S = mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]]) * mp.mpf(float(dt))
    return np.array((mp.matrix(R.tolist()) * mp.expm(S)).tolist(), dtype=float)


def ref_omega(seq, angles, rates):
    """[omega]x = R^T dR/dt along angles + rates t, differentiated by mpmath."""
    a = [mp.mpf(float(x)) for x in angles]
    r = [mp.mpf(float(x)) for x in rates]
    R = mp_euler_dcm(seq, a)
    dR = mp.matrix(3, 3)
    for i in range(3):
        for j in range(3):
            dR[i, j] = mp.diff(lambda t: mp_euler_dcm(seq, [x + y * t for x, y in zip(a, r)])[i, j], 0)
    W = R.T * dR
    return np.array([float(W[2, 1]), float(W[0, 2]), float(W[1, 0])])


def err_eps(got, ref, prec, scale=1.0):
    return float(np.max(np.abs(np.asarray(got, float) - ref)) / (EPS[prec] * scale))


# ---------------------------------------------------------------- item 2: exact updates
def integrate_points():
    rng = np.random.default_rng(11)
    qs = random_quats(8, seed=3)
    out = [(q, rng.normal(size=3) * 2.0, 0.01) for q in qs]
    u = np.array([1.0, -2.0, 2.0]) / 3
    out += [(qs[0], np.zeros(3), 0.01), (qs[1], u * 1e-300, 1.0), (qs[2], u * 1e-9, 0.5)]
    out += [(qs[3], u * th, 1.0) for th in TWO_PI_NEAR]
    return out


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_quat_integrate_exact_for_constant_rate(registry, clib, prec):
    f = CFunction(clib, registry["quat_integrate"], prec)
    worst = 0.0
    for q, w, dt in integrate_points():
        dt = np.float32(dt) if prec == "f32" else dt
        qin = q.astype(np.float32) if prec == "f32" else q
        win = w.astype(np.float32) if prec == "f32" else w
        got = f(qin, win, dt)["q_next"]
        assert np.all(np.isfinite(got))
        worst = max(worst, err_eps(got, ref_integrate(qin, win, dt), prec))
    assert worst < 4, worst


def test_quat_integrate_numpy_batch_matches_scipy_and_mpmath():
    pts = integrate_points()
    q = np.array([p[0] for p in pts])
    w = np.array([p[1] for p in pts])
    dt = np.array([p[2] for p in pts])
    got = N.quat_integrate(q, w, dt)
    ref = np.array([ref_integrate(*p) for p in pts])
    assert err_eps(got, ref, "f64") < 4
    sp_ = (Rotation.from_quat(q, scalar_first=True) * Rotation.from_rotvec(w * dt[:, None]))
    assert np.all((Rotation.from_quat(got, scalar_first=True).inv() * sp_).magnitude() < 1e-14)
    np.testing.assert_array_equal(N.quat_integrate(q[0], np.zeros(3), 0.01), q[0] / np.linalg.norm(q[0]))


def test_quat_integrate_many_small_steps_equal_one_step(registry, clib):
    """Constant rate: 400 steps of dt/400 compose to the one exact step (group property)."""
    f = CFunction(clib, registry["quat_integrate"], "f64")
    q0, w = random_quats(1, seed=9)[0], np.array([0.3, -1.2, 2.5])
    q = q0
    for _ in range(400):
        q = f(q, w, 1.0 / 400)["q_next"]
    assert err_eps(q, ref_integrate(q0, w, 1.0), "f64") < 400 * 2   # one rounding per step at most


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_dcm_integrate_exact_for_constant_rate(registry, clib, prec):
    f = CFunction(clib, registry["dcm_integrate"], prec)
    worst = 0.0
    for q, w, dt in integrate_points():
        R = Rotation.from_quat(q, scalar_first=True).as_matrix()
        if prec == "f32":
            R, w, dt = R.astype(np.float32), w.astype(np.float32), np.float32(dt)
        got = f(R, w, dt)["R_next"].reshape(3, 3)
        assert np.all(np.isfinite(got))
        worst = max(worst, err_eps(got, ref_dcm_integrate(R.astype(float), w.astype(float), dt), prec))
    assert worst < 8, worst


# ---------------------------------------------------------------- item 1: derivatives
def test_quat_and_dcm_derivative_against_mpmath_differentiation(registry, clib):
    qd, Rd = CFunction(clib, registry["quat_derivative"], "f64"), CFunction(clib, registry["dcm_derivative"], "f64")
    rng = np.random.default_rng(4)
    for q in random_quats(5, seed=5):
        w = rng.normal(size=3)
        qm = [mp.mpf(float(x)) for x in q]
        ref = np.array([float(mp.diff(lambda t: mp_qmul(qm, mp_exp_quat(w, t))[i], 0)) for i in range(4)])
        assert err_eps(qd(q, w)["qdot"], ref, "f64", np.abs(ref).max()) < 4
        assert err_eps(N.quat_derivative(q, w), ref, "f64", np.abs(ref).max()) < 4
        R = Rotation.from_quat(q, scalar_first=True).as_matrix()
        Rm, S = mp.matrix(R.tolist()), mp.matrix([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
        refR = np.array([[float(mp.diff(lambda t: (Rm * mp.expm(S * t))[i, j], 0)) for j in range(3)]
                         for i in range(3)])
        assert err_eps(Rd(R, w)["Rdot"].reshape(3, 3), refR, "f64", np.abs(refR).max()) < 8


def test_dcm_derivative_is_chain_rule_of_quat_derivative():
    """d/dt R(q) = (dR/dq) qdot: CasADi's Jacobian of quat_to_dcm times quat_derivative."""
    q, w = ca.SX.sym("q", 4), ca.SX.sym("w", 3)
    R = C.quat_to_dcm(q)
    lhs = ca.reshape(ca.jacobian(ca.vec(R), q) @ C.quat_derivative(q, w), 3, 3)
    f = ca.Function("f", [q, w], [lhs - C.dcm_derivative(R, w)])
    for qv in random_quats(4, seed=8):
        assert np.abs(np.array(f(qv, [0.4, -0.7, 1.1]))).max() < 4 * EPS["f64"]


def test_casadi_derivatives_finite_at_zero_rate_and_near_two_pi():
    q, w, dt = ca.SX.sym("q", 4), ca.SX.sym("w", 3), ca.SX.sym("dt")
    x = ca.vertcat(q, w, dt)
    jq = ca.Function("jq", [q, w, dt], [ca.jacobian(C.quat_integrate(q, w, dt), x)])
    jr = ca.Function("jr", [q, w, dt], [ca.jacobian(ca.vec(C.dcm_integrate(C.quat_to_dcm(q), w, dt)), x)])
    ident = [1.0, 0, 0, 0]
    J = np.array(jq(ident, [0, 0, 0], 0.01))
    np.testing.assert_allclose(J[1:, 4:7], 0.005 * np.eye(3), atol=1e-17)   # d q_next / d omega = dt/2 I
    for wv in ([0, 0, 0], [0, 0, TWO_PI_NEAR[1]], [1e-8, 0, 0]):
        assert np.all(np.isfinite(np.array(jq(ident, wv, 1.0))))
        assert np.all(np.isfinite(np.array(jr(ident, wv, 1.0))))


# ---------------------------------------------------------------- item 3: Euler rates
def _regular_angles(seq, n, seed):
    a = random_angles(seq, 4 * n, seed)
    mid = np.sin(a[:, 1]) if is_proper(seq) else np.cos(a[:, 1])
    return a[np.abs(mid) > 0.2][:n]


@pytest.mark.parametrize("seq", SEQUENCES)
def test_euler_rates_against_mpmath_and_round_trip(registry, clib, seq):
    rng = np.random.default_rng(SEQUENCES.index(seq))
    fwd = {p: CFunction(clib, registry[f"euler_{seq}_rates_to_omega"], p) for p in EPS}
    inv = {p: CFunction(clib, registry[f"omega_to_euler_{seq}_rates"], p) for p in EPS}
    for a in _regular_angles(seq, 3, seed=SEQUENCES.index(seq)):
        r = rng.normal(size=3)
        ref = ref_omega(seq, a, r)
        J = np.array([ref_omega(seq, a, e) for e in np.eye(3)]).T
        w_mp = mp.matrix(ref.tolist())
        back_ref = np.array(mp.lu_solve(mp.matrix(J.tolist()), w_mp).tolist(), float).ravel()
        scale = np.abs(ref).max()
        assert err_eps(fwd["f64"](a, r)["omega"], ref, "f64", scale) < 8
        assert err_eps(N.__dict__[f"euler_{seq}_rates_to_omega"](a, r), ref, "f64", scale) < 8
        cond = np.linalg.cond(J)
        assert err_eps(inv["f64"](a, ref)["rates"], back_ref, "f64", np.abs(back_ref).max() * cond) < 8
        a32, w32 = a.astype(np.float32), ref.astype(np.float32)
        ref32 = ref_omega(seq, a32, r.astype(np.float32))
        assert err_eps(fwd["f32"](a32, r.astype(np.float32))["omega"], ref32, "f32", scale) < 8
        got32 = inv["f32"](a32, w32)["rates"]
        assert err_eps(fwd["f64"](a32.astype(float), got32.astype(float))["omega"], w32, "f32", scale * cond) < 8
        cas = np.array(getattr(C, f"omega_to_euler_{seq}_rates")(a, ref)).ravel()
        np.testing.assert_allclose(cas, back_ref, rtol=0, atol=8 * EPS["f64"] * np.abs(back_ref).max() * cond)


def _lock_points(seq):
    mids = [0.0, np.pi] if is_proper(seq) else [np.pi / 2, -np.pi / 2]
    return [np.array([0.3, m, -1.1]) for m in mids]


@pytest.mark.parametrize("seq", SEQUENCES)
def test_omega_to_rates_nan_at_gimbal_lock(registry, clib, seq):
    name = f"omega_to_euler_{seq}_rates"
    w = np.array([0.2, -0.5, 0.9])
    for a in _lock_points(seq):
        for p in EPS:
            dt = np.float32 if p == "f32" else np.float64
            assert np.all(np.isnan(CFunction(clib, registry[name], p)(a.astype(dt), w.astype(dt))["rates"]))
        assert np.all(np.isnan(getattr(N, name)(a, w)))
        assert np.all(np.isnan(np.array(getattr(C, name)(a, w))))
        off = a + np.array([0, 1e-6, 0])     # a micro-radian away: large but finite
        got = CFunction(clib, registry[name], "f64")(off, w)["rates"]
        assert np.all(np.isfinite(got)) and np.abs(got).max() > 1e4


def test_casadi_rate_derivatives_finite_off_lock_and_zero_at_lock():
    a, w = ca.SX.sym("a", 3), ca.SX.sym("w", 3)
    J = ca.Function("J", [a, w], [ca.jacobian(C.omega_to_euler_zyx_rates(a, w), ca.vertcat(a, w))])
    assert np.all(np.isfinite(np.array(J([0.1, 0.4, 0.3], [0, 0, 0]))))
    assert np.all(np.array(J([0.1, np.pi / 2, 0.3], [1, 2, 3])) == 0)


def test_rpy_and_att_aliases():
    rng = np.random.default_rng(2)
    rpy, rr = np.array([0.3, -0.4, 1.2]), rng.normal(size=3)
    w = N.rpy_rates_to_omega(rpy, rr)
    np.testing.assert_allclose(w, ref_omega("zyx", rpy[::-1], rr[::-1]), rtol=0, atol=8e-16)
    np.testing.assert_allclose(N.omega_to_rpy_rates(rpy, w), rr, rtol=0, atol=1e-14)
    att, ar = np.array([0.2, -0.6, 2.0]), rng.normal(size=3)      # [pitch, roll, yaw], zxy = (yaw, pitch, roll)
    w = N.att_rates_to_omega(att, ar)
    np.testing.assert_allclose(w, ref_omega("zxy", att[[2, 0, 1]], ar[[2, 0, 1]]), rtol=0, atol=8e-16)
    np.testing.assert_allclose(N.omega_to_att_rates(att, w), ar, rtol=0, atol=1e-14)
    assert np.all(np.isnan(N.omega_to_rpy_rates(np.array([0.1, np.pi / 2, 0.2]), w)))
    assert np.all(np.isnan(N.omega_to_att_rates(np.array([-np.pi / 2, 0.1, 0.2]), w)))


@pytest.mark.parametrize("seq", ["zyx", "zxz"])
def test_omega_to_rates_near_lock_backward_stable(registry, clib, seq):
    """Near gimbal lock the rates grow as 1/|det J|; the error stays a few eps of
    |omega| / |det J| (what rounding omega itself would cause), in both precisions."""
    lock = 0.0 if is_proper(seq) else np.pi / 2
    w = np.array([0.7, -0.4, 1.3])
    for p, dt in (("f64", np.float64), ("f32", np.float32)):
        f = CFunction(clib, registry[f"omega_to_euler_{seq}_rates"], p)
        for d in (1e-2, 1e-4, 1e-6):
            a = np.array([0.4, lock + d, -2.1]).astype(dt)
            wa = w.astype(dt)
            J = np.array([ref_omega(seq, a, e) for e in np.eye(3)]).T
            ref = np.array(mp.lu_solve(mp.matrix(J.tolist()), mp.matrix(wa.astype(float).tolist())).tolist(),
                           float).ravel()
            det = abs(np.sin(float(a[1]))) if is_proper(seq) else abs(np.cos(float(a[1])))
            got = f(a, wa)["rates"]
            assert err_eps(got, ref, p, np.abs(wa).max() / det) < 8, (p, d)
