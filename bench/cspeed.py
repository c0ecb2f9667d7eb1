"""C speed: ns per call (interleaved timing rounds) and instructions per call
(callgrind) of every generated att_NAME_PREC against Eigen 3.4 and the
textbook C (bench/c/textbook.c).

The loop of each case is generated into cases.c, the callee lives in its own
translation unit (attitude_f64.c + attitude_f32.c / eigen_impl.cpp / textbook.c), nothing is
compiled with LTO, so every call is a real call."""
import re
import statistics
import subprocess
from pathlib import Path

from . import env

HERE = Path(__file__).resolve().parent
CSRC = HERE / "c"
ATTITUDE_C = [env.GENERATED / "c" / f"attitude_{p}.c" for p in ("f64", "f32")]
ATTITUDE_H = env.GENERATED / "c" / "attitude.h"

CFLAGS = ["-std=c99", "-O2"]
CXXFLAGS = ["-std=c++17", "-O2", "-DNDEBUG"]
IMPLS = ("ours", "eigen", "textbook")
PREFIX = {"ours": "att_", "eigen": "eig_", "textbook": "tb_"}
CTYPE = {"f64": "double", "f32": "float"}
SUFFIX = {"f64": "64", "f32": "32"}
# input parameter name -> (pool, entries per input, index offset)
POOLS = {"q": ("Q", 4, 0), "p": ("Q", 4, 517), "R": ("R", 9, 0), "phi": ("PHI", 3, 0),
         "angles": ("ANG", 3, 0), "rpy": ("ANG", 3, 0), "att": ("ANG", 3, 0),
         "k": ("K", 3, 0), "theta": ("TH", 1, 0), "v": ("V", 3, 0)}
_PROTO = re.compile(r"^void att_(\w+)_(f64|f32)\((.*)\);$", re.M)
_PARAM = re.compile(r"^(const )?(double|float) (?:\*)?(\w+)(\[(\d+)\])?$")


class Param:
    def __init__(self, text):
        m = _PARAM.match(text.strip())
        if not m:
            raise ValueError(f"cannot parse parameter {text!r}")
        self.const, self.ctype, self.name = bool(m.group(1)), m.group(2), m.group(3)
        self.array = m.group(4) is not None or "*" in text     # double *angle: a scalar output
        self.kind = "s" if not self.array else ("a" if self.const else "o")


def prototypes(header=ATTITUDE_H):
    """[(kernel name, precision, [Param])] in header order."""
    return [(m.group(1), m.group(2), [Param(p) for p in m.group(3).split(",")])
            for m in _PROTO.finditer(Path(header).read_text())]


def signature(params):
    return "".join(p.kind for p in params)


def run(cmd, **kw):
    res = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(map(str, cmd))} failed:\n{res.stderr[-4000:]}")
    return res


def run_parallel(cmds):
    procs = [(c, subprocess.Popen(c, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)) for c in cmds]
    for c, p in procs:
        _, err = p.communicate()
        if p.returncode != 0:
            raise RuntimeError(f"{' '.join(map(str, c))} failed:\n{err[-4000:]}")


def compile_objects(build, pic=False):
    """Object files of ours, Eigen and textbook (compiled in parallel); returns {impl: path}."""
    cc, cxx, inc = env.c_compiler(), env.cxx_compiler(), env.eigen_include()
    extra = ["-fPIC"] if pic else []
    tag = "pic" if pic else "exe"
    objs = {"ours": build / f"attitude.{tag}.o", "textbook": build / f"textbook.{tag}.o",
            "eigen": build / f"eigen_impl.{tag}.o"}
    ours = build / "attitude_both.c"     # one object of both precisions, as before the split
    ours.write_text("".join(f'#include "{f}"\n' for f in ATTITUDE_C))
    run_parallel([[cc, *CFLAGS, *extra, "-c", ours, "-o", objs["ours"]],
                  [cc, *CFLAGS, *extra, "-c", CSRC / "textbook.c", "-o", objs["textbook"]],
                  [cxx, *CXXFLAGS, *extra, f"-I{inc}", "-c", CSRC / "eigen_impl.cpp", "-o", objs["eigen"]]])
    return objs


def defined_symbols(obj):
    out = run(["nm", "--defined-only", "-g", obj]).stdout
    return {line.split()[-1] for line in out.splitlines() if line.strip()}


def available(objs):
    """{impl: set of 'name_prec'} that each object defines."""
    out = {}
    for impl, obj in objs.items():
        pre = PREFIX[impl]
        out[impl] = {s[len(pre):] for s in defined_symbols(obj) if s.startswith(pre)}
    return out


def _call(fn, params, prec, counter):
    suf = SUFFIX[prec]
    args = []
    for p in params:
        if p.kind == "o":
            args.append(f"OUT{suf}")
            continue
        if p.name not in POOLS:
            raise KeyError(f"{fn}: no input pool for parameter {p.name!r}")
        pool, n, off = POOLS[p.name]
        idx = f"((i + {off}) & BENCH_MASK)" if off else "i"
        args.append(f"{pool}{suf}[{idx}]" if p.kind == "s" else f"{pool}{suf} + {n} * {idx}")
    return f"static void L{counter}(int n)\n{{\n    for (int i = 0; i < n; i++) {fn}({', '.join(args)});\n}}\n"


def _decl(fn, params):
    return f"void {fn}({', '.join(_param_text(p) for p in params)});\n"


def _param_text(p):
    const = "const " if p.const else ""
    return f"{const}{p.ctype} *{p.name}" if p.array else f"{p.ctype} {p.name}"


def write_cases(build, protos, avail):
    """cases.c (loops + table) and empty.c (one empty function per signature)."""
    loops, table, decls, empties, n = [], [], [], {}, 0
    for name, prec, params in protos:
        key = f"{name}_{prec}"
        for impl in IMPLS:
            if key not in avail[impl]:
                continue
            fn = PREFIX[impl] + key
            if impl != "ours":
                decls.append(_decl(fn, params))
            sig = signature(params)
            loops.append(_call(fn, params, prec, n))
            table.append(f'    {{"{name}", "{prec}", "{impl}", "{sig}", L{n}}},\n')
            n += 1
            empties.setdefault((sig, prec), params)
    empty_src = ['/* Empty functions: the call baseline per signature (generated by bench/cspeed.py). */\n']
    for (sig, prec), params in empties.items():
        fn = f"empty_{sig}_{prec}"
        decls.append(_decl(fn, params))
        body = "".join(f"    (void){p.name};\n" for p in params)
        empty_src.append(f"void {fn}({', '.join(_param_text(p) for p in params)})\n{{\n{body}}}\n")
        loops.append(_call(fn, params, prec, n))
        table.append(f'    {{"empty", "{prec}", "empty", "{sig}", L{n}}},\n')
        n += 1
    src = ("/* Case table of the C timing driver (generated by bench/cspeed.py). */\n"
           '#include "attitude.h"\n#include "bench.h"\n\n' + "".join(decls) + "\n" + "\n".join(loops)
           + "\nconst struct bench_case BENCH_CASES[] = {\n" + "".join(table) + "};\n"
           + f"const int BENCH_NCASES = {n};\n")
    (build / "cases.c").write_text(src)
    (build / "empty.c").write_text("".join(empty_src))
    return n


def build_driver(build):
    """Compile and link the timing driver; returns (path, description of the build)."""
    cc, cxx = env.c_compiler(), env.cxx_compiler()
    objs = compile_objects(build)
    avail = available(objs)
    protos = prototypes()
    ncases = write_cases(build, protos, avail)
    inc = ["-I", str(env.GENERATED / "c"), "-I", str(CSRC)]
    run([cc, *CFLAGS, *inc, "-c", build / "cases.c", "-o", build / "cases.o"])
    run([cc, *CFLAGS, "-c", build / "empty.c", "-o", build / "empty.o"])
    run([cc, "-std=gnu99", "-O2", *inc, "-c", CSRC / "speed_main.c", "-o", build / "speed_main.o"])
    exe = build / "speed"
    run([cxx, "-o", exe, build / "speed_main.o", build / "cases.o", build / "empty.o",
         *objs.values(), "-lm"])
    info = {"c_flags": " ".join(CFLAGS), "cxx_flags": " ".join(CXXFLAGS) + " -I<eigen3>",
            "cases": ncases, "protos": len(protos),
            "with_eigen": sorted(avail["eigen"]), "with_textbook": sorted(avail["textbook"])}
    return exe, info


def time_driver(exe, rounds):
    """{(name, prec, impl): [ns per call per round]} and {(prec, sig): [...]} of the empty calls."""
    out = run([exe, "time", str(rounds)], timeout=3600).stdout
    cases, empty = {}, {}
    for line in out.splitlines():
        parts = line.split()
        if not parts or parts[0] != "T":
            continue
        name, prec, impl, sig = parts[1:5]
        vals = [float(x) for x in parts[5:]]
        if impl == "empty":
            empty[(prec, sig)] = vals
        else:
            cases[(name, prec, impl)] = {"sig": sig, "ns": vals}
    return cases, empty


def count_driver(exe, build, n):
    """Per call, from callgrind dumps (n calls minus n calls of an empty function of
    the same signature): instructions (Ir) and mispredicted conditional branches
    of callgrind's branch simulator (Bcm)."""
    out_file = build / "callgrind.out"
    run(["valgrind", "--tool=callgrind", "--branch-sim=yes", f"--callgrind-out-file={out_file}",
         "--dump-line=no", str(exe), "count", str(n)], timeout=3600)
    totals = {}
    for f in sorted(build.glob("callgrind.out*")):
        text = f.read_text(errors="replace")
        m = re.search(r"^desc: Trigger: Client Request: (\S+)$", text, re.M)
        ev = re.search(r"^events: (.+)$", text, re.M)
        s = re.search(r"^summary: (.+)$", text, re.M)
        if m and ev and s:
            vals = dict(zip(ev.group(1).split(), map(int, s.group(1).split())))
            totals[m.group(1)] = (vals.get("Ir", 0), vals.get("Bcm", 0))
    base = {(prec, sig): v for label, v in totals.items()
            for impl, _, prec, sig in [label.split(":")] if impl == "empty"}
    counts = {}
    for label, (ir, bcm) in totals.items():
        impl, name, prec, sig = label.split(":")
        if impl != "empty":
            b = base[(prec, sig)]
            counts[(name, prec, impl)] = ((ir - b[0]) / n, (bcm - b[1]) / n)
    return counts, {k: v[0] / n for k, v in base.items()}


def summarize(cases, empty, counts):
    """One row per (kernel, precision): ns/call of each impl, median ratios ours/other,
    instructions and mispredicted branches per call."""
    rows = {}
    for (name, prec, impl), c in cases.items():
        r = rows.setdefault((name, prec), {"name": name, "prec": prec, "ns": {}, "ratio": {}, "ir": {},
                                           "bcm": {}, "ratio_iqr": {}})
        r["ns"][impl] = statistics.median(c["ns"])
        r["ir"][impl], r["bcm"][impl] = counts.get((name, prec, impl), (None, None))
    for (name, prec), r in rows.items():
        ours = cases[(name, prec, "ours")]["ns"]
        for impl in ("eigen", "textbook"):
            if (name, prec, impl) in cases:
                ratios = [a / b for a, b in zip(ours, cases[(name, prec, impl)]["ns"])]
                q = statistics.quantiles(ratios, n=4)
                r["ratio"][impl] = statistics.median(ratios)
                r["ratio_iqr"][impl] = (q[0], q[2])
    base = {f"{prec}:{sig}": statistics.median(v) for (prec, sig), v in empty.items()}
    return list(rows.values()), base


def measure(build, rounds, count_n, log=print):
    build.mkdir(parents=True, exist_ok=True)
    exe, info = build_driver(build)
    log(f"[bench] C: {info['cases']} cases built; timing {rounds} rounds ...")
    cases, empty = time_driver(exe, rounds)
    log("[bench] C: instruction counts (callgrind) ...")
    counts, ir_base = count_driver(exe, build, count_n)
    rows, ns_base = summarize(cases, empty, counts)
    info.update(rounds=rounds, pool=1024, count_calls=count_n, empty_ns=ns_base,
                empty_ir={f"{p}:{s}": v for (p, s), v in ir_base.items()})
    return {"info": info, "rows": rows}
