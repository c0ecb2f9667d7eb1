"""python -m derive: a failed identity, a template that renders invalid C or a
broken Jinja template exits 1 naming it and installs nothing; the check stage
compiles and runs the emitted C and CasADi; --out DIR writes (and --check
compares) DIR; outside a source tree it refuses; SIGTERM cleans up.  No test
here writes the repo's generated/ or docs/ (checked after every test): runs
go to a tmp --out or a copy of the tree."""
import os
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import jinja2
import numpy as np
import pytest

from derive import __main__ as cli
from derive import euler, selfcheck, so3
from derive.proof import DerivationError

ROOT = Path(__file__).resolve().parents[1]
TREE = ("derive", "templates", "pyproject.toml", "generated", "docs")


def _snapshot(root):
    files = [p for p in (root / "generated").rglob("*") if p.is_file() and "__pycache__" not in p.parts]
    files += [root / "docs" / d for d in cli.DOCS if (root / "docs" / d).exists()]
    return {p.relative_to(root).as_posix(): p.read_bytes() for p in files}


def _temporaries(root):
    return sorted(p.name for p in root.iterdir() if p.name.startswith((".derive", ".generated-old")))


@pytest.fixture(autouse=True)
def repo_untouched():
    before = _snapshot(ROOT)
    yield
    assert _snapshot(ROOT) == before, "a test changed the repo's generated/ or docs/"
    assert _temporaries(ROOT) == []


def _copy_tree(dst, names=TREE):
    dst.mkdir(parents=True)
    for name in names:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dst / name, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, dst / name)
    return dst


def _env(root):
    return {**os.environ, "PYTHONPATH": os.pathsep.join([str(root), str(root / "generated" / "python")])}


@pytest.fixture(scope="module")
def symbolic_stage():
    return cli.symbolic(cli.Stages())


@pytest.fixture
def cached_symbolic(monkeypatch, symbolic_stage):
    monkeypatch.setattr(cli, "symbolic", lambda st: symbolic_stage)


def test_failed_identity_exits_nonzero_and_installs_nothing(tmp_path, monkeypatch, capsys):
    out = _copy_tree(tmp_path / "out", ("generated", "docs"))
    before = _snapshot(out)
    real = so3.elementary_rotation
    monkeypatch.setattr(euler, "elementary_rotation",
                        lambda axis, angle: real(axis, angle).T if axis == "y" else real(axis, angle))
    assert cli.main(["--out", str(out)]) == 1
    # caught by the quaternion/DCM cross-check, or first by the Euler-rate derivation (derive/kinematics.py)
    assert re.search(r"FAILED: identity '(R\(q_xyz\(angles\)\) = R_xyz\(angles\)|"
                     r"xyz: omega = unskew\(R\^T dR/dt\) is the product-rule form)'", capsys.readouterr().err)
    assert _snapshot(out) == before and _temporaries(out) == []


def test_out_writes_the_committed_tree_and_check_compares_it(tmp_path, cached_symbolic, capsys):
    out = tmp_path / "out"
    assert cli.main(["--out", str(out)]) == 0
    assert cli.differences(out, ROOT) == []                   # byte-identical to the committed tree
    assert not list((out / "generated").rglob("__pycache__"))
    assert _temporaries(out) == []
    assert cli.main(["--check", "--out", str(out)]) == 0
    next((out / "generated").rglob("*.py")).write_text("# edited\n")
    capsys.readouterr()
    assert cli.main(["--check", "--out", str(out)]) == 1
    assert "stale: generated/" in capsys.readouterr().err


def test_serial_build_writes_the_same_tree(tmp_path, cached_symbolic, monkeypatch):
    """ATTITUDE_DERIVE_SERIAL=1 (one process: what platforms without fork get) writes
    the same bytes as the build whose NumPy face runs beside the C (derive/parallel.py)."""
    monkeypatch.setenv("ATTITUDE_DERIVE_SERIAL", "1")
    out = tmp_path / "out"
    assert cli.main(["--out", str(out)]) == 0
    assert cli.differences(out, ROOT) == []


@pytest.mark.parametrize("args", [[], ["--check"]])
def test_refuses_outside_a_source_tree(tmp_path, args):
    site = _copy_tree(tmp_path / "site-packages", ("derive", "templates"))
    res = subprocess.run([sys.executable, "-m", "derive", *args], cwd=tmp_path, env=_env(site),
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 2
    assert "not a source tree" in res.stderr and "--out DIR" in res.stderr
    assert sorted(p.name for p in site.iterdir()) == ["derive", "templates"]


PLANTED = """
import sys
from pathlib import Path
root = Path(sys.argv[1])
sys.path[:0] = [str(root), str(root / "generated" / "python")]
from derive import __main__ as cli
assert Path(cli.__file__).resolve().is_relative_to(root.resolve()), cli.__file__   # the copy's derive
sym = cli.symbolic(cli.Stages())
cli.symbolic = lambda st: sym            # the same symbolic stage for both runs
c_templates = sorted((root / "templates" / "c").glob("*.c.j2"))
h_template = sorted((root / "templates" / "c").glob("*.h.j2"))[0]
originals = {p: p.read_text() for p in [*c_templates, h_template]}
lines = originals[h_template].splitlines(keepends=True)
h_template.write_text("".join(lines[:2] + ["{{ no_such_variable }}\\n"] + lines[2:]))
print("=== run jinja", file=sys.stderr, flush=True)
print("=== rc", cli.main(["--out", str(root)]), file=sys.stderr, flush=True)
h_template.write_text(originals[h_template])
for p in c_templates:
    p.write_text(originals[p] + "\\nint broken_template = ;\\n")
print("=== run c", file=sys.stderr, flush=True)
print("=== rc", cli.main(["--out", str(root)]), file=sys.stderr, flush=True)
"""


@pytest.fixture(scope="module")
def planted_runs(tmp_path_factory):
    """`python -m derive`'s main() in a copy of the tree, writing only there
    (--out the copy, and the copy's derive imported): a header template with an
    undefined variable on line 3, then C templates that render invalid C."""
    root = _copy_tree(tmp_path_factory.mktemp("planted") / "tree")
    before = _snapshot(root)
    res = subprocess.run([sys.executable, "-c", PLANTED, str(root)], cwd=root, env=_env(root),
                         capture_output=True, text=True, timeout=900)
    runs = {}
    for chunk in res.stderr.split("=== run ")[1:]:
        kind, _, rest = chunk.partition("\n")
        text, _, rc = rest.rpartition("=== rc ")
        runs[kind] = (int(rc.split()[0]), text)
    assert set(runs) == {"jinja", "c"}, res.stdout + res.stderr
    return root, before, runs


def test_template_rendering_invalid_c_exits_1_and_installs_nothing(planted_runs):
    root, before, runs = planted_runs
    rc, err = runs["c"]
    assert rc == 1, err
    assert "does not compile" in err and "broken_template" in err
    assert _snapshot(root) == before and _temporaries(root) == []


def test_template_error_names_the_template_file_and_line(planted_runs):
    root, before, runs = planted_runs
    rc, err = runs["jinja"]
    assert rc == 1
    name = sorted((root / "templates" / "c").glob("*.h.j2"))[0].name
    assert f"{name}:3: UndefinedError: 'no_such_variable' is undefined" in err
    assert _snapshot(root) == before and _temporaries(root) == []


@pytest.mark.parametrize("text, expect", [
    ("line 1\n{% if %}\n", "bad.j2:2: TemplateSyntaxError"),
    ("line 1\nline 2\n{{ missing.attr }}\n", "bad.j2:3: UndefinedError"),
    ("{% for x in [1] %}\n{{ x }}\n{{ 1 // 0 }}\n{% endfor %}\n", "bad.j2:3: ZeroDivisionError"),
])
def test_describe_names_template_and_line(tmp_path, text, expect):
    (tmp_path / "bad.j2").write_text(text)
    env = jinja2.Environment(loader=jinja2.FileSystemLoader(str(tmp_path)), undefined=jinja2.StrictUndefined)
    with pytest.raises(Exception) as info:
        env.get_template("bad.j2").render()
    assert expect in cli.describe(info.value)


def test_sigterm_during_build_cleans_up(tmp_path):
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "derive", "--out", str(out)], cwd=ROOT, env=_env(ROOT),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    for line in proc.stdout:                      # the first stage is done: mid-build
        if line.startswith("[derive] derive"):
            break
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 128 + signal.SIGTERM
    assert "terminated by signal" in err
    assert _temporaries(out) == [] and not (out / "generated").exists()


@pytest.fixture(scope="module")
def points(registry):
    return selfcheck._reference(registry, np.random.default_rng(5))


def _swap_text(files, a, b):
    for f in files:
        text = f.read_text()
        f.write_text(text.replace(a, "\0").replace(b, a).replace("\0", b))


def test_check_runs_the_compiled_c(registry, points, tmp_path):
    """A library whose att_euler_xyz_to_dcm_f64 computes zyx fails the check, naming it."""
    gen = _copy_tree(tmp_path / "tree", ("generated",)) / "generated"
    _swap_text(sorted((gen / "c").glob("*")), "att_euler_xyz_to_dcm_f64(", "att_euler_zyx_to_dcm_f64(")
    with pytest.raises(DerivationError, match=r"check C f64 'euler_(xyz|zyx)_to_dcm'"):
        selfcheck.check_c(registry, gen, points, {})


def test_check_loads_the_saved_casadi_functions(registry, points, tmp_path):
    gen = _copy_tree(tmp_path / "tree", ("generated",)) / "generated"
    selfcheck.check_casadi(registry, gen, points, {})
    xyz, zyx = (next(gen.rglob(f"euler_{s}_to_dcm.casadi")) for s in ("xyz", "zyx"))
    data = xyz.read_bytes()
    xyz.write_bytes(zyx.read_bytes())
    zyx.write_bytes(data)
    with pytest.raises(DerivationError, match=r"check CasADi saved Function 'euler_(xyz|zyx)_to_dcm'"):
        selfcheck.check_casadi(registry, gen, points, {})
    assert not list(gen.rglob("__pycache__"))


def _files(d):
    return sorted(p.relative_to(d).as_posix() for p in d.rglob("*") if p.is_file())


def test_pipeline_leaves_only_its_own_files(tmp_path):
    """The whole pipeline into a temporary tree, byte-code writing on (the default
    without PYTHONDONTWRITEBYTECODE): no __pycache__ and no file that is not in the
    committed generated/ (the repo's own __pycache__ from importing it aside)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["PYTHONPATH"] = str(ROOT)
    code = f"from pathlib import Path; from derive.__main__ import build; build(Path({str(tmp_path)!r}))"
    subprocess.run([sys.executable, "-c", code], check=True, env=env, cwd=ROOT, capture_output=True)
    new = _files(tmp_path / "generated")
    assert not [f for f in new if "__pycache__" in f or f.endswith(".pyc")]
    committed = [f for f in _files(ROOT / "generated") if "__pycache__" not in f]
    assert new == committed
    assert _files(tmp_path / "docs") == ["derivations.md", "seed-audit.md"]
