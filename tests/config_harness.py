"""Call the C of a `python -m derive --config` output directory from Python,
knowing only its header (no registry): parse `void {prefix}NAME_{f64,f32}(...)`,
compile with strict flags (header-only: through a wrapper translation unit of
exported functions), call through ctypes; and sample inputs per argument kind
of tests/convention_oracle.py (edge rotations first: zero, 180 degrees about
each axis and a random one, gimbal lock)."""
import ctypes
import math
import re
import subprocess
from pathlib import Path

import mpmath
import numpy as np

import closed_forms as cf
from convention_oracle import SIGNATURES, TAIT_BRYAN, sequence_of
from toolchain import host_cc

STRICT = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2", "-fPIC"]
CTYPE = {"f64": ctypes.c_double, "f32": ctypes.c_float}
DTYPE = {"f64": np.float64, "f32": np.float32}
EPS = {"f64": float(np.finfo(np.float64).eps), "f32": float(np.finfo(np.float32).eps)}
ARG = re.compile(r"(const\s+)?(double|float)\s*(\*?)\s*(\w+)(?:\[(\d+)\])?")


def prototypes(header_text, prefix, precision):
    """{NAME: [(arg name, size or None for a scalar input, is_output)]} of the header
    (a scalar output `double *x` is an output of size 1)."""
    ctype = "double" if precision == "f64" else "float"
    found = {}
    pattern = rf"void\s+{re.escape(prefix)}(\w+)_{precision}\s*\(([^)]*)\)\s*[;{{]"
    for name, args in re.findall(pattern, header_text):
        parsed = []
        for const, t, star, arg, size in ARG.findall(args):
            assert t == ctype, (name, args)
            if star:
                parsed.append((arg, 1, True))
                continue
            parsed.append((arg, int(size) if size else None, not const and bool(size)))
        assert len(parsed) == args.count(",") + 1, (name, args)
        found[name] = parsed
    return found


def header_only_wrapper(header, prefix, protos):
    """A translation unit exporting w_NAME_PREC around each static inline function."""
    lines = [f'#include "{header.name}"']
    for prec, table in protos.items():
        t = "double" if prec == "f64" else "float"
        for name, args in table.items():
            params = ", ".join(f"{'' if out or size is None else 'const '}{t} {a}" + (f"[{size}]" if size else "")
                               for a, size, out in args)
            call = ", ".join(a for a, _, _ in args)
            lines.append(f"void w_{name}_{prec}({params}) {{ {prefix}{name}_{prec}({call}); }}")
    return "\n".join(lines) + "\n"


def build(c_dir, prefix, header_only, work):
    """Compile DIR/c into a shared object; returns (ctypes lib, symbol format, prototypes)."""
    header = next(Path(c_dir).glob("*.h"))
    text = header.read_text()
    protos = {p: prototypes(text, prefix, p) for p in ("f64", "f32")}
    protos = {p: t for p, t in protos.items() if t}
    sources = sorted(map(str, Path(c_dir).glob("*.c")))
    fmt = prefix + "{name}_{prec}"
    if header_only:
        wrapper = Path(work) / "wrap.c"
        wrapper.write_text(header_only_wrapper(header, prefix, protos))
        sources, fmt = [str(wrapper)], "w_{name}_{prec}"
    lib = Path(work) / "lib.so"
    cmd = [*host_cc(), *STRICT, "-shared", f"-I{c_dir}", "-o", str(lib), *sources, "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    assert res.returncode == 0, f"{' '.join(cmd)}\n{res.stderr}"
    return ctypes.CDLL(str(lib)), fmt, protos


class CLib:
    def __init__(self, c_dir, prefix, header_only, work):
        self.lib, self.fmt, self.protos = build(c_dir, prefix, header_only, work)

    def call(self, name, precision, inputs):
        """Outputs (list of float arrays) of one call on the stored inputs."""
        args, outs, t = [], [], CTYPE[precision]
        ins = iter(inputs)
        for _, size, is_out in self.protos[precision][name]:
            if size is None:
                args.append(t(float(next(ins))))
            elif is_out:
                outs.append((t * size)())
                args.append(outs[-1])
            else:
                x = np.asarray(next(ins), dtype=np.float64).ravel()
                assert x.size == size, (name, size, x.size)
                args.append((t * size)(*x))
        getattr(self.lib, self.fmt.format(name=name, prec=precision))(*args)
        return [np.array(list(o), dtype=np.float64) for o in outs]


# ------------------------------------------------------------------ inputs
def edge_quats(rng):
    """Canonical [w, x, y, z]: zero rotation, 180 deg about x, y, z and a random axis, then random."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    qs = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, *axis],
          [math.cos(1.5), *(math.sin(1.5) * axis)]]
    return [np.asarray(q, dtype=float) for q in qs]


def random_quats(rng, n):
    q = rng.normal(size=(n, 4))
    return list(q / np.linalg.norm(q, axis=1, keepdims=True))


def euler_angles(seq, rng, n, lock=True):
    """Sequence-order angles: gimbal lock (and zero) first when `lock`, then random in range."""
    tb = seq in TAIT_BRYAN
    locks = [[0.7, math.pi / 2, 0.0], [-2.0, -math.pi / 2, 0.3]] if tb else [[0.7, 0.0, 0.0], [-2.0, math.pi, 0.4]]
    mid = (-1.3, 1.3) if tb else (0.25, math.pi - 0.25)
    rand = [[rng.uniform(-3, 3), rng.uniform(*mid), rng.uniform(-3, 3)] for _ in range(n)]
    return ([[0.0, 0.0, 0.0]] + locks if lock else []) + rand


def canonical_samples(kind, name, rng, n):
    """Canonical values (floats) for an input kind."""
    quats = edge_quats(rng) + random_quats(rng, n)
    if kind in ("quat", "anyquat"):
        return quats
    if kind in ("dcm", "anydcm"):
        return [cf.quat_dcm([mpmath.mpf(c) for c in q]) for q in quats]
    if kind == "rotvec":
        rv = [np.array([float(c) for c in cf.quat_rotvec([mpmath.mpf(c) for c in q])]) for q in quats]
        return rv if name != "rotvec_derivative" else [v * 0.9 for v in rv]   # |phi| < 2 pi, off the pole
    if kind.startswith(("euler", "rpy", "att")):
        return euler_angles(sequence_of(kind)[0], rng, n, lock=not name.startswith("omega_to_"))
    if kind.startswith("dtheta"):
        return [0.02 * rng.normal(size=3 * int(kind.split(":")[1])) for _ in range(n)]
    if kind == "axis":
        return [v / np.linalg.norm(v) for v in rng.normal(size=(n, 3))]
    if kind == "scalar":      # slerp's t: its error grows with |t| (tests/test_so3_toolkit.py)
        return list(rng.uniform(-1, 2, size=n) if name == "quat_slerp" else rng.uniform(-4, 4, size=n))
    return list(rng.normal(size=(n, 3)))          # vec, rates


def stored_rows(conv, name, precision, rng, n=8):
    """Input rows in the configured storage, rounded to the precision."""
    ins = SIGNATURES[name][0]
    cols = [canonical_samples(k, name, rng, n) for k in ins]
    m = max(len(c) for c in cols)
    rows = []
    for i in range(m):
        row = []
        for k, col in zip(ins, cols):
            v = col[i % len(col)]
            v = float(v) if k == "scalar" else np.array(conv.store(k, v if not isinstance(v, np.ndarray) else list(v)))
            row.append(np.asarray(v, dtype=DTYPE[precision]).astype(np.float64))
        rows.append(row)
    return rows


