"""The extension's twins leave out the rare arms (registry.Branch.rare: |x|^2
outside the format's range), derive/emit_ext.py plan_twins: such a row shows as
NaN and its block is recomputed row by row by the library's code.  Here: that
happens where it should (every kernel whose twin leaves arms out, rows of huge and
tiny scale inside blocks, the same bits as the row path), the twin's text has no
such arm, and the NaN-flow analysis refuses a twin where the NaN could be lost."""
from types import SimpleNamespace

import numpy as np
import pytest
import sympy as sp

from attitude import _numpy
from derive import emit_ext
from derive.emit_c import FunctionBody, twins
from derive.lower import lower
from derive.registry import Branch, Cases, Let
from test_ufunc import DT, _batch, ext  # noqa: F401 (fixture)
from test_ufunc_blocks import BLOCK, ROWS, _assert_blocks_match_rows

# |x| whose square leaves [SQ_LO, SQ_HI] (derive/scaling.py), and |phi| whose square overflows
SCALES = {"f64": (1e160, 1e-150), "f32": (1e20, 1e-13)}


@pytest.fixture(scope="module")
def plan(registry):
    from derive.lower import lower_all
    return emit_ext.plan_twins(registry, lower_all(registry))


def _left_out(plan):
    """Kernels whose block loops call a twin with an arm left out (itself or a callee)."""
    return sorted(name for name in _with_nan(plan) if plan.twin[name])


def _with_nan(plan):
    from derive.lower import CallK, Select
    out = set()
    for (name, p), prog in plan.programs.items():
        if p == "f64" and any(isinstance(st, Select) and any(a.nan for a in st.arms) for st in prog.stmts):
            out.add(name)
    grew = True
    while grew:
        grew = False
        for (name, p), prog in plan.programs.items():
            if p == "f64" and name not in out and any(isinstance(st, CallK) and st.kernel in out for st in prog.stmts):
                out.add(name)
                grew = True
    return out


def test_the_rare_arms_are_left_out_where_they_cost(plan):
    names = _left_out(plan)
    assert {"rotvec_to_quat", "rotvec_to_dcm", "quat_to_rotvec", "quat_normalize", "quat_to_euler_zyx",
            "quat_integrate"} <= set(names), names
    assert all(plan.vector[n] for n in names)      # their blocks are checked for NaN results


@pytest.mark.parametrize("prec", ["f64", "f32"])
def test_rare_rows_inside_blocks_give_the_bits_of_the_row_path(registry, ext, plan, prec):
    """One row of the first block scaled up, one of the second scaled down (every free
    input: not unit, not a rotation): those blocks are recomputed row by row, the
    others not; contiguous == strided, bitwise, every row."""
    tested = 0
    for name in _left_out(plan):
        k, xs = _batch(registry[name], prec, seed=9, rows=ROWS)
        spec = getattr(_numpy, f"_SPEC_{name}")
        free = [i for i in range(len(xs)) if i not in spec.unit and i not in spec.rotation and xs[i].ndim > 1]
        if not free:
            continue
        huge, tiny = SCALES[prec]
        for i in free:
            xs[i][3] *= DT[prec](huge)
            xs[i][BLOCK + 9] *= DT[prec](tiny)
        _assert_blocks_match_rows(getattr(ext, name), xs, f"{name} {prec}")
        tested += 1
    assert tested >= 20


def test_the_twin_has_no_overflow_arm(registry):
    """rotvec_to_quat: the library has the overflow arm (a second sqrt, sin and cos);
    its twin one sqrt, and a NaN blend where that arm would be taken."""
    prog = lower(registry["rotvec_to_quat"], "f64")
    lib = "\n".join(FunctionBody(registry["rotvec_to_quat"], prog, registry, "f64").build())
    twin_prog = emit_ext._without_rare(prog)
    twin = "\n".join(twins(registry, {("rotvec_to_quat", "f64"): twin_prog}, "f64", {"rotvec_to_quat"})[0]["body"])
    assert lib.count("sqrt(") == 2 and "overflows" in lib
    assert twin.count("sqrt(") == 1 and "overflows" not in twin
    assert "left_out = (!(t2 < ATT_ROTVEC_SMALL_F64) & !(t2 <= ATT_FINITE_F64));" in twin
    assert twin.count("att__nan_if_f64(left_out, ") == 4


U = sp.Symbol("U", real=True)     # stands for the rare-arm target in _kernel's cases


class _Reg(list):
    def __getitem__(self, name):
        return next(k for k in self if k.name == name)


def _kernel(cases, result):
    """x -> result through a rare-arm Cases binding u (x itself in range)."""
    x, u, y = sp.symbols("x u y", real=True)
    scale = Cases((u,), (Branch(x**2 < 1e300, (x,), "in range"), Branch(sp.true, (x / 2,), "huge", rare=True)))
    if cases:
        last = Cases((y,), tuple(Branch(c.subs(U, u), (v.subs(U, u),)) for c, v in cases))
    else:
        last = Let((y,), (result.subs(U, u),))
    k = SimpleNamespace(name="k", steps=[scale, last], outputs=[SimpleNamespace(name="y")], results={"y": [y]},
                        input_symbols=lambda: [x])
    return emit_ext.rare_use(_Reg([k]))["k"]


def test_nan_flow_refuses_a_lost_nan():
    assert _kernel(None, 3 * U + 1) == (True, True)                 # arithmetic carries it
    assert _kernel(None, sp.Max(U, 1)) == (True, False)             # fmax(NaN, 1) = 1
    # a comparison with NaN is false: the branch takes the else arm
    assert _kernel([(U < 1, sp.Integer(0)), (sp.true, U)], None) == (True, True)
    assert _kernel([(U < 1, U), (sp.true, sp.Integer(0))], None) == (True, False)
    assert _kernel([(sp.Ne(U, 1), sp.Integer(0)), (sp.true, U)], None) == (True, False)   # != is true


def test_a_recomputed_block_raises_no_warning(ext):
    """A block recomputed row by row (a huge angle beyond the sin / cos cores, an
    out-of-range magnitude) reports the flags of the rows only, as the row path does:
    none here (the finiteness test of the block's results may raise 'invalid' on
    their NaN; it is cleared with the block's own flags)."""
    rng = np.random.default_rng(3)
    phi, q = rng.normal(size=(ROWS, 3)), rng.normal(size=(ROWS, 4))
    phi[3] *= 1e9
    phi[BLOCK + 1] *= 1e160
    q[5] *= 1e-160
    with np.errstate(all="raise", under="ignore"):
        ext.rotvec_to_quat(phi)
        ext.quat_normalize(q)
