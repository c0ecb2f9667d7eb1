"""Argument kinds as test data: per Kind a sampler (random points of the
kernel's Domain) with its edge set, and per output Kind the error metric.
Used by the tests, the bench and the self-check (numpy and mpmath only).

Edge sets: zero rotation, tiny angles down to 1e-300, near and at 180 degrees,
exact quarter turns, at and within 1e-15 ... 1e-3 of the gimbal lock of the
argument's Euler sequence, w < 0, and huge / tiny scales for quaternions the
domain lets have any scale.  Metrics (in eps of the precision): quaternions of
a rotation up to sign; rotation vectors relative to |phi| with the antipode at
pi; Euler angles as the rotation they describe (ranges: out_of_range);
angles absolute below 1 rad; matrices and vectors relative to their largest
entry (derive/kind_metrics.py, re-exported here: one module to import)."""
import numpy as np

from .kind_metrics import (EPS, Reference, error, is_proper, mp_euler_dcm, mp_rotation,  # noqa: F401
                           out_of_range, row_norms, sequence_order)
from .registry import Kind

DTYPE = {"f64": np.float64, "f32": np.float32}
AXES = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [1, 1, 0], [1, -2, 3], [-1, -1, -1]], float)
AXES /= np.linalg.norm(AXES, axis=1, keepdims=True)
SMALL = 10.0 ** -np.arange(1, 16)               # 1e-1 ... 1e-15
NEAR_LOCK = np.concatenate([[0.0], SMALL[2:]])  # at lock and 1e-3 ... 1e-15 away
SCALES = {"f64": np.array([1e-300, 1e-150, 1e-3, 7.0, 1e3, 1e150, 1e300]),   # any-scale quaternions
          "f32": np.array([1e-35, 1e-18, 1e-3, 7.0, 1e3, 1e18, 1e35])}
N_RANDOM = 24
ROTATION_KINDS = (Kind.UNIT_QUAT, Kind.QUAT, Kind.ROTATION, Kind.ROTVEC, Kind.EULER)


def rng(seed=0):
    return np.random.default_rng(seed)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


# ---------------------------------------------------------------- rotations in float64
def quat_mul(p, q):
    w1, v1, w2, v2 = p[..., :1], p[..., 1:], q[..., :1], q[..., 1:]
    return np.concatenate([w1 * w2 - np.sum(v1 * v2, -1, keepdims=True),
                           w1 * v2 + w2 * v1 + np.cross(v1, v2)], -1)


def axis_quat(axis, angle):
    angle = np.asarray(angle, float)
    q = np.zeros(angle.shape + (4,))
    q[..., 0], q[..., 1 + "xyz".index(axis)] = np.cos(angle / 2), np.sin(angle / 2)
    return q


def euler_quat(seq, angles):
    """q_a1 (x) q_a2 (x) q_a3 of (N, 3) angles in sequence order."""
    a = np.asarray(angles, float)
    q = axis_quat(seq[0], a[:, 0])
    for i in (1, 2):
        q = quat_mul(q, axis_quat(seq[i], a[:, i]))
    return q


def quat_dcm(q):
    w, x, y, z = np.moveaxis(np.asarray(q, float), -1, 0)
    return np.stack([1 - 2 * (y*y + z*z), 2 * (x*y - w*z), 2 * (x*z + w*y),
                     2 * (x*y + w*z), 1 - 2 * (x*x + z*z), 2 * (y*z - w*x),
                     2 * (x*z - w*y), 2 * (y*z + w*x), 1 - 2 * (x*x + y*y)], -1).reshape(*w.shape, 3, 3)


def rotvec_quat(phi):
    phi = np.asarray(phi, float)
    t = np.linalg.norm(phi, axis=-1, keepdims=True)
    sinc = np.where(t > 0, np.sin(t / 2) / np.where(t > 0, t, 1), 0.5)
    return np.concatenate([np.cos(t / 2), sinc * phi], -1)


def exact_turn(axis, k):
    """The rotation by k quarter turns about axis (entries exactly 0, +-1)."""
    c, s = [(1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0)][k % 4]
    i = "xyz".index(axis)
    j, l = (i + 1) % 3, (i + 2) % 3
    R = np.eye(3)
    R[j, j], R[l, j], R[j, l], R[l, l] = c, s, -s, c
    return R


# ---------------------------------------------------------------- edge sets
def random_quats(n, seed=0):
    return unit(rng(seed).normal(size=(n, 4)))


def rotvecs_small():
    """|phi| = 0, 1e-300 and 1e-15 ... 1e-1 about several axes."""
    mags = np.concatenate([[0.0, 1e-300], SMALL])
    return np.array([m * a for a in AXES for m in mags])


def rotvecs_near_pi():
    """|phi| = pi - 1e-1 ... pi - 1e-15 and pi exactly about several axes."""
    mags = np.concatenate([np.pi - SMALL, [np.pi]])
    return np.array([m * a for a in AXES for m in mags])


def exact_quarter_turns():
    """Exact 90/180/270 degree rotations about the axes (DCMs with 0, +-1 entries)."""
    return np.array([exact_turn(ax, k) for ax in "xyz" for k in (1, 2, 3)])


def lock_mids(seq):
    return [0.0, np.pi] if is_proper(seq) else [np.pi / 2, -np.pi / 2]


def lock_angles(seq, n_outer=4, seed=0):
    """Euler angles (sequence order) at and within 1e-15 ... 1e-3 of gimbal lock."""
    r, out = rng(seed), []
    for m in lock_mids(seq):
        for d in NEAR_LOCK:
            for _ in range(n_outer):
                a1, a3 = r.uniform(-np.pi, np.pi, 2)
                out.append([a1, m + d if m in (0.0, -np.pi / 2) else m - d, a3])
    return np.array(out)


def random_angles(seq, n, seed=0):
    r = rng(seed)
    a = r.uniform(-np.pi, np.pi, (n, 3))
    a[:, 1] = r.uniform(0, np.pi, n) if is_proper(seq) else r.uniform(-np.pi / 2, np.pi / 2, n)
    return a


def exact_lock_quats(seq, n=8, seed=1):
    """q_a1(s) (x) q_a2(lock angle) with cos/sin of the half lock angle exact:
    the quaternion pair that vanishes at lock is exactly zero."""
    h = np.sqrt(0.5)
    mids = [(1.0, 0.0), (0.0, 1.0)] if is_proper(seq) else [(h, h), (h, -h)]
    out = []
    for s in rng(seed).uniform(-np.pi, np.pi, n):
        for c, sn in mids:
            second = np.zeros(4)
            second[0], second[1 + "xyz".index(seq[1])] = c, sn
            out.append(quat_mul(axis_quat(seq[0], s), second))
    return np.array(out)


def exact_lock_dcms(seq, n=8, seed=1):
    """R_a1(s) R_a2(lock angle) with exact 0 / +-1 entries in R_a2."""
    turns = (0, 2) if is_proper(seq) else (1, 3)
    return np.array([quat_dcm(axis_quat(seq[0], s)) @ exact_turn(seq[1], k)
                     for s in rng(seed).uniform(-np.pi, np.pi, n) for k in turns])


# ---------------------------------------------------------------- samplers per kind
def sequence_of(kernel):
    """The Euler sequence a kernel's angles refer to, from its Euler argument (or None)."""
    return next((a.sequence for a in (*kernel.inputs, *kernel.outputs) if a.kind is Kind.EULER), None)


def quat_edges(seq):
    parts = [rotvec_quat(rotvecs_small()), rotvec_quat(rotvecs_near_pi()),
             rotvec_quat(-rotvecs_near_pi()[::5]), -random_quats(6, seed=2),
             np.hstack([np.zeros((len(AXES), 1)), AXES])]          # w = 0 exactly
    parts += [euler_quat(seq, lock_angles(seq, n_outer=2)), exact_lock_quats(seq)] if seq else \
        [euler_quat("zyx", lock_angles("zyx", n_outer=1))]
    return np.concatenate(parts)


def quats(kernel, arg, n, seed, edges, precision):
    q = random_quats(n, seed)
    if edges:
        q = np.concatenate([q, quat_edges(sequence_of(kernel)), [[1.0, 0, 0, 0]]])
    if kernel.domain.any_scale(arg.name):
        scales, some = SCALES[precision], q[::3]
        q = np.concatenate([q, some * scales[np.arange(len(some)) % len(scales), None]])
    return q


def dcms(kernel, n, seed, edges):
    seq = sequence_of(kernel)
    q = random_quats(n, seed)
    if not edges:
        return quat_dcm(q)
    parts = [quat_dcm(np.concatenate([q, quat_edges(seq)])), exact_quarter_turns(), [np.eye(3)]]
    return np.concatenate(parts + ([exact_lock_dcms(seq)] if seq else []))


def rotvecs(n, seed, edges):
    r = rng(seed)
    rand = unit(r.normal(size=(n, 3))) * r.uniform(0, 3 * np.pi, (n, 1))
    return np.concatenate([rand, rotvecs_small(), rotvecs_near_pi(), -rotvecs_near_pi()[::5]]) if edges else rand


def angles(n, seed, edges):
    rand = rng(seed).uniform(-2 * np.pi, 2 * np.pi, n)
    return np.concatenate([rand, [0.0, 1e-300], SMALL, -SMALL, np.pi - SMALL, [np.pi, -np.pi, 2 * np.pi]]) \
        if edges else rand


def euler(arg, n, seed, edges):
    seq = arg.sequence
    a = random_angles(seq, n, seed)
    if edges:
        a = np.concatenate([a, lock_angles(seq), rng(seed + 1).uniform(-7, 7, (12, 3)),
                            [[0.0, 0.0, 0.0]], [[np.pi / 2, np.pi, -np.pi / 2]]])
    return a[:, list(arg.storage)]


def samples(kernel, arg, n=N_RANDOM, seed=0, edges=True, precision="f64"):
    """(N, *arg.shape) inputs for one argument: n random points of the kernel's
    domain, then (edges=True) the edge set of its kind (scales that `precision`
    can hold)."""
    r, kind = rng(seed), arg.kind
    if kind in (Kind.UNIT_QUAT, Kind.QUAT):
        return quats(kernel, arg, n, seed, edges, precision)
    if kind is Kind.ROTATION:
        return dcms(kernel, n, seed, edges)
    if kind is Kind.ROTVEC:
        return rotvecs(n, seed, edges)
    if kind is Kind.EULER:
        return euler(arg, n, seed, edges)
    if kind is Kind.AXIS:
        return np.concatenate([unit(r.normal(size=(n, 3))), AXES]) if edges else unit(r.normal(size=(n, 3)))
    if kind is Kind.ANGLE:
        return angles(n, seed, edges)
    if kind is Kind.VECTOR:
        if arg.shape != (3,):             # (N, 3) gyro angle increments: small, as sampled at 100 Hz+
            return r.normal(size=(n, *arg.shape)) * 0.05
        v = r.normal(size=(n, 3)) * 3
        if not edges:
            return v
        if kernel.domain.any_scale(arg.name):      # v != 0: any finite scale instead of the zero vector
            lo, hi = SCALES[precision][[0, -1]]
            return np.concatenate([v, lo * AXES[:2], hi * AXES[4:]])
        return np.concatenate([v, np.zeros((1, 3)), 1e-300 * AXES[:1]])
    if kind is Kind.MATRIX:             # near rotations (dcm_orthonormalize): noisy, rounded, scaled, stretched
        R = quat_dcm(random_quats(n, seed))
        if not edges:
            return R + r.normal(scale=1e-3, size=R.shape)
        return np.concatenate([R + r.normal(scale=1e-3, size=R.shape), np.round(R, 2), R * 2.5,
                               R @ np.diag([1.2, 0.9, 0.7]), R @ np.diag([4.0, 1.0, 0.4]), exact_quarter_turns(),
                               [np.eye(3)]])
    if kind is Kind.SCALAR:
        x = r.uniform(-1, 2, n)
        return np.concatenate([x, [0.0, 1e-300, 1e-8, 1.0, 10.0]]) if edges else x
    raise KeyError(f"{kernel.name}: no sampler for {arg.name} of kind {kind}")


def kernel_inputs(kernel, n=N_RANDOM, seed=0, edges=True, precision="f64"):
    """One (N, *shape) array per input, N = the longest sample set; shorter ones
    are cycled from a shifted start (so edge rows meet varied partners)."""
    cols = [samples(kernel, a, n, seed + 17 * i, edges, precision) for i, a in enumerate(kernel.inputs)]
    size = max(len(c) for c in cols)
    return [c[(np.arange(size) + 5 * i) % len(c)] for i, c in enumerate(cols)]


def sample(kernel, arg, r):
    """One random point of the domain (the self-check's smoke points)."""
    x = samples(kernel, arg, n=1, seed=int(r.integers(2**31)), edges=False)[0]
    return x if arg.shape else float(x)


def rounded(x, precision):
    """x as the `precision` function receives it, back in float64."""
    return np.asarray(x, DTYPE[precision]).astype(np.float64)
