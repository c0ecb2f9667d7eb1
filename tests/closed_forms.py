"""An independent reference: the textbook closed forms in mpmath (50 digits),
written here from the formulas, not from the registry (no thresholds, no
series, no Shepperd branches of the generated code, no half-angle Euler
extraction).

Conversions between rotation kinds go through the rotation matrix: in from
q / |q| (quaternion DCM), Rodrigues' formula, the product of elementary
rotations, or the nearest rotation of a DCM input (polar factor, Newton
iteration); out by Shepperd's quaternion (w >= 0), the rotation vector
2 atan2(|v|, w) v / |v|, or the atan2 extraction of the Euler angles from the
DCM entries (with the gimbal-lock case a3 = 0)."""
import mpmath
import numpy as np

from derive.kinds import mp_euler_dcm, mp_rotation, sequence_order
from derive.registry import Kind

DPS = 50
CONVERTIBLE = (Kind.UNIT_QUAT, Kind.QUAT, Kind.ROTATION, Kind.ROTVEC, Kind.EULER)
mpf = mpmath.mpf


def vec(x):
    return [v if isinstance(v, mpmath.mpf) else mpf(float(v)) for v in x]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def skew(v):
    return mpmath.matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def flat(M):
    return [M[i, j] for i in range(M.rows) for j in range(M.cols)]


def hamilton(p, q):
    w = p[0] * q[0] - dot(p[1:], q[1:])
    v = [p[0] * b + q[0] * a + c for a, b, c in zip(p[1:], q[1:], cross(p[1:], q[1:]))]
    return [w, *v]


def conj(q):
    return [q[0], -q[1], -q[2], -q[3]]


def matrix3(x):
    return mpmath.matrix([x[0:3], x[3:6], x[6:9]])


def quat_exp(phi):
    """[cos(t/2), sin(t/2) phi / t], t = |phi|."""
    t = mpmath.sqrt(dot(phi, phi))
    return [mpf(1), mpf(0), mpf(0), mpf(0)] if t == 0 else [mpmath.cos(t / 2), *[mpmath.sin(t / 2) / t * c for c in phi]]


def geodesic(q):
    """Rotation angle of q (any scale) in [0, pi]: 2 atan2(|v|, |w|)."""
    return 2 * mpmath.atan2(mpmath.sqrt(dot(q[1:], q[1:])), abs(q[0]))


def polar_svd(A):
    """U V^T of mpmath's SVD A = U S V (the orthogonal polar factor)."""
    U, _, V = mpmath.svd_r(A)
    return U * V


def two_vector_quat(a, b):
    """Half-way construction: q = [1 + u.w, u x w] / |.| (u, w the unit directions);
    for (near-)antiparallel directions the half-turn about u x e_i (smallest |u_i|)."""
    u, w = [c / mpmath.sqrt(dot(a, a)) for c in a], [c / mpmath.sqrt(dot(b, b)) for c in b]
    q = [1 + dot(u, w), *cross(u, w)]
    if abs(q[0]) < mpf(10) ** (-DPS // 2):
        i = min(range(3), key=lambda k: abs(u[k]))
        q = [mpf(0), *cross(u, [mpf(k == i) for k in range(3)])]
    n = mpmath.sqrt(dot(q, q))
    return [c / n for c in q]


def quat_dcm(q, normalize=True):
    """R(q / |q|), or for a unit-norm input (domain |q| = 1) R(q) as given."""
    n = mpmath.sqrt(dot(q, q)) if normalize else 1
    w, x, y, z = [c / n for c in q]
    return mpmath.matrix([[1 - 2 * (y*y + z*z), 2 * (x*y - w*z), 2 * (x*z + w*y)],
                          [2 * (x*y + w*z), 1 - 2 * (x*x + z*z), 2 * (y*z - w*x)],
                          [2 * (x*z - w*y), 2 * (y*z + w*x), 1 - 2 * (x*x + y*y)]])


def rodrigues(phi):
    """I + sin t / t [phi]x + (1 - cos t) / t^2 [phi]x^2, (1 - cos t) = 2 sin^2(t/2)."""
    t = mpmath.sqrt(dot(phi, phi))
    if t == 0:
        return mpmath.eye(3)
    K = skew(phi)
    return mpmath.eye(3) + (mpmath.sin(t) / t) * K + (2 * mpmath.sin(t / 2) ** 2 / t ** 2) * (K * K)


def nearest_rotation(R):
    """Polar factor of a near-orthogonal R (Newton-Schulz: X <- X (3 I - X^T X) / 2,
    quadratic convergence)."""
    X = [[R[i, j] for j in range(3)] for i in range(3)]
    tol = mpf(10) ** (-DPS + 3)
    for _ in range(30):
        XtX = [[sum(X[k][i] * X[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
        S = [[(3 if i == j else 0) - XtX[i][j] for j in range(3)] for i in range(3)]
        X = [[sum(X[i][k] * S[k][j] for k in range(3)) / 2 for j in range(3)] for i in range(3)]
        if max(abs(XtX[i][j] - (i == j)) for i in range(3) for j in range(3)) < tol:
            break
    return mpmath.matrix(X)


def shepperd(R):
    """Unit quaternion of a rotation matrix, w >= 0 (largest of 4 w^2, 4 x^2, ...)."""
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    four_sq = [1 + tr, 1 + 2 * R[0, 0] - tr, 1 + 2 * R[1, 1] - tr, 1 + 2 * R[2, 2] - tr]
    i = max(range(4), key=lambda k: four_sq[k])
    r = mpmath.sqrt(four_sq[i])
    off = {(0, 1): R[2, 1] - R[1, 2], (0, 2): R[0, 2] - R[2, 0], (0, 3): R[1, 0] - R[0, 1],
           (1, 2): R[0, 1] + R[1, 0], (1, 3): R[0, 2] + R[2, 0], (2, 3): R[1, 2] + R[2, 1]}
    q = [r / 2 if j == i else off[tuple(sorted((i, j)))] / (2 * r) for j in range(4)]
    return [-c for c in q] if q[0] < 0 else q


def quat_rotvec(q):
    q = [-c for c in q] if q[0] < 0 else q
    s = mpmath.sqrt(dot(q[1:], q[1:]))
    if s == 0:
        return [mpf(0)] * 3
    return [2 * mpmath.atan2(s, q[0]) * c / s for c in q[1:]]


def euler_angles(seq, R):
    """Intrinsic angles (sequence order) of R = R_a1 R_a2 R_a3 by atan2 of DCM entries."""
    i, j = "xyz".index(seq[0]), "xyz".index(seq[1])
    k = 3 - i - j
    e = 1 if (j - i) % 3 == 1 else -1               # parity of (i, j, k)
    if seq[0] != seq[2]:                              # Tait-Bryan i j k
        c2 = mpmath.sqrt(R[i, i] ** 2 + R[i, j] ** 2)
        a2 = mpmath.atan2(e * R[i, k], c2)
        outer = (mpmath.atan2(-e * R[j, k], R[k, k]), mpmath.atan2(-e * R[i, j], R[i, i]))
    else:                                             # proper i j i
        c2 = mpmath.sqrt(R[i, j] ** 2 + R[i, k] ** 2)
        a2 = mpmath.atan2(c2, R[i, i])
        outer = (mpmath.atan2(R[j, i], -e * R[k, i]), mpmath.atan2(R[i, j], e * R[i, k]))
    if c2 > mpf(10) ** (-DPS + 10):
        return [outer[0], a2, outer[1]]
    M = R * mp_rotation(seq[1], a2).T                 # gimbal lock: a3 = 0, R_a1(a1) = M
    i1, i2 = (i + 1) % 3, (i + 2) % 3
    return [mpmath.atan2(M[i2, i1], M[i1, i1]), a2, mpf(0)]


def rotation_of(arg, x):
    """The rotation matrix an input argument describes (a unit-norm quaternion
    input as given, in the inhomogeneous form 1 - 2(y^2 + z^2), ...)."""
    if arg.kind in (Kind.UNIT_QUAT, Kind.QUAT):
        return quat_dcm(vec(x), normalize=arg.kind is Kind.QUAT)
    if arg.kind is Kind.ROTATION:
        return nearest_rotation(mpmath.matrix([vec(x[0:3]), vec(x[3:6]), vec(x[6:9])]))
    if arg.kind is Kind.ROTVEC:
        return rodrigues(vec(x))
    if arg.kind is Kind.EULER:
        return mp_euler_dcm(arg.sequence, sequence_order(arg, vec(x)))
    raise KeyError(arg.kind)


def as_kind(arg, R):
    """An output argument of the rotation R (flat)."""
    if arg.kind is Kind.UNIT_QUAT:
        return shepperd(R)
    if arg.kind is Kind.ROTATION:
        return flat(R)
    if arg.kind is Kind.ROTVEC:
        return quat_rotvec(shepperd(R))
    if arg.kind is Kind.EULER:
        a = euler_angles(arg.sequence, R)
        return [a[p] for p in arg.storage]
    raise KeyError(arg.kind)


FORMULAS = {   # kernels that are not conversions between two rotation kinds
    "skew": lambda v: flat(skew(v)),
    "rodrigues_rotate": lambda k, th, v: [mpmath.cos(th) * a + mpmath.sin(th) * c + (1 - mpmath.cos(th)) * dot(k, v) * b
                                          for a, b, c in zip(v, k, cross(k, v))],
    "axis_angle_to_dcm": lambda k, th: flat(mpmath.cos(th) * mpmath.eye(3) + mpmath.sin(th) * skew(k)
                                            + (1 - mpmath.cos(th)) * mpmath.matrix([[a * b for b in k] for a in k])),
    "axis_angle_to_quat": lambda k, th: [mpmath.cos(th / 2), *[c * mpmath.sin(th / 2) for c in k]],
    "quat_multiply": hamilton,
    "quat_conjugate": lambda q: [q[0], -q[1], -q[2], -q[3]],
    "quat_normalize": lambda q: [c / mpmath.sqrt(dot(q, q)) for c in q],
    "quat_rotate": lambda q, v: list(quat_dcm(q, normalize=False) * mpmath.matrix(v)),
    "rotvec_to_dcm_small": lambda phi: flat(mpmath.eye(3) + skew(phi)),
    # SO(3) toolkit (issue 12); boxminus, slerp (error grows with |t|) and the Jacobians: tests/test_so3_*.py
    "quat_inverse_rotate": lambda q, v: list(quat_dcm(q, normalize=False).T * mpmath.matrix(v)),
    "quat_boxplus": lambda q, d: hamilton(q, quat_exp(d)),
    "dcm_boxplus": lambda R, d: flat(matrix3(R) * rodrigues(d)),
    "quat_angle": lambda q0, q1: [geodesic(hamilton(conj(q0), q1))],
    "dcm_angle": lambda R0, R1: [geodesic(shepperd(nearest_rotation(matrix3(R0).T * matrix3(R1))))],
    "quat_from_two_vectors": lambda a, b: two_vector_quat(a, b),
    "dcm_orthonormalize": lambda R: flat(polar_svd(matrix3(R))),
}


def convertible(kernel):
    return kernel.name not in FORMULAS and len(kernel.inputs) == len(kernel.outputs) == 1 and \
        kernel.inputs[0].kind in CONVERTIBLE and kernel.outputs[0].kind in CONVERTIBLE


def has(kernel):
    """True when this module has a closed form for the kernel (the kinematics
    kernels are checked against mpmath in tests/test_kinematics*.py instead)."""
    return kernel.name in FORMULAS or convertible(kernel)


def reference(kernel, xs):
    """{output name: flat list of mpf} for one row of inputs (float64 values)."""
    with mpmath.workdps(DPS):
        if kernel.name in FORMULAS:
            args = [vec(x) if isinstance(x, list) else vec(x.ravel()) if getattr(x, "ndim", 0)
                    else mpf(x) if isinstance(x, (mpf, int, float)) else mpf(float(x)) for x in xs]
            out = FORMULAS[kernel.name](*args)
        elif convertible(kernel):
            out = as_kind(kernel.outputs[0], rotation_of(kernel.inputs[0], list(np.ravel(xs[0]))))
        else:
            raise KeyError(f"{kernel.name}: no closed form in tests/closed_forms.py")
        return {kernel.outputs[0].name: [+v for v in out]}
