"""Compile the emitted C into a shared library and call it through ctypes.

find_compiler: $CC, cc, gcc, clang, then `python -m ziglang cc` (the ziglang
wheel ships clang).  compile_shared: the strict flags below, every emitted
generated/c/*.c in one library.  CFunction: att_NAME_PREC driven by the
kernel's Arg shapes (arrays as pointers, scalars by value, outputs last).
"""
import ctypes
import importlib.util
import os
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np

STRICT = ["-std=c99", "-pedantic", "-Wall", "-Wextra", "-Werror", "-Wconversion", "-Wdouble-promotion",
          "-Wshadow"]
SHARED = ["-O1", "-fPIC", "-shared"]
DTYPE = {"f64": np.float64, "f32": np.float32}
CTYPE = {"f64": ctypes.c_double, "f32": ctypes.c_float}


class CompileError(RuntimeError):
    pass


def find_compiler():
    """Command (list) of the first C compiler found, or None."""
    if os.environ.get("CC"):
        return shlex.split(os.environ["CC"])
    for name in ("cc", "gcc", "clang"):
        path = shutil.which(name)
        if path:
            return [path]
    if importlib.util.find_spec("ziglang") is not None:
        return [sys.executable, "-m", "ziglang", "cc"]
    return None


def emitted_sources(gen_dir):
    return sorted((Path(gen_dir) / "c").glob("*.c"))


def compile_shared(gen_dir, out_dir, compiler=None):
    """Every gen_dir/c/*.c with the strict flags into out_dir/libattitude.so."""
    cc = compiler or find_compiler()
    if cc is None:
        raise CompileError("no C compiler: set $CC, install cc/gcc/clang, or `pip install ziglang`")
    sources = emitted_sources(gen_dir)
    if not sources:
        raise CompileError(f"no C sources in {Path(gen_dir) / 'c'}")
    lib = Path(out_dir) / "libattitude.so"
    objects = [Path(out_dir) / f"{s.stem}.o" for s in sources]
    inc = ["-I", str(Path(gen_dir) / "c")]
    # one compiler process per source, all at once (f64 and f32 build in parallel), then the link
    jobs = [subprocess.Popen([*cc, *STRICT, *SHARED[:2], *inc, "-c", "-o", str(o), str(s)], text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE) for s, o in zip(sources, objects)]
    errors = [err for job in jobs for out, err in [job.communicate()] if job.returncode != 0]
    if not errors:
        res = subprocess.run([*cc, *SHARED, "-o", str(lib), *map(str, objects), "-lm"], capture_output=True,
                             text=True)
        errors = [res.stderr] if res.returncode != 0 else []
    for o in objects:
        o.unlink(missing_ok=True)
    if errors:
        names = ", ".join(s.name for s in sources)
        raise CompileError(f"the emitted C ({names}) does not compile with {' '.join(cc)} "
                           f"{' '.join(STRICT)}:\n{chr(10).join(e.strip() for e in errors)}")
    return lib


class CFunction:
    """att_<kernel>_<precision> of a loaded library, called with NumPy inputs."""

    def __init__(self, lib, kernel, precision):
        self.kernel, self.dtype = kernel, DTYPE[precision]
        ct = CTYPE[precision]
        self.ptr = ctypes.POINTER(ct)
        self.fn = getattr(lib, f"att_{kernel.name}_{precision}")
        self.fn.restype = None
        self.fn.argtypes = ([self.ptr if a.shape else ct for a in kernel.inputs]
                            + [self.ptr for _ in kernel.outputs])

    def __call__(self, *inputs):
        keep, args = [], []
        for arg, x in zip(self.kernel.inputs, inputs, strict=True):
            if arg.shape:
                arr = np.ascontiguousarray(np.asarray(x, dtype=self.dtype).reshape(arg.size))
                keep.append(arr)
                args.append(arr.ctypes.data_as(self.ptr))
            else:
                args.append(float(x))
        outs = [np.full(a.size, np.nan, dtype=self.dtype) for a in self.kernel.outputs]
        self.fn(*args, *[o.ctypes.data_as(self.ptr) for o in outs])
        return {a.name: o for a, o in zip(self.kernel.outputs, outs)}
