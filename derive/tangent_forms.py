"""Cheaper evaluation forms of the tangent Jacobians, found, then proven.

The derived tangent Jacobian J_q E (kernels/jacobians.tangent) of a
straight-line kernel is, on |q| = 1, often a linear combination of the outputs
y of one registered kernel g, with coefficients of degree <= 1 in the kernel's
other inputs (for a right perturbation: column j of quat_to_dcm's is
vec(R [e_j]x), quat_rotate's is -R [v]x, quat_inverse_rotate's is [h]x with h
its own output).  For each candidate g (the kernel itself, then quat_to_dcm)
the coefficients are solved from the normal forms of

    sum_k c_k(v) y_k(q) - (J_q E)_entry        modulo |q|^2 - 1

(derive/ideal.py: every coefficient of the reduced polynomial in q and v must
vanish, a linear system in the unknown c).  A solution becomes the evaluation
form, one Call of g and the products, after derive/proof.prove has shown it
equal to J_q E on |q| = 1.  Nothing here names a formula: a convention-mapped
registry (derive/configured.py) finds its own forms.
"""
from dataclasses import replace

import sympy as sp

from .ideal import Relation, normal_forms
from .proof import prove
from .registry import Call

CANDIDATES = ("quat_to_dcm",)        # tried after the kernel itself


def _coefficient_ansatz(others, n_out, tag):
    """Unknown c[k] = a_k + sum_l b_kl v_l, one per output y_k."""
    monomials = [sp.Integer(1), *others]
    unknowns = sp.symbols(f"c_{tag}_0:{n_out * len(monomials)}")
    coeffs = [sum(u * m for u, m in zip(unknowns[k * len(monomials):], monomials)) for k in range(n_out)]
    return unknowns, coeffs


def _solve_entry(target, ys, q, others, unit, tag):
    """Coefficients c (expressions in `others`) with sum c_k y_k = target on |q| = 1, or None."""
    unknowns, coeffs = _coefficient_ansatz(others, len(ys), tag)
    residual = sp.expand(sum(c * y for c, y in zip(coeffs, ys)) - target)
    rem = normal_forms([residual], [unit], gens=[*q, *others]).remainders[0]
    equations = sp.Poly(rem, *q, *others).coeffs() if rem != 0 else []
    solution = sp.linsolve(equations, unknowns) if equations else {tuple(unknowns)}
    if not solution:
        return None
    values = dict(zip(unknowns, next(iter(solution))))
    free = {u: 0 for u in unknowns}
    return [sp.expand(c.xreplace(values).xreplace(free)) for c in coeffs]


def _form(reg, tk, g, args, targets, q, others, unit):
    """(Call, results) of tk through g's outputs, or None."""
    from .kernels.jacobians import flat_results
    ys = flat_results(reg, g, args)
    if ys is None:
        return None
    ysyms = sp.symbols(f"Y0:{len(ys)}", real=True)
    entries = []
    for e, t in enumerate(targets):
        c = _solve_entry(t, ys, q, others, unit, f"{tk.name}_{e}")
        if c is None:
            return None
        entries.append(sum(ci * y for ci, y in zip(c, ysyms)))
    return Call(g.name, tuple(args), ysyms), entries


def cheaper_tangent(reg, tk):
    """tk (a registered-to-be tangent Jacobian kernel) with a proven cheaper form, or tk."""
    from .kernels.jacobians import flat_results
    targets = flat_results(reg, tk)
    if targets is None:
        return tk
    base = reg[tk.jacobian_of[0]]
    q = list(tk.inputs[0].symbols())
    others = [s for a in tk.inputs[1:] for s in a.symbols()]
    unit = Relation("|q| = 1", sp.Add(*[x**2 for x in q]) - 1)
    tries = [(base, list(tk.input_symbols()))] + \
        [(reg[n], q) for n in CANDIDATES if n in reg and reg[n].inputs[0].shape == (4,) and len(reg[n].inputs) == 1]
    for g, args in tries:
        found = _form(reg, tk, g, args, targets, q, others, unit)
        if found is None:
            continue
        call, entries = found
        ys = flat_results(reg, g, args)
        got = [sp.expand(e.xreplace(dict(zip(call.targets, ys)))) for e in entries]
        prove(f"{tk.name}: evaluated through {g.name}'s outputs (= J_q E on |q| = 1)",
              sp.Matrix(got), sp.Matrix([sp.expand(t) for t in targets]), constraints=[unit.poly], gens=q + others)
        doc = tk.doc.split(" Evaluated as ")[0] + \
            f" Evaluated from {g.name}'s outputs (a linear combination found and proven equal to J_q E on |q| = 1)."
        return replace(tk, steps=[call], results={tk.outputs[0].name: entries}, doc=doc)
    return tk
