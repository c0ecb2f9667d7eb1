"""Tests for derive/audit/: the verdicts checked by hand, the structure of the
report, and an independent numeric counterexample for the seed's eq. (31)."""
import json

import numpy as np
import pytest
import sympy as sp

from derive import audit

EXPECTED = {  # verdicts checked by hand (see docs/seed-audit.md for the reasons)
    1: "holds", 2: "holds", 5: "holds", 15: "holds", 16: "fails", 17: "fails", 18: "fails",
    19: "fails", 20: "fails", 21: "holds", 23: "fails", 25: "approximation", 28: "fails",
    31: "fails", 32: "holds", 33: "holds", 34: "fails", 35: "holds", 36: "fails", 37: "holds",
    41: "holds", 43: "holds",
}


@pytest.fixture(scope="module")
def entries():
    return audit.run_audit()


@pytest.fixture(scope="module")
def by_eq(entries):
    return {e["equation"]: e for e in entries}


@pytest.mark.parametrize("eq, verdict", sorted(EXPECTED.items()))
def test_verdict(by_eq, eq, verdict):
    assert by_eq[eq]["verdict"] == verdict, by_eq[eq]["detail"]


def test_every_equation_once(entries):
    assert [e["equation"] for e in entries] == list(range(1, 44))
    for e in entries:
        assert e["verdict"] in audit.VERDICTS
        assert e["title"] and e["as_written"] and e["detail"]


def test_fails_have_corrected_and_approximations_error_terms(entries):
    for e in entries:
        assert ("corrected" in e) == (e["verdict"] == "fails"), e["equation"]
        assert ("error_term" in e) == (e["verdict"] == "approximation"), e["equation"]
        if e["verdict"] == "fails":
            assert "Corrected form verified" in e["detail"]


def test_json_serialisable_and_deterministic(entries):
    for e in entries:
        assert all(isinstance(x, (str, int)) for x in e.values())
    assert json.dumps(entries, sort_keys=True) == json.dumps(audit.run_audit(), sort_keys=True)


def test_details_name_the_findings(by_eq):
    assert "zxy" in by_eq[35]["detail"]
    assert "z-y-x" in by_eq[34]["detail"] and "atan2" in by_eq[34]["corrected"]
    assert "det = -1" in by_eq[31]["detail"]
    assert r"\frac{1}{2}[\phi]_\times^2" in by_eq[25]["error_term"]


def test_markdown(entries):
    md = audit.render_markdown(entries)
    assert "| (31) | fails | Quaternion DCM |" in md
    assert md.count("\n## (") == 43


def test_undecidable_check_raises():
    x = sp.Symbol("x", real=True)
    with pytest.raises(audit.AuditError, match=r"\(99\)"):
        audit.check(99, "x^2 - x = 0", x**2 - x, 0, (), {x: 1})  # non-zero, but 0 at x = 1
    with pytest.raises(audit.AuditError):
        audit.must_hold(99, "x = 0", x, 0)


SECTIONS = {"rodrigues": range(1, 12), "exponential": range(12, 26), "quaternion": range(26, 35),
            "euler": range(35, 38), "appendix": range(38, 44)}


def test_every_seed_equation_has_exactly_one_registered_check():
    assert sorted(audit.SEED) == sorted(audit.CHECKS) == list(range(1, 44))
    for eq, registered in audit.CHECKS.items():
        assert registered.equation == eq and registered.title
        section = registered.run.__module__.rsplit(".", 1)[1]
        assert eq in SECTIONS[section], (eq, section)
    planted = dict(audit.CHECKS)
    with pytest.raises(audit.AuditError, match=r"\(35\) has two checks"):
        audit.equation(35, "a second check of (35)", registry=planted)(lambda: None)


def _planted(eq, run):
    checks = dict(audit.CHECKS)
    del checks[eq]
    audit.equation(eq, "planted", registry=checks)(run)
    return checks


def test_planted_wrong_check_raises_naming_the_equation():
    x = sp.Symbol("x", real=True)
    wrong_identity = _planted(5, lambda: {"verdict": "holds",
                                          "detail": audit.must_hold(5, "x = x + 1", x, x + 1)})
    with pytest.raises(audit.AuditError, match=r"\(5\)"):
        audit.run_audit(wrong_identity)
    unnamed_error = _planted(7, lambda: audit.must_hold(99, "x^2 = x", x**2, x))
    with pytest.raises(audit.AuditError, match=r"eq\. \(7\) planted: .*\(99\)"):
        audit.run_audit(unnamed_error)
    fails_uncorrected = _planted(12, lambda: {"verdict": "fails", "detail": "no corrected form"})
    with pytest.raises(audit.AuditError, match=r"\(12\): fails without a corrected form"):
        audit.run_audit(fails_uncorrected)
    missing = dict(audit.CHECKS)
    del missing[40]
    with pytest.raises(audit.AuditError, match=r"missing \[40\]"):
        audit.run_audit(missing)


def test_check_outside_the_polynomial_class_names_the_equation():
    x, y = sp.symbols("x y", real=True)
    with pytest.raises(audit.AuditError, match=r"eq\. \(98\): cannot turn atan2"):
        audit.check(98, "atan2", sp.atan2(y, x), 0)


# --- independent numeric counterexample for (31), plain numpy -----------------
def hamilton(p, q):
    p0, pv, q0, qv = p[0], p[1:], q[0], q[1:]
    return np.concatenate([[p0 * q0 - pv @ qv], p0 * qv + q0 * pv + np.cross(pv, qv)])


def seed31(q):
    q0, q1, q2, q3 = q
    return np.array([
        [q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
        [2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q0 * q1 - q2 * q3)],
        [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2]])


def test_seed31_counterexample_numpy():
    rng = np.random.default_rng(31)
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    conj = q * np.array([1, -1, -1, -1])
    # matrix of v -> q v q*, column by column
    R = np.column_stack([hamilton(hamilton(q, np.r_[0, e]), conj)[1:] for e in np.eye(3)])
    S = seed31(q)
    assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1)
    assert np.abs(S - R).max() > 1e-3                       # (31) is not q v q*
    assert np.abs(S.T @ S - np.eye(3)).max() > 1e-3         # ... and not even orthogonal
    diff = np.argwhere(~np.isclose(S, R))
    assert diff.tolist() == [[1, 2]]                        # only entry (2,3) is wrong
    assert np.isclose(S[1, 2], -R[1, 2])                    # by its sign
