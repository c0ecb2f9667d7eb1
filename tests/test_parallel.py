"""derive/parallel.py and the deferred proofs of `python -m derive`: a stage run
in a forked child gives its value, or raises its exception, in the parent; an
identity queued while proofs are deferred is decided later and still fails,
naming itself, also when a later stage fails first."""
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
