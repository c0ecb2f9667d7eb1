"""derive/parallel.py and the deferred proofs of `python -m derive`: a stage run
in a forked child gives its value, or raises its exception, in the parent; an
identity queued while proofs are deferred is decided later and still fails,
naming itself, also when a later stage fails first; work Recorded beside earlier
work lands in the ledger, the proof queue and the module tables as if run in the
serial order."""
import os

import pytest
import sympy as sp

from derive import __main__ as cli
from derive import parallel, proof
from derive.proof import DerivationError, Ledger


def _square_and_pid(x):
    return x * x, os.getpid()


def _fails():
    raise DerivationError("identity 'planted' (eq. 1) does not hold")


class _Unpicklable(Exception):
    def __init__(self, a, b):           # pickling re-creates it with one argument: fails
        super().__init__(f"{a} and {b}")


def _fails_oddly():
    raise _Unpicklable("left", "right")


def test_background_gives_the_childs_value():
    with parallel.Background(_square_and_pid, 7) as job:
        (value, pid), seconds = job.result()
    assert value == 49 and seconds >= 0
    assert (pid != os.getpid()) == parallel._forking()


def test_background_raises_the_childs_exception_in_the_parent():
    with pytest.raises(DerivationError, match="identity 'planted'"):
        with parallel.Background(_fails) as job:
            job.result()
    with pytest.raises(Exception, match="left and right"):
        with parallel.Background(_fails_oddly) as job:
            job.result()


def test_serial_mode_runs_in_this_process(monkeypatch):
    monkeypatch.setenv("ATTITUDE_DERIVE_SERIAL", "1")
    with parallel.Background(_square_and_pid, 3) as job:
        assert job.result()[0] == (9, os.getpid())


def test_a_queued_identity_is_decided_later_and_named():
    x, ledger = sp.Symbol("x"), Ledger()
    with proof.deferring() as pending:
        assert proof.prove("x + 1 = x", x + 1, x, ledger=ledger)       # queued, not yet decided
        proof.prove("x**2 = x*x", x ** 2, x * x, ledger=ledger)
    assert [ob[0] for ob in pending] == ["x + 1 = x", "x**2 = x*x"]
    with pytest.raises(DerivationError, match=r"identity 'x \+ 1 = x' \(eq. -\) does not hold"):
        proof.decide_all(pending)
    assert proof.decide_all(pending[1:]) == 1
    with pytest.raises(DerivationError, match=r"identity 'x \+ 1 = x'"):
        proof.prove("x + 1 = x", x + 1, x, ledger=ledger)               # not deferred: at once


def test_the_failed_identity_is_named_rather_than_what_failed_after_it():
    x, ledger = sp.Symbol("x"), Ledger()
    with proof.deferring() as pending:
        proof.prove("planted", x + 1, x, ledger=ledger)
    downstream = RuntimeError("check C 'f' at [0.0]: got 1, mpmath 2")
    cause = cli._root_cause(lambda: proof.decide_all(pending), downstream)
    assert isinstance(cause, DerivationError) and "identity 'planted'" in str(cause)
    assert cli._root_cause(lambda: proof.decide_all([]), downstream) is downstream


# --- Recorded: later work run beside earlier work, replayed in the serial order ---

@pytest.fixture
def ledger():
    """proof.LEDGER with one open section, restored afterwards."""
    saved = proof.LEDGER.sections, proof.LEDGER.identities
    proof.LEDGER.reset()
    proof.LEDGER.section("earlier")
    yield proof.LEDGER
    proof.LEDGER.sections, proof.LEDGER.identities = saved


def _later_work(claim_holds):
    x = sp.Symbol("x")
    proof.LEDGER.step("1", "later, in the open section", x)
    proof.LEDGER.section("later")
    proof.LEDGER.step("2", "later, in its own section", x)
    proof.prove("later claim", x + (0 if claim_holds else 1), x, eq="2")
    return os.getpid()


@pytest.mark.parametrize("serial", [False, True])
def test_recorded_work_lands_in_the_serial_order(ledger, monkeypatch, serial):
    if serial:
        monkeypatch.setenv("ATTITUDE_DERIVE_SERIAL", "1")
    with parallel.Recorded(_later_work, True) as job:
        ledger.step("0", "earlier, done meanwhile", sp.Symbol("y"))
        pid = job.replayed()
    assert (pid == os.getpid()) == (serial or not parallel._forking())
    assert [s.title for s in ledger.sections] == ["earlier", "later"]
    assert [s.text for s in ledger.sections[0].steps] == ["earlier, done meanwhile", "later, in the open section"]
    assert [s.text for s in ledger.sections[1].steps] == ["later, in its own section"]
    assert [i.name for i in ledger.identities] == ["later claim"]


def test_a_recorded_false_identity_fails_at_replay_or_is_queued(ledger):
    with pytest.raises(DerivationError, match=r"identity 'later claim' \(eq. 2\) does not hold"):
        with parallel.Recorded(_later_work, False) as job:
            job.replayed()
    with proof.deferring() as pending:
        with parallel.Recorded(_later_work, False) as job:
            job.replayed()
        assert [ob[0] for ob in pending] == ["later claim"]
        with pytest.raises(DerivationError, match="'later claim'"):
            proof.decide_all(pending)
        pending.clear()


def _fill(key):
    SEEN.add(key)
    NAMED[key] = sp.Integer(len(key))
    NAMED["shared"] = sp.Symbol(key)         # replaces the parent's entry
    return len(SEEN)


SEEN, NAMED, UNCARRIED = set(), {}, {}


@pytest.fixture
def tables(monkeypatch):
    monkeypatch.setattr(parallel, "TABLES", {})
    for t in (SEEN, NAMED, UNCARRIED):
        t.clear()
    NAMED["shared"] = sp.Symbol("parent")
    parallel.table("seen", SEEN)
    parallel.table("named", NAMED)
    parallel.table("uncarried", UNCARRIED, carried=False)


def test_what_recorded_work_adds_to_a_table_comes_back(ledger, tables):
    with parallel.Recorded(_fill, "abc") as job:
        SEEN.add("parent's")
        assert job.replayed() == 1                 # the child saw only its own entry
    assert SEEN == {"parent's", "abc"}
    assert NAMED == {"abc": 3, "shared": sp.Symbol("abc")}


def _fill_uncarried():
    UNCARRIED["k"] = object()


def test_recorded_work_may_not_grow_an_uncarried_table(ledger, tables):
    with pytest.raises(RuntimeError, match="_fill_uncarried added to the table 'uncarried'"):
        with parallel.Recorded(_fill_uncarried) as job:
            job.replayed()
