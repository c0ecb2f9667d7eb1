"""The one decision procedure behind `proof.prove` and the seed audit.

An identity lhs = rhs under polynomial side conditions (|k| = 1, ...) is
decided as ideal membership:

1. trig -> polynomial: every sin/cos argument must be a rational linear
   combination of symbols.  Each angle symbol x is written x = d y with d the
   least common denominator of its coefficients, the addition and multiple-angle
   formulas are expanded, and cos(y), sin(y) become symbols bound by the
   circle relation cos^2(y) + sin^2(y) = 1;
2. the numerator of lhs - rhs is reduced to its normal form modulo a Groebner
   basis (grevlex) of the side conditions and the circle relations.

The identity holds iff the normal form is 0.  Expressions outside this class
(other functions, non-linear angles, non-polynomial in the generators) raise
IdealError; callers decide what to do about that.
"""
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp


class IdealError(ValueError):
    """The expression is not a polynomial problem this procedure can decide."""


@dataclass(frozen=True)
class Relation:
    """A side condition poly = 0, with the label a report prints for it."""
    label: str
    poly: sp.Expr


@dataclass(frozen=True)
class NormalForms:
    remainders: list     # one normal form per input expression (0 iff it vanishes)
    labels: list         # labels of the relations used, in order
    inverse: dict        # trig symbol -> the cos/sin it stands for


def _angle_denominators(atoms):
    """symbol -> lcm of the denominators of its coefficients in the trig arguments."""
    dens = {}
    for f in atoms:
        for x, coeff in sp.expand(f.args[0]).as_coefficients_dict().items():
            if not (x.is_Symbol and coeff.is_Rational):
                raise IdealError(f"cannot turn {f} into polynomials: argument is not "
                                 "a rational combination of symbols")
            dens[x] = sp.ilcm(dens.get(x, 1), coeff.q)
    return dens


def _angle_text(x, d):
    return f"{x}" if d == 1 else f"{x}/{d}"


def _symbol_names(x, d):
    tag = {1: "", 2: "h"}.get(d, f"{d}")
    return f"c{tag}_{x}", f"s{tag}_{x}"


def trig_to_poly(exprs):
    """(exprs with sin/cos replaced by symbols, circle relations, their labels
    for a report, inverse map symbol -> cos/sin)."""
    exprs = [sp.sympify(e) for e in exprs]
    atoms = set().union(*(e.atoms(sp.sin, sp.cos) for e in exprs))
    others = set().union(*(e.atoms(sp.Function) for e in exprs)) - atoms
    if others:
        raise IdealError(f"cannot turn {sorted(others, key=str)[0]} into polynomials")
    dens = _angle_denominators(atoms)
    arguments = {f.args[0] for f in atoms}
    to_base, to_symbols, relations, labels, inverse = {}, {}, [], [], {}
    for x, d in sorted(dens.items(), key=lambda kv: str(kv[0])):
        y = sp.Dummy(f"y_{x}")
        c, s = sp.symbols(_symbol_names(x, d), real=True)
        to_base[x], to_symbols[sp.cos(y)], to_symbols[sp.sin(y)] = d * y, c, s
        inverse[c], inverse[s] = sp.cos(x / d), sp.sin(x / d)
        label = f"cos^2({_angle_text(x, d)})+sin^2({_angle_text(x, d)})=1"
        relations.append(Relation(label, c**2 + s**2 - 1))
        labels.append(label)
        if any(arg.has(x) and arg != x / d for arg in arguments):
            labels.append(f"{'double' if d == 2 else 'multiple'}-angle formulas for {x}")
    rep = {f: sp.expand_trig(f.func(f.args[0].xreplace(to_base))).xreplace(to_symbols) for f in atoms}
    out = [e.xreplace(rep) for e in exprs]
    if any(e.has(sp.sin, sp.cos) for e in out):
        raise IdealError("sin/cos left after the multiple-angle expansion")
    return out, relations, labels, inverse


@lru_cache(maxsize=None)
def _basis(polys, gens):
    return tuple(sp.groebner(list(polys), *gens, order="grevlex").exprs)


def normal_forms(exprs, relations=(), gens=None):
    """Normal forms of the numerators of `exprs` modulo `relations` (Relation
    objects) and the circle relations of their angles.  `gens` are the
    polynomial variables (plus the trig symbols); None means every free symbol.
    Other symbols are coefficients."""
    polys, trig, trig_labels, inverse = trig_to_poly(exprs)
    labels = [r.label for r in relations if r.label] + trig_labels
    relations = list(relations) + trig
    nums = [sp.expand(sp.numer(sp.together(e))) for e in polys]
    if not relations:
        return NormalForms(nums, labels, inverse)
    conditions = tuple(r.poly for r in relations)
    if gens is None:
        gens = set().union(*(e.free_symbols for e in nums + list(conditions)))
    else:
        gens = set(gens) | set(inverse)
    gens = tuple(sorted(gens, key=str))
    basis = _basis(conditions, gens)
    try:
        rems = [sp.reduced(e, basis, *gens, order="grevlex")[1] if e != 0 else e for e in nums]
    except sp.PolynomialError as err:
        raise IdealError(f"not polynomial in {gens}: {err}") from err
    return NormalForms(rems, labels, inverse)


def is_zero(expr, relations=(), gens=None):
    """True iff expr reduces to 0 (raises IdealError outside the polynomial class)."""
    return normal_forms([expr], relations, gens).remainders[0] == 0
