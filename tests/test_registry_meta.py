"""Registry metadata as data: keyword-only kernels, thresholds with their origin,
domains inherited (never restated) by composite kernels, conventions by key,
and the interpreter's threshold override (no registry mutation)."""
import mpmath
import pytest
import sympy as sp

from derive import conventions
from derive.evaluate import CLOSED_SWITCH, Interpreter
from derive.registry import PRECISIONS, Arg, Call, Domain, Kernel, Kind, Registry, Threshold, threshold

VALS = {"f64": 1e-3, "f32": 1e-2}
Q = Arg("q", (4,), Kind.UNIT_QUAT, "unit quaternion")


def _leaf(name="leaf", thresholds=(), domain=Domain.of("unit", "q"), **kw):
    q = Q.symbols()
    return Kernel(name=name, inputs=[Q], outputs=[Arg("r", (4,), Kind.QUAT, "r")], results={"r": q},
                  doc="test", seed_eq="-", domain=domain, thresholds=thresholds, **kw)


def _composite(domain=None):
    q, r = Q.symbols(), sp.symbols("c0:4", real=True)
    return Kernel(name="composite", inputs=[Q], outputs=[Arg("r", (4,), Kind.QUAT, "r")],
                  steps=[Call("leaf", tuple(q), r)], results={"r": list(r)}, doc="test", seed_eq="-",
                  domain=domain)


def test_kernel_takes_keyword_arguments_only():
    with pytest.raises(TypeError):
        Kernel("skew", [Q], [Q], [], {"q": Q.symbols()}, "doc", "41", Domain.of("any", "q"))


@pytest.mark.parametrize("origin", ["", "two\nlines"])
def test_threshold_needs_a_one_line_origin(origin):
    with pytest.raises(ValueError, match="origin"):
        threshold("x", VALS, origin)


def test_threshold_needs_every_precision():
    with pytest.raises(ValueError, match="values"):
        threshold("x", {"f64": 1.0}, "somewhere")


def test_threshold_symbol_name_and_lookup():
    t = threshold("x_small", VALS, "somewhere")
    assert t.symbol == sp.Symbol("THR_x_small", positive=True) and t.name == "THR_x_small"
    assert [t[p] for p in PRECISIONS] == [VALS[p] for p in PRECISIONS]


def test_registry_rejects_a_threshold_without_origin():
    """A bare value dict (the old form) or a Threshold made around the helper
    with no origin is refused at registration."""
    sym = sp.Symbol("THR_bare", positive=True)
    with pytest.raises(TypeError, match="Threshold"):
        Registry().add(_leaf(thresholds={sym: dict(VALS)}))
    with pytest.raises(ValueError, match="origin"):
        Registry().add(_leaf(thresholds=(Threshold(sym, dict(VALS), ""),)))


def test_registry_rejects_two_constants_under_one_name():
    reg = Registry()
    reg.add(_leaf("a", thresholds=(threshold("x", VALS, "here"),)))
    reg.add(_leaf("b", thresholds=(threshold("x", VALS, "here"),)))   # the same constant: fine
    with pytest.raises(ValueError, match="differs"):
        reg.add(_leaf("c", thresholds=(threshold("x", {"f64": 2e-3, "f32": 1e-2}, "here"),)))
    assert list(reg.thresholds()) == ["THR_x"] and "c" not in reg


def test_leaf_kernel_needs_a_domain():
    with pytest.raises(ValueError, match="domain"):
        Registry().add(_leaf(domain=None))


def test_composite_inherits_and_may_not_restate_its_callees_domain():
    reg = Registry()
    reg.add(_leaf())
    with pytest.raises(ValueError, match="restates"):
        reg.add(_composite(domain=Domain.of("unit", "q")))
    assert reg.add(_composite()).domain.text == "|q| = 1"


def test_composite_adds_its_own_clauses_to_the_inherited_ones():
    reg = Registry()
    reg.add(_leaf())
    assert reg.add(_composite(domain=Domain.of("finite", "q"))).domain.text == "|q| = 1, all finite q"


def test_convention_lines_render_from_keys():
    """Today's three per-function lines, rendered from the keys (byte-identical output)."""
    line = lambda keys: _leaf(conventions=keys).convention
    assert line(conventions.DEFAULT) == "Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n"
    assert line(("quaternion",)) == "Hamilton, scalar-first [w, x, y, z]"
    assert line(("dcm",)) == "active rotation, R = C_b^n (v_n = R v_b), row-major"
    with pytest.raises(ValueError, match="unknown convention"):
        _leaf(conventions=("jpl",))


def test_every_convention_key_is_one_sentence():
    assert set(conventions.LINE) <= set(conventions.SENTENCES)
    for key, text in conventions.SENTENCES.items():
        assert "\n" not in text and text.endswith("."), key


def test_registered_thresholds_are_named_constants_with_origins(registry):
    by_name = registry.thresholds()
    for k in registry:
        for sym, thr in k.thresholds.items():
            # one name, one constant (equal: kernels built in derive/parallel.py's second process
            # come back as copies)
            assert isinstance(thr, Threshold) and thr.symbol == sym and by_name[thr.name] == thr, k.name
            assert set(thr.values) == set(PRECISIONS) and thr.origin and "\n" not in thr.origin
            assert all(v > 0 for v in thr.values.values())
    assert {"THR_rotvec_small", "THR_atan_small", "THR_gimbal_lock", "THR_sq_hi"} <= set(by_name)
    assert "derive/series.py" in by_name["THR_rotvec_small"].origin
    assert "derive/scaling.py" in by_name["THR_sq_lo"].origin


def test_composite_kernels_keep_their_callees_domain(registry):
    """Every inherited restriction survives (an inherited "all x" may yield to an
    own clause on x); own clauses come after the inherited ones."""
    for k in registry:
        if k.called():
            inherited = [c for c in registry.inherited_domain(k).clauses if c.what != "any"]
            assert list(k.domain.clauses[:len(inherited)]) == inherited, k.name


def test_closed_interpreter_takes_the_closed_form_without_touching_the_registry(registry):
    """|phi| = 1e-3 is below the f64 switch: the f64 reference walks the Taylor
    arm (truncation ~ t^6 / 46080 visible at 50 digits); thresholds="closed"
    and a per-name override take the closed form; the registry keeps two
    precisions per threshold (the bench used to add an "exact" one)."""
    phi = [mpmath.mpf("1e-3"), 0, 0]
    with mpmath.workdps(50):
        want = mpmath.cos(phi[0] / 2)
    taylor = Interpreter(registry, "f64").run("rotvec_to_quat", phi)["q"][0]
    closed = Interpreter(registry, "f64", thresholds="closed").run("rotvec_to_quat", phi)["q"][0]
    named = Interpreter(registry, "f64", thresholds={"THR_rotvec_small": 0})
    named = named.run("rotvec_to_quat", phi)["q"][0]
    assert abs(taylor - want) > 1e-30
    assert abs(closed - want) < 1e-45 and abs(named - want) < 1e-45
    assert CLOSED_SWITCH < 1e-50
    assert all(set(t.values) == set(PRECISIONS) for k in registry for t in k.thresholds.values())


def test_interpreter_rejects_an_unknown_threshold_override(registry):
    with pytest.raises(ValueError, match="THR_rotvec_smal"):
        Interpreter(registry, "f64", thresholds={"THR_rotvec_smal": 0})


def test_an_own_clause_overrides_an_inherited_all():
    """quat_integrate calls quat_multiply (all p, q) on its unit q: its own |q| = 1
    replaces the inherited "all q" instead of standing beside it."""
    reg = Registry()
    reg.add(_leaf(domain=Domain.of("any", "q")))
    assert reg.add(_composite(domain=Domain.of("unit", "q"))).domain.text == "|q| = 1"
