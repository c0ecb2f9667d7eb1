"""python -m derive: a failed identity exits 1 naming it and leaves
generated/ exactly as it was (no half-written tree, no temp dirs)."""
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
