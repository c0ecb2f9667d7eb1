"""Where the tests find their tools.

A tool that a Python package provides comes from the `test` extra and is found
even when the environment's scripts directory is not on PATH (a venv used
without activation): `cmake`, `ctest` (package cmake), `ninja` (package ninja)
and the clang of the `ziglang` package (`python -m ziglang cc`), the fallback
host C compiler. Tools no Python package provides skip with the Debian package
that installs them (DEBIAN).
"""
import importlib.util
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
DEBIAN = {   # tool -> Debian package (what .ci/install-debian-packages.sh installs)
    "gcc": "gcc", "g++": "g++", "clang": "clang", "clang++": "clang",
    "arm-none-eabi-gcc": "gcc-arm-none-eabi libnewlib-arm-none-eabi",
    "arm-none-eabi-size": "binutils-arm-none-eabi", "arm-none-eabi-objdump": "binutils-arm-none-eabi",
    "arm-linux-gnueabihf-gcc": "gcc-arm-linux-gnueabihf libc6-dev-armhf-cross",
    "qemu-arm": "qemu-user", "valgrind": "valgrind",
}
PIP = {"cmake": "cmake", "ctest": "cmake", "ninja": "ninja", "ziglang": "ziglang"}


def which(tool):
    """Full path of `tool` on PATH or in this interpreter's scripts directory, or None."""
    return shutil.which(tool) or shutil.which(tool, path=sysconfig.get_path("scripts")) or \
        shutil.which(tool, path=str(Path(sys.executable).parent))


def zig(lang="cc"):
    """[python, -m, ziglang, cc | c++] if the ziglang package is installed, else None."""
    return [sys.executable, "-m", "ziglang", lang] if importlib.util.find_spec("ziglang") else None


def host_cc():
    """A host C compiler command: cc, gcc or clang from the system, else zig's clang."""
    for cc in ("cc", "gcc", "clang"):
        if path := which(cc):
            return [path]
    return zig("cc")


def clang():
    """clang from the system, else the clang of the ziglang package (None if neither)."""
    path = which("clang")
    return [path] if path else zig("cc")


def why_missing(*tools):
    """Skip reason for missing tools: the pip or Debian packages that provide them."""
    pip = sorted({PIP[t] for t in tools if t in PIP})
    debian = sorted({DEBIAN.get(t, t) for t in tools if t not in PIP})
    parts = []
    if pip:
        parts.append(f"not found although the test extra provides them (pip install {' '.join(pip)})")
    if debian:
        parts.append(f"Debian packages {', '.join(debian)} (bash .ci/install-debian-packages.sh)")
    return f"{', '.join(tools)} not installed: " + "; ".join(parts)


def need(*tools):
    """Skip the calling test unless every tool is found; returns their full paths."""
    paths = [which(t) for t in tools]
    missing = [t for t, p in zip(tools, paths) if p is None]
    if missing:
        pytest.skip(why_missing(*missing))
    return paths


def cmake_generator():
    """CMake generator arguments: Ninja from the ninja package (test extra), or
    Unix Makefiles where only make is installed."""
    if ninja := which("ninja"):
        return ["-G", "Ninja", f"-DCMAKE_MAKE_PROGRAM={ninja}"]
    if which("make"):
        return ["-G", "Unix Makefiles"]
    pytest.skip(why_missing("ninja"))


def cxx():
    """(compile, link) commands of a C++ compiler: c++, g++ or clang++ from the
    system, else zig's clang++ without the C++ runtime (a program that needs
    only the C library: zig would build libc++ from source to link it), linked
    by zig's clang; None if neither."""
    for name in ("c++", "g++", "clang++"):
        if path := which(name):
            return [path], [path]
    if zig() is None:
        return None
    return [*zig("c++"), "-fno-exceptions", "-fno-rtti"], zig("cc")


def run(cmd, cwd=None, env=None, check=True, timeout=120):
    res = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                         timeout=timeout)
    if check:
        assert res.returncode == 0, f"{' '.join(map(str, cmd))} -> {res.returncode}\n{res.stdout}{res.stderr}"
    return res


def firmware_report():
    """tools/firmware_report.py as a module."""
    spec = importlib.util.spec_from_file_location("firmware_report", ROOT / "tools" / "firmware_report.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module
