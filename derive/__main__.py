"""python -m derive [--check]: derive -> verify -> audit -> emit -> check.

Writes generated/ (atomically: a temporary tree, then swapped in) and the
generated docs (docs/derivations.md, docs/seed-audit.md).  --check builds
everything in a temporary place and fails if anything differs from the
committed files.  Any failed identity or check exits 1 naming it.
"""
import argparse
import filecmp
import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
DOCS = {"derivations.md", "seed-audit.md"}


class Stages:
    def __init__(self):
        self.times = {}

    def run(self, name, fn, *a):
        t = time.perf_counter()
        out = fn(*a)
        self.times[name] = time.perf_counter() - t
        print(f"[derive] {name:<10} {self.times[name]:6.2f} s", flush=True)
        return out


def build(out_root):
    """Everything into out_root/generated and out_root/docs. Returns stage times."""
    from . import audit, docs, emit_c, emit_casadi, emit_numpy, selfcheck
    from .pipeline import derive_all, verify
    from .kernels import build as build_kernels
    from .proof import LEDGER

    st = Stages()
    results = st.run("derive", derive_all)
    st.run("verify", verify, results)
    registry = st.run("registry", build_kernels, results)
    entries = st.run("audit", audit.run_audit)
    gen, doc = out_root / "generated", out_root / "docs"
    gen.mkdir(parents=True)
    doc.mkdir(parents=True)
    (gen / "seed_audit.json").write_text(json.dumps(entries, indent=1, sort_keys=True) + "\n")
    (doc / "seed-audit.md").write_text(audit.render_markdown(entries))
    st.run("emit C", emit_c.emit, registry, gen)
    st.run("emit NumPy", emit_numpy.emit, registry, gen)
    st.run("emit CasADi", emit_casadi.emit, registry, gen)
    st.run("check", selfcheck.run, registry, gen)
    (doc / "derivations.md").write_text(docs.derivations_md(LEDGER, registry))
    return st.times


def _tree(d):
    return sorted(p.relative_to(d).as_posix() for p in d.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts)


def differences(new_root):
    diffs = []
    new_files, old_files = _tree(new_root / "generated"), _tree(GENERATED) if GENERATED.exists() else []
    for f in sorted(set(new_files) ^ set(old_files)):
        diffs.append(f"generated/{f}: {'missing from' if f in new_files else 'not produced by'} the committed tree")
    for f in sorted(set(new_files) & set(old_files)):
        if not filecmp.cmp(new_root / "generated" / f, GENERATED / f, shallow=False):
            diffs.append(f"generated/{f} differs")
    for f in sorted(DOCS):
        old = ROOT / "docs" / f
        if not old.exists() or not filecmp.cmp(new_root / "docs" / f, old, shallow=False):
            diffs.append(f"docs/{f} differs")
    return diffs


def install(new_root):
    """Swap the new generated/ in (rename, not copy-over) and replace the docs."""
    old = ROOT / f".generated-old-{os.getpid()}"
    if GENERATED.exists():
        GENERATED.rename(old)
    shutil.move(str(new_root / "generated"), GENERATED)
    shutil.rmtree(old, ignore_errors=True)
    (ROOT / "docs").mkdir(exist_ok=True)
    for f in sorted(DOCS):
        tmp = ROOT / "docs" / f".{f}.tmp"
        shutil.copyfile(new_root / "docs" / f, tmp)
        os.replace(tmp, ROOT / "docs" / f)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if generated/ or the generated docs are stale")
    args = ap.parse_args(argv)
    from .proof import DerivationError
    t0 = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix=".derive-", dir=ROOT) as tmp:
        try:
            build(Path(tmp))
        except DerivationError as e:
            print(f"[derive] FAILED: {e}", file=sys.stderr)
            return 1
        except Exception as e:  # a check that raised: name it, leave generated/ untouched
            print(f"[derive] FAILED: {type(e).__name__}: {e}", file=sys.stderr)
            return 1
        if args.check:
            diffs = differences(Path(tmp))
            for d in diffs:
                print(f"[derive] stale: {d}", file=sys.stderr)
            print(f"[derive] --check: {'FAILED' if diffs else 'up to date'} ({time.perf_counter() - t0:.1f} s)")
            return 1 if diffs else 0
        install(Path(tmp))
    print(f"[derive] done in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
