"""Generation: the time of each `python -m derive` stage, from the
`[derive] <stage> <seconds> s` lines of `python -m derive --check` (which
builds everything into a temporary directory and leaves generated/ alone)."""
import re
import subprocess
import sys
import time

from .env import ROOT

_STAGE = re.compile(r"^\[derive\] (.+?)\s+(\d+\.\d+) s$")


def measure(log=print):
    t0 = time.perf_counter()
    res = subprocess.run([sys.executable, "-m", "derive", "--check"], cwd=ROOT, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    stages = []
    for line in res.stdout.splitlines():
        m = _STAGE.match(line.strip())
        if m:
            stages.append([m.group(1).strip(), float(m.group(2))])
    stale = [line.split("stale: ", 1)[1] for line in res.stderr.splitlines() if "stale: " in line]
    failed = [line for line in res.stderr.splitlines() if "FAILED:" in line]
    log(f"[bench] generation: {len(stages)} stages, {wall:.1f} s, exit {res.returncode}")
    return {"stages": stages, "wall_s": wall, "returncode": res.returncode,
            "stale": stale, "failed": failed}
