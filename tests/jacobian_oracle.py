"""An independent reference for the Jacobian kernels of a `python -m derive --config`
library: mpmath central differences of tests/convention_oracle.py's expected
outputs (closed forms, the convention applied by the test), in the stored layout.

* ambient NAME_jacobian[_ARG]: d stored output / d stored input; inputs on a
  manifold (unit quaternions, rotation matrices, unit axes), whose ambient
  Jacobian depends on the formula's extension off it, along tangent curves
  only (q + h d renormalised with d orthogonal to q, N exp(h [e_j]x) for the
  stored 3 x 3 matrix N, k + h (k x e_j) renormalised), J applied to d;
* tangent NAME_tangent_jacobian[_q]: d/dh of NAME(q_true) with the error
  quaternion of the configured algebra, applied here: Hamilton q_true = q (x)
  dq (Sola), JPL q_true = dq (x)_JPL q (Trawny & Roumeliotis, the MSCKF form),
  dq = [cos(h/2), sin(h/2) e_j] stored in the configured order and multiplied
  with the oracle's own product of that algebra.
Names are read from the header: a Jacobian of BASE with inputs a, b is
BASE_jacobian_a (BASE_jacobian for one input), BASE_tangent_jacobian[_q]."""
import math

import mpmath
import numpy as np

from convention_oracle import SIGNATURES
from derive import jacobian_metrics as JM

mpf = mpmath.mpf
STEP = mpf("1e-20")


def jacobians_of(protos):
    """{Jacobian name: (base, input index, tangent)} of the functions in a header's prototypes."""
    out = {}
    for base, args in protos.items():
        if base not in SIGNATURES:
            continue
        ins = [a for a, _, is_out in args if not is_out]
        for i, a in enumerate(ins):
            name = f"{base}_jacobian" if len(ins) == 1 else f"{base}_jacobian_{a}"
            if name in protos and name not in SIGNATURES:
                out[name] = (base, i, False)
        name = f"{base}_tangent_jacobian" + ("" if len(ins) == 1 else "_q")
        if name in protos:
            out[name] = (base, 0, True)
    return out


def _unit(v, norm):
    n = mpmath.sqrt(sum(c * c for c in v))
    return [c * norm / n for c in v]


def _orthogonal(q):
    basis = [q]
    for j in sorted(range(4), key=lambda j: abs(q[j]))[:3]:
        e = [mpf(int(i == j)) for i in range(4)]
        for b in basis:
            c = sum(u * w for u, w in zip(e, b)) / sum(w * w for w in b)
            e = [u - c * w for u, w in zip(e, b)]
        basis.append(e)
    return basis[1:]


def _skew(e):
    return mpmath.matrix([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])


def _exp(j, h):
    R, a, b = mpmath.eye(3), (j + 1) % 3, (j + 2) % 3
    R[a, a], R[a, b], R[b, a], R[b, b] = mpmath.cos(h), -mpmath.sin(h), mpmath.sin(h), mpmath.cos(h)
    return R


def _flat(M):
    return [M[r, c] for r in range(3) for c in range(3)]


def curves(conv, kind, x, tangent):
    """[(direction or None, curve(h), step)] of one stored input x (mpf list)."""
    if tangent:
        def curve(h, j):
            dq = conv.quat_out([mpmath.cos(h / 2)] + [mpmath.sin(h / 2) * (i == j) for i in range(3)])
            q, d = conv.quat_in(x), conv.quat_in(dq)
            # the error quaternion of the algebra, in its own product (convention_oracle.product)
            return conv.quat_out(conv.product(d, q) if conv.jpl else conv.product(q, d))
        return [(None, lambda h, j=j: curve(h, j), STEP) for j in range(3)]
    norm = mpmath.sqrt(sum(c * c for c in x))
    if kind == "quat":
        return [(d, lambda h, d=d: _unit([a + h * b for a, b in zip(x, d)], norm), STEP) for d in _orthogonal(x)]
    if kind == "dcm":
        N = mpmath.matrix([x[0:3], x[3:6], x[6:9]])
        return [(_flat(N * _skew([int(i == j) for i in range(3)])), lambda h, j=j: _flat(N * _exp(j, h)), STEP)
                for j in range(3)]
    if kind == "axis":
        out = []
        for j in range(3):
            e = [int(i == j) for i in range(3)]
            u = [x[1] * e[2] - x[2] * e[1], x[2] * e[0] - x[0] * e[2], x[0] * e[1] - x[1] * e[0]]
            if mpmath.sqrt(sum(c * c for c in u)) > mpf("1e-3"):
                out.append((u, lambda h, u=u: _unit([a + h * b for a, b in zip(x, u)], norm), STEP))
        return out
    step = STEP * max(norm, 1)
    return [([mpf(int(i == j)) for i in range(len(x))], lambda h, j=j: [c + h * (i == j) for i, c in enumerate(x)],
             step) for j in range(len(x))]


def _derivative(f, y0, step):
    """Central difference, one-sided (second order) where the output jumps."""
    yp, ym = f(step), f(-step)
    out, more = [], {}
    for i, (a, b, c) in enumerate(zip(yp, ym, y0)):
        up, down = abs(a - c) > 1e-12, abs(b - c) > 1e-12
        if not up and not down:
            out.append((a - b) / (2 * step))
            continue
        s = -1 if up else 1
        more.setdefault(s, f(2 * s * step))
        out.append(s * (-3 * c + 4 * (b if s < 0 else a) - more[s][i]) / (2 * step))
    return out


def reference(conv, base, index, tangent, row, align=None):
    """(directions, columns d out / d direction) at the stored input row (floats)."""
    ins, out_kind = SIGNATURES[base]
    with mpmath.workdps(60):
        mp = [[mpf(float(c)) for c in np.ravel(x)] for x in row]

        def f(xs):
            y = conv.expected(base, *[x if k != "scalar" else x[0] for k, x in zip(ins, xs)], exact=True)
            if out_kind == "quat" and sum(a * b for a, b in zip(y, ref_sign)) < 0:    # q and -q
                y = [-c for c in y]
            return y
        ref_sign = [mpf(float(c)) for c in align] if align is not None and out_kind == "quat" else None
        if ref_sign is None:
            ref_sign = conv.expected(base, *[x if k != "scalar" else x[0] for k, x in zip(ins, mp)], exact=True)
        y0 = f(mp)
        dirs, cols = [], []
        for d, curve, step in curves(conv, ins[index], mp[index], tangent):
            at = lambda h, curve=curve: f([curve(h) if j == index else x for j, x in enumerate(mp)])
            dirs.append(d)
            cols.append(_derivative(at, y0, step))
        return dirs, cols


def error(got, dirs, cols, eps, base=None, row=None):
    """Error (eps) of the flat row-major C result J against the columns (derive/jacobian_metrics:
    relative to the output's scale, with the conditioning of `base` at the stored `row`)."""
    if not all(math.isfinite(g) for g in got):
        return math.inf
    err = JM.error(got, dirs, cols, eps, floor=JM.floor(base))
    return err if base is None else JM.judged(base, err, row)
