"""Kernels of the SO(3) Jacobians and boxplus / boxminus (issue 12 items 2-3):
Jr, Jl and their inverses (derived in derive/so3_jacobians.py, evaluation forms
proven here), and boxplus / boxminus on quaternions and DCMs with the tangent
Jacobians of boxminus, composed from registered kernels with Call steps."""
import sympy as sp

from .. import so3_jacobians as SJ
from ..proof import prove
from ..registry import Arg, Branch, Call, Cases, Domain, Kernel, Kind, let
from ..series import COSC, SINC, switch
from ..so3 import skew
from .args import QUAT_DOC, R_in, flat

EQ = "-"
JAC = ("dcm", "rotvec", "tangent")           # convention keys of derive/conventions.py
BOX = ("quaternion", "rotvec", "tangent")
phi_in = Arg("phi", (3,), Kind.ROTVEC, "rotation vector theta*axis")
DTHETA = Arg("dtheta", (3,), Kind.ROTVEC, "rotation vector increment (body frame)")
FINITE_PHI = Domain.of("finite", "phi")


def _coefficient_cases(targets, small, large, t2, tn, names):
    """Two coefficient groups as one Cases: `small` (tiny switch) and `large`
    (switch near 1): both Taylor / small closed, large Taylor / both closed.
    t2 = |phi|^2, tn = |phi| (the evaluation forms are in tn).  In the middle arm
    the coefficient of I (first of `small`) is 1 - t^2 (first of `large`), proven:
    its derivative is free of the cancellation of the closed
    form's (cos t / t - sin t / t^2 ~ -t/3 from terms ~1/t), which would enter
    J unscaled, since I has no factor phi."""
    ts, tl = switch(names[0], "|phi|^2", *small), switch(names[1], "|phi|^2", *large)
    if not all(ts[p] < tl[p] for p in ts.values):
        raise ValueError(f"switch points out of order: {ts.values} {tl.values}")
    closed = lambda c: c.evaluation_form.subs(SJ.t, tn)
    prove(f"{small[0].name} = 1 - t^2 {large[0].name}", small[0].closed, 1 - SJ.t**2 * large[0].closed)
    closed_s = [closed(c) for c in small]
    middle = [1 - t2 * large[0].poly(t2), *closed_s[1:]]
    safe = ((t2, sp.Integer(1)), (tn, sp.Integer(1)))
    cases = Cases(tuple(targets), (
        Branch(t2 < ts.symbol, (*[c.poly(t2) for c in small], *[c.poly(t2) for c in large]), "Taylor"),
        Branch(t2 < tl.symbol, (*middle, *[c.poly(t2) for c in large]), "closed form, Taylor", safe),
        Branch(sp.true, (*closed_s, *[closed(c) for c in large]), "closed form", safe)))
    return cases, (ts, tl)


def _norm_steps(ph):
    st, (t2,) = let(["t2"], [ph.dot(ph)])
    st2, (tn,) = let(["tn"], [sp.sqrt(t2)])
    return [st, st2], t2, tn


def _prove_form(name, J, coef_keys, derived, ph):
    closed = {sym: SJ._closed(key) for sym, key in coef_keys.items()}
    prove(f"{name}: s I + b phi phi^T + a [phi]x form", J.xreplace(closed).xreplace(dict(zip(ph, SJ.phi))),
          derived, constraints=[SJ.theta**2 - SJ.phi.dot(SJ.phi)], gens=[*SJ.phi, SJ.theta])


def k_right_jacobian(d):
    ph = sp.Matrix(phi_in.symbols())
    steps, t2, tn = _norm_steps(ph)
    s, a, b = sp.symbols("s a b", real=True)
    cases, thr = _coefficient_cases((s, a, b), (SINC, COSC), (SJ.TSINC3,), t2, tn, ("jr_small", "jr_series"))
    J = s * sp.eye(3) + b * ph * ph.T - a * skew(ph)
    _prove_form("so3_right_jacobian", J, {s: "s", a: "a", b: "b"}, d.Jr[2], ph)
    return Kernel(name="so3_right_jacobian", inputs=[phi_in],
                  outputs=[Arg("Jr", (3, 3), Kind.MATRIX, "right Jacobian, row-major")],
                  steps=[*steps, cases], results={"Jr": flat(J)},
                  doc="Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x "
                      "+ (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated "
                      "as sin t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. "
                      "Jr(dtheta) is the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is "
                      "rotvec_to_dcm(-dtheta)).",
                  seed_eq=EQ, domain=FINITE_PHI, conventions=JAC, thresholds=thr)


def k_right_jacobian_inv(d):
    ph = sp.Matrix(phi_in.symbols())
    steps, t2, tn = _norm_steps(ph)
    g, c = sp.symbols("g c", real=True)
    cases, thr = _coefficient_cases((g, c), (SJ.HALF_COT,), (SJ.COTC,), t2, tn, ("jrinv_small", "jrinv_series"))
    J = g * sp.eye(3) + c * ph * ph.T + skew(ph) / 2
    _prove_form("so3_right_jacobian_inv", J, {g: "g", c: "c"}, d.Jr_inv[2], ph)
    return Kernel(name="so3_right_jacobian_inv", inputs=[phi_in],
                  outputs=[Arg("Jr_inv", (3, 3), Kind.MATRIX, "inverse right Jacobian, row-major")],
                  steps=[*steps, cases], results={"Jr_inv": flat(J)},
                  doc="Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2 "
                      "[phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as "
                      "(t/2)cot(t/2) I + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor "
                      "branches. Meant for |phi| < 2 pi (boxminus results have |phi| <= pi): it grows like "
                      "1/(2 pi - |phi|) towards 2 pi and is inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).",
                  seed_eq=EQ, domain=Domain.of("below_2pi", "phi"), conventions=JAC, thresholds=thr)


def _negated(name, callee, out_name, doc, domain):
    """callee(-phi); -phi is not an input passed on whole, so nothing is inherited: own domain."""
    J = sp.symbols("j0:9", real=True)
    return Kernel(name=name, inputs=[phi_in], outputs=[Arg(out_name, (3, 3), Kind.MATRIX, doc.split(",")[0] + ", row-major")],
                  steps=[Call(callee, tuple(-x for x in phi_in.symbols()), J)], results={out_name: list(J)},
                  doc=doc, seed_eq=EQ, domain=domain, conventions=JAC)


def jacobian_kernels(d):
    return [k_right_jacobian(d),
            _negated("so3_left_jacobian", "so3_right_jacobian", "Jl",
                     "Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); "
                     "exp(phi + d) = exp(Jl d) exp(phi) + O(d^2).", FINITE_PHI),
            k_right_jacobian_inv(d),
            _negated("so3_left_jacobian_inv", "so3_right_jacobian_inv", "Jl_inv",
                     "Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 + "
                     "(1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.",
                     Domain.of("below_2pi", "phi"))]


# ---------------------------------------------------------------- boxplus / boxminus (item 3)
def _unit(name):
    return Arg(name, (4,), Kind.UNIT_QUAT, QUAT_DOC)


def _rotation(name):
    return Arg(name, (3, 3), Kind.ROTATION, R_in.doc)


def k_quat_boxplus():
    q, dt = _unit("q"), DTHETA
    e, r = sp.symbols("e0:4", real=True), sp.symbols("r0:4", real=True)
    return Kernel(name="quat_boxplus", inputs=[q, dt], outputs=[Arg("qp", (4,), Kind.UNIT_QUAT, "q (x) exp(dtheta/2)")],
                  steps=[Call("rotvec_to_quat", tuple(dt.symbols()), e), Call("quat_multiply", (*q.symbols(), *e), r)],
                  results={"qp": list(r)},
                  doc="q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the result "
                      "is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian), "
                      "rotvec_to_dcm(-dtheta) w.r.t. q.", seed_eq=EQ, domain=Domain.of("unit", "q"), conventions=BOX)


def _conj(q):
    return (q[0], -q[1], -q[2], -q[3])


def k_quat_boxminus():
    q1, q0 = _unit("q1"), _unit("q0")
    d, ph = sp.symbols("d0:4", real=True), sp.symbols("p0:3", real=True)
    return Kernel(name="quat_boxminus", inputs=[q1, q0],
                  outputs=[Arg("dtheta", (3,), Kind.ROTVEC, "log(q0* (x) q1), |dtheta| <= pi")],
                  steps=[Call("quat_multiply", (*_conj(q0.symbols()), *q1.symbols()), d), Call("quat_to_rotvec", d, ph)],
                  results={"dtheta": list(ph)},
                  doc="q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with "
                      "q0 boxplus dtheta = +-q1.", seed_eq=EQ,
                  domain=Domain.of("unit", "q1") & Domain.of("unit", "q0"), conventions=BOX)


def _matmul(A, B):
    return flat(sp.Matrix(3, 3, A) * sp.Matrix(3, 3, B))


def k_dcm_boxplus():
    R, dt = _rotation("R"), DTHETA
    E = sp.symbols("e0:9", real=True)
    return Kernel(name="dcm_boxplus", inputs=[R, dt], outputs=[Arg("Rp", (3, 3), Kind.ROTATION, "R exp([dtheta]x)")],
                  steps=[Call("rotvec_to_dcm", tuple(dt.symbols()), E)], results={"Rp": _matmul(R.symbols(), E)},
                  doc="R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).", seed_eq=EQ,
                  domain=Domain.of("rotation", "R"), conventions=("dcm", "rotvec", "tangent"))


def k_dcm_boxminus():
    R1, R0 = _rotation("R1"), _rotation("R0")
    Mt, ph = sp.symbols("m0:9", real=True), sp.symbols("p0:3", real=True)
    st = let([str(m) for m in Mt], _matmul(flat(sp.Matrix(3, 3, R0.symbols()).T), R1.symbols()))[0]
    return Kernel(name="dcm_boxminus", inputs=[R1, R0],
                  outputs=[Arg("dtheta", (3,), Kind.ROTVEC, "log(R0^T R1), |dtheta| <= pi")],
                  steps=[st, Call("dcm_to_rotvec", st.targets, ph)], results={"dtheta": list(ph)},
                  doc="R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the "
                      "branch-safe quaternion (dcm_to_rotvec).", seed_eq=EQ,
                  domain=Domain.of("rotation", "R1") & Domain.of("rotation", "R0"), conventions=("dcm", "rotvec", "tangent"))


def _box_jacobian(name, box, callee, sign, doc):
    """sign * callee(box(inputs)): the domain is inherited from box and callee."""
    res = sp.symbols(f"b0:{box.outputs[0].size}", real=True)
    J = sp.symbols("j0:9", real=True)
    steps = [Call(box.name, tuple(s for a in box.inputs for s in a.symbols()), res), Call(callee, res, J)]
    return Kernel(name=name, inputs=box.inputs, outputs=[Arg("J", (3, 3), Kind.MATRIX, "tangent Jacobian, row-major")],
                  steps=steps, results={"J": [sign * j for j in J]}, doc=doc, seed_eq=EQ, conventions=BOX,
                  jacobian_of=(box.name, name[-2:], "tangent"))


def box_kernels():
    qm = k_quat_boxminus()
    return [k_quat_boxplus(), qm, k_dcm_boxplus(), k_dcm_boxminus(),
            _box_jacobian("quat_boxminus_jacobian_q1", qm, "so3_right_jacobian_inv", 1,
                          "d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; "
                          "the same for dcm_boxminus)."),
            _box_jacobian("quat_boxminus_jacobian_q0", qm, "so3_left_jacobian_inv", -1,
                          "d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; "
                          "the same for dcm_boxminus).")]


def kernels(results):
    """Callees first (rotvec_to_quat, quat_multiply, quat_to_rotvec, rotvec_to_dcm,
    dcm_to_rotvec are registered by the families before)."""
    return [*jacobian_kernels(results["so3"]), *box_kernels()]
