"""Issue 14: `python -m derive --config FILE --out DIR` in every convention,
checked against tests/convention_oracle.py (mpmath closed forms with the
convention applied by the test, not by the generator).

* all 16 combinations of quaternion_order x quaternion_algebra x dcm x
  matrix_storage on a fast subset of functions; three configurations with all
  functions (default conventions with another prefix and package, ROS/Eigen,
  MSCKF); C compiled with -std=c99 -Wall -Wextra -Werror -pedantic, called
  through ctypes at edge points (zero rotation, 180 degrees, gimbal lock) and
  random points; the NumPy module of DIR and its CasADi module for a few;
* every other key: prefix, python_package, precisions = ["f32"], functions
  (globs, callees follow), euler_angle_order = "reversed", c_style =
  "header_only" (two translation units, no duplicate symbols); bad keys;
* the JPL facts of the issue: i (x) j = -k, C(q (x) p) = C(q) C(p) with
  reference_to_body, reversed composition for the mixed pairs;
* the Jacobian kernels (issue 12) against tests/jacobian_oracle.py (central
  differences of the oracle, the tangent perturbation applied by the test):
  those of quat_rotate / quat_to_dcm / quat_to_euler_zyx in the 16
  combinations, every Jacobian of the MSCKF configuration.

Each configuration is generated once per session (the `generated` fixture)."""
import itertools
import os
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import jacobian_oracle as JO
from derive import jacobian_metrics as JM
from config_harness import EPS, CLib, stored_rows
from convention_oracle import SIGNATURES, Convention

ROOT = Path(__file__).resolve().parents[1]
SUBSET = ["quat_multiply", "quat_rotate", "quat_to_dcm", "dcm_to_quat", "rotvec_to_quat", "quat_to_rotvec",
          "euler_zyx_to_dcm", "quat_to_euler_zyx", "quat_derivative", "dcm_derivative"]
# their Jacobians (patterns naming Jacobians select them; jacobians = false: no others)
JSUB = ["quat_rotate_*jacobian*", "quat_to_dcm_*jacobian*", "quat_to_euler_zyx_*jacobian*"]
KEYS = ("quaternion_order", "quaternion_algebra", "dcm", "matrix_storage")
COMBOS = list(itertools.product(("wxyz", "xyzw"), ("hamilton", "jpl"), ("body_to_reference", "reference_to_body"),
                                ("row_major", "column_major")))
EXAMPLES = ROOT / "examples" / "config"          # the configurations of docs/conventions-guide.md
FULL = {     # every Jacobian in the MSCKF configuration (the others: the base functions, test time)
    "default": {"prefix": "dflt_", "python_package": "attitude_dflt", "jacobians": False},
    "ros": {**tomllib.loads((EXAMPLES / "ros_eigen.toml").read_text()), "jacobians": False},
    "msckf": tomllib.loads((EXAMPLES / "msckf.toml").read_text()),
}
BOUND = 8      # eps: the conversions are within 4 eps of mpmath in the default convention
# combo{i}: i = 8 order + 4 algebra + 2 dcm + storage (0: wxyz, hamilton, body_to_reference, row_major)
CONFIGS = {f"combo{i}": {"prefix": f"c{i}_", "python_package": f"attitude_c{i}", "functions": SUBSET + JSUB,
                         "jacobians": False, **dict(zip(KEYS, combo))} for i, combo in enumerate(COMBOS)}
CONFIGS.update(FULL)
CONFIGS.update({
    "f32": {"prefix": "s_", "python_package": "attitude_s", "precisions": ["f32"], "quaternion_order": "xyzw",
            "functions": ["quat_to_dcm", "dcm_to_quat", "quat_multiply"], "jacobians": False},
    "glob": {"prefix": "g_", "python_package": "attitude_g", "functions": ["rpy_*", "quat_to_euler_z?x"],
             "jacobians": False},
    "reversed": {"prefix": "r_", "python_package": "attitude_r", "euler_angle_order": "reversed",
                 "dcm": "reference_to_body", "functions": ["*euler_zyx*", "*euler_zxz*", "rpy_to_dcm", "dcm_to_att",
                                                           "omega_to_rpy_rates"], "jacobians": False},
    "header_only": {"prefix": "h_", "python_package": "attitude_h", "c_style": "header_only", "dcm": "reference_to_body",
                    "quaternion_algebra": "jpl", "functions": ["quat_multiply", "quat_to_dcm", "euler_zyx_to_quat"]},
})


def toml(config):
    def value(v):
        if isinstance(v, bool):
            return str(v).lower()
        return "[" + ", ".join(f'"{x}"' for x in v) + "]" if isinstance(v, list) else f'"{v}"'
    return "".join(f"{k} = {value(v)}\n" for k, v in config.items())


def run_derive(config_text, out, tmp, wait=True):
    """The command itself, in a subprocess (Popen when not `wait`)."""
    cfg = Path(tmp) / "config.toml"
    cfg.write_text(config_text)
    cmd = [sys.executable, "-m", "derive", "--config", str(cfg), "--out", str(out)]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    if not wait:
        return subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)


class SharedStages:
    """derive.configured's stage runner, sharing across the session what does not depend
    on the configuration (the canonical derive / verify / registry) and the derivation in a
    convention per Convention: every configuration still runs its own proofs, emitters and
    C test program."""
    cache = {}

    def run(self, name, fn, *args):
        key = name if name in ("derive", "verify", "registry") else (name, args[-1]) if name == "convention" else None
        if key is None:
            return fn(*args)
        if key not in self.cache:
            self.cache[key] = fn(*args)
        return self.cache[key]


def build_in_process(config, out):
    """What `python -m derive --config` does (configured.build, then the atomic install),
    with SharedStages."""
    from derive import config as cfgmod
    from derive import configured
    cfg = cfgmod.parse(toml(config))
    staging = configured.new_staging(out)
    configured.build(staging, cfg, SharedStages())
    configured.install(out, staging)


CLI = "ros"      # generated by the command itself (a subprocess started with the session)


@pytest.fixture(scope="session")
def generated(tmp_path_factory):
    """name -> output directory (generated on first use; CLI's subprocess runs meanwhile)."""
    dirs, root = {}, tmp_path_factory.mktemp("configs")
    proc = run_derive(toml(CONFIGS[CLI]), root / CLI / "out", root, wait=False)

    def get(name):
        if name not in dirs:
            out = root / name / "out"
            if name == CLI:
                log, _ = proc.communicate(timeout=900)
                assert proc.returncode == 0, f"{name}: exit {proc.returncode}\n{log[-4000:]}"
                assert "installed into" in log, log[-2000:]
            else:
                build_in_process(CONFIGS[name], out)
            dirs[name] = out
        return dirs[name]
    yield get
    if proc.poll() is None:
        proc.kill()


@pytest.fixture(scope="session")
def clibs(generated, tmp_path_factory):
    libs = {}

    def get(name):
        if name not in libs:
            cfg = CONFIGS[name]
            libs[name] = CLib(generated(name) / "c", cfg["prefix"], cfg.get("c_style") == "header_only",
                              tmp_path_factory.mktemp(f"{name}_lib"))
        return libs[name]
    return get


def check_c(lib, conv, names, precisions=("f64", "f32"), seed=14):
    """Worst error (eps) per function over edge and random rows; asserts BOUND."""
    rng, worst, bad = np.random.default_rng(seed), {}, []
    for prec in precisions:
        for name in names:
            kind = SIGNATURES[name][1]
            for row in stored_rows(conv, name, prec, rng, n=6):
                got = lib.call(name, prec, row)[0]
                err = conv.error(kind, got, conv.expected(name, *row), EPS[prec])
                worst[name, prec] = max(worst.get((name, prec), 0.0), err)
                if not err <= BOUND:
                    bad.append((name, prec, [list(x) if np.ndim(x) else x for x in row], list(got),
                                [float(v) for v in conv.expected(name, *row)], err))
    assert not bad, f"{len(bad)} rows over {BOUND} eps, first: {bad[:3]}"
    return worst


def functions_of(lib, precision="f64"):
    return set(lib.protos.get(precision, {}))


@pytest.mark.parametrize("name", [n for n in CONFIGS if n.startswith("combo")],
                         ids=lambda n: "-".join(CONFIGS[n][k] for k in KEYS))
def test_combination(clibs, name):
    lib, conv = clibs(name), Convention(CONFIGS[name])
    assert set(SUBSET) <= functions_of(lib), sorted(set(SUBSET) - functions_of(lib))
    worst = check_c(lib, conv, SUBSET)
    print(f"\n[{name}] max {max(worst.values()):.2f} eps")


def check_jacobians(lib, conv, precisions=("f64",), rows=slice(None), seed=12):
    """Worst error (eps) per Jacobian kernel of the library against tests/jacobian_oracle.py."""
    rng, worst, bad = np.random.default_rng(seed), {}, []
    jacs = JO.jacobians_of(lib.protos["f64"])
    assert jacs, "no Jacobian kernels"
    for prec in precisions:
        for name, (base, index, tangent) in jacs.items():
            out_kind = SIGNATURES[base][1]
            for row in stored_rows(conv, base, prec, rng, n=2)[rows]:
                y, got = lib.call(base, prec, row)[0], lib.call(name, prec, row)[0]
                dirs, cols = JO.reference(conv, base, index, tangent, row, align=y)
                big = max(abs(float(v)) for c in cols for v in c)
                if out_kind.startswith(("euler", "rpy", "att")) and (not np.isfinite(big) or big > 1e6):
                    continue                       # gimbal lock: no derivative (NaN entries), or J ~ 1 / distance
                err = JO.error(got, dirs, cols, EPS[prec], base, row)     # derive/jacobian_metrics
                worst[name, prec] = max(worst.get((name, prec), 0.0), err)
                if not err <= JM.bound(base, prec):
                    bad.append((name, prec, [list(x) if np.ndim(x) else x for x in row], err))
    assert not bad, f"{len(bad)} rows over the Jacobian bound (derive/jacobian_metrics), first: {bad[:3]}"
    return worst


@pytest.mark.parametrize("name", [n for n in CONFIGS if n.startswith("combo")],
                         ids=lambda n: "-".join(CONFIGS[n][k] for k in KEYS))
def test_jacobians_in_every_combination(clibs, name):
    lib, conv = clibs(name), Convention(CONFIGS[name])
    jacs = set(JO.jacobians_of(lib.protos["f64"]))
    assert jacs == {"quat_rotate_jacobian_q", "quat_rotate_jacobian_v", "quat_rotate_tangent_jacobian_q",
                    "quat_to_dcm_jacobian", "quat_to_dcm_tangent_jacobian", "quat_to_euler_zyx_jacobian",
                    "quat_to_euler_zyx_tangent_jacobian"}, sorted(jacs)      # and no other Jacobian
    worst = check_jacobians(lib, conv)
    print(f"\n[{name}] Jacobians max {max(worst.values()):.2f} eps")


def test_msckf_every_jacobian(clibs):
    lib, conv = clibs("msckf"), Convention(CONFIGS["msckf"])
    worst = check_jacobians(lib, conv, rows=slice(None, None, 2))
    print(f"\n[msckf] {len(worst)} Jacobians, max {max(worst.values()):.2f} eps")


@pytest.mark.parametrize("name", list(FULL))
def test_all_functions(clibs, name):
    lib, conv = clibs(name), Convention(CONFIGS[name])
    names = sorted(functions_of(lib))
    assert set(SIGNATURES) - {"quat_inverse_rotate"} <= set(names), "not every function was generated"
    jacs = JO.jacobians_of(lib.protos["f64"])
    known = [n for n in names if n in SIGNATURES or n in jacs]
    assert known == names, f"functions the oracle does not know: {set(names) - set(known)}"
    names = [n for n in names if n not in jacs]
    worst = check_c(lib, conv, names)
    print(f"\n[{name}] {len(names)} functions, max {max(worst.values()):.2f} eps")


@pytest.mark.parametrize("name", ["msckf", "combo5"])
def test_jpl_product_and_composition(clibs, name):
    """i (x) j = -k; with reference_to_body C(q (x) p) = C(q) C(p); mixed pairs C(p) C(q)."""
    cfg = CONFIGS[name]
    lib, conv = clibs(name), Convention(cfg)
    assert cfg["quaternion_algebra"] == "jpl"
    unit = {a: np.array(conv.store("quat", [0, *[1.0 if b == a else 0.0 for b in "ijk"]])) for a in "ijk"}
    np.testing.assert_array_equal(lib.call("quat_multiply", "f64", [unit["i"], unit["j"]])[0], -unit["k"])
    order = "F" if cfg.get("matrix_storage") == "column_major" else "C"
    rng = np.random.default_rng(5)
    for _ in range(5):
        q, p = (x / np.linalg.norm(x) for x in rng.normal(size=(2, 4)))
        C = {k: lib.call("quat_to_dcm", "f64", [x])[0].reshape(3, 3, order=order) for k, x in (("q", q), ("p", p))}
        Cqp = lib.call("quat_to_dcm", "f64", [lib.call("quat_multiply", "f64", [q, p])[0]])[0].reshape(3, 3, order=order)
        same = cfg.get("dcm") == "reference_to_body"
        np.testing.assert_allclose(Cqp, C["q"] @ C["p"] if same else C["p"] @ C["q"], atol=1e-14)


@pytest.mark.parametrize("a, b", [("combo0", "combo3"), ("combo4", "combo7")])
def test_transposed_column_major_shares_the_memory(clibs, a, b):
    """C_n^b column-major is C_b^n row-major: the two libraries agree bit for bit (guide)."""
    rng, conv = np.random.default_rng(9), Convention(CONFIGS[a])
    for name in SUBSET:
        for row in stored_rows(conv, name, "f64", rng, n=3):
            np.testing.assert_array_equal(clibs(a).call(name, "f64", row)[0], clibs(b).call(name, "f64", row)[0])


def test_precisions_f32_only(generated, clibs):
    out, lib = generated("f32"), clibs("f32")
    assert not functions_of(lib, "f64") and functions_of(lib, "f32") == set(CONFIGS["f32"]["functions"])
    assert not list((out / "c").glob("*_f64.c")), sorted(p.name for p in (out / "c").iterdir())
    check_c(lib, Convention(CONFIGS["f32"]), CONFIGS["f32"]["functions"], precisions=("f32",))


def test_prefix_package_and_layout(generated):
    out, cfg = generated("default"), CONFIGS["default"]
    assert (out / "c" / f"{cfg['prefix']}attitude.h").is_file()
    assert {p.name for p in (out / "c").glob("*.c")} == {f"{cfg['prefix']}attitude_f64.c", f"{cfg['prefix']}attitude_f32.c"}
    pkg = out / "python" / cfg["python_package"]
    assert (pkg / "__init__.py").is_file() and (pkg / "casadi.py").is_file()
    assert len(list((pkg / "casadi_functions").glob("*.casadi"))) >= len(SIGNATURES) - 1
    assert (out / "docs" / "conventions.md").is_file() and (out / "config.toml").is_file()
    assert list((out / "test").iterdir()), "no C test program in DIR/test"
    text = (out / "c" / f"{cfg['prefix']}attitude.h").read_text()
    assert "att_quat_to_dcm_f64" not in text and f"{cfg['prefix']}quat_to_dcm_f64" in text


def test_toolkit_docs_in_the_convention(generated):
    """The SO(3) toolkit's formulas are written in the library's algebra and DCM direction (MSCKF:
    JPL, C_n^b): boxplus is exp(dtheta/2) (x) q there, dcm_boxplus exp(-[dtheta]x) R."""
    cfg = CONFIGS["msckf"]
    text = " ".join((generated("msckf") / "c" / f"{cfg['prefix']}attitude.h").read_text().replace("*", " ").split())
    assert "qp exp(dtheta/2) (x) q (JPL)" in text and "log(q1 (x) q0 ) (JPL)" in text
    assert "Rp exp(-[dtheta]x) R" in text and "log(R0 R1^T)" in text
    assert "R(q) a/|a| = b/|b|;" not in text


def test_functions_glob_and_callees(generated, clibs):
    """functions = ["rpy_*", "quat_to_euler_z?x"]: the glob matches, plus whatever they call
    (every called {prefix}NAME is declared: the strict build would fail otherwise) and nothing else."""
    import fnmatch
    import re
    cfg, lib = CONFIGS["glob"], clibs("glob")
    names = functions_of(lib)
    wanted = {n for n in SIGNATURES if any(fnmatch.fnmatchcase(n, g) for g in cfg["functions"])}
    assert wanted <= names
    code = "".join(p.read_text() for p in (generated("glob") / "c").glob("*.c"))
    called = set(re.findall(rf"\b{cfg['prefix']}(\w+)_f(?:64|32)\s*\(", code))
    assert names == wanted | called, (sorted(names - wanted - called), sorted(called - names))
    check_c(lib, Convention(cfg), sorted(names))


def test_euler_angle_order_reversed(clibs):
    """Sequence-order functions store [a3, a2, a1] (zyx: [roll, pitch, yaw]); rpy / att keep theirs."""
    cfg = CONFIGS["reversed"]
    lib = clibs("reversed")
    check_c(lib, Convention(cfg), sorted(functions_of(lib)))
    rpy = np.array([0.3, -0.7, 2.1])
    np.testing.assert_allclose(lib.call("euler_zyx_to_dcm", "f64", [rpy])[0], lib.call("rpy_to_dcm", "f64", [rpy])[0],
                               atol=2e-16)


HEADER_MAIN = """#include "{h}"
#include <stdio.h>
double other(void);
int main(void) {{ double p[4] = {{0, 1, 0, 0}}, q[4] = {{0, 0, 1, 0}}, r[4];
  {prefix}quat_multiply_f64(p, q, r); printf("%.17g %.17g %.17g %.17g %.17g\\n", r[0], r[1], r[2], r[3], other());
  return 0; }}
"""
HEADER_OTHER = """#include "{h}"
double other(void) {{ double R[9], q[4] = {{1, 0, 0, 0}}; {prefix}quat_to_dcm_f64(q, R); return R[0]; }}
"""


def test_header_only_two_translation_units(generated, clibs, tmp_path):
    """c_style = header_only: no .c files; the header in two translation units links
    without duplicate symbols (static inline) under the strict flags; values checked."""
    from toolchain import host_cc
    cfg, out = CONFIGS["header_only"], generated("header_only") / "c"
    assert not list(out.glob("*.c"))
    h = f"{cfg['prefix']}attitude.h"
    srcs = [tmp_path / "main.c", tmp_path / "other.c"]
    srcs[0].write_text(HEADER_MAIN.format(h=h, prefix=cfg["prefix"]))
    srcs[1].write_text(HEADER_OTHER.format(h=h, prefix=cfg["prefix"]))
    exe = tmp_path / "two"
    res = subprocess.run([*host_cc(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", f"-I{out}",
                          *map(str, srcs), "-o", str(exe), "-lm"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    vals = [float(x) for x in subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()]
    conv = Convention(cfg)
    k = conv.store("quat", [0, 0, 0, 1])
    assert vals[:4] == [-v for v in k] and vals[4] == 1.0     # JPL: i (x) j = -k
    check_c(clibs("header_only"), conv, cfg["functions"])


# ------------------------------------------------------------------ Python targets
def import_package(out, package):
    sys.path.insert(0, str(out / "python"))
    try:
        import importlib
        return importlib.import_module(package)
    finally:
        sys.path.pop(0)


def numpy_arg(kind, flat, storage):
    """NumPy / CasADi take a matrix as its 3x3 array (entry (i, j) at [i, j]); flat in storage order."""
    if kind in ("dcm", "anydcm", "matrix", "dcmdot"):
        return np.asarray(flat).reshape(3, 3, order="F" if storage == "column_major" else "C")
    return flat


@pytest.mark.parametrize("name", ["ros", "msckf", "combo11"])
def test_numpy_module(generated, name):
    cfg = CONFIGS[name]
    mod, conv = import_package(generated(name), cfg["python_package"]), Convention(cfg)
    storage, rng, bad = cfg.get("matrix_storage", "row_major"), np.random.default_rng(3), []
    for fn in SUBSET:
        ins, out_kind = SIGNATURES[fn]
        for row in stored_rows(conv, fn, "f64", rng, n=4):
            got = np.asarray(getattr(mod, fn)(*[numpy_arg(k, x, storage) for k, x in zip(ins, row)]))
            flat = got.ravel(order="F" if storage == "column_major" and got.ndim == 2 else "C")
            err = conv.error(out_kind, flat, conv.expected(fn, *row), EPS["f64"])
            if not err <= BOUND:
                bad.append((fn, err))
    assert not bad, bad[:5]


@pytest.mark.parametrize("name", ["msckf", "combo6"])
def test_casadi_module(generated, name):
    import casadi
    cfg = CONFIGS[name]
    import_package(generated(name), cfg["python_package"])
    cas = import_package(generated(name), f"{cfg['python_package']}.casadi")
    conv, storage, rng, bad = Convention(cfg), cfg.get("matrix_storage", "row_major"), np.random.default_rng(4), []
    for fn in ("quat_multiply", "quat_rotate", "quat_to_dcm", "dcm_to_quat", "dcm_derivative"):
        ins, out_kind = SIGNATURES[fn]
        for row in stored_rows(conv, fn, "f64", rng, n=3):
            got = np.array(getattr(cas, fn)(*[casadi.DM(numpy_arg(k, x, storage)) for k, x in zip(ins, row)]))
            flat = got.ravel(order="F" if storage == "column_major" and got.shape == (3, 3) else "C")
            err = conv.error(out_kind, flat, conv.expected(fn, *row), EPS["f64"])
            if not err <= BOUND:
                bad.append((fn, err))
        saved = casadi.Function.load(str(generated(name) / "python" / cfg["python_package"] / "casadi_functions"
                                         / f"{fn}.casadi"))
        assert saved.n_in() == len(ins)
    assert not bad, bad[:5]


# ------------------------------------------------------------------ bad configurations
@pytest.mark.parametrize("text, key", [('quaternion_algebra = "shuster"\n', "quaternion_algebra"),
                                       ('matrix_storage = "diagonal"\n', "matrix_storage"),
                                       ('quaternion_ordr = "xyzw"\n', "quaternion_ordr")])   # all keys: test_config.py
def test_bad_config_exits_2_naming_the_key(tmp_path, text, key):
    res = run_derive(text, tmp_path / "out", tmp_path)
    assert res.returncode == 2, (res.returncode, res.stderr[-2000:])
    assert key in res.stderr + res.stdout
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


# ------------------------------------------------------------------ the guide's examples
GUIDE = ROOT / "docs" / "conventions-guide.md"


def guide_block(lang, marker):
    import re
    blocks = [b for b in re.findall(rf"```{lang}\n(.*?)```", GUIDE.read_text(), flags=re.S) if marker in b]
    assert len(blocks) == 1, (lang, marker, len(blocks))
    return blocks[0]


def test_guide_config_blocks_are_the_example_files():
    for name, path in (("ros", "ros_eigen.toml"), ("msckf", "msckf.toml")):
        block = guide_block("toml", f'prefix = "{CONFIGS[name]["prefix"]}"')
        tested = {k: v for k, v in CONFIGS[name].items() if name != "ros" or k != "jacobians"}  # ros: no J (time)
        assert tomllib.loads(block) == tomllib.loads((EXAMPLES / path).read_text()) == tested


def test_guide_eigen_example_runs(generated, tmp_path):
    """The ROS/Eigen program of the guide, built against the generated ros_ library and Eigen."""
    from toolchain import cxx, host_cc
    out = generated("ros") / "c"
    src = tmp_path / "ros.cpp"
    src.write_text(guide_block("cpp", "ros_attitude.h"))
    obj = tmp_path / "lib.o"
    subprocess.run([*host_cc(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-c",
                    str(out / "ros_attitude_f64.c"), "-o", str(obj)], check=True)
    compile_cmd, _ = cxx()
    exe = tmp_path / "ros"
    res = subprocess.run([*compile_cmd, "-std=c++14", "-I/usr/include/eigen3", f"-I{out}", str(src), str(obj),
                          "-o", str(exe), "-lm"], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert subprocess.run([str(exe)]).returncode == 0


def test_guide_msckf_example_runs(generated, tmp_path):
    """The JPL/MSCKF program of the guide: i j = -k, the error quaternion on the left."""
    from toolchain import host_cc
    out = generated("msckf") / "c"
    src = tmp_path / "msckf.c"
    src.write_text(guide_block("c", "JPL: i j = -k"))
    exe = tmp_path / "msckf"
    res = subprocess.run([*host_cc(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", f"-I{out}",
                          str(src), str(out / "msckf_attitude_f64.c"), "-o", str(exe), "-lm"], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    assert subprocess.run([str(exe)]).returncode == 0


def test_guide_msckf_gravity_update_runs(generated, tmp_path):
    """The guide's EKF gravity update: H from the tangent Jacobian equals [C(q_hat) g]x and one update
    with the JPL error quaternion on the left corrects the tilt."""
    from toolchain import host_cc
    out = generated("msckf") / "c"
    src = tmp_path / "ekf.c"
    src.write_text(guide_block("c", "gravity measurement update"))
    exe = tmp_path / "ekf"
    res = subprocess.run([*host_cc(), "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", f"-I{out}",
                          str(src), str(out / "msckf_attitude_f64.c"), "-o", str(exe), "-lm"], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr
    assert subprocess.run([str(exe)]).returncode == 0


def test_functions_matching_nothing_is_an_error(generated, tmp_path):
    """(in process: the command finds it after the canonical derivation, exit 2 naming the key)"""
    from derive import config as cfgmod
    from derive import configured
    generated("combo0")                       # the shared stages exist
    cfg = cfgmod.parse('functions = ["quat_to_dcm", "no_such_function*"]\n')
    with pytest.raises(cfgmod.ConfigError, match="functions"):
        configured.build(configured.new_staging(tmp_path / "x"), cfg, SharedStages())
