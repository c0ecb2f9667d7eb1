"""One Jacobian metric (derive/jacobian_metrics.py) at the issue-12 goal in every
place that judges Jacobians: the recorded points where a judge's loose bound
hid a metric or reference problem.

* dcm_boxplus_jacobian_R (f32): its entries are those of rotvec_to_dcm(dtheta);
  the tangent projection vec(R [e_j]x) sums products of several of them and
  measured 4.14 eps (LOOSE in tests/test_jacobians.py); entry by entry against
  the own steps (the issue's metric) it is within the goal;
* the C test's reference (derive/ctest_jacobians.py) evaluated the base kernel
  at 100 digits: d q / d dt at omega = 1e-300 (a change of 1e-330 in q) came
  out 0, and C's exact 5e-301 was "1 / eps" wrong;
* tests/test_jacobians.py's central difference took a branch switch of the
  own steps next to R (the arms differ by R's rounding off SO(3), 1e-16) for a
  derivative: 5737 instead of 0.66 for dcm_boxminus_jacobian_R0."""
import mpmath
import numpy as np

from derive import ctest_jacobians as CJ
from derive import jacobian_metrics as JM
from derive import kinds
from derive.registry import Kind
from targets import run_c
import test_jacobians as T

mpf = mpmath.mpf


def test_no_judge_has_a_table_of_bounds(registry):
    assert not hasattr(CJ, "LOOSE") and not hasattr(T, "LOOSE")
    assert JM.GOAL == 4.0 and set(JM.MISSES) == {("dcm_integrate", "f32")}       # listed, measured
    assert all(CJ.bound(k, p) == (JM.GOAL if (k.jacobian_of[0], p) not in JM.MISSES else 5.5)
               for k in registry if k.jacobian_of for p in ("f64", "f32"))


def test_block_metric():
    eps = 1.0
    # per block, relative to the block's largest reference entry: block 2 (scale 2e-3) carries its own
    cols = [[mpf(1), mpf("1e-3")], [mpf(0), mpf("2e-3")]]
    got = [1.0, 0.0, 1e-3 * (1 + 1e-6), 2e-3]                        # J (2 x 2), directions = e_j
    eye = [[1, 0], [0, 1]]
    assert abs(JM.error(got, eye, cols, eps, [1, 1]) - 5e-7) < 1e-12
    assert abs(JM.error(got, eye, cols, eps) - 1e-9) < 1e-15            # one block: relative to 1
    # a block that cancels to 0 among J's own entries: at the size of those entries
    assert JM.error([0.5, 0.5], [[1, -1]], [[mpf(0)]], eps) == 0
    assert abs(JM.error([0.5, 0.5 + 1e-9], [[1, -1]], [[mpf(0)]], eps) - 2e-9) < 1e-15
    assert JM.floor("quat_slerp") == 0.5 and JM.floor("quat_rotate") == 0


def test_conditioning_is_the_primal_one():
    row = [[1.0, 0, 0, 0], [30 * np.pi, 0, 0], 1.0]
    assert JM.judged("quat_integrate", 10.0, row) == 1.0                # |omega dt| / (3 pi) = 10
    assert JM.judged("quat_integrate", 3.0, [[1.0, 0, 0, 0], [1.0, 0, 0], 0.5]) == 3.0
    assert abs(JM.judged("so3_right_jacobian_inv", 100.0, [[2 * np.pi - 0.02 * np.pi, 0, 0]]) - 1.0) < 1e-9
    assert JM.judged("quat_to_euler_zyx", 8.0, None, distance=1e-4) == 8e-4     # J ~ 1 / lock distance
    assert JM.judged("quat_to_euler_zyx", 8.0, None, distance=0.5) == 8.0
    assert JM.judged("quat_angle", 8.0, None, distance=1e-7, cone=1e-7) == 8e-7
    assert JM.judged("quat_slerp", 8.0, [[1.0, 0, 0, 0], [1.0, 0, 0, 0], -2.0]) == 4.0


def test_dcm_boxplus_f32_entries_within_the_goal(registry, clib):
    jk = registry["dcm_boxplus_jacobian_R"]
    base = registry["dcm_boxplus"]
    xs = [kinds.rounded(a, "f32") for a in T.rows_for(base, "f32")]
    got = run_c(clib, jk, "f32", xs)["J"]
    closed, own = T.Ref(registry, base), T.Ref(registry, base, own=True)
    eps, tangent, entries = kinds.EPS["f32"], 0.0, 0.0
    for r in range(len(xs[0])):
        row = [x[r] for x in xs]
        dirs, cols, _ = T.reference_columns(closed, jk, base, row)
        own_cols = T.reference_columns(own, jk, base, row)[1]
        amb_dirs, amb_cols, _ = T.reference_columns(own, jk, base, row, ambient=True)
        tangent = max(tangent, min(T.tangent_check(jk, got[r], dirs, c, [9]) for c in (cols, own_cols)) / eps)
        entries = max(entries, JM.error(got[r], amb_dirs, amb_cols, eps, [9]))
    assert tangent > 4.0 > entries, (tangent, entries)        # 4.14 / 3.50 measured


INTEGRATE_2PI = (   # a C-test row of dcm_integrate in f32 (default convention), |omega dt| = 1.96 pi
    [[0.5378836393356323, -0.7789620161056519, 0.3223342299461365], [-0.7051903009414673, -0.62526935338974,
     -0.3342825770378113], [0.46193915605545044, -0.04750185087323189, -0.8856386542320251]],
    [-2.431701183319092, -2.6164679527282715, -0.6659085154533386], 1.699165940284729)


def test_dcm_integrate_f32_miss_is_the_rounding_of_omega_dt(registry, clib):
    """JM.MISSES: over 4 eps with (omega, dt), within it with the product omega dt rounded
    first (omega' = fl(omega dt), dt = 1: the same rotation vector, exact products)."""
    base = registry["dcm_integrate"]
    R, w, dt = (np.asarray(v, np.float32) for v in INTEGRATE_2PI)
    errs = {}
    for name in ("dcm_integrate_jacobian_omega", "dcm_integrate_jacobian_dt"):
        jk = registry[name]
        for key, (om, t) in {"omega, dt": (w, dt), "fl(omega dt), 1": (w * dt, np.float32(1))}.items():
            xs = [R[None], om[None], np.array([t], np.float32)]
            dirs, cols, _ = T.reference_columns(T.Ref(registry, base), jk, base, [x[0] for x in xs])
            errs[name, key] = JM.error(run_c(clib, jk, "f32", xs)["J"][0], dirs, cols, kinds.EPS["f32"], [9])
    assert max(v for (_, k), v in errs.items() if k == "omega, dt") > JM.GOAL, errs
    assert max(v for (_, k), v in errs.items() if k != "omega, dt") < JM.GOAL, errs
    assert max(errs.values()) <= JM.bound("dcm_integrate", "f32") == 5.5, errs


def test_ctest_reference_resolves_a_tiny_rate(registry):
    from derive.config import Convention
    from derive.convention_jacobians import closure
    from derive.convention_map import subset
    reg = subset(registry, closure(registry, ["quat_integrate", "quat_integrate_jacobian_dt"]))
    jk = reg["quat_integrate_jacobian_dt"]
    xs = [[1.0, 0.0, 0.0, 0.0], [1e-300, 0.0, 0.0], [1.0]]
    ref = CJ.Reference(reg, "f64", Convention())(jk, xs)
    assert abs(float(ref["J"][1]) - 5e-301) < 1e-315                 # q (x) [0, omega / 2]
    assert CJ.error(jk, [0.0, 5e-301, 0.0, 0.0], ref, "f64") < 1


def test_difference_steps_over_a_branch_switch():
    step = mpf("1e-20")
    jump = lambda h: [h + (mpf("1e-16") if h > step / 2 else 0), 3 * h]     # an arm switch in (0, step)
    wrap = lambda h: [mpmath.pi - h if h < 0 else -mpmath.pi - h]          # an angle at +-pi
    with mpmath.workdps(T.DPS):                                             # as reference_columns
        d = T._derivative(jump, jump(mpf(0)), step)
        assert abs(d[0] - 1) < 1e-15 and abs(d[1] - 3) < 1e-15
        assert abs(T._derivative(wrap, wrap(mpf(0)), step)[0] + 1) < 1e-15
