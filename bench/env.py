"""Prerequisites (checked before anything runs) and the machine / version
record printed at the top of the report."""
import importlib
import os
import platform
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"

PY_MODULES = {  # module: how to get it
    "numpy": 'pip install -e ".[test]"', "scipy": 'pip install -e ".[test]"',
    "mpmath": 'pip install -e ".[test]"', "sympy": 'pip install -e ".[test]"',
    "casadi": 'pip install -e ".[test]"', "jinja2": 'pip install -e ".[test]"',
    "matplotlib": 'pip install -e ".[bench]"', "transforms3d": 'pip install -e ".[bench]"',
}
DEBIAN = "apt-get install libeigen3-dev valgrind g++"


def c_compiler():
    return next((shutil.which(c) for c in ("cc", "gcc", "clang") if shutil.which(c)), None)


def cxx_compiler():
    return next((shutil.which(c) for c in ("g++", "c++", "clang++") if shutil.which(c)), None)


def eigen_include():
    """Directory holding Eigen/Geometry, or None."""
    cands = []
    if shutil.which("pkg-config"):
        res = subprocess.run(["pkg-config", "--cflags-only-I", "eigen3"], capture_output=True, text=True)
        cands += [f[2:] for f in res.stdout.split() if f.startswith("-I")]
    cands += ["/usr/include/eigen3", "/usr/local/include/eigen3", "/opt/homebrew/include/eigen3"]
    return next((c for c in cands if (Path(c) / "Eigen" / "Geometry").is_file()), None)


def callgrind_header(cc):
    """True if `#include <valgrind/callgrind.h>` compiles."""
    if not cc:
        return False
    res = subprocess.run([cc, "-E", "-x", "c", "-"], input="#include <valgrind/callgrind.h>\n",
                         capture_output=True, text=True)
    return res.returncode == 0


def missing():
    """List of human-readable problems (empty when everything is there)."""
    out = []
    for mod, how in PY_MODULES.items():
        try:
            importlib.import_module(mod)
        except ImportError:
            out.append(f"Python module {mod!r} not importable  ->  {how}")
    cc, cxx = c_compiler(), cxx_compiler()
    if not cc:
        out.append(f"no C compiler (cc/gcc/clang) on PATH  ->  {DEBIAN}")
    if not cxx:
        out.append(f"no C++ compiler (g++/c++/clang++) on PATH  ->  {DEBIAN}")
    if not eigen_include():
        out.append(f"Eigen 3 headers (Eigen/Geometry) not found  ->  {DEBIAN}")
    if not shutil.which("valgrind"):
        out.append(f"valgrind not on PATH  ->  {DEBIAN}")
    if not callgrind_header(cc):
        out.append(f"<valgrind/callgrind.h> not found by the C compiler  ->  {DEBIAN}")
    if not shutil.which("nm"):
        out.append("nm (binutils) not on PATH  ->  apt-get install binutils")
    for f in ("c/attitude_f64.c", "c/attitude_f32.c", "c/attitude.h", "python/attitude/__init__.py",
              "python/attitude/casadi_functions/quat_to_dcm.casadi"):
        if not (GENERATED / f).is_file():
            out.append(f"generated/{f} missing  ->  python -m derive")
    return out


def _first_line(cmd):
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=30)
    except (OSError, subprocess.TimeoutExpired):
        return "?"
    text = (res.stdout or res.stderr).strip()
    return text.splitlines()[0] if text else "?"


def cpu_model():
    try:
        text = Path("/proc/cpuinfo").read_text()
    except OSError:
        return platform.processor() or "?"
    m = re.search(r"^model name\s*:\s*(.+)$", text, re.M)
    return m.group(1).strip() if m else "?"


def eigen_version():
    inc = eigen_include()
    if not inc:
        return "?"
    text = (Path(inc) / "Eigen" / "src" / "Core" / "util" / "Macros.h").read_text()
    parts = [re.search(rf"#define EIGEN_{k}_VERSION (\d+)", text) for k in ("WORLD", "MAJOR", "MINOR")]
    return ".".join(p.group(1) for p in parts) if all(parts) else "?"


def git_state():
    head = _first_line(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"])
    res = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--", "generated"],
                         capture_output=True, text=True)
    dirty = bool(res.stdout.strip()) if res.returncode == 0 else None
    return head, dirty


def machine():
    """Everything the report states about the machine and the software."""
    mods = {}
    for mod in ("numpy", "scipy", "casadi", "mpmath", "sympy", "matplotlib", "transforms3d"):
        try:
            mods[mod] = importlib.import_module(mod).__version__
        except ImportError:
            mods[mod] = "missing"
    head, dirty = git_state()
    return {
        "nproc": os.cpu_count(),
        "cpu": cpu_model(),
        "os": f"{platform.system()} {platform.release()} ({platform.machine()})",
        "python": sys.version.split()[0],
        "cc": _first_line([c_compiler() or "cc", "--version"]),
        "cxx": _first_line([cxx_compiler() or "c++", "--version"]),
        "eigen": eigen_version(),
        "valgrind": _first_line(["valgrind", "--version"]),
        "modules": mods,
        "openblas_coretype": os.environ.get("OPENBLAS_CORETYPE", "(unset)"),
        "git_head": head,
        "generated_uncommitted": dirty,
    }
