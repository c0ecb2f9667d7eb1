"""The Jacobians of a configured library (issues 12 and 14): derived on the mapped
registry, so they are the Jacobians of the user's-convention kernels by
construction.

* ambient `NAME_jacobian[_ARG]`: J[i, j] = d out_i / d in_j over the flat
  arguments as the user stores them (quaternions in quaternion_order, matrices
  in matrix_storage, C_n^b for dcm = "reference_to_body", Euler angles in
  euler_angle_order); J itself is stored row-major (J[n i + j]) whatever
  matrix_storage says (NumPy / CasADi: an (m, n) array);
* tangent `NAME_tangent_jacobian[_q]`: d/d dtheta at 0 of NAME(q_true, ...)
  with the error quaternion of the configured algebra: Hamilton q_true =
  q_hat (x) exp(dtheta/2), JPL q_true = exp(dtheta/2) (x) q_hat (Trawny &
  Roumeliotis' delta q (x) q_hat, delta q = [dtheta/2, 1] to first order).
  Both are the same attitude, C_b^n(true) = C_b^n(q_hat) exp([dtheta]x), i.e.
  C_n^b(true) = exp(-[dtheta]x) C_n^b(q_hat): dtheta is the body-frame error.

`add(reg, conv, want)`: the Jacobian pass (kernels/jacobians.add_jacobians with
the convention's seed and proofs) on the mapped, subset registry; `want` the
Jacobian names the configuration selects (config.select_functions).  The
proofs it records go into the configured library, not into the canonical
derivation's ledger (docs/derivations.md).
"""
from dataclasses import fields

import sympy as sp

from . import convention_text as T
from .convention_check import Storage
from .convention_map import MappedKernel, subset
from .kernels import jacobians as KJ
from .proof import LEDGER, prove
from .registry import Kernel
from .so3 import skew


def rotates_forward(conv, name):
    """quat_rotate is C_b^n v in Hamilton, C_n^b v in JPL; quat_inverse_rotate the other one."""
    return (name == "quat_rotate") != conv.jpl


def prover(conv):
    """The tangent forms in the convention, on |q| = 1, from the user's quat_to_dcm."""
    S = Storage(conv)

    def prove_tangents(reg):
        if "quat_to_dcm" not in reg:
            return
        dcm = reg["quat_to_dcm"]
        q = sp.Matrix(dcm.input_symbols())
        Rbn = sp.Matrix(S.dcm_rows(S.matrix(KJ.flat_results(reg, dcm))))
        unit = dict(constraints=[q.dot(q) - 1], gens=list(q))
        for name in ("quat_rotate", "quat_inverse_rotate"):
            tname = f"{name}_tangent_jacobian_q"
            if tname in reg:
                v = sp.Matrix(reg[name].inputs[1].symbols())
                want = -Rbn * skew(v) if rotates_forward(conv, name) else skew(Rbn.T * v)
                got = sp.Matrix(3, 3, KJ.flat_results(reg, reg[tname]))
                prove(f"{tname} = d/d dtheta of {name}(q_true, v), C_b^n(true) = C_b^n exp([dtheta]x)",
                      got.applyfunc(sp.expand), want.applyfunc(sp.expand), **unit)
        if "quat_to_dcm_tangent_jacobian" in reg:
            got = sp.Matrix(9, 3, KJ.flat_results(reg, reg["quat_to_dcm_tangent_jacobian"]))
            cols = []
            for j in range(3):
                d = Rbn * skew(sp.eye(3)[:, j])                # d C_b^n / d dtheta_j
                d = d.T if conv.r2b else d
                cols.append(sp.Matrix(S.flat(d.tolist())))
            prove("quat_to_dcm tangent Jacobian: column j = the stored d R / d dtheta_j",
                  got.applyfunc(sp.expand), sp.Matrix.hstack(*cols).applyfunc(sp.expand), **unit)
    return prove_tangents


def _in_convention(jk, base, conv):
    """A Jacobian kernel of a mapped base kernel: its Convention line and doc in the convention."""
    own = {f.name: getattr(jk, f.name) for f in fields(Kernel)}
    own["doc"] = T.jacobian_doc(jk, conv)
    mk = MappedKernel(**own, convention_text=base.convention_text, canonical=None)
    mk.domain = jk.domain
    return mk


def add(reg, conv, want, source=None):
    """reg (mapped, closed under calls) with the Jacobians `want` and what they call; `source`:
    the whole mapped registry, whose quat_multiply / rotvec_to_quat give the tangent factor E."""
    if not want:
        reg.jacobian_proofs = []
        return reg
    before = reg.names()          # (the SO(3) toolkit registers its boxminus Jacobians itself)
    n_sections, n_ids = len(LEDGER.sections), len(LEDGER.identities)
    try:
        KJ.add_jacobians(reg, left=conv.jpl, want=set(want), source=source,
                         prove_tangents=KJ._prove_tangents if conv.is_default else prover(conv))
    finally:
        proofs = LEDGER.identities[n_ids:]
        del LEDGER.sections[n_sections:], LEDGER.identities[n_ids:]
    if not conv.is_default:
        for k in list(reg):
            if k.jacobian_of and not isinstance(k, MappedKernel):
                reg._kernels[k.name] = _in_convention(k, reg[k.jacobian_of[0]], conv)
    out = subset(reg, closure(reg, before + list(want)))
    out.jacobian_proofs = proofs
    return out


def closure(reg, names):
    out, todo = set(), list(names)
    while todo:
        n = todo.pop()
        if n not in out:
            out.add(n)
            todo += list(reg[n].called())
    return out
