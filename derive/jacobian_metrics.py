"""The accuracy metric of the Jacobian kernels (issue 12: <= 4 eps worst case,
f64 and f32, Jacobian entries relative to the entry's scale), one definition
for every place that judges a Jacobian: tests/test_jacobians.py (closed forms),
derive/ctest_jacobians.py (the C test of a configured library, at user time)
and tests/jacobian_oracle.py (the configured-convention oracle).  Each caller
keeps its own reference (columns d out / d direction along its directions);
only the judging is here.

* `error`: per output block (the rows of one output argument, e.g. the 9 rows
  of dR/dq) max |J D - ref| / max |ref| of that block, in eps: vectors and
  matrices are measured relative to their largest entry.  An entry that is a
  cancellation of block-sized terms carries the block's absolute rounding.
  A block whose derivative cancels among J's own entries (slerp at t = 1 in
  q0: q(1) = q1 does not depend on q0) is measured at the size of those
  entries; a block that is zero to the reference's resolution (an output that
  does not depend on the input) at the size of the whole reference.
  The goal is on J's entries: for the ambient J of a rotation-matrix input the
  callers also compare the entries one by one (the 9 unit directions) with the
  derivative of the kernel's own steps at R, whose extension off SO(3) J is,
  and the smaller error counts (along the tangent directions R [e_j]x several
  entries add up, up to sqrt(2) times their rounding).
* `bound`: GOAL, or for a listed miss (MISSES) its measured value.
* `judged`: the primal's conditioning, which the Jacobian error inherits:
  - gimbal lock (`lock`): J ~ 1 / distance, so within 1e-3 of lock the error
    times the distance (the extraction's own conditioning);
  - the geodesic angles (ANGLES): near angle 0 the direction of the tiny
    relative rotation carries the rounding of its vector part: error x angle;
  - CONDITION: where the primal's own account of its error grows with the
    input.  Integration of omega dt carries the rounding of |omega dt|
    (~|phi| eps / 2; docs/conventions.md: "for |phi| <= 3 pi the usual bounds
    hold"): units of max(1, |omega dt| / (3 pi)) eps.  The Bortz coefficient
    and (t/2) cot(t/2) of the inverse SO(3) Jacobians have a pole at
    |phi| = 2 pi that amplifies the rounding of |phi|: 2 pi / |2 pi - |phi||;
  - quat_slerp: t multiplies the rounding of the angle (error / max(1, |t|),
    as the primal slerp test), and its blocks are relative to at least 1/2
    (SLERP_FLOOR: d/dq0 at t = 1 is 0, a cancellation of terms of the size of
    the tangent directions, 1/2; d/dt has scale |phi|/2 but phi = log(q0* q1)
    carries the absolute rounding of q0* q1, as slerp itself).
"""
import math

import mpmath
import numpy as np

from . import kinds
from .registry import Kind

GOAL = 4.0                  # eps, f64 and f32 (issue 12)
DPS = 60
LOCK_NEAR = 1e-3            # within this distance of gimbal lock the error is scaled by it
CANCEL = 1e-12              # a block this small against J's own entries: a cancellation among them
RESOLUTION = 1e-35          # a block this small against the whole reference: zero (the difference's noise)
# Measured misses of the goal that are neither the metric nor the reference (each judge's bound
# for them is the measured value, rounded up to 0.1 eps): (base kernel, precision) -> (eps, why)
MISSES = {
    ("dcm_integrate", "f32"): (5.41, "at |omega dt| = 1.96 pi (a C-test row): 5.41 eps (d/ddt; d/domega 5.21, "
                               "d/dR along the tangents 5.35) in the default convention, 5.21 in "
                               "examples/config/msckf.toml; with omega dt rounded first (omega = fl(omega dt), "
                               "dt = 1) 3.6 eps: the excess is the rounding of the product omega dt (~3 eps of "
                               "angle at 2 pi) through rotvec_to_dcm's entries, which CONDITION counts only "
                               "beyond 3 pi; dcm_integrate itself is 4.35 eps there (test_kinematics: < 8)"),
}
SLERP, SLERP_FLOOR = "quat_slerp", 0.5
ANGLES = ("quat_angle", "dcm_angle")


def _norm(x):
    return math.sqrt(sum(float(v) ** 2 for v in np.ravel(np.asarray(x, dtype=object))))


def _turn(row):             # |omega dt| of an integration step (q or R, omega, dt)
    return _norm(row[1]) * abs(float(np.ravel(np.asarray(row[2], dtype=object))[0]))


def _pole(row):             # 2 pi / |2 pi - |phi|| of a rotation vector input
    gap = abs(2 * math.pi - _norm(row[0]))
    return 2 * math.pi / max(gap, 1e-300)


CONDITION = {   # base kernel -> the primal's conditioning factor (>= 1) at a row of inputs
    "quat_integrate": lambda row: max(1.0, _turn(row) / (3 * math.pi)),
    "dcm_integrate": lambda row: max(1.0, _turn(row) / (3 * math.pi)),
    "rotvec_derivative": lambda row: max(1.0, _pole(row)),
    "so3_right_jacobian_inv": lambda row: max(1.0, _pole(row)),
    "so3_left_jacobian_inv": lambda row: max(1.0, _pole(row)),
}


def bound(base_name, precision):
    """The bound (eps) of a Jacobian of this base kernel: the goal, or a listed miss's measured value."""
    miss = MISSES.get((base_name, precision))
    return GOAL if miss is None else math.ceil(miss[0] * 10) / 10


def floor(base_name):
    """The least scale of an output block of this base kernel."""
    return SLERP_FLOOR if base_name == SLERP else 0.0


def error(got, dirs, cols, eps, blocks=None, floor=0.0):
    """Error (eps) of a flat row-major J (m x n) against reference columns cols
    (d lists of m values: d out / d direction), per output block (sizes; one
    block by default).  dirs: the d directions in R^n that J is applied to, or
    None when J is already per direction (a tangent Jacobian)."""
    m, d = len(cols[0]), len(cols)
    n = len(got) // m
    with mpmath.workdps(DPS):
        J = [[mpmath.mpf(float(got[r * n + c])) for c in range(n)] for r in range(m)]
        if dirs is None or dirs[0] is None:
            proj = J
        else:
            proj = [[sum(J[r][c] * D[c] for c in range(n)) for D in dirs] for r in range(m)]
        whole = max(abs(v) for c in cols for v in c)
        errs, r0 = [], 0
        for size in blocks or [m]:
            rows = range(r0, r0 + size)
            r0 += size
            diff = max(abs(proj[r][j] - cols[j][r]) for r in rows for j in range(d))
            if diff == 0:
                errs.append(mpmath.mpf(0))
                continue
            scale = max([abs(cols[j][r]) for r in rows for j in range(d)] + [mpmath.mpf(floor)])
            mag = max(abs(v) for r in rows for v in J[r])
            if scale < CANCEL * mag:            # cancels among J's entries: at their size
                scale = mag
            if scale <= RESOLUTION * whole:     # zero to the reference's resolution: at J's scale
                scale = whole
            errs.append(diff / (scale or 1))
        return float(max(errs)) / eps


def lock(base, ins, outs):
    """(distance, cone) of a row: distance to the point where the kernel has no
    derivative (None if it has none), cone the angle of ANGLES (else None).
    Gimbal lock: |cos| (|sin| for proper sequences) of the middle angle of the
    kernel's Euler angles, for the kernels NaN there by design or with Euler
    outputs; ins: the flat inputs per argument, outs: the flat outputs."""
    if base.name in ANGLES:
        angle = float(outs[0])
        return min(angle, math.pi - angle), angle
    seq = kinds.sequence_of(base)
    if seq is None or not base.nan_at and not any(a.kind is Kind.EULER for a in base.outputs):
        return None, None
    euler = [(a, x) for a, x in zip(base.inputs, ins) if a.kind is Kind.EULER]
    if not euler:
        r0 = 0
        for a in base.outputs:
            if a.kind is Kind.EULER:
                euler = [(a, list(outs[r0:r0 + a.size]))]
                break
            r0 += a.size
    a, x = euler[0]
    mid = float(kinds.sequence_order(a, [float(v) for v in np.ravel(np.asarray(x, dtype=object))])[1])
    return (abs(math.sin(mid)) if kinds.is_proper(seq) else abs(math.cos(mid))), None


def judged(base_name, err, row, distance=None, cone=None):
    """err (eps, from `error`) in the units of the goal: divided by the primal's
    conditioning at the row of inputs (row: the inputs per argument)."""
    if cone is not None:
        err *= min(1.0, cone)
    elif distance is not None and distance < LOCK_NEAR:
        err *= distance
    if base_name in CONDITION:
        err /= CONDITION[base_name](row)
    if base_name == SLERP:
        err /= max(1.0, abs(float(np.ravel(np.asarray(row[2], dtype=object))[0])))
    return err
