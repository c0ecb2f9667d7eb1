"""Audit of the seed document's numbered equations (1)-(43), *as written*.

Every verdict comes from a SymPy computation:

* ``holds``         lhs - rhs reduces to 0 (after expansion, modulo the stated
                    polynomial side conditions such as |k| = 1 or
                    cos^2 + sin^2 = 1, via a Groebner-basis normal form);
* ``fails``         the normal form is not 0 *and* a concrete test point on the
                    constraint set gives unequal sides (the counterexample is
                    reported); the corrected equation is verified as ``holds``;
* ``approximation`` the equation is a truncation; its error term is derived
                    with ``sympy.series``;
* ``definition``    the equation defines notation; whatever can be checked
                    about it (consistency, side conditions) is checked.

The decision procedure is derive/ideal.py, the one `proof.prove` uses: sin/cos
become polynomial variables bound by the circle (and double-angle) relations, so
every check is polynomial ideal membership, which is decidable.  A check that
cannot be decided (normal form non-zero, but no counterexample at the test
point) raises AuditError naming the equation.  Output is deterministic.

Layout: seed.py (the seed's LaTeX, from seed_equations.txt), symbols.py,
decide.py (registry and checks), and one module per seed section, each check
registered with `@equation(number, title)`.
"""
from . import appendix, euler, exponential, quaternion, rodrigues  # noqa: F401  (register the checks)
from .decide import CHECKS, VERDICTS, AuditError, check, equation, must_hold
from .seed import INTRO, SEED

__all__ = ["AuditError", "CHECKS", "VERDICTS", "check", "equation", "must_hold",
           "render_markdown", "run_audit"]


def _entry(check_, found):
    eq = check_.equation
    if found["verdict"] not in VERDICTS:
        raise AuditError(f"eq. ({eq}): bad verdict {found['verdict']}")
    if found["verdict"] == "fails" and "corrected" not in found:
        raise AuditError(f"eq. ({eq}): fails without a corrected form")
    detail = found["detail"]
    if "_verify" in found:
        detail += " Corrected form verified: " + found["_verify"]
    entry = {"equation": eq, "verdict": found["verdict"], "title": check_.title,
             "as_written": SEED[eq], "detail": detail}
    entry.update({key: found[key] for key in ("corrected", "error_term") if key in found})
    return entry


def run_audit(checks=CHECKS):
    """One dict per seed equation, in order; every equation has exactly one check."""
    if sorted(checks) != sorted(SEED):
        missing, extra = sorted(set(SEED) - set(checks)), sorted(set(checks) - set(SEED))
        raise AuditError(f"checks do not match the seed: missing {missing}, not in the seed {extra}")
    return [_entry(checks[eq], _run(checks[eq])) for eq in sorted(checks)]


def _run(check_):
    """The check's result; an AuditError is made to name the registered equation."""
    try:
        return check_.run()
    except AuditError as err:
        if f"({check_.equation})" in str(err):
            raise
        raise AuditError(f"eq. ({check_.equation}) {check_.title}: {err}") from err


def render_markdown(entries):
    lines = [INTRO, "| Eq. | Verdict | Title |", "|---:|---|---|"]
    lines += [f"| ({e['equation']}) | {e['verdict']} | {e['title']} |" for e in entries]
    for e in entries:
        lines += ["", f"## ({e['equation']}) {e['title']} - {e['verdict']}", "",
                  "As written:", "", f"$$\n{e['as_written']}\n$$", "", f"**Check.** {e['detail']}"]
        if "corrected" in e:
            lines += ["", "**Corrected:**", "", f"$$\n{e['corrected']}\n$$"]
        if "error_term" in e:
            lines += ["", "**Error term:**", "", f"$$\n{e['error_term']}\n$$"]
    return "\n".join(lines) + "\n"
