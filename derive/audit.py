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

sin/cos of an angle a (and of a/2) are replaced by symbols with the circle
(and double-angle) relations added to the ideal, so every check is polynomial
ideal membership, which is decidable.  A check that cannot be decided (normal
form non-zero, but no counterexample at the test point) raises AuditError
naming the equation.  Output is deterministic (no randomness, stable order).
"""
import math
from functools import lru_cache
from itertools import permutations

import numpy as np
import mpmath
import sympy as sp

from derive.so3 import (axis_quat, elementary_rotation, pure, quat_conj,
                        quat_mul, skew, unskew, vec)


class AuditError(RuntimeError):
    """An audit check that should be decidable could not be decided."""


VERDICTS = ("holds", "fails", "approximation", "definition")

SEED = {
    1: r"\mathbf{v}_{rot} = \cos\theta \mathbf{v} + (1 - \cos\theta)(\mathbf{k} \cdot \mathbf{v})\mathbf{k} + \sin\theta \mathbf{k} \times \mathbf{v}",
    2: r"\mathbf{R} = \cos\theta \mathbf{I} + (1 - \cos\theta)\mathbf{k}\mathbf{k}^T + \sin\theta \mathbf{k}^\wedge",
    3: r"\mathbf{v} = \mathbf{v}_{\parallel} + \mathbf{v}_{\perp}",
    4: r"\mathbf{v}_{\parallel} = (\mathbf{v} \cdot \mathbf{k})\mathbf{k}",
    5: r"\mathbf{v}_{\perp} = \mathbf{v} - \mathbf{v}_{\parallel} = \mathbf{v} - (\mathbf{v} \cdot \mathbf{k})\mathbf{k} = -\mathbf{k} \times (\mathbf{k} \times \mathbf{v})",
    6: r"\mathbf{v}_{\parallel rot} = \mathbf{v}_{\parallel}",
    7: r"\mathbf{v}_{\perp rot} = \cos\theta \mathbf{v}_{\perp} + \sin\theta \mathbf{k} \times \mathbf{v}_{\perp} = \cos\theta \mathbf{v}_{\perp} + \sin\theta \mathbf{k} \times \mathbf{v}",
    8: r"\begin{aligned} \mathbf{v}_{rot} &= \mathbf{v}_{\parallel rot} + \mathbf{v}_{\perp rot} \\ &= \mathbf{v}_{\parallel} + \cos\theta \mathbf{v}_{\perp} + \sin\theta \mathbf{k} \times \mathbf{v} \\ &= \mathbf{v}_{\parallel} + \cos\theta (\mathbf{v} - \mathbf{v}_{\parallel}) + \sin\theta \mathbf{k} \times \mathbf{v} \\ &= \cos\theta \mathbf{v} + (1 - \cos\theta) \mathbf{v}_{\parallel} + \sin\theta \mathbf{k} \times \mathbf{v} \\ &= \cos\theta \mathbf{v} + (1 - \cos\theta) (\mathbf{k} \cdot \mathbf{v}) \mathbf{k} + \sin\theta \mathbf{k} \times \mathbf{v} \end{aligned}",
    9: r"\begin{aligned} \mathbf{v}_{rot} &= \mathbf{v}_{\parallel rot} + \mathbf{v}_{\perp rot} \\ &= \mathbf{v}_{\parallel} + \cos\theta \mathbf{v}_{\perp} + \sin\theta \mathbf{k} \times \mathbf{v} \\ &= \mathbf{v} - \mathbf{v}_{\perp} + \cos\theta \mathbf{v}_{\perp} + \sin\theta \mathbf{k} \times \mathbf{v} \\ &= \mathbf{v} + (\sin\theta) \mathbf{k} \times \mathbf{v} + (\cos\theta - 1) \mathbf{v}_{\perp} \\ &= \mathbf{v} + (\sin\theta) \mathbf{k} \times \mathbf{v} + (1 - \cos\theta) \mathbf{k} \times (\mathbf{k} \times \mathbf{v}) \end{aligned}",
    10: r"\mathbf{v}_{rot} = \cos\theta \mathbf{v} + (1 - \cos\theta) (\mathbf{v} \cdot \mathbf{k}) \mathbf{k} + \sin\theta \mathbf{k} \times \mathbf{v}",
    11: r"\mathbf{v}_{rot} = \mathbf{v} + (\sin\theta) \mathbf{k} \times \mathbf{v} + (1 - \cos\theta) \mathbf{k} \times (\mathbf{k} \times \mathbf{v})",
    12: r"SO(3) = \{R \in \mathbb{R}^{3 \times 3} | R^T R = I, \det(R) = 1\}",
    13: r"\mathfrak{so}(3) = \{A \in \mathbb{R}^{3 \times 3} | A^T = -A\}",
    14: r"\mathbf{R}_\omega(\theta) = e^{\theta \omega^\wedge}",
    15: r"\mathbf{R}_\omega(\theta) = e^{\theta \omega^\wedge} = \sum_{k=0}^{\infty} \frac{(\theta \omega^\wedge)^k}{k!} = \mathbf{I} + \theta \omega^\wedge + \frac{1}{2}(\theta \omega^\wedge)^2 + \frac{1}{6}(\theta \omega^\wedge)^3 + \dots",
    16: r"{\omega^\wedge}^2 = -\mathbf{I} + \omega^\wedge \omega^{\wedge T}",
    17: r"{\omega^\wedge}^4 = {\omega^\wedge}^2 {\omega^\wedge}^2 = (-\mathbf{I} + \omega^\wedge \omega^{\wedge T})(-\mathbf{I} + \omega^\wedge \omega^{\wedge T}) = -\mathbf{I} + \omega^\wedge \omega^{\wedge T}",
    18: r"{\omega^\wedge}^{2k} = {\omega^\wedge}^2 = -\mathbf{I} + \omega^\wedge \omega^{\wedge T}",
    19: r"{\omega^\wedge}^3 = (-\mathbf{I} + \omega^\wedge \omega^{\wedge T})\omega^\wedge = -\omega^\wedge",
    20: r"{\omega^\wedge}^{2k+1} = -\omega^\wedge",
    21: r"\mathbf{R}_\omega(\theta) = \mathbf{I} + \omega^\wedge \left(\theta - \frac{\theta^3}{3!} + \frac{\theta^5}{5!} - \dots \right) + {\omega^\wedge}^2 \left(\frac{\theta^2}{2!} - \frac{\theta^4}{4!} + \frac{\theta^6}{6!} - \dots \right) = \mathbf{I} + \sin\theta \omega^\wedge + (1 - \cos\theta) {\omega^\wedge}^2",
    22: r"\mathbf{R} = \mathbf{I} + \frac{\sin\theta}{\theta} [\phi]_\times + \frac{1 - \cos\theta}{\theta^2} [\phi]_\times^2",
    23: r"\phi = \theta \omega^\wedge",
    24: r"\mathbf{R} = \mathbf{I} + \frac{\sin\theta}{\theta} [\phi]_{\times} + \frac{1 - \cos\theta}{\theta^2} [\phi]_{\times}^2",
    25: r"\mathbf{R} \approx \mathbf{I} + [\phi]_{\times}",
    26: r"\mathbf{v}_{rot} = \mathbf{R}\mathbf{v}",
    27: r"\begin{aligned} \mathbf{R} &= \mathbf{I} + \sin\theta \omega^{\wedge} + (1 - \cos\theta) \omega^{\wedge 2} \\ &= \mathbf{I} + 2\sin\frac{\theta}{2} \cos\frac{\theta}{2} \omega^{\wedge} + 2\sin^2\frac{\theta}{2} \omega^{\wedge 2} \end{aligned}",
    28: r"\mathbf{R}_b^R = \begin{bmatrix} 1 & 0 & 0 \\ 0 & 1 & 0 \\ 0 & 0 & 1 \end{bmatrix} + 2\cos\frac{\theta}{2} \begin{bmatrix} 0 & -n\sin\frac{\theta}{2} & m\sin\frac{\theta}{2} \\ n\sin\frac{\theta}{2} & 0 & -l\sin\frac{\theta}{2} \\ -m\sin\frac{\theta}{2} & l\sin\frac{\theta}{2} & 0 \end{bmatrix} + 2 \begin{bmatrix} -(m^2 + n^2)\sin^2\frac{\theta}{2} & l\sin^2\frac{\theta}{2} & l\sin^2\frac{\theta}{2} \\ l\sin^2\frac{\theta}{2} & -(l^2 + n^2)\sin^2\frac{\theta}{2} & mn\sin^2\frac{\theta}{2} \\ l\sin^2\frac{\theta}{2} & mn\sin^2\frac{\theta}{2} & -(m^2 + l^2)\sin^2\frac{\theta}{2} \end{bmatrix}",
    29: r"\begin{aligned} q_0 &= \cos \frac{\theta}{2} \\ q_1 &= l \sin \frac{\theta}{2} \\ q_2 &= m \sin \frac{\theta}{2} \\ q_3 &= n \sin \frac{\theta}{2} \end{aligned}",
    30: r"\begin{aligned} Q &= q_0 + q_1 \mathbf{i}_0 + q_2 \mathbf{j}_0 + q_3 \mathbf{k}_0 \\ &= \cos \frac{\theta}{2} + (l \mathbf{i}_0 + m \mathbf{j}_0 + n \mathbf{k}_0) \sin \frac{\theta}{2} \\ &= \cos \frac{\theta}{2} + \omega \sin \frac{\theta}{2} \end{aligned}",
    31: r"\mathbf{R}_b^R = \begin{bmatrix} q_0^2 + q_1^2 - q_2^2 - q_3^2 & 2(q_1 q_2 - q_0 q_3) & 2(q_1 q_3 + q_0 q_2) \\ 2(q_1 q_2 + q_0 q_3) & q_0^2 - q_1^2 + q_2^2 - q_3^2 & 2(q_0 q_1 - q_2 q_3) \\ 2(q_1 q_3 - q_0 q_2) & 2(q_2 q_3 + q_0 q_1) & q_0^2 - q_1^2 - q_2^2 + q_3^2 \end{bmatrix}",
    32: r"\begin{aligned} \mathbf{q}_1 \otimes \mathbf{q}_2 &= \begin{bmatrix} q_{01} q_{02} - \mathbf{q}_{v1} \cdot \mathbf{q}_{v2} \\ q_{01} \mathbf{q}_{v2} + q_{02} \mathbf{q}_{v1} + \mathbf{q}_{v1} \times \mathbf{q}_{v2} \end{bmatrix} \\ &= \begin{bmatrix} q_{01} & -q_{11} & -q_{21} & -q_{31} \\ q_{11} & q_{01} & -q_{31} & q_{21} \\ q_{21} & q_{31} & q_{01} & -q_{11} \\ q_{31} & -q_{21} & q_{11} & q_{01} \end{bmatrix} \begin{bmatrix} q_{02} \\ q_{12} \\ q_{22} \\ q_{32} \end{bmatrix} \end{aligned}",
    33: r"\mathbf{r}_R = Q \otimes \mathbf{r}_b \otimes Q^*",
    34: r"\begin{bmatrix} \phi \\ \theta \\ \psi \end{bmatrix} = \begin{bmatrix} \arctan \frac{2(q_0 q_1 + q_2 q_3)}{q_0^2 - q_1^2 - q_2^2 + q_3^2} \\ \arcsin[2(q_0 q_2 - q_1 q_3)] \\ \arctan \frac{2(q_0 q_3 + q_1 q_2)}{q_0^2 + q_1^2 - q_2^2 - q_3^2} \end{bmatrix}",
    35: r"\mathbf{C}_b^n = \begin{bmatrix} \cos\gamma\cos\psi - \sin\theta\sin\gamma\sin\psi & -\cos\theta\sin\psi & \sin\gamma\cos\psi + \sin\theta\cos\gamma\sin\psi \\ \cos\gamma\sin\psi + \sin\theta\sin\gamma\cos\psi & \cos\theta\cos\psi & \sin\gamma\sin\psi - \sin\theta\cos\gamma\cos\psi \\ -\cos\theta\sin\gamma & \sin\theta & \cos\theta\cos\gamma \end{bmatrix}",
    36: r"\mathbf{C}_b^n = \begin{bmatrix} q_0^2 + q_1^2 - q_2^2 - q_3^2 & 2(q_1q_2 - q_0q_3) & 2(q_1q_3 + q_0q_2) \\ 2(q_1q_2 + q_0q_3) & q_0^2 - q_1^2 + q_2^2 - q_3^2 & 2(q_0q_1 - q_2q_3) \\ 2(q_1q_3 - q_0q_2) & 2(q_2q_3 + q_0q_1) & q_0^2 - q_1^2 - q_2^2 + q_3^2 \end{bmatrix}",
    37: r"\mathbf{C}_b^n = \mathbf{I} + \frac{\sin\theta}{\theta} [\phi]_{\times} + \frac{1 - \cos\theta}{\theta^2} [\phi]_{\times}^2 = \mathbf{I} + [\mathbf{u}]_{\times} \sin\phi + [\mathbf{u}]_{\times}^2 (1 - \cos\phi)",
    38: r"\mathbf{a}_1 = a_1 \hat{\mathbf{b}} = \frac{\mathbf{a} \cdot \mathbf{b}}{\|\mathbf{b}\|} \frac{\mathbf{b}}{\|\mathbf{b}\|} = (\mathbf{a} \cdot \hat{\mathbf{b}}) \hat{\mathbf{b}}",
    39: r"\mathbf{a} \times \mathbf{b} = \|\mathbf{a}\| \|\mathbf{b}\| \sin\theta \mathbf{n}",
    40: r"\begin{aligned} \mathbf{a} &= a_1 \mathbf{i} + a_2 \mathbf{j} + a_3 \mathbf{k} \\ \mathbf{b} &= b_1 \mathbf{i} + b_2 \mathbf{j} + b_3 \mathbf{k} \\ \mathbf{a} \times \mathbf{b} &= (a_1 \mathbf{i} + a_2 \mathbf{j} + a_3 \mathbf{k}) \times (b_1 \mathbf{i} + b_2 \mathbf{j} + b_3 \mathbf{k}) \\ &= (a_2 b_3 - a_3 b_2) \mathbf{i} + (a_3 b_1 - a_1 b_3) \mathbf{j} + (a_1 b_2 - a_2 b_1) \mathbf{k} \\ &= \begin{vmatrix} \mathbf{i} & \mathbf{j} & \mathbf{k} \\ a_1 & a_2 & a_3 \\ b_1 & b_2 & b_3 \end{vmatrix} \end{aligned}",
    41: r"\mathbf{a} \times \mathbf{b} = [\mathbf{a}]_{\times} \mathbf{b} = \begin{bmatrix} 0 & -a_3 & a_2 \\ a_3 & 0 & -a_1 \\ -a_2 & a_1 & 0 \end{bmatrix} \begin{bmatrix} b_1 \\ b_2 \\ b_3 \end{bmatrix} = [\mathbf{b}]_{\times}^T \mathbf{a}",
    42: r"\mathbf{k} \times \mathbf{v} = \mathbf{k} \times (\mathbf{v}_{\parallel} + \mathbf{v}_{\perp}) = 0 + \mathbf{k} \times \mathbf{v}_{\perp} = \mathbf{k} \times \mathbf{v}_{\perp}",
    43: r"\mathbf{v}_{\perp} = -\mathbf{k} \times (\mathbf{k} \times \mathbf{v})",
}

# --------------------------------------------------------------------------
# symbols and shared objects
# --------------------------------------------------------------------------
k, v, w, u, a, b = (vec(x) for x in "kvwuab")
ph = vec("phi")                          # rotation vector [phi]_x
q, p4, r4 = vec("q", 4), vec("p", 4), vec("r", 4)
l, m, n = sp.symbols("l m n", real=True)
t = sp.Symbol("theta", real=True)        # rotation angle (pitch in (34), (35))
phi, gam, psi = sp.symbols("phi gamma psi", real=True)
nb = sp.Symbol("nb", positive=True)      # ||b|| in (38)
I3, Z3 = sp.eye(3), sp.zeros(3, 3)
LMN = sp.Matrix([l, m, n])
K, W, WL = skew(k), skew(w), skew(LMN)
ct, st, ch, sh = sp.cos(t), sp.sin(t), sp.cos(t / 2), sp.sin(t / 2)
V_PAR = k * k.dot(v)                     # (4)
V_PERP = v - V_PAR                       # (5), first form

UNIT = {  # name -> (label, polynomial that vanishes)
    "k": ("|k|=1", k.dot(k) - 1),
    "w": ("|w|=1", w.dot(w) - 1),
    "u": ("|u|=1", u.dot(u) - 1),
    "lmn": ("l^2+m^2+n^2=1", l**2 + m**2 + n**2 - 1),
    "q": ("|q|=1", q.dot(q) - 1),
    "phi": ("theta^2=|phi|^2", t**2 - ph.dot(ph)),
    "nb": ("nb^2=|b|^2", nb**2 - b.dot(b)),
}

E_Z = {w[0]: 0, w[1]: 0, w[2]: 1}
PT_K = {k[0]: sp.Rational(2, 7), k[1]: sp.Rational(3, 7), k[2]: sp.Rational(6, 7),
        v[0]: 1, v[1]: -2, v[2]: 3, t: sp.pi / 3}


def rodrigues(axis, c, s):
    """Eq. (2): c I + (1 - c) k k^T + s [k]x."""
    return c * I3 + (1 - c) * axis * axis.T + s * skew(axis)


def rot_of(qq):
    """DCM of q (x) v (x) q* (Hamilton), read off as the Jacobian in v."""
    return quat_mul(quat_mul(qq, pure(v)), quat_conj(qq))[1:, 0].jacobian(v)


R2 = rodrigues(k, ct, st)
R21 = I3 + st * W + (1 - ct) * W**2
R27 = I3 + 2 * sh * ch * WL + 2 * sh**2 * WL**2
Q29 = sp.Matrix([ch, l * sh, m * sh, n * sh])
SUB29 = dict(zip(q, Q29))
RQ = rot_of(q)


def seed_dcm():
    """The quaternion DCM exactly as printed in (31) and (36)."""
    q0, q1, q2, q3 = q
    return sp.Matrix([
        [q0**2 + q1**2 - q2**2 - q3**2, 2 * (q1 * q2 - q0 * q3), 2 * (q1 * q3 + q0 * q2)],
        [2 * (q1 * q2 + q0 * q3), q0**2 - q1**2 + q2**2 - q3**2, 2 * (q0 * q1 - q2 * q3)],
        [2 * (q1 * q3 - q0 * q2), 2 * (q2 * q3 + q0 * q1), q0**2 - q1**2 - q2**2 + q3**2]])


def fixed_dcm():
    M = seed_dcm()
    M[1, 2] = 2 * (q[2] * q[3] - q[0] * q[1])
    return M


# --------------------------------------------------------------------------
# decision machinery
# --------------------------------------------------------------------------
def _polify(exprs):
    """Replace sin/cos of x and x/2 (x a symbol) by symbols; add the circle
    (and double-angle) relations.  Returns (exprs, constraints, inverse map)."""
    full, half = set(), set()
    for e in exprs:
        for f in e.atoms(sp.sin, sp.cos):
            x = f.args[0]
            if x.is_Symbol:
                full.add(x)
            elif (2 * x).is_Symbol:
                half.add(2 * x)
            else:
                raise AuditError(f"cannot turn {f} into a polynomial variable")
    rep, cons = {}, []
    for x in sorted(full | half, key=str):
        c, s = sp.symbols(f"c_{x} s_{x}", real=True)
        rep[sp.cos(x)], rep[sp.sin(x)] = c, s
        if x in half:
            hc, hs = sp.symbols(f"ch_{x} sh_{x}", real=True)
            rep[sp.cos(x / 2)], rep[sp.sin(x / 2)] = hc, hs
            cons.append((f"cos^2({x}/2)+sin^2({x}/2)=1", hc**2 + hs**2 - 1))
            if x in full:
                cons.append((f"double-angle formulas for {x}",
                             c - hc**2 + hs**2))
                cons.append(("", s - 2 * hs * hc))
        else:
            cons.append((f"cos^2({x})+sin^2({x})=1", c**2 + s**2 - 1))
    return [e.xreplace(rep) for e in exprs], cons, {y: x for x, y in rep.items()}


@lru_cache(maxsize=None)
def _basis(polys, gens):
    return sp.groebner(list(polys), *gens, order="grevlex")


def normal_forms(exprs, units=()):
    """Normal forms of the numerators of `exprs` modulo the side conditions."""
    es, cons, inv = _polify([sp.sympify(e) for e in exprs])
    cons = [UNIT[x] for x in units] + cons
    nums = [sp.expand(sp.numer(sp.together(e))) for e in es]
    labels = [c[0] for c in cons if c[0]]
    if not cons:
        return nums, labels, inv
    polys = tuple(c[1] for c in cons)
    gens = tuple(sorted(set().union(*(e.free_symbols for e in nums + list(polys))), key=str))
    G = _basis(polys, gens)
    return [G.reduce(e)[1] if e != 0 else e for e in nums], labels, inv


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


def check(eq, what, lhs, rhs, units=(), point=None):
    """Decide lhs == rhs.  Returns (True, detail) or (False, detail with the
    wrong entries and a counterexample at `point`); raises AuditError when the
    normal form is non-zero but the point does not separate the two sides."""
    L, R = _mat(lhs), _mat(rhs)
    if L.shape != R.shape:
        raise AuditError(f"eq. ({eq}) {what}: shapes {L.shape} and {R.shape}")
    nf, labels, inv = normal_forms(list(L - R), units)
    mod = f" modulo {', '.join(labels)}" if labels else ""
    bad = [i for i, e in enumerate(nf) if e != 0]
    if not bad:
        return True, f"{what}: lhs - rhs reduces to 0{mod}."
    if point is None:
        raise AuditError(f"eq. ({eq}) {what}: not proven (normal form {nf[bad[0]]}) "
                         "and no test point given")
    for _, pol in [UNIT[x] for x in units]:
        if sp.simplify(pol.xreplace(point)) != 0:
            raise AuditError(f"eq. ({eq}) test point {point} violates {pol} = 0")
    Lp, Rp = _num(L.xreplace(point)), _num(R.xreplace(point))
    if max(abs(sp.N(e, 30)) for e in Lp - Rp) < 1e-20:
        raise AuditError(f"eq. ({eq}) {what}: undecided (normal form non-zero, "
                         f"sides agree at {point})")
    where = ", ".join(_pos(i, L.shape) for i in bad)
    first = nf[bad[0]].xreplace(inv).factor()
    return False, (f"{what}: does NOT hold; lhs - rhs is non-zero{mod} in entries {where}, "
                   f"entry {_pos(bad[0], L.shape)} (numerator) = {fmt(first)}; "
                   f"counterexample at {fmt_point(point)}: lhs = {fmt(Lp)}, rhs = {fmt(Rp)}.")


def must(eq, what, lhs, rhs, units=()):
    """An identity the audit relies on: detail text, or AuditError."""
    return check(eq, what, lhs, rhs, units)[1]


def chain(eq, names, exprs, units=(), point=None):
    """Check consecutive equalities exprs[i] == exprs[i+1]."""
    return [check(eq, f"{names[i]} = {names[i + 1]}", exprs[i], exprs[i + 1], units, point)
            for i in range(len(exprs) - 1)]


def exp_check(eq, R, A, units):
    """R(theta) = exp(theta A) by uniqueness for R(0) = I, dR/dtheta = A R."""
    if R.subs(t, 0) != I3:
        raise AuditError(f"eq. ({eq}): R(0) != I")
    return must(eq, "dR/dtheta = A R (with R(0) = I, so R = exp(theta A))",
                R.diff(t), A * R, units)


def verdict(results, extra=()):
    """(verdict, detail) from a list of (ok, text)."""
    ok = all(r[0] for r in results)
    return ("holds" if ok else "fails"), " ".join([r[1] for r in results] + list(extra))


def res(v, detail, **kw):
    return dict(verdict=v, detail=detail, **kw)


# --------------------------------------------------------------------------
# I. Rodrigues, geometric  (1)-(11)
# --------------------------------------------------------------------------
RHS1 = ct * v + (1 - ct) * k.dot(v) * k + st * k.cross(v)
GEO = V_PAR + ct * V_PERP + st * k.cross(V_PERP)   # v_par kept, v_perp turned in its plane


def e1():
    r = [check(1, "(1) vs the construction v_par + cos(theta) v_perp + sin(theta) k x v_perp",
               RHS1, GEO, ["k"], PT_K)]
    ex = exp_check(1, RHS1.jacobian(v), K, ["k"])
    return res(*verdict(r, [ex + " (the matrix of (1) is exp(theta k^))."]))


def e2():
    r = [check(2, "R v vs (1)", R2 * v, RHS1, (), PT_K),
         check(2, "R^T R = I", R2.T * R2, I3, ["k"], PT_K),
         check(2, "det R = 1", R2.det(), 1, ["k"], PT_K)]
    return res(*verdict(r, [exp_check(2, R2, K, ["k"]) + " Hence R = exp(theta k^)."]))


def e3():
    return res("definition", "Defines the split v = v_par + v_perp with v_par = (v.k)k, "
               "v_perp = v - v_par (4),(5). " + " ".join([
                   must(3, "v_par + v_perp = v", V_PAR + V_PERP, v),
                   must(3, "k x v_par = 0 (parallel)", k.cross(V_PAR), sp.zeros(3, 1)),
                   must(3, "k . v_perp = 0 (orthogonal)", k.dot(V_PERP), 0, ["k"])]))


def e4():
    r = [check(4, "k x (v.k)k = 0 (v_par is parallel to k)", k.cross(V_PAR), sp.zeros(3, 1)),
         check(4, "k . (v - (v.k)k) = 0 (remainder orthogonal to k)", k.dot(V_PERP), 0, ["k"], PT_K)]
    return res(*verdict(r, ["So (v.k)k is the component of v along the unit axis (38 with |b|=1)."]))


def e5():
    r = chain(5, ["v - v_par", "v - (v.k)k", "-k x (k x v)"],
              [v - V_PAR, v - k.dot(v) * k, -k.cross(k.cross(v))], ["k"], PT_K)
    return res(*verdict(r))


def e6():
    return res(*verdict([check(6, "R v_par = v_par (R from (2) = exp(theta k^))", R2 * V_PAR, V_PAR,
                               ["k"], PT_K)]))


def e7():
    r = [check(7, "R v_perp = cos(theta) v_perp + sin(theta) k x v_perp", R2 * V_PERP,
               ct * V_PERP + st * k.cross(V_PERP), ["k"], PT_K),
         check(7, "k x v_perp = k x v", k.cross(V_PERP), k.cross(v), (), PT_K)]
    return res(*verdict(r))


LINES8 = [R2 * V_PAR + R2 * V_PERP, V_PAR + ct * V_PERP + st * k.cross(v),
          V_PAR + ct * (v - V_PAR) + st * k.cross(v), ct * v + (1 - ct) * V_PAR + st * k.cross(v),
          RHS1]
LINES9 = LINES8[:2] + [v - V_PERP + ct * V_PERP + st * k.cross(v),
                       v + st * k.cross(v) + (ct - 1) * V_PERP,
                       v + st * k.cross(v) + (1 - ct) * k.cross(k.cross(v))]


def e8():
    names = [f"line {i + 1}" for i in range(5)]
    r = [check(8, "v_par,rot + v_perp,rot = R v", LINES8[0], R2 * v, (), PT_K)]
    return res(*verdict(r + chain(8, names, LINES8, ["k"], PT_K)))


def e9():
    names = [f"line {i + 1}" for i in range(5)]
    return res(*verdict(chain(9, names, LINES9, ["k"], PT_K)))


def e10():
    lhs = ct * v + (1 - ct) * v.dot(k) * k + st * k.cross(v)
    return res(*verdict([check(10, "(10) vs R v, R = exp(theta k^) from (2)", lhs, R2 * v, (), PT_K)]))


def e11():
    lhs = v + st * k.cross(v) + (1 - ct) * k.cross(k.cross(v))
    return res(*verdict([check(11, "(11) vs R v, R = exp(theta k^) from (2)", lhs, R2 * v, ["k"], PT_K)]))


# --------------------------------------------------------------------------
# I.B algebraic (12)-(22)
# --------------------------------------------------------------------------
def e12():
    F = sp.diag(1, 1, -1)
    return res("definition", "Definition of SO(3). Checked: " + " ".join([
        must(12, "R of (2) satisfies R^T R = I", R2.T * R2, I3, ["k"]),
        must(12, "det R of (2) = 1", R2.det(), 1, ["k"]),
        must(12, "the reflection diag(1,1,-1) is orthogonal", F.T * F, I3)])
        + f" Its det is {F.det()}, so det R = 1 excludes it.")


def e13():
    M = sp.Matrix(3, 3, lambda i, j: sp.Symbol(f"M{i}{j}", real=True))
    A = (M - M.T) / 2
    return res("definition", "Definition of so(3). Checked: " + " ".join([
        must(13, "(w^)^T = -w^", W.T, -W),
        must(13, "a general skew A = (M - M^T)/2 equals w^ with w = (A32, A13, A21)",
             A, skew(unskew(A)))]))


def e14():
    pt = {w[0]: sp.Rational(2, 7), w[1]: sp.Rational(3, 7), w[2]: sp.Rational(6, 7), t: sp.Rational(6, 5)}
    num = np.array(R21.xreplace(pt).evalf(), dtype=float)
    with mpmath.workdps(30):
        A = mpmath.matrix((pt[t] * W.xreplace(pt)).evalf(30).tolist())
        ref = np.array(mpmath.expm(A).tolist(), dtype=float)
    if not np.abs(num - ref).max() < 1e-12:
        raise AuditError("eq. (14): closed form (21) disagrees with mpmath expm")
    return res("definition", "Definition of the exponential map. Checked: "
               + exp_check(14, R21, W, ["w"])
               + f" Numerically, at {fmt_point(pt)}, (21) matches mpmath.expm(theta w^) "
               "to < 1e-12.")


def e15():
    out = []
    for j in range(9):
        sj = sp.diff(st, t, j).subs(t, 0) / sp.factorial(j)
        cj = sp.diff(1 - ct, t, j).subs(t, 0) / sp.factorial(j)
        out.append(check(15, f"theta^{j} coefficient", (I3 if j == 0 else Z3) + sj * W + cj * W**2,
                         W**j / sp.factorial(j), ["w"]))
    if not all(o[0] for o in out):
        raise AuditError("eq. (15): Taylor coefficients disagree")
    return res("holds", "The displayed terms are the k = 0..3 terms of sum (theta w^)^k/k! "
               "(the series defining exp). Cross-check: the Taylor coefficients of the closed "
               "form I + sin(theta) w^ + (1-cos(theta)) (w^)^2 at theta = 0 equal (w^)^j/j! "
               "for j = 0..8, each reducing to 0 modulo |w|=1.")


WWT = w * w.T
SEED16 = -I3 + W * W.T          # as written: w^ times the transpose of w^


def e16():
    ok, d = check(16, "(w^)^2 = -I + w^ (w^)^T", W**2, SEED16, ["w"], E_Z)
    return res("holds" if ok else "fails", " ".join([
        must(16, "as written w^ (w^)^T = I - w w^T, so the right side is -w w^T", W * W.T, I3 - WWT, ["w"]),
        d]), corrected=r"{\omega^\wedge}^2 = -\mathbf{I} + \omega\omega^T",
        _verify=must(16, "corrected (w^)^2 = -I + w w^T", W**2, -I3 + WWT, ["w"]))


def e17():
    names = ["(w^)^4", "(w^)^2 (w^)^2", "(-I + w^ (w^)^T)(-I + w^ (w^)^T)", "-I + w^ (w^)^T"]
    r = chain(17, names, [W**4, W**2 * W**2, SEED16 * SEED16, SEED16], ["w"], E_Z)
    r.append(check(17, "claim (w^)^4 = -I + w^ (w^)^T", W**4, SEED16, ["w"], E_Z))
    alt = check(17, "even with (16) read as -I + w w^T: (-I + w w^T)^2 = -I + w w^T",
                (-I3 + WWT)**2, -I3 + WWT, ["w"], E_Z)
    vd, d = verdict(r, [alt[1]])
    return res(vd, d, corrected=r"{\omega^\wedge}^4 = {\omega^\wedge}^2{\omega^\wedge}^2 = "
               r"(-\mathbf{I} + \omega\omega^T)^2 = \mathbf{I} - \omega\omega^T = -{\omega^\wedge}^2",
               _verify=" ".join(r[1] for r in chain(17, ["(w^)^4", "(-I + w w^T)^2", "I - w w^T", "-(w^)^2"],
                                [W**4, (-I3 + WWT)**2, I3 - WWT, -W**2], ["w"])))


def _powers_text(eq, odd):
    """Closed forms (w^)^(2j) = (-1)^(j+1) (w^)^2, (w^)^(2j+1) = (-1)^j w^: the
    induction step rests on (w^)^4 = -(w^)^2 resp. (w^)^3 = -w^; base + n <= 9."""
    step = must(eq, "induction step uses (w^)^4 = -(w^)^2", W**4, -W**2, ["w"]) if not odd else \
        must(eq, "induction step uses (w^)^3 = -w^", W**3, -W, ["w"])
    base = [must(eq, f"n={2 * j + odd}", W**(2 * j + odd),
                 (-1)**(j + (0 if odd else 1)) * (W if odd else W**2), ["w"]) for j in range(1, 5)]
    return step + " Explicit powers: " + " ".join(base)


def e18():
    r = [check(18, "(w^)^(2k) = (w^)^2 at k=2", W**4, W**2, ["w"], E_Z),
         check(18, "(w^)^2 = -I + w^ (w^)^T", W**2, SEED16, ["w"], E_Z)]
    vd, d = verdict(r)
    return res(vd, d + " Holds only for k = 1.",
               corrected=r"{\omega^\wedge}^{2k} = (-1)^{k+1}{\omega^\wedge}^2 = (-1)^{k+1}"
               r"(-\mathbf{I} + \omega\omega^T),\ k \ge 1", _verify=_powers_text(18, 0))


def e19():
    mid = SEED16 * W
    r = chain(19, ["(w^)^3", "(-I + w^ (w^)^T) w^", "-w^"], [W**3, mid, -W], ["w"], E_Z)
    r.append(check(19, "final claim (w^)^3 = -w^", W**3, -W, ["w"], E_Z))
    vd, d = verdict(r, [must(19, "the middle expression as written is the zero matrix", mid, Z3, ["w"])
                        + " So the final claim is right but the intermediate step is wrong."])
    return res(vd, d, corrected=r"{\omega^\wedge}^3 = (-\mathbf{I} + \omega\omega^T)\omega^\wedge"
               r" = -\omega^\wedge",
               _verify=" ".join(x[1] for x in chain(19, ["(w^)^3", "(-I + w w^T) w^", "-w^"],
                                                    [W**3, (-I3 + WWT) * W, -W], ["w"])))


def e20():
    vd, d = verdict([check(20, "(w^)^(2k+1) = -w^ at k=2", W**5, -W, ["w"], E_Z)])
    return res(vd, d + " Holds only for k = 1.",
               corrected=r"{\omega^\wedge}^{2k+1} = (-1)^k\omega^\wedge,\ k \ge 0",
               _verify=_powers_text(20, 1))


def e21():
    j = sp.Symbol("j", integer=True, nonnegative=True)
    odd = sp.simplify(sp.summation((-1)**j * t**(2 * j + 1) / sp.factorial(2 * j + 1), (j, 0, sp.oo)))
    even = sp.simplify(sp.summation((-1)**j * t**(2 * j + 2) / sp.factorial(2 * j + 2), (j, 0, sp.oo)))
    if sp.simplify(odd - st) != 0 or sp.simplify(even - (1 - ct)) != 0:
        raise AuditError("eq. (21): series sums")
    # what the seed's (18)/(20) would have given instead
    s_odd = sp.simplify(t - sp.summation(t**(2 * j + 1) / sp.factorial(2 * j + 1), (j, 1, sp.oo)))
    s_even = sp.simplify(sp.summation(t**(2 * j + 2) / sp.factorial(2 * j + 2), (j, 0, sp.oo)))
    return res("holds", f"sum_j (-1)^j theta^(2j+1)/(2j+1)! = {fmt(odd)} and "
               f"sum_j (-1)^j theta^(2j+2)/(2j+2)! = {fmt(even)} (sympy.summation). The alternating "
               "signs are those of the true powers (-1)^j w^ and (-1)^(j+1) (w^)^2 (see corrected "
               "(18), (20)); " + exp_check(21, R21, W, ["w"])
               + f" Note: (21) does NOT follow from (18)/(20) as written, which would give "
               f"I + {fmt(s_odd)} w^ + {fmt(s_even)} (w^)^2 instead (not a rotation).")


def e22():
    P = t * W
    lhs = I3 + st / t * P + (1 - ct) / t**2 * P**2
    return res(*verdict([check(22, "(22) with [phi]x = theta w^ (theta != 0) vs (21)", lhs, R21)]))


# --------------------------------------------------------------------------
# II. rotation vector (23)-(25)
# --------------------------------------------------------------------------
P = skew(ph)
R24 = I3 + st / t * P + (1 - ct) / t**2 * P**2


def e23():
    lhs, rhs = ph, t * W
    if lhs.shape == rhs.shape:
        raise AuditError("eq. (23): expected a shape mismatch")
    return res("fails", f"As written, the left side phi = [phi_x, phi_y, phi_z]^T has shape {lhs.shape} "
               f"while theta w^ (w^ is the 3x3 skew matrix in the seed's own notation, (13)/(27)) has "
               f"shape {rhs.shape}: a vector is equated with a matrix. The text ('w^ is unit rotation "
               "axis') shows the intended meaning phi = theta w.",
               corrected=r"\phi = \theta\,\omega,\quad [\phi]_\times = \theta\,\omega^\wedge,\quad "
               r"\theta = \|\phi\|",
               _verify=" ".join([must(23, "[theta w]x = theta w^", skew(t * w), t * W),
                                 must(23, "|theta w|^2 = theta^2", (t * w).dot(t * w), t**2, ["w"])]))


def e24():
    pt = {ph[0]: sp.Rational(2, 7), ph[1]: sp.Rational(3, 7), ph[2]: sp.Rational(6, 7), t: 1}
    r = [check(24, "(24) vs (2) with k = phi/theta", R24, rodrigues(ph / t, ct, st), ["phi"], pt),
         check(24, "R phi = phi", R24 * ph, ph, ["phi"], pt),
         check(24, "R^T R = I", R24.T * R24, I3, ["phi"], pt)]
    return res(*verdict(r, ["Valid for theta = |phi| != 0 (removable singularity at 0)."]))


def e25():
    x = sp.Symbol("theta", positive=True)
    A = sp.series(sp.sin(x) / x, x, 0, 4).removeO()
    B = sp.series((1 - sp.cos(x)) / x**2, x, 0, 4).removeO()
    a0, a2, b0, b2 = A.coeff(x, 0), A.coeff(x, 2), B.coeff(x, 0), B.coeff(x, 2)
    lim = sp.limit((1 - sp.cos(x)) / x**2, x, 0)
    if (a0, lim) != (1, b0) or b0 == 0:
        raise AuditError("eq. (25): series")
    err = R24 - (I3 + P)
    d = [must(25, "R - (I + [phi]x) = (sin(theta)/theta - 1)[phi]x + (1-cos(theta))/theta^2 [phi]x^2",
              err, (st / t - 1) * P + (1 - ct) / t**2 * P**2),
         must(25, "[phi]x^3 = -theta^2 [phi]x", P**3, -t**2 * P, ["phi"]),
         must(25, "(I + [phi]x)^T (I + [phi]x) - I = -[phi]x^2 (orthogonality defect)",
              (I3 + P).T * (I3 + P) - I3, -P**2)]
    c3 = -a2  # a2 theta^2 [phi]x = -a2 [phi]x^3
    return res("approximation",
               f"sympy.series: sin(theta)/theta = {fmt(A)} + O(theta^4), (1-cos(theta))/theta^2 = "
               f"{fmt(B)} + O(theta^4). The seed's 'first-order' value sin(theta)/theta = 1 is right, "
               f"but (1-cos(theta))/theta^2 -> {lim} (limit), not 0: dropping it leaves the second-order "
               f"error {b0} [phi]x^2, which is O(theta^2) (its trace is -|phi|^2). So I + [phi]x is a "
               "first-order approximation of R (and is orthogonal only to first order). " + " ".join(d),
               error_term=(rf"\mathbf{{R}} - (\mathbf{{I}} + [\phi]_\times) = {sp.latex(b0)}[\phi]_\times^2"
                           rf" + {sp.latex(c3)}[\phi]_\times^3 + O(\theta^4) = O(\theta^2),"
                           rf"\quad \frac{{1-\cos\theta}}{{\theta^2}} = {sp.latex(b0)} {sp.latex(b2)}"
                           r"\theta^2 + O(\theta^4)").replace("+ -", "- "))


# --------------------------------------------------------------------------
# III. quaternions (26)-(34)
# --------------------------------------------------------------------------
def e26():
    return res("definition", "Defines R through v_rot = R v. Checked: "
               + must(26, "R of (2) applied to v reproduces (1)", R2 * v, RHS1))


def e27():
    r = [check(27, "line 1 = line 2 (half-angle formulas)", I3 + st * WL + (1 - ct) * WL**2, R27, ["lmn"])]
    return res(*verdict(r))


def seed28():
    S1 = sp.Matrix([[0, -n * sh, m * sh], [n * sh, 0, -l * sh], [-m * sh, l * sh, 0]])
    S2 = sh**2 * sp.Matrix([[-(m**2 + n**2), l, l], [l, -(l**2 + n**2), m * n],
                            [l, m * n, -(m**2 + l**2)]])
    return S1, S2


def e28():
    S1, S2 = seed28()
    F2 = sh**2 * sp.Matrix([[-(m**2 + n**2), l * m, l * n], [l * m, -(l**2 + n**2), m * n],
                            [l * n, m * n, -(m**2 + l**2)]])
    pt = {l: 1, m: 0, n: 0, t: sp.pi}
    r = [check(28, "first matrix: 2cos(theta/2)[...] = 2 sin(theta/2)cos(theta/2) w^", 2 * ch * S1,
               2 * sh * ch * WL),
         check(28, "second matrix: 2[...] = 2 sin^2(theta/2) (w w^T - I)", 2 * S2,
               2 * sh**2 * (LMN * LMN.T - I3), ["lmn"], pt),
         check(28, "R_b^R as written vs (27)", I3 + 2 * ch * S1 + 2 * S2, R27, ["lmn"], pt)]
    vd, d = verdict(r, ["The off-diagonal entries (1,2),(2,1) should be lm and (1,3),(3,1) ln, "
                        "not l (only (2,3),(3,2) = mn are right)."])
    corr = I3 + 2 * ch * S1 + 2 * F2
    return res(vd, d, corrected=(r"\mathbf{R}_b^R = \mathbf{I} + 2\cos\frac{\theta}{2}" + sp.latex(S1)
                                 + "+ 2" + sp.latex(F2)),
               _verify=" ".join([must(28, "corrected vs (27)", corr, R27, ["lmn"]),
                                 must(28, "corrected vs line 1 of (27)", corr,
                                      I3 + st * WL + (1 - ct) * WL**2, ["lmn"])]))


def e29():
    return res("definition", "Defines q from the axis (l, m, n) and the angle theta. Checked: "
               + must(29, "q0^2+q1^2+q2^2+q3^2 = 1 (the line after (29))", Q29.dot(Q29), 1, ["lmn"]))


def e30():
    one = sp.Matrix([1, 0, 0, 0])
    return res("definition", "Q written as cos(theta/2) + w sin(theta/2). Checked: " + " ".join([
        must(30, "components of Q = cos(theta/2) 1 + sin(theta/2) (0, w)", Q29,
             ch * one + sh * pure(LMN)),
        must(30, "Q (x) Q* = 1 (unit quaternion)", quat_mul(Q29, quat_conj(Q29)), one, ["lmn"])]))


Q_SQ2 = {q[0]: sp.sqrt(2) / 2, q[1]: sp.sqrt(2) / 2, q[2]: 0, q[3]: 0}


def _dcm_audit(eq):
    S = seed_dcm()
    pt29 = {l: 1, m: 0, n: 0, t: sp.pi / 2}
    r = [check(eq, "as written vs the DCM of q (x) v (x) q* (Hamilton)", S, RQ, ["q"], Q_SQ2),
         check(eq, "as written with (29) vs Rodrigues (27)", S.xreplace(SUB29), R27, ["lmn"], pt29)]
    det = sp.simplify(S.xreplace(Q_SQ2).det())
    vd, d = verdict(r, [f"At that q (90 deg about x) the matrix as written has det = {det}: "
                        "a reflection, not a rotation. Entry (2,3) must be 2(q2 q3 - q0 q1)."])
    F = fixed_dcm()
    return res(vd, d, corrected=r"\mathbf{R}_b^R = " + sp.latex(F) if eq == 31 else
               r"\mathbf{C}_b^n = " + sp.latex(F),
               _verify=" ".join([must(eq, "corrected = DCM of q (x) v (x) q* (no constraint needed)", F, RQ),
                                 must(eq, "corrected with (29) = (27)", F.xreplace(SUB29), R27, ["lmn"])]))


def e31():
    return _dcm_audit(31)


def e32():
    a0, av, b0, bv = p4[0], p4[1:, 0], r4[0], r4[1:, 0]
    vecform = sp.Matrix([a0 * b0 - av.dot(bv)]).col_join(a0 * bv + b0 * av + av.cross(bv))
    p0, p1, p2, p3 = p4
    L = sp.Matrix([[p0, -p1, -p2, -p3], [p1, p0, -p3, p2], [p2, p3, p0, -p1], [p3, -p2, p1, p0]])
    H = quat_mul(p4, r4)
    return res(*verdict([check(32, "vector form vs Hamilton product (sympy.Quaternion)", vecform, H),
                         check(32, "matrix form vs Hamilton product", L * r4, H)],
                        ["(q_{i1} read as component i of q_1.)"]))


def e33():
    sw = quat_mul(quat_mul(Q29, pure(v)), quat_conj(Q29))
    r = [check(33, "scalar part of Q (x) r_b (x) Q* = 0", sw[0], 0),
         check(33, "vector part = R r_b with R from (27)", sw[1:, 0], R27 * v, ["lmn"]),
         check(33, "vector part = corrected (31) R(Q) r_b", sw[1:, 0], fixed_dcm().xreplace(SUB29) * v)]
    return res(*verdict(r, ["(r_b is written v here.)"]))


def q_seq(seq, angles):
    out = sp.Matrix([1, 0, 0, 0])
    for ax, ang in zip(seq, angles):
        out = quat_mul(out, axis_quat(ax, ang))
    return out


def R_seq(seq, angles):
    R = I3
    for ax, ang in zip(seq, angles):
        R = R * elementary_rotation(ax, ang)
    return R


def _euler34(qq, atan):
    q0, q1, q2, q3 = qq
    return (atan(2 * (q0 * q1 + q2 * q3), q0**2 - q1**2 - q2**2 + q3**2),
            math.asin(2 * (q0 * q2 - q1 * q3)),
            atan(2 * (q0 * q3 + q1 * q2), q0**2 + q1**2 - q2**2 - q3**2))


def _num_zyx(angles):
    qq = q_seq("zyx", [sp.Float(x, 30) for x in angles[::-1]])
    return [float(x) for x in qq]


def e34():
    qz = q_seq("zyx", (psi, t, phi))
    q0, q1, q2, q3 = qz
    Rz = R_seq("zyx", (psi, t, phi))
    parts = [(2 * (q0 * q1 + q2 * q3), ct * sp.sin(phi), Rz[2, 1], "roll numerator"),
             (q0**2 - q1**2 - q2**2 + q3**2, ct * sp.cos(phi), Rz[2, 2], "roll denominator"),
             (2 * (q0 * q2 - q1 * q3), st, -Rz[2, 0], "arcsin argument"),
             (2 * (q0 * q3 + q1 * q2), ct * sp.sin(psi), Rz[1, 0], "yaw numerator"),
             (q0**2 + q1**2 - q2**2 - q3**2, ct * sp.cos(psi), Rz[0, 0], "yaw denominator")]
    for e, want, entry, name in parts:
        must(34, f"{name} at q = qz(psi) qy(theta) qx(phi)", e, want)
        must(34, f"{name} = its entry of Rz(psi) Ry(theta) Rx(phi)", entry, want)
    d = ["At q = qz(psi) (x) qy(theta) (x) qx(phi) (so3.axis_quat, Hamilton) the two numerators, two "
         "denominators and the arcsin argument reduce (modulo the half-angle relations) to "
         "cos(theta)sin(phi), cos(theta)cos(phi), sin(theta), cos(theta)sin(psi), cos(theta)cos(psi), "
         "which are the entries R32, R33, -R31, R21, R11 of Rz(psi) Ry(theta) Rx(phi) (expanded).",
         must(34, "DCM of that q = Rz(psi) Ry(theta) Rx(phi)", RQ.xreplace(dict(zip(q, qz))), Rz)]
    ang = (2.5, 0.3, -2.0)                          # roll, pitch, yaw
    qn = _num_zyx(ang)
    seed = _euler34(qn, lambda y, x: math.atan(y / x))
    fix = _euler34(qn, math.atan2)
    R = lambda e: np.array(R_seq("zyx", [sp.Float(x) for x in e[::-1]]).evalf(), dtype=float)
    dist = np.abs(R(seed) - R(ang)).max()
    grid = [(r_, p_, y_) for r_ in np.linspace(-3.0, 3.0, 7) for p_ in (-1.2, 0.0, 1.2)
            for y_ in np.linspace(-3.0, 3.0, 7)]
    worst = max(max(abs(a_ - b_) for a_, b_ in zip(_euler34(_num_zyx(g), math.atan2), g)) for g in grid)
    if not (dist > 0.1 and worst < 1e-12):
        raise AuditError("eq. (34): numeric check")
    f6 = lambda xs: "(" + ", ".join(f"{x:.6f}" for x in xs) + ")"
    d.append(f"So (34) inverts the intrinsic z-y-x sequence R = Rz(psi) Ry(theta) Rx(phi): numerator "
             "and denominator are cos(theta) (sin, cos) of the angle, so arctan(num/den) = angle only "
             "when den > 0, i.e. |roll| < pi/2 resp. |yaw| < pi/2 (with |pitch| < pi/2). "
             f"Counterexample: (roll, pitch, yaw) = {f6(ang)}, q = {f6(qn)}; (34) as written gives "
             f"{f6(seed)}, whose DCM differs from the true one by {dist:.6f} (max entry); "
             f"atan2 gives {f6(fix)}.")
    return res("fails", " ".join(d),
               corrected=r"\begin{bmatrix}\phi\\\theta\\\psi\end{bmatrix} = \begin{bmatrix}"
               r"\operatorname{atan2}\left(2(q_0q_1+q_2q_3),\ q_0^2-q_1^2-q_2^2+q_3^2\right)\\"
               r"\arcsin[2(q_0q_2-q_1q_3)]\\"
               r"\operatorname{atan2}\left(2(q_0q_3+q_1q_2),\ q_0^2+q_1^2-q_2^2-q_3^2\right)\end{bmatrix}",
               _verify=("atan2 form: with den = cos(theta) cos(angle), num = cos(theta) sin(angle) "
                        "(verified above) and cos(theta) > 0, atan2(num, den) = angle on (-pi, pi]; "
                        f"numerically the atan2 form recovers all {len(grid)} grid triples (roll, yaw "
                        f"in [-3, 3], pitch in {{-1.2, 0, 1.2}}) to < 1e-12."))


# --------------------------------------------------------------------------
# IV. summary (35)-(37)
# --------------------------------------------------------------------------
SEQS = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz")


def seed35():
    c, s = sp.cos, sp.sin
    th, g, y = t, gam, psi
    return sp.Matrix([
        [c(g) * c(y) - s(th) * s(g) * s(y), -c(th) * s(y), s(g) * c(y) + s(th) * c(g) * s(y)],
        [c(g) * s(y) + s(th) * s(g) * c(y), c(th) * c(y), s(g) * s(y) - s(th) * c(g) * c(y)],
        [-c(th) * s(g), s(th), c(th) * c(g)]])


def e35():
    S = seed35()
    names = {t: "theta", gam: "gamma", psi: "psi"}
    role = {t: "pitch", gam: "roll", psi: "yaw"}
    pt = {t: sp.Rational(3, 10), gam: sp.Rational(-7, 10), psi: sp.Rational(11, 10)}
    Sn = S.xreplace(pt).evalf(30)
    hits = [(seq, perm) for seq in SEQS for perm in permutations((t, gam, psi))
            if max(abs(e) for e in (R_seq(seq, [pt[x] for x in perm]).evalf(30) - Sn)) < 1e-25]
    if len(hits) != 1:
        raise AuditError(f"eq. (35): expected one matching sequence, got {hits}")
    seq, perm = hits[0]
    ok, d = check(35, f"(35) vs R{seq[0]}({names[perm[0]]}) R{seq[1]}({names[perm[1]]}) "
                  f"R{seq[2]}({names[perm[2]]}), all 9 entries", S, R_seq(seq, perm))
    return res("holds" if ok else "fails",
               f"Numerical screen of all 12 intrinsic sequences x 6 angle orders at {fmt_point(pt)}: "
               f"only {seq} with angles ({', '.join(names[x] for x in perm)}) matches. Then exactly: "
               + d + " So C_b^n = " + " ".join(f"R{ax}({role[x]})" for ax, x in zip(seq, perm)) + ", intrinsic "
               f"{'-'.join(seq)}, with A = [theta (pitch), gamma (roll), psi (yaw)].")


def e36():
    r = _dcm_audit(36)
    Q = q_seq("zxy", (psi, t, gam))
    same = SEED[31].split("=", 1)[1].replace(" ", "") == SEED[36].split("=", 1)[1].replace(" ", "")
    if not same:
        raise AuditError("eq. (36): transcription differs from (31)")
    extra = " ".join(["The matrix of (36) is, character for character, that of (31).",
                      must(36, "corrected (36) at q = qz(psi) qx(theta) qy(gamma) equals (35)",
                           fixed_dcm().xreplace(dict(zip(q, Q))), seed35())])
    r["detail"] += " " + extra
    return r


def e37():
    Phi = phi * u
    rod_u = I3 + skew(u) * sp.sin(phi) + skew(u)**2 * (1 - sp.cos(phi))
    first = I3 + sp.sin(phi) / phi * skew(Phi) + (1 - sp.cos(phi)) / phi**2 * skew(Phi)**2
    qu = sp.Matrix([sp.cos(phi / 2)]).col_join(u * sp.sin(phi / 2))
    r = [check(37, "middle (theta -> phi, [phi]x -> [Phi]x) = right side", first, rod_u),
         check(37, "C_b^n (corrected (36) at q = cos(phi/2) + u sin(phi/2)) = right side",
               fixed_dcm().xreplace(dict(zip(q, qu))), rod_u, ["u"])]
    lit = I3 + sp.sin(t) / t * skew(Phi) + (1 - sp.cos(t)) / t**2 * skew(Phi)**2
    pt = {u[0]: 0, u[1]: 0, u[2]: 1, phi: sp.pi / 2, t: sp.pi / 3}
    bad = check(37, "literal reading with theta = pitch of A", lit, rod_u, ["u"], pt)
    if bad[0]:
        raise AuditError("eq. (37): literal reading unexpectedly holds")
    return res(*verdict(r, ["Reading: the seed reuses symbols; in the middle expression theta is the "
                            "rotation angle and [phi]x the skew matrix of the rotation vector "
                            "(section II notation), i.e. theta = phi = |Phi|, [phi]x = [Phi]x = phi [u]x "
                            "(phi != 0). With theta taken as the pitch of A the middle expression is "
                            "different: " + bad[1]]))


# --------------------------------------------------------------------------
# V. appendix (38)-(43)
# --------------------------------------------------------------------------
def e38():
    bh = b / nb
    a1 = a.dot(b) / nb * b / nb
    r = [check(38, "(a.b)/|b| b/|b| = (a.b^)b^", a1, a.dot(bh) * bh),
         check(38, "a - a_1 is orthogonal to b", (a - a1).dot(b), 0, ["nb"])]
    return res(*verdict(r, ["(a_1 = a.b^ is the scalar projection.)"]))


def e39():
    c = a.cross(b)
    return res("definition", "Geometric definition of a x b. Checked against the component "
               "form (40): " + " ".join([
                   must(39, "|a x b|^2 = |a|^2|b|^2 - (a.b)^2 = |a|^2|b|^2 sin^2(theta) (Lagrange)",
                        c.dot(c), a.dot(a) * b.dot(b) - a.dot(b)**2),
                   must(39, "(a x b).a = 0", c.dot(a), 0), must(39, "(a x b).b = 0", c.dot(b), 0),
                   must(39, "det[a, b, a x b] = |a x b|^2 >= 0 (right-handed)",
                        sp.Matrix.hstack(a, b, c).det(), c.dot(c))]))


def e40():
    E = [I3[:, i] for i in range(3)]
    bil = sp.zeros(3, 1)
    for i in range(3):
        for j in range(3):
            for kk in range(3):
                bil += a[i] * b[j] * sp.LeviCivita(i, j, kk) * E[kk]
    comp = sp.Matrix([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])
    ei, ej, ek = sp.symbols("i j k")
    det = sp.expand(sp.Matrix([[ei, ej, ek], list(a), list(b)]).det())
    cof = sp.Matrix([det.coeff(x) for x in (ei, ej, ek)])
    r = [check(40, "bilinear expansion with i x j = k, j x k = i, k x i = j (anticommuting)", bil, comp),
         check(40, "component form = cofactor expansion of the determinant", comp, cof),
         check(40, "component form = sympy Matrix.cross", comp, a.cross(b))]
    return res(*verdict(r))


def e41():
    r = [check(41, "a x b = [a]x b", a.cross(b), skew(a) * b),
         check(41, "[a]x b = [b]x^T a", skew(a) * b, skew(b).T * a)]
    return res(*verdict(r))


def e42():
    r = [check(42, "k x v = k x (v_par + v_perp)", k.cross(v), k.cross(V_PAR + V_PERP)),
         check(42, "k x v_par = 0", k.cross(V_PAR), sp.zeros(3, 1)),
         check(42, "k x v = k x v_perp", k.cross(v), k.cross(V_PERP))]
    return res(*verdict(r))


def e43():
    return res(*verdict([check(43, "v_perp = -k x (k x v)", V_PERP, -k.cross(k.cross(v)), ["k"], PT_K)]))


# --------------------------------------------------------------------------
# table, driver, rendering
# --------------------------------------------------------------------------
TITLES = {
    1: "Rodrigues' rotation formula (vector form)", 2: "Rodrigues' formula (matrix form)",
    3: "Parallel/perpendicular decomposition", 4: "Parallel component", 5: "Perpendicular component",
    6: "Parallel component is invariant", 7: "Rotation of the perpendicular component",
    8: "Derivation of (1)", 9: "Derivation of (11)", 10: "Rodrigues, cos form", 11: "Rodrigues, cross form",
    12: "SO(3)", 13: "so(3)", 14: "Exponential map", 15: "Maclaurin series of exp",
    16: "Square of the skew matrix", 17: "Fourth power", 18: "Even powers", 19: "Third power",
    20: "Odd powers", 21: "Series summation to Rodrigues", 22: "Rodrigues in the rotation vector",
    23: "Rotation vector", 24: "DCM from rotation vector", 25: "Small-angle approximation",
    26: "Rotation matrix action", 27: "Half-angle Rodrigues", 28: "Half-angle DCM (expanded)",
    29: "Quaternion from axis-angle", 30: "Quaternion as scalar + vector", 31: "Quaternion DCM",
    32: "Quaternion product", 33: "Quaternion sandwich rotation", 34: "Euler angles from quaternion",
    35: "DCM from Euler angles (section IV)", 36: "Quaternion DCM (section IV)",
    37: "DCM from rotation vector (section IV)", 38: "Vector projection",
    39: "Cross product (geometric)", 40: "Cross product (components)", 41: "Cross product as matrix",
    42: "Cross product with the decomposition", 43: "Perpendicular component (appendix)",
}


def run_audit():
    """One dict per seed equation 1..43, in order (see module docstring)."""
    out = []
    for eq in range(1, 44):
        r = globals()[f"e{eq}"]()
        if r["verdict"] not in VERDICTS:
            raise AuditError(f"eq. ({eq}): bad verdict {r['verdict']}")
        if r["verdict"] == "fails" and "corrected" not in r:
            raise AuditError(f"eq. ({eq}): fails without a corrected form")
        detail = r["detail"]
        if "_verify" in r:
            detail += " Corrected form verified: " + r.pop("_verify")
        entry = {"equation": eq, "verdict": r["verdict"], "title": TITLES[eq],
                 "as_written": SEED[eq], "detail": detail}
        for key in ("corrected", "error_term"):
            if key in r:
                entry[key] = r[key]
        out.append(entry)
    return out


INTRO = r"""# Audit of the seed equations (1)-(43)

Generated by `derive/audit.py` (do not edit by hand). Every numbered equation of
the seed document *Summary of Attitude Transformation* is checked **as written**
by a SymPy computation: the difference of the two sides is expanded and its
numerator reduced to a Groebner-basis normal form modulo the side conditions
that apply ($|\mathbf{k}| = 1$, $l^2+m^2+n^2 = 1$, $|\mathbf{q}| = 1$,
$\theta^2 = |\phi|^2$, and $\cos^2 + \sin^2 = 1$ plus the double-angle formulas
after replacing $\sin$, $\cos$ by symbols), so each check is a decidable ideal
membership test. Verdicts:

* **holds** - every equality reduces to $0$;
* **fails** - some equality does not reduce to $0$ *and* a concrete test point
  gives unequal sides (the counterexample is quoted); a corrected form is given
  and verified the same way;
* **approximation** - a truncation; the leading error term is derived with
  `sympy.series`;
* **definition** - introduces notation; whatever can be checked about it is.

Conventions used: Hamilton quaternions, scalar first $\mathbf{q} = [q_0, q_1, q_2, q_3]$;
active rotations $\mathbf{R} = \mathbf{C}_b^n$ (body $\to$ reference, $\mathbf{v}_n = \mathbf{R}\mathbf{v}_b$),
$\mathbf{v}_{rot} = \mathbf{q} \otimes \mathbf{v} \otimes \mathbf{q}^*$; $\omega^\wedge = [\omega]_\times$.
The seed's double superscripts such as `\omega^\wedge^2` are bracketed
(${\omega^\wedge}^2$) so that the LaTeX renders; nothing else is changed.
In the plain-text checks `w^` stands for $\omega^\wedge$ and `[phi]x` for $[\phi]_\times$.
"""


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
