"""python -m bench.ufunc_bench [--quick] [--out DIR]: the compiled backend of
attitude.NAME (the gufuncs of _attitude_ufunc) against the NumPy fallback,
scipy.spatial.transform.Rotation and SymForce's `sym` runtime (Rot3), measured
in one run, written to docs/ufunc-benchmarks.md (raw data:
bench/ufunc_results.json; --quick: reduced sizes into a temp directory).

* single rotation: ns per call (timeit; every repeat is one round over all
  cases and backends, so a loaded stretch of the shared machine hits every
  case alike; the best repeat);
* batch: rows per second at 10^5 and 10^7 rows (--quick: 10^5 and 10^6),
  float64 and float32 (ours), float64 (scipy; NumPy fallback at the small size),
  and the raw gufunc writing into a preallocated, already touched `out=`
  (what the computation costs without the first touch of a fresh output's
  pages), the best of interleaved repeats;
* C floor (bench/ufunc_bound.py): at the small size, ns per row of the
  extension's inner loop and of the bare att_NAME call on the same rows, timed
  in C;
* memory: peak traced allocation during one call (tracemalloc: NumPy reports
  its buffers to it) minus the result's size, relative to the result's size.
The scipy calls are those of bench/pyspeed.py (same inputs, same cases)."""
import argparse
import datetime
import json
import os
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path
from types import SimpleNamespace

import numpy as np

from . import env, pyspeed, ufunc_bound

SIZES, QUICK_SIZES = (10 ** 5, 10 ** 7), (10 ** 5, 10 ** 6)
MEMORY_ROWS = 10 ** 6


def _sym_cases():
    """{case: sym(x)} over pyspeed's single-rotation inputs (storage [x, y, z, w]
    lists prepared beforehand, so sym is timed on its own input form)."""
    try:
        import sym
    except ImportError:
        return {}
    R3 = sym.Rot3
    return {
        "quat_to_dcm": lambda x: R3.from_storage(x["q_sym"]).to_rotation_matrix(),
        "dcm_to_quat": lambda x: R3.from_rotation_matrix(x["R"]).to_storage(),
        "quat_multiply": lambda x: R3.from_storage(x["p_sym"]).compose(R3.from_storage(x["q_sym"])).to_storage(),
        "quat_rotate (apply)": lambda x: R3.from_storage(x["q_sym"]) * x["v"],
        "rotvec_to_quat": lambda x: R3.from_tangent(x["phi"]).to_storage(),
        "rotvec_to_dcm": lambda x: R3.from_tangent(x["phi"]).to_rotation_matrix(),
        "quat_to_rotvec": lambda x: R3.from_storage(x["q_sym"]).to_tangent(),
        "dcm_to_rotvec": lambda x: R3.from_rotation_matrix(x["R"]).to_tangent(),
        "euler_zyx_to_quat": lambda x: R3.from_yaw_pitch_roll(*x["angles"]).to_storage(),
        "quat_to_euler_zyx": lambda x: R3.from_storage(x["q_sym"]).to_yaw_pitch_roll(),
    }


def _backends():
    import attitude
    from attitude import _compiled, _numpy
    ext, why = _compiled.load()
    if ext is None:
        raise SystemExit(f"[bench] the compiled backend is not available: {why}")
    return SimpleNamespace(**_compiled.wrappers(ext)), _numpy, attitude


def _interleaved(fns, repeats, target):
    """{key: best seconds per call over the repeats}, the calls of one repeat
    interleaved (best, not median: on a shared machine the minimum is the
    estimate least disturbed by other work)."""
    counts = {k: pyspeed._calibrate(f, target) for k, f in fns.items()}
    times = {k: [] for k in fns}
    for _ in range(repeats):
        for k, f in fns.items():
            times[k].append(pyspeed._per_call(f, counts[k]))
    return {k: min(v) for k, v in times.items()}


def _once(fns, repeats):
    """{key: best seconds of single calls} for calls too long to repeat in a loop."""
    times = {k: [] for k in fns}
    for _ in range(repeats):
        for k, f in fns.items():
            t = time.perf_counter()
            f()
            times[k].append(time.perf_counter() - t)
    return {k: min(v) for k, v in times.items()}


def _peak_extra(fn):
    """(peak traced bytes during fn() - bytes of its result, result bytes)."""
    tracemalloc.start()
    tracemalloc.reset_peak()
    out = fn()
    _, peak = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    size = sum(o.nbytes for o in out) if isinstance(out, tuple) else np.asarray(out).nbytes
    return peak - size, size


def _raw(label, x):
    """(gufunc, inputs) of a pyspeed case: attitude.gufuncs.NAME and its input arrays."""
    from attitude import gufuncs
    name = label.split(" ")[0]
    if name in ("quat_multiply", "quat_rotate"):
        keys = ["p", "q"] if name == "quat_multiply" else ["q", "v"]
    elif name.startswith("euler_"):
        seq = name.split("_")[1]
        keys = ["angles_p" if seq[0] == seq[2] else "angles"]
    else:
        keys = [{"quat": "q", "dcm": "R", "rotvec": "phi"}[name.split("_")[0]]]
    return getattr(gufuncs, name), [x[k] for k in keys]


def _floor(rows, x, log):
    """rows[label]['floor']: C ns per row of the inner loop and of the bare kernel (f64, f32)."""
    from attitude._compiled import SIGNATURES
    names = sorted({label.split(" ")[0] for label in rows})
    lib = ufunc_bound.build(names, SIGNATURES)
    if lib is None:
        log("[bench] no C compiler: no C floor")
        return
    rows[next(iter(rows))]["libm_ns"] = ufunc_bound.libm(lib)
    for label, row in rows.items():
        gufunc, args = _raw(label, x)
        shape = ufunc_bound._shapes(SIGNATURES[gufunc.__name__])[-1]
        row["floor"] = ufunc_bound.measure(lib, gufunc.__name__, args, shape)
        log(f"[bench] ufunc floor {label}: " + ", ".join(f"{k} {v * 1e9:.1f} ns" for k, v in row["floor"].items()))


def measure(quick=False, log=print):
    ours, fallback, _ = _backends()
    sym_cases = _sym_cases()
    repeats, target = (5, 0.01) if quick else (21, 0.02)
    single = pyspeed._inputs(None)
    single.update(q_sym=[*single["q"][1:], single["q"][0]], p_sym=[*single["p"][1:], single["p"][0]])
    compiled_cases = {c[0]: c for c in pyspeed.cases(ours)}
    numpy_cases = {c[0]: c for c in pyspeed.cases(fallback)}
    rows = {label: {"case": label} for label in compiled_cases}
    fns = {}
    for label, (_, f, scipy_f) in compiled_cases.items():
        fns[label, "compiled"] = lambda f=f: f(single)
        fns[label, "numpy"] = lambda g=numpy_cases[label][1]: g(single)
        fns[label, "scipy"] = lambda s=scipy_f: s(single)
        if label in sym_cases:
            fns[label, "sym"] = lambda s=sym_cases[label]: s(single)
    best = _interleaved(fns, repeats, target)
    for (label, key), t in best.items():
        rows[label].setdefault("single", {})[key] = t
    for label in rows:
        log(f"[bench] ufunc single {label}: " + ", ".join(f"{k} {v * 1e9:.0f} ns" for k, v in
                                                          rows[label]["single"].items()))
    for n in (QUICK_SIZES if quick else SIZES):
        x64 = pyspeed._inputs(n)
        x32 = {k: v.astype(np.float32) for k, v in x64.items()}
        reps = 3 if n > 10 ** 6 else 11
        for label, (_, f, scipy_f) in compiled_cases.items():
            gufunc, args = _raw(label, x64)
            out = gufunc(*args)                          # allocated and touched before timing
            fns = {"compiled": lambda f=f: f(x64), "compiled_f32": lambda f=f: f(x32),
                   "compiled_out": lambda g=gufunc, a=args, o=out: g(*a, out=o),
                   "scipy": lambda s=scipy_f: s(x64)}
            if n <= 10 ** 6:
                fns["numpy"] = lambda g=numpy_cases[label][1]: g(x64)
            t = _once(fns, reps)
            rows[label][f"batch_{n}"] = {k: n / v for k, v in t.items()}     # rows per second
            log(f"[bench] ufunc batch {n} {label}: " + ", ".join(f"{k} {v / 1e6:.1f} Mrow/s" for k, v in
                                                                rows[label][f"batch_{n}"].items()))
        if n == (QUICK_SIZES if quick else SIZES)[0]:
            _floor(rows, x64, log)
        del x64, x32, out, fns
    xm = pyspeed._inputs(MEMORY_ROWS)
    for label, (_, f, scipy_f) in compiled_cases.items():
        mem = {}
        for key, fn in (("compiled", lambda: f(xm)), ("numpy", lambda: numpy_cases[label][1](xm)),
                        ("scipy", lambda: scipy_f(xm))):
            extra, size = _peak_extra(fn)
            mem[key] = extra / size
        rows[label]["memory"] = mem
    return {"info": {"sizes": list(QUICK_SIZES if quick else SIZES), "memory_rows": MEMORY_ROWS,
                     "repeats": repeats, "target_s": target, "sym": bool(sym_cases)},
            "rows": list(rows.values())}


# ---------------------------------------------------------------- report
def _ns(s):
    return f"{s * 1e9:,.0f}"


def _table(header, rows):
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header),
                      *("| " + " | ".join(map(str, r)) + " |" for r in rows)])


def _missing(ratio, goal, unit):
    """'worst 1.2x; below: a 1.2x, b 2.1x' over {case: ratio}."""
    below = sorted((v, k) for k, v in ratio.items() if v < goal)
    worst = min(ratio.values())
    return f"worst {worst:.2f}{unit}" + (f"; {len(below)} below: " + ", ".join(f"{k} {v:.2f}{unit}" for v, k in below)
                                         if below else "")


def _over_floor(rows, ratio, n):
    """Cases below 3x whose bare C kernel alone takes more than a third of scipy's time per row."""
    over = [r["case"] for r in rows if ratio[r["case"]] < 3 and "floor" in r
            and r["floor"]["bare_f64"] * r[f"batch_{n}"]["scipy"] > 1 / 3]
    return f"; of these the bare C kernel alone is above scipy's time / 3 for {len(over)}: {', '.join(over)}" \
        if over else ""


def _floor_when(info):
    m = info.get("floor_meta")
    return [f"This section was measured again with `--floor` on {m['started']} (load average {m['load']} "
            "at its start), after the run above; the scipy column is that run's.", ""] if m else []


def _libm_lines(rows):
    ns = next((r["libm_ns"] for r in rows if "libm_ns" in r), None)
    if ns is None:
        return []
    return ["Elementary functions, ns per call in the same harness (4096 arguments in [-1, 1), best of 200 "
            "passes, one call per row in a loop compiled with the flags above): glibc's "
            + ", ".join(f"`{k}` {v:.1f}" for k, v in ns.items() if not k.startswith("att__")) +
            "; the generated C library's own (what the kernels call; in this loop GCC vectorises "
            "`att__atan2_f32` with SSE2, the others run one call per row as in the bare kernels) " + ", ".join(f"`{k}` {v:.1f}" for k, v in ns.items() if k.startswith("att__")) + ".",
            ""]


def _out_ratio(b):
    return f"{b['compiled_out'] / b['scipy']:.1f}" if "compiled_out" in b else "-"


def report(res):
    info, rows, meta = res["ufunc"]["info"], res["ufunc"]["rows"], res["meta"]
    m = meta["machine"]
    small, big = info["sizes"]
    single = [[r["case"], _ns(r["single"]["compiled"]), _ns(r["single"]["numpy"]), _ns(r["single"]["scipy"]),
               _ns(r["single"]["sym"]) if "sym" in r["single"] else "-",
               f"{r['single']['compiled'] / r['single']['scipy']:.3f}",
               f"{r['single']['compiled'] / r['single']['sym']:.2f}" if "sym" in r["single"] else "-"]
              for r in rows]
    batch = []
    for r in rows:
        b1, b2 = r[f"batch_{small}"], r[f"batch_{big}"]
        batch.append([r["case"], f"{b1['compiled'] / 1e6:.1f}", f"{b1['compiled'] / b1['scipy']:.1f}",
                      f"{b1['compiled'] / b1['numpy']:.1f}", f"{b2['compiled'] / 1e6:.1f}",
                      f"{b2['compiled'] / b2['scipy']:.1f}", _out_ratio(b2),
                      f"{b1['compiled_f32'] / b1['compiled']:.2f}", f"{b2['compiled_f32'] / b2['compiled']:.2f}"])
    floor = [[r["case"], *(f"{r['floor'][k] * 1e9:.1f}" for k in ("loop_f64", "bare_f64")),
              f"{1e9 / r[f'batch_{small}']['scipy'] / 3:.1f}",
              "yes" if r["floor"]["bare_f64"] * r[f"batch_{small}"]["scipy"] <= 1 / 3 else "**no**",
              *(f"{r['floor'][k] * 1e9:.1f}" for k in ("loop_f32", "bare_f32")),
              f"{r['floor']['bare_f64'] / r['floor']['bare_f32']:.2f}"]
             for r in rows if "floor" in r]
    mem = [[r["case"], f"{r['memory']['compiled']:.3f}", f"{r['memory']['numpy']:.2f}",
            f"{r['memory']['scipy']:.2f}"] for r in rows]
    worst = lambda vals: max(vals) if vals else float("nan")
    goals = [
        ("single-rotation call <= 1 us", worst([r["single"]["compiled"] for r in rows]) <= 1e-6,
         f"slowest {worst([r['single']['compiled'] for r in rows]) * 1e9:.0f} ns"
         + "".join(f"; {r['case']} {r['single']['compiled'] * 1e9:.0f} ns" for r in rows
                   if r["single"]["compiled"] > 1e-6)),
        ("single-rotation <= 0.1x scipy", worst([r["single"]["compiled"] / r["single"]["scipy"] for r in rows]) <= 0.1,
         f"worst {worst([r['single']['compiled'] / r['single']['scipy'] for r in rows]):.3f}x"),
        ("single-rotation <= 0.5x sym", worst([r["single"]["compiled"] / r["single"]["sym"] for r in rows
                                               if "sym" in r["single"]]) <= 0.5,
         f"worst {worst([r['single']['compiled'] / r['single']['sym'] for r in rows if 'sym' in r['single']]):.2f}x"),
    ]
    for n in info["sizes"]:
        ratio = {r["case"]: r[f"batch_{n}"]["compiled"] / r[f"batch_{n}"]["scipy"] for r in rows}
        goals.append((f"batch >= 3x scipy at {n:.0e} rows", min(ratio.values()) >= 3,
                      _missing(ratio, 3, "x") + (_over_floor(rows, ratio, small) if n == small else "")))
    f32 = {f"{r['case']} ({n:.0e})": r[f"batch_{n}"]["compiled_f32"] / r[f"batch_{n}"]["compiled"]
           for r in rows for n in info["sizes"]}
    goals.append(("float32 >= 1.5x float64 throughput", min(f32.values()) >= 1.5, _missing(f32, 1.5, "x")))
    wm = worst([r["memory"]["compiled"] for r in rows])
    goals.append(("extra peak memory <= 0.1x the output (peak <= 1.1x output)", wm <= 0.1, f"worst {wm:.3f}x"))
    return "\n".join([
        "# Benchmarks: the compiled backend (NumPy gufuncs over the generated C)", "",
        f"Written by `{meta['command']}` ({meta['started']}, {meta['runtime_s']:.0f} s) from the numbers it "
        "measured in that one run; raw data `bench/ufunc_results.json`. Method: "
        "[bench/ufunc_bench.py](../bench/ufunc_bench.py) (docstring). Bitwise identity with the C library is a "
        "test (`tests/test_ufunc.py`), not a benchmark.", "",
        f"Machine: {m['cpu']}, {m['nproc']} logical CPUs, shared with other work (load average "
        f"{meta.get('load', '?')} at the start; every time is the best of interleaved repeats); {m['os']}; Python {m['python']}; "
        + ", ".join(f"{k} {v}" for k, v in m["modules"].items()) + ".", "",
        "## Goals (issue 13)", "",
        *(f"- {'met' if ok else '**not met**'}: {what} ({detail})" for what, ok, detail in goals), "",
        "## One rotation per call", "",
        "ns per call (best repeat); `attitude.NAME` on each backend; scipy `Rotation`; SymForce's `sym.Rot3` "
        "(from its storage list / matrix / tangent vector, as in bench/ufunc_bench.py).", "",
        _table(["case", "compiled", "NumPy fallback", "scipy", "sym", "compiled / scipy", "compiled / sym"],
               single), "",
        f"## Batches ({small:.0e} and {big:.0e} rows)", "",
        "Million rows per second of the compiled backend (float64), and ratios of throughput: over scipy "
        f"(float64), over the NumPy fallback (float64, at {small:.0e} rows), float32 over float64. "
        "Each call allocates its result: at the large size the first touch of its pages (720 MB for "
        "10^7 float64 DCMs) can cost seconds on a loaded virtual machine and is part of every "
        "backend's time; the column 'ours into out=' is the raw gufunc writing into a preallocated, "
        "already touched array (the computation without that first touch) over scipy's ordinary call.", "",
        _table(["case", f"Mrow/s {small:.0e}", "x scipy", "x NumPy", f"Mrow/s {big:.0e}", "x scipy",
                "x scipy, ours into out=", f"f32/f64 {small:.0e}", f"f32/f64 {big:.0e}"], batch), "",
        f"## What the C itself costs ({small:.0e} rows)", "",
        "ns per row timed in C on the same random rows (bench/ufunc_bound.py): the extension's inner loop "
        "(gather, fused check, kernel, store) and the bare `att_NAME` call alone, against a third of scipy's "
        "time per row (the budget of the 3x goal). Where the bare kernel is above that budget, no change of "
        "the loop can reach 3x: only faster kernels (elementary functions, branches) can. Last column: "
        "bare float64 time over bare float32 time (the f32/f64 throughput the C kernels allow).", "",
        *_floor_when(res["ufunc"]),
        _table(["case", "loop f64", "bare f64", "scipy / 3", "bare f64 within", "loop f32", "bare f32",
                "f32 speed-up of the bare kernel"], floor), "",
        *_libm_lines(rows),
        f"## Extra peak memory ({info['memory_rows']:.0e} rows, float64)", "",
        "Peak traced allocation during one call minus the result's size, as a fraction of the result's size "
        "(the inputs exist before the call and are not counted).", "",
        _table(["case", "compiled", "NumPy fallback", "scipy"], mem), "",
    ])


def _remeasure_floor(res):
    rows = {r["case"]: r for r in res["ufunc"]["rows"]}
    n = res["ufunc"]["info"]["sizes"][0]
    for r in rows.values():
        r.pop("libm_ns", None)
    res["ufunc"]["floor_meta"] = {
        "started": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z"),
        "load": " / ".join(f"{v:.1f}" for v in os.getloadavg()) if hasattr(os, "getloadavg") else "?"}
    _floor(rows, pyspeed._inputs(n), print)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m bench.ufunc_bench", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="10^5 and 10^6 rows, fewer repeats; into a temp dir")
    ap.add_argument("--out", type=Path, help="directory for ufunc-benchmarks.md and ufunc_results.json")
    ap.add_argument("--report-only", type=Path, metavar="RESULTS_JSON", help="rewrite the report, measure nothing")
    ap.add_argument("--floor", type=Path, metavar="RESULTS_JSON",
                    help="measure the C floor again (the report says when and at which load) and rewrite")
    args = ap.parse_args(argv)
    for p in (env.ROOT, env.GENERATED / "python"):
        if str(p) not in sys.path:
            sys.path.insert(0, str(p))
    out = args.out or (Path(tempfile.gettempdir()) / "attitude-ufunc-quick" if args.quick else None)
    md = out / "ufunc-benchmarks.md" if out else env.ROOT / "docs" / "ufunc-benchmarks.md"
    js = out / "ufunc_results.json" if out else env.ROOT / "bench" / "ufunc_results.json"
    if args.report_only:
        res = json.loads(args.report_only.read_text())
    elif args.floor:
        res = json.loads(args.floor.read_text())
        _remeasure_floor(res)
        args.floor.write_text(json.dumps(res, indent=1) + "\n")
    else:
        t0 = time.perf_counter()
        load = " / ".join(f"{v:.1f}" for v in os.getloadavg()) if hasattr(os, "getloadavg") else "?"
        res = {"ufunc": measure(args.quick)}
        res["meta"] = {"machine": env.machine(), "runtime_s": time.perf_counter() - t0, "load": load,
                       "command": "python -m bench.ufunc_bench" + (" --quick" if args.quick else ""),
                       "started": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")}
        from importlib import metadata
        try:
            res["meta"]["machine"]["modules"]["symforce-sym"] = metadata.version("symforce-sym")
        except metadata.PackageNotFoundError:
            res["meta"]["machine"]["modules"]["symforce-sym"] = "missing"
        js.parent.mkdir(parents=True, exist_ok=True)
        js.write_text(json.dumps(res, indent=1) + "\n")
    md.parent.mkdir(parents=True, exist_ok=True)
    md.write_text(report(res) + "\n")
    print(f"[bench] wrote {md}" + ("" if args.report_only else f" and {js}"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
