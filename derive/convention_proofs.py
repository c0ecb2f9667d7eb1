"""Derivations and proofs in the configured convention (issue 14, item 2).

Nothing here permutes a Hamilton result: the quaternion product is computed
from the multiplication table of the chosen algebra (i^2 = j^2 = k^2 = -1,
i j = s k, j k = s i, k i = s j, distinct units anticommuting; s = +1
Hamilton, s = -1 JPL), the rotation matrix of q from the sandwich
q (x) [0, v] (x) q* in that algebra, identified by the half-angle substitution
with the active rotation exp(+-theta [k]x), and the configured DCM (C_b^n or
C_n^b) from it.  Then, in the chosen convention: the product rule, the
composition rule, orthogonality and det, the sandwich, the Euler DCMs, the
quaternion derivative.  `derive(results, conv)` records them in its own ledger
(the library's docs/conventions.md lists them) and returns the native objects
that derive/convention_check.py proves the mapped kernels against.
"""
import sympy as sp

from . import euler as E
from . import rodrigues
from .kinematics import body_exp, h, omega
from .proof import Ledger, prove
from .so3 import AXES, pure, quat_conj, quat_mul, vec

q, p = vec("q", 4), vec("p", 4)
v = vec("v")
UNIT = [q.dot(q) - 1]


def unit_table(s):
    """e_a e_b for the units 1, i, j, k: (sign, c) with e_a e_b = sign e_c."""
    table = {}
    for a in range(4):
        table[(0, a)] = table[(a, 0)] = (1, a)
    for a in range(1, 4):
        table[(a, a)] = (-1, 0)
        b, c = a % 3 + 1, (a + 1) % 3 + 1            # (i, j, k), (j, k, i), (k, i, j)
        table[(a, b)], table[(b, a)] = (s, c), (-s, c)
    return table


def product(x, y, s):
    """x (x) y from the multiplication table of the algebra with i j = s k."""
    out = [sp.Integer(0)] * 4
    for (a, b), (sign, c) in unit_table(s).items():
        out[c] += sign * x[a] * y[b]
    return sp.Matrix(out).applyfunc(sp.expand)


class Native:
    """The objects of one convention, derived (components [w, x, y, z] of the physical q)."""

    def __init__(self, conv, ledger):
        self.conv, self.L = conv, ledger
        self.s = -1 if conv.jpl else 1
        self.name = "JPL" if conv.jpl else "Hamilton"

    def mul(self, x, y):
        return product(x, y, self.s)

    def prove(self, name, lhs, rhs, **kw):
        return prove(name, lhs, rhs, ledger=self.L, **kw)


def _algebra(n):
    L = n.L
    L.section(f"The {n.name} algebra", f"Units 1, i, j, k with $i^2=j^2=k^2=-1$, $ij = {n.s:+d}k$, "
              f"$jk = {n.s:+d}i$, $ki = {n.s:+d}j$, distinct units anticommuting; the product is "
              "expanded by SymPy from this table.")
    e = [sp.Matrix([int(i == a) for i in range(4)]) for a in range(4)]
    n.prove(f"{n.name}: i (x) j = {'+' if n.s > 0 else '-'}k", n.mul(e[1], e[2]), n.s * e[3])
    n.prove(f"{n.name}: i (x) j (x) k = {-n.s}", n.mul(n.mul(e[1], e[2]), e[3]), -n.s * e[0])
    pq = n.mul(p, q)
    n.prove(f"{n.name} product is associative", n.mul(n.mul(p, q), vec("r", 4)), n.mul(p, n.mul(q, vec("r", 4))))
    if n.s > 0:
        n.prove("Hamilton table product = SymPy Quaternion product", pq, quat_mul(p, q))
    else:
        n.prove("JPL p (x) q = Hamilton q (x) p", pq, quat_mul(q, p))
    L.step("-", f"{n.name} product $p\\otimes q$", pq, sp.MatrixSymbol("p \\otimes q", 4, 1))
    return pq


def _sandwich(n, results):
    L = n.L
    L.section(f"Rotation matrix of q in the {n.name} algebra",
              "From the sandwich $q\\otimes[0,v]\\otimes q^*$; the half-angle substitution "
              "$q = [\\cos\\alpha, u\\sin\\alpha]$, $\\theta = 2\\alpha$, identifies it with the Rodrigues "
              "rotation (21).")
    sw = n.mul(n.mul(q, pure(v)), quat_conj(q))
    n.prove(f"{n.name}: scalar part of q (x) [0, v] (x) q* is 0", sw[0], sp.Integer(0))
    R_s = sp.Matrix(sw[1:]).jacobian(v)
    u, al = vec("omega"), sp.Symbol("alpha", real=True)
    th = rodrigues.theta
    half = dict(zip(q, [sp.cos(al), *(u * sp.sin(al))]))
    R_half = R_s.subs(half).subs(al, th / 2).applyfunc(lambda x: sp.expand(sp.expand_trig(x)))
    R_rod = results["alg"]["R"]                                  # exp(theta [u]x), the active rotation C_b^n
    active = n.s > 0
    target = R_rod if active else R_rod.subs(th, -th)
    n.prove(f"{n.name}: the sandwich matrix at q = [cos(t/2), u sin(t/2)] is exp({'+' if active else '-'}t [u]x)",
            R_half, target.applyfunc(sp.expand), constraints=[u.dot(u) - 1], gens=list(u))
    L.step("-", f"Sandwich matrix $S(q)$: $q\\otimes[0,v]\\otimes q^* = [0, S(q)v]$ with $S(q) = "
                f"{'C_b^n' if active else 'C_n^b'}$ of the rotation by $\\theta$ about $u$", R_s,
           sp.MatrixSymbol("S(q)", 3, 3))
    return R_s, active


def _configured_dcm(n, R_s, sandwich_is_b2n):
    conv, L = n.conv, n.L
    want_b2n = not conv.r2b
    C = R_s if sandwich_is_b2n == want_b2n else R_s.T
    label = "C_n^b" if conv.r2b else "C_b^n"
    L.section(f"The configured DCM {label}(q)",
              f"dcm = {conv.dcm}: " + ("the sandwich matrix itself." if C is R_s
                                       else "the transpose of the sandwich matrix."))
    L.step("-", f"${label}(q)$", C, sp.MatrixSymbol(f"{label}(q)", 3, 3))
    n.prove(f"{label}(q)^T {label}(q) = |q|^4 I", (C.T * C).applyfunc(sp.expand),
            (q.dot(q) ** 2 * sp.eye(3)).applyfunc(sp.expand))
    n.prove(f"det {label}(q) = |q|^6", sp.expand(C.det()), sp.expand(q.dot(q) ** 3))
    Cqp = C.subs(dict(zip(q, n.mul(q, p))), simultaneous=True).applyfunc(sp.expand)
    Cp = C.subs(dict(zip(q, p)), simultaneous=True)
    order = conv.composes_in_order
    n.prove(f"{label}(q (x) p) = " + (f"{label}(q) {label}(p)" if order else f"{label}(p) {label}(q)"),
            Cqp, ((C * Cp) if order else (Cp * C)).applyfunc(sp.expand))
    sw = n.mul(n.mul(q, pure(v)), quat_conj(q))
    n.prove(f"q (x) [0, v] (x) q* = {label}(q){'' if C is R_s else '^T'} v", sp.Matrix(sw[1:]),
            ((C if C is R_s else C.T) * v).applyfunc(sp.expand))
    return C


def _euler(n, C):
    """C(q_e) of the physical Euler quaternion, written in the configured algebra, is the Euler DCM
    R_a1 R_a2 R_a3 (C_b^n) or its transpose."""
    conv, L = n.conv, n.L
    L.section("Euler angles in this convention",
              "The Euler quaternion is $q_{a_1}\\otimes q_{a_2}\\otimes q_{a_3}$ (Hamilton) or "
              "$q_{a_3}\\otimes q_{a_2}\\otimes q_{a_1}$ (JPL), with $q_a(\\alpha) = [\\cos\\frac\\alpha2, "
              "\\sin\\frac\\alpha2 e_a]$; in half-angle cosines/sines $c_i, s_i$ ($c_i^2+s_i^2=1$).")
    c, s = sp.symbols("c1:4", real=True), sp.symbols("s1:4", real=True)
    cons = [c[i] ** 2 + s[i] ** 2 - 1 for i in range(3)]
    trig = {}
    for i, a in enumerate(E.ANGLES):
        trig[sp.cos(a)], trig[sp.sin(a)] = c[i] ** 2 - s[i] ** 2, 2 * c[i] * s[i]
    for seq in E.SEQUENCES:
        qs = []
        for i, ax in enumerate(seq):
            e = [c[i], 0, 0, 0]
            e[1 + AXES.index(ax)] = s[i]
            qs.append(sp.Matrix(e))
        qe = n.mul(n.mul(qs[0], qs[1]), qs[2]) if n.s > 0 else n.mul(n.mul(qs[2], qs[1]), qs[0])
        R = E.dcm(seq)
        R = (R.T if conv.r2b else R).subs(trig).applyfunc(sp.expand)
        n.prove(f"{seq}: C(q_e) = " + ("(R_a1 R_a2 R_a3)^T" if conv.r2b else "R_a1 R_a2 R_a3"),
                C.subs(dict(zip(q, qe)), simultaneous=True).applyfunc(sp.expand), R, constraints=cons,
                gens=[*c, *s])


def _derivative(n, kin):
    """Body perturbation in the configured algebra: q(t + h) = q (x) q_exp(h) (Hamilton) or
    q_exp(h) (x) q (JPL); its derivative at h = 0 has the physical (canonical) components."""
    L = n.L
    L.section("Quaternion kinematics in this algebra",
              "At constant body rate the attitude moves by $q_{exp}(\\omega h)$ applied in the body frame: "
              + ("$q(t+h) = q\\otimes q_{exp}$." if n.s > 0 else "$q(t+h) = q_{exp}\\otimes q$ (JPL)."))
    _, qexp = body_exp(h)
    moved = n.mul(q, qexp) if n.s > 0 else n.mul(qexp, q)
    qdot = moved.diff(h).subs(h, 0).applyfunc(sp.simplify)
    form = (n.mul(q, pure(omega)) if n.s > 0 else n.mul(pure(omega), q)) / 2
    n.prove(f"{n.name}: q_dot = " + ("1/2 q (x) [0, omega]" if n.s > 0 else "1/2 [0, omega] (x) q"), qdot, form)
    n.prove("q_dot has the physical components (the canonical derivation's)", qdot, kin["q_dot"])
    L.step("-", "$\\dot q$", form.T, sp.MatrixSymbol("\\dot q", 1, 4))
    return form


def derive(results, conv):
    """Derive and prove the convention; returns (ledger, native objects)."""
    ledger = Ledger()
    n = Native(conv, ledger)
    pq = _algebra(n)
    R_s, b2n = _sandwich(n, results)
    C = _configured_dcm(n, R_s, b2n)
    _euler(n, C)
    qdot = _derivative(n, results["kin"])
    return ledger, {"native": n, "product": pq, "sandwich": R_s, "dcm": C, "qdot": qdot}
