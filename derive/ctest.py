"""DIR/test/ of a configured library (issue 14, item 5): a C test program, its
input vectors and the mpmath reference outputs, and the check that runs it.

* vectors_PREC.txt: per function `NAME_PREC ROWS`, then ROWS lines of the flat
  inputs in the user's storage (C99 hex floats), random points of each
  domain plus a share of the edge set of each argument kind (derive/kinds.py);
  float inputs are the float32-rounded values;
* reference_PREC.txt: the same layout, the outputs of the mapped registry
  interpreted in mpmath at 40 digits (derive/evaluate.py) with the switch
  points of PREC, on exactly those inputs;
* attitude_test.c: reads a vectors file (argv[1]), calls every function on
  every row and prints the outputs as hex floats.

`run(...)` compiles it with gcc/cc -std=c99 -Wall -Wextra -Werror -pedantic -O2
against the emitted library, runs it, and compares every output with
derive.kind_metrics.error (eps of the precision) against BOUNDS; it fails
naming the function.
"""
import math
from dataclasses import replace
import subprocess

import mpmath
import numpy as np

from . import ctest_jacobians as CJ
from . import kind_metrics, kinds
from .cbuild import find_compiler
from .emit_c import CTYPE, c_name
from .evaluate import Interpreter
from .proof import DerivationError
from .registry import Kind

FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"]
N_RANDOM, N_EDGE = 8, 8
DPS = 40
# eps per output kind: tests/test_accuracy.py's bounds (independent closed forms), with
# room for the kinematics kernels it does not cover (their mpmath tests: test_kinematics*)
BOUNDS = {Kind.UNIT_QUAT: 4, Kind.QUAT: 2, Kind.ROTATION: 7.5, Kind.MATRIX: 4, Kind.ROTVEC: 2,
          Kind.EULER: 3.5, Kind.VECTOR: 16, Kind.SCALAR: 4, Kind.ANGLE: 4,
          Kind.JACOBIAN: CJ.BOUND}     # per base kernel: ctest_jacobians.bound



def derived_jacobian(k):
    """A Jacobian of the Jacobian pass (checked against differences of its base); the SO(3)
    toolkit's boxminus Jacobians (tangent in and out, a matrix) are checked as functions."""
    return k.jacobian_of is not None and k.outputs[0].kind is Kind.JACOBIAN

def _rows(k, precision):
    """Inputs (one list of flat rows per argument): N_RANDOM random points, N_EDGE edge rows."""
    rand = kinds.kernel_inputs(k, n=N_RANDOM, edges=False, precision=precision)
    full = kinds.kernel_inputs(k, n=1, seed=3, edges=True, precision=precision)
    step = max(1, len(full[0]) // N_EDGE)
    cols = [np.concatenate([r, f[::step][:N_EDGE]]) for r, f in zip(rand, full)]
    cols = _off_the_pole(k, cols)
    return [[np.ravel(kinds.rounded(c[i], precision)).tolist() for c in cols] for i in range(len(cols[0]))]


def _off_the_pole(k, cols):
    """Rows whose |phi| < 2 pi argument is within 0.2 pi of the pole dropped (the inverse SO(3)
    Jacobians and the Bortz coefficient grow like 1 / (2 pi - |phi|) there: docs/c.md)."""
    keep = np.ones(len(cols[0]), bool)
    for a, c in zip(k.inputs, cols):
        if any(cl.what == "below_2pi" and a.name in cl.names for cl in k.domain.clauses):
            keep &= np.linalg.norm(np.reshape(c, (len(c), -1)), axis=1) < 1.8 * np.pi
    return [c[keep] for c in cols]


def _hex(x):
    return float(x).hex()


def _mp(x):
    return mpmath.nstr(x, 25) if mpmath.isfinite(x) else ("nan" if mpmath.isnan(x) else ("inf" if x > 0 else "-inf"))


def vectors(reg, precisions, conv=None):
    """{precision: {name: [(flat inputs per arg, {output: [mpf]})]}}; a Jacobian kernel's
    reference is ctest_jacobians' (a central difference of its base kernel, `conv`: the
    library's Convention for the tangent perturbation's storage)."""
    from .config import Convention
    out = {}
    for p in precisions:
        interp = Interpreter(reg, p, DPS)
        jref = CJ.Reference(reg, p, conv or Convention())
        out[p], base_rows = {}, {}
        for k in reg:
            if derived_jacobian(k):
                base = k.jacobian_of[0]
                out[p][k.name] = [(xs, jref(k, xs)) for xs in CJ.rows(reg, k, p, base_rows[base])]
                continue
            rows = []
            for xs in _rows(k, p):
                args = [x if a.shape else x[0] for a, x in zip(k.inputs, xs)]
                rows.append((xs, interp.run(k.name, *args)))
            out[p][k.name] = rows
            base_rows[k.name] = [xs for xs, _ in rows]
    return out


def _runner(k, p, style):
    t = CTYPE[p]
    lines = [f"static void t_{k.name}_{p}(FILE *f, int rows)", "{", "    int r;",
             "    for (r = 0; r < rows; ++r) {"]
    args = []
    for i, a in enumerate(k.inputs):
        lines.append(f"        {t} in{i}[{a.size}];")
        lines.append(f"        read_{p}(f, in{i}, {a.size});")
        args.append(f"in{i}" if a.shape else f"in{i}[0]")
    for i, a in enumerate(k.outputs):
        lines.append(f"        {t} out{i}[{a.size}];")
        args.append(f"out{i}")
    lines.append(f"        {c_name(k.name, p, style)}({', '.join(args)});")
    lines.append(f'        printf("{k.name}_{p} %d", r);')
    lines += [f"        print_{p}(out{i}, {a.size});" for i, a in enumerate(k.outputs)]
    lines += ['        putchar(\'\\n\');', "    }", "}", ""]
    return lines


def program(reg, style):
    """The C source of the test program."""
    lines = ["/* Test program of a configured attitude library (python -m derive --config): reads",
             " * vectors_PREC.txt (argv[1]) and prints every function's outputs as hex floats. */",
             "#include <stdio.h>", "#include <stdlib.h>", "#include <string.h>", "",
             f'#include "{style.header}"', ""]
    for p in style.precisions:
        t = CTYPE[p]
        lines += [f"static void read_{p}(FILE *f, {t} *x, int n)", "{", "    int i;", "    double d;",
                  "    for (i = 0; i < n; ++i) {",
                  '        if (fscanf(f, "%la", &d) != 1) {',
                  '            fprintf(stderr, "attitude_test: short vector file\\n");', "            exit(2);",
                  "        }", f"        x[i] = ({t})d;", "    }", "}", "",
                  f"static void print_{p}(const {t} *x, int n)", "{", "    int i;",
                  '    for (i = 0; i < n; ++i) printf(" %a", (double)x[i]);', "}", ""]
    table = []
    for k in reg:
        for p in style.precisions:
            lines += _runner(k, p, style)
            table.append(f'    {{"{k.name}_{p}", t_{k.name}_{p}}},')
    lines += ["static const struct { const char *name; void (*run)(FILE *, int); } TESTS[] = {", *table, "};", "",
              "int main(int argc, char **argv)", "{", "    char name[128];", "    int rows;", "    FILE *f;",
              "    if (argc != 2 || !(f = fopen(argv[1], \"r\"))) {",
              '        fprintf(stderr, "usage: attitude_test vectors_PREC.txt\\n");', "        return 2;", "    }",
              '    while (fscanf(f, "%127s %d", name, &rows) == 2) {', "        size_t i;",
              "        for (i = 0; i < sizeof TESTS / sizeof TESTS[0]; ++i)",
              "            if (strcmp(TESTS[i].name, name) == 0) break;",
              "        if (i == sizeof TESTS / sizeof TESTS[0]) {",
              '            fprintf(stderr, "attitude_test: unknown function %s\\n", name);', "            return 2;",
              "        }", "        TESTS[i].run(f, rows);", "    }", "    fclose(f);", "    return 0;", "}", ""]
    return "\n".join(lines)


def write(test_dir, reg, style, vecs):
    test_dir.mkdir(parents=True, exist_ok=True)
    (test_dir / "attitude_test.c").write_text(program(reg, style))
    for p, per in vecs.items():
        vin, vref = [], []
        for name, rows in per.items():
            vin.append(f"{name}_{p} {len(rows)}")
            vref.append(f"{name}_{p} {len(rows)}")
            k = reg[name]
            for xs, ref in rows:
                vin.append(" ".join(_hex(x) for flat in xs for x in flat))
                vref.append(" ".join(_mp(x) for a in k.outputs for x in ref[a.name]))
        (test_dir / f"vectors_{p}.txt").write_text("\n".join(vin) + "\n")
        (test_dir / f"reference_{p}.txt").write_text("\n".join(vref) + "\n")


def _difference(kernel):
    """A rotation vector between two attitudes (boxminus): its vector part comes from a
    product of O(1) numbers, so it is accurate absolutely (below 1 rad), not relative to |phi|."""
    rotations = sum(a.kind in (Kind.UNIT_QUAT, Kind.QUAT, Kind.ROTATION) for a in kernel.inputs)
    return rotations >= 2 and any(a.kind is Kind.ROTVEC for a in kernel.outputs)


def _error(arg, got, ref, p, kernel=None):
    """kind_metrics.error; where the reference has NaN/inf elements (gimbal lock, the non-finite
    arm), C must have the same there and the finite rest to 1e-5."""
    special = [not mpmath.isfinite(r) for r in ref]
    if not any(special):
        err = kind_metrics.error(arg, got, ref, p, dps=DPS)
        if kernel is not None and arg.kind is Kind.ROTVEC and _difference(kernel):
            absolute = kind_metrics.error(replace(arg, kind=Kind.ANGLE), got, ref, p, dps=DPS)
            err = min(err, absolute)
        return err
    for g, r, s in zip(got, ref, special):
        ok = (math.isnan(g) if mpmath.isnan(r) else g == float(r)) if s else math.isclose(g, float(r), rel_tol=1e-5)
        if not ok:
            return math.inf
    return 0.0


def compile_and_run(test_dir, c_dir, style, compiler=None):
    """Compile the test program against the library, run it on every vectors file: {name_prec: rows}."""
    cc = compiler or find_compiler()
    if cc is None:
        raise DerivationError("test: no C compiler found (set $CC or install gcc/cc)")
    exe = test_dir / "attitude_test"
    sources = [] if style.header_only else [str(c_dir / style.source(p)) for p in style.precisions]
    cmd = [*cc, *FLAGS, "-I", str(c_dir), "-o", str(exe), str(test_dir / "attitude_test.c"), *sources, "-lm"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode:
        raise DerivationError(f"test: the library does not compile with {' '.join(cmd[:len(cc) + len(FLAGS)])}:\n"
                              f"{res.stderr.strip()[:4000]}")
    out = {}
    try:
        for p in style.precisions:
            res = subprocess.run([str(exe), str(test_dir / f"vectors_{p}.txt")], capture_output=True, text=True,
                                 timeout=120)
            if res.returncode:
                raise DerivationError(f"test: attitude_test failed ({res.returncode}): {res.stderr.strip()}")
            for line in res.stdout.splitlines():
                name, row, *vals = line.split()
                out.setdefault(name, []).append([float.fromhex(v) if v not in ("nan", "-nan", "inf", "-inf")
                                                 else float(v.replace("-nan", "nan")) for v in vals])
    finally:
        exe.unlink(missing_ok=True)
    return out


def check(reg, vecs, outputs):
    """Worst error (eps) per (function, precision); DerivationError naming the first function beyond its bound."""
    worst = {}
    for p, per in vecs.items():
        for name, rows in per.items():
            k = reg[name]
            got_rows = outputs.get(f"{name}_{p}", [])
            if len(got_rows) != len(rows):
                raise DerivationError(f"test: {c_name(name, p)} printed {len(got_rows)} rows, not {len(rows)}")
            for (xs, ref), got in zip(rows, got_rows):
                i = 0
                for a in k.outputs:
                    jac = derived_jacobian(k)
                    err = CJ.error(k, got, ref, p) if jac else _error(a, got[i:i + a.size], ref[a.name], p, k)
                    limit = CJ.bound(k, p) if jac else BOUNDS[a.kind]
                    i += a.size
                    worst[(name, p)] = max(worst.get((name, p), 0.0), err)
                    if not err <= limit:
                        raise DerivationError(
                            f"test: {name} ({p}) output {a.name}: {err:.2f} eps > {limit} at inputs "
                            f"{xs}: C {got[i - a.size:i]}, mpmath {[float(x) for x in ref[a.name]]}")
    return worst
