"""derive/cbuild.py, the compiler of the check stage: $CC, cc, gcc, clang,
then `python -m ziglang cc`; the emitted C builds with the strict flags under
zig's clang and computes the same as under the system compiler."""
import ctypes
import importlib.util
import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from derive import cbuild

ROOT = Path(__file__).resolve().parents[1]
HAVE_ZIG = importlib.util.find_spec("ziglang") is not None


def test_compiler_order(monkeypatch):
    found = {"gcc": "/usr/bin/gcc", "clang": "/usr/bin/clang"}
    monkeypatch.setattr(cbuild.shutil, "which", found.get)
    monkeypatch.setenv("CC", "clang -O0")
    assert cbuild.find_compiler() == ["clang", "-O0"]
    monkeypatch.delenv("CC")
    assert cbuild.find_compiler() == ["/usr/bin/gcc"]
    found.clear()
    expect = [sys.executable, "-m", "ziglang", "cc"] if HAVE_ZIG else None
    assert cbuild.find_compiler() == expect


def test_missing_sources_and_compiler_are_named(tmp_path, monkeypatch):
    (tmp_path / "c").mkdir()
    with pytest.raises(cbuild.CompileError, match="no C sources"):
        cbuild.compile_shared(tmp_path, tmp_path, compiler=["cc"])
    monkeypatch.setattr(cbuild, "find_compiler", lambda: None)
    with pytest.raises(cbuild.CompileError, match="no C compiler"):
        cbuild.compile_shared(tmp_path, tmp_path)


@pytest.mark.skipif(not HAVE_ZIG, reason="ziglang not installed (it is in the test extra)")
def test_ziglang_builds_the_emitted_c(registry, tmp_path):
    zig = ctypes.CDLL(str(cbuild.compile_shared(ROOT / "generated", tmp_path,
                                                [sys.executable, "-m", "ziglang", "cc"])))
    q = np.array([0.5, 0.5, -0.5, 0.5])            # exact in both precisions
    for prec in ("f64", "f32"):
        R = cbuild.CFunction(zig, registry["quat_to_dcm"], prec)(q)["R"].reshape(3, 3)
        ref = Rotation.from_quat([*q[1:], q[0]]).as_matrix()     # scipy: scalar-last
        assert np.abs(R - ref).max() <= 4 * np.finfo(R.dtype).eps
