"""The error metric per output Kind (in eps of the precision), for derive/kinds.py:
quaternions of a rotation up to sign; rotation vectors relative to |phi| with
the antipode at pi; Euler angles as the rotation they describe (plus their
documented ranges: out_of_range); angles absolute below 1 rad; matrices and
vectors relative to their largest entry.  `error` is one result in mpmath; `Reference` the same for many
rows at once in float64 hi + lo pairs."""
import mpmath
import numpy as np

from .euler import is_proper
from .registry import Kind

EPS = {"f64": 2.0 ** -52, "f32": 2.0 ** -23}


# ---------------------------------------------------------------- error metrics (mpmath)
def mp_rotation(axis, a):
    c, s = mpmath.cos(a), mpmath.sin(a)
    i = "xyz".index(axis)
    j, l = (i + 1) % 3, (i + 2) % 3
    R = mpmath.eye(3)
    R[j, j], R[l, j], R[j, l], R[l, l] = c, s, -s, c
    return R


def mp_euler_dcm(seq, a):
    """R_a1(a[0]) R_a2(a[1]) R_a3(a[2]) at the working precision (angles in sequence order)."""
    return mp_rotation(seq[0], a[0]) * mp_rotation(seq[1], a[1]) * mp_rotation(seq[2], a[2])


def sequence_order(arg, stored):
    """Angles of an EULER argument, from its storage order to sequence order."""
    out = [None] * 3
    for i, pos in enumerate(arg.storage):
        out[pos] = stored[i]
    return out


def _scaled(diff, ref):
    scale = max(abs(r) for r in ref)
    if scale == 0:
        return mpmath.mpf(0) if max(diff) == 0 else mpmath.inf
    return max(diff) / scale


def error(arg, got, ref, precision, dps=50):
    """Error in eps of `precision` of the flat output `got` (floats) against the
    flat reference `ref` (mpmath numbers) for an output argument `arg`."""
    with mpmath.workdps(dps):
        y, r = [mpmath.mpf(float(v)) for v in got], [mpmath.mpf(v) for v in ref]
        if not all(mpmath.isfinite(v) for v in y):
            return float("inf")
        d = [abs(a - b) for a, b in zip(y, r)]
        if arg.kind is Kind.UNIT_QUAT:                 # q and -q: the same rotation
            d = min(d, [abs(a + b) for a, b in zip(y, r)], key=max)
            err = max(d) / max(1, max(abs(v) for v in r))
        elif arg.kind in (Kind.ROTATION, Kind.ANGLE):   # angles: absolute below 1 rad
            err = max(d) / max(1, max(abs(v) for v in r))
        elif arg.kind is Kind.ROTVEC:
            err = _rotvec_error(y, r, d)
        elif arg.kind is Kind.EULER:                   # as the rotation they describe
            seq = arg.sequence
            Ry, Rr = mp_euler_dcm(seq, sequence_order(arg, y)), mp_euler_dcm(seq, sequence_order(arg, r))
            err = max(abs(Ry[i, j] - Rr[i, j]) for i in range(3) for j in range(3))
        else:                                          # matrices, vectors: relative to scale
            err = _scaled(d, r)
        return float(err / EPS[precision])


def _rotvec_error(y, r, d):
    """Relative to |phi|; at |phi| = pi, phi and -phi are the same rotation."""
    n = mpmath.sqrt(sum(v * v for v in r))
    if n == 0:
        return mpmath.mpf(0) if max(d) == 0 else mpmath.inf
    if n > mpmath.pi - mpmath.mpf("1e-6"):
        alt = [-v * (2 * mpmath.pi - n) / n for v in r]
        d = min(d, [abs(a - b) for a, b in zip(y, alt)], key=max)
    return max(d) / n


def out_of_range(arg, got, precision, slack=4):
    """None, or why `got` breaks the documented range of its kind (|phi| <= pi;
    first/third angle in (-pi, pi], middle in [0, pi] or [-pi/2, pi/2]), with
    `slack` eps of rounding allowed at the ends."""
    tol = slack * EPS[precision]
    y = np.asarray(got, float)
    if arg.kind is Kind.ROTVEC and np.linalg.norm(y) > np.pi * (1 + tol):
        return f"|{arg.name}| = {np.linalg.norm(y)!r} > pi"
    if arg.kind is Kind.EULER:
        a = sequence_order(arg, list(y))
        lo, hi = (0.0, np.pi) if is_proper(arg.sequence) else (-np.pi / 2, np.pi / 2)
        if not (lo - tol <= a[1] <= hi + tol and all(-np.pi - tol < a[i] <= np.pi + tol for i in (0, 2))):
            return f"{arg.name} = {y.tolist()} outside the documented ranges"
    return None


# ---------------------------------------------------------------- the same metrics, vectorised
class Reference:
    """Reference rows of one output argument kept as float64 pairs hi + lo (the
    error of a result is then (got - hi) - lo, accurate to a fraction of an
    eps), plus the antipode of rotation vectors near pi.  Euler angles: the
    rotation difference R(got) - R(ref), linearised where the angles differ
    by less than sqrt(eps) / 10 (second-order term < 0.01 eps), else in mpmath."""

    def __init__(self, arg, rows, dps=50):
        self.arg, self.rows = arg, rows
        with mpmath.workdps(dps):
            self.hi, self.lo = _split(rows)
            if arg.kind is Kind.ROTVEC:
                self.alt = _split([_antipode(r) for r in rows])

    def errors(self, got, precision):
        """(N,) errors in eps of `precision` of the (N, m) results `got`."""
        got = np.asarray(got, float).reshape(len(self.hi), -1)
        kind, hi = self.arg.kind, self.hi
        d = np.abs((got - hi) - self.lo)
        with np.errstate(invalid="ignore", over="ignore"):
            if kind is Kind.EULER:
                return self._euler_errors(got, (got - hi) - self.lo, precision)
            d = d.max(axis=1)
            if kind is Kind.UNIT_QUAT:
                d = np.minimum(d, np.abs((got + hi) + self.lo).max(axis=1))
            if kind is Kind.ROTVEC:
                d = np.minimum(d, np.abs((got - self.alt[0]) - self.alt[1]).max(axis=1))
                scale = row_norms(hi)
            elif kind in (Kind.UNIT_QUAT, Kind.ROTATION, Kind.ANGLE):
                scale = np.maximum(1.0, np.abs(hi).max(axis=1))
            else:
                scale = np.abs(hi).max(axis=1)
            err = np.where(d == 0, 0.0, d / np.where(scale > 0, scale, 0.0)) / EPS[precision]
        return np.where(np.isfinite(got).all(axis=1), err, np.inf)

    def _euler_errors(self, got, delta, precision):
        arg = self.arg
        near = np.abs(delta).max(axis=1) <= np.sqrt(EPS[precision]) / 10
        seq_of = lambda a: np.stack(sequence_order(arg, list(a.T)), axis=1)
        a, da = seq_of(self.hi[near]), seq_of(delta[near])
        Rs = [_elementary(ax, a[:, i]) for i, ax in enumerate(arg.sequence)]
        dR = 0
        for i, ax in enumerate(arg.sequence):      # dR/da_i = R1 .. R_i [e_i]x .. R3
            f = [R if j != i else R @ GENERATORS[ax] for j, R in enumerate(Rs)]
            dR = dR + (f[0] @ f[1] @ f[2]) * da[:, i, None, None]
        err = np.empty(len(got))
        err[near] = np.abs(dR).reshape(len(a), -1).max(axis=1) / EPS[precision] if len(a) else []
        for i in np.flatnonzero(~near):
            err[i] = error(arg, got[i], self.rows[i], precision)
        return np.where(np.isfinite(got).all(axis=1), err, np.inf)


GENERATORS = {ax: np.cross(np.eye(3)["xyz".index(ax)], -np.eye(3)) for ax in "xyz"}   # [e]x


def _elementary(axis, a):
    R = np.zeros((len(a), 3, 3))
    i = "xyz".index(axis)
    j, l = (i + 1) % 3, (i + 2) % 3
    R[:, i, i] = 1
    R[:, j, j], R[:, l, j], R[:, j, l], R[:, l, l] = np.cos(a), np.sin(a), -np.sin(a), np.cos(a)
    return R


def row_norms(x):
    """Row norms without overflow or underflow of the squares."""
    m = np.abs(x).max(axis=1)
    safe = np.where(m > 0, m, 1.0)
    return m * np.linalg.norm(x / safe[:, None], axis=1)


def _split(rows):
    hi = np.array([[float(v) for v in r] for r in rows])
    lo = np.array([[float(mpmath.mpf(v) - h) for v, h in zip(r, hr)] for r, hr in zip(rows, hi)])
    return hi, lo


def _antipode(r):
    """-phi (2 pi - |phi|) / |phi|, the same rotation when |phi| = pi (else phi)."""
    r = [mpmath.mpf(v) for v in r]
    n = mpmath.sqrt(sum(v * v for v in r))
    return [-v * (2 * mpmath.pi - n) / n for v in r] if n > mpmath.pi - mpmath.mpf("1e-6") else r
