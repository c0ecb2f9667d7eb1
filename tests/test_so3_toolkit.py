"""The SO(3) toolkit (issue 12 items 2-4) in C (both precisions), NumPy and
CasADi against independent references.  Kernels named here have no closed form
in tests/closed_forms.py (test_accuracy requires it): so3_right_jacobian,
so3_left_jacobian, so3_right_jacobian_inv, so3_left_jacobian_inv (50-digit
matrix series, inverses by mpmath matrix inversion; entries relative to their
own scale), quat_boxminus, dcm_boxminus (absolute below 1 rad: the inputs fix
the relative rotation only to rounding), quat_boxminus_jacobian_q1 and
quat_boxminus_jacobian_q0 (central differences, and Jr^-1 / -Jl^-1 of the
mpmath log), quat_slerp (q0 exp(t log(q0* q1)) in mpmath, bound scaled by
max(1, |t|): t multiplies the rounding of the angle).  dcm_orthonormalize is in
closed_forms (mpmath SVD); here its C rejection (NaN for det R <= 0) and the
edge of the derived convergence region (cond(R) = 10).  The others are also in
closed_forms; here their edges: tiny and near-180 degree separations,
antiparallel and parallel vectors, angles near 0 and pi.  Edge sets from
derive.kinds; errors in eps of the precision (derive.kinds.EPS)."""
from functools import lru_cache

import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation, Slerp

import attitude
import closed_forms
from derive import kinds
from derive.cbuild import CFunction

EPS, DT = kinds.EPS, kinds.DTYPE
GOAL = 4          # eps, the goal
WORST = {}
mpf = mpmath.mpf


def record(key, err):
    WORST[key] = max(WORST.get(key, 0.0), err)
    return err


# ---------------------------------------------------------------- references (mpmath, 50 digits)
def mp(x):
    return [mpf(float(v)) for v in np.ravel(x)]


def skew(v):
    return mpmath.matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def series_jac(phi, sign):
    """sum_n (sign [phi]x)^n / (n+1)!, summed term by term until a term is below 1e-50."""
    P, acc, term = sign * skew(phi), mpmath.eye(3), mpmath.eye(3)
    for n in range(1, 400):
        term = term * P / (n + 1)
        acc += term
        if mpmath.mnorm(term, 1) < mpf(10) ** -50:
            break
    return acc


@lru_cache(maxsize=None)
def _ref_jac(name, phi):
    with mpmath.workdps(50):
        J = series_jac(mp(phi), -1 if name.startswith("so3_right") else 1)
        return mpmath.inverse(J) if name.endswith("_inv") else J


def ref_jac(name, phi):
    return _ref_jac(name, tuple(float(v) for v in np.ravel(phi)))


def _coefficients(t, inverse):
    """(s, a, b) of s I + b phi phi^T + a [phi]x as functions of t = |phi| (magnitudes)."""
    if inverse:
        g = (t / 2) * mpmath.cot(t / 2)
        return g, mpf(1) / 2, (1 - g) / t**2
    return mpmath.sin(t) / t, (1 - mpmath.cos(t)) / t**2, (t - mpmath.sin(t)) / t**3


def entry_scale(phi, inverse):
    """Scale of each entry of s I + b phi phi^T + a [phi]x: the size of the terms it
    sums, |s| + |b phi_i phi_j| + |a phi_k|, plus |t ds/dt| and |t db/dt phi_i phi_j|
    (a rounding of t = |phi| moves s, b by that many eps: s = sin t / t vanishes at
    pi, the inverse's coefficients have a pole at 2 pi)."""
    with mpmath.workdps(30):
        p = mp(phi)
        t = mpmath.sqrt(sum(x * x for x in p))
        if t == 0:
            return np.ones((3, 3))
        s, a, b = _coefficients(t, inverse)
        ds = t * mpmath.diff(lambda x: _coefficients(x, inverse)[0], t)
        db = t * mpmath.diff(lambda x: _coefficients(x, inverse)[2], t)
        return np.array([[float((abs(s) + abs(ds)) * (i == j) + (abs(b) + abs(db)) * abs(p[i] * p[j])
                                + (abs(a * p[3 - i - j]) if i != j else 0)) for j in range(3)] for i in range(3)])


def jac_error(got, J, phi, prec, inverse, floor=0.0):
    """Largest entry error relative to max(the entry's scale, floor), in eps."""
    if not np.all(np.isfinite(got)):
        return np.inf
    d = np.array([[float(abs(mpf(float(got[i, j])) - J[i, j])) for j in range(3)] for i in range(3)])
    scale = np.maximum(entry_scale(phi, inverse), floor)
    with np.errstate(divide="ignore", invalid="ignore"):
        return float(np.max(np.where(d == 0, 0.0, d / scale))) / EPS[prec]


def qmul(p, q):
    w0, x0, y0, z0 = p
    w1, x1, y1, z1 = q
    return [w0*w1 - x0*x1 - y0*y1 - z0*z1, w0*x1 + x0*w1 + y0*z1 - z0*y1,
            w0*y1 - x0*z1 + y0*w1 + z0*x1, w0*z1 + x0*y1 - y0*x1 + z0*w1]


def qexp(phi):
    th = mpmath.sqrt(sum(x * x for x in phi))
    if th == 0:
        return [mpf(1), mpf(0), mpf(0), mpf(0)]
    return [mpmath.cos(th / 2), *[x * mpmath.sin(th / 2) / th for x in phi]]


def qlog(q, shortest=True):
    if shortest and q[0] < 0:
        q = [-x for x in q]
    n = mpmath.sqrt(sum(x * x for x in q[1:]))
    return [mpf(0)] * 3 if n == 0 else [2 * mpmath.atan2(n, q[0]) * x / n for x in q[1:]]


def antipode(phi):
    """-phi (2 pi - |phi|) / |phi|: the same rotation, the other way round (both shortest at pi)."""
    n = mpmath.sqrt(sum(x * x for x in phi))
    return phi if n == 0 else [-x * (2 * mpmath.pi - n) / n for x in phi]


def conj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def err(got, ref, prec):
    """Absolute below 1, relative above (eps)."""
    ref = np.array([float(x) for x in ref])
    scale = max(np.max(np.abs(ref)), 1.0)
    return float(np.max(np.abs(np.ravel(got).astype(float) - ref)) / scale / EPS[prec])


# ---------------------------------------------------------------- point sets (derive.kinds edges)
def rotvecs(seed=0, below=np.pi):
    """kinds' small / near-pi / random sets, the Taylor switch points, |phi| < below."""
    rng = kinds.rng(seed)
    axes = kinds.unit(rng.normal(size=(6, 3)))
    mags = np.array([8e-3, 1.1e-2, 0.23, 0.31, 0.5, 1.0, 1.44, 1.53, 1.9, 2.2, 3.0])
    out = np.concatenate([kinds.rotvecs_small()[::3], kinds.rotvecs_near_pi()[::3], -kinds.rotvecs_near_pi()[::5],
                          (axes[:, None, :] * mags[None, :, None]).reshape(-1, 3),
                          axes * rng.uniform(0, below, (6, 1))])
    return out[np.linalg.norm(out, axis=1) <= below]


@pytest.fixture(scope="module")
def cfun(clib, registry):
    return lambda name, prec: CFunction(clib, registry[name], prec)


JACOBIANS = ["so3_right_jacobian", "so3_left_jacobian", "so3_right_jacobian_inv", "so3_left_jacobian_inv"]
NEAR_2PI = np.array([4.0, 5.0, 6.0, 2 * np.pi - 1e-3])


# ---------------------------------------------------------------- item 2
@pytest.mark.parametrize("name", JACOBIANS)
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_jacobians_c_against_mpmath(cfun, name, prec):
    """Entries relative to their scale, at 0, tiny, the switch points, near and
    at pi (and up to 2 pi - 1e-3 for the inverses, whose domain is |phi| < 2 pi)."""
    f = cfun(name, prec)
    phis = rotvecs()
    if name.endswith("_inv"):
        phis = np.concatenate([phis, kinds.AXES[:, None, :].repeat(len(NEAR_2PI), 1).reshape(-1, 3)
                               * np.tile(NEAR_2PI, len(kinds.AXES))[:, None]])
    worst = 0.0
    for phi in phis:
        x = kinds.rounded(phi, prec)
        out = next(iter(f(x.astype(DT[prec])).values())).reshape(3, 3)
        assert np.all(np.isfinite(out)), (name, phi)
        worst = max(worst, record((name, "C", prec), jac_error(out, ref_jac(name, x), x, prec, name.endswith("_inv"))))
    assert worst <= GOAL, (name, prec, worst)


@pytest.mark.parametrize("name", JACOBIANS)
def test_jacobians_numpy_and_casadi_against_mpmath(name):
    import attitude.casadi as C
    phis = rotvecs(1)
    got = getattr(attitude, name)(phis)
    assert got.shape == (len(phis), 3, 3)
    for phi, g in zip(phis, got):
        ref = ref_jac(name, phi)
        assert record((name, "NumPy", "f64"), jac_error(g, ref, phi, "f64", name.endswith("_inv"))) <= GOAL
        cas = np.asarray(getattr(C, name)(phi)).reshape(3, 3)
        assert record((name, "CasADi", "f64"), jac_error(cas, ref, phi, "f64", name.endswith("_inv"))) <= GOAL


def test_jacobian_inverse_grows_towards_2pi():
    """Documented: Jr^-1 is meant for |phi| < 2 pi; it grows like 1/(2 pi - |phi|)."""
    big = [np.abs(attitude.so3_right_jacobian_inv(np.array([2 * np.pi - d, 0, 0]))).max() for d in (1e-2, 1e-4)]
    assert 50 < big[1] / big[0] < 200


def test_right_jacobian_by_central_differences_of_exp_and_log():
    """Column i of Jr(phi) = d/dh log(exp(phi)^T exp(phi + h e_i)) at 0 (scipy exp/log)."""
    h = 1e-6
    for phi in rotvecs(2)[::3]:
        if np.linalg.norm(phi) > 3.0:
            continue
        R = Rotation.from_rotvec(phi)
        cols = [((R.inv() * Rotation.from_rotvec(phi + h * e)).as_rotvec()
                 - (R.inv() * Rotation.from_rotvec(phi - h * e)).as_rotvec()) / (2 * h) for e in np.eye(3)]
        assert np.allclose(attitude.so3_right_jacobian(phi), np.array(cols).T, atol=1e-8)
        assert np.array_equal(attitude.so3_left_jacobian(phi), attitude.so3_right_jacobian(-phi))


def test_jacobian_products_are_identity_and_exact_at_zero():
    phis = rotvecs(3)
    for side in ("left", "right"):
        J, Ji = getattr(attitude, f"so3_{side}_jacobian")(phis), getattr(attitude, f"so3_{side}_jacobian_inv")(phis)
        assert np.max(np.abs(J @ Ji - np.eye(3))) < 8 * EPS["f64"] * np.max(np.abs(Ji))
    for name in JACOBIANS:
        assert np.array_equal(getattr(attitude, name)(np.zeros(3)), np.eye(3))


# ---------------------------------------------------------------- item 3
def pairs(n, seed, seps):
    """(q0, q1) with q1 = q0 exp(sep axis) for each separation, q0 random."""
    rng = kinds.rng(seed)
    out = []
    for q0 in kinds.random_quats(n, seed):
        for sep in seps:
            ax = kinds.unit(rng.normal(size=3))
            out.append((q0, np.array([float(x) for x in qmul(mp(q0), qexp(mp(ax * sep)))])))
    return out


SEPARATIONS = [0.0, 1e-14, 1e-9, 1e-4, 0.5, 2.0, 3.0, np.pi - 1e-6, np.pi - 1e-11, np.pi]


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_quat_boxplus_boxminus_c_against_mpmath(cfun, prec):
    bp, bm = cfun("quat_boxplus", prec), cfun("quat_boxminus", prec)
    for q, d in zip(kinds.random_quats(40, 4), rotvecs(6)[::4]):
        q, d = kinds.rounded(q, prec).astype(DT[prec]), kinds.rounded(d, prec).astype(DT[prec])
        got = bp(q, d)["qp"]
        ref = qmul(mp(q), qexp(mp(d)))
        assert record(("quat_boxplus", "C", prec), min(err(got, ref, prec), err(-got, ref, prec))) <= GOAL
    for q0, q1 in pairs(4, 5, SEPARATIONS):
        x0, x1 = (kinds.rounded(x, prec).astype(DT[prec]) for x in (q0, q1))
        ref = qlog(qmul(conj(mp(x0)), mp(x1)))
        got = bm(x1, x0)["dtheta"]
        e = min(err(got, r, prec) for r in (ref, antipode(ref)))   # +-pi: both are the shortest
        assert record(("quat_boxminus", "C", prec), e) <= GOAL
        assert np.linalg.norm(got.astype(float)) <= np.pi * (1 + 4 * EPS[prec])


def test_quat_boxplus_boxminus_numpy_against_scipy():
    q, q1 = kinds.random_quats(20, 6), kinds.random_quats(20, 7)
    d = rotvecs(9)[:20]
    sc = (Rotation.from_quat(q, scalar_first=True) * Rotation.from_rotvec(d)).as_quat(scalar_first=True)
    assert np.allclose(np.abs(np.sum(attitude.quat_boxplus(q, d) * sc, axis=1)), 1, atol=1e-14)
    rv = (Rotation.from_quat(q, scalar_first=True).inv() * Rotation.from_quat(q1, scalar_first=True)).as_rotvec()
    got = attitude.quat_boxminus(q1, q)
    assert np.allclose(got, rv, atol=1e-13) and np.all(np.linalg.norm(got, axis=1) <= np.pi)


def test_boxminus_shortest_near_and_at_pi(cfun):
    """q0* q1 with w < 0 (the long way) gives the short vector; at exactly pi |dtheta| = pi."""
    bm = cfun("quat_boxminus", "f64")
    q0 = np.array([1.0, 0, 0, 0])
    for th in (np.pi - 1e-9, np.pi, np.pi + 1e-3, 2 * np.pi - 0.1):
        q1 = np.array([np.cos(th / 2), np.sin(th / 2), 0, 0])
        d = bm(q1, q0)["dtheta"]
        assert np.linalg.norm(d) <= np.pi + 4e-16
        back = attitude.quat_boxplus(q0, d)
        assert np.allclose(back, q1, atol=1e-15) or np.allclose(-back, q1, atol=1e-15)


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_dcm_boxplus_boxminus_c(cfun, prec):
    bp, bm = cfun("dcm_boxplus", prec), cfun("dcm_boxminus", prec)
    for q0, q1 in pairs(3, 8, SEPARATIONS):
        R0, R1 = (kinds.rounded(kinds.quat_dcm(x), prec).astype(DT[prec]) for x in (q0, q1))
        ref = qlog(qmul(conj(mp(q0)), mp(q1)))      # the rotation before the DCMs were rounded
        got = bm(R1, R0)["dtheta"]
        e = min(err(got, r, prec) for r in (ref, antipode(ref)))
        assert record(("dcm_boxminus", "C", prec), e) <= 2 * GOAL, (e,)      # includes the DCMs' rounding
    R = Rotation.from_quat(kinds.random_quats(20, 8), scalar_first=True)
    d = rotvecs(9)[:20]
    assert np.allclose(attitude.dcm_boxplus(R.as_matrix(), d), (R * Rotation.from_rotvec(d)).as_matrix(), atol=2e-15)
    R1 = Rotation.from_quat(kinds.random_quats(20, 10), scalar_first=True)
    assert np.allclose(attitude.dcm_boxminus(R1.as_matrix(), R.as_matrix()), (R.inv() * R1).as_rotvec(), atol=1e-13)


def _central(f, x, h=1e-6):
    return np.array([(f(x + h * e) - f(x - h * e)) / (2 * h) for e in np.eye(3)]).T


def test_box_jacobians_by_central_differences():
    for q0, q1, dt in zip(kinds.random_quats(6, 11), kinds.random_quats(6, 12), rotvecs(13)[-6:]):
        ref = _central(lambda e: attitude.quat_boxminus(attitude.quat_boxplus(q0, dt + e), attitude.quat_boxplus(q0, dt)),
                       np.zeros(3))
        assert np.allclose(attitude.so3_right_jacobian(dt), ref, atol=1e-8)
        ref = _central(lambda e: attitude.quat_boxminus(attitude.quat_boxplus(attitude.quat_boxplus(q0, e), dt),
                                                        attitude.quat_boxplus(q0, dt)), np.zeros(3))
        assert np.allclose(attitude.rotvec_to_dcm(-dt), ref, atol=1e-8)
        ref = _central(lambda e: attitude.quat_boxminus(attitude.quat_boxplus(q1, e), q0), np.zeros(3))
        assert np.allclose(attitude.quat_boxminus_jacobian_q1(q1, q0), ref, atol=1e-7)
        ref = _central(lambda e: attitude.quat_boxminus(q1, attitude.quat_boxplus(q0, e)), np.zeros(3))
        assert np.allclose(attitude.quat_boxminus_jacobian_q0(q1, q0), ref, atol=1e-7)


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_box_jacobians_c_against_mpmath(cfun, prec):
    """Jr^-1(log) and -Jl^-1(log) of the mpmath log of q0* q1, entries relative to their scale."""
    f1, f0 = cfun("quat_boxminus_jacobian_q1", prec), cfun("quat_boxminus_jacobian_q0", prec)
    for q0, q1 in pairs(3, 14, SEPARATIONS[:-3] + [3.1]):
        x0, x1 = (kinds.rounded(x, prec).astype(DT[prec]) for x in (q0, q1))
        lg = np.array([float(v) for v in qlog(qmul(conj(mp(x0)), mp(x1)))])
        for f, name, sign in ((f1, "so3_right_jacobian_inv", 1), (f0, "so3_left_jacobian_inv", -1)):
            J = sign * ref_jac(name, lg)
            got = f(x1, x0)["J"].reshape(3, 3)
            # the log itself carries ~1 eps (of 1 rad): Jr^-1 moves by |dJ/dphi| eps ~ eps/2
            # absolute below 1: the inputs fix the log only to ~1 eps (of 1 rad)
            e = record((f"quat_boxminus_jacobian_{'q1' if sign > 0 else 'q0'}", "C", prec),
                       jac_error(got, J, lg, prec, True, floor=1.0))
            assert e <= GOAL, e


# ---------------------------------------------------------------- item 4
@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_quat_angle_and_dcm_angle_near_0_and_pi(cfun, prec):
    qa, da = cfun("quat_angle", prec), cfun("dcm_angle", prec)
    for q0, q1 in pairs(4, 15, SEPARATIONS):
        x0, x1 = (kinds.rounded(x, prec).astype(DT[prec]) for x in (q0, q1))
        d = qmul(conj(mp(x0)), mp(x1))
        ref = 2 * mpmath.atan2(mpmath.sqrt(sum(x * x for x in d[1:])), abs(d[0]))
        e = abs(float(qa(x0, x1)["angle"][0]) - float(ref)) / EPS[prec]
        assert record(("quat_angle", "C", prec), e) <= GOAL, e
        R0, R1 = (kinds.rounded(kinds.quat_dcm(x), prec).astype(DT[prec]) for x in (q0, q1))
        ref = 2 * mpmath.atan2(mpmath.sqrt(sum(x * x for x in qmul(conj(mp(q0)), mp(q1))[1:])),
                               abs(qmul(conj(mp(q0)), mp(q1))[0]))
        e = abs(float(da(R0, R1)["angle"][0]) - float(ref)) / EPS[prec]
        assert record(("dcm_angle", "C", prec), e) <= 2 * GOAL, e     # includes the DCMs' rounding
    q0, q1 = kinds.random_quats(10, 16), kinds.random_quats(10, 17)
    r0, r1 = (Rotation.from_quat(x, scalar_first=True) for x in (q0, q1))
    assert np.allclose(attitude.quat_angle(q0, q1), (r0.inv() * r1).magnitude(), atol=1e-14)
    assert np.allclose(attitude.dcm_angle(r0.as_matrix(), r1.as_matrix()), (r0.inv() * r1).magnitude(), atol=1e-14)


def slerp_refs(x0, x1, t, prec):
    """q0 exp(t log(q0* q1)); within rounding of 180 degrees both directions are the shortest path."""
    d = qmul(conj(mp(x0)), mp(x1))
    logs = [qlog(d)] + ([qlog(d, False), qlog([-x for x in d], False)] if abs(d[0]) < 8 * EPS[prec] else [])
    return [qmul(mp(x0), qexp([mpf(float(t)) * x for x in lg])) for lg in logs]


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_quat_slerp_c_against_mpmath(cfun, prec):
    """Tiny and near-180 degree separations, t in and outside [0, 1]: within
    4 max(1, |t|) eps (t multiplies the rounding of the angle)."""
    f = cfun("quat_slerp", prec)
    for q0, q1 in pairs(4, 19, SEPARATIONS[1:]):
        x0, x1 = (kinds.rounded(x, prec).astype(DT[prec]) for x in (q0, q1))
        for t in (0.0, 1e-8, 0.25, 0.5, 1.0, -0.5, 1.7, 10.0):
            t = DT[prec](t)
            got = f(x0, x1, t)["q"]
            e = min(min(err(got, r, prec), err(-got, r, prec)) for r in slerp_refs(x0, x1, t, prec))
            assert record(("quat_slerp", "C", prec), e / max(1.0, abs(float(t)))) <= GOAL, (float(t), e)


def test_quat_slerp_numpy_against_scipy_and_kinds_edges(registry):
    for a, b in zip(kinds.random_quats(8, 20), kinds.random_quats(8, 21)):
        ts = np.linspace(0, 1, 7)
        s = Slerp([0, 1], Rotation.from_quat([a, b], scalar_first=True))(ts).as_quat(scalar_first=True)
        assert np.allclose(np.abs(np.sum(attitude.quat_slerp(a, b, ts) * s, axis=1)), 1, atol=1e-14)
    xs = kinds.kernel_inputs(registry["quat_slerp"])
    got = attitude.quat_slerp(*xs)
    for i in range(0, len(got), 7):
        e = min(min(err(got[i], r, "f64"), err(-got[i], r, "f64")) for r in slerp_refs(xs[0][i], xs[1][i], xs[2][i], "f64"))
        assert record(("quat_slerp", "NumPy", "f64"), e / max(1.0, abs(xs[2][i]))) <= GOAL


def test_quat_inverse_rotate_against_scipy():
    q, v = kinds.random_quats(20, 22), kinds.rng(23).normal(size=(20, 3))
    ref = Rotation.from_quat(q, scalar_first=True).inv().apply(v)
    assert np.allclose(attitude.quat_inverse_rotate(q, v), ref, atol=1e-14)
    assert np.allclose(attitude.quat_inverse_rotate(q, attitude.quat_rotate(q, v)), v, atol=1e-14)


def _rotate(q, v):
    return np.asarray([float(x) for x in qmul(qmul(mp(q), [0, *mp(v)]), conj(mp(q)))[1:]])


def ref_two_vectors(a, b):
    """cos, sin of half the atan2 angle about the unit a x b (no half-way vector)."""
    a, b = mp(a), mp(b)
    na, nb = (mpmath.sqrt(sum(x * x for x in v)) for v in (a, b))
    u, w = [x / na for x in a], [x / nb for x in b]
    c = [u[1]*w[2] - u[2]*w[1], u[2]*w[0] - u[0]*w[2], u[0]*w[1] - u[1]*w[0]]
    s = mpmath.sqrt(sum(x * x for x in c))
    th = mpmath.atan2(s, sum(x * y for x, y in zip(u, w)))
    return [mpmath.cos(th / 2), *[x / s * mpmath.sin(th / 2) for x in c]]


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_quat_from_two_vectors(cfun, prec):
    f = cfun("quat_from_two_vectors", prec)
    rng = kinds.rng(24)
    for _ in range(30):
        a, b = rng.normal(size=3) * 10.0 ** rng.uniform(-3, 3), rng.normal(size=3)
        a, b = kinds.rounded(a, prec).astype(DT[prec]), kinds.rounded(b, prec).astype(DT[prec])
        assert record(("quat_from_two_vectors", "C", prec), err(f(a, b)["q"], ref_two_vectors(a, b), prec)) <= GOAL
    # near-antiparallel and near-parallel: the axis is ill-conditioned (1/sin), the residual is not
    for sep in (1e-3, 1e-6, 1e-9, np.pi - 1e-3, np.pi - 1e-6):
        a = kinds.rounded(rng.normal(size=3), prec)
        ax = kinds.unit(np.cross(a, [1.0, 2, 3]))
        b = kinds.rounded(_rotate(qexp(mp(ax * (np.pi - sep))), a), prec)
        q = f(a.astype(DT[prec]), b.astype(DT[prec]))["q"].astype(float)
        assert abs(np.linalg.norm(q) - 1) < 4 * EPS[prec] and q[0] >= 0
        res = _rotate(q, a / np.linalg.norm(a)) - b / np.linalg.norm(b)
        assert np.linalg.norm(res) < 32 * EPS[prec] / min(sep, 1)
    # exactly antiparallel and parallel, scaled inputs
    for a in (np.array([1.0, 0, 0]), np.array([0, 0, 2.0]), np.array([1.0, 2.0, -3.0]), np.array([1e200, 0, 1e200]),
              np.array([3e-300, 0, 0])):     # down to normal numbers (documented)
        if prec == "f32" and not 1e-30 < np.max(np.abs(a)) < 1e30:
            continue
        a = a.astype(DT[prec])
        q = f(a, -a)["q"].astype(float)
        u = kinds.unit(a / np.max(np.abs(a)))
        assert q[0] == 0 and abs(np.linalg.norm(q) - 1) < 2 * EPS[prec]
        assert np.allclose(_rotate(q, u), -u, rtol=0, atol=4 * EPS[prec])
        assert np.allclose(f(a, 3 * a)["q"], [1, 0, 0, 0], rtol=0, atol=2 * EPS[prec])
    assert np.all(np.isnan(f(np.zeros(3, DT[prec]), np.ones(3, DT[prec]))["q"]))


def test_quat_from_two_vectors_numpy_and_casadi():
    import attitude.casadi as C
    rng = kinds.rng(25)
    a, b = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    q = attitude.quat_from_two_vectors(a, b)
    R = Rotation.from_quat(q, scalar_first=True)
    assert np.allclose(R.apply(kinds.unit(a)), kinds.unit(b), atol=8e-15)
    assert np.allclose(np.asarray(C.quat_from_two_vectors(a[0], b[0])).ravel(), q[0], atol=1e-15)
    with pytest.raises(ValueError):
        attitude.quat_from_two_vectors(np.zeros(3), b[0])


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_dcm_orthonormalize_c_polar_factor_and_rejection(cfun, prec):
    """C: the polar factor (mpmath's SVD at 50 digits; scipy.linalg.polar loosely) of noisy, rounded, scaled and
    stretched rotations up to cond(R) = 10 (the derived convergence region); NaN for
    det R <= 0 (a reflection, a singular matrix); CasADi agrees."""
    import scipy.linalg
    import attitude.casadi as C
    f = cfun("dcm_orthonormalize", prec)
    R0 = kinds.quat_dcm(kinds.random_quats(6, 30))
    mats = np.concatenate([R0 + kinds.rng(31).normal(scale=1e-3, size=R0.shape), np.round(R0, 2), 1e-3 * R0,
                           R0 @ np.diag([10.0, 1.0, 1.0]), R0 @ np.diag([1.0, 0.1, 0.1]), R0 @ np.diag([3.0, 1.0, 0.3])])
    for R in mats:
        x = kinds.rounded(R, prec)
        Q = f(x.astype(DT[prec]))["Q"].reshape(3, 3).astype(float)
        with mpmath.workdps(50):
            ref = np.array(closed_forms.polar_svd(mpmath.matrix(x.tolist())).tolist(), float)
        assert record(("dcm_orthonormalize", "C", prec), float(np.abs(Q - ref).max()) / EPS[prec]) <= GOAL
        assert np.abs(Q - scipy.linalg.polar(x)[0]).max() <= 16 * EPS[prec]       # scipy's SVD: up to 10 eps
        if prec == "f64":
            assert np.abs(np.asarray(C.dcm_orthonormalize(x)).reshape(3, 3) - Q).max() <= 4 * EPS[prec]
    for bad in (np.diag([1.0, 1.0, -1.0]), np.zeros((3, 3)), np.outer([1.0, 2, 3], [1.0, 0, 1])):
        with np.errstate(all="ignore"):
            assert np.isnan(f(bad.astype(DT[prec]))["Q"]).all()
    with pytest.raises(ValueError, match="det R"):
        attitude.dcm_orthonormalize(np.diag([1.0, 1.0, -1.0]))


def test_report_worst_errors():
    """Prints the measured maxima (run with -s); always passes once the others ran."""
    for key in sorted(WORST):
        print(f"{' '.join(key):50s} {WORST[key]:6.2f} eps")
