"""python -m derive: a failed identity exits 1 naming it and leaves
generated/ exactly as it was (no half-written tree, no temp dirs)."""
import os
import subprocess
import sys
from pathlib import Path

from derive import euler, so3
from derive.__main__ import main

ROOT = Path(__file__).resolve().parents[1]


def _snapshot():
    return {p.relative_to(ROOT): p.read_bytes() for p in (ROOT / "generated").rglob("*")
            if p.is_file() and "__pycache__" not in p.parts}


def test_failed_identity_exits_nonzero_and_keeps_generated(monkeypatch, capsys):
    before = _snapshot()
    real = so3.elementary_rotation
    monkeypatch.setattr(euler, "elementary_rotation",
                        lambda axis, angle: real(axis, angle).T if axis == "y" else real(axis, angle))
    assert main([]) == 1
    err = capsys.readouterr().err
    assert "FAILED: identity 'R(q_xyz(angles)) = R_xyz(angles)'" in err
    assert _snapshot() == before
    assert not list(ROOT.glob(".derive-*")) and not list(ROOT.glob(".generated-old-*"))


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
