"""A/B speed of the generated C library against an older revision, in one run.

    python tools/ab_cspeed.py REV [REPS]      # e.g. REV = main, HEAD~1

Compiles generated/c/attitude.c of REV (symbols renamed att_ -> old_) and of the
work tree with -std=c99 -O2 into one driver, times both on the same input pools
in alternating repetitions (median ns per call; the machine's noise shows as the
spread between runs) and counts instructions per call with callgrind (Ir,
deterministic).  Functions: FUNCS below.  Needs gcc and valgrind.
"""
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
H = Path(tempfile.mkdtemp(prefix="abc-")); NEW = ROOT / "generated" / "c" / "attitude.c"
REV = sys.argv[1] if len(sys.argv) > 1 else "main"
FUNCS = [("quat_normalize","q","q"),("quat_to_rotvec","q","v"),("quat_to_euler_zyx","q","v"),
         ("quat_to_euler_zyz","q","v"),("quat_to_rpy","q","v"),("rotvec_to_quat","phi","q"),
         ("rotvec_to_dcm","phi","R"),("dcm_to_rotvec","R","v"),("dcm_to_euler_zyx","R","v"),("dcm_to_rpy","R","v")]
POOL = {"q": ("Q", 4), "phi": ("PHI", 3), "R": ("RR", 9)}
cases = []
for prec, t in (("f64","double"),("f32","float")):
    for name, inp, _ in FUNCS:
        for impl in ("old","att"):
            cases.append((name, prec, impl, t, inp))
src = ['#include <stdio.h>\n#include <stdlib.h>\n#include <math.h>\n#include <time.h>\n#include <string.h>\n#define N 1024\n']
for t, s in (("double","64"),("float","32")):
    src.append(f"{t} Q{s}[4*N], PHI{s}[3*N], RR{s}[9*N], OUT{s}[16];\n")
decl = set()
for name, prec, impl, t, inp in cases:
    d = f"void {impl}_{name}_{prec}(const {t} *, {t} *);\n"
    if d not in decl: decl.add(d); src.append(d)
for i, (name, prec, impl, t, inp) in enumerate(cases):
    s = prec[1:]; pool, n = POOL[inp]
    src.append(f"static void L{i}(int reps) {{ for (int r = 0; r < reps; r++) for (int i = 0; i < N; i++) {impl}_{name}_{prec}({pool}{s} + {n}*i, OUT{s}); }}\n")
src.append("static void (*CASES[])(int) = {" + ",".join(f"L{i}" for i in range(len(cases))) + "};\n")
src.append("static const char *NAMES[] = {" + ",".join(f'"{n} {p} {im}"' for n, p, im, _, _ in cases) + "};\n")
src.append(r'''
static double now(void) { struct timespec ts; clock_gettime(CLOCK_MONOTONIC, &ts); return ts.tv_sec * 1e9 + ts.tv_nsec; }
static double uni(void) { return rand() / (RAND_MAX + 1.0) * 2 - 1; }
int main(int argc, char **argv) {
    srand(1);
    for (int i = 0; i < N; i++) {
        double q[4], s = 0; for (int j = 0; j < 4; j++) { q[j] = uni(); s += q[j]*q[j]; } s = sqrt(s);
        for (int j = 0; j < 4; j++) { q[j] /= s; Q64[4*i+j] = q[j]; Q32[4*i+j] = (float)q[j]; }
        double w=q[0],x=q[1],y=q[2],z=q[3];
        double R[9] = {1-2*(y*y+z*z),2*(x*y-w*z),2*(x*z+w*y),2*(x*y+w*z),1-2*(x*x+z*z),2*(y*z-w*x),2*(x*z-w*y),2*(y*z+w*x),1-2*(x*x+y*y)};
        for (int j = 0; j < 9; j++) { RR64[9*i+j] = R[j]; RR32[9*i+j] = (float)R[j]; }
        double t = (uni() + 1) * 1.5707963 * 2; for (int j = 0; j < 3; j++) { PHI64[3*i+j] = t * q[j+1] / sqrt(x*x+y*y+z*z); PHI32[3*i+j] = (float)PHI64[3*i+j]; }
    }
    int nc = sizeof(CASES) / sizeof(CASES[0]);
    if (argc > 2 && !strcmp(argv[1], "count")) { int c = atoi(argv[2]); if (c >= 0) CASES[c](10); return 0; }
    int rounds = atoi(argv[1]);
    for (int c = 0; c < nc; c++) {
        printf("T %s", NAMES[c]);
        for (int r = 0; r < rounds; r++) { double t0 = now(); CASES[c](20); printf(" %.3f", (now() - t0) / (20.0 * N)); }
        printf("\n");
    }
    return 0;
}
''')
(H / "drv.c").write_text("".join(src))
newc = H / "new.c"; newc.write_text(NEW.read_text())
(H / "attitude.h").write_text((NEW.parent / "attitude.h").read_text())
def at_rev(path):
    text = subprocess.run(["git", "show", f"{REV}:{path}"], cwd=ROOT, capture_output=True, text=True, check=True).stdout
    return re.sub(r"\batt_", "old_", text)
(H / "old.c").write_text(at_rev("generated/c/attitude.c").replace('#include "attitude.h"', '#include "old.h"'))
(H / "old.h").write_text(at_rev("generated/c/attitude.h"))
for f in ("new", "old"):
    subprocess.run(["gcc", "-std=c99", "-O2", "-c", str(H / f"{f}.c"), "-o", str(H / f"{f}.o"), "-I", str(H)], check=True)
subprocess.run(["gcc", "-O2", "-o", str(H / "drv"), str(H / "drv.c"), str(H / "new.o"), str(H / "old.o"), "-lm"], check=True)
# interleave: run the whole set several times, alternating
res = {}
for rep in range(int(sys.argv[2]) if len(sys.argv) > 2 else 5):
    out = subprocess.run([str(H / "drv"), "7"], capture_output=True, text=True, check=True).stdout
    for line in out.splitlines():
        p = line.split(); key = tuple(p[1:4]); res.setdefault(key, []).extend(map(float, p[4:]))
def ir(c):
    out = H / f"cg.{c}"
    subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}", str(H / "drv"), "count", str(c)], capture_output=True, check=True)
    m = re.search(r"^summary: (\d+)", out.read_text(), re.M); out.unlink(); return int(m.group(1))
base = ir(-1)
print(f"{'function':22s} prec   ns old   ns new  ratio   Ir old  Ir new")
for i in range(0, len(cases), 2):
    name, prec = cases[i][0], cases[i][1]
    o, n = res[(name, prec, "old")], res[(name, prec, "att")]
    mo, mn = statistics.median(o), statistics.median(n)
    ro, rn = (ir(i) - base) / (10 * 1024), (ir(i + 1) - base) / (10 * 1024)
    print(f"{name:22s} {prec}  {mo:7.2f}  {mn:7.2f}  {mn/mo:5.3f}  {ro:7.1f} {rn:7.1f}")
shutil.rmtree(H)
