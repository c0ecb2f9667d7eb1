"""Accuracy of every generated function, on every target and precision, against
the independent closed forms of tests/closed_forms.py (mpmath, 50 digits):
C f64 and f32 (ctypes), NumPy float64 and float32 (one batched call), CasADi
(DM).  Inputs: derive/kinds.py (random points of each domain plus the edge set
of each argument kind), rounded to the precision; the reference runs on exactly
the rounded inputs.  Error metric per output kind (derive.kinds.error), in eps
of the precision (2^-52, 2^-23); outputs must also keep their documented ranges
(derive.kinds.out_of_range).

Bounds (eps) per output kind, from the measured maxima (in brackets, over all
targets: f64 / f32) with small headroom:"""
import numpy as np
import pytest

import closed_forms
from derive import kinds
from derive.registry import Kind
from targets import run_c, run_casadi, run_numpy

BOUNDS = {    # output kind: {precision: bound}      measured max f64 / f32, all targets
    Kind.UNIT_QUAT: {"f64": 4, "f32": 3},     # 3.64 / 2.54 (rotvec_to_quat, |phi| = 2.9 pi)
    Kind.QUAT: {"f64": 1.5, "f32": 1.5},      # 1.16 / 0.89 (quat_multiply)
    Kind.ROTATION: {"f64": 7.5, "f32": 5},    # 6.71 / 4.23 (rotvec_to_dcm, |phi| = 2.9 pi)
    Kind.MATRIX: {"f64": 0, "f32": 0},        # 0 / 0 (skew: exact)
    Kind.ROTVEC: {"f64": 2, "f32": 2},        # 1.48 / 1.57
    Kind.EULER: {"f64": 3.5, "f32": 3.5},     # 2.75 / 2.82 (as rotations)
    Kind.VECTOR: {"f64": 3.5, "f32": 2.5},    # 2.85 / 1.87 (quat_rotate)
    Kind.ANGLE: {"f64": 2, "f32": 2},         # quat_angle, dcm_angle (absolute below 1 rad)
}
# Rotations from a rotation vector of size |phi| carry ~|phi| eps/2 of rounding
# in |phi| itself (t = sqrt(phi . phi)): the 3 pi samples set the ROTATION and
# UNIT_QUAT maxima; everything else is below 3 eps.
TARGETS = [("C", "f64"), ("C", "f32"), ("NumPy", "f64"), ("NumPy", "f32"), ("CasADi", "f64")]
MEASURED = {}        # (target, precision, kind) -> max error (eps); printed at the end


@pytest.fixture(scope="module")
def cases(registry):
    """{(kernel name, precision): (rounded inputs, {output: kinds.Reference})},
    built on first use (C, NumPy and CasADi share them)."""
    store = {}

    def get(k, precision):
        key = (k.name, precision)
        if key not in store:
            xs = [kinds.rounded(a, precision) for a in kinds.kernel_inputs(k, precision=precision)]
            rows = [closed_forms.reference(k, [a[i] for a in xs]) for i in range(len(xs[0]))]
            store[key] = xs, {a.name: kinds.Reference(a, [r[a.name] for r in rows]) for a in k.outputs}
        return store[key]
    return get


@pytest.fixture(scope="module")
def run(request):
    def call(target, k, precision, xs):
        if target == "C":
            return run_c(request.getfixturevalue("clib"), k, precision, xs)
        if target == "NumPy":
            return run_numpy(k, precision, xs)
        return run_casadi(k, xs)
    return call


@pytest.fixture(scope="module", autouse=True)
def report():
    yield
    for (t, p, kind), v in sorted(MEASURED.items(), key=str):
        print(f"\n  {t:<6} {p} {kind.value:<16} max {v:5.2f} eps", end="")


@pytest.mark.parametrize("target, precision", TARGETS)
def test_accuracy(registry, cases, run, target, precision):
    failures = []
    for k in filter(closed_forms.has, registry):
        xs, refs = cases(k, precision)
        outs = run(target, k, precision, xs)
        for arg in k.outputs:
            errs = refs[arg.name].errors(outs[arg.name], precision)
            key = (target, precision, arg.kind)
            MEASURED[key] = max(MEASURED.get(key, 0.0), float(errs.max()))
            bad = [(i, kinds.out_of_range(arg, y, precision)) for i, y in enumerate(outs[arg.name])]
            bad = [(i, why) for i, why in bad if why] + \
                [(int(i), f"{errs[i]:.2f} eps") for i in np.flatnonzero(errs > BOUNDS[arg.kind][precision])]
            failures += [f"{k.name}: {why} at {[x[i].tolist() for x in xs]}" for i, why in bad]
    assert not failures, f"{target} {precision}: {len(failures)} failures\n" + "\n".join(failures[:10])


def test_every_kernel_has_an_independent_reference(registry):
    """A kernel without a closed form here is checked against mpmath in its
    family's own test module, which names it (or its SEQ pattern)."""
    from pathlib import Path
    here = Path(__file__).parent
    own = "".join(p.read_text() for pattern in ("test_kinematics*.py", "test_so3*.py") for p in here.glob(pattern))
    for k in registry:
        if k.jacobian_of:       # every Jacobian: tests/test_jacobians.py (mpmath derivatives of the closed forms)
            continue
        if not closed_forms.has(k):
            seq = kinds.sequence_of(k)
            patterns = {k.name, k.name.replace(seq, "{seq}") if seq else k.name, k.name.rstrip("0123456789") + "{n}"}
            assert any(p in own for p in patterns), f"{k.name}: no independent reference"
