"""One stage beside the others on a second core: `Background(fn, *args)` runs
fn(*args) in a forked child process (it sees the parent's state as it is at
the fork, registry and lowered programs included, without pickling them) and
`result()` returns its value, or raises its exception in the parent (so a
failed check still names itself).  Where fork is not available (Windows,
macOS's default spawn), or ATTITUDE_DERIVE_SERIAL is set, fn runs at once in
the calling process: the same results, one core.  Leaving the `with` block
before `result()` (a failure elsewhere, SIGTERM) kills the child."""
import multiprocessing
import os
import pickle
import signal
import sys
import time


def _forking():
    return (sys.platform.startswith("linux") and "fork" in multiprocessing.get_all_start_methods()
            and not os.environ.get("ATTITUDE_DERIVE_SERIAL"))


def _child(conn, fn, args):
    from . import proof
    for s in (signal.SIGTERM, signal.SIGINT):       # the parent's handlers raise Terminated: not here
        signal.signal(s, signal.SIG_DFL)
    proof.take_deferred()                           # a background stage decides its own proofs at once
    t = time.perf_counter()
    try:
        msg = (True, fn(*args), time.perf_counter() - t)
    except BaseException as e:                      # noqa: BLE001 (re-raised in the parent)
        msg = (False, e, 0.0)
    try:
        data = pickle.dumps(msg)
        pickle.loads(data)                          # an exception that does not round-trip: its text
    except Exception:                               # noqa: BLE001
        data = pickle.dumps((False, RuntimeError(f"{type(msg[1]).__name__}: {msg[1]}"), 0.0))
    conn.send_bytes(data)
    conn.close()


class Background:
    def __init__(self, fn, *args):
        self.name = getattr(fn, "__name__", "stage")
        self._proc = None
        if not _forking():
            t = time.perf_counter()
            self._done = (True, fn(*args), time.perf_counter() - t)
            return
        ctx = multiprocessing.get_context("fork")
        self._conn, child_end = ctx.Pipe(duplex=False)
        sys.stdout.flush()
        sys.stderr.flush()
        self._proc = ctx.Process(target=_child, args=(child_end, fn, args), daemon=True)
        self._proc.start()
        child_end.close()

    def result(self):
        """(fn's value, seconds it took); its exception if it raised."""
        if self._proc is not None:
            try:
                self._done = pickle.loads(self._conn.recv_bytes())
            except EOFError:
                self._proc.join()
                raise RuntimeError(f"{self.name}: the background process died (exit code {self._proc.exitcode})")
            self._proc.join()
            self._proc = None
        ok, value, seconds = self._done
        if not ok:
            raise value
        return value, seconds

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self._proc is not None:
            self._proc.kill()
            self._proc.join()
            self._proc = None
        return False


# Module-level tables the derivations fill as they go (name -> (set or dict, carried)): what
# work run beside (Recorded) adds to a carried one comes back with its value; a table that
# is not carried (its entries do not pickle) must not grow there.
TABLES = {}


def table(name, empty, carried=True):
    """Register a module's append-only table (a set or dict) and return it."""
    TABLES[name] = (empty, carried)
    return empty


def _tabled(fn, *args):
    """(fn(*args), {table name: the entries fn added or replaced})."""
    before = {name: t.copy() for name, (t, _) in TABLES.items()}
    value = fn(*args)
    added = {}
    for name, (t, carried) in TABLES.items():
        old = before[name]
        if isinstance(t, dict):
            new = {k: v for k, v in t.items() if k not in old or old[k] is not v}
        else:
            new = t - old
        if new and not carried:
            raise RuntimeError(f"{getattr(fn, '__name__', fn)} added to the table '{name}', which does not "
                               "come back from a second process: run it in the parent")
        added[name] = new
    return value, added


class Recorded(Background):
    """A Background for work that comes later in the serial order than what the parent
    does meanwhile: fn's ledger entries and queued proofs (proof.recorded) and what it
    added to the TABLES come back with its value, and `replayed()` adds them in the
    parent, in the serial order."""

    def __init__(self, fn, *args):
        from . import proof
        super().__init__(proof.recorded, _tabled, fn, *args)
        self.name = getattr(fn, "__name__", "stage")

    def replayed(self):
        from . import proof
        value, added = proof.replay(self.result()[0])
        for name, entries in added.items():
            TABLES[name][0].update(entries)
        return value
