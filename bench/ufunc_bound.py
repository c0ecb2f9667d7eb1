"""What the C itself costs on the batch rows: the extension's gufunc inner loop
(gather, fused check, kernel, store) against the bare att_NAME_f64/_f32 call
over the same contiguous random rows, both timed in C (no Python, no output
allocation: the output buffer is written once before timing).

A harness translation unit #includes the extension's units generated/ext/_attitude_ufunc.c,
_attitude_ufunc_f64.c and _f32.c (so the loops and the inlined att_* are those of the extension, compiled with
the extension's flags, COMPILE_FLAGS below = setup.py's) and exports one
function per (kernel, precision); it is built as a shared object and called
through ctypes from the running interpreter (its Python symbols resolve
there).  The bare kernel time is the floor of any loop around it: if it is
above a third of scipy's time per row, no change to the loop reaches 3x."""
import ctypes
import subprocess
import sysconfig
import tempfile
from pathlib import Path

import numpy as np

from . import env

# setup.py's extra_compile_args after Python's own -O3 -fwrapv (kept equal by hand)
COMPILE_FLAGS = ["-O3", "-fwrapv", "-fPIC", "-shared", "-ffp-contract=off", "-fno-fast-math",
                 "-fno-math-errno", "-fno-trapping-math", "-g0"]
CTYPE = {"f64": "double", "f32": "float"}

_FUNC = """
double bound_{name}_{p}(int bare, int reps, npy_intp n, {params}char *y)
{{
    char *args[] = {{{args}y}};
    const npy_intp dims[1] = {{n}};
    const npy_intp steps[] = {{{steps}}};
    double best = 1e30;
    int r;
    npy_intp i;
    for (r = 0; r < reps; r++) {{
        const double t0 = bound_now();
        if (bare)
            for (i = 0; i < n; i++)
                att_{name}_{p}({calls}({T} *)y + i * {out_size});
        else
            loop_{name}_{p}(args, dims, steps, NULL);
        const double t = bound_now() - t0;
        if (t < best) best = t;
    }}
    return best;
}}
"""


_LIBM = """
/* best seconds of n calls of elementary function f (libm: 0 atan2, 1 atan2f, 2 sin, 3 sinf,
   4 cos, 5 cosf, 6 sqrt, 7 sqrtf; the generated C library's own: 8 atan2, 9 atan2f, 10 sin,
   11 sinf) over arguments a, b in [-1, 1) */
double bound_libm(int f, int reps, npy_intp n, const double *a, const double *b, double *o, float *of)
{
    double best = 1e30;
    int r;
    npy_intp i;
    for (r = 0; r < reps; r++) {
        const double t0 = bound_now();
        switch (f) {
        case 0: for (i = 0; i < n; i++) o[i] = atan2(a[i], b[i]); break;
        case 1: for (i = 0; i < n; i++) of[i] = atan2f((float)a[i], (float)b[i]); break;
        case 2: for (i = 0; i < n; i++) o[i] = sin(3 * a[i]); break;
        case 3: for (i = 0; i < n; i++) of[i] = sinf(3 * (float)a[i]); break;
        case 4: for (i = 0; i < n; i++) o[i] = cos(3 * a[i]); break;
        case 5: for (i = 0; i < n; i++) of[i] = cosf(3 * (float)a[i]); break;
        case 6: for (i = 0; i < n; i++) o[i] = sqrt(a[i] * a[i]); break;
        case 7: for (i = 0; i < n; i++) of[i] = sqrtf((float)a[i] * (float)a[i]); break;
        case 8: for (i = 0; i < n; i++) o[i] = att__atan2_f64(a[i], b[i]); break;
        case 9: for (i = 0; i < n; i++) of[i] = att__atan2_f32((float)a[i], (float)b[i]); break;
        case 10: for (i = 0; i < n; i++) o[i] = att__sin_f64(3 * a[i]); break;
        default: for (i = 0; i < n; i++) of[i] = att__sin_f32(3 * (float)a[i]);
        }
        {
            const double t = bound_now() - t0;
            if (t < best) best = t;
        }
    }
    return best;
}
"""
LIBM = ("atan2", "atan2f", "sin", "sinf", "cos", "cosf", "sqrt", "sqrtf",
        "att__atan2_f64", "att__atan2_f32", "att__sin_f64", "att__sin_f32")


def libm(lib, n=4096, rounds=200):
    """{function: best ns per call} of the C library's elementary functions (the float
    conversions of the f variants included: a few tenths of a ns)."""
    rng = np.random.default_rng(5)
    a, b = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
    o, of = np.empty(n), np.empty(n, np.float32)
    args = [ctypes.c_void_p(x.ctypes.data) for x in (a, b, o, of)]
    fn = lib.bound_libm
    return {name: fn(ctypes.c_int(i), ctypes.c_int(rounds), ctypes.c_ssize_t(n), *args) / n * 1e9
            for i, name in enumerate(LIBM)}


def _function(name, shapes, p):
    """C source of bound_NAME_P: inputs of the given core shapes, one output."""
    T, size = CTYPE[p], np.dtype(np.float64 if p == "f64" else np.float32).itemsize
    ins, out = shapes[:-1], shapes[-1]
    n_el = lambda s: int(np.prod(s)) if s else 1
    outer = [n_el(s) * size for s in shapes]
    core = [st for s in shapes for st in ([size * n_el(s[1:]), size][:len(s)] if len(s) == 2 else [size] * len(s))]
    return _FUNC.format(
        name=name, p=p, T=T, out_size=n_el(out),
        params="".join(f"char *x{j}, " for j in range(len(ins))),
        args="".join(f"x{j}, " for j in range(len(ins))),
        steps=", ".join(map(str, outer + core)),
        calls="".join((f"(({T} *)x{j})[i], " if not s else f"({T} *)x{j} + i * {n_el(s)}, ")
                      for j, s in enumerate(ins)))


def _shapes(signature):
    """'(3,3),(3)->(4)' -> [(3, 3), (3,), (4,)]."""
    parts = signature.replace("->", ",").replace("),(", ");(").replace(",(", ";(").split(";")
    return [tuple(int(d) for d in part.strip("()").split(",") if d) for part in parts]


def build(names, signatures):
    """ctypes library with bound_NAME_f64/_f32 for the given kernels, or None (no compiler)."""
    cc = env.c_compiler()
    if cc is None:
        return None
    src = [*(f"#include \"_attitude_ufunc{unit}.c\"" for unit in ("", "_f64", "_f32")), "#include <time.h>",
           "static double bound_now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); "
           "return t.tv_sec + 1e-9 * t.tv_nsec; }"]
    src += [_LIBM] + [_function(n, _shapes(signatures[n]), p) for n in names for p in ("f64", "f32")]
    tmp = Path(tempfile.mkdtemp(prefix="attitude-bound-"))
    (tmp / "bound.c").write_text("\n".join(src))
    inc = [env.GENERATED / "ext", env.GENERATED / "c", np.get_include(), sysconfig.get_paths()["include"]]
    cmd = [cc, *COMPILE_FLAGS, *(f"-I{d}" for d in inc), str(tmp / "bound.c"), "-o", str(tmp / "bound.so"), "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        raise RuntimeError(f"[bench] bound harness did not compile:\n{res.stderr[-2000:]}")
    lib = ctypes.CDLL(str(tmp / "bound.so"))
    for n in names:
        for p in ("f64", "f32"):
            getattr(lib, f"bound_{n}_{p}").restype = ctypes.c_double
    lib.bound_libm.restype = ctypes.c_double
    return lib


def measure(lib, name, inputs, out_shape, rounds=15):
    """{'loop_f64', 'bare_f64', 'loop_f32', 'bare_f32'}: best seconds per row
    over rounds in which the four runs alternate (a loaded stretch of the
    machine hits all four alike)."""
    calls = {}
    for p, dt in (("f64", np.float64), ("f32", np.float32)):
        xs = [np.ascontiguousarray(x, dtype=dt) for x in inputs]
        y = np.ones((len(xs[0]), *out_shape), dtype=dt)          # pages touched before timing
        ptrs = [ctypes.c_void_p(x.ctypes.data) for x in xs] + [ctypes.c_void_p(y.ctypes.data)]
        for key, bare in (("loop", 0), ("bare", 1)):
            calls[f"{key}_{p}"] = (getattr(lib, f"bound_{name}_{p}"), bare, len(xs[0]), ptrs, xs, y)
    best = {k: float("inf") for k in calls}
    for _ in range(rounds):
        for k, (fn, bare, n, ptrs, _, _) in calls.items():
            best[k] = min(best[k], fn(ctypes.c_int(bare), ctypes.c_int(1), ctypes.c_ssize_t(n), *ptrs) / n)
    return best
