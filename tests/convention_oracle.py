"""An independent reference for `python -m derive --config FILE`: the expected
outputs of a generated function in a configured convention.

Nothing here reads derive/'s registry or the generated code. The canonical
values (Hamilton components [w, x, y, z] of the active rotation C_b^n, C_b^n
itself, rotation vectors, sequence-order Euler angles, body rate omega) come
from the mpmath closed forms of tests/closed_forms.py and the textbook forms
below; the convention is applied here, by hand, from the contract of issue 14:

* quaternion_order: storage permutation of every quaternion (the numbers are
  always the Hamilton components of C_b^n);
* quaternion_algebra: only the product changes: JPL p (x) q = Hamilton q (x) p,
  hence quat_multiply swaps its operands and quat_rotate(q, v) = q (x) v (x) q*
  is C_n^b v in JPL (C_b^n v in Hamilton);
* dcm: every DCM argument / result is C_b^n or its transpose C_n^b (also the
  derivative and the small-angle DCM: d/dt C_n^b = -[omega]x C_n^b);
* matrix_storage: row- or column-major flattening of every matrix (DCMs,
  their derivatives, skew, the N x 3 gyro increments of coning_rotvec_nN);
* euler_angle_order: sequence-order angles (and their rates) stored as given or
  reversed; the rpy / att aliases keep their own order.

`Convention(config).expected(name, *stored_inputs)` is the stored output (mpf
list), `Convention.error(kind, got, want, eps)` its error in eps (quaternions
up to sign, Euler angles and rotation vectors as rotations)."""
from fractions import Fraction

import mpmath

import closed_forms as cf

DEFAULTS = {"quaternion_order": "wxyz", "quaternion_algebra": "hamilton", "dcm": "body_to_reference",
            "matrix_storage": "row_major", "euler_angle_order": "sequence"}
CHOICES = {"quaternion_order": ("wxyz", "xyzw"), "quaternion_algebra": ("hamilton", "jpl"),
           "dcm": ("body_to_reference", "reference_to_body"), "matrix_storage": ("row_major", "column_major"),
           "euler_angle_order": ("sequence", "reversed")}
TAIT_BRYAN = ("xyz", "xzy", "yxz", "yzx", "zxy", "zyx")
SEQUENCES = TAIT_BRYAN + ("xyx", "xzx", "yxy", "yzy", "zxz", "zyz")
# PSINS (Yan Gongmin) base/glvf.m `glv.cs`, github.com/WangShanpeng/PSINS commit c1706f1:
# phi = sum dtheta_i + (sum_{i<N} k_i dtheta_i) x dtheta_N, increments oldest first
PSINS_CS = {1: [], 2: [Fraction(2, 3)], 3: [Fraction(9, 20), Fraction(27, 20)],
            4: [Fraction(x, 105) for x in (54, 92, 214)], 5: [Fraction(x, 504) for x in (250, 525, 650, 1375)],
            6: [Fraction(x, 4620) for x in (2315, 4558, 7296, 7834, 15797)]}
ALIASES = {"rpy": ("zyx", (2, 1, 0)), "att": ("zxy", (1, 2, 0))}   # stored[i] = sequence_order[perm[i]]
mpf = mpmath.mpf


# ------------------------------------------------------------------ canonical forms
def elementary(axis, a):
    """Active right-handed rotation about x, y or z."""
    c, s = mpmath.cos(a), mpmath.sin(a)
    i = "xyz".index(axis)
    j, k = (i + 1) % 3, (i + 2) % 3
    M = mpmath.eye(3)
    M[j, j], M[j, k], M[k, j], M[k, k] = c, -s, s, c
    return M


def axis_quat(axis, a):
    q = [mpmath.cos(a / 2), mpf(0), mpf(0), mpf(0)]
    q[1 + "xyz".index(axis)] = mpmath.sin(a / 2)
    return q


def euler_dcm(seq, a):
    return elementary(seq[0], a[0]) * elementary(seq[1], a[1]) * elementary(seq[2], a[2])


def euler_quat(seq, a):
    return cf.hamilton(cf.hamilton(axis_quat(seq[0], a[0]), axis_quat(seq[1], a[1])), axis_quat(seq[2], a[2]))


def euler_jacobian(seq, a):
    """Columns: the body-frame axes of the three angle rates, omega = J rates
    ([omega]x = R^T dR/dt for R = R1 R2 R3)."""
    e = {c: mpmath.matrix([[1 if c == x else 0] for x in "xyz"]) for c in "xyz"}
    R2, R3 = elementary(seq[1], a[1]), elementary(seq[2], a[2])
    cols = [(R2 * R3).T * e[seq[0]], R3.T * e[seq[1]], e[seq[2]]]
    return mpmath.matrix([[cols[j][i] for j in range(3)] for i in range(3)])


def rotvec_quat(phi):
    t = mpmath.sqrt(cf.dot(phi, phi))
    if t == 0:
        return [mpf(1), mpf(0), mpf(0), mpf(0)]
    return [mpmath.cos(t / 2), *[mpmath.sin(t / 2) * c / t for c in phi]]


def normalized(q):
    n = mpmath.sqrt(cf.dot(q, q))
    return [c / n for c in q]


def bortz(phi, omega):
    """phi_dot = Jr^-1(phi) omega = omega + [phi]x omega / 2 + (1/t^2 - (1 + cos t)/(2 t sin t)) [phi]x^2 omega."""
    t = mpmath.sqrt(cf.dot(phi, phi))
    c = mpf(1) / 12 + t ** 2 / 720 if t < mpf(10) ** -12 else 1 / t ** 2 - (1 + mpmath.cos(t)) / (2 * t * mpmath.sin(t))
    px = cf.cross(phi, omega)
    ppx = cf.cross(phi, px)
    return [w + a / 2 + c * b for w, a, b in zip(omega, px, ppx)]


def coning(n, d):
    rows = [d[3 * i:3 * i + 3] for i in range(n)]
    total = [sum(r[j] for r in rows) for j in range(3)]
    if n == 1:
        return total
    acc = [sum(mpf(k.numerator) / k.denominator * r[j] for k, r in zip(PSINS_CS[n], rows)) for j in range(3)]
    return [a + b for a, b in zip(total, cf.cross(acc, rows[-1]))]


def mat_vec(M, v):
    return list(M * mpmath.matrix(v))


# ------------------------------------------------------------------ signatures
def signatures():
    """name -> (input kinds, output kind). Kinds: vec, axis, scalar, quat (unit),
    anyquat, quatv (a non-unit quaternion result), dcm, anydcm (any matrix read as
    a DCM), dcmdot, matrix, rotvec, euler:SEQ, rates:SEQ, rpy, att, rates:rpy,
    rates:att, dtheta:N."""
    s = {"skew": (("vec",), "matrix"), "rodrigues_rotate": (("axis", "scalar", "vec"), "vec"),
         "axis_angle_to_dcm": (("axis", "scalar"), "dcm"), "axis_angle_to_quat": (("axis", "scalar"), "quat"),
         "quat_to_dcm": (("quat",), "dcm"), "quat_multiply": (("anyquat", "anyquat"), "quatv"),
         "quat_conjugate": (("anyquat",), "quatv"), "quat_normalize": (("anyquat",), "quat"),
         "quat_rotate": (("quat", "vec"), "vec"), "quat_inverse_rotate": (("quat", "vec"), "vec"),
         "dcm_to_quat": (("dcm",), "quat"), "rotvec_to_quat": (("rotvec",), "quat"),
         "rotvec_to_dcm": (("rotvec",), "dcm"), "rotvec_to_dcm_small": (("rotvec",), "dcmdot"),
         "quat_to_rotvec": (("anyquat",), "rotvec"), "dcm_to_rotvec": (("dcm",), "rotvec"),
         "quat_derivative": (("quat", "vec"), "quatv"), "dcm_derivative": (("anydcm", "vec"), "dcmdot"),
         "quat_integrate": (("quat", "vec", "scalar"), "quat"), "dcm_integrate": (("anydcm", "vec", "scalar"), "dcmdot"),
         "rotvec_derivative": (("rotvec", "vec"), "vec")}
    for seq in SEQUENCES:
        e = f"euler:{seq}"
        s[f"euler_{seq}_to_dcm"], s[f"euler_{seq}_to_quat"] = ((e,), "dcm"), ((e,), "quat")
        s[f"quat_to_euler_{seq}"], s[f"dcm_to_euler_{seq}"] = (("anyquat",), e), (("dcm",), e)
        s[f"euler_{seq}_rates_to_omega"] = ((e, f"rates:{seq}"), "vec")
        s[f"omega_to_euler_{seq}_rates"] = ((e, "vec"), f"rates:{seq}")
    for a in ALIASES:
        s[f"{a}_to_dcm"], s[f"dcm_to_{a}"] = ((a,), "dcm"), (("dcm",), a)
        s[f"{a}_rates_to_omega"], s[f"omega_to_{a}_rates"] = ((a, f"rates:{a}"), "vec"), ((a, "vec"), f"rates:{a}")
    s["rpy_to_quat"], s["quat_to_rpy"] = (("rpy",), "quat"), (("anyquat",), "rpy")
    for n in PSINS_CS:
        s[f"coning_rotvec_n{n}"] = ((f"dtheta:{n}",), "rotvec_sum")
    s.update(TOOLKIT)
    return s


# the SO(3) toolkit (issue 12): physical operations, so only storage and the DCM direction apply
TOOLKIT = {
    "so3_right_jacobian": (("rotvec",), "matrix"), "so3_left_jacobian": (("rotvec",), "matrix"),
    "so3_right_jacobian_inv": (("rotvec",), "matrix"), "so3_left_jacobian_inv": (("rotvec",), "matrix"),
    "quat_boxplus": (("quat", "vec"), "quat"), "quat_boxminus": (("quat", "quat"), "rotvec"),
    "dcm_boxplus": (("dcm", "vec"), "dcm"), "dcm_boxminus": (("dcm", "dcm"), "rotvec"),
    "quat_boxminus_jacobian_q1": (("quat", "quat"), "matrix"),
    "quat_boxminus_jacobian_q0": (("quat", "quat"), "matrix"),
    "quat_slerp": (("quat", "quat", "scalar"), "quat"), "quat_angle": (("quat", "quat"), "scalar"),
    "dcm_angle": (("dcm", "dcm"), "scalar"), "quat_from_two_vectors": (("vec", "vec"), "quat"),
    "dcm_orthonormalize": (("anydcm",), "dcm"),
}


def right_jacobian(phi):
    """Jr(phi) = I - (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2, t = |phi| (Jr(0) = I)."""
    t = mpmath.sqrt(cf.dot(phi, phi))
    if t == 0:
        return mpmath.eye(3)
    K = cf.skew(phi)
    return mpmath.eye(3) - (1 - mpmath.cos(t)) / t ** 2 * K + (t - mpmath.sin(t)) / t ** 3 * K * K


def log_quat(q):
    """Shortest rotation vector of q (w >= 0 representative)."""
    return cf.quat_rotvec(q if q[0] >= 0 else [-c for c in q])


def toolkit(name, args):
    """Canonical results of the SO(3) toolkit, from textbook forms (Sola 2018, Barfoot 2017)."""
    neg = lambda v: [-c for c in v]
    if name.startswith("so3_"):
        phi = args[0] if "right" in name else neg(args[0])     # Jl(phi) = Jr(-phi)
        J = right_jacobian(phi)
        return mpmath.inverse(J) if name.endswith("_inv") else J
    if name == "quat_boxplus":
        return cf.hamilton(args[0], cf.quat_exp(args[1]))
    if name == "dcm_boxplus":
        return args[0] * cf.rodrigues(args[1])
    if name.startswith("quat_boxminus"):
        d = log_quat(cf.hamilton(cf.conj(args[1]), args[0]))
        if name == "quat_boxminus":
            return d
        return mpmath.inverse(right_jacobian(d)) if name.endswith("_q1") else -mpmath.inverse(right_jacobian(neg(d)))
    if name == "dcm_boxminus":
        return log_quat(cf.shepperd(args[1].T * args[0]))
    if name == "quat_slerp":
        q0, q1, t = args
        return cf.hamilton(q0, cf.quat_exp([t * c for c in log_quat(cf.hamilton(cf.conj(q0), q1))]))
    if name == "quat_angle":
        return [cf.geodesic(cf.hamilton(cf.conj(args[0]), args[1]))]
    if name == "dcm_angle":
        return [cf.geodesic(cf.shepperd(args[0].T * args[1]))]
    if name == "quat_from_two_vectors":
        return cf.two_vector_quat(*args)
    return cf.polar_svd(args[0])          # dcm_orthonormalize


SIGNATURES = signatures()


def sequence_of(kind):
    """(sequence, storage permutation) of an angle or angle-rate kind."""
    tag = kind.split(":")[-1]
    return ALIASES[tag] if tag in ALIASES else (tag, None)


# ------------------------------------------------------------------ the convention
class Convention:
    def __init__(self, config=None):
        config = dict(config or {})
        self.c = {k: config.get(k, v) for k, v in DEFAULTS.items()}
        for k, v in self.c.items():
            assert v in CHOICES[k], (k, v)
        self.jpl = self.c["quaternion_algebra"] == "jpl"

    # storage <-> canonical
    def quat_in(self, x):
        x = list(x)
        return [x[3], *x[:3]] if self.c["quaternion_order"] == "xyzw" else x

    def quat_out(self, q):
        return [*q[1:], q[0]] if self.c["quaternion_order"] == "xyzw" else list(q)

    def matrix_in(self, x):
        M = mpmath.matrix([[x[3 * i + j] for j in range(3)] for i in range(3)])
        return M.T if self.c["matrix_storage"] == "column_major" else M

    def matrix_out(self, M):
        return cf.flat(M.T if self.c["matrix_storage"] == "column_major" else M)

    def dcm_in(self, x):
        M = self.matrix_in(x)
        return M.T if self.c["dcm"] == "reference_to_body" else M

    def dcm_out(self, C):
        return self.matrix_out(C.T if self.c["dcm"] == "reference_to_body" else C)

    def angles_in(self, kind, x):
        """Sequence-order angles (or rates) of a stored triple."""
        seq, perm = sequence_of(kind)
        x = list(x)
        if perm is not None:
            out = [None] * 3
            for i, p in enumerate(perm):
                out[p] = x[i]
            return out
        return x[::-1] if self.c["euler_angle_order"] == "reversed" else x

    def angles_out(self, kind, a):
        seq, perm = sequence_of(kind)
        if perm is not None:
            return [a[p] for p in perm]
        return list(a[::-1]) if self.c["euler_angle_order"] == "reversed" else list(a)

    def read(self, kind, x):
        """The canonical value of a stored input."""
        if kind in ("quat", "anyquat", "quatv"):
            return self.quat_in(x)
        if kind in ("dcm", "anydcm", "dcmdot"):
            return self.dcm_in(x)
        if kind == "matrix":
            return self.matrix_in(x)
        if kind.startswith(("euler", "rates", "rpy", "att")):
            return self.angles_in(kind, x)
        if kind.startswith("dtheta") and self.c["matrix_storage"] == "column_major":
            n = int(kind.split(":")[1])           # an N x 3 matrix: element (i, j) at [j N + i]
            return [x[j * n + i] for i in range(n) for j in range(3)]
        return x

    def write(self, kind, v):
        """The stored form of a canonical result."""
        if kind in ("quat", "quatv"):
            return self.quat_out(v)
        if kind in ("dcm", "dcmdot"):
            return self.dcm_out(v)
        if kind == "matrix":
            return self.matrix_out(v)
        if kind.startswith(("euler", "rates", "rpy", "att")):
            return self.angles_out(kind, v)
        if kind.startswith("dtheta") and self.c["matrix_storage"] == "column_major":
            n = int(kind.split(":")[1])
            return [v[3 * i + j] for j in range(3) for i in range(n)]
        return list(v)

    def store(self, kind, v):
        """Floats of a canonical value in the stored layout (to build inputs)."""
        return [float(c) for c in self.write(kind, v)]

    # the functions
    def product(self, p, q):
        """p (x) q in the configured algebra, on canonical components."""
        return cf.hamilton(q, p) if self.jpl else cf.hamilton(p, q)

    def rotate(self, q, v):
        """q (x) [0, v] (x) q* in the configured algebra."""
        qc = [q[0], -q[1], -q[2], -q[3]]
        return self.product(self.product(q, [mpf(0), *v]), qc)[1:]

    def canonical(self, name, ins, args):
        """The canonical result of `name` from canonical inputs."""
        if name in ("quat_multiply",):
            return self.product(*args)
        if name == "quat_rotate":
            return self.rotate(*args)
        if name == "quat_inverse_rotate":
            q, v = args
            return self.rotate([q[0], -q[1], -q[2], -q[3]], v)
        if name in TOOLKIT:
            return toolkit(name, args)
        if name in cf.FORMULAS and name not in ("rotvec_to_dcm_small", "axis_angle_to_dcm", "skew"):
            return cf.FORMULAS[name](*args)
        if name == "skew":
            return cf.skew(args[0])
        if name == "axis_angle_to_dcm":
            return cf.rodrigues([c * args[1] for c in args[0]])
        if name == "rotvec_to_dcm_small":
            return mpmath.eye(3) + cf.skew(args[0])
        if name == "quat_derivative":
            return [c / 2 for c in cf.hamilton(args[0], [mpf(0), *args[1]])]
        if name == "dcm_derivative":
            return args[0] * cf.skew(args[1])
        if name == "quat_integrate":
            return normalized(cf.hamilton(normalized(args[0]), rotvec_quat([w * args[2] for w in args[1]])))
        if name == "dcm_integrate":
            return args[0] * cf.rodrigues([w * args[2] for w in args[1]])
        if name == "rotvec_derivative":
            return bortz(*args)
        if name.startswith("coning_rotvec_n"):
            return coning(int(name[-1]), args[0])
        if name.endswith("_rates_to_omega"):
            return mat_vec(euler_jacobian(sequence_of(ins[0])[0], args[0]), args[1])
        if name.startswith("omega_to_"):
            return list(mpmath.lu_solve(euler_jacobian(sequence_of(ins[0])[0], args[0]), mpmath.matrix(args[1])))
        return self.conversion(name, ins, args)

    def conversion(self, name, ins, args):
        R = self.rotation(ins[0], args[0])
        out = SIGNATURES[name][1]
        if out == "dcm":
            return R
        if out == "quat":
            return cf.shepperd(R) if ins[0] != "anyquat" and not ins[0].startswith(("euler", "rpy", "att")) \
                else (normalized(args[0]) if ins[0] == "anyquat" else euler_quat(sequence_of(ins[0])[0], args[0]))
        if out == "rotvec":
            return cf.quat_rotvec(cf.shepperd(R))
        return cf.euler_angles(sequence_of(out)[0], R)

    def rotation(self, kind, v):
        """C_b^n of a canonical input of a rotation kind."""
        if kind in ("quat", "anyquat"):
            return cf.quat_dcm(v)
        if kind == "dcm":
            return cf.nearest_rotation(v)
        if kind == "rotvec":
            return cf.rodrigues(v)
        if kind == "axis":
            raise KeyError(kind)
        return euler_dcm(sequence_of(kind)[0], v)

    def expected(self, name, *stored, exact=False):
        """The stored result (list of mpf) of `name` on stored float inputs (`exact`: mpf inputs
        taken as they are, for differences: tests/jacobian_oracle.py)."""
        ins, out = SIGNATURES[name]
        assert len(stored) == len(ins), (name, len(stored))
        num = (lambda c: +c) if exact else (lambda c: mpf(float(c)))
        with mpmath.workdps(max(cf.DPS, mpmath.mp.dps)):
            args = [self.read(k, [num(c) for c in x]) if k != "scalar" else num(x)
                    for k, x in zip(ins, stored)]
            return [+c for c in self.write(out, self.canonical(name, ins, args))]

    # error metrics
    def as_rotation(self, kind, x):
        x = [mpf(float(c)) for c in x]
        if kind == "rotvec":
            return cf.rodrigues(x)
        return euler_dcm(sequence_of(kind)[0], self.angles_in(kind, x))

    def error(self, kind, got, want, eps):
        """max error in eps: quaternions up to sign, Euler angles and rotation
        vectors as rotations, other results relative to max(1, max |want|)."""
        if not all(mpmath.isfinite(float(c)) for c in got):
            return float("inf")
        with mpmath.workdps(cf.DPS):
            got = [mpf(float(c)) for c in got]
            if kind == "quat":
                return float(min(max(abs(g - s * w) for g, w in zip(got, want)) for s in (1, -1)) / eps)
            if kind.startswith(("euler", "rpy", "att")) or kind == "rotvec":
                A, B = self.as_rotation(kind, got), self.as_rotation(kind, want)
                return float(max(abs(A[i, j] - B[i, j]) for i in range(3) for j in range(3)) / eps)
            scale = max([mpf(1)] + [abs(w) for w in want])
            return float(max(abs(g - w) for g, w in zip(got, want)) / (scale * eps))
