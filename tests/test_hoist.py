"""derive/hoist.py: the extension's vectorised twins choose the arguments of an
atan2 that arms of a branch apply differently often, and call it once.  That the
twins give the C library's bits, every arm taken in whole blocks, is
tests/test_ufunc_blocks.py (edge sets); here: what is merged, and what is not."""
from derive.emit_c import FunctionBody, twins
from derive.hoist import Hoisted, hoist, merged_calls
from derive.lower import lower


def _atan2_calls(lines, p="f64"):
    return sum(line.count(f"att__atan2_{p}(") for line in lines)


def test_euler_extraction_twins_call_atan2_three_times(registry):
    """Two gimbal-lock arms with one atan2 each, the regular arm with two, and the
    middle angle's: five calls in the library's text, three in the twin's."""
    for name in ("quat_to_euler_zyx", "quat_to_euler_zxz", "quat_to_euler_yxy"):
        for p in ("f64", "f32"):
            prog = lower(registry[name], p)
            lib = FunctionBody(registry[name], prog, registry, p).build()
            twin = twins(registry, {(name, p): hoist(prog)}, p, {name})[0]["body"]
            assert (_atan2_calls(lib, p), _atan2_calls(twin, p)) == (5, 3), (name, p)
            assert merged_calls(hoist(prog)) == 2


def test_arms_that_call_alike_are_left_to_the_compiler(registry):
    """Measured slower merged (derive/hoist.py): equal call counts in every arm that
    calls (rotvec_to_quat's sin / cos, quat_angle), sqrt (dcm_to_quat), an atan2
    shared by two arms (dcm_to_euler_zyx)."""
    for name in ("rotvec_to_quat", "quat_angle", "dcm_to_quat", "dcm_to_euler_zyx", "quat_to_rotvec"):
        prog = lower(registry[name], "f64")
        assert hoist(prog).stmts == prog.stmts, name


def test_every_merged_call_is_printed_once_per_stage(registry):
    """Each arm's merged atan2 prints as the stage's result: the twin's text holds no
    call of an arm that the rewrite replaced."""
    prog = hoist(lower(registry["quat_to_euler_zyx"], "f64"))
    st = next(s for s in prog.stmts if isinstance(s, Hoisted))
    assert len(st.stages) == 1 and len(st.stages[0].calls) == 1
    assert [len(d) for d in st.replaced] == [1, 1, 1]
    body = "\n".join(twins(registry, {("quat_to_euler_zyx", "f64"): prog}, "f64", {"quat_to_euler_zyx"})[0]["body"])
    assert "att__atan2_f64(2.0*P1*P2" not in body and "v2s0a0 = 2.0*P1*P2;" in body
