"""How the audit decides and reports: the check registry (`@equation`), the
identity checks built on derive/ideal.py, and the verdict helpers."""
from dataclasses import dataclass
from typing import Callable

import sympy as sp

from derive import ideal

from .symbols import EYE3, THETA, UNIT


class AuditError(RuntimeError):
    """An audit check that should be decidable could not be decided."""


VERDICTS = ("holds", "fails", "approximation", "definition")


@dataclass(frozen=True)
class Check:
    equation: int
    title: str
    run: Callable[[], dict]


CHECKS = {}   # seed equation number -> Check, filled by @equation


def equation(number, title, registry=CHECKS):
    """Register the decorated function as the audit of seed equation `number`."""
    def register(fn):
        if number in registry:
            raise AuditError(f"eq. ({number}) has two checks: {registry[number].run.__name__} "
                             f"and {fn.__name__}")
        registry[number] = Check(number, title, fn)
        return fn
    return register


def normal_forms(eq, exprs, units=()):
    """ideal.normal_forms modulo the named side conditions; AuditError names eq."""
    try:
        return ideal.normal_forms([sp.sympify(e) for e in exprs], [UNIT[x] for x in units])
    except ideal.IdealError as err:
        raise AuditError(f"eq. ({eq}): {err}") from err


def _mat(x):
    return x if isinstance(x, sp.MatrixBase) else sp.Matrix([x])


def _pos(i, shape):
    r, c = divmod(i, shape[1])
    return f"({r + 1},{c + 1})" if shape[1] > 1 else f"({r + 1})"


def _num(M):
    return M.applyfunc(lambda e: sp.nsimplify(sp.simplify(e)))


def fmt(x):
    """Plain-text rendering of a SymPy object, in backticks."""
    if isinstance(x, sp.MatrixBase):
        x = x.tolist() if x.shape[1] > 1 else list(x)
    return f"`{x}`"


def fmt_point(pt):
    return ", ".join(f"{s}={val}" for s, val in sorted(pt.items(), key=lambda i: str(i[0])))


def _counterexample(eq, what, lhs, rhs, units, point):
    """(lhs, rhs) evaluated at `point`, or AuditError if it does not separate them."""
    for relation in [UNIT[x] for x in units]:
        if sp.simplify(relation.poly.xreplace(point)) != 0:
            raise AuditError(f"eq. ({eq}) test point {point} violates {relation.poly} = 0")
    at_lhs, at_rhs = _num(lhs.xreplace(point)), _num(rhs.xreplace(point))
    if max(abs(sp.N(e, 30)) for e in at_lhs - at_rhs) < 1e-20:
        raise AuditError(f"eq. ({eq}) {what}: undecided (normal form non-zero, "
                         f"sides agree at {point})")
    return at_lhs, at_rhs


def check(eq, what, lhs, rhs, units=(), point=None):
    """Decide lhs == rhs.  Returns (True, detail) or (False, detail with the
    wrong entries and a counterexample at `point`); raises AuditError when the
    normal form is non-zero but the point does not separate the two sides."""
    lhs, rhs = _mat(lhs), _mat(rhs)
    if lhs.shape != rhs.shape:
        raise AuditError(f"eq. ({eq}) {what}: shapes {lhs.shape} and {rhs.shape}")
    nf = normal_forms(eq, list(lhs - rhs), units)
    mod = f" modulo {', '.join(nf.labels)}" if nf.labels else ""
    bad = [i for i, e in enumerate(nf.remainders) if e != 0]
    if not bad:
        return True, f"{what}: lhs - rhs reduces to 0{mod}."
    if point is None:
        raise AuditError(f"eq. ({eq}) {what}: not proven (normal form {nf.remainders[bad[0]]}) "
                         "and no test point given")
    at_lhs, at_rhs = _counterexample(eq, what, lhs, rhs, units, point)
    where = ", ".join(_pos(i, lhs.shape) for i in bad)
    first = nf.remainders[bad[0]].xreplace(nf.inverse).factor()
    return False, (f"{what}: does NOT hold; lhs - rhs is non-zero{mod} in entries {where}, "
                   f"entry {_pos(bad[0], lhs.shape)} (numerator) = {fmt(first)}; "
                   f"counterexample at {fmt_point(point)}: lhs = {fmt(at_lhs)}, rhs = {fmt(at_rhs)}.")


def must_hold(eq, what, lhs, rhs, units=()):
    """An identity the audit relies on: detail text, or AuditError."""
    return check(eq, what, lhs, rhs, units)[1]


def check_chain(eq, names, exprs, units=(), point=None):
    """Check consecutive equalities exprs[i] == exprs[i+1]."""
    return [check(eq, f"{names[i]} = {names[i + 1]}", exprs[i], exprs[i + 1], units, point)
            for i in range(len(exprs) - 1)]


def exp_check(eq, R, A, units):
    """R(theta) = exp(theta A) by uniqueness for R(0) = I, dR/dtheta = A R."""
    if R.subs(THETA, 0) != EYE3:
        raise AuditError(f"eq. ({eq}): R(0) != I")
    return must_hold(eq, "dR/dtheta = A R (with R(0) = I, so R = exp(theta A))",
                     R.diff(THETA), A * R, units)


def verdict(results, extra=()):
    """(verdict, detail) from a list of (ok, text)."""
    ok = all(r[0] for r in results)
    return ("holds" if ok else "fails"), " ".join([r[1] for r in results] + list(extra))


def result(verdict_name, detail, **extra):
    """A check's result: verdict, detail, and optional corrected / error_term / _verify."""
    return dict(verdict=verdict_name, detail=detail, **extra)
