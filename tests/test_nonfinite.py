"""Issue 9, items 1 and 2: non-finite input never gives a plausible attitude,
and the scale-invariant functions are exact at every finite scale.

Non-finite input (docs/conventions.md, "Non-finite and out-of-range input"):
every function of the registry x every input element x {nan, +inf, -inf},
C f64, C f32 and CasADi (DM):

* extraction functions (EXTRACTION: output angles, rotation vector or q/|q|,
  and rotvec_to_quat / rotvec_to_dcm): every output element is NaN;
* dcm_to_quat: every output element is NaN (a guard on the sum of the nine
  entries), so anything downstream of it is NaN too;
* every other function (polynomial in the input, or sin/cos of an angle):
  every output element that depends on the non-finite element is non-finite
  (NaN for a NaN input); the others are unchanged.
* NumPy raises ValueError naming the input ("must be finite").
A zero quaternion gives NaN in every scale-invariant function (C, CasADi).

Scale (fuzz): q = s * (random unit quaternion), s = 10^U(-320, 305) (f64) /
10^U(-45, 38) (f32), every scale-invariant function (domain "any finite
scale") in C, CasADi and NumPy, against the 50-digit reference on q / |q|
(computed in mpmath); rotation vectors of length 10^U(-300, 300) against
cos, sin at enough digits, bound 4 + 4 |phi| eps (the rounding of |phi| alone
moves the angle by |phi| eps).  CasADi: NaN for
|phi|^2 > DBL_MAX and a NaN in the output for all-subnormal q (documented).
"""
import math

import mpmath
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

import attitude as A
import attitude.casadi as C
from c_harness import CFunction
from derive.euler import SEQUENCES
from derive.registry import Kind

PRECISIONS = ("f64", "f32")
EPS = {"f64": 2.0 ** -52, "f32": 2.0 ** -23}
VALUES = (math.nan, math.inf, -math.inf)
ANGLE_OUTS = {"angles", "rpy", "att"}
SCALE_INVARIANT = "any finite scale"
SECOND = ("p", "q0", "R0", "b")     # second operands: another base point (no symmetry hides a dependence)


def nan_at_lock(kernel):
    """Kernels NaN at gimbal lock by design (Kernel.nan_at: the Euler-rate inverses
    omega_to_*, the Jacobians of the Euler extractions)."""
    return bool(kernel.nan_at)


def is_extraction(k):
    outs = {a.name for a in k.outputs}
    if k.name.startswith("coning_rotvec"):          # a sum and cross products: elementwise propagation
        return False
    return bool(outs & (ANGLE_OUTS | {"phi", "qn", "dtheta", "angle"})) or \
        k.name in ("rotvec_to_quat", "rotvec_to_dcm", "quat_from_two_vectors")   # the last: a / sum |a_i|


def base_input(arg):
    """A generic point: no zero, no symmetry that hides a dependence."""
    g = np.random.default_rng(len(arg.name) + arg.size + (arg.name in SECOND))
    if arg.kind in (Kind.QUAT, Kind.UNIT_QUAT):
        q = np.array([0.4, 0.52, -0.61, 0.45]) if arg.name in SECOND else np.array([0.62, -0.31, 0.47, 0.54])
        return q / np.linalg.norm(q)
    if arg.kind is Kind.ROTATION:
        q = [0.4, 0.52, -0.61, 0.45] if arg.name in SECOND else [0.31, -0.47, 0.54, 0.62]
        return Rotation.from_quat(q, scalar_first=True).as_matrix().ravel()
    if arg.name == "k":
        k = np.array([0.36, -0.64, 0.68])
        return k / np.linalg.norm(k)
    if not arg.shape:
        return np.array(0.7)
    return g.uniform(0.2, 0.9, arg.size) * np.array([1, -1, 1][:arg.size] + [1] * max(0, arg.size - 3))


def inputs_with(kernel, pos, j, value):
    ins = [base_input(a).astype(float).copy() for a in kernel.inputs]
    if value is not None:
        ins[pos].reshape(-1)[j] = value
    return ins


def positions(kernel):
    return [(i, j) for i, a in enumerate(kernel.inputs) for j in range(a.size)]


def c_caller(clib, kernel, prec):
    f = CFunction(clib, kernel, prec)

    def call(ins):
        out = f(*[x if x.shape else float(x) for x in ins])
        return np.concatenate([out[a.name] for a in kernel.outputs]).astype(float)
    return call


def casadi_caller(kernel):
    fn = getattr(C, kernel.name)

    def call(ins):
        res = fn(*[x.reshape(a.shape) if a.shape else float(x) for a, x in zip(kernel.inputs, ins)])
        res = res if isinstance(res, tuple) else (res,)
        return np.concatenate([np.array(r, dtype=float).reshape(-1) for r in res])
    return call


def violations(kernel, call):
    """(input, element, value, output) for every broken promise of the docstring.
    Jacobians (Kernel.jacobian_of) promise nothing here: an entry need not depend on
    the element (d [v]x / dv is constant); NumPy rejects their non-finite input too."""
    bad = []
    if kernel.jacobian_of:
        return bad
    with np.errstate(all="ignore"):
        base = call(inputs_with(kernel, 0, 0, None))
        for i, j in positions(kernel):
            pert = inputs_with(kernel, i, j, None)
            pert[i].reshape(-1)[j] += 0.0625
            dep = call(pert) != base
            for v in VALUES:
                out = call(inputs_with(kernel, i, j, v))
                if is_extraction(kernel):
                    ok = np.isnan(out).all()
                elif kernel.name == "dcm_to_quat" or not dep.any() or (nan_at_lock(kernel) and i == 0):
                    ok = np.isnan(out).all()      # also: an unused input, an angle reaching the lock test
                else:
                    want = np.isnan(out[dep]) if math.isnan(v) else ~np.isfinite(out[dep])
                    ok = dep.any() and want.all() and (out[~dep] == base[~dep]).all()
                if not ok:
                    bad.append((kernel.inputs[i].name, j, v, out))
    return bad


@pytest.mark.parametrize("prec", PRECISIONS)
def test_c_nonfinite_input_gives_nan(registry, clib, prec):
    bad = {k.name: b[0] for k in registry if (b := violations(k, c_caller(clib, k, prec)))}
    assert not bad, bad


def test_casadi_nonfinite_input_gives_nan(registry):
    bad = {k.name: b[0] for k in registry if (b := violations(k, casadi_caller(k)))}
    assert not bad, bad


def test_extraction_functions_counted(registry):
    """The issue's 29 functions (angles and rotation vectors out of q and R) are
    among the all-NaN ones, and the set is taken from the registry."""
    names = {k.name for k in registry if is_extraction(k)}
    angles_or_rotvec = {k.name for k in registry if {a.name for a in k.outputs} & (ANGLE_OUTS | {"phi"})
                        and k.inputs[0].name in ("q", "R")}
    assert len(angles_or_rotvec) == 29 and angles_or_rotvec <= names


@pytest.mark.parametrize("batch", [False, True])
def test_numpy_nonfinite_input_raises(registry, batch):
    for k in registry:
        fn = getattr(A, k.name)
        for i, j in positions(k):
            for v in VALUES:
                ins = [x.reshape(a.shape) for a, x in zip(k.inputs, inputs_with(k, i, j, v))]
                args = [np.stack([x, x]) if batch else x for x in ins]
                with pytest.raises(ValueError, match=f"{k.inputs[i].name} must be finite"):
                    fn(*args)


def scale_invariant(registry):
    """The functions of q whose result does not depend on |q| (their documented
    domain says so; the numeric checks below do not rely on that text)."""
    want = {"quat_normalize", "quat_to_rotvec", "quat_to_rpy"} | {f"quat_to_euler_{s}" for s in SEQUENCES}
    return [k for k in registry if k.name in want]


def test_scale_invariant_domain_documented(registry):
    documented = {k.name for k in registry
                  if SCALE_INVARIANT in k.domain.text and k.inputs[0].shape == (4,) and not k.jacobian_of}
    assert documented == {k.name for k in scale_invariant(registry)}      # of quaternions (not a, b of two vectors)


def test_zero_quaternion_gives_nan(registry, clib):
    for k in scale_invariant(registry):
        for call in (c_caller(clib, k, "f64"), c_caller(clib, k, "f32"), casadi_caller(k)):
            with np.errstate(all="ignore"):
                assert np.isnan(call([np.zeros(4)])).all(), k.name


def test_casadi_zero_quaternion_euler_issue_example():
    assert np.isnan(np.array(C.quat_to_euler_xyz(np.zeros(4)), dtype=float)).all()


# ---------------------------------------------------------------- scale fuzz
SCALE_EXP = {"f64": (-320, 305), "f32": (-45, 38)}
# CasADi evaluates every arm, so it emits one arm (docs/conventions.md): |phi|^2 > DBL_MAX
# gives NaN, a quaternion of subnormal entries an output containing NaN
CASADI_SMALLEST, CASADI_LARGEST = 2.0 ** -1022, 2.0 ** 511
DTYPE = {"f64": np.float64, "f32": np.float32}


def scaled_quats(prec, n, seed):
    g = np.random.default_rng(seed)
    q = g.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    s = 10.0 ** g.uniform(*SCALE_EXP[prec], n)
    lo, hi = SCALE_EXP[prec]
    s[:4] = [10.0 ** lo, 10.0 ** (lo + 2), 10.0 ** (lo + 15), 10.0 ** hi]    # subnormal .. near the maximum
    out = (q * s[:, None]).astype(DTYPE[prec])
    return out[np.any(out != 0, axis=1)]


def unit_reference(reference, prec, k, q):
    """Reference on q / |q| (normalised in mpmath, exactly from the rounded q)."""
    with mpmath.workdps(60):
        x = [mpmath.mpf(float(v)) for v in q]
        n = mpmath.sqrt(sum(v * v for v in x))
        res = reference[prec].run(k.name, [v / n for v in x])
    return [v for a in k.outputs for v in res[a.name]]


def err(k, got, ref, prec):
    """max |got - ref| / max(1, max |ref|) in eps; angles modulo 2 pi."""
    angles = bool({a.name for a in k.outputs} & ANGLE_OUTS)
    scale = max(1, max(abs(r) for r in ref))
    worst = 0
    for g, r in zip(got, ref):
        d = mpmath.mpf(float(g)) - r
        if angles:
            d = d - 2 * mpmath.pi * mpmath.nint(d / (2 * mpmath.pi))
        worst = max(worst, abs(d))
    return float(worst / scale) / EPS[prec]


@pytest.mark.parametrize("prec", PRECISIONS)
def test_scale_invariant_exact_at_every_scale(registry, reference, clib, prec):
    qs = scaled_quats(prec, 40, seed=9)
    worst = {}
    for k in scale_invariant(registry):
        calls = {"C": c_caller(clib, k, prec), "numpy": lambda ins, k=k: np.asarray(
            getattr(A, k.name)(ins[0].astype(DTYPE[prec])), float).reshape(-1)}
        if prec == "f64":
            calls["casadi"] = casadi_caller(k)
        batch = np.asarray(getattr(A, k.name)(qs), float).reshape(len(qs), -1)
        for i, q in enumerate(qs):
            ref = unit_reference(reference, prec, k, q)
            for target, call in calls.items():
                if target == "casadi" and np.abs(q).max() < CASADI_SMALLEST:
                    assert np.isnan(call([q.astype(float)])).any()      # documented: contains NaN
                    continue
                got = call([q.astype(float) if target != "C" else q.astype(float)])
                worst[(k.name, target)] = max(worst.get((k.name, target), 0), err(k, got, ref, prec))
            worst[(k.name, "batch")] = max(worst.get((k.name, "batch"), 0), err(k, batch[i], ref, prec))
    bad = {key: e for key, e in worst.items() if not e <= 6}
    assert not bad, bad


def rotvec_reference(phi):
    """q(phi) with enough digits for cos(|phi|/2) at |phi| up to 1e300."""
    x = [mpmath.mpf(float(v)) for v in phi]
    with mpmath.workdps(60 + max(0, int(mpmath.log10(max(abs(v) for v in x) + 1)))):
        t = mpmath.sqrt(sum(v * v for v in x))
        return [mpmath.cos(t / 2)] + [mpmath.sin(t / 2) / t * v for v in x], float(t)


@pytest.mark.parametrize("prec", PRECISIONS)
def test_rotvec_to_quat_every_finite_length(registry, clib, prec):
    g = np.random.default_rng(11)
    top = {"f64": 308, "f32": 38}[prec]
    dirs = g.normal(size=(60, 3))
    lengths = 10.0 ** g.uniform(-30, top, 60)
    phis = [(d / np.linalg.norm(d) * t).astype(DTYPE[prec]) for d, t in zip(dirs, lengths)]
    big = np.finfo(DTYPE[prec]).max
    phis += [np.array(v, DTYPE[prec]) for v in ([0, 0, big], [big, big, big], [-big, big / 3, 0])]
    k = registry["rotvec_to_quat"]
    calls = {"C": c_caller(clib, k, prec),
             "numpy": lambda ins: np.asarray(A.rotvec_to_quat(ins[0].astype(DTYPE[prec])), float)}
    if prec == "f64":
        calls["casadi"] = casadi_caller(k)
    bad = []
    for phi in phis:
        ref, t = rotvec_reference(phi)
        for target, call in calls.items():
            got = call([phi.astype(float)])
            if target == "casadi" and t > CASADI_LARGEST:
                assert np.isnan(got).all()      # documented: CasADi has no overflow arm
                continue
            e = max(float(abs(mpmath.mpf(float(a)) - b)) for a, b in zip(got, ref)) / EPS[prec]
            if not (np.isfinite(got).all() and abs(np.linalg.norm(got) - 1) < 8 * EPS[prec] and e <= 4 + 4 * t):
                bad.append((target, phi, got, e))
    assert not bad, bad[:3]


def test_issue_examples(clib, registry):
    f = lambda name, prec="f64": c_caller(clib, registry[name], prec)
    with np.errstate(all="ignore"):
        q = f("rotvec_to_quat")([np.array([0, 0, 1.3407807929942597e154])])
        assert np.isfinite(q).all() and abs(np.linalg.norm(q) - 1) < 1e-15
        assert np.isfinite(f("rotvec_to_quat", "f32")([np.array([0, 0, 1.8446744e19])])).all()
        assert np.isfinite(f("rotvec_to_dcm")([np.array([0, 0, 1.3407807929942597e154])])).all()
        assert (f("quat_normalize")([np.array([1e155, 0, 0, 0])]) == [1, 0, 0, 0]).all()
        assert np.allclose(f("quat_to_rotvec")([np.array([2.0, 1.7976931348623157e308, 0, 0])]), [np.pi, 0, 0],
                           rtol=4e-16)
        assert np.allclose(f("quat_to_rotvec")([np.array([1e-170, 1e-170, 0, 0])]), [np.pi / 2, 0, 0], rtol=4e-16)
        assert (f("quat_normalize")([5e-161 * np.array([1, 1, 1, -1.0])]) == [0.5, 0.5, 0.5, -0.5]).all()
        assert np.isnan(f("quat_to_euler_zyx")([np.array([0.5, np.inf, 0.5, 0.5])])).all()
        assert np.isnan(f("quat_to_rotvec")([np.array([-np.inf, 0.1, 0.2, 0.3])])).all()
        R = np.eye(3).ravel()
        R[1] = np.inf
        assert np.isnan(f("dcm_to_rpy")([R])).all()
    assert np.allclose(A.quat_to_rotvec([1e-170, 1e-170, 0, 0]), [np.pi / 2, 0, 0], rtol=4e-16)
    assert np.isfinite(A.rotvec_to_quat([0, 0, 1.3407807929942597e154])).all()
    assert (A.quat_normalize([1e155, 0, 0, 0]) == [1, 0, 0, 0]).all()
