"""Issue 14, generator side: `python -m derive --config FILE --out DIR`.

* configuration errors: every key with a wrong type and a wrong value, unknown
  keys, invalid prefix / package, a functions pattern matching nothing; the CLI
  exits 2 naming the key and writes nothing;
* the default configuration maps every kernel to itself and emits generated/
  (the C byte for byte but for the documented file names, the Python package
  but for its NumPy-only _backend.py);
* one configured run (JPL, scalar-last, C_n^b, column-major, reversed Euler,
  header-only, own prefix and package, a function subset): its layout, the
  callee closure, the JPL product rule i (x) j = -k and C(q (x) p) = C(q) C(p)
  through the emitted NumPy module, quat_to_dcm against scipy (C_n^b =
  Rotation.as_matrix().T), the C header compiled with strict flags;
* the C test's check fails naming the function when an output is off.
The 16 convention combinations are tested against an independent oracle in
the issue's other test module."""
import ctypes
import importlib
import os
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from derive import config as C
from derive.config import ConfigError, Convention, parse

ROOT = Path(__file__).resolve().parents[1]
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "generated" / "python")])}


# ---------------------------------------------------------------- validation
def test_empty_config_is_todays_convention():
    cfg = parse("")
    assert cfg.convention.is_default and cfg.prefix == "att_" and cfg.python_package == "attitude"
    assert cfg.precisions == ("f64", "f32") and cfg.functions == () and cfg.c_style == "source"


@pytest.mark.parametrize("key, value", [(k, v) for k, vs in C.CHOICES.items() for v in vs])
def test_every_choice_is_accepted(key, value):
    cfg = parse(f'{key} = "{value}"')
    got = cfg.c_style if key == "c_style" else getattr(cfg.convention, key)
    assert got == value


@pytest.mark.parametrize("key", C.KEYS)
def test_wrong_type_names_the_key(key):
    with pytest.raises(ConfigError, match=key):
        parse(f"{key} = 3")


@pytest.mark.parametrize("key, value", [
    *[(k, '"nope"') for k in C.CHOICES], ("precisions", '["f16"]'), ("precisions", "[]"),
    ("precisions", '["f64", "f64"]'), ("functions", "[]"), ("functions", '["skew", 1]'),
    ("prefix", '"1att_"'), ("prefix", '"att-"'), ("prefix", '""'), ("prefix", '"__att"'), ("prefix", '"_Att"'),
    ("python_package", '"my-lib"'), ("python_package", '"class"'), ("python_package", '"2lib"'),
    ("quaternion_order", '"WXYZ"'), ("dcm", '"C_b^n"'), ("jacobians", '"ambient"'), ("jacobians", "[true]"),
    ("jacobians", '"true"')])
def test_wrong_value_names_the_key(key, value):
    with pytest.raises(ConfigError, match=key):
        parse(f"{key} = {value}")


def test_unknown_key_and_bad_toml():
    with pytest.raises(ConfigError, match="unknown key quaternion_ordre"):
        parse('quaternion_ordre = "xyzw"')
    with pytest.raises(ConfigError, match="not valid TOML"):
        parse('prefix = "att_')


def test_functions_closure_and_unmatched_pattern(registry):
    names = C.select(registry, ["quat_integrate", "euler_zy?_to_dcm"])
    assert set(names) == {"quat_integrate", "rotvec_to_quat", "quat_multiply", "quat_normalize", "euler_zyx_to_dcm",
                          "euler_zyz_to_dcm"}
    assert names == [n for n in registry.names() if n in names]          # callees first
    with pytest.raises(ConfigError, match="'quat_to_nothing\\*' matches no function"):
        C.select(registry, ["skew", "quat_to_nothing*"])


# ---------------------------------------------------------------- which Jacobians (issue 12 x 14)
@pytest.fixture(scope="module")
def canonical_base(derivation):
    """The canonical kernels without the Jacobian pass (what --config maps: configured.canonical)."""
    from derive.kernels import build
    from derive.proof import LEDGER
    n_sections, n_ids = len(LEDGER.sections), len(LEDGER.identities)
    try:
        return build(derivation[1], False)
    finally:
        del LEDGER.sections[n_sections:], LEDGER.identities[n_ids:]


@pytest.fixture(scope="module")
def base_and_plan(canonical_base):
    """The registry without the Jacobian pass and the names it plans."""
    from derive.kernels.jacobians import planned
    return canonical_base, planned(canonical_base)


def test_planned_jacobians_are_the_registered_ones(registry, base_and_plan):
    base, plan = base_and_plan       # (the toolkit's boxminus Jacobians are functions of their family)
    assert [n for n, *_ in plan] == [k.name for k in registry if k.jacobian_of and k.name not in base]


ROTATE = {"quat_rotate_jacobian_q", "quat_rotate_jacobian_v", "quat_rotate_tangent_jacobian_q"}


@pytest.mark.parametrize("jacobians, want", [(True, ROTATE), ("tangent", {"quat_rotate_tangent_jacobian_q"}),
                                             (False, set())])
def test_jacobians_key_selects_the_jacobians_of_the_functions(base_and_plan, jacobians, want):
    base, plan = base_and_plan
    names, jacs = C.select_functions(base, ["quat_rotate"], jacobians, plan)
    assert names == ["quat_rotate"] and set(jacs) == want


def test_jacobian_patterns(base_and_plan):
    base, plan = base_and_plan
    names, jacs = C.select_functions(base, ["quat_to_euler_zyx_tangent_jacobian"], True, plan)
    assert names == ["quat_to_euler_zyx"] and jacs == ["quat_to_euler_zyx_tangent_jacobian"]   # not the others
    names, jacs = C.select_functions(base, ["quat_*"], False, plan)      # no 'jacobian': base functions only
    assert jacs == [] and "quat_rotate" in names
    _, jacs = C.select_functions(base, ["*_jacobian*"], False, plan)
    assert jacs == [n for n, *_ in plan]
    _, jacs = C.select_functions(base, [], True, plan)                   # default: everything
    assert jacs == [n for n, *_ in plan]
    with pytest.raises(ConfigError, match="'quat_rotate_jacobian_w' matches no function"):
        C.select_functions(base, ["quat_rotate_jacobian_w"], True, plan)


def test_jacobians_key_round_trips():
    for text, value in (("", True), ("jacobians = false", False), ('jacobians = "tangent"', "tangent")):
        cfg = parse(text)
        assert cfg.jacobians == value and parse(C.to_toml(cfg)).jacobians == value


def _cli(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "derive", *map(str, args)], capture_output=True, text=True,
                          env=ENV, cwd=cwd or ROOT, timeout=600)


def test_cli_bad_config_exits_2_and_writes_nothing(tmp_path):
    cfg = tmp_path / "bad.toml"
    cfg.write_text('dcm = "passive"\n')
    out = tmp_path / "lib"
    res = _cli("--config", cfg, "--out", out)
    assert res.returncode == 2 and "dcm = 'passive'" in res.stderr
    assert not out.exists() and sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]
    assert _cli("--config", cfg).returncode == 2                          # --out is required


def test_cli_refuses_to_replace_a_foreign_directory(tmp_path):
    cfg = tmp_path / "ok.toml"
    cfg.write_text("")
    out = tmp_path / "mine"
    out.mkdir()
    (out / "notes.txt").write_text("keep")
    res = _cli("--config", cfg, "--out", out)
    assert res.returncode == 2 and "refusing" in res.stderr
    assert (out / "notes.txt").read_text() == "keep"


# ---------------------------------------------------------------- default = generated/
class _SkipMapChecks:
    """configured.symbolic's stage runner without the (identity) map's proofs and checks."""
    def run(self, name, fn, *args):
        return 0 if name in ("prove map", "check map") else fn(*args)


@pytest.fixture(scope="module")
def default_path(derivation, canonical_base):
    """The registry of the default configuration through --config's path: the canonical kernels
    without Jacobians, mapped (identity), subset, then the Jacobian pass (configured.POST_PASSES)."""
    from derive import configured
    return configured.symbolic(_SkipMapChecks(), parse(""), (derivation[1], canonical_base))["reg_c"]


def test_default_config_path_builds_the_same_kernels(registry, default_path):
    """Issue 12 x 14: the Jacobians derived after the map equal those of kernels.build, in order."""
    assert default_path.names() == registry.names()
    for k in registry:
        got = default_path[k.name]
        assert (got.doc, got.jacobian_of, got.nan_at, got.results) == (k.doc, k.jacobian_of, k.nan_at, k.results), \
            k.name
        assert [repr(s) for s in got.steps] == [repr(s) for s in k.steps], k.name


def test_default_config_emits_generated(registry, default_path, tmp_path):
    from derive import configured, emit_c, emit_numpy
    from derive.convention_map import convention_registry
    assert convention_registry(registry, Convention()) is registry
    cfg = parse("")
    emit_c.emit(default_path, tmp_path, style=configured._c_style(cfg))
    gen = ROOT / "generated"
    for f in ("attitude.h", "attitude_f64.c", "attitude_f32.c"):      # the file names (not the templates')
        want = re.sub(r"(?<![\w/])attitude(?=(\.h|_f32\.c|_f64\.c)(?!\.j2))", "att_attitude",
                      (gen / "c" / f).read_text()).replace("ATTITUDE_H", "ATT_ATTITUDE_H")
        assert (tmp_path / "c" / f"att_{f}").read_text() == want, f
    files = emit_numpy.render(default_path, package="attitude",
                              package_conventions=configured._package_conventions(cfg.convention))
    for name, text in files.items():
        assert text == (gen / "python" / "attitude" / name).read_text(), name


# ---------------------------------------------------------------- one configured library
JPL = """quaternion_order = "xyzw"
quaternion_algebra = "jpl"
dcm = "reference_to_body"
matrix_storage = "column_major"
euler_angle_order = "reversed"
prefix = "msckf_"
python_package = "msckf_att"
c_style = "header_only"
functions = ["quat_integrate", "quat_to_dcm", "quat_rotate", "euler_zyx_to_dcm"]
"""


@pytest.fixture(scope="module")
def jpl_lib(tmp_path_factory):
    from derive.cbuild import find_compiler
    if find_compiler() is None:
        pytest.skip("no C compiler: the command compiles and runs its C test")
    tmp = tmp_path_factory.mktemp("cfg")
    (tmp / "jpl.toml").write_text(JPL)
    res = _cli("--config", tmp / "jpl.toml", "--out", tmp / "lib")
    assert res.returncode == 0, res.stderr
    return tmp / "lib"


@pytest.fixture(scope="module")
def jpl_pkg(jpl_lib):
    sys.path.insert(0, str(jpl_lib / "python"))
    try:
        yield importlib.import_module("msckf_att")
    finally:
        sys.path.remove(str(jpl_lib / "python"))
        for m in [m for m in sys.modules if m.split(".")[0] == "msckf_att"]:
            del sys.modules[m]


def test_layout_and_resolved_config(jpl_lib):
    assert sorted(p.name for p in (jpl_lib / "c").iterdir()) == ["msckf_attitude.h"]     # header only
    pkg = jpl_lib / "python" / "msckf_att"
    assert {"__init__.py", "_numpy.py", "casadi.py"} <= {p.name for p in pkg.iterdir()}
    stems = {p.stem for p in (pkg / "casadi_functions").iterdir()}
    functions = {"quat_integrate", "rotvec_to_quat", "quat_multiply", "quat_normalize", "quat_to_dcm", "quat_rotate",
                 "euler_zyx_to_dcm"}
    assert {s for s in stems if "jacobian" not in s} == functions
    assert {"quat_rotate_jacobian_q", "quat_rotate_tangent_jacobian_q", "quat_multiply_jacobian_p"} <= stems
    assert all(any(s.startswith(f + "_") for f in functions) for s in stems - functions)   # their Jacobians
    assert {"attitude_test.c", "vectors_f64.txt", "reference_f32.txt"} <= {p.name for p in (jpl_lib / "test").iterdir()}
    resolved = parse((jpl_lib / "config.toml").read_text())
    assert resolved == parse(JPL) and resolved.precisions == ("f64", "f32")
    doc = (jpl_lib / "docs" / "conventions.md").read_text()
    assert "JPL: i (x) j = -k" in doc and "C_n^b(q (x) p) = C_n^b(q) C_n^b(p)" in doc
    assert not list(jpl_lib.parent.glob(".lib.derive-*"))                # staging removed


def test_jpl_product_rule_and_composition(jpl_pkg):
    i, j, k = (np.eye(4)[n] for n in range(3))          # x, y, z units of [x, y, z, w]
    np.testing.assert_array_equal(jpl_pkg.quat_multiply(i, j), -k)
    np.testing.assert_array_equal(jpl_pkg.quat_multiply(j, i), k)
    rng = np.random.default_rng(14)
    q, p = (v / np.linalg.norm(v) for v in rng.normal(size=(2, 4)))
    C = jpl_pkg.quat_to_dcm
    np.testing.assert_allclose(C(jpl_pkg.quat_multiply(q, p)), C(q) @ C(p), atol=1e-14)
    assert jpl_pkg.backend == "numpy"


def test_against_scipy(jpl_pkg):
    from scipy.spatial.transform import Rotation
    rng = np.random.default_rng(5)
    q = rng.normal(size=(20, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    Cbn = Rotation.from_quat(q).as_matrix()              # scipy: scalar-last, C_b^n (active)
    np.testing.assert_allclose(jpl_pkg.quat_to_dcm(q), np.swapaxes(Cbn, 1, 2), atol=1e-15)
    v = rng.normal(size=(20, 3))
    np.testing.assert_allclose(jpl_pkg.quat_rotate(q, v), np.einsum("nji,nj->ni", Cbn, v), atol=1e-14)
    ypr = rng.uniform(-1, 1, (20, 3))                    # intrinsic zyx, stored reversed [roll, pitch, yaw]
    R = Rotation.from_euler("ZYX", ypr).as_matrix()
    np.testing.assert_allclose(jpl_pkg.euler_zyx_to_dcm(ypr[:, ::-1]), np.swapaxes(R, 1, 2), atol=1e-15)


def test_composite_kernel_keeps_its_physical_meaning(jpl_pkg):
    """quat_integrate calls quat_multiply: in JPL its call is mapped so the attitude still moves
    in the body frame, C_b^n(t + dt) = C_b^n(t) exp([omega dt]x) (scipy: R * from_rotvec)."""
    from scipy.spatial.transform import Rotation
    rng = np.random.default_rng(9)
    q = rng.normal(size=(10, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    w, dt = rng.normal(size=(10, 3)), 0.3
    want = (Rotation.from_quat(q) * Rotation.from_rotvec(w * dt)).as_quat()
    got = jpl_pkg.quat_integrate(q, w, dt)
    np.testing.assert_allclose(got * np.sign(np.sum(got * want, axis=1, keepdims=True)), want, atol=1e-14)


def test_header_only_c_compiles_and_agrees(jpl_lib, tmp_path):
    """A caller of the static inline header, strict flags; column-major C_n^b of quat_to_dcm."""
    from derive.cbuild import find_compiler
    cc = find_compiler()
    if cc is None:
        pytest.skip("no C compiler")
    src = tmp_path / "use.c"
    src.write_text('#include "msckf_attitude.h"\n'
                   "double use(const double q[4], int k) { double R[9]; msckf_quat_to_dcm_f64(q, R); return R[k]; }\n")
    lib = tmp_path / "libuse.so"
    res = subprocess.run([*cc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-fPIC", "-shared",
                          "-I", str(jpl_lib / "c"), "-o", str(lib), str(src), "-lm"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    use = ctypes.CDLL(str(lib)).use
    use.restype, use.argtypes = ctypes.c_double, [ctypes.POINTER(ctypes.c_double), ctypes.c_int]
    from scipy.spatial.transform import Rotation
    q = np.array([0.1, -0.5, 0.3, 0.8])
    q /= np.linalg.norm(q)
    Cnb = Rotation.from_quat(q).as_matrix().T
    got = [use(q.ctypes.data_as(ctypes.POINTER(ctypes.c_double)), k) for k in range(9)]
    np.testing.assert_allclose(got, Cnb.flatten(order="F"), atol=1e-15)


def test_c_check_names_the_function(registry):
    from derive import ctest
    from derive.convention_map import subset
    from derive.proof import DerivationError
    reg = subset(registry, ["quat_conjugate"])
    vecs = ctest.vectors(reg, ("f64",))
    rows = vecs["f64"]["quat_conjugate"]
    good = [[float(x) for x in ref["qc"]] for _, ref in rows]
    assert max(ctest.check(reg, vecs, {"quat_conjugate_f64": good}).values()) == 0
    bad = [list(r) for r in good]
    bad[1][2] += 1e-12
    with pytest.raises(DerivationError, match="quat_conjugate \\(f64\\) output qc"):
        ctest.check(reg, vecs, {"quat_conjugate_f64": bad})


def test_c_check_of_jacobians_uses_differences(registry):
    """The C test's Jacobian reference (ctest_jacobians: central differences of the base kernel,
    the tangent ones along the error quaternion) accepts the kernel's own values and rejects a
    wrong entry and the tangent Jacobian of the other perturbation side (q (x) dq vs dq (x) q)."""
    from derive import ctest
    from derive.convention_map import subset
    from derive.evaluate import Interpreter
    from derive.proof import DerivationError
    from derive.convention_jacobians import closure
    names = ["quat_rotate", "quat_rotate_jacobian_q", "quat_rotate_tangent_jacobian_q"]
    reg = subset(registry, closure(registry, names))     # the tangent J calls quat_to_dcm (tangent_forms)
    vecs = ctest.vectors(reg, ("f64",))
    ip = Interpreter(reg, "f64", 40)
    out = {f"{n}_f64": [[float(v) for a in reg[n].outputs for v in ip.run(n, *xs)[a.name]]
                        for xs, _ in vecs["f64"][n]] for n in reg.names()}
    worst = ctest.check(reg, vecs, out)
    assert max(worst[n, "f64"] for n in names[1:]) < 2
    bad = {**out, "quat_rotate_jacobian_q_f64": [list(r) for r in out["quat_rotate_jacobian_q_f64"]]}
    bad["quat_rotate_jacobian_q_f64"][0][5] += 1e-9
    with pytest.raises(DerivationError, match="quat_rotate_jacobian_q \\(f64\\)"):
        ctest.check(reg, vecs, bad)
    left = []          # d/d dtheta of R(exp(dtheta/2) (x) q) v = [R v]x, the other side's Jacobian
    for xs, _ in vecs["f64"]["quat_rotate_tangent_jacobian_q"]:
        w = [float(x) for x in ip.run("quat_rotate", *xs)["v_rot"]]
        left.append([0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0])
    with pytest.raises(DerivationError, match="quat_rotate_tangent_jacobian_q \\(f64\\)"):
        ctest.check(reg, vecs, {**out, "quat_rotate_tangent_jacobian_q_f64": left})
