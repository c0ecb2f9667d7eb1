"""The C test of a configured library's Jacobian kernels (derive/ctest.py): the
reference is not the kernel's closed form but an mpmath central difference
(DPS digits, step 1e-30) of the base kernel's own mpmath evaluation at 400
digits (the mapped registry, every series switch at 1e-60: no truncation of our
own; d q / d dt at omega = 1e-300 is a change of 1e-330 in q), in the user's
storage:

* ambient inputs: the unit directions e_j (step 1e-30 max(1, |x|), |x| for
  any-scale inputs); inputs on a manifold (|q| = 1, unit axes, rotation
  matrices), whose ambient Jacobian depends on how the formula is extended off
  it, are compared along tangent curves only: (q + h d) / |q + h d| |q| with
  d orthogonal to q, (k + h u) / |k + h u| |k| with u = k x e_j, and
  N exp(h [e_j]x) for the stored matrix N read row-major (in SO(3) whatever
  the storage and DCM direction); J is applied to those directions.  The
  ambient J of a rotation matrix is the derivative of the own steps at N, so
  its entries are also compared one by one along the 9 unit directions (the
  smaller error counts: the tangent sums amplify the entries' rounding by up
  to sqrt(2), tests/test_jacobians.py);
* tangent Jacobians: the curves of the convention's error quaternion,
  q_true = q (x)_H [cos(h/2), sin(h/2) e_j] on the stored components
  (= exp(h e_j / 2) (x)_JPL q in the JPL algebra: the same attitude
  C_b^n exp(h [e_j]x)), written here from the definition, not from the
  library's quat_multiply;
* at a jump of the output (a rotation vector at pi, an angle at +-pi, a branch
  switch of the steps next to the input) the one-sided second-order difference
  on a side where it is smooth.

Metric: derive/jacobian_metrics.py, the one of tests/test_jacobians.py (per
output block relative to the block's scale, in eps, with the primal's
conditioning: gimbal lock, the geodesic angles, CONDITION, the slerp rules),
every Jacobian at the 4-eps goal (JM.bound: JM.GOAL but the measured misses,
JM.MISSES); where the kernel is NaN by design
(its own interpretation is NaN) the C result must be all NaN; within 1e-6 of
lock NaN entries are accepted.  Rows whose any-scale input is outside the
Jacobians' documented range (derive/jacobian.py) are not generated.
"""
import math

import mpmath
import numpy as np

from . import jacobian_metrics as JM
from . import kinds
from .evaluate import Interpreter
from .registry import Kind
from .scaling import FORMAT, square_range

DPS = 100
STEP = mpmath.mpf("1e-30")
N_RANDOM, N_EDGE = 3, 5
BOUND = JM.GOAL     # eps, every Jacobian (issue 12) but the measured misses (JM.bound)
mpf = mpmath.mpf


def bound(jk, precision):
    return JM.bound(jk.jacobian_of[0], precision)


def rows(reg, jk, precision, all_rows):
    """A few of the base kernel's C-test rows (random ones, a spread of the edge ones), inside
    the Jacobians' reliable range of any-scale inputs."""
    picked = all_rows[:N_RANDOM] + all_rows[N_RANDOM::2][:N_EDGE]
    lo, hi = square_range(precision)[0], 2.0 ** (2 * FORMAT[precision][2] / 3)
    return [xs for xs in picked if not any(
        reg[jk.jacobian_of[0]].domain.any_scale(a.name) and not lo <= sum(v * v for v in x) <= hi
        for a, x in zip(jk.inputs, xs))]


class Reference:
    """Reference rows of the Jacobian kernels of one registry and precision."""

    def __init__(self, reg, precision, conv):
        small = {n: 1e-60 for n in reg.thresholds() if n.endswith("_small")}
        self.reg, self.precision, self.conv = reg, precision, conv
        # 400 digits: a derivative of 1e-300 (omega = 1e-300) must survive the difference of O(1) values
        self.ip = Interpreter(reg, precision, 400, thresholds=small)
        self.own = Interpreter(reg, precision, 40)

    def base_values(self, base, xs):
        args = [x if a.shape else x[0] for a, x in zip(base.inputs, xs)]
        out = self.ip.run(base.name, *args)
        return [v for a in base.outputs for v in out[a.name]]

    def __call__(self, jk, xs):
        """{"J": the reference of J D (m x d, row-major), "dirs": D's d columns, "blocks", "lock"}."""
        base = self.reg[jk.jacobian_of[0]]
        i = [a.name for a in base.inputs].index(jk.jacobian_of[1])
        arg, m = base.inputs[i], sum(a.size for a in base.outputs)
        with mpmath.workdps(DPS):
            mp = [[mpf(v) for v in x] for x in xs]
            y0 = self.base_values(base, mp)
            lock, cone = JM.lock(base, mp, y0)
            out = {"blocks": [a.size for a in base.outputs], "lock": lock, "cone": cone, "row": xs}
            if (base.nan_at or jk.nan_at) and _is_nan(self.own.run(jk.name, *[
                    x if a.shape else x[0] for a, x in zip(jk.inputs, xs)])):
                return {**out, "J": [mpmath.nan] * m * arg.size, "dirs": None}
            curves = _curves(base, arg, mp[i], jk.jacobian_of[2] == "tangent", self.conv)
            cols = self._columns(base, curves, mp, i, y0)
            if arg.kind is Kind.ROTATION:   # J's own entries too: d out / d N_k of the own steps at N
                out["ambient"] = self._columns(base, _ambient(mp[i], STEP), mp, i, y0)
        J = [cols[j][r] for r in range(m) for j in range(len(curves))]
        return {**out, "J": J, "dirs": [d for d, _, _ in curves]}

    def _columns(self, base, curves, mp, i, y0):
        cols = []
        for _, curve, step in curves:
            f = lambda h, curve=curve: self.base_values(base, [curve(h) if j == i else x for j, x in enumerate(mp)])
            cols.append(_derivative(f, y0, step))
        return cols


def _is_nan(out):
    return any(mpmath.isnan(v) for vs in out.values() for v in vs)


def _qmul(p, q):
    w1, x1, y1, z1 = p
    w2, x2, y2, z2 = q
    return [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]


def _rodrigues(j, h):
    R = mpmath.eye(3)
    a, b = (j + 1) % 3, (j + 2) % 3
    c, s = mpmath.cos(h), mpmath.sin(h)
    R[a, a], R[a, b], R[b, a], R[b, b] = c, -s, s, c
    return R


def _skew(e):
    return mpmath.matrix([[0, -e[2], e[1]], [e[2], 0, -e[0]], [-e[1], e[0], 0]])


def _flat(M):
    return [M[r, c] for r in range(3) for c in range(3)]


def _curves(base, arg, x, tangent, conv):
    """[(direction, curve(h), step)] in the user's storage."""
    if tangent:
        order = conv.quaternion_order
        comp = [x[order.index(c)] for c in "wxyz"]
        stored = lambda c: [c["wxyz".index(ch)] for ch in order]
        return [(None, lambda h, j=j: stored(_qmul(comp, [mpmath.cos(h / 2)] + [mpmath.sin(h / 2) * (i == j)
                                                                               for i in range(3)])), STEP)
                for j in range(3)]
    dom = base.domain
    if arg.kind is Kind.ROTATION:
        N = mpmath.matrix([x[0:3], x[3:6], x[6:9]])
        return [(_flat(N * _skew([int(i == j) for i in range(3)])), lambda h, j=j: _flat(N * _rodrigues(j, h)), STEP)
                for j in range(3)]
    norm = mpmath.sqrt(sum(v * v for v in x)) if arg.shape else abs(x[0])
    if arg.name in dom.unit_names and arg.kind in (Kind.UNIT_QUAT, Kind.QUAT, Kind.AXIS):
        if arg.kind is Kind.AXIS:
            dirs = [_cross(x, [int(i == j) for i in range(3)]) for j in range(3)]
        else:
            dirs = _orthogonal(x)
        dirs = [d for d in dirs if mpmath.sqrt(sum(v * v for v in d)) >= mpf("1e-3")]
        return [(d, lambda h, d=d: _renorm([a + h * b for a, b in zip(x, d)], norm), STEP) for d in dirs]
    return _ambient(x, STEP * (norm if dom.any_scale(arg.name) else max(norm, 1)))


def _ambient(x, step):
    """The unit directions e_j of R^n."""
    return [([mpf(int(i == j)) for i in range(len(x))], lambda h, j=j: [v + h * (i == j) for i, v in enumerate(x)], step)
            for j in range(len(x))]


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _renorm(v, norm):
    n = mpmath.sqrt(sum(a * a for a in v))
    return [a * norm / n for a in v]


def _orthogonal(q):
    """Three orthonormal directions orthogonal to q (Gram-Schmidt of the unit vectors)."""
    basis = [q]
    for j in sorted(range(4), key=lambda j: abs(q[j])):
        e = [mpf(int(i == j)) for i in range(4)]
        for b in basis:
            c = sum(u * w for u, w in zip(e, b)) / sum(w * w for w in b)
            e = [u - c * w for u, w in zip(e, b)]
        basis.append(e)
        if len(basis) == 4:
            break
    return [[u / mpmath.sqrt(sum(w * w for w in e)) for u in e] for e in basis[1:]]


def _smooth(d1, d2, c):
    """Successive differences of a smooth function agree to O(h^2); across a branch switch of
    the base kernel's steps (the arms differ by the input's rounding off SO(3)) they do not."""
    return abs(d1 - d2) <= mpf("1e-6") * (abs(d1) + abs(d2)) or abs(d1 - d2) <= mpf("1e-28") * abs(c)


def _derivative(f, y0, step):
    """d/dh f(h) at 0 per component: central, or where f jumps next to 0 the one-sided
    second-order difference on a side where it is smooth (else without the jump beyond 1e-12)."""
    yp, ym = f(step), f(-step)
    far, out, more = mpf("1e-12"), [], {}

    def at(s):
        if s not in more:
            more[s] = f(2 * s * step)
        return more[s]
    for i, (a, b, c) in enumerate(zip(yp, ym, y0)):
        up, down = abs(a - c) > far, abs(b - c) > far
        if not up and not down and _smooth(a - c, c - b, c):
            out.append((a - b) / (2 * step))
            continue
        sides = [s for s in ((1, -1) if abs(a - c) <= abs(b - c) else (-1, 1))
                 if _smooth(at(s)[i] - (a if s > 0 else b), (a if s > 0 else b) - c, c)]
        if not sides and not up and not down:
            out.append((a - b) / (2 * step))
            continue
        s = sides[0] if sides else (-1 if up else 1)
        out.append(s * (-3 * c + 4 * (b if s < 0 else a) - at(s)[i]) / (2 * step))
    return out


def error(jk, got, ref, precision):
    """Error (eps, derive/jacobian_metrics) of one C row of J against its reference; inf when C
    is NaN where the reference is not, or finite where the kernel is NaN by design."""
    nan = [math.isnan(g) for g in got]
    if any(nan) and ref["lock"] is not None and ref["lock"] < 1e-6:
        return 0.0                                  # NaN by design within reach of gimbal lock
    if ref["dirs"] is None:
        return 0.0 if all(nan) else math.inf
    if any(nan) or not all(math.isfinite(g) for g in got):
        return math.inf
    d = len(ref["dirs"])
    cols = [ref["J"][j::d] for j in range(d)]
    base = jk.jacobian_of[0]
    err = JM.error(got, ref["dirs"], cols, kinds.EPS[precision], ref["blocks"], JM.floor(base))
    if ref.get("ambient"):                          # a rotation-matrix input: J's entries (JM.error)
        n = len(ref["ambient"])
        eye = [[int(i == j) for i in range(n)] for j in range(n)]
        err = min(err, JM.error(got, eye, ref["ambient"], kinds.EPS[precision], ref["blocks"], JM.floor(base)))
    return JM.judged(base, err, ref["row"], ref["lock"], ref["cone"])
