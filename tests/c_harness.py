"""Build the generated C library and call its functions from Python.

* compile_library: the host C compiler (tests/toolchain.py) with the project's
  strict flags into a shared object;
* CFunction: a ctypes wrapper of att_NAME_PREC driven by the kernel's Arg
  shapes (arrays as pointers, scalars by value, outputs last);
* count_ops / function_bodies: re-count the operations in the printed C text
  (cross-check of derive/opcount.py)."""
import ctypes
import re
import subprocess
from pathlib import Path

import numpy as np

from derive.cbuild import CFunction  # noqa: F401  (re-exported for the tests)
from toolchain import host_cc

CFLAGS = ["-std=c99", "-O2", "-fPIC", "-shared", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion",
          "-Wdouble-promotion", "-Wfloat-conversion", "-Wshadow", "-Werror"]
DTYPE = {"f64": np.float64, "f32": np.float32}
CTYPE = {"f64": ctypes.c_double, "f32": ctypes.c_float}
C_DIR = Path(__file__).resolve().parents[1] / "generated" / "c"
GENERATED_SOURCES = [C_DIR / "attitude_f64.c", C_DIR / "attitude_f32.c"]   # share attitude.h


def find_compiler():
    """A host C compiler command (list): cc, gcc or clang, else the ziglang package's clang."""
    return host_cc()


_BUILT = {}     # (compiler, sources with their size and mtime) -> (library, compiler output)


def compile_library(sources, out_dir, compiler=None):
    """Compile `sources` (a path or paths) into out_dir/libattitude.so; returns
    (path, compiler output).  The sources compile in parallel (one process each,
    then the link); the same unchanged sources with the same compiler are built
    once per test session (the conftest's `clib` and tests/test_c.py's library)."""
    cc = compiler or find_compiler()
    sources = [sources] if isinstance(sources, (str, Path)) else list(sources)
    key = (tuple(cc), tuple((str(s), Path(s).stat().st_size, Path(s).stat().st_mtime_ns) for s in sources))
    if key in _BUILT and _BUILT[key][0].exists():
        return _BUILT[key]
    lib = Path(out_dir) / "libattitude.so"
    compile_flags = [f for f in CFLAGS if f != "-shared"]
    objects = [Path(out_dir) / f"{i}_{Path(s).stem}.o" for i, s in enumerate(sources)]
    cmds = [[*cc, *compile_flags, "-c", "-o", str(o), str(s)] for s, o in zip(sources, objects)]
    jobs = [subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True) for c in cmds]
    outputs = [job.communicate()[1] for job in jobs]
    for cmd, job, err in zip(cmds, jobs, outputs):
        if job.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed:\n{err}")
    cmd = [*cc, "-shared", "-o", str(lib), *map(str, objects), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed:\n{res.stderr}")
    _BUILT[key] = lib, "".join(outputs) + res.stderr
    return _BUILT[key]


_TOKEN = re.compile(r"""
    (?P<num>(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?[fF]?)
  | (?P<id>[A-Za-z_]\w*)
  | (?P<op>&&|\|\||<=|>=|==|!=|[-+*/<>=!(){}\[\],;&])
  | (?P<ws>\s+)
""", re.VERBOSE)
_FUNCS = {"sin", "cos", "tan", "asin", "acos", "atan", "atan2", "exp", "log"}
_TYPES = {"double", "float", "const", "void"}


def count_ops(text):
    """Operations in C statements as written: * / binary + -, unary minus
    (not before a literal), sqrt, transcendental calls, comparisons, if."""
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    counts = dict.fromkeys(("mul", "add", "neg", "div", "sqrt", "trans", "cmp", "branch", "call", "abs"), 0)
    toks = [(m.lastgroup, m.group()) for m in _TOKEN.finditer(text) if m.lastgroup != "ws"]
    prev = None
    for i, (kind, tok) in enumerate(toks):
        nxt = toks[i + 1] if i + 1 < len(toks) else (None, None)
        if kind == "op" and tok in "+-" and len(tok) == 1:
            binary = prev is not None and (prev[0] in ("num", "id") or prev[1] in (")", "]"))
            if binary:
                counts["add"] += 1
            elif tok == "-" and nxt[0] != "num":
                counts["neg"] += 1
        elif kind == "op" and tok == "*" and prev is not None and (
                prev[0] == "num" or prev[1] in (")", "]") or prev[0] == "id" and prev[1] not in _TYPES):
            counts["mul"] += 1
        elif kind == "op" and tok == "/":
            counts["div"] += 1
        elif kind == "op" and tok in ("<", "<=", ">", ">=", "==", "!="):
            counts["cmp"] += 1
        elif kind == "id" and nxt[1] == "(":
            base = tok[:-1] if tok.endswith("f") and tok[:-1] in _FUNCS | {"sqrt"} else tok
            own = re.fullmatch(r"att__(atan2|sin|cos)_f(64|32)", base)          # ours, not libm's
            base = own.group(1) if own else base
            if base.rstrip("f") == "fabs":
                counts["abs"] += 1
            elif base == "sqrt":
                counts["sqrt"] += 1
            elif base in _FUNCS:
                counts["trans"] += 1
            elif base == "if":
                counts["branch"] += 1
            elif base.startswith("att_"):
                counts["call"] += 1
        prev = (kind, tok)
    return counts


def function_bodies(source):
    """{C function name: body text} of a generated .c file."""
    out = {}
    for m in re.finditer(r"^void (att_\w+)\(.*?\)\n\{\n(.*?)^\}", source, flags=re.S | re.M):
        out[m.group(1)] = m.group(2)
    return out
