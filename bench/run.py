"""python -m bench [--quick]: measure where the generated code stands (C vs
Eigen / textbook C, NumPy vs scipy, CasADi vs hand-written expressions,
accuracy of every target vs the 50-digit reference next to scipy and Eigen,
generation stage times) in one run, and write docs/benchmarks.md with PNG
plots in docs/img/ from the measured data (raw data: bench/results.json).

--quick runs reduced sizes (1-2 minutes on 2 idle cores) into a temporary directory unless --out
is given, so it never overwrites the committed report."""
import argparse
import datetime
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

from . import env

SECTIONS = ("c", "python", "casadi", "accuracy", "generation")


def _paths():
    for p in (env.ROOT, env.GENERATED / "python"):
        if str(p) not in sys.path:
            sys.path.insert(0, str(p))


def parse(argv):
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="reduced sizes, 1-2 minutes on 2 idle cores (default output: a temp dir)")
    ap.add_argument("--out", type=Path, help="directory for benchmarks.md, img/ and results.json "
                                             "(default: docs/ and bench/results.json; --quick: a temp dir)")
    ap.add_argument("--only", default=",".join(SECTIONS),
                    help=f"comma-separated sections to run (default all: {','.join(SECTIONS)}; "
                         "--quick skips generation unless named here)")
    ap.add_argument("--report-only", type=Path, metavar="RESULTS_JSON",
                    help="rewrite the report from a results.json of an earlier run, measure nothing")
    ap.add_argument("--keep-build", action="store_true", help="keep the temporary build directory")
    ap.add_argument("--workers", type=int, default=None, help="processes for the mpmath reference")
    return ap.parse_args(argv)


def outputs(args):
    if args.out:
        return args.out / "benchmarks.md", args.out / "img", args.out / "results.json"
    if args.quick:
        d = Path(tempfile.gettempdir()) / "attitude-bench-quick"
        return d / "benchmarks.md", d / "img", d / "results.json"
    return env.ROOT / "docs" / "benchmarks.md", env.ROOT / "docs" / "img", env.ROOT / "bench" / "results.json"


def measure(args, sections):
    from . import accuracy, casadi_bench, cspeed, generation, pyspeed
    build = Path(tempfile.mkdtemp(prefix="attitude-bench-"))
    res, times = {}, {}
    t_all = time.perf_counter()
    try:
        steps = {
            "c": lambda: cspeed.measure(build / "c", rounds=101 if args.quick else 2001,
                                        count_n=256 if args.quick else 1024),
            "python": lambda: pyspeed.measure(quick=args.quick),
            "casadi": lambda: casadi_bench.measure(quick=args.quick),
            "accuracy": lambda: accuracy.measure(build / "acc", quick=args.quick, workers=args.workers),
            "generation": generation.measure,
        }
        for name in SECTIONS:
            if name in sections:
                print(f"[bench] == {name} ==", flush=True)
                t = time.perf_counter()
                res[name] = steps[name]()
                times[name] = time.perf_counter() - t
    finally:
        if args.keep_build:
            print(f"[bench] build directory kept: {build}")
        else:
            shutil.rmtree(build, ignore_errors=True)
    res["meta"] = {"machine": env.machine(), "quick": args.quick, "section_times": times,
                   "runtime_s": time.perf_counter() - t_all,
                   "command": "python -m bench" + (" --quick" if args.quick else "")
                   + (f" --only {','.join(s for s in SECTIONS if s in sections)}"
                      if set(sections) != set(SECTIONS) - ({"generation"} if args.quick else set()) else ""),
                   "started": datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")}
    return res


def _jsonable(x):
    """JSON-ready copy (NaN / inf as strings)."""
    if isinstance(x, dict):
        return {str(k): _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, float) and x != x:
        return "nan"
    if isinstance(x, float) and x in (float("inf"), float("-inf")):
        return "inf" if x > 0 else "-inf"
    return x


def _unjson(x):
    if isinstance(x, dict):
        return {k: _unjson(v) for k, v in x.items()}
    if isinstance(x, list):
        return [_unjson(v) for v in x]
    if x in ("nan", "inf", "-inf"):
        return float(x)
    return x


def main(argv=None):
    args = parse(argv)
    _paths()
    md, img, js = outputs(args)
    if args.report_only:
        res = _unjson(json.loads(args.report_only.read_text()))
    else:
        problems = env.missing()
        if problems:
            print("[bench] cannot run, missing prerequisites:", file=sys.stderr)
            for p in problems:
                print(f"  - {p}", file=sys.stderr)
            print("[bench] see bench/README.md", file=sys.stderr)
            return 2
        sections = [s.strip() for s in args.only.split(",") if s.strip()]
        unknown = [s for s in sections if s not in SECTIONS]
        if unknown:
            print(f"[bench] unknown section(s) {unknown}; choose from {SECTIONS}", file=sys.stderr)
            return 2
        if args.quick and args.only == ",".join(SECTIONS):
            sections = [s for s in sections if s != "generation"]
        res = measure(args, sections)
        js.parent.mkdir(parents=True, exist_ok=True)
        js.write_text(json.dumps(_jsonable(res), separators=(",", ":")) + "\n")
    from . import report
    written = report.write(res, md, img)
    if not args.report_only:
        written.append(js)
    for p in written:
        print(f"[bench] wrote {p}")
    print(f"[bench] total {res['meta']['runtime_s']:.0f} s")
    return 0
