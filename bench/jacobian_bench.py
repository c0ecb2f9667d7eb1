"""Issue-12 Jacobian benchmark: every closed-form Jacobian kernel att_NAME_f64 of
the registry against the C that CasADi's code generator writes for the same
Jacobian (casadi.jacobian of the generated SX Function, tangent forms with
d = 0 substituted; CodeGenerator, casadi_real double), and against hand-written
Eigen/manif-style Jacobians where a well-known hand form exists
(bench/c/jacobian_hand.c): floating-point operations (ours: generated/opcount.json,
CasADi: the project's C operation counter over CasADi's C), ns per call (the
timing driver of bench/cspeed.py, same flags, callees in their own translation
unit, no LTO) and the agreement of the hand forms with ours.

    python -m bench.jacobian_bench [--rounds N] [--out DIR]

Writes bench/jacobian_results.json and docs/jacobian-benchmarks.md."""
import argparse
import ctypes
import json
import re
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from . import cspeed, env
from . import jacobian_modes as jm
from .jacobian_report import write_report

HERE = Path(__file__).resolve().parent
CSRC = HERE / "c"
sys.path.insert(0, str(env.ROOT / "tests"))
from c_harness import count_ops  # noqa: E402  (the project's C operation counter)

POOLS = {**cspeed.POOLS, "q1": ("Q", 4, 0), "q0": ("Q", 4, 517), "R1": ("R", 9, 0), "R0": ("R", 9, 517),
         "dtheta": ("PHI", 3, 0), "t": ("TH", 1, 0), "a": ("V", 3, 0), "b": ("V", 3, 517),
         "omega": ("V", 3, 0), "rates": ("V", 3, 0), "rpy_rates": ("V", 3, 0), "att_rates": ("V", 3, 0),
         "dt": ("TH", 1, 0)}
ARITH = ("mul", "add", "neg", "div", "sqrt", "trans", "abs")
OUT_SIZE = 128


def specs():
    from derive.pipeline import build_registry
    reg = build_registry()[0]
    by_name = {k.name: k for k in reg}
    return [s for s in (jm.spec_of(k, by_name) for k in reg if "jacobian" in k.name) if s is not None]


# ---------------------------------------------------------------- CasADi's C
def casadi_c(build, sps):
    """Generate casadi_jac.c; returns {kernel name: (Function, C symbol, counts)}."""
    import casadi as ca
    cg = ca.CodeGenerator("casadi_jac.c", {"casadi_real": "double", "with_header": False})
    funcs = {s.kernel.name: jm.codegen_function(s, f"cas_{s.kernel.name}") for s in sps}
    for f in funcs.values():
        cg.add(f)
    cg.generate(str(build) + "/")
    src = (build / "casadi_jac.c").read_text()
    bodies = dict(re.findall(r"^static int (casadi_f\d+)\(.*?\) \{\n(.*?)^\}", src, flags=re.S | re.M))
    entry = dict(re.findall(r"int (cas_\w+)\(const casadi_real\*\* arg.*?\{\n\s*return (casadi_f\d+)\(", src,
                            flags=re.S))
    out = {}
    for name, f in funcs.items():
        body = bodies[entry[f.name()]]
        out[name] = (f, f.name(), casadi_counts(body))
    return out


def casadi_counts(body):
    """Operations in a CasADi function body: pointer guards (arg[i] ? ... : 0, if (res[i]!=0))
    dropped; casadi_sq(x) counted as a multiplication; selects (c ? a : b) counted."""
    body = re.sub(r"arg\[\d+\] \? (arg\[\d+\]\[\d+\]) : 0", r"\1", body)
    body = re.sub(r"if \(res\[\d+\]!=0\) ", "", body)
    c = count_ops(body)
    c["mul"] += len(re.findall(r"\bcasadi_sq\(", body))
    c["select"] = body.count("?")
    return c


def total(c):
    return sum(c.get(k, 0) for k in ARITH)


# ---------------------------------------------------------------- timing driver cases
def _arg(p, fn):
    if p.kind == "o":
        return "JOUT"
    if p.name not in POOLS:
        raise KeyError(f"{fn}: no input pool for parameter {p.name!r}")
    pool, n, off = POOLS[p.name]
    idx = f"((i + {off}) & BENCH_MASK)" if off else "i"
    return f"{pool}64[{idx}]" if p.kind == "s" else f"{pool}64 + {n} * {idx}"


def _loop(n, fn, params):
    args = ", ".join(_arg(p, fn) for p in params)
    return f"static void L{n}(int n)\n{{\n    for (int i = 0; i < n; i++) {fn}({args});\n}}\n"


def _wrapper(name, f, params):
    """void wrap_cas_NAME(<our parameters>): CasADi's calling convention, static work arrays."""
    ins = [p for p in params if p.kind != "o"]
    sets = "".join(f"    arg[{i}] = {'&' if p.kind == 's' else ''}{p.name};\n" for i, p in enumerate(ins))
    return (f"static void wrap_{name}({', '.join(cspeed._param_text(p) for p in params)})\n{{\n"
            f"    const double *arg[{max(f.sz_arg(), 1)}];\n    double *res[{max(f.sz_res(), 1)}];\n"
            f"    casadi_int iw[{max(f.sz_iw(), 1)}];\n    double w[{max(f.sz_w(), 1)}];\n"
            f"{sets}    res[0] = {params[-1].name};\n    {name}(arg, res, iw, w, 0);\n}}\n")


def prototypes(names):
    """{name: [cspeed.Param]} of att_NAME_f64 for the given kernels (other prototypes not parsed)."""
    text = (env.GENERATED / "c" / "attitude.h").read_text()
    out = {}
    for m in re.finditer(r"^void att_(\w+)_f64\((.*)\);$", text, re.M):
        if m[1] in names:
            params = [cspeed.Param(p) for p in m[2].split(",")]
            for p, t in zip(params, m[2].split(",")):
                p.size = int(re.search(r"\[(\d+)\]", t)[1]) if "[" in t else 1
            out[m[1]] = params
    return out


def timeable(params):
    """Every input has a pool of its size (coning's 3N increments do not: counted, not timed)."""
    ins = [p for p in params if p.kind != "o"]
    return all(p.name in POOLS and POOLS[p.name][1] == p.size for p in ins)


def write_cases(build, sps, cas, hand):
    protos = prototypes({s.kernel.name for s in sps})
    decls, loops, table = ["typedef long long int casadi_int;\n", f"double JOUT[{OUT_SIZE}];\n"], [], []
    for s in sps:
        name, params = s.kernel.name, protos[s.kernel.name]
        if not timeable(params):
            continue
        f, sym, _ = cas[name]
        decls.append(f"int {sym}(const double **arg, double **res, casadi_int *iw, double *w, int mem);\n")
        loops.append(_wrapper(sym, f, params))
        impls = [("ours", f"att_{name}_f64"), ("casadi", f"wrap_{sym}")]
        if f"{name}_f64" in hand:
            decls.append(cspeed._decl(f"hand_{name}_f64", params))
            impls.append(("hand", f"hand_{name}_f64"))
        for impl, fn in impls:
            loops.append(_loop(len(table), fn, params))
            table.append(f'    {{"{name}", "f64", "{impl}", "{cspeed.signature(params)}", L{len(table)}}},\n')
    src = ("/* Case table of the Jacobian timing driver (generated by bench/jacobian_bench.py). */\n"
           '#include "attitude.h"\n#include "bench.h"\n\n' + "".join(dict.fromkeys(decls)) + "\n"
           + "\n".join(loops) + "\nconst struct bench_case BENCH_CASES[] = {\n" + "".join(table) + "};\n"
           + f"const int BENCH_NCASES = {len(table)};\n")
    (build / "cases.c").write_text(src)
    return len(table)


def build_all(build, sps):
    cc, F = env.c_compiler(), cspeed.CFLAGS
    inc = ["-I", str(env.GENERATED / "c"), "-I", str(CSRC)]
    cas = casadi_c(build, sps)
    o = {k: build / f"{k}.o" for k in ("ours", "casadi", "hand", "cases", "main")}
    cspeed.run_parallel([[cc, *F, "-c", cspeed.ATTITUDE_C[0], "-o", o["ours"]],
                         [cc, *F, "-c", build / "casadi_jac.c", "-o", o["casadi"]],
                         [cc, *F, "-c", CSRC / "jacobian_hand.c", "-o", o["hand"]]])
    hand = {s[len("hand_"):] for s in cspeed.defined_symbols(o["hand"])}
    ncases = write_cases(build, sps, cas, hand)
    cspeed.run_parallel([[cc, *F, *inc, "-c", build / "cases.c", "-o", o["cases"]],
                         [cc, "-std=gnu99", "-O2", *inc, "-c", CSRC / "speed_main.c", "-o", o["main"]]])
    exe = build / "jspeed"
    cspeed.run([cc, "-o", exe, o["main"], o["cases"], o["ours"], o["casadi"], o["hand"], "-lm"])
    lib = build / "hand.so"
    cspeed.run([cc, *F, "-fPIC", "-shared", CSRC / "jacobian_hand.c", cspeed.ATTITUDE_C[0], "-o", lib, "-lm"])
    return exe, lib, cas, hand, ncases


def hand_agreement(lib, sps, hand):
    """{kernel: max |hand - ours| / max |ours|} over the kernel's random sample points."""
    from derive import kinds
    from derive.cbuild import CFunction
    dll, out = ctypes.CDLL(str(lib)), {}
    for s in sps:
        if f"{s.kernel.name}_f64" not in hand:
            continue
        ours = CFunction(dll, s.kernel, "f64")
        theirs = CFunction(dll, s.kernel, "f64")
        theirs.fn = getattr(dll, f"hand_{s.kernel.name}_f64")
        theirs.fn.restype, theirs.fn.argtypes = None, ours.fn.argtypes
        xs = kinds.kernel_inputs(s.kernel, n=64, edges=False)
        worst = 0.0
        for row in zip(*xs):
            a, b = (next(iter(f(*row).values())) for f in (ours, theirs))
            worst = max(worst, float(np.abs(a - b).max() / np.abs(a).max()))
        out[f"{s.kernel.name}"] = worst
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=1001, help="interleaved timing rounds (default 1001)")
    ap.add_argument("--out", type=Path, default=None, help="directory for the JSON and the report "
                    "(default: bench/jacobian_results.json and docs/jacobian-benchmarks.md)")
    ap.add_argument("--keep-build", action="store_true")
    a = ap.parse_args(argv)
    t0 = time.time()
    tmp = Path(tempfile.mkdtemp(prefix="attitude-jbench-"))
    try:
        sps = specs()
        exe, lib, cas, hand, ncases = build_all(tmp, sps)
        print(f"[jbench] {len(sps)} Jacobian kernels, {ncases} cases; timing {a.rounds} rounds ...", flush=True)
        cases, _ = cspeed.time_driver(exe, a.rounds)
        agree = hand_agreement(lib, sps, hand)
    finally:
        if a.keep_build:
            print(f"[jbench] build kept in {tmp}")
        else:
            shutil.rmtree(tmp, ignore_errors=True)
    ops = json.loads((env.GENERATED / "opcount.json").read_text())
    rows = []
    for s in sps:
        name = s.kernel.name
        ns = {impl: float(np.median(cases[(name, "f64", impl)]["ns"]))
              for impl in ("ours", "casadi", "hand") if (name, "f64", impl) in cases}
        ratio = {impl: float(np.median(np.array(cases[(name, "f64", "ours")]["ns"]) / np.array(c["ns"])))
                 for impl in ("casadi", "hand") if (c := cases.get((name, "f64", impl)))}
        rows.append({"name": name, "base": s.base.name, "arg": s.arg, "rows": s.rows, "cols": s.cols,
                     "ops_ours": ops.get(name, {}).get("f64"), "ops_casadi": cas[name][2],
                     "ns": ns, "ratio": ratio, "hand_rel_diff": agree.get(name)})
    info = {"c_flags": " ".join(cspeed.CFLAGS), "rounds": a.rounds, "cases": ncases,
            "casadi": __import__("casadi").__version__, "seconds": round(time.time() - t0, 1),
            "measured": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()), "machine": env.machine()}
    res = {"info": info, "rows": rows}
    json_path = (a.out / "jacobian_results.json") if a.out else HERE / "jacobian_results.json"
    md_path = (a.out / "jacobian-benchmarks.md") if a.out else env.ROOT / "docs" / "jacobian-benchmarks.md"
    json_path.parent.mkdir(parents=True, exist_ok=True)
    json_path.write_text(json.dumps(res, indent=1, default=str) + "\n")
    write_report(res, md_path)
    print(f"[jbench] wrote {json_path} and {md_path} ({info['seconds']} s)")


if __name__ == "__main__":
    main()
