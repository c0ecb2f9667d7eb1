"""Issue 12 item 1: every closed-form Jacobian kernel of the registry
(`NAME_jacobian`, `NAME_jacobian_ARG`, `NAME_tangent_jacobian[_ARG]`, the SO(3)
Jacobians) in C f64 equals CasADi's AD (casadi.jacobian) of the generated
CasADi function it differentiates (attitude.casadi.build_function(NAME)), at
random points and the edge sets of derive.kinds (zero rotation, tiny angles,
near and at 180 degrees, gimbal lock, any-scale quaternions).  Which base,
input and ambient/tangent modes a kernel stands for is read from its name and
output size (tests/jacobian_modes.py); a `*jacobian*` kernel that names no base
fails.  The reference machinery itself is checked first: CasADi's AD in every
mode equals central differences of the C f64 functions.

Error: max |J_C - J_AD| over the matrix, in eps (2^-52) of the largest entry of
J_AD at that point.  Where they differ by more than BOUND_EPS, or one is not
finite, the 50-digit central difference of the base kernel's interpreter
(closed-form thresholds, bench/jacobian_modes.mp_jacobian) decides: C must be
within BOUND_EPS of it (CasADi's AD of a truncated Taylor arm or of a
non-differentiable point may be the inaccurate one; those are printed), or NaN
where the kernel documents NaN (gimbal lock) or the derivative does not exist.  Quaternions
outside the documented reliable range of |q| (RELIABLE) are left out."""
import numpy as np
import pytest

from bench import jacobian_modes as jm
from derive import kinds
from derive.cbuild import CFunction
from targets import run_c

BOUND_EPS = 8            # closed form vs AD, f64, relative to the largest entry
FD_BOUND = 1e-6          # central differences (h = 1e-6) vs AD, relative (measured 1.3e-7: Euler rates)
NO_REFERENCE_EPS = 4 * BOUND_EPS   # C vs AD where the 50-digit difference is not finite (next to gimbal lock)
UNDEFINED = {}       # kernel: points where the function itself is undefined next to the point (zero vectors)
RELIABLE = (1e-138, 2.0**341)   # |q| range of the any-scale Jacobians documented in docs/c.md#jacobians
SINGULAR = 1e10      # 50-digit difference quotients above this: no derivative at the point (NaN allowed)
MEASURED = {}        # kernel: max C vs CasADi (eps) where both are finite
CASADI_OFF = {}      # kernel: max error of CasADi's AD where C is the accurate one
NAN_DOCUMENTED = {}  # kernel: points with NaN in C where it is documented or no derivative exists


def is_jacobian(k):
    return "jacobian" in k.name


@pytest.fixture(scope="module")
def by_name(registry):
    return {k.name: k for k in registry}


@pytest.fixture(scope="module")
def specs(registry, by_name):
    return [jm.spec_of(k, by_name) for k in registry if is_jacobian(k)]


@pytest.fixture(scope="module", autouse=True)
def report():
    yield
    for name, v in sorted(MEASURED.items()):
        print(f"\n  {name:<45} C vs AD max {v:9.3g} eps", end="")
    for name, v in sorted(CASADI_OFF.items()):
        print(f"\n  {name:<45} CasADi AD off by {v:9.3g} eps where C is within the bound", end="")
    for name, v in sorted(UNDEFINED.items()):
        print(f"\n  {name:<45} {v} points where the function is undefined next to them", end="")
    for name, v in sorted(NAN_DOCUMENTED.items()):
        print(f"\n  {name:<45} {v} NaN points in C (documented or singular; CasADi finite)", end="")


def test_every_jacobian_kernel_names_its_base(registry, by_name):
    """No `*jacobian*` kernel escapes the comparison below."""
    unread = [k.name for k in registry if is_jacobian(k) and jm.spec_of(k, by_name) is None]
    assert not unread, f"Jacobian kernels naming no base kernel: {unread}"


def test_spec_reads_names_and_shapes(by_name):
    """The parser on the layouts the issue prescribes (kernels built here, not from the registry)."""
    from derive.registry import Arg, Kind

    class Fake:
        def __init__(self, name, size):
            self.name, self.outputs, self.jacobian_of = name, [Arg("J", (size,), Kind.MATRIX)], None
    cases = {("quat_rotate_jacobian_q", 12): ("quat_rotate", "q", "ambient", "ambient"),
             ("quat_rotate_jacobian_v", 9): ("quat_rotate", "v", "ambient", "ambient"),
             ("quat_rotate_tangent_jacobian", 9): ("quat_rotate", "q", "ambient", "tangent"),
             ("quat_to_dcm_jacobian", 36): ("quat_to_dcm", "q", "ambient", "ambient"),
             ("quat_to_dcm_tangent_jacobian_q", 27): ("quat_to_dcm", "q", "ambient", "tangent"),
             ("rotvec_to_quat_jacobian", 9): ("rotvec_to_quat", "phi", "right", "ambient"),
             ("so3_left_jacobian", 9): ("rotvec_to_quat", "phi", "left", "ambient")}
    for (name, size), want in cases.items():
        s = jm.spec_of(Fake(name, size), by_name)
        assert (s.base.name, s.arg, s.rows, s.cols) == want, name
    assert jm.spec_of(Fake("no_such_function_jacobian", 9), by_name) is None
    with pytest.raises(AssertionError, match="fits no Jacobian"):
        jm.spec_of(Fake("quat_rotate_jacobian_q", 10), by_name)


def _modes(k):
    for a in k.inputs:
        for cols in ["ambient"] + (["tangent"] if a.kind in jm.ROTATIONS else []):
            for rows in jm._row_modes(k):
                yield jm.Spec(None, k, a.name, rows, cols)


def test_casadi_ad_equals_central_differences_of_c(registry, clib):
    """The reference: every mode of every function, at random points."""
    failures = []
    for k in filter(lambda k: not is_jacobian(k), registry):
        fn = CFunction(clib, k, "f64")

        def f(*row):
            return np.concatenate(list(fn(*row).values())).astype(float)
        xs = kinds.kernel_inputs(k, n=8, edges=False)
        rows = [[x[i] for x in xs] for i in range(len(xs[0]))]
        for s in _modes(k):
            fd = np.array([jm.central_difference(s, f, r) for r in rows])
            err = jm.error_eps(fd, jm.casadi_jacobian(s, xs)).max() * kinds.EPS["f64"]
            if not err <= FD_BOUND:
                failures.append(f"{k.name} d/d{s.arg} ({s.rows}, {s.cols}): {err:.2e}")
    assert not failures, "\n".join(failures)


def _inputs(spec, extreme):
    """The base's edge-set inputs (rows with a quaternion of |q| outside RELIABLE if
    `extreme`, else the others), and those of the Jacobian kernel (a subset, by name)."""
    xs = kinds.kernel_inputs(spec.base)
    far = np.zeros(len(xs[0]), bool)
    for a, x in zip(spec.base.inputs, xs):
        if a.shape == (4,):
            n = np.abs(x).max(axis=1)           # |q| to a factor 2, without overflow
            far |= (n < RELIABLE[0]) | (n > RELIABLE[1])
    xs = [x[far == extreme] for x in xs]
    named = dict(zip([a.name for a in spec.base.inputs], xs))
    missing = [a.name for a in spec.kernel.inputs if a.name not in named]
    assert not missing, f"{spec.kernel.name}: inputs {missing} are not inputs of {spec.base.name}"
    return xs, [named[a.name] for a in spec.kernel.inputs]


def compare(spec, clib, interp, extreme=False):
    """[failure text] of one Jacobian kernel in C f64 against CasADi's AD.  Where the two
    differ (or one is not finite), the 50-digit derivative of the base kernel decides:
    C within the bound of it passes (CasADi's AD is the inaccurate one there: recorded);
    NaN in C passes where the kernel documents NaN (nan_at: gimbal lock) or where the
    50-digit difference quotient exceeds SINGULAR (no derivative there)."""
    xs, kxs = _inputs(spec, extreme)
    if not len(xs[0]):
        return []
    ref = jm.casadi_jacobian(spec, xs).reshape(len(xs[0]), -1)
    got = run_c(clib, spec.kernel, "f64", kxs)[spec.kernel.outputs[0].name]
    fin_ref, fin_got = np.isfinite(ref).all(axis=1), np.isfinite(got).all(axis=1)
    err = np.full(len(ref), np.inf)
    both = fin_ref & fin_got
    err[both] = jm.error_eps(got[both], ref[both])
    name, out = spec.kernel.name, []
    for i in np.flatnonzero(~(err <= BOUND_EPS)):
        row = [x[i] for x in xs]
        if not fin_got[i] and spec.kernel.nan_at:
            NAN_DOCUMENTED[name] = NAN_DOCUMENTED.get(name, 0) + 1
            continue
        exact = jm.mp_jacobian(spec, interp, row)
        if exact is None and not (fin_got[i] and fin_ref[i]):
            UNDEFINED[name] = UNDEFINED.get(name, 0) + 1      # the function divides by zero next to the point
            continue
        if exact is None or not np.isfinite(exact).all():   # no reference: C and AD agree to rounding
            if err[i] * conditioning(spec, row, ref[i]) <= NO_REFERENCE_EPS:
                continue
            out.append(f"{name}: C {err[i]:.3g} eps from CasADi, no 50-digit derivative at {[r.tolist() for r in row]}")
            continue
        exact = exact.reshape(1, -1)
        if not fin_got[i] and not np.abs(exact).max() < SINGULAR:
            NAN_DOCUMENTED[name] = NAN_DOCUMENTED.get(name, 0) + 1      # the derivative does not exist
            continue
        e = float(jm.error_eps(got[i:i + 1], exact)[0]) if fin_got[i] and np.isfinite(exact).all() else np.inf
        e *= conditioning(spec, row, exact)
        if e <= BOUND_EPS:
            CASADI_OFF[name] = max(CASADI_OFF.get(name, 0.0), float(jm.error_eps(ref[i:i + 1], exact)[0]))
            continue
        out.append(f"{name}: C {e:.3g} eps from the 50-digit derivative (CasADi {err[i]:.3g} eps from C) "
                   f"at {[r.tolist() for r in row]}")
    MEASURED[name] = max(MEASURED.get(name, 0.0), float(err[both].max(initial=0.0)))
    return out


def conditioning(spec, row, exact):
    """Factor on the error against the 50-digit derivative, as in tests/test_jacobians.py:
    the relative rotation of two close attitudes (q0* (x) q1, R0^T R1) carries an absolute
    rounding, so the geodesic angles' Jacobians are measured x min(1, angle) (the direction of
    a tiny rotation) and quat_slerp's relative to at least 1/2 (its J_t = q(t) (x) [0, phi/2]
    has scale |phi|/2) and / max(1, |t|) (t multiplies the angle's rounding)."""
    base = spec.base.name
    if base in ("quat_angle", "dcm_angle"):
        from closed_forms import reference
        return min(1.0, float(reference(spec.base, row)["angle"][0]))
    if base == "quat_slerp":
        scale = max(np.abs(exact).max(), np.finfo(float).tiny)
        return scale / max(scale, 0.5) / max(1.0, abs(float(row[2])))
    return 1.0


@pytest.fixture(scope="module")
def interp(registry):
    from derive.evaluate import Interpreter
    return Interpreter(registry, "f64", dps=50, thresholds="closed"), Interpreter(registry, "f64", dps=50)


def _summary(failures):
    per = {}
    for t in failures:
        per.setdefault(t.split(":")[0], []).append(t)
    return "\n".join(f"{k}: {len(v)} points, e.g. {v[0]}" for k, v in per.items())


def test_jacobian_kernels_equal_casadi_ad(specs, clib, interp):
    if not specs:
        pytest.fail("the registry has no Jacobian kernels (issue 12 item 1)")
    failures = [t for s in specs for t in compare(s, clib, interp)]
    assert not failures, f"{len(failures)} failures\n" + _summary(failures)
