"""The op-count bars of the design card, on generated/opcount.json (counted on
the lowered programs exactly as printed; tests/test_c.py re-counts the C text)."""
import json
from pathlib import Path

import pytest

from derive.registry import Kind

OPS = json.loads((Path(__file__).resolve().parents[1] / "generated" / "opcount.json").read_text())


# textbook transcendental calls, by signature: Euler -> DCM/q: sin+cos of 3 angles;
# DCM/q -> Euler: atan2, asin, atan2; rotvec -> DCM/q: sin, cos; q -> rotvec: acos;
# DCM -> rotvec: acos, sin
def textbook_trans(kernel):
    (ins, outs), E = kernel.signature, Kind.EULER
    if kernel.jacobian_of:       # derivatives: no textbook count (tests/test_jacobians.py)
        return None
    if E in ins:
        return 6
    if E in outs:
        return 3
    if outs == (Kind.MATRIX,):      # SO(3) Jacobians: no textbook bar here (bench/so3_bench.py)
        return None
    if ins == (Kind.ROTVEC,):
        return 2
    if outs == (Kind.ROTVEC,):      # coning: none; boxminus: as quat/dcm -> rotvec
        return {(Kind.QUAT,): 1, (Kind.UNIT_QUAT,): 1, (Kind.ROTATION,): 2, (Kind.VECTOR,): 0,
                (Kind.UNIT_QUAT,) * 2: 1, (Kind.ROTATION,) * 2: 2}[ins]
    return None


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_hand_written_bars(prec):
    q2d, rot, mul = OPS["quat_to_dcm"][prec], OPS["quat_rotate"][prec], OPS["quat_multiply"][prec]
    assert q2d["mul"] <= 12 and q2d["add"] <= 12
    # Eigen's form is 15 mul + 15 add; ours adds 3 exact halvings (g = v/2 + s, result
    # g + g) for one rounding and no intermediate overflow (tests/test_accuracy_fixes.py)
    assert rot["mul"] <= 18 and rot["add"] <= 15
    assert (mul["mul"], mul["add"]) == (16, 12)
    for c in (q2d, rot, mul):
        assert c["div"] == c["sqrt"] == c["trans"] == c["branch"] == 0


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_no_more_transcendentals_than_textbook(registry, prec):
    checked = 0
    for k in registry:
        bound = textbook_trans(k)
        if bound is None:
            continue
        assert OPS[k.name][prec]["trans"] <= bound, (k.name, OPS[k.name][prec]["trans"], bound)
        checked += 1
    assert checked >= 12 * 4 + 8
