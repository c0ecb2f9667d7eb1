"""The CasADi target: generated/python/attitude/casadi.py and the saved Functions
generated/python/attitude/casadi_functions/*.casadi (package data).

Values of every function against the closed forms: tests/test_accuracy.py.
Here what is specific to CasADi:
* DM values against scipy Rotation on the inputs of derive/kinds.py (random,
  tiny rotation vectors down to 0, near and at pi, quarter turns, gimbal lock
  in all 12 sequences), documented ranges and w >= 0 claims;
* SX / MX inputs return SX / MX of the documented shape; wrong shapes raise;
* the saved Functions load, agree with the Python functions, and emission is
  byte-for-byte deterministic (also under another PYTHONHASHSEED);
* first and second derivatives (casadi.jacobian / casadi.hessian) at phi = 0,
  1e-8, 1e-3, pi - 1e-6 and pi are finite and match one-sided or central finite
  differences of the reference at 80 digits (steps 1e-35 / 1e-25, so the
  differences are exact to ~1e-25), and the known analytic values at 0.
"""
import os
import pickle
import subprocess
import sys
from pathlib import Path

import casadi as ca
import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import attitude.casadi as C
from derive import emit_casadi, kinds
from derive.evaluate import Interpreter
from derive.registry import Kind
from targets import run_casadi

ROOT = Path(__file__).resolve().parents[1]
EPS = 2.0 ** -52
U = np.array([1.0, -2.0, 3.0]) / np.sqrt(14.0)


def _unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def kernel_inputs(kernel, n_random=12, seed=0, with_edges=True):
    """Rows (tuples of inputs) of derive/kinds.py's samples for `kernel`."""
    return list(zip(*kinds.kernel_inputs(kernel, n=n_random, seed=seed, edges=with_edges)))


def flat(x):
    """Row-major entries of a DM (the kernels' flat output order)."""
    a = np.array(x, dtype=float)
    return a.reshape(-1)


def outputs_flat(kernel, res):
    res = res if isinstance(res, tuple) else (res,)
    return np.concatenate([flat(r) for r in res])


def test_every_kernel_emitted(registry):
    assert list(C.KERNELS) == registry.names()
    for k in registry:
        assert getattr(C, k.name).__doc__.startswith(k.doc)
        assert C.function_path(k.name).is_file()


def test_dm_call_is_the_function(registry):
    """C.NAME(DM) (DM arithmetic) agrees with build_function(NAME), the SX Function
    tests/test_accuracy.py maps over its inputs, to 1 eps."""
    worst = 0.0
    for k in registry:
        for args in kernel_inputs(k, n_random=3, seed=13, with_edges=False):
            want = outputs_flat(k, C.build_function(k.name)(*args))
            got = outputs_flat(k, getattr(C, k.name)(*args))
            err = np.abs(got - want).max() / (EPS * max(1.0, np.abs(want).max()))
            worst = max(worst, err)
            assert err <= (4 if k.jacobian_of else 1), (k.name, args, err)   # Jacobians: longer sums


# ---------------------------------------------------------------- values vs scipy
def rotation_of(arg, value):
    """scipy Rotation described by one argument/result (by its kind), or None."""
    value = np.asarray(value, float).reshape(-1)
    if arg.kind in (Kind.QUAT, Kind.UNIT_QUAT):     # any scale (1e-300 .. 1e300): scipy's norm must not underflow
        return Rotation.from_quat(value / np.abs(value).max(), scalar_first=True)
    if arg.kind is Kind.ROTATION:
        return Rotation.from_matrix(value.reshape(3, 3))
    if arg.kind is Kind.ROTVEC:
        return Rotation.from_rotvec(value)
    if arg.kind is Kind.EULER:
        return Rotation.from_euler(arg.sequence.upper(), kinds.sequence_order(arg, list(value)))
    return None


def _rotation_kernels(registry):
    """Kernels whose single input and single output both describe a rotation."""
    for k in registry:
        if len(k.inputs) == 1 and len(k.outputs) == 1 and k.name != "rotvec_to_dcm_small" and \
                k.inputs[0].kind in kinds.ROTATION_KINDS and k.outputs[0].kind in kinds.ROTATION_KINDS and \
                k.outputs[0].kind is not Kind.QUAT:
            yield k


def _dcm_err(a, b):
    return np.abs(a.as_matrix() - b.as_matrix()).max() / EPS


def test_rotations_against_scipy(registry):
    """Input and output describe the same rotation (random and every edge set,
    gimbal lock included); bounds in eps of the DCM entries.  Evaluated by the
    SX Function mapped over the rows (test_dm_call_is_the_function: DM calls
    agree with it to 1 eps)."""
    n = 0
    for k in _rotation_kernels(registry):
        i, o = k.inputs[0], k.outputs[0]
        bound = 12 if o.kind is Kind.EULER else 6
        (xs,) = kinds.kernel_inputs(k, n=16, seed=3)
        for x, y in zip(xs, run_casadi(k, [xs])[o.name]):
            assert _dcm_err(rotation_of(i, x), rotation_of(o, y)) <= bound, (k.name, x, y)
            n += 1
    assert n > 2000


def _in_range(kernel, y):
    y, o = flat(y), kernel.outputs[0]
    if o.kind is Kind.UNIT_QUAT:
        w_ok = y[0] >= 0 or "w >= 0" not in o.doc
        return w_ok and abs(np.linalg.norm(y) - 1) < 4 * EPS
    return kinds.out_of_range(o, y, "f64", slack=2 if o.kind is Kind.ROTVEC else 0) is None


# Kernels whose output documentation ("w >= 0", the shared q_out Arg) claims more
# than the kernel delivers, with an input that shows it (reported to the lead).
# inputs where w = cos(|phi|/2) resp. the zyx quaternion is negative: these kernels
# must not document w >= 0 (they did once; the doc is now "w = cos(|phi|/2)")
NEGATIVE_W = {
    "rotvec_to_quat": np.pi * kinds.AXES[5],          # |phi| = pi about -[1,1,1]: w = -1.6e-16
    "rpy_to_quat": np.array([3.04202302, 1.30394065, -0.43670477]),   # w = -0.093
}


@pytest.mark.parametrize("name", sorted(NEGATIVE_W))
def test_negative_w_not_documented_as_nonnegative(registry, name):
    assert flat(getattr(C, name)(NEGATIVE_W[name]))[0] < 0
    assert "w >= 0" not in registry[name].outputs[0].doc


def test_documented_w_nonnegative_holds(registry):
    """Every kernel whose output says w >= 0 returns w >= 0 on all edge inputs."""
    names = [k.name for k in registry if "w >= 0" in k.outputs[0].doc]
    assert "dcm_to_quat" in names
    for name in names:
        for xs in kernel_inputs(registry[name], n_random=16, seed=9):      # quat_from_two_vectors: two
            assert flat(getattr(C, name)(*xs))[0] >= 0, (name, xs)


def test_output_ranges(registry):
    """Documented ranges: angles exactly, |phi| <= pi (1 + 2 eps), |q| = 1 (4 eps), w >= 0
    (the SX Function mapped over the rows; the DM path: tests/test_one_answer.py)."""
    for k in _rotation_kernels(registry):
        (xs,) = kinds.kernel_inputs(k, n=16, seed=4)
        for x, y in zip(xs, run_casadi(k, [xs])[k.outputs[0].name]):
            assert _in_range(k, y), (k.name, x)


def _lock_distance(arg, a):
    mid = kinds.sequence_order(arg, list(a))[1]
    return min(abs(mid), abs(np.pi - mid)) if kinds.is_proper(arg.sequence) else abs(np.pi / 2 - abs(mid))


def test_extraction_matches_scipy_away_from_singularities(registry):
    """Raw outputs (not just rotations) equal scipy's where they are unique:
    within 8 eps (Euler angles: 8 eps / d, d the distance of the middle angle
    from gimbal lock, their condition number, in rad)."""
    worst = 0.0
    for k in _rotation_kernels(registry):
        i, o = k.inputs[0], k.outputs[0]
        if i.kind not in (Kind.QUAT, Kind.UNIT_QUAT, Kind.ROTATION) or o.kind is Kind.ROTATION or \
                o.kind is Kind.UNIT_QUAT and "w >= 0" not in o.doc:      # q / |q| keeps the sign of q
            continue
        for (x,) in kernel_inputs(k, n_random=20, seed=5, with_edges=False):
            r = rotation_of(i, x)
            got = flat(getattr(C, k.name)(x))
            if o.kind is Kind.ROTVEC:
                want, scale = r.as_rotvec(), 1.0
            elif o.kind is Kind.UNIT_QUAT:
                want, scale = r.as_quat(canonical=True, scalar_first=True), 1.0
            else:
                seq_order = r.as_euler(o.sequence.upper())
                want = np.array([seq_order[p] for p in o.storage])
                scale = 1 / min(1.0, _lock_distance(o, want))
            err = np.abs(got - want).max() / (EPS * scale)
            worst = max(worst, err)
            assert err <= 8, (k.name, x, got, want, err)
    assert worst > 0.5          # the comparison sees rounding (not comparing a value with itself)


def test_vector_kernels_against_scipy():
    r = kinds.rng(7)
    for _ in range(20):
        k, th, v = _unit(r.normal(size=3)), r.uniform(-np.pi, np.pi), r.normal(size=3)
        q, p = kinds.random_quats(2, int(r.integers(1000)))
        rot = Rotation.from_rotvec(k * th)
        tol = 8 * EPS * np.linalg.norm(v)
        np.testing.assert_allclose(flat(C.rodrigues_rotate(k, th, v)), rot.apply(v), atol=tol)
        np.testing.assert_allclose(flat(C.axis_angle_to_dcm(k, th)), rot.as_matrix().ravel(), atol=8 * EPS)
        aq = flat(C.axis_angle_to_quat(k, th))
        assert _dcm_err(Rotation.from_quat(aq, scalar_first=True), rot) <= 8
        qr = Rotation.from_quat(q, scalar_first=True)
        np.testing.assert_allclose(flat(C.quat_rotate(q, v)), qr.apply(v), atol=tol)
        pq = (Rotation.from_quat(p, scalar_first=True) * qr).as_quat(scalar_first=True)
        got = flat(C.quat_multiply(p, q))
        assert min(np.abs(got - pq).max(), np.abs(got + pq).max()) <= 4 * EPS
        np.testing.assert_allclose(flat(C.quat_normalize(3 * q)), q, atol=4 * EPS)
        np.testing.assert_allclose(np.array(C.skew(v)) @ q[1:], np.cross(v, q[1:]), atol=tol)


@pytest.mark.parametrize("mag", [0.0, 1e-300, 1e-200, 1e-15, 1e-8])
def test_tiny_rotation_vectors_componentwise(mag):
    """Tiny angles keep full relative accuracy in every component (no underflow to 0)."""
    for axis in kinds.AXES:
        phi = mag * axis
        q = flat(C.rotvec_to_quat(phi))
        np.testing.assert_allclose(q[1:], phi / 2, rtol=2 * EPS, atol=0)
        np.testing.assert_allclose(flat(C.quat_to_rotvec(q)), phi, rtol=4 * EPS, atol=0)
        R = np.array(C.rotvec_to_dcm(phi))
        skew_part = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
        np.testing.assert_allclose(skew_part, phi * (1 - mag**2 / 6), rtol=4 * EPS, atol=0)
        np.testing.assert_allclose(flat(C.dcm_to_rotvec(R)), phi, rtol=8 * EPS, atol=0)


def test_exact_quarter_turns():
    for R in kinds.exact_quarter_turns():
        q = flat(C.dcm_to_quat(R))
        np.testing.assert_allclose(np.array(C.quat_to_dcm(q)), R, atol=2 * EPS)
        phi = flat(C.dcm_to_rotvec(R))
        assert np.linalg.norm(phi) == pytest.approx(np.arccos((np.trace(R) - 1) / 2), abs=4 * EPS)
        np.testing.assert_allclose(np.array(C.rotvec_to_dcm(phi)), R, atol=4 * EPS)


# ---------------------------------------------------------------- symbolic types and shapes
def _symbols(kernel, kind):
    return [kind.sym(a.name, *C._SPECS[kernel.name][1][i][1]) for i, a in enumerate(kernel.inputs)]


@pytest.mark.parametrize("kind", [ca.SX, ca.MX])
def test_symbolic_inputs_return_same_kind_and_shape(registry, kind):
    for k in registry:
        out = getattr(C, k.name)(*_symbols(k, kind))
        want = C._SPECS[k.name][2][0][1]
        assert isinstance(out, kind) and out.shape == want, (k.name, type(out), out.shape)


def test_dm_and_conversions():
    phi = [0.1, -0.2, 0.3]
    ref = C.rotvec_to_dcm(ca.DM(phi))
    assert isinstance(ref, ca.DM) and ref.shape == (3, 3)
    for x in (phi, np.array(phi), ca.DM(phi).T, np.array([phi])):
        assert np.array_equal(np.array(C.rotvec_to_dcm(x)), np.array(ref))
    assert C.rodrigues_rotate([1, 0, 0], 0.5, [0, 1, 0]).shape == (3, 1)
    mixed = C.rodrigues_rotate(ca.SX.sym("k", 3), 0.5, [0, 1, 0])
    assert isinstance(mixed, ca.SX) and mixed.shape == (3, 1)
    R = ca.DM(Rotation.from_rotvec(phi).as_matrix())          # R[i, j] = row i, column j
    np.testing.assert_allclose(flat(C.dcm_to_rotvec(R)), phi, atol=1e-15)
    with pytest.raises(TypeError):
        C.quat_rotate(ca.SX.sym("q", 4), ca.MX.sym("v", 3))


@pytest.mark.parametrize("name, bad, expected", [
    ("rotvec_to_dcm", np.eye(3), "3x1"), ("rotvec_to_dcm", [1.0, 2.0], "3x1"),
    ("dcm_to_quat", np.zeros(9), "3x3"), ("dcm_to_quat", ca.SX.sym("R", 9), "3x3"),
    ("quat_to_dcm", ca.MX.sym("q", 3), "4x1"), ("quat_to_dcm", np.zeros((2, 4)), "4x1"),
])
def test_wrong_shapes_raise(name, bad, expected):
    with pytest.raises(ValueError, match=expected):
        getattr(C, name)(bad)


def test_wrong_scalar_shape_raises():
    with pytest.raises(ValueError, match="1x1"):
        C.axis_angle_to_quat([0, 0, 1], [0.1, 0.2])


@pytest.mark.parametrize("bad", [
    [1j, 0, 0, 0], np.array([1 + 0.5j, 0, 0, 0]), "abcd", ["1", "0", "0", "0"], [True, False, False, False],
    np.array([1, 0, 0, 0], dtype=bool), True, None, {"w": 1}, np.ma.array([0.6, 0.8, 0, 0], mask=[0, 1, 0, 0]),
])
def test_non_real_inputs_raise_type_error(bad):
    """As the NumPy target: no silent float() of complex (imaginary part dropped),
    booleans or strings; masked arrays are rejected, not used unmasked."""
    with pytest.raises(TypeError, match="argument 'q'"):
        C.quat_to_dcm(bad)
    with pytest.raises(TypeError, match="argument 'theta'"):
        C.axis_angle_to_quat([0, 0, 1], 0.5j)


@pytest.mark.parametrize("bad", [np.zeros((1, 4, 1)), np.zeros((2, 2, 4)), [[1, 0], [0, 1, 2]]])
def test_wrong_dimensions_raise_value_error(bad):
    with pytest.raises(ValueError):
        C.quat_to_dcm(bad)


def test_real_numeric_inputs_are_converted():
    want = np.array(C.quat_to_dcm([0.6, 0.8, 0.0, 0.0]))
    for x in (np.float32([0.6, 0.8, 0, 0]), (0.6, 0.8, 0, 0), ca.DM([0.6, 0.8, 0, 0])):
        np.testing.assert_allclose(np.array(C.quat_to_dcm(x)), want, atol=1e-7)
    assert np.array_equal(np.array(C.quat_to_dcm(np.array([1, 0, 0, 0], np.int8))), np.eye(3))


# ---------------------------------------------------------------- saved Functions
def test_saved_functions_load_and_agree(registry):
    assert C.function_path("skew") == ROOT / "generated" / "python" / "attitude" / "casadi_functions" / "skew.casadi"
    with pytest.raises(KeyError, match="unknown kernel"):
        C.function_path("no_such_kernel")
    for k in registry:
        f = C.function(k.name)
        assert f.name() == k.name
        assert f.name_in() == [a.name for a in k.inputs] and f.name_out() == [a.name for a in k.outputs]
        assert f.n_instructions() == C.build_function(k.name).n_instructions()
        for args in kernel_inputs(k, n_random=3, seed=11, with_edges=False):
            want = outputs_flat(k, getattr(C, k.name)(*args))
            got = outputs_flat(k, f(*args))
            assert np.abs(got - want).max() <= (8 if k.jacobian_of else 2) * EPS * max(1.0, np.abs(want).max()), k.name


def _files(d):
    return {p.relative_to(d).as_posix(): p.read_bytes() for p in sorted(d.rglob("*")) if p.is_file()}


def test_emission_is_deterministic_and_up_to_date(registry, tmp_path, monkeypatch):
    """Byte-for-byte the same in another process and hash seed, equal to generated/,
    and nothing but the files the emitter owns (no __pycache__ from loading casadi.py)
    whether or not PYTHONDONTWRITEBYTECODE is set."""
    monkeypatch.setattr(sys, "dont_write_bytecode", False)
    owned = emit_casadi.emit(registry, tmp_path / "a")["files"]
    pkl = tmp_path / "reg.pkl"
    pkl.write_bytes(pickle.dumps(registry))
    code = ("import pickle, sys; from pathlib import Path; from derive import emit_casadi; "
            f"emit_casadi.emit(pickle.loads(Path({str(pkl)!r}).read_bytes()), Path({str(tmp_path / 'b')!r}))")
    env = dict(os.environ, PYTHONHASHSEED="12345", PYTHONPATH=str(ROOT))
    env.pop("PYTHONDONTWRITEBYTECODE", None)
    subprocess.run([sys.executable, "-c", code], check=True, env=env, cwd=ROOT)
    a, b = _files(tmp_path / "a"), _files(tmp_path / "b")
    assert sorted(a) == sorted(owned) == sorted(b), "emission left files it does not own"
    assert a == b and len(owned) == len(registry.names()) + 1
    gen = ROOT / "generated"
    for rel in owned:
        assert (gen / rel).read_bytes() == a[rel], f"generated/{rel} is stale: regenerate"


def test_mx_call_is_one_node_and_sx_inline_equals_function_call():
    m = ca.MX.sym("phi", 3)
    assert ca.Function("f", [m], [C.rotvec_to_dcm(m)]).n_instructions() <= 3
    x = ca.SX.sym("phi", 3)     # calling SX Functions on SX inlines them: the same graph
    via_calls = C.build_function("quat_to_dcm")(C.build_function("rotvec_to_quat")(x))
    g = ca.Function("g", [x], [via_calls], {"cse": True})
    assert g.n_instructions() == C.build_function("rotvec_to_dcm").n_instructions()


# ---------------------------------------------------------------- derivatives
DERIV_KERNELS = ("rotvec_to_dcm", "rotvec_to_quat", "quat_to_rotvec", "dcm_to_rotvec", "dcm_to_quat")
POINTS = {"0": 0.0, "1e-8": 1e-8, "1e-3": 1e-3, "pi-1e-6": np.pi - 1e-6, "pi": np.pi}
FD_DPS, H1, H2 = 80, mpmath.mpf("1e-35"), mpmath.mpf("1e-25")
JAC_TOL, HESS_TOL = 4 * EPS, 8 * EPS   # relative to max(1, largest entry); measured <= 1.0 / 1.2 eps


DERIV_AXES = {"u": U, "x": np.array([1.0, 0.0, 0.0])}   # no ties between Shepperd candidates


def deriv_point(kind, mag, axis):
    """Flat row-major input at rotation angle `mag` about `axis` (exact at 0 and pi)."""
    if kind == "phi":
        return mag * axis
    if kind == "q":
        return np.concatenate([[0.0], axis]) if mag == np.pi else Rotation.from_rotvec(mag * axis).as_quat(scalar_first=True)
    if mag == np.pi:
        return (2 * np.outer(axis, axis) - np.eye(3)).ravel()        # exactly symmetric
    return Rotation.from_rotvec(mag * axis).as_matrix().ravel()


def casadi_derivatives(name, n_in, weights):
    x = ca.SX.sym("x", n_in)
    arg = ca.reshape(x, 3, 3).T if n_in == 9 else x
    y = ca.vec(getattr(C, name)(arg).T)                          # row-major entries
    g = ca.dot(ca.DM(weights), y)
    return ca.Function("d", [x], [y, ca.jacobian(y, x), ca.hessian(g, x)[0]])


class ReferenceFD:
    """Finite differences of the 80-digit reference; one-sided on the side where
    the function is continuous (the branch taken at the point), else central."""

    def __init__(self, interp, kernel, x0, weights):
        self.interp, self.k, self.cache = interp, kernel, {}
        self.x0 = [mpmath.mpf(float(v)) for v in x0]
        self.w = [mpmath.mpf(float(v)) for v in weights]

    def f(self, x):
        key = tuple(x)
        if key not in self.cache:
            out = self.interp.run(self.k.name, list(x))
            self.cache[key] = [v for a in self.k.outputs for v in out[a.name]]
        return self.cache[key]

    def _shift(self, steps):
        x = list(self.x0)
        for j, d in steps:
            x[j] += d
        return x

    def jacobian(self):
        f0, cols = self.f(self.x0), []
        for j in range(len(self.x0)):
            fp, fm = self.f(self._shift([(j, H1)])), self.f(self._shift([(j, -H1)]))
            cont = [max(abs(a - b) for a, b in zip(fs, f0)) < 1e-25 for fs in (fp, fm)]
            if all(cont):
                cols.append([(a - b) / (2 * H1) for a, b in zip(fp, fm)])
            elif cont[0]:
                cols.append([(a - b) / H1 for a, b in zip(fp, f0)])
            elif cont[1]:
                cols.append([(b - a) / H1 for a, b in zip(fm, f0)])
            else:
                raise AssertionError(f"reference discontinuous on both sides in input {j}")
        return np.array([[float(c[i]) for c in cols] for i in range(len(f0))])

    def g(self, x):
        return mpmath.fsum(w * v for w, v in zip(self.w, self.f(x)))

    def hessian(self):
        n, g0 = len(self.x0), self.g(self.x0)
        H = np.zeros((n, n))
        for i in range(n):
            for j in range(i, n):
                for si, sj in ((1, 1), (-1, -1), (1, -1), (-1, 1)):
                    pts = [[(i, si * H2)], [(j, sj * H2)], [(i, si * H2), (j, sj * H2)]]
                    gs = [self.g(self._shift(p)) for p in pts]
                    if all(abs(v - g0) < 1e-15 for v in gs):
                        H[i, j] = H[j, i] = float((gs[2] - gs[0] - gs[1] + g0) / (si * sj * H2 ** 2))
                        break
                else:
                    raise AssertionError(f"no continuous quadrant for ({i}, {j})")
        return H


def _input_kind(kernel):
    return {"phi": "phi", "q": "q", "R": "R"}[kernel.inputs[0].name]


@pytest.fixture(scope="module")
def fd_interp(registry):
    return Interpreter(registry, "f64", dps=FD_DPS)


@pytest.mark.parametrize("axis", sorted(DERIV_AXES))
@pytest.mark.parametrize("name", DERIV_KERNELS)
def test_derivatives_match_reference(registry, fd_interp, name, axis):
    k = registry[name]
    n_in, n_out = k.inputs[0].size, k.outputs[0].size
    weights = np.linspace(1.0, 2.0, n_out) * (-1.0) ** np.arange(n_out)
    d = casadi_derivatives(name, n_in, weights)
    for label, mag in POINTS.items():
        x0 = deriv_point(_input_kind(k), mag, DERIV_AXES[axis])
        _, J, H = (np.array(v) for v in d(x0))
        assert np.isfinite(J).all() and np.isfinite(H).all(), (name, label)
        with mpmath.workdps(FD_DPS):
            fd = ReferenceFD(fd_interp, k, x0, weights)
            Jr, Hr = fd.jacobian(), fd.hessian()
        ej = np.abs(J - Jr).max() / max(1.0, np.abs(Jr).max())
        eh = np.abs(H - Hr).max() / max(1.0, np.abs(Hr).max())
        assert ej <= JAC_TOL and eh <= HESS_TOL, (name, label, ej / EPS, eh / EPS)


@pytest.mark.parametrize("name", DERIV_KERNELS)
def test_mx_derivatives_equal_sx(registry, name):
    k = registry[name]
    n_in, n_out = k.inputs[0].size, k.outputs[0].size
    x = ca.MX.sym("x", n_in)
    arg = ca.reshape(x, 3, 3).T if n_in == 9 else x
    y = ca.vec(getattr(C, name)(arg).T)
    w = np.ones(n_out)
    f_mx = ca.Function("m", [x], [ca.jacobian(y, x), ca.hessian(ca.dot(ca.DM(w), y), x)[0]])
    f_sx = casadi_derivatives(name, n_in, w)
    for mag in POINTS.values():
        x0 = deriv_point(_input_kind(k), mag, U)
        for a, b in zip(f_mx(x0), f_sx(x0)[1:]):
            np.testing.assert_allclose(np.array(a), np.array(b), rtol=0, atol=4 * EPS)


def _skew_generators():
    return np.stack([np.cross(np.eye(3)[k], np.eye(3)).T.ravel() for k in range(3)], axis=1)


def test_analytic_derivatives_at_singular_points():
    """Known Jacobians / Hessians at zero rotation and the identity."""
    I = np.eye(3)
    # d R / d phi at 0: the so(3) generators [e_k]x; d2 R: (e_i e_j^T + e_j e_i^T)/2 - delta_ij I
    w = np.arange(1.0, 10.0)
    _, J, H = (np.array(v) for v in casadi_derivatives("rotvec_to_dcm", 3, w)(np.zeros(3)))
    gens = _skew_generators()
    np.testing.assert_array_equal(gens[:, 2].reshape(3, 3), [[0, -1, 0], [1, 0, 0], [0, 0, 0]])
    np.testing.assert_allclose(J, gens, atol=EPS)
    W = w.reshape(3, 3)
    Hw = (W + W.T) / 2 - np.trace(W) * I
    np.testing.assert_allclose(H, Hw, atol=4 * EPS)
    # q(phi) = [1 - |phi|^2/8, phi/2] + O(|phi|^3)
    w4 = np.array([1.0, 2.0, 3.0, 4.0])
    _, J, H = (np.array(v) for v in casadi_derivatives("rotvec_to_quat", 3, w4)(np.zeros(3)))
    np.testing.assert_allclose(J, np.vstack([np.zeros(3), I / 2]), atol=EPS)
    np.testing.assert_allclose(H, -I / 4, atol=EPS)
    # phi(q) = 2 v + O(|v|^3) at the identity
    _, J, _ = (np.array(v) for v in casadi_derivatives("quat_to_rotvec", 4, np.ones(3))([1.0, 0, 0, 0]))
    np.testing.assert_allclose(J, np.hstack([np.zeros((3, 1)), 2 * I]), atol=EPS)
    # phi(R) = vee(R - R^T)/2 and q(R) near I: d qw / d R_ii = 1/8, d q_v = vee / 4
    vee = np.zeros((3, 9))
    for row, (i, j) in enumerate(((2, 1), (0, 2), (1, 0))):
        vee[row, 3 * i + j], vee[row, 3 * j + i] = 1.0, -1.0
    _, J, _ = (np.array(v) for v in casadi_derivatives("dcm_to_rotvec", 9, np.ones(3))(I.ravel()))
    np.testing.assert_allclose(J, vee / 2, atol=EPS)
    _, J, _ = (np.array(v) for v in casadi_derivatives("dcm_to_quat", 9, np.ones(4))(I.ravel()))
    np.testing.assert_allclose(J, np.vstack([I.ravel() / 8, vee / 4]), atol=EPS)
