"""Issue 12 accuracy misses that were the metric, not the Jacobian (recorded points):

* a rotation-matrix input is off SO(3) by its rounding; J of the formula as
  evaluated at R then differs from the closed form's J at polar(R) by
  J' (R - polar(R)): 5 eps for dcm_to_quat at a 180-degree sample 4 eps off SO(3),
  5.9 eps for dcm_to_euler_xzy at cos(middle) = 0.07, although both are within
  4 eps of the exact derivative of their own steps at R (tests/test_jacobians.py
  takes the smaller of the two errors);
* python -m derive's self-check measured Jacobian entries relative to
  max(1, |entry|) and named the first of tied targets: 30.3 eps for "NumPy
  rotvec_derivative_jacobian_omega", where C f64 is bit-identical and the entry
  is a cancellation of block-sized terms next to the Bortz pole (2 pi - |phi| = 0.05)."""
import numpy as np
import pytest

from derive import kinds, selfcheck
from derive.evaluate import Interpreter
from targets import run_c
from test_jacobians import Ref, reference_columns, tangent_check

OFF_SO3 = {   # jacobian -> R (row-major), from the edge sets of derive/kinds.py as rounded to f64
    "dcm_to_quat_jacobian": [4.440892098500626e-16, 0.9999999999999996, 7.146325890970592e-16,
                             0.9999999999999996, 4.440892098500626e-16, -7.146325890970592e-16,
                             -7.146325890970592e-16, 7.146325890970592e-16, -0.9999999999999991],
    "dcm_to_euler_xzy_jacobian": [0.002497917360987034, 0.997502082639013, 0.0705928858999943,
                                  0.997502082639013, 0.002497917360987034, -0.0705928858999943,
                                  -0.0705928858999943, 0.0705928858999943, -0.9950041652780259],
}


@pytest.mark.parametrize("name", sorted(OFF_SO3))
def test_rotation_input_off_so3_is_within_4_eps_of_its_own_steps(registry, clib, name):
    jk = registry[name]
    base = registry[jk.jacobian_of[0]]
    R = np.array(OFF_SO3[name]).reshape(3, 3)
    got = run_c(clib, jk, "f64", [R[None]])["J"][0]
    closed, own = Ref(registry, base), Ref(registry, base, own=True)
    if base.outputs[0].kind.name == "UNIT_QUAT":
        closed.align = own.align = np.ravel(getattr(__import__("attitude"), base.name)(R))
    blocks = [a.size for a in base.outputs]
    dirs, cols, _ = reference_columns(closed, jk, base, [R])
    _, own_cols, _ = reference_columns(own, jk, base, [R])
    eps = kinds.EPS["f64"]
    assert tangent_check(jk, got, dirs, cols, blocks) / eps > 4          # the extension term J' (R - polar R)
    assert tangent_check(jk, got, dirs, own_cols, blocks) / eps <= 2.5   # rounding of the evaluation


ROTVEC_POLE = ([0.545944604034131, -3.4496537885567373, 5.1620022196025435],
               [0.8046998748476558, -2.3998985383781424, 4.351920116921944])


def test_selfcheck_measures_a_jacobian_per_output_block(registry, clib):
    """The recorded self-check point: C and NumPy agree bit for bit; per block
    the error is below the old per-entry 30 eps, and inside test_jacobians'
    conditioning (2 pi / |2 pi - |phi||, about 124 here) it is below 1 eps."""
    import attitude
    from derive.cbuild import CFunction
    k = registry["rotvec_derivative_jacobian_omega"]
    phi, w = (np.array(v) for v in ROTVEC_POLE)
    res = Interpreter(registry, "f64", dps=40).run(k.name, list(phi), list(w))
    ref = np.array([float(v) for v in res["J"]])
    c = CFunction(clib, k, "f64")(phi, w)["J"]
    py = np.ravel(attitude.rotvec_derivative_jacobian_omega(phi, w))
    assert np.array_equal(c, py)
    worst = {}
    selfcheck._compare("C f64", k, [phi, w], c, ref, "f64", worst, registry)
    selfcheck._compare("NumPy", k, [phi, w], py, ref, "f64", worst, registry)
    per_entry = np.max(np.abs(c - ref) / np.maximum(1, np.abs(ref))) / kinds.EPS["f64"]
    gap = abs(2 * np.pi - np.linalg.norm(phi))
    assert per_entry > 25 and worst[("C f64", k.name)] < 20
    assert worst[("C f64", k.name)] * gap / (2 * np.pi) < 1
    assert "C f64" in selfcheck.worst_text(worst) and "NumPy" in selfcheck.worst_text(worst)
