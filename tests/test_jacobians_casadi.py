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
J_AD at that point.  Where CasADi's Jacobian is not finite (true singularities:
gimbal lock) the C Jacobian must not be finite either."""
import numpy as np
import pytest

from bench import jacobian_modes as jm
from derive import kinds
from derive.cbuild import CFunction
from targets import run_c

BOUND_EPS = 8            # closed form vs AD, f64, relative to the largest entry
FD_BOUND = 1e-6          # central differences (h = 1e-6) vs AD, relative (measured 1.3e-7: Euler rates)
MEASURED = {}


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
        print(f"\n  {name:<40} max {v:6.2f} eps", end="")


def test_every_jacobian_kernel_names_its_base(registry, by_name):
    """No `*jacobian*` kernel escapes the comparison below."""
    unread = [k.name for k in registry if is_jacobian(k) and jm.spec_of(k, by_name) is None]
    assert not unread, f"Jacobian kernels naming no base kernel: {unread}"


def test_spec_reads_names_and_shapes(by_name):
    """The parser on the layouts the issue prescribes (kernels built here, not from the registry)."""
    from derive.registry import Arg, Kind

    class Fake:
        def __init__(self, name, size):
            self.name, self.outputs = name, [Arg("J", (size,), Kind.MATRIX)]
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


def _inputs(spec):
    """The base's edge-set inputs, and those of the Jacobian kernel (a subset, by name)."""
    xs = kinds.kernel_inputs(spec.base)
    named = dict(zip([a.name for a in spec.base.inputs], xs))
    missing = [a.name for a in spec.kernel.inputs if a.name not in named]
    assert not missing, f"{spec.kernel.name}: inputs {missing} are not inputs of {spec.base.name}"
    return xs, [named[a.name] for a in spec.kernel.inputs]


def compare(spec, clib):
    """[failure text] of one Jacobian kernel in C f64 against CasADi's AD."""
    xs, kxs = _inputs(spec)
    ref = jm.casadi_jacobian(spec, xs).reshape(len(xs[0]), -1)
    got = run_c(clib, spec.kernel, "f64", kxs)[spec.kernel.outputs[0].name]
    fin_ref, fin_got = np.isfinite(ref).all(axis=1), np.isfinite(got).all(axis=1)
    out = [f"not finite in C, finite in CasADi at {[x[i].tolist() for x in xs]}"
           for i in np.flatnonzero(fin_ref & ~fin_got)]
    out += [f"finite in C ({got[i].tolist()}), not in CasADi at {[x[i].tolist() for x in xs]}"
            for i in np.flatnonzero(~fin_ref & fin_got)]
    both = fin_ref & fin_got
    err = jm.error_eps(got[both], ref[both])
    MEASURED[spec.kernel.name] = float(err.max(initial=0.0))
    idx = np.flatnonzero(both)
    out += [f"{err[j]:.1f} eps at {[x[idx[j]].tolist() for x in xs]}" for j in np.flatnonzero(err > BOUND_EPS)]
    return [f"{spec.kernel.name}: {t}" for t in out]


def test_jacobian_kernels_equal_casadi_ad(specs, clib):
    if not specs:
        pytest.fail("the registry has no Jacobian kernels (issue 12 item 1)")
    failures = [t for s in specs for t in compare(s, clib)]
    assert not failures, f"{len(failures)} failures\n" + "\n".join(failures[:15])
