"""Jacobians of every registered kernel (issue 12 item 1), a final pass over
the registry: `add_jacobians(reg)` registers, for each kernel (callees first)
and each input ARG, `NAME_jacobian` (one input) or `NAME_jacobian_ARG`, and for
the unit-quaternion inputs EKF users linearise about, `NAME_tangent_jacobian`
(`_q` with several inputs) = d/d dtheta at 0 of NAME(q (x) exp(dtheta/2), ...).

Each Jacobian is derived from the kernel's own steps (derive/jacobian.py); where
the whole program is straight-line (no Cases, also in its callees) it is
proven equal to SymPy's diff of the flattened result; the others are checked
against mpmath differentiation of the independent closed forms in
tests/test_jacobians.py (and by the 40-digit self-check of python -m derive).
The tangent factor E = d(q (x) exp(dtheta/2))/d dtheta at 0 is derived from
the registered quat_multiply and rotvec_to_quat (its Taylor arm), not typed in.
"""
from contextlib import ExitStack

import mpmath
import sympy as sp

from ..evaluate import Interpreter
from ..jacobian import jacobian, jacobian_name, out_size
from ..parallel import Recorded
from ..proof import LEDGER as L, prove
from ..registry import Arg, Call, Cases, Domain, Kernel, Kind, Let
from ..tangent_forms import cheaper_tangent

TANGENT = ("quat_rotate", "quat_inverse_rotate", "quat_to_dcm", "quat_to_rotvec", "quat_to_rpy")
TANGENT_PREFIX = ("quat_to_euler_",)


# ---------------------------------------------------------------- flattening (for the proofs)
def flat_results(reg, k, args=None):
    """Flat outputs of k as expressions of its inputs (or of `args`), None if
    the program (or a callee) has Cases."""
    env = dict(zip(k.input_symbols(), args)) if args is not None else {}
    for st in k.steps:
        if isinstance(st, Cases):
            return None
        if isinstance(st, Let):
            env.update({t: sp.sympify(e).xreplace(env) for t, e in zip(st.targets, st.exprs)})
        else:
            sub = flat_results(reg, reg[st.kernel], [sp.sympify(a).xreplace(env) for a in st.args])
            if sub is None:
                return None
            env.update(dict(zip(st.targets, sub)))
    return [sp.sympify(e).xreplace(env) for a in k.outputs for e in k.results[a.name]]


def _prove_straight(reg, k, arg, jk):
    """J = diff(flat result) when both flatten (straight-line programs)."""
    base = flat_results(reg, k)
    got = flat_results(reg, jk) if base is not None else None
    if got is None:
        return False
    n = arg.size
    want = [sp.diff(e, s) for e in base for s in arg.symbols()]
    prove(f"{jk.name} = d/d{arg.name} {k.name}", sp.Matrix(len(want) // n, n, [sp.expand(e) for e in got]),
          sp.Matrix(len(want) // n, n, [sp.expand(e) for e in want]))
    return True


# ---------------------------------------------------------------- documentation
def _degree(reg, k, arg):
    """Homogeneity degree of k in `arg` at a random point (None: not homogeneous)."""
    from ..kinds import sample
    import numpy as np
    r = np.random.default_rng(5)
    xs = [sample(k, a, r) for a in k.inputs]
    flat = lambda x: [float(v) for v in np.ravel(x)] if np.ndim(x) else float(x)
    ip = Interpreter(reg, "f64", dps=30)
    i = k.inputs.index(arg)
    y1 = ip.run(k.name, *[flat(x) for x in xs])
    y2 = ip.run(k.name, *[flat(x) if j != i else [2 * v for v in flat(x)] for j, x in enumerate(xs)])
    a = [v for o in k.outputs for v in y1[o.name]]
    b = [v for o in k.outputs for v in y2[o.name]]
    j = max(range(len(a)), key=lambda j: abs(a[j]))
    with mpmath.workdps(30):       # the interpreter's precision, whatever mpmath.mp.dps the caller has set
        d = mpmath.log(abs(b[j] / a[j]), 2)
        deg = int(mpmath.nint(d))
        ok = abs(d - deg) < 1e-20 and all(abs(y - x * 2**deg) <= 1e-20 * max(1, abs(x)) for x, y in zip(a, b))
    return deg if ok else None


def _extension(reg, k, arg):
    dom = k.domain
    if arg.name in dom.rotation_names:
        return (f"ambient: d/d{arg.name} in R^9 of the evaluation form as written off the rotations (it depends "
                f"on the branch taken there); only J applied to tangent directions vec({arg.name} [e_i]x) "
                "is independent of that extension")
    if arg.name in dom.unit_names:
        deg = _degree(reg, k, arg)
        how = f"homogeneous of degree {deg} in {arg.name}" if deg is not None else "not homogeneous"
        tail = f"; the attitude-error form is {k.name}_tangent_jacobian" + ("" if len(k.inputs) == 1 else "_q") \
            if _wants_tangent(k) else ""
        return (f"ambient: d/d{arg.name} in R^{arg.size} of the evaluation form extended off |{arg.name}| = 1 "
                f"as written ({how}){tail}")
    if arg.name in dom.nonzero_names:
        return f"ambient: d/d{arg.name} in R^{arg.size}; the result is homogeneous of degree 0, so J {arg.name} = 0"
    return f"d/d{arg.name} in R^{arg.size}" if arg.shape else f"d/d{arg.name}"


def _doc(reg, k, arg):
    outs = " then ".join(f"{a.name} ({a.size})" for a in k.outputs)
    nan = f" NaN at {k.nan_at} (the derivative does not exist there)." if k.nan_at else ""
    return (f"Jacobian of {k.name} with respect to {arg.name}: J[i, j] = d out_i / d {arg.name}_j, rows = "
            f"{outs} flattened row-major, columns = {arg.name} flattened row-major; {_extension(reg, k, arg)}."
            f" Derived from {k.name}'s steps (same branches; Taylor arms with their own derived series).{nan}")


# ---------------------------------------------------------------- registration
def _domain_of(reg, k):
    def own(jk):
        if not jk.called():
            return k.domain
        inherited = reg.inherited_domain(jk)
        clauses = tuple(c for c in k.domain.clauses if c not in inherited.clauses)
        return Domain(clauses) if clauses else None
    return own


def _wants_tangent(k):
    q = k.inputs[0]
    return q.kind in (Kind.UNIT_QUAT, Kind.QUAT) and q.shape == (4,) and \
        (k.name in TANGENT or k.name.startswith(TANGENT_PREFIX))


def tangent_factor(reg, q, left=False):
    """E (4 x 3) = d(q (x) exp(dtheta/2)) / d dtheta at dtheta = 0 (`left`: of exp(dtheta/2) (x) q,
    the body-frame error quaternion of the JPL algebra), from the registered quat_multiply and
    the Taylor arm of rotvec_to_quat: in the registry's own algebra and storage."""
    rv = reg["rotvec_to_quat"]
    d = rv.input_symbols()
    cases = next(st for st in rv.steps if isinstance(st, Cases) and st.branches[0].label == "Taylor")
    t2 = next(st for st in rv.steps if isinstance(st, Let)).targets[0]
    arm = dict(zip(cases.targets, cases.branches[0].exprs))        # results in the registry's storage
    exp_q = [sp.sympify(e).xreplace(arm).xreplace({t2: sum(x * x for x in d)}) for e in rv.results["q"]]
    mul = reg["quat_multiply"]
    first, second = (exp_q, q) if left else (q, exp_q)
    p_sym, q_sym = mul.inputs[0].symbols(), mul.inputs[1].symbols()
    r = [sp.sympify(e).xreplace({**dict(zip(p_sym, first)), **dict(zip(q_sym, second))}) for e in mul.results["r"]]
    E = sp.Matrix(4, 3, lambda i, j: sp.diff(r[i], d[j]).xreplace(dict.fromkeys(d, 0)))
    return E


def tangent_name(k):
    return f"{k.name}_tangent_jacobian" + ("" if len(k.inputs) == 1 else "_q")


def tangent(reg, k, E, left=False):
    """E: tangent_factor over k's own q symbols."""
    q = k.inputs[0]
    jname = jacobian_name(k, q)
    m = out_size(k)
    J = sp.Matrix(m, 4, sp.symbols(f"Ja0:{4 * m}", real=True))
    Jt = J * E
    seed = "exp(dtheta/2) (x) q" if left else "q (x) exp(dtheta/2)"
    side = ("the body-frame error quaternion of the JPL algebra, left factor: "
            "C_b^n(true) = C_b^n(q) exp([dtheta]x)" if left else "right perturbation")
    outs = " then ".join(f"{a.name} ({a.size})" for a in k.outputs)
    nan = f" NaN at {reg[jname].nan_at}." if reg[jname].nan_at else ""
    return Kernel(
        name=tangent_name(k), inputs=list(k.inputs),
        outputs=[Arg("J", (m, 3), Kind.JACOBIAN, f"d({', '.join(a.name for a in k.outputs)}) / d dtheta, "
                                               f"row-major ({m} outputs x 3)")],
        steps=[Call(jname, tuple(k.input_symbols()), tuple(J))], results={"J": list(Jt)},
        doc=f"Tangent (attitude-error) Jacobian of {k.name}: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of "
            f"{k.name}({seed}, ...), dtheta a body-frame rotation vector ({side}); "
            f"rows = {outs} flattened row-major. Evaluated as {jname} times E = d({seed})/d dtheta "
            f"(derived from quat_multiply and rotvec_to_quat).{nan}",
        seed_eq=k.seed_eq, conventions=k.conventions, jacobian_of=(k.name, q.name, "tangent"))


def planned(reg):
    """[(Jacobian kernel name, base name, input name, form)] that add_jacobians registers, in its
    order, without deriving anything (configuration: which names exist)."""
    done = {k.jacobian_of[0] for k in reg if k.jacobian_of}
    base = [k for k in reg if not k.jacobian_of and k.name not in done]
    out = [(jacobian_name(k, a), k.name, a.name, "ambient") for k in base for a in k.inputs]
    return out + [(tangent_name(k), k.name, k.inputs[0].name, "tangent") for k in base if _wants_tangent(k)]


def needed(reg, wanted):
    """`wanted` Jacobian names plus the Jacobians their derivation may call (the ambient ones
    of every callee, transitively, and the ambient q-Jacobian of a tangent one)."""
    plan = {n: (b, a, f) for n, b, a, f in planned(reg)}
    out, todo = set(), list(wanted)
    while todo:
        n = todo.pop()
        if n in out:
            continue
        out.add(n)
        b, a, form = plan[n]
        k = reg[b]
        more = [jacobian_name(k, k.inputs[0])] if form == "tangent" else \
            [jacobian_name(reg[c], x) for c in k.called() for x in reg[c].inputs]
        todo += [m for m in more if m not in out]
    return out


def _prove_tangents(reg):
    """quat_rotate: J_t = -R(q) [v]x; quat_to_dcm: column j = vec(R [e_j]x), on |q| = 1."""
    from ..so3 import skew
    if "quat_to_dcm" not in reg:        # a configured subset without it
        return
    q = sp.Matrix(reg["quat_to_dcm"].input_symbols())
    R = sp.Matrix(3, 3, flat_results(reg, reg["quat_to_dcm"]))
    unit = dict(constraints=[q.dot(q) - 1], gens=list(q))
    if "quat_rotate_tangent_jacobian_q" in reg:
        v = sp.Matrix(reg["quat_rotate"].inputs[1].symbols())
        got = sp.Matrix(3, 3, flat_results(reg, reg["quat_rotate_tangent_jacobian_q"]))
        prove("quat_rotate tangent Jacobian = -R(q) [v]x", got.applyfunc(sp.expand),
              (-R * skew(v)).applyfunc(sp.expand), **unit)
    if "quat_to_dcm_tangent_jacobian" in reg:
        got = sp.Matrix(9, 3, flat_results(reg, reg["quat_to_dcm_tangent_jacobian"]))
        want = sp.Matrix.hstack(*[sp.Matrix(list(R * skew(sp.eye(3)[:, j]))) for j in range(3)])
        prove("quat_to_dcm tangent Jacobian: column j = vec(R(q) [e_j]x)", got.applyfunc(sp.expand),
              want.applyfunc(sp.expand), **unit)


def _tangent_split(base, tangents):
    """How many of `tangents` (in `base` order) a second process derives: those before
    the longest run of straight Jacobians up to the next tangent base (or the end)."""
    at = [base.index(k) for k in tangents] + [len(base)]
    return max(range(1, len(at)), key=lambda i: at[i] - at[i - 1]) if tangents else 0


def _tangents(reg, ks, left, source, factors):
    """([the cheapest proven tangent Jacobian of each of ks], factors): E per q, filled in."""
    out = []
    for k in ks:
        q = tuple(k.inputs[0].symbols())
        E = factors[q] = factors.get(q) or tangent_factor(source or reg, q, left)
        out.append(cheaper_tangent(reg, tangent(reg, k, E, left)))
    return out, factors


def add_jacobians(reg, left=False, want=None, prove_tangents=_prove_tangents, source=None):
    """Register the Jacobians of every kernel not yet differentiated (callees first); `want`: only
    these Jacobian names (closed with `needed`); `left`: the tangent seed exp(dtheta/2) (x) q in the
    registry's product (JPL) instead of q (x) exp(dtheta/2); `prove_tangents(reg)` proves the
    tangent forms in the registry's convention."""
    L.section("Jacobians", "Forward-mode differentiation of each kernel's steps (derive/jacobian.py): "
              "Let steps by SymPy's diff, each Cases arm on its own, Call steps by the chain rule through "
              "the callee's Jacobian; Taylor arms get a derived series of the derivative (derive/jacobian_series.py).")
    done = {k.jacobian_of[0] for k in reg if k.jacobian_of}
    base = [k for k in reg if not k.jacobian_of and k.name not in done]
    keep = (lambda name: True) if want is None else needed(reg, want).__contains__
    proven = 0
    tangents = [k for k in base if _wants_tangent(k) and keep(tangent_name(k))]
    early = _tangent_split(base, tangents)
    fork_after = base.index(tangents[early - 1]) if early else -1
    with ExitStack() as stack:
        for i, k in enumerate(base):
            for arg in k.inputs:
                if not keep(jacobian_name(k, arg)):
                    continue
                jk = jacobian(reg, k, arg, _doc(reg, k, arg), _domain_of(reg, k))
                reg.add(jk)
                proven += _prove_straight(reg, k, arg, jk)
            if i == fork_after:      # their straight Jacobians are in: the first tangents beside the rest
                job = stack.enter_context(Recorded(_tangents, reg, tangents[:early], left, source, {}))
        firsts, factors = job.replayed() if early else ([], {})
    for tk in firsts + _tangents(reg, tangents[early:], left, source, factors)[0]:
        reg.add(tk)
    E = factors[tuple(tangents[-1].inputs[0].symbols())] if tangents else None
    if tangents:
        prove_tangents(reg)
    from .. import jacobian_series as TS
    L.step("-", "Taylor arms: the derivative of the N-term polynomial would truncate N c_N u^(N-1), about N/u_s "
                "half-ulps of g = df/du at the switch u_s; the derivative arm uses SymPy's series of f "
                "differentiated termwise, with as many terms as bring the truncation at the same switch "
                "(both precisions) to half an ulp of g (checked in mpmath)", TS.table())
    L.step("-", f"Jacobians of {len(base)} kernels registered ({proven} straight-line ones proven equal to "
                f"SymPy's diff of the flattened result); tangent Jacobians of {len(tangents)} "
                f"(d/d dtheta of NAME({'exp(dtheta/2) (x) q' if left else 'q (x) exp(dtheta/2)'}) = J_q E)",
           sp.Matrix(E) if tangents else None, sp.Symbol("E") if tangents else None)
    return reg
