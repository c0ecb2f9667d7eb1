"""python -m derive [--check] [--out DIR] [--config FILE --out DIR]: derive -> verify -> audit -> emit -> check.

Builds generated/ and the generated docs (docs/derivations.md,
docs/seed-audit.md) in a staging tree, checks what it emitted (NumPy, the C
compiled with strict flags, CasADi module and saved Functions, all against
the registry's mpmath interpretation) and only then installs it atomically
(derive/install.py) into the source tree, or into DIR with --out.  From an
installed package (no source tree) it refuses unless --out is given.
--check builds the same way and fails if anything differs from the target.
Any failed identity, check or template exits 1 naming it; SIGTERM/SIGINT
remove the staging tree and exit 143/130.
--config FILE (TOML, derive/config.py) with --out DIR builds a library in the
configured convention into DIR instead (derive/configured.py); a bad
configuration exits 2 naming the key, a failed proof or test 1.
"""
import argparse
import filecmp
import json
import shutil
import signal
import sys
import threading
import time
import traceback
from pathlib import Path

from . import install as inst
from .parallel import _forking

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"
DOCS = set(inst.DOCS)


class Terminated(BaseException):
    def __init__(self, signum):
        super().__init__(f"terminated by signal {signum}")
        self.code = 128 + signum


class Stages:
    def __init__(self):
        self.times = {}

    def run(self, name, fn, *a):
        t = time.perf_counter()
        out = fn(*a)
        self.report(name, time.perf_counter() - t)
        return out

    def report(self, name, seconds, note=""):
        self.times[name] = seconds
        print(f"[derive] {name:<11} {seconds:6.2f} s{note}", flush=True)


def source_root():
    """ROOT when derive/ runs from this project's source tree, else None."""
    py = ROOT / "pyproject.toml"
    if py.is_file() and (ROOT / "templates").is_dir() and "attitude" in py.read_text():
        return ROOT
    return None


def symbolic(st):
    """The symbolic half: (registry, audit entries, derivations.md text); the seed
    audit (independent of the derivations) runs beside them (derive/parallel.py)."""
    from . import audit, docs
    from .kernels import build as build_kernels
    from .parallel import Background
    from .pipeline import derive_all, verify
    from .proof import LEDGER

    with Background(audit.run_audit) as audit_job:
        results = st.run("derive", derive_all)
        st.run("verify", verify, results)
        registry = st.run("registry", build_kernels, results)
        derivations = docs.derivations_md(LEDGER, registry)
        entries = st.run("audit", lambda: audit_job.result()[0])
    return registry, entries, derivations


def build(out_root, st=None):
    """Everything into out_root/generated and out_root/docs. Returns stage times."""
    from . import proof
    from .parallel import Background

    st = st or Stages()
    with proof.deferring() as pending:              # decided beside everything after them
        try:
            registry, entries, derivations = symbolic(st)
        except Exception as e:
            raise _root_cause(lambda: proof.decide_all(pending), e) from e
    with Background(proof.decide_all, pending) as proofs:
        try:
            _emit_and_check(out_root, st, registry, entries, derivations)
            n, seconds = proofs.result()
        except Exception as e:
            raise _root_cause(proofs.result, e) from e
    beside = ", beside the stages after 'registry'" if _forking() else ""
    st.report("proofs", seconds, f" ({n} identities{beside})")
    return st.times


def _root_cause(decide, e):
    """A failed proof queued before the failure e, else e: a wrong identity is named,
    not what failed downstream of it."""
    from .proof import DerivationError
    try:
        decide()
    except DerivationError as proof_failure:
        return proof_failure
    return e


def _emit_and_check(out_root, st, registry, entries, derivations):
    from . import audit, emit_c, emit_ext, selfcheck
    from .lower import lower_all
    from .parallel import Background

    gen, doc = out_root / "generated", out_root / "docs"
    gen.mkdir(parents=True)
    doc.mkdir(parents=True)
    (gen / "seed_audit.json").write_text(json.dumps(entries, indent=1, sort_keys=True) + "\n")
    (doc / "seed-audit.md").write_text(audit.render_markdown(entries))
    lowered = st.run("lower", lower_all, registry)      # once per (kernel, precision), for every target
    with Background(_emit_beside, registry, gen, lowered) as beside:     # beside the C stages
        st.run("emit C", emit_c.emit, registry, gen, lowered)
        st.run("emit ext", emit_ext.emit, registry, gen, lowered)
        selfcheck.run(registry, gen, st.run, lambda: _joined(st, beside))
    for cache in gen.rglob("__pycache__"):        # only the generator's files are installed
        shutil.rmtree(cache)
    (doc / "derivations.md").write_text(derivations)


def _emit_beside(registry, gen, lowered):
    """The NumPy package, then the CasADi module and Functions: {stage: seconds}."""
    from . import emit_casadi, emit_numpy
    times = {}
    for name, emit in (("emit NumPy", emit_numpy.emit), ("emit CasADi", emit_casadi.emit)):
        t = time.perf_counter()
        emit(registry, gen, lowered)
        times[name] = time.perf_counter() - t
    return times


def _joined(st, job):
    """Wait for the background emitters; report their times."""
    for name, seconds in job.result()[0].items():
        st.report(name, seconds, " (beside the C stages)" if _forking() else "")



def _tree(d):
    return sorted(p.relative_to(d).as_posix() for p in d.rglob("*")
                  if p.is_file() and "__pycache__" not in p.parts) if d.exists() else []


def differences(new_root, target=ROOT):
    diffs = []
    new_gen, old_gen = new_root / "generated", target / "generated"
    new_files, old_files = _tree(new_gen), _tree(old_gen)
    for f in sorted(set(new_files) ^ set(old_files)):
        diffs.append(f"generated/{f}: {'missing from' if f in new_files else 'not produced by'} the committed tree")
    for f in sorted(set(new_files) & set(old_files)):
        if not filecmp.cmp(new_gen / f, old_gen / f, shallow=False):
            diffs.append(f"generated/{f} differs")
    for f in sorted(DOCS):
        old = target / "docs" / f
        if not old.exists() or not filecmp.cmp(new_root / "docs" / f, old, shallow=False):
            diffs.append(f"docs/{f} differs")
    return diffs


def describe(e):
    """One line naming the failure; template errors name the template file and line."""
    import jinja2
    if isinstance(e, jinja2.TemplateSyntaxError):
        return f"template {e.filename or e.name}:{e.lineno}: {type(e).__name__}: {e.message}"
    frames = [f for f in traceback.extract_tb(e.__traceback__) if f.filename.endswith(".j2")]
    if frames:                  # raised while rendering: Jinja maps the frame to the template line
        return f"template {frames[-1].filename}:{frames[-1].lineno}: {type(e).__name__}: {e}"
    from .proof import DerivationError
    return str(e) if isinstance(e, DerivationError) else f"{type(e).__name__}: {e}"


def _on_signal(signum, frame):
    raise Terminated(signum)


class _Deferred:
    """Block SIGTERM/SIGINT during the install: it is short and must not be torn."""
    SIGNALS = {signal.SIGTERM, signal.SIGINT}

    def __enter__(self):
        if hasattr(signal, "pthread_sigmask"):
            signal.pthread_sigmask(signal.SIG_BLOCK, self.SIGNALS)

    def __exit__(self, *exc):
        if hasattr(signal, "pthread_sigmask"):
            signal.pthread_sigmask(signal.SIG_UNBLOCK, self.SIGNALS)


def _parse(argv):
    ap = argparse.ArgumentParser(prog="python -m derive", description=__doc__.splitlines()[0])
    ap.add_argument("--check", action="store_true", help="fail if generated/ or the generated docs are stale")
    ap.add_argument("--out", metavar="DIR", type=Path,
                    help="write (or with --check, compare) DIR/generated and DIR/docs instead of the source tree")
    ap.add_argument("--config", metavar="FILE", type=Path,
                    help="build a library in the convention of this TOML file into DIR (needs --out)")
    return ap.parse_args(argv)


def main(argv=None):
    args = _parse(argv)
    if args.config is not None:
        return _main_config(args)
    target = args.out.resolve() if args.out else source_root()
    if target is None:
        print(f"[derive] refusing: {ROOT} is not a source tree of attitude-codegen (derive is installed as a "
              "package), and writing generated/ and docs/ there would change an installed package. "
              "Run it from a source checkout, or pass --out DIR to write DIR/generated and DIR/docs.",
              file=sys.stderr)
        return 2
    main_thread = threading.current_thread() is threading.main_thread()
    old = {s: signal.signal(s, _on_signal) for s in _Deferred.SIGNALS} if main_thread else {}
    try:
        return _run(args, target)
    except Terminated as e:
        print(f"[derive] {e}; temporary files removed", file=sys.stderr)
        return e.code
    finally:
        for s, h in old.items():
            signal.signal(s, h)


def _main_config(args):
    from . import config as cfgmod
    from . import configured
    if args.out is None or args.check:
        print("[derive] --config needs --out DIR (and no --check)", file=sys.stderr)
        return 2
    try:
        cfg = cfgmod.load(args.config)
        out = args.out.resolve()
        configured.check_target(out)
    except (cfgmod.ConfigError, configured.OutError) as e:
        print(f"[derive] {args.config}: {e}" if isinstance(e, cfgmod.ConfigError) else f"[derive] {e}",
              file=sys.stderr)
        return 2
    main_thread = threading.current_thread() is threading.main_thread()
    old = {s: signal.signal(s, _on_signal) for s in _Deferred.SIGNALS} if main_thread else {}
    t0 = time.perf_counter()
    staging = configured.new_staging(out)
    try:
        try:
            summary = configured.build(staging, cfg, Stages())
        except cfgmod.ConfigError as e:      # e.g. a functions pattern that matches nothing
            print(f"[derive] {args.config}: {e}", file=sys.stderr)
            return 2
        except Exception as e:
            print(f"[derive] FAILED: {describe(e)}", file=sys.stderr)
            return 1
        with _Deferred():
            configured.install(out, staging)
    except Terminated as e:
        print(f"[derive] {e}; temporary files removed", file=sys.stderr)
        return e.code
    finally:
        shutil.rmtree(staging, ignore_errors=True)
        for s, h in old.items():
            signal.signal(s, h)
    worst = max(summary["worst"].values(), default=0.0)
    print(f"[derive] {summary['functions']} functions in the configured convention installed into {out} "
          f"(C test: worst {worst:.2f} eps) in {time.perf_counter() - t0:.1f} s")
    return 0


def _run(args, target):
    t0 = time.perf_counter()
    target.mkdir(parents=True, exist_ok=True)
    with _Deferred():
        inst.recover(target)
    staging = inst.new_staging(target)
    try:
        try:
            build(staging)
        except Exception as e:        # a failed identity, check or template: name it, install nothing
            print(f"[derive] FAILED: {describe(e)}", file=sys.stderr)
            return 1
        if args.check:
            diffs = differences(staging, target)
            for d in diffs:
                print(f"[derive] stale: {d}", file=sys.stderr)
            print(f"[derive] --check: {'FAILED' if diffs else 'up to date'} ({time.perf_counter() - t0:.1f} s)")
            return 1 if diffs else 0
        with _Deferred():
            inst.install(target, staging)
    finally:
        with _Deferred():
            inst.discard(target, staging)
    print(f"[derive] installed into {target} in {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
