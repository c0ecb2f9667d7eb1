"""Attitude kernels for CasADi.

GENERATED FILE: written by `python -m derive` from
templates/casadi/module.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
derivations in derive/.
Do not edit; change the derivation or the template and regenerate.

Every function takes casadi SX, MX or DM arguments (numpy arrays, lists and
floats of integer or float dtype become DM; bool, complex, string, object and
masked inputs raise TypeError) and returns the same kind: vectors as n x 1
columns, DCMs as 3 x 3 matrices (R[i, j] = row i, column j), scalars as 1 x 1.
A 1 x n row is accepted for an n-vector; any other shape raises ValueError.  SX and DM run the
scalar code below; MX arguments call the SX Function (one call node).

Branches are casadi.if_else chains in which every arm is evaluated; inside an
arm, the symbols that could make it singular when it is not taken are replaced
by if_else(taken, symbol, safe value), so values, first and second derivatives
are finite and exact at zero rotation, the identity quaternion and 180 degrees.

Precision: f64 (series switch points and gimbal-lock tolerances of doubles).
Conventions: Hamilton quaternions [w, x, y, z]; active DCM R = C_b^n (v_n = R v_b);
rotation vector phi = theta * axis.

function(name) loads the saved Function NAME.casadi, package data of attitude
(attitude/casadi_functions/, found with importlib.resources): the same graph as
build_function(name), also loadable from C++ and MATLAB (function_path(name)).
"""
import sys
from functools import lru_cache
from importlib import resources

import casadi as ca
import numpy as np

PRECISION = "f64"
FUNCTIONS_DIR = "casadi_functions"     # package data: attitude/casadi_functions/NAME.casadi


def function_path(name):
    """The saved Function `name` as an importlib.resources Traversable (a
    pathlib.Path for an installation from a directory or wheel)."""
    if name not in _SPECS:
        raise KeyError(f"unknown kernel {name!r}")
    return resources.files(__package__) / FUNCTIONS_DIR / f"{name}.casadi"


def function(name):
    """Load the saved casadi.Function `name` (see function_path)."""
    with resources.as_file(function_path(name)) as path:
        return ca.Function.load(str(path))


@lru_cache(maxsize=None)
def build_function(name):
    """casadi.Function(name, inputs, outputs, input names, output names) on SX
    (with CasADi's own CSE: merges subexpressions repeated across arms)."""
    _, ins, outs = _SPECS[name]
    syms = [ca.SX.sym(arg, *shape) for arg, shape in ins]
    return ca.Function(name, syms, _evaluate(name, ca.SX, syms),
                       [arg for arg, _ in ins], [arg for arg, _ in outs], {"cse": True})


def _kind(name, args):
    kinds = {type(a) for a in args if isinstance(a, (ca.SX, ca.MX))}
    if len(kinds) > 1:
        raise TypeError(f"{name}: cannot mix SX and MX arguments")
    return kinds.pop() if kinds else ca.DM


def _convert(name, arg, kind, x):
    """x as `kind` (SX, MX or DM).  Anything that is not a casadi matrix goes
    through NumPy and must be real numbers (integer or float dtype: not bool,
    complex, strings or objects, not a masked array) with at most 2 dimensions."""
    if isinstance(x, kind):
        return x
    if isinstance(x, ca.DM):
        return kind(x)
    ma = sys.modules.get("numpy.ma")
    if ma is not None and isinstance(x, ma.MaskedArray):
        raise TypeError(f"{name}: argument {arg!r} is a masked array; masks are not supported")
    a = np.asarray(x)
    if a.dtype.kind not in "iuf":
        raise TypeError(f"{name}: argument {arg!r} must be real numbers, got dtype {a.dtype}")
    if a.ndim > 2:
        raise ValueError(f"{name}: argument {arg!r} must have at most 2 dimensions, got shape {a.shape}")
    return kind(ca.DM(a.astype(np.float64)))


def _checked(name, arg, shape, x):
    if x.shape == shape:
        return x
    if shape[1] == 1 and x.shape == (1, shape[0]):
        return x.T
    raise ValueError(f"{name}: argument {arg!r} must be {shape[0]}x{shape[1]}, "
                     f"got {x.shape[0]}x{x.shape[1]}")


def _elements(x, shape):
    """Scalar entries of x in row-major order."""
    return [x[i, j] for i in range(shape[0]) for j in range(shape[1])]


def _pack(kind, entries, shape):
    col = ca.vertcat(*[kind(e) for e in entries])
    return ca.reshape(col, shape[1], shape[0]).T


def _evaluate(name, kind, mats):
    body, ins, outs = _SPECS[name]
    flat = [e for m, (_, shape) in zip(mats, ins) for e in _elements(m, shape)]
    res, out, i = body(*flat), [], 0
    for _, shape in outs:
        n = shape[0] * shape[1]
        out.append(_pack(kind, res[i:i + n], shape))
        i += n
    return out


def _run(name, args):
    _, ins, _ = _SPECS[name]
    kind = _kind(name, args)
    mats = [_checked(name, arg, shape, _convert(name, arg, kind, x)) for x, (arg, shape) in zip(args, ins)]
    outs = build_function(name).call(mats) if kind is ca.MX else _evaluate(name, kind, mats)
    return outs[0] if len(outs) == 1 else tuple(outs)



# ---------------------------------------------------------------- switch points
# the derived thresholds of the kernels (f64 values)
# smallest |x|^2 with every term >= eps^2 |x|^2 normal: 2^(emin + 2p) (derive/scaling.py)
_SQ_LO_F64 = 1.8051943758648296e-276
# largest |x|^2 with every square, product and sum of up to 8 finite: 2^(emax - 3)
# (derive/scaling.py)
_SQ_HI_F64 = 1.1235582092889474e+307
# |phi|^2: first omitted term of cos(t/2) and sin(t/2)/t at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_ROTVEC_SMALL_F64 = 0.000136
# largest finite number of the format: |phi|^2 above it has overflowed (derive/scaling.py)
_FINITE_F64 = 1.7976931348623157e+308
# |v|^2 / w^2: first omitted term of atan(t)/t at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_ATAN_SMALL_F64 = 7.29e-06
# gimbal lock: |M| / |P| (or |P| / |M|) at most one ulp of |P|, 2^(1-p) (2^-52 f64, 2^-23 f32)
_GIMBAL_LOCK_F64 = 2.220446049250313e-16
# gimbal lock: n^2 (n = cos or sin of the middle angle) at most one ulp squared, 2^(2-2p)
_GIMBAL_LOCK_SQ_F64 = 4.930380657631324e-32
# Euler rates: |det J| (cos or sin of the middle angle) at most one ulp of 1, 2^(1-p)
_RATE_LOCK_F64 = 2.220446049250313e-16
# |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_BORTZ_SMALL_F64 = 2.89
# |phi|^2: first omitted term of sin(t)/t and (1-cos(t))/t^2 at most half an ulp of the value
# (f64 / f32), 3 digits rounded down (derive/series.py)
_JR_SMALL_F64 = 6.54e-05
# |phi|^2: first omitted term of (t-sin(t))/t^3 at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_JR_SERIES_F64 = 2.07
# |phi|^2: first omitted term of (t/2)cot(t/2) at most half an ulp of the value (f64 / f32), 3
# digits rounded down (derive/series.py)
_JRINV_SMALL_F64 = 0.000118
# |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
# f32), 3 digits rounded down (derive/series.py)
_JRINV_SERIES_F64 = 2.34
# two vectors: |u x w|^2 at most one ulp of 1 squared, 2^(2-2p): no axis in the data
_ANTIPARALLEL_F64 = 4.930380657631324e-32


# ---------------------------------------------------------------- skew
def _skew(v0, v1, v2):
    """Scalar body of skew: row-major input entries -> row-major outputs."""
    return (0, -v2, v1, v2, 0, -v0, -v1, v0, 0)


def skew(v):
    """Skew-symmetric cross-product matrix, [v]x b = v x b.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all v.  Seed equation: 41.

    Args:
        v: 3x1 column vector, vector.

    Returns:
        S: 3x3 matrix, row-major semantics, [v]x.
    """
    return _run("skew", (v,))


# ---------------------------------------------------------------- rodrigues_rotate
def _rodrigues_rotate(k0, k1, k2, theta, v0, v1, v2):
    """Scalar body of rodrigues_rotate: row-major input entries -> row-major outputs."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    h = ca.sin(theta/2)
    oc = 2*h**2
    d = oc*(k0*v0 + k1*v1 + k2*v2)
    return (c*v0 + d*k0 + s*(k1*v2 - k2*v1), c*v1 + d*k1 + s*(-k0*v2 + k2*v0), c*v2 + d*k2 + s*(k0*v1 - k1*v0))


def rodrigues_rotate(k, theta, v):
    """Rotate v by theta about the unit axis k (Rodrigues).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 1, 10.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].
        v: 3x1 column vector, vector.

    Returns:
        v_rot: 3x1 column vector, rotated vector.
    """
    return _run("rodrigues_rotate", (k, theta, v,))


# ---------------------------------------------------------------- axis_angle_to_dcm
def _axis_angle_to_dcm(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_dcm: row-major input entries -> row-major outputs."""
    s = ca.sin(theta)
    h = ca.sin(theta/2)
    oc = 2*h**2
    zt7 = k1*k2*oc
    zt0 = 1 - oc
    zt1 = k2*s
    zt2 = k0*oc
    zt3 = k1*zt2
    zt4 = k1*s
    zt5 = k2*zt2
    zt6 = k0*s
    return (k0**2*oc + zt0, -zt1 + zt3, zt4 + zt5, zt1 + zt3, k1**2*oc + zt0, -zt6 + zt7, -zt4 + zt5, zt6 + zt7, k2**2*oc + zt0)


def axis_angle_to_dcm(k, theta):
    """DCM of the rotation by theta about the unit axis k.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 2.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("axis_angle_to_dcm", (k, theta,))


# ---------------------------------------------------------------- axis_angle_to_quat
def _axis_angle_to_quat(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_quat: row-major input entries -> row-major outputs."""
    zt0 = theta/2
    c = ca.cos(zt0)
    s = ca.sin(zt0)
    return (c, k0*s, k1*s, k2*s)


def axis_angle_to_quat(k, theta):
    """Quaternion cos(theta/2) + k sin(theta/2).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |k| = 1.  Seed equation: 29, 30.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("axis_angle_to_quat", (k, theta,))


# ---------------------------------------------------------------- quat_to_dcm
def _quat_to_dcm(q0, q1, q2, q3):
    """Scalar body of quat_to_dcm: row-major input entries -> row-major outputs."""
    t1 = 2*q1
    t2 = 2*q2
    t3 = 2*q3
    zt6 = q1*t2
    zt7 = q1*t3
    zt8 = q2*t3
    zt0 = q2*t2
    zt1 = q3*t3 - 1
    zt2 = q0*t3
    zt3 = q0*t2
    zt4 = q1*t1
    zt5 = q0*t1
    return (-zt0 - zt1, -zt2 + zt6, zt3 + zt7, zt2 + zt6, -zt1 - zt4, -zt5 + zt8, -zt3 + zt7, zt5 + zt8, -zt0 - zt4 + 1)


def quat_to_dcm(q):
    """DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("quat_to_dcm", (q,))


# ---------------------------------------------------------------- quat_multiply
def _quat_multiply(p0, p1, p2, p3, q0, q1, q2, q3):
    """Scalar body of quat_multiply: row-major input entries -> row-major outputs."""
    return (p0*q0 - p1*q1 - p2*q2 - p3*q3, p0*q1 + p1*q0 + p2*q3 - p3*q2, p0*q2 - p1*q3 + p2*q0 + p3*q1, p0*q3 + p1*q2 - p2*q1 + p3*q0)


def quat_multiply(p, q):
    """Hamilton product p (x) q.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all p, q.  Seed equation: 32.

    Args:
        p: 4x1 column vector, unit quaternion [w, x, y, z].
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        r: 4x1 column vector, p (x) q.
    """
    return _run("quat_multiply", (p, q,))


# ---------------------------------------------------------------- quat_conjugate
def _quat_conjugate(q0, q1, q2, q3):
    """Scalar body of quat_conjugate: row-major input entries -> row-major outputs."""
    return (q0, -q1, -q2, -q3)


def quat_conjugate(q):
    """Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all q.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        qc: 4x1 column vector, q*.
    """
    return _run("quat_conjugate", (q,))


# ---------------------------------------------------------------- quat_normalize
def _quat_normalize(q0, q1, q2, q3):
    """Scalar body of quat_normalize: row-major input entries -> row-major outputs."""
    n2r = q0**2 + q1**2 + q2**2 + q3**2
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select b0, b1, b2, b3, n2: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    b0 = ca.if_else(cond1_0, q0, u0)
    b1 = ca.if_else(cond1_0, q1, u1)
    b2 = ca.if_else(cond1_0, q2, u2)
    b3 = ca.if_else(cond1_0, q3, u3)
    n2 = ca.if_else(cond1_0, n2r, u0**2 + u1**2 + u2**2 + u3**2)
    inv = 1/ca.sqrt(n2)
    return (b0*inv, b1*inv, b2*inv, b3*inv)


def quat_normalize(q):
    """q / |q|.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: q != 0 (any finite scale).  Seed equation: 30.

    Args:
        q: 4x1 column vector, non-zero quaternion.

    Returns:
        qn: 4x1 column vector, q / |q|.
    """
    return _run("quat_normalize", (q,))


# ---------------------------------------------------------------- quat_rotate
def _quat_rotate(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_rotate: row-major input entries -> row-major outputs."""
    tx = q2*v2 - q3*v1
    ty = -q1*v2 + q3*v0
    tz = q1*v1 - q2*v0
    sx = q0*tx + q2*tz - q3*ty
    sy = q0*ty - q1*tz + q3*tx
    sz = q0*tz + q1*ty - q2*tx
    gx = sx + v0/2
    gy = sy + v1/2
    gz = sz + v2/2
    return (2*gx, 2*gy, 2*gz)


def quat_rotate(q, v):
    """Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x v) + u x (u x v) (one rounding, no intermediate overflow).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        v_rot: 3x1 column vector, q (x) v (x) q*.
    """
    return _run("quat_rotate", (q, v,))


# ---------------------------------------------------------------- dcm_to_quat
def _dcm_to_quat(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_quat: row-major input entries -> row-major outputs."""
    zt0 = R11 + R22
    sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0
    hp = R00 + 1
    hs = zt0
    hm = 1 - R00
    hd = R11 - R22
    t0 = hp + hs
    t1 = hp - hs
    t2 = hd + hm
    t3 = -hd + hm
    # select qw, qx, qy, qz: q0 largest | q1 largest | q2 largest | q3 largest
    cond0_0 = ca.logic_and((t0 >= t1), ca.logic_and((t0 >= t2), (t0 >= t3)))  # q0 largest
    cond0_1 = ca.logic_and((t1 >= t2), (t1 >= t3))  # q1 largest
    cond0_2 = (t2 >= t3)  # q2 largest
    t0_safe0_0 = ca.if_else(cond0_0, t0, 1)
    zt1 = ca.sqrt(t0_safe0_0)
    zt2 = 1/(2*zt1)
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # q1 largest
    t1_safe0_1 = ca.if_else(taken0_1, t1, 1)
    zt3 = ca.sqrt(t1_safe0_1)
    zt4 = 1/(2*zt3)
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # q2 largest
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    zt5 = ca.sqrt(t2_safe0_2)
    zt6 = 1/(2*zt5)
    taken0_3 = ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2)))  # q3 largest
    t3_safe0_3 = ca.if_else(taken0_3, t3, 1)
    zt7 = ca.sqrt(t3_safe0_3)
    zt8 = 1/(2*zt7)
    qw = ca.if_else(cond0_0, zt1/2, ca.if_else(cond0_1, zt4*(-R12 + R21), ca.if_else(cond0_2, zt6*(R02 - R20), zt8*(-R01 + R10))))
    qx = ca.if_else(cond0_0, zt2*(-R12 + R21), ca.if_else(cond0_1, zt3/2, ca.if_else(cond0_2, zt6*(R01 + R10), zt8*(R02 + R20))))
    qy = ca.if_else(cond0_0, zt2*(R02 - R20), ca.if_else(cond0_1, zt4*(R01 + R10), ca.if_else(cond0_2, zt5/2, zt8*(R12 + R21))))
    qz = ca.if_else(cond0_0, zt2*(-R01 + R10), ca.if_else(cond0_1, zt4*(R02 + R20), ca.if_else(cond0_2, zt6*(R12 + R21), zt7/2)))
    # select w, x, y, z: w < 0 | w >= 0 | non-finite entry: NaN
    cond1_0 = ca.logic_and((qw < 0), (ca.fabs(sum9) <= 9))  # w < 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # w >= 0
    w = ca.if_else(cond1_0, -qw, ca.if_else(cond1_1, qw, float("nan")))
    x = ca.if_else(cond1_0, -qx, ca.if_else(cond1_1, qx, float("nan")))
    y = ca.if_else(cond1_0, -qy, ca.if_else(cond1_1, qy, float("nan")))
    z = ca.if_else(cond1_0, -qz, ca.if_else(cond1_1, qz, float("nan")))
    return (w, x, y, z)


def dcm_to_quat(R):
    """Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2, 4y^2, 4z^2), w >= 0; exact at 180 degrees.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 31 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        q: 4x1 column vector, quaternion [w, x, y, z], w >= 0.
    """
    return _run("dcm_to_quat", (R,))


# ---------------------------------------------------------------- rotvec_to_quat
def _rotvec_to_quat(phi0, phi1, phi2):
    """Scalar body of rotvec_to_quat: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    # select u0, u1, u2, mh: |phi|^2 finite: unused
    u0 = 0
    u1 = 0
    u2 = 0
    mh = 0
    # select w, x, y, z: Taylor | closed form
    cond1_0 = (t2 < _ROTVEC_SMALL_F64)  # Taylor
    zt4 = t2*(t2/3840 - 1/48) + 1/2
    taken1_1 = ca.logic_not(cond1_0)  # closed form
    t2_safe1_1 = ca.if_else(taken1_1, t2, 1)
    zt5 = ca.sqrt(t2_safe1_1)
    zt6 = zt5/2
    zt7 = ca.sin(zt6)/zt5
    w = ca.if_else(cond1_0, t2*(t2/384 - 1/8) + 1, ca.cos(zt6))
    x = ca.if_else(cond1_0, phi0*zt4, phi0*zt7)
    y = ca.if_else(cond1_0, phi1*zt4, phi1*zt7)
    z = ca.if_else(cond1_0, phi2*zt4, phi2*zt7)
    return (w, x, y, z)


def rotvec_to_quat(phi):
    """Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], Taylor form below the derived switch point.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.  Seed equation: 29, 23.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        q: 4x1 column vector, unit quaternion [w, x, y, z], w = cos(|phi|/2).
    """
    return _run("rotvec_to_quat", (phi,))


# ---------------------------------------------------------------- rotvec_to_dcm
def _rotvec_to_dcm(phi0, phi1, phi2):
    """Scalar body of rotvec_to_dcm: row-major input entries -> row-major outputs."""
    qw, qx, qy, qz = _rotvec_to_quat(phi0, phi1, phi2)
    r0, r1, r2, r3, r4, r5, r6, r7, r8 = _quat_to_dcm(qw, qx, qy, qz)
    return (r0, r1, r2, r3, r4, r5, r6, r7, r8)


def rotvec_to_dcm(phi):
    """DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, evaluated as R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.  Seed equation: 22, 24, 37.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("rotvec_to_dcm", (phi,))


# ---------------------------------------------------------------- rotvec_to_dcm_small
def _rotvec_to_dcm_small(phi0, phi1, phi2):
    """Scalar body of rotvec_to_dcm_small: row-major input entries -> row-major outputs."""
    return (1, -phi2, phi1, phi2, 1, -phi0, -phi1, phi0, 1)


def rotvec_to_dcm_small(phi):
    """First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: small |phi|.  Seed equation: 25 (approximation).

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("rotvec_to_dcm_small", (phi,))


# ---------------------------------------------------------------- quat_to_rotvec
def _quat_to_rotvec(q0, q1, q2, q3):
    """Scalar body of quat_to_rotvec: row-major input entries -> row-major outputs."""
    # select a0, a1, a2, a3: w < 0 | w >= 0
    cond0_0 = (q0 < 0)  # w < 0
    a0 = ca.if_else(cond0_0, -q0, q0)
    a1 = ca.if_else(cond0_0, -q1, q1)
    a2 = ca.if_else(cond0_0, -q2, q2)
    a3 = ca.if_else(cond0_0, -q3, q3)
    ww = a0**2
    vv = a1**2 + a2**2 + a3**2
    n2r = vv + ww
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4 + ca.fabs(a3)/4)
    u0 = a0*zt1
    u1 = a1*zt1
    u2 = a2*zt1
    u3 = a3*zt1
    # select b0, b1, b2, b3, w2, s2: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    b0 = ca.if_else(cond2_0, a0, u0)
    b1 = ca.if_else(cond2_0, a1, u1)
    b2 = ca.if_else(cond2_0, a2, u2)
    b3 = ca.if_else(cond2_0, a3, u3)
    w2 = ca.if_else(cond2_0, ww, u0**2)
    s2 = ca.if_else(cond2_0, vv, u1**2 + u2**2 + u3**2)
    # select f: Taylor | closed form
    cond3_0 = (s2 < _ATAN_SMALL_F64*w2)  # Taylor
    b0_safe3_0 = ca.if_else(cond3_0, b0, 1)
    w2_safe3_0 = ca.if_else(cond3_0, w2, 1)
    zt2 = s2/w2_safe3_0
    taken3_1 = ca.logic_not(cond3_0)  # closed form
    s2_safe3_1 = ca.if_else(taken3_1, s2, 1)
    zt3 = ca.sqrt(s2_safe3_1)
    f = ca.if_else(cond3_0, 2*(zt2*(zt2/5 - 1/3) + 1)/b0_safe3_0, 2*ca.atan2(zt3, b0)/zt3)
    return (b1*f, b2*f, b3*f)


def quat_to_rotvec(q):
    """Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0 and pi; Taylor form of atan(u)/u below the derived switch point).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 29, 30 (inverted).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        phi: 3x1 column vector, rotation vector, |phi| <= pi.
    """
    return _run("quat_to_rotvec", (q,))


# ---------------------------------------------------------------- dcm_to_rotvec
def _dcm_to_rotvec(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_rotvec: row-major input entries -> row-major outputs."""
    qw, qx, qy, qz = _dcm_to_quat(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    p0, p1, p2 = _quat_to_rotvec(qw, qx, qy, qz)
    return (p0, p1, p2)


def dcm_to_rotvec(R):
    """Rotation vector of a DCM, via the branch-safe quaternion.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 24 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        phi: 3x1 column vector, rotation vector, |phi| <= pi.
    """
    return _run("dcm_to_rotvec", (R,))


# ---------------------------------------------------------------- euler_xyz_to_dcm
def _euler_xyz_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_xyz_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    zt3 = ca.sin(angles1)
    zt4 = ca.cos(angles0)
    zt9 = zt1*zt4
    zt5 = zt2*zt4
    zt6 = ca.sin(angles0)
    zt7 = zt1*zt6
    zt8 = zt2*zt6
    return (zt0*zt1, -zt0*zt2, zt3, zt3*zt7 + zt5, -zt3*zt8 + zt9, -zt0*zt6, -zt3*zt9 + zt8, zt3*zt5 + zt7, zt0*zt4)


def euler_xyz_to_dcm(angles):
    """DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_xyz_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_xyz_to_quat
def _euler_xyz_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_xyz_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles0/2
    zt1 = ca.sin(zt0)
    zt2 = angles1/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt0)
    zt8 = ca.cos(zt2)
    zt9 = ca.cos(zt4)
    zt10 = zt5*zt8
    return (-zt1*zt6 + zt7*zt8*zt9, zt1*zt8*zt9 + zt6*zt7, -zt1*zt10 + zt3*zt7*zt9, zt1*zt3*zt9 + zt10*zt7)


def euler_xyz_to_quat(angles):
    """Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_xyz_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xyz
def _quat_to_euler_xyz(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyz: row-major input entries -> row-major outputs."""
    p1 = q0 + q2
    p2 = q1 + q3
    m1 = q0 - q2
    m2 = q1 - q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u2
    zt3 = u1 + u3
    zt4 = u0 - u2
    zt5 = u1 - u3
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M2_safe2_2*P1_safe2_2
    zt8 = M1_safe2_2*P1_safe2_2
    zt9 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt7, zt8 - zt9)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt6 - zt7, zt8 + zt9)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_xyz(q):
    """Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic xyz angles.
    """
    return _run("quat_to_euler_xyz", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xyz
def _dcm_to_euler_xyz(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xyz: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(R02, n1), ca.if_else(cond0_1, ca.atan2(R02, n1), float("nan")))
    r1 = ca.atan2(R20*s3 + R21*c3, R10*s3 + R11*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_xyz(R):
    """Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic xyz angles.
    """
    return _run("dcm_to_euler_xyz", (R,))


# ---------------------------------------------------------------- euler_xzy_to_dcm
def _euler_xzy_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_xzy_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles1)
    zt3 = ca.sin(angles2)
    zt4 = ca.sin(angles0)
    zt5 = zt3*zt4
    zt6 = ca.cos(angles0)
    zt9 = zt3*zt6
    zt7 = zt1*zt6
    zt8 = zt1*zt4
    return (zt0*zt1, -zt2, zt0*zt3, zt2*zt7 + zt5, zt0*zt6, zt2*zt9 - zt8, zt2*zt8 - zt9, zt0*zt4, zt2*zt5 + zt7)


def euler_xzy_to_dcm(angles):
    """DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_xzy_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_xzy_to_quat
def _euler_xzy_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_xzy_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles0/2
    zt1 = ca.sin(zt0)
    zt2 = angles1/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt0)
    zt8 = ca.cos(zt2)
    zt9 = ca.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (zt1*zt6 + zt10*zt7, zt1*zt10 - zt6*zt7, -zt1*zt11 + zt5*zt7*zt8, zt1*zt5*zt8 + zt11*zt7)


def euler_xzy_to_quat(angles):
    """Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_xzy_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xzy
def _quat_to_euler_xzy(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzy: row-major input entries -> row-major outputs."""
    p1 = q0 + q3
    p2 = q1 - q2
    m1 = q0 - q3
    m2 = q1 + q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u3
    zt3 = u1 - u2
    zt4 = u0 - u3
    zt5 = u1 + u2
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt9 = M2_safe2_2*P1_safe2_2
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M1_safe2_2*P1_safe2_2
    zt8 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt9, zt7 - zt8)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(-zt6 + zt9, zt7 + zt8)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_xzy(q):
    """Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic xzy angles.
    """
    return _run("quat_to_euler_xzy", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xzy
def _dcm_to_euler_xzy(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xzy: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(-R01, n1), ca.if_else(cond0_1, ca.atan2(-R01, n1), float("nan")))
    r1 = ca.atan2(R10*s3 - R12*c3, -R20*s3 + R22*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_xzy(R):
    """Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic xzy angles.
    """
    return _run("dcm_to_euler_xzy", (R,))


# ---------------------------------------------------------------- euler_yxz_to_dcm
def _euler_yxz_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_yxz_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles1)
    zt4 = ca.sin(angles0)
    zt5 = ca.sin(angles2)
    zt9 = zt0*zt5
    zt6 = zt4*zt5
    zt7 = zt1*zt4
    zt8 = ca.cos(angles1)
    return (zt2 + zt3*zt6, zt3*zt7 - zt9, zt4*zt8, zt5*zt8, zt1*zt8, -zt3, zt3*zt9 - zt7, zt2*zt3 + zt6, zt0*zt8)


def euler_yxz_to_dcm(angles):
    """DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_yxz_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_yxz_to_quat
def _euler_yxz_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_yxz_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.sin(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt0)
    zt8 = ca.cos(zt2)
    zt9 = ca.cos(zt4)
    zt10 = zt8*zt9
    zt11 = zt3*zt9
    return (zt1*zt6 + zt10*zt7, zt1*zt10 + zt6*zt7, -zt1*zt5*zt8 + zt11*zt7, -zt1*zt11 + zt5*zt7*zt8)


def euler_yxz_to_quat(angles):
    """Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_yxz_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yxz
def _quat_to_euler_yxz(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxz: row-major input entries -> row-major outputs."""
    p1 = q0 + q1
    p2 = q2 - q3
    m1 = q0 - q1
    m2 = q2 + q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u1
    zt3 = u2 - u3
    zt4 = u0 - u1
    zt5 = u2 + u3
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt9 = M2_safe2_2*P1_safe2_2
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M1_safe2_2*P1_safe2_2
    zt8 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt9, zt7 - zt8)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(-zt6 + zt9, zt7 + zt8)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_yxz(q):
    """Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic yxz angles.
    """
    return _run("quat_to_euler_yxz", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yxz
def _dcm_to_euler_yxz(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yxz: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(-R12, n1), ca.if_else(cond0_1, ca.atan2(-R12, n1), float("nan")))
    r1 = ca.atan2(-R20*c3 + R21*s3, R00*c3 - R01*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_yxz(R):
    """Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic yxz angles.
    """
    return _run("dcm_to_euler_yxz", (R,))


# ---------------------------------------------------------------- euler_yzx_to_dcm
def _euler_yzx_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_yzx_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles1)
    zt2 = ca.sin(angles0)
    zt3 = ca.sin(angles2)
    zt4 = zt2*zt3
    zt5 = ca.sin(angles1)
    zt6 = ca.cos(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (zt0*zt1, zt4 - zt5*zt9, zt5*zt8 + zt7, zt5, zt1*zt6, -zt1*zt3, -zt1*zt2, zt5*zt7 + zt8, -zt4*zt5 + zt9)


def euler_yzx_to_dcm(angles):
    """DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_yzx_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_yzx_to_quat
def _euler_yzx_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_yzx_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.sin(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles1/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt2)
    zt8 = ca.cos(zt4)
    zt9 = ca.cos(zt0)
    zt10 = zt3*zt8
    return (-zt1*zt6 + zt7*zt8*zt9, zt1*zt7*zt8 + zt6*zt9, zt1*zt5*zt7 + zt10*zt9, -zt1*zt10 + zt5*zt7*zt9)


def euler_yzx_to_quat(angles):
    """Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_yzx_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yzx
def _quat_to_euler_yzx(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzx: row-major input entries -> row-major outputs."""
    p1 = q0 + q3
    p2 = q1 + q2
    m1 = q0 - q3
    m2 = -q1 + q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u3
    zt3 = u1 + u2
    zt4 = u0 - u3
    zt5 = -u1 + u2
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M2_safe2_2*P1_safe2_2
    zt8 = M1_safe2_2*P1_safe2_2
    zt9 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt7, zt8 - zt9)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt6 - zt7, zt8 + zt9)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_yzx(q):
    """Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic yzx angles.
    """
    return _run("quat_to_euler_yzx", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yzx
def _dcm_to_euler_yzx(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yzx: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(R10, n1), ca.if_else(cond0_1, ca.atan2(R10, n1), float("nan")))
    r1 = ca.atan2(R01*s3 + R02*c3, R21*s3 + R22*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_yzx(R):
    """Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic yzx angles.
    """
    return _run("dcm_to_euler_yzx", (R,))


# ---------------------------------------------------------------- euler_zxy_to_dcm
def _euler_zxy_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_zxy_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles2)
    zt9 = zt0*zt1
    zt2 = ca.sin(angles1)
    zt3 = ca.sin(angles0)
    zt4 = ca.sin(angles2)
    zt5 = zt3*zt4
    zt6 = ca.cos(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (-zt2*zt5 + zt9, -zt3*zt6, zt2*zt8 + zt7, zt2*zt7 + zt8, zt0*zt6, -zt2*zt9 + zt5, -zt4*zt6, zt2, zt1*zt6)


def euler_zxy_to_dcm(angles):
    """DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 35.

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_zxy_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_zxy_to_quat
def _euler_zxy_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_zxy_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.sin(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt2)
    zt8 = ca.cos(zt0)
    zt9 = ca.cos(zt4)
    zt10 = zt3*zt9
    zt11 = zt5*zt7
    return (-zt1*zt6 + zt7*zt8*zt9, zt1*zt7*zt9 - zt6*zt8, zt1*zt10 + zt11*zt8, zt1*zt11 + zt10*zt8)


def euler_zxy_to_quat(angles):
    """Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 36.

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_zxy_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zxy
def _quat_to_euler_zxy(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxy: row-major input entries -> row-major outputs."""
    p1 = q0 + q1
    p2 = q2 + q3
    m1 = q0 - q1
    m2 = -q2 + q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u1
    zt3 = u2 + u3
    zt4 = u0 - u1
    zt5 = -u2 + u3
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M2_safe2_2*P1_safe2_2
    zt8 = M1_safe2_2*P1_safe2_2
    zt9 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt7, zt8 - zt9)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt6 - zt7, zt8 + zt9)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_zxy(q):
    """Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic zxy angles.
    """
    return _run("quat_to_euler_zxy", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zxy
def _dcm_to_euler_zxy(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zxy: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(R21, n1), ca.if_else(cond0_1, ca.atan2(R21, n1), float("nan")))
    r1 = ca.atan2(R10*c3 + R12*s3, R00*c3 + R02*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_zxy(R):
    """Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 35 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic zxy angles.
    """
    return _run("dcm_to_euler_zxy", (R,))


# ---------------------------------------------------------------- euler_zyx_to_dcm
def _euler_zyx_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_zyx_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles1)
    zt2 = ca.sin(angles0)
    zt3 = ca.cos(angles2)
    zt4 = zt2*zt3
    zt5 = ca.sin(angles1)
    zt6 = ca.sin(angles2)
    zt9 = zt0*zt6
    zt7 = zt2*zt6
    zt8 = zt0*zt3
    return (zt0*zt1, -zt4 + zt5*zt9, zt5*zt8 + zt7, zt1*zt2, zt5*zt7 + zt8, zt4*zt5 - zt9, -zt5, zt1*zt6, zt1*zt3)


def euler_zyx_to_dcm(angles):
    """DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_zyx_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_zyx_to_quat
def _euler_zyx_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_zyx_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.sin(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles1/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt0)
    zt8 = ca.cos(zt2)
    zt9 = ca.cos(zt4)
    zt12 = zt8*zt9
    zt10 = zt3*zt9
    zt11 = zt5*zt8
    return (zt1*zt6 + zt12*zt7, zt1*zt12 - zt6*zt7, zt1*zt10 + zt11*zt7, -zt1*zt11 + zt10*zt7)


def euler_zyx_to_quat(angles):
    """Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_zyx_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zyx
def _quat_to_euler_zyx(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyx: row-major input entries -> row-major outputs."""
    p1 = q0 + q2
    p2 = -q1 + q3
    m1 = q0 - q2
    m2 = q1 + q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt2 = u0 + u2
    zt3 = -u1 + u3
    zt4 = u0 - u2
    zt5 = u1 + u3
    P1 = ca.if_else(cond1_0, p1, zt2)
    P2 = ca.if_else(cond1_0, p2, zt3)
    M1 = ca.if_else(cond1_0, m1, zt4)
    M2 = ca.if_else(cond1_0, m2, zt5)
    sP = ca.if_else(cond1_0, sPr, zt2**2 + zt3**2)
    sM = ca.if_else(cond1_0, sMr, zt4**2 + zt5**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nP, nM) - ca.pi/2
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt9 = M2_safe2_2*P1_safe2_2
    zt6 = M1_safe2_2*P2_safe2_2
    zt7 = M1_safe2_2*P1_safe2_2
    zt8 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt6 + zt9, zt7 - zt8)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(-zt6 + zt9, zt7 + zt8)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_zyx(q):
    """Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (generalised).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic zyx angles.
    """
    return _run("quat_to_euler_zyx", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zyx
def _dcm_to_euler_zyx(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zyx: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(-R20, n1), ca.if_else(cond0_1, ca.atan2(-R20, n1), float("nan")))
    r1 = ca.atan2(-R01*c3 + R02*s3, R11*c3 - R12*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_zyx(R):
    """Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic zyx angles.
    """
    return _run("dcm_to_euler_zyx", (R,))


# ---------------------------------------------------------------- euler_xyx_to_dcm
def _euler_xyx_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_xyx_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.sin(angles2)
    zt3 = ca.cos(angles2)
    zt4 = ca.sin(angles0)
    zt5 = ca.cos(angles0)
    zt6 = zt2*zt4
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (zt0, zt1*zt2, zt1*zt3, zt1*zt4, -zt0*zt6 + zt3*zt5, -zt0*zt8 - zt7, -zt1*zt5, zt0*zt7 + zt8, zt0*zt3*zt5 - zt6)


def euler_xyx_to_dcm(angles):
    """DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_xyx_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_xyx_to_quat
def _euler_xyx_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_xyx_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.sin(zt0)
    zt2 = angles1/2
    zt3 = ca.cos(zt2)
    zt4 = angles0/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt4)
    zt8 = ca.cos(zt0)
    zt9 = ca.sin(zt2)
    zt10 = zt1*zt9
    zt11 = zt8*zt9
    return (-zt1*zt6 + zt3*zt7*zt8, zt1*zt3*zt7 + zt6*zt8, zt10*zt5 + zt11*zt7, -zt10*zt7 + zt11*zt5)


def euler_xyx_to_quat(angles):
    """Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_xyx_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xyx
def _quat_to_euler_xyx(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyx: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u1)
    M1 = ca.if_else(cond1_0, m1, u2)
    M2 = ca.if_else(cond1_0, m2, u3)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u1**2)
    sM = ca.if_else(cond1_0, sMr, u2**2 + u3**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_xyx(q):
    """Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic xyx angles.
    """
    return _run("quat_to_euler_xyx", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xyx
def _dcm_to_euler_xyx(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xyx: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R00), ca.if_else(cond0_1, ca.atan2(n1, R00), float("nan")))
    r1 = ca.atan2(R21*c3 - R22*s3, R11*c3 - R12*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_xyx(R):
    """Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic xyx angles.
    """
    return _run("dcm_to_euler_xyx", (R,))


# ---------------------------------------------------------------- euler_xzx_to_dcm
def _euler_xzx_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_xzx_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    zt4 = ca.cos(angles0)
    zt5 = ca.sin(angles0)
    zt6 = zt3*zt5
    zt7 = zt2*zt5
    zt8 = zt3*zt4
    return (zt0, -zt1*zt2, zt1*zt3, zt1*zt4, zt0*zt2*zt4 - zt6, -zt0*zt8 - zt7, zt1*zt5, zt0*zt7 + zt8, -zt0*zt6 + zt2*zt4)


def euler_xzx_to_dcm(angles):
    """DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_xzx_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_xzx_to_quat
def _euler_xzx_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_xzx_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.sin(zt0)
    zt2 = angles1/2
    zt3 = ca.cos(zt2)
    zt4 = angles0/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt4)
    zt8 = ca.cos(zt0)
    zt9 = ca.sin(zt2)
    zt11 = zt7*zt9
    zt10 = zt5*zt9
    return (-zt1*zt6 + zt3*zt7*zt8, zt1*zt3*zt7 + zt6*zt8, zt1*zt11 - zt10*zt8, zt1*zt10 + zt11*zt8)


def euler_xzx_to_quat(angles):
    """Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_xzx_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xzx
def _quat_to_euler_xzx(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzx: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u1)
    M1 = ca.if_else(cond1_0, m1, u3)
    M2 = ca.if_else(cond1_0, m2, -u2)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u1**2)
    sM = ca.if_else(cond1_0, sMr, u2**2 + u3**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_xzx(q):
    """Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic xzx angles.
    """
    return _run("quat_to_euler_xzx", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xzx
def _dcm_to_euler_xzx(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xzx: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R00), ca.if_else(cond0_1, ca.atan2(n1, R00), float("nan")))
    r1 = ca.atan2(-R11*s3 - R12*c3, R21*s3 + R22*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_xzx(R):
    """Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic xzx angles.
    """
    return _run("dcm_to_euler_xzx", (R,))


# ---------------------------------------------------------------- euler_yxy_to_dcm
def _euler_yxy_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_yxy_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles2)
    zt9 = zt0*zt1
    zt2 = ca.cos(angles1)
    zt3 = ca.sin(angles0)
    zt4 = ca.sin(angles2)
    zt5 = zt3*zt4
    zt6 = ca.sin(angles1)
    zt7 = zt0*zt4
    zt8 = zt1*zt3
    return (-zt2*zt5 + zt9, zt3*zt6, zt2*zt8 + zt7, zt4*zt6, zt2, -zt1*zt6, -zt2*zt7 - zt8, zt0*zt6, zt2*zt9 - zt5)


def euler_yxy_to_dcm(angles):
    """DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_yxy_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_yxy_to_quat
def _euler_yxy_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_yxy_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt2)
    zt8 = ca.cos(zt4)
    zt9 = ca.sin(zt0)
    zt10 = zt3*zt8
    return (-zt1*zt6 + zt1*zt7*zt8, zt6*zt9 + zt7*zt8*zt9, zt1*zt10 + zt1*zt5*zt7, -zt10*zt9 + zt5*zt7*zt9)


def euler_yxy_to_quat(angles):
    """Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_yxy_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yxy
def _quat_to_euler_yxy(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxy: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u2)
    M1 = ca.if_else(cond1_0, m1, u1)
    M2 = ca.if_else(cond1_0, m2, -u3)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u2**2)
    sM = ca.if_else(cond1_0, sMr, u1**2 + u3**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_yxy(q):
    """Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic yxy angles.
    """
    return _run("quat_to_euler_yxy", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yxy
def _dcm_to_euler_yxy(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yxy: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R11), ca.if_else(cond0_1, ca.atan2(n1, R11), float("nan")))
    r1 = ca.atan2(-R20*c3 - R22*s3, R00*c3 + R02*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_yxy(R):
    """Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic yxy angles.
    """
    return _run("dcm_to_euler_yxy", (R,))


# ---------------------------------------------------------------- euler_yzy_to_dcm
def _euler_yzy_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_yzy_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.sin(angles2)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles0)
    zt4 = ca.cos(angles1)
    zt5 = ca.cos(angles2)
    zt6 = ca.sin(angles1)
    zt7 = zt0*zt5
    zt8 = zt1*zt3
    return (-zt2 + zt3*zt4*zt5, -zt3*zt6, zt4*zt8 + zt7, zt5*zt6, zt4, zt1*zt6, -zt4*zt7 - zt8, zt0*zt6, -zt2*zt4 + zt3*zt5)


def euler_yzy_to_dcm(angles):
    """DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_yzy_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_yzy_to_quat
def _euler_yzy_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_yzy_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.sin(zt0)
    zt2 = angles1/2
    zt3 = ca.cos(zt2)
    zt4 = angles0/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt4)
    zt8 = ca.cos(zt0)
    zt9 = ca.sin(zt2)
    zt10 = zt8*zt9
    zt11 = zt1*zt9
    return (-zt1*zt6 + zt3*zt7*zt8, zt10*zt5 - zt11*zt7, zt1*zt3*zt7 + zt6*zt8, zt10*zt7 + zt11*zt5)


def euler_yzy_to_quat(angles):
    """Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_yzy_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yzy
def _quat_to_euler_yzy(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzy: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u2)
    M1 = ca.if_else(cond1_0, m1, u3)
    M2 = ca.if_else(cond1_0, m2, u1)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u2**2)
    sM = ca.if_else(cond1_0, sMr, u1**2 + u3**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_yzy(q):
    """Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic yzy angles.
    """
    return _run("quat_to_euler_yzy", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yzy
def _dcm_to_euler_yzy(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yzy: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R11), ca.if_else(cond0_1, ca.atan2(n1, R11), float("nan")))
    r1 = ca.atan2(-R00*s3 + R02*c3, -R20*s3 + R22*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_yzy(R):
    """Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic yzy angles.
    """
    return _run("dcm_to_euler_yzy", (R,))


# ---------------------------------------------------------------- euler_zxz_to_dcm
def _euler_zxz_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_zxz_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles0)
    zt1 = ca.cos(angles2)
    zt9 = zt0*zt1
    zt2 = ca.cos(angles1)
    zt3 = ca.sin(angles0)
    zt4 = ca.sin(angles2)
    zt5 = zt3*zt4
    zt6 = zt0*zt4
    zt7 = zt1*zt3
    zt8 = ca.sin(angles1)
    return (-zt2*zt5 + zt9, -zt2*zt7 - zt6, zt3*zt8, zt2*zt6 + zt7, zt2*zt9 - zt5, -zt0*zt8, zt4*zt8, zt1*zt8, zt2)


def euler_zxz_to_dcm(angles):
    """DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_zxz_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_zxz_to_quat
def _euler_zxz_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_zxz_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt2)
    zt8 = ca.cos(zt4)
    zt9 = ca.sin(zt0)
    zt10 = zt3*zt8
    zt11 = zt5*zt7
    return (-zt1*zt6 + zt1*zt7*zt8, zt6*zt9 + zt7*zt8*zt9, zt10*zt9 - zt11*zt9, zt1*zt10 + zt1*zt11)


def euler_zxz_to_quat(angles):
    """Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_zxz_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zxz
def _quat_to_euler_zxz(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxz: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u3)
    M1 = ca.if_else(cond1_0, m1, u1)
    M2 = ca.if_else(cond1_0, m2, u2)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u3**2)
    sM = ca.if_else(cond1_0, sMr, u1**2 + u2**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_zxz(q):
    """Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic zxz angles.
    """
    return _run("quat_to_euler_zxz", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zxz
def _dcm_to_euler_zxz(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zxz: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R22), ca.if_else(cond0_1, ca.atan2(n1, R22), float("nan")))
    r1 = ca.atan2(R10*c3 - R11*s3, R00*c3 - R01*s3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_zxz(R):
    """Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic zxz angles.
    """
    return _run("dcm_to_euler_zxz", (R,))


# ---------------------------------------------------------------- euler_zyz_to_dcm
def _euler_zyz_to_dcm(angles0, angles1, angles2):
    """Scalar body of euler_zyz_to_dcm: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.sin(angles2)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles0)
    zt4 = ca.cos(angles1)
    zt5 = ca.cos(angles2)
    zt6 = zt0*zt5
    zt7 = zt1*zt3
    zt8 = ca.sin(angles1)
    return (-zt2 + zt3*zt4*zt5, -zt4*zt7 - zt6, zt3*zt8, zt4*zt6 + zt7, -zt2*zt4 + zt3*zt5, zt0*zt8, -zt5*zt8, zt1*zt8, zt4)


def euler_zyz_to_dcm(angles):
    """DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("euler_zyz_to_dcm", (angles,))


# ---------------------------------------------------------------- euler_zyz_to_quat
def _euler_zyz_to_quat(angles0, angles1, angles2):
    """Scalar body of euler_zyz_to_quat: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles2/2
    zt5 = ca.sin(zt4)
    zt6 = zt3*zt5
    zt7 = ca.cos(zt2)
    zt8 = ca.cos(zt4)
    zt9 = ca.sin(zt0)
    zt10 = zt3*zt8
    return (-zt1*zt6 + zt1*zt7*zt8, -zt10*zt9 + zt5*zt7*zt9, zt6*zt9 + zt7*zt8*zt9, zt1*zt10 + zt1*zt5*zt7)


def euler_zyz_to_quat(angles):
    """Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("euler_zyz_to_quat", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zyz
def _quat_to_euler_zyz(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyz: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond1_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond1_0, p1, u0)
    P2 = ca.if_else(cond1_0, p2, u3)
    M1 = ca.if_else(cond1_0, m1, u2)
    M2 = ca.if_else(cond1_0, m2, -u1)
    sP = ca.if_else(cond1_0, sPr, u0**2 + u3**2)
    sM = ca.if_else(cond1_0, sMr, u1**2 + u2**2)
    nP = ca.sqrt(sP)
    nM = ca.sqrt(sM)
    e2 = 2*ca.atan2(nM, nP)
    # select r1, r3: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond2_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond2_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    P1_safe2_0 = ca.if_else(cond2_0, P1, 1)
    P2_safe2_0 = ca.if_else(cond2_0, P2, 0)
    taken2_1 = ca.logic_and(cond2_1, ca.logic_not(cond2_0))  # lock: |P| = 0, first = 2 delta, third 0
    M1_safe2_1 = ca.if_else(taken2_1, M1, 1)
    M2_safe2_1 = ca.if_else(taken2_1, M2, 0)
    taken2_2 = ca.logic_not(ca.logic_or(cond2_0, cond2_1))  # regular
    P1_safe2_2 = ca.if_else(taken2_2, P1, 1)
    P2_safe2_2 = ca.if_else(taken2_2, P2, 0)
    M1_safe2_2 = ca.if_else(taken2_2, M1, 1)
    M2_safe2_2 = ca.if_else(taken2_2, M2, 0)
    zt2 = M1_safe2_2*P2_safe2_2
    zt3 = M2_safe2_2*P1_safe2_2
    zt4 = M1_safe2_2*P1_safe2_2
    zt5 = M2_safe2_2*P2_safe2_2
    r1 = ca.if_else(cond2_0, ca.atan2(2*P1_safe2_0*P2_safe2_0, P1_safe2_0**2 - P2_safe2_0**2), ca.if_else(cond2_1, ca.atan2(2*M1_safe2_1*M2_safe2_1, M1_safe2_1**2 - M2_safe2_1**2), ca.atan2(zt2 + zt3, zt4 - zt5)))
    r3 = ca.if_else(cond2_0, 0, ca.if_else(cond2_1, 0, ca.atan2(zt2 - zt3, zt4 + zt5)))
    # select e1: -pi -> pi | in range
    cond3_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond3_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond4_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond4_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def quat_to_euler_zyz(q):
    """Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angles: 3x1 column vector, intrinsic zyz angles.
    """
    return _run("quat_to_euler_zyz", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zyz
def _dcm_to_euler_zyz(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zyz: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = ca.sqrt(x1**2 + y1**2)
    # select r3, c3, s3, e2: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    r3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, ca.atan2(y3_safe0_1, x3_safe0_1), float("nan")))
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    e2 = ca.if_else(cond0_0, ca.atan2(n1, R22), ca.if_else(cond0_1, ca.atan2(n1, R22), float("nan")))
    r1 = ca.atan2(-R00*s3 - R01*c3, R10*s3 + R11*c3)
    # select e1: -pi -> pi | in range
    cond1_0 = (r1 <= -ca.pi)  # -pi -> pi
    e1 = ca.if_else(cond1_0, r1 + 2*ca.pi, r1)
    # select e3: -pi -> pi | in range
    cond2_0 = (r3 <= -ca.pi)  # -pi -> pi
    e3 = ca.if_else(cond2_0, r3 + 2*ca.pi, r3)
    return (e1, e2, e3)


def dcm_to_euler_zyz(R):
    """Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angles: 3x1 column vector, intrinsic zyz angles.
    """
    return _run("dcm_to_euler_zyz", (R,))


# ---------------------------------------------------------------- rpy_to_dcm
def _rpy_to_dcm(rpy0, rpy1, rpy2):
    """Scalar body of rpy_to_dcm: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zyx_to_dcm(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8)


def rpy_to_dcm(rpy):
    """DCM of roll, pitch, yaw (intrinsic zyx).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 34 (inverse).

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("rpy_to_dcm", (rpy,))


# ---------------------------------------------------------------- rpy_to_quat
def _rpy_to_quat(rpy0, rpy1, rpy2):
    """Scalar body of rpy_to_quat: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3 = _euler_zyx_to_quat(rpy2, rpy1, rpy0)
    return (c0, c1, c2, c3)


def rpy_to_quat(rpy):
    """Quaternion of roll, pitch, yaw.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 34 (inverse).

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).

    Returns:
        q: 4x1 column vector, unit quaternion.
    """
    return _run("rpy_to_quat", (rpy,))


# ---------------------------------------------------------------- quat_to_rpy
def _quat_to_rpy(q0, q1, q2, q3):
    """Scalar body of quat_to_rpy: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _quat_to_euler_zyx(q0, q1, q2, q3)
    return (c2, c1, c0)


def quat_to_rpy(q):
    """Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (corrected: atan2).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
    """
    return _run("quat_to_rpy", (q,))


# ---------------------------------------------------------------- dcm_to_rpy
def _dcm_to_rpy(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_rpy: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _dcm_to_euler_zyx(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c2, c1, c0)


def dcm_to_rpy(R):
    """Roll, pitch, yaw of a DCM.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 34.

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
    """
    return _run("dcm_to_rpy", (R,))


# ---------------------------------------------------------------- att_to_dcm
def _att_to_dcm(att0, att1, att2):
    """Scalar body of att_to_dcm: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3, c4, c5, c6, c7, c8 = _euler_zxy_to_dcm(att2, att0, att1)
    return (c0, c1, c2, c3, c4, c5, c6, c7, c8)


def att_to_dcm(att):
    """C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 35.

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).

    Returns:
        R: 3x3 matrix, row-major semantics, rotation matrix.
    """
    return _run("att_to_dcm", (att,))


# ---------------------------------------------------------------- dcm_to_att
def _dcm_to_att(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_att: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _dcm_to_euler_zxy(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (c1, c2, c0)


def dcm_to_att(R):
    """Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 35 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
    """
    return _run("dcm_to_att", (R,))


# ---------------------------------------------------------------- quat_derivative
def _quat_derivative(q0, q1, q2, q3, omega0, omega1, omega2):
    """Scalar body of quat_derivative: row-major input entries -> row-major outputs."""
    hx = omega0/2
    hy = omega1/2
    hz = omega2/2
    return (-hx*q1 - hy*q2 - hz*q3, hx*q0 - hy*q3 + hz*q2, hx*q3 + hy*q0 - hz*q1, -hx*q2 + hy*q1 + hz*q0)


def quat_derivative(q, omega):
    """Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: all q, omega.  Seed equation: - (32 applied).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        qdot: 4x1 column vector, dq/dt [1/s].
    """
    return _run("quat_derivative", (q, omega,))


# ---------------------------------------------------------------- dcm_derivative
def _dcm_derivative(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2):
    """Scalar body of dcm_derivative: row-major input entries -> row-major outputs."""
    return (R01*omega2 - R02*omega1, -R00*omega2 + R02*omega0, R00*omega1 - R01*omega0, R11*omega2 - R12*omega1, -R10*omega2 + R12*omega0, R10*omega1 - R11*omega0, R21*omega2 - R22*omega1, -R20*omega2 + R22*omega0, R20*omega1 - R21*omega0)


def dcm_derivative(R, omega):
    """DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t) exp([omega]x h) (an attitude R is a rotation; any R is accepted).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all R, omega.  Seed equation: - (21 applied).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        Rdot: 3x3 matrix, row-major semantics, dR/dt [1/s], row-major.
    """
    return _run("dcm_derivative", (R, omega,))


# ---------------------------------------------------------------- quat_integrate
def _quat_integrate(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    """Scalar body of quat_integrate: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply(q0, q1, q2, q3, d0, d1, d2, d3)
    qn0, qn1, qn2, qn3 = _quat_normalize(r0, r1, r2, r3)
    return (qn0, qn1, qn2, qn3)


def quat_integrate(q, omega, dt):
    """Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), normalised (so a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor branch below its switch point, finite for every finite omega dt, also |omega dt| near 2 pi).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: |q| = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        q_next: 4x1 column vector, unit quaternion q (x) exp(omega dt/2).
    """
    return _run("quat_integrate", (q, omega, dt,))


# ---------------------------------------------------------------- dcm_integrate
def _dcm_integrate(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    """Scalar body of dcm_integrate: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm(phi0, phi1, phi2)
    return (D0*R00 + D3*R01 + D6*R02, D1*R00 + D4*R01 + D7*R02, D2*R00 + D5*R01 + D8*R02, D0*R10 + D3*R11 + D6*R12, D1*R10 + D4*R11 + D7*R12, D2*R10 + D5*R11 + D8*R12, D0*R20 + D3*R21 + D6*R22, D1*R20 + D4*R21 + D7*R22, D2*R20 + D5*R21 + D8*R22)


def dcm_integrate(R, omega, dt):
    """Exact attitude update for constant body rate omega over dt: R exp([omega dt]x) (rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so an orthogonality error of R is carried, not corrected).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: R orthonormal, det R = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        R_next: 3x3 matrix, row-major semantics, R exp([omega dt]x), row-major.
    """
    return _run("dcm_integrate", (R, omega, dt,))


# ---------------------------------------------------------------- euler_xyz_rates_to_omega
def _euler_xyz_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyz_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, c3*zt0 + rates1*s3, float("nan"))
    w1 = ca.if_else(cond0_0, c3*rates1 - s3*zt0, float("nan"))
    w2 = ca.if_else(cond0_0, rates0*s2 + rates2, float("nan"))
    return (w0, w1, w2)


def euler_xyz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_xyz_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xyz_rates
def _omega_to_euler_xyz_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyz_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega0*zt0
    zt2 = omega1*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 - zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega1 + omega0*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega2 - s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_xyz_rates(angles, omega):
    """Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic xyz angle rates [rad/s].
    """
    return _run("omega_to_euler_xyz_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_xzy_rates_to_omega
def _euler_xzy_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzy_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    w1 = ca.if_else(cond0_0, -rates0*s2 + rates2, float("nan"))
    w2 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    return (w0, w1, w2)


def euler_xzy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_xzy_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xzy_rates
def _omega_to_euler_xzy_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzy_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega0*zt0
    zt2 = omega2*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega2 - omega0*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega1 + s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_xzy_rates(angles, omega):
    """Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic xzy angle rates [rad/s].
    """
    return _run("omega_to_euler_xzy_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_yxz_rates_to_omega
def _euler_yxz_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxz_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w1 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    w2 = ca.if_else(cond0_0, -rates0*s2 + rates2, float("nan"))
    return (w0, w1, w2)


def euler_yxz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_yxz_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yxz_rates
def _omega_to_euler_yxz_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxz_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega1*zt0
    zt2 = omega0*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega0 - omega1*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega2 + s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_yxz_rates(angles, omega):
    """Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic yxz angle rates [rad/s].
    """
    return _run("omega_to_euler_yxz_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_yzx_rates_to_omega
def _euler_yzx_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzx_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, rates0*s2 + rates2, float("nan"))
    w1 = ca.if_else(cond0_0, c3*zt0 + rates1*s3, float("nan"))
    w2 = ca.if_else(cond0_0, c3*rates1 - s3*zt0, float("nan"))
    return (w0, w1, w2)


def euler_yzx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_yzx_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yzx_rates
def _omega_to_euler_yzx_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzx_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega1*zt0
    zt2 = omega2*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 - zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega2 + omega1*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega0 - s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_yzx_rates(angles, omega):
    """Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic yzx angle rates [rad/s].
    """
    return _run("omega_to_euler_yzx_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_zxy_rates_to_omega
def _euler_zxy_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxy_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, c3*rates1 - s3*zt0, float("nan"))
    w1 = ca.if_else(cond0_0, rates0*s2 + rates2, float("nan"))
    w2 = ca.if_else(cond0_0, c3*zt0 + rates1*s3, float("nan"))
    return (w0, w1, w2)


def euler_zxy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_zxy_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zxy_rates
def _omega_to_euler_zxy_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxy_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega2*zt0
    zt2 = omega0*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 - zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega0 + omega2*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega1 - s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_zxy_rates(angles, omega):
    """Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic zxy angle rates [rad/s].
    """
    return _run("omega_to_euler_zxy_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_zyx_rates_to_omega
def _euler_zyx_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyx_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = c2*rates0
    w0 = ca.if_else(cond0_0, -rates0*s2 + rates2, float("nan"))
    w1 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w2 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    return (w0, w1, w2)


def euler_zyx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_zyx_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zyx_rates
def _omega_to_euler_zyx_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyx_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega2*zt0
    zt2 = omega1*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega1 - omega2*s3, float("nan"))
    r3 = ca.if_else(cond0_0, omega0 + s2*zt1 + s2*zt2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_zyx_rates(angles, omega):
    """Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic zyx angle rates [rad/s].
    """
    return _run("omega_to_euler_zyx_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_xyx_rates_to_omega
def _euler_xyx_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyx_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    w1 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w2 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    return (w0, w1, w2)


def euler_xyx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_xyx_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xyx_rates
def _omega_to_euler_xyx_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyx_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega2*zt0
    zt2 = omega1*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega1 - omega2*s3, float("nan"))
    r3 = ca.if_else(cond0_0, -c2*zt1 - c2*zt2 + omega0, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_xyx_rates(angles, omega):
    """Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic xyx angle rates [rad/s].
    """
    return _run("omega_to_euler_xyx_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_xzx_rates_to_omega
def _euler_xzx_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzx_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    w1 = ca.if_else(cond0_0, -c3*zt0 + rates1*s3, float("nan"))
    w2 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    return (w0, w1, w2)


def euler_xzx_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_xzx_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xzx_rates
def _omega_to_euler_xzx_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzx_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt2 = omega2*s3*zt0
    zt1 = c3*omega1*zt0
    r1 = ca.if_else(cond0_0, -zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega2 + omega1*s3, float("nan"))
    r3 = ca.if_else(cond0_0, c2*zt1 - c2*zt2 + omega0, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_xzx_rates(angles, omega):
    """Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic xzx angle rates [rad/s].
    """
    return _run("omega_to_euler_xzx_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_yxy_rates_to_omega
def _euler_yxy_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxy_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w1 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    w2 = ca.if_else(cond0_0, -c3*zt0 + rates1*s3, float("nan"))
    return (w0, w1, w2)


def euler_yxy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_yxy_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yxy_rates
def _omega_to_euler_yxy_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxy_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt2 = omega0*s3*zt0
    zt1 = c3*omega2*zt0
    r1 = ca.if_else(cond0_0, -zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega0 + omega2*s3, float("nan"))
    r3 = ca.if_else(cond0_0, c2*zt1 - c2*zt2 + omega1, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_yxy_rates(angles, omega):
    """Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic yxy angle rates [rad/s].
    """
    return _run("omega_to_euler_yxy_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_yzy_rates_to_omega
def _euler_yzy_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzy_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    w1 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    w2 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    return (w0, w1, w2)


def euler_yzy_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_yzy_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yzy_rates
def _omega_to_euler_yzy_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzy_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega0*zt0
    zt2 = omega2*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega2 - omega0*s3, float("nan"))
    r3 = ca.if_else(cond0_0, -c2*zt1 - c2*zt2 + omega1, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_yzy_rates(angles, omega):
    """Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic yzy angle rates [rad/s].
    """
    return _run("omega_to_euler_yzy_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_zxz_rates_to_omega
def _euler_zxz_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxz_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w1 = ca.if_else(cond0_0, c3*zt0 - rates1*s3, float("nan"))
    w2 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    return (w0, w1, w2)


def euler_zxz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_zxz_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zxz_rates
def _omega_to_euler_zxz_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxz_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*omega1*zt0
    zt2 = omega0*s3*zt0
    r1 = ca.if_else(cond0_0, zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega0 - omega1*s3, float("nan"))
    r3 = ca.if_else(cond0_0, -c2*zt1 - c2*zt2 + omega2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_zxz_rates(angles, omega):
    """Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic zxz angle rates [rad/s].
    """
    return _run("omega_to_euler_zxz_rates", (angles, omega,))


# ---------------------------------------------------------------- euler_zyz_rates_to_omega
def _euler_zyz_rates_to_omega(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyz_rates_to_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select w0, w1, w2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt0 = rates0*s2
    w0 = ca.if_else(cond0_0, -c3*zt0 + rates1*s3, float("nan"))
    w1 = ca.if_else(cond0_0, c3*rates1 + s3*zt0, float("nan"))
    w2 = ca.if_else(cond0_0, c2*rates0 + rates2, float("nan"))
    return (w0, w1, w2)


def euler_zyz_rates_to_omega(angles, rates):
    """Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("euler_zyz_rates_to_omega", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zyz_rates
def _omega_to_euler_zyz_rates(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyz_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select r1, r2, r3: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt2 = omega1*s3*zt0
    zt1 = c3*omega0*zt0
    r1 = ca.if_else(cond0_0, -zt1 + zt2, float("nan"))
    r2 = ca.if_else(cond0_0, c3*omega1 + omega0*s3, float("nan"))
    r3 = ca.if_else(cond0_0, c2*zt1 - c2*zt2 + omega2, float("nan"))
    return (r1, r2, r3)


def omega_to_euler_zyz_rates(angles, omega):
    """Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rates: 3x1 column vector, intrinsic zyz angle rates [rad/s].
    """
    return _run("omega_to_euler_zyz_rates", (angles, omega,))


# ---------------------------------------------------------------- rpy_rates_to_omega
def _rpy_rates_to_omega(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    """Scalar body of rpy_rates_to_omega: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _euler_zyx_rates_to_omega(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (c0, c1, c2)


def rpy_rates_to_omega(rpy, rpy_rates):
    """Body rate of roll, pitch, yaw changing at rpy_rates.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rpy_rates.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        rpy_rates: 3x1 column vector, [roll rate, pitch rate, yaw rate] [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("rpy_rates_to_omega", (rpy, rpy_rates,))


# ---------------------------------------------------------------- omega_to_rpy_rates
def _omega_to_rpy_rates(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    """Scalar body of omega_to_rpy_rates: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _omega_to_euler_zyx_rates(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (c2, c1, c0)


def omega_to_rpy_rates(rpy, omega):
    """Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        rpy_rates: 3x1 column vector, [roll rate, pitch rate, yaw rate] [rad/s].
    """
    return _run("omega_to_rpy_rates", (rpy, omega,))


# ---------------------------------------------------------------- att_rates_to_omega
def _att_rates_to_omega(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    """Scalar body of att_rates_to_omega: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _euler_zxy_rates_to_omega(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (c0, c1, c2)


def att_rates_to_omega(att, att_rates):
    """Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all att_rates.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        att_rates: 3x1 column vector, [pitch rate, roll rate, yaw rate] [rad/s].

    Returns:
        omega: 3x1 column vector, body angular velocity [rad/s].
    """
    return _run("att_rates_to_omega", (att, att_rates,))


# ---------------------------------------------------------------- omega_to_att_rates
def _omega_to_att_rates(att0, att1, att2, omega0, omega1, omega2):
    """Scalar body of omega_to_att_rates: row-major input entries -> row-major outputs."""
    c0, c1, c2 = _omega_to_euler_zxy_rates(att2, att0, att1, omega0, omega1, omega2)
    return (c1, c2, c0)


def omega_to_att_rates(att, omega):
    """Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch = +-pi/2.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        att_rates: 3x1 column vector, [pitch rate, roll rate, yaw rate] [rad/s].
    """
    return _run("omega_to_att_rates", (att, omega,))


# ---------------------------------------------------------------- rotvec_derivative
def _rotvec_derivative(phi0, phi1, phi2, omega0, omega1, omega2):
    """Scalar body of rotvec_derivative: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    # select dc: Taylor | closed form
    cond0_0 = (t2 < _BORTZ_SMALL_F64)  # Taylor
    taken0_1 = ca.logic_not(cond0_0)  # closed form
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    zt0 = ca.sqrt(t2_safe0_1)/2
    dc = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3392780147*t2/37893265687455865519472640000000 + 657931/186134520519971831808000000) + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, (-zt0/ca.tan(zt0) + 1)/t2_safe0_1)
    return (cx/2 + dc*(-cy*phi2 + cz*phi1) + omega0, cy/2 + dc*(cx*phi2 - cz*phi0) + omega1, cz/2 + dc*(-cx*phi1 + cy*phi0) + omega2)


def rotvec_derivative(phi, omega):
    """Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2) cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian of SO(3) applied to the body rate (derived); Taylor form of the coefficient below the derived switch point. Singular at |phi| = 2 pi (the coefficient has a pole: about 1/(theta (2 pi - theta)) there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi with |phi| < 2 pi, all omega.  Seed equation: - (extends 25).

    Args:
        phi: 3x1 column vector, rotation vector theta*axis, |phi| < 2 pi.
        omega: 3x1 column vector, body angular rate [rad/s] (R^T dR/dt = [omega]x).

    Returns:
        phi_dot: 3x1 column vector, d phi / dt.
    """
    return _run("rotvec_derivative", (phi, omega,))


# ---------------------------------------------------------------- coning_rotvec_n1
def _coning_rotvec_n1(dtheta00, dtheta01, dtheta02):
    """Scalar body of coning_rotvec_n1: row-major input entries -> row-major outputs."""
    return (dtheta00, dtheta01, dtheta02)


def coning_rotvec_n1(dtheta):
    """Coning-compensated rotation vector from N = 1 gyro angle increments over equal subintervals: the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3 1/12 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 1x3 matrix, row-major semantics, 1 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n1", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n2
def _coning_rotvec_n2(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12):
    """Scalar body of coning_rotvec_n2: row-major input entries -> row-major outputs."""
    cx = 2*dtheta00/3
    cy = 2*dtheta01/3
    cz = 2*dtheta02/3
    return (cy*dtheta12 - cz*dtheta11 + dtheta00 + dtheta10, -cx*dtheta12 + cz*dtheta10 + dtheta01 + dtheta11, cx*dtheta11 - cy*dtheta10 + dtheta02 + dtheta12)


def coning_rotvec_n2(dtheta):
    """Coning-compensated rotation vector from N = 2 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived for classical coning; coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 2x3 matrix, row-major semantics, 2 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n2", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n3
def _coning_rotvec_n3(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22):
    """Scalar body of coning_rotvec_n3: row-major input entries -> row-major outputs."""
    cx = 9*dtheta00/20 + 27*dtheta10/20
    cy = 9*dtheta01/20 + 27*dtheta11/20
    cz = 9*dtheta02/20 + 27*dtheta12/20
    return (cy*dtheta22 - cz*dtheta21 + dtheta00 + dtheta10 + dtheta20, -cx*dtheta22 + cz*dtheta20 + dtheta01 + dtheta11 + dtheta21, cx*dtheta21 - cy*dtheta20 + dtheta02 + dtheta12 + dtheta22)


def coning_rotvec_n3(dtheta):
    """Coning-compensated rotation vector from N = 3 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20) derived for classical coning; coning drift per update a^2 (Omega T/3)^7 3/280 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 3x3 matrix, row-major semantics, 3 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n3", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n4
def _coning_rotvec_n4(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32):
    """Scalar body of coning_rotvec_n4: row-major input entries -> row-major outputs."""
    cx = 18*dtheta00/35 + 92*dtheta10/105 + 214*dtheta20/105
    cy = 18*dtheta01/35 + 92*dtheta11/105 + 214*dtheta21/105
    cz = 18*dtheta02/35 + 92*dtheta12/105 + 214*dtheta22/105
    return (cy*dtheta32 - cz*dtheta31 + dtheta00 + dtheta10 + dtheta20 + dtheta30, -cx*dtheta32 + cz*dtheta30 + dtheta01 + dtheta11 + dtheta21 + dtheta31, cx*dtheta31 - cy*dtheta30 + dtheta02 + dtheta12 + dtheta22 + dtheta32)


def coning_rotvec_n4(dtheta):
    """Coning-compensated rotation vector from N = 4 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35, 92/105, 214/105) derived for classical coning; coning drift per update a^2 (Omega T/4)^9 1/315 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 4x3 matrix, row-major semantics, 4 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n4", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n5
def _coning_rotvec_n5(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42):
    """Scalar body of coning_rotvec_n5: row-major input entries -> row-major outputs."""
    cx = 125*dtheta00/252 + 25*dtheta10/24 + 325*dtheta20/252 + 1375*dtheta30/504
    cy = 125*dtheta01/252 + 25*dtheta11/24 + 325*dtheta21/252 + 1375*dtheta31/504
    cz = 125*dtheta02/252 + 25*dtheta12/24 + 325*dtheta22/252 + 1375*dtheta32/504
    return (cy*dtheta42 - cz*dtheta41 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40, -cx*dtheta42 + cz*dtheta40 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41, cx*dtheta41 - cy*dtheta40 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42)


def coning_rotvec_n5(dtheta):
    """Coning-compensated rotation vector from N = 5 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252, 25/24, 325/252, 1375/504) derived for classical coning; coning drift per update a^2 (Omega T/5)^11 5/5544 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 5x3 matrix, row-major semantics, 5 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n5", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n6
def _coning_rotvec_n6(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42, dtheta50, dtheta51, dtheta52):
    """Scalar body of coning_rotvec_n6: row-major input entries -> row-major outputs."""
    cx = 463*dtheta00/924 + 2279*dtheta10/2310 + 608*dtheta20/385 + 3917*dtheta30/2310 + 15797*dtheta40/4620
    cy = 463*dtheta01/924 + 2279*dtheta11/2310 + 608*dtheta21/385 + 3917*dtheta31/2310 + 15797*dtheta41/4620
    cz = 463*dtheta02/924 + 2279*dtheta12/2310 + 608*dtheta22/385 + 3917*dtheta32/2310 + 15797*dtheta42/4620
    return (cy*dtheta52 - cz*dtheta51 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40 + dtheta50, -cx*dtheta52 + cz*dtheta50 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41 + dtheta51, cx*dtheta51 - cy*dtheta50 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42 + dtheta52)


def coning_rotvec_n6(dtheta):
    """Coning-compensated rotation vector from N = 6 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924, 2279/2310, 608/385, 3917/2310, 15797/4620) derived for classical coning; coning drift per update a^2 (Omega T/6)^13 1/4004 (half-apex angle a, cone frequency Omega, update time T).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 6x3 matrix, row-major semantics, 6 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        phi: 3x1 column vector, attitude-update rotation vector.
    """
    return _run("coning_rotvec_n6", (dtheta,))


# ---------------------------------------------------------------- so3_right_jacobian
def _so3_right_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_right_jacobian: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    tn = ca.sqrt(t2)
    # select s, a, b: Taylor | closed form, Taylor | closed form
    cond0_0 = (t2 < _JR_SMALL_F64)  # Taylor
    cond0_1 = (t2 < _JR_SERIES_F64)  # closed form, Taylor
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # closed form, Taylor
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    tn_safe0_1 = ca.if_else(taken0_1, tn, 1)
    zt0 = t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    zt1 = ca.sin(tn_safe0_2)
    s = ca.if_else(cond0_0, t2*(t2/120 - 1/6) + 1, ca.if_else(cond0_1, -t2_safe0_1*zt0 + 1, zt1/tn_safe0_2))
    a = ca.if_else(cond0_0, t2*(t2/720 - 1/24) + 1/2, ca.if_else(cond0_1, 2*ca.sin(tn_safe0_1/2)**2/tn_safe0_1**2, 2*ca.sin(tn_safe0_2/2)**2/tn_safe0_2**2))
    b = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6, ca.if_else(cond0_1, zt0, (tn_safe0_2 - zt1)/tn_safe0_2**3))
    zt6 = b*phi0
    zt7 = b*phi1*phi2
    zt2 = a*phi2
    zt3 = zt6
    zt4 = a*phi1
    zt5 = a*phi0
    return (b*phi0**2 + s, phi1*zt3 + zt2, phi2*zt6 - zt4, phi1*zt6 - zt2, b*phi1**2 + s, zt5 + zt7, phi2*zt3 + zt4, -zt5 + zt7, b*phi2**2 + s)


def so3_right_jacobian(phi):
    """Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x + (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated as sin t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. Jr(dtheta) is the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is rotvec_to_dcm(-dtheta)).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        Jr: 3x3 matrix, row-major semantics, right Jacobian, row-major.
    """
    return _run("so3_right_jacobian", (phi,))


# ---------------------------------------------------------------- so3_left_jacobian
def _so3_left_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_left_jacobian: row-major input entries -> row-major outputs."""
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8)


def so3_left_jacobian(phi):
    """Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) = exp(Jl d) exp(phi) + O(d^2).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        Jl: 3x3 matrix, row-major semantics, Left Jacobian of SO(3), row-major.
    """
    return _run("so3_left_jacobian", (phi,))


# ---------------------------------------------------------------- so3_right_jacobian_inv
def _so3_right_jacobian_inv(phi0, phi1, phi2):
    """Scalar body of so3_right_jacobian_inv: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    tn = ca.sqrt(t2)
    # select g, c: Taylor | closed form, Taylor | closed form
    cond0_0 = (t2 < _JRINV_SMALL_F64)  # Taylor
    cond0_1 = (t2 < _JRINV_SERIES_F64)  # closed form, Taylor
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # closed form, Taylor
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    tn_safe0_1 = ca.if_else(taken0_1, tn, 1)
    zt0 = t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(657931*t2_safe0_1/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    zt1 = tn_safe0_2/2
    zt2 = zt1/ca.tan(zt1)
    g = ca.if_else(cond0_0, t2*(-t2/720 - 1/12) + 1, ca.if_else(cond0_1, -t2_safe0_1*zt0 + 1, zt2))
    c = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(657931*t2/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, ca.if_else(cond0_1, zt0, (1 - zt2)/tn_safe0_2**2))
    zt3 = phi2/2
    zt4 = c*phi0
    zt5 = phi1*zt4
    zt6 = phi1/2
    zt7 = phi2*zt4
    zt8 = phi0/2
    zt9 = c*phi1*phi2
    return (c*phi0**2 + g, -zt3 + zt5, zt6 + zt7, zt3 + zt5, c*phi1**2 + g, -zt8 + zt9, -zt6 + zt7, zt8 + zt9, c*phi2**2 + g)


def so3_right_jacobian_inv(phi):
    """Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2 [phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as (t/2)cot(t/2) I + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor branches. Meant for |phi| < 2 pi (boxminus results have |phi| <= pi): it grows like 1/(2 pi - |phi|) towards 2 pi and is inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        Jr_inv: 3x3 matrix, row-major semantics, inverse right Jacobian, row-major.
    """
    return _run("so3_right_jacobian_inv", (phi,))


# ---------------------------------------------------------------- so3_left_jacobian_inv
def _so3_left_jacobian_inv(phi0, phi1, phi2):
    """Scalar body of so3_left_jacobian_inv: row-major input entries -> row-major outputs."""
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv(-phi0, -phi1, -phi2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8)


def so3_left_jacobian_inv(phi):
    """Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 + (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        Jl_inv: 3x3 matrix, row-major semantics, Inverse left Jacobian of SO(3), row-major.
    """
    return _run("so3_left_jacobian_inv", (phi,))


# ---------------------------------------------------------------- quat_boxplus
def _quat_boxplus(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    """Scalar body of quat_boxplus: row-major input entries -> row-major outputs."""
    e0, e1, e2, e3 = _rotvec_to_quat(dtheta0, dtheta1, dtheta2)
    r0, r1, r2, r3 = _quat_multiply(q0, q1, q2, q3, e0, e1, e2, e3)
    return (r0, r1, r2, r3)


def quat_boxplus(q, dtheta):
    """q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the result is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian), rotvec_to_dcm(-dtheta) w.r.t. q.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all finite dtheta, |q| = 1.  Seed equation: -.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        qp: 4x1 column vector, q (x) exp(dtheta/2).
    """
    return _run("quat_boxplus", (q, dtheta,))


# ---------------------------------------------------------------- quat_boxminus
def _quat_boxminus(q10, q11, q12, q13, q00, q01, q02, q03):
    """Scalar body of quat_boxminus: row-major input entries -> row-major outputs."""
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec(d0, d1, d2, d3)
    return (p0, p1, p2)


def quat_boxminus(q1, q0):
    """q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with q0 boxplus dtheta = +-q1.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1.  Seed equation: -.

    Args:
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        q0: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        dtheta: 3x1 column vector, log(q0* (x) q1), |dtheta| <= pi.
    """
    return _run("quat_boxminus", (q1, q0,))


# ---------------------------------------------------------------- dcm_boxplus
def _dcm_boxplus(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    """Scalar body of dcm_boxplus: row-major input entries -> row-major outputs."""
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm(dtheta0, dtheta1, dtheta2)
    return (R00*e0 + R01*e3 + R02*e6, R00*e1 + R01*e4 + R02*e7, R00*e2 + R01*e5 + R02*e8, R10*e0 + R11*e3 + R12*e6, R10*e1 + R11*e4 + R12*e7, R10*e2 + R11*e5 + R12*e8, R20*e0 + R21*e3 + R22*e6, R20*e1 + R21*e4 + R22*e7, R20*e2 + R21*e5 + R22*e8)


def dcm_boxplus(R, dtheta):
    """R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite dtheta, R orthonormal, det R = 1.  Seed equation: -.

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        Rp: 3x3 matrix, row-major semantics, R exp([dtheta]x).
    """
    return _run("dcm_boxplus", (R, dtheta,))


# ---------------------------------------------------------------- dcm_boxminus
def _dcm_boxminus(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    """Scalar body of dcm_boxminus: row-major input entries -> row-major outputs."""
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    p0, p1, p2 = _dcm_to_rotvec(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    return (p0, p1, p2)


def dcm_boxminus(R1, R0):
    """R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the branch-safe quaternion (dcm_to_rotvec).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.  Seed equation: -.

    Args:
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        dtheta: 3x1 column vector, log(R0^T R1), |dtheta| <= pi.
    """
    return _run("dcm_boxminus", (R1, R0,))


# ---------------------------------------------------------------- quat_boxminus_jacobian_q1
def _quat_boxminus_jacobian_q1(q10, q11, q12, q13, q00, q01, q02, q03):
    """Scalar body of quat_boxminus_jacobian_q1: row-major input entries -> row-major outputs."""
    b0, b1, b2 = _quat_boxminus(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_right_jacobian_inv(b0, b1, b2)
    return (j0, j1, j2, j3, j4, j5, j6, j7, j8)


def quat_boxminus_jacobian_q1(q1, q0):
    """d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; the same for dcm_boxminus).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1.  Seed equation: -.

    Args:
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        q0: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, tangent Jacobian, row-major.
    """
    return _run("quat_boxminus_jacobian_q1", (q1, q0,))


# ---------------------------------------------------------------- quat_boxminus_jacobian_q0
def _quat_boxminus_jacobian_q0(q10, q11, q12, q13, q00, q01, q02, q03):
    """Scalar body of quat_boxminus_jacobian_q0: row-major input entries -> row-major outputs."""
    b0, b1, b2 = _quat_boxminus(q10, q11, q12, q13, q00, q01, q02, q03)
    j0, j1, j2, j3, j4, j5, j6, j7, j8 = _so3_left_jacobian_inv(b0, b1, b2)
    return (-j0, -j1, -j2, -j3, -j4, -j5, -j6, -j7, -j8)


def quat_boxminus_jacobian_q0(q1, q0):
    """d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; the same for dcm_boxminus).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q1| = 1, |q0| = 1.  Seed equation: -.

    Args:
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        q0: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, tangent Jacobian, row-major.
    """
    return _run("quat_boxminus_jacobian_q0", (q1, q0,))


# ---------------------------------------------------------------- quat_inverse_rotate
def _quat_inverse_rotate(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_inverse_rotate: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3 = _quat_conjugate(q0, q1, q2, q3)
    o0, o1, o2 = _quat_rotate(c0, c1, c2, c3, v0, v1, v2)
    return (o0, o1, o2)


def quat_inverse_rotate(q, v):
    """Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform v_b = C_n^b v_n).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q| = 1.  Seed equation: 33 (inverse).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        v_rot: 3x1 column vector, R(q)^T v = q* (x) v (x) q.
    """
    return _run("quat_inverse_rotate", (q, v,))


# ---------------------------------------------------------------- quat_angle
def _quat_angle(q00, q01, q02, q03, q10, q11, q12, q13):
    """Scalar body of quat_angle: row-major input entries -> row-major outputs."""
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    vv = d1**2 + d2**2 + d3**2
    # select ang: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum8) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum8) <= _FINITE_F64)  # finite input
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # angle pi: no derivative
    vv_safe0_1 = ca.if_else(taken0_1, vv, 1)
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    ang = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, 2*ca.atan2(ca.sqrt(vv_safe0_1), d0), ca.if_else(cond0_2, 2*ca.atan2(ca.sqrt(vv_safe0_2), -d0), ca.if_else(cond0_3, 2*ca.atan2(ca.sqrt(vv_safe0_3), d0), float("nan")))))
    return (ang,)


def quat_angle(q0, q1):
    """Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input. The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a kink of |w|, q and -q being one attitude); its Jacobians are NaN exactly there and finite, the derivative of the computed relative rotation, everywhere else.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        angle: 1x1 scalar, geodesic distance [rad], in [0, pi].
    """
    return _run("quat_angle", (q0, q1,))


# ---------------------------------------------------------------- dcm_angle
def _dcm_angle(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    """Scalar body of dcm_angle: row-major input entries -> row-major outputs."""
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    d0, d1, d2, d3 = _dcm_to_quat(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    vv = d1**2 + d2**2 + d3**2
    # select ang: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum18) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum18) <= _FINITE_F64)  # finite input
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # angle pi: no derivative
    vv_safe0_1 = ca.if_else(taken0_1, vv, 1)
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    ang = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, 2*ca.atan2(ca.sqrt(vv_safe0_1), d0), ca.if_else(cond0_2, 2*ca.atan2(ca.sqrt(vv_safe0_2), -d0), ca.if_else(cond0_3, 2*ca.atan2(ca.sqrt(vv_safe0_3), d0), float("nan")))))
    return (ang,)


def dcm_angle(R0, R1):
    """Angle of the rotation M = R0^T R1: 2 atan2(|v|, w) of its quaternion (dcm_to_quat, Shepperd's branches: not acos of the trace, and near pi the axis comes from the largest diagonal entry, not from the vanishing skew part, so the Jacobian stays accurate there). NaN for non-finite input. The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a kink of the angle as a function of R); its Jacobians are NaN exactly there and finite, the derivative of the computed relative rotation, everywhere else.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.  Seed equation: -.

    Args:
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        angle: 1x1 scalar, geodesic distance [rad], in [0, pi].
    """
    return _run("dcm_angle", (R0, R1,))


# ---------------------------------------------------------------- quat_slerp
def _quat_slerp(q00, q01, q02, q03, q10, q11, q12, q13, t):
    """Scalar body of quat_slerp: row-major input entries -> row-major outputs."""
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat(p0*t, p1*t, p2*t)
    r0, r1, r2, r3 = _quat_multiply(q00, q01, q02, q03, e0, e1, e2, e3)
    return (r0, r1, r2, r3)


def quat_slerp(q0, q1, t):
    """Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180 degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates (the error grows with |t|).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1, all finite t.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        t: 1x1 scalar, interpolation parameter (0: q0, 1: q1; outside extrapolates).

    Returns:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
    """
    return _run("quat_slerp", (q0, q1, t,))


# ---------------------------------------------------------------- quat_from_two_vectors
def _quat_from_two_vectors(a0, a1, a2, b0, b1, b2):
    """Scalar body of quat_from_two_vectors: row-major input entries -> row-major outputs."""
    ma = ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4
    zt0 = 1/ma
    mb = ca.fabs(b0)/4 + ca.fabs(b1)/4 + ca.fabs(b2)/4
    zt1 = 1/mb
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    ia = 1/ca.sqrt(sa0**2 + sa1**2 + sa2**2)
    ib = 1/ca.sqrt(sb0**2 + sb1**2 + sb2**2)
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    x0 = u1*w2 - u2*w1
    x1 = -u0*w2 + u2*w0
    x2 = u0*w1 - u1*w0
    c = u0*w0 + u1*w1 + u2*w2
    s2 = x0**2 + x1**2 + x2**2
    # select n0, n1, n2: x smallest | y smallest | z smallest
    cond0_0 = ca.logic_and((ca.fabs(u0) <= ca.fabs(u1)), (ca.fabs(u0) <= ca.fabs(u2)))  # x smallest
    cond0_1 = (ca.fabs(u1) <= ca.fabs(u2))  # y smallest
    n0 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, -u2, u1))
    n1 = ca.if_else(cond0_0, u2, ca.if_else(cond0_1, 0, -u0))
    n2 = ca.if_else(cond0_0, -u1, ca.if_else(cond0_1, u0, 0))
    pn = 1/ca.sqrt(n0**2 + n1**2 + n2**2)
    # select qw: angle <= 90 degrees | angle > 90 degrees
    cond1_0 = (c >= 0)  # angle <= 90 degrees
    c_safe1_0 = ca.if_else(cond1_0, c, 1)
    taken1_1 = ca.logic_not(cond1_0)  # angle > 90 degrees
    c_safe1_1 = ca.if_else(taken1_1, c, -1)
    s2_safe1_1 = ca.if_else(taken1_1, s2, 1)
    qw = ca.if_else(cond1_0, ca.sqrt(c_safe1_0/2 + 1/2), ca.sqrt(s2_safe1_1)/ca.sqrt(2 - 2*c_safe1_1))
    # select qa0, qa1, qa2, qa3: antiparallel | general
    cond2_0 = ca.logic_and((c < 0), (s2 < _ANTIPARALLEL_F64))  # antiparallel
    taken2_1 = ca.logic_not(cond2_0)  # general
    qw_safe2_1 = ca.if_else(taken2_1, qw, 1)
    zt2 = 1/(2*qw_safe2_1)
    qa0 = ca.if_else(cond2_0, 0, qw_safe2_1)
    qa1 = ca.if_else(cond2_0, n0*pn, x0*zt2)
    qa2 = ca.if_else(cond2_0, n1*pn, x1*zt2)
    qa3 = ca.if_else(cond2_0, n2*pn, x2*zt2)
    return (qa0, qa1, qa2, qa3)


def quat_from_two_vectors(a, b):
    """Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|, a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0 and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, c < 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by sum |x_i| / 4 first (any finite scale down to the smallest normal numbers).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: a != 0 (any finite scale), b != 0 (any finite scale).  Seed equation: -.

    Args:
        a: 3x1 column vector, non-zero vector.
        b: 3x1 column vector, non-zero vector.

    Returns:
        q: 4x1 column vector, unit quaternion [w, x, y, z], w >= 0, R(q) a/|a| = b/|b|.
    """
    return _run("quat_from_two_vectors", (a, b,))


# ---------------------------------------------------------------- dcm_orthonormalize
def _dcm_orthonormalize(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_orthonormalize: row-major input entries -> row-major outputs."""
    nf2 = R00**2 + R01**2 + R02**2 + R10**2 + R11**2 + R12**2 + R20**2 + R21**2 + R22**2
    zt0 = ca.sqrt(3)*ca.sqrt(1/nf2)
    xr0 = R00*zt0
    xr1 = R01*zt0
    xr2 = R02*zt0
    xr3 = R10*zt0
    xr4 = R11*zt0
    xr5 = R12*zt0
    xr6 = R20*zt0
    xr7 = R21*zt0
    xr8 = R22*zt0
    det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(-xr3*xr8 + xr5*xr6) + xr2*(xr3*xr7 - xr4*xr6)
    # select x0_0, x0_1, x0_2, x0_3, x0_4, x0_5, x0_6, x0_7, x0_8: det R > 0 | det R <= 0 (or non-finite): NaN
    cond0_0 = (det0 > 0)  # det R > 0
    x0_0 = ca.if_else(cond0_0, xr0, float("nan"))
    x0_1 = ca.if_else(cond0_0, xr1, float("nan"))
    x0_2 = ca.if_else(cond0_0, xr2, float("nan"))
    x0_3 = ca.if_else(cond0_0, xr3, float("nan"))
    x0_4 = ca.if_else(cond0_0, xr4, float("nan"))
    x0_5 = ca.if_else(cond0_0, xr5, float("nan"))
    x0_6 = ca.if_else(cond0_0, xr6, float("nan"))
    x0_7 = ca.if_else(cond0_0, xr7, float("nan"))
    x0_8 = ca.if_else(cond0_0, xr8, float("nan"))
    c0_0 = x0_4*x0_8 - x0_5*x0_7
    c0_1 = -x0_3*x0_8 + x0_5*x0_6
    c0_2 = x0_3*x0_7 - x0_4*x0_6
    c0_3 = -x0_1*x0_8 + x0_2*x0_7
    c0_4 = x0_0*x0_8 - x0_2*x0_6
    c0_5 = -x0_0*x0_7 + x0_1*x0_6
    c0_6 = x0_1*x0_5 - x0_2*x0_4
    c0_7 = -x0_0*x0_5 + x0_2*x0_3
    c0_8 = x0_0*x0_4 - x0_1*x0_3
    d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2
    zt1 = 1/(2*d0)
    x1_0 = c0_0*zt1 + x0_0/2
    x1_1 = c0_1*zt1 + x0_1/2
    x1_2 = c0_2*zt1 + x0_2/2
    x1_3 = c0_3*zt1 + x0_3/2
    x1_4 = c0_4*zt1 + x0_4/2
    x1_5 = c0_5*zt1 + x0_5/2
    x1_6 = c0_6*zt1 + x0_6/2
    x1_7 = c0_7*zt1 + x0_7/2
    x1_8 = c0_8*zt1 + x0_8/2
    c1_0 = x1_4*x1_8 - x1_5*x1_7
    c1_1 = -x1_3*x1_8 + x1_5*x1_6
    c1_2 = x1_3*x1_7 - x1_4*x1_6
    c1_3 = -x1_1*x1_8 + x1_2*x1_7
    c1_4 = x1_0*x1_8 - x1_2*x1_6
    c1_5 = -x1_0*x1_7 + x1_1*x1_6
    c1_6 = x1_1*x1_5 - x1_2*x1_4
    c1_7 = -x1_0*x1_5 + x1_2*x1_3
    c1_8 = x1_0*x1_4 - x1_1*x1_3
    d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2
    zt2 = 1/(2*d1)
    x2_0 = c1_0*zt2 + x1_0/2
    x2_1 = c1_1*zt2 + x1_1/2
    x2_2 = c1_2*zt2 + x1_2/2
    x2_3 = c1_3*zt2 + x1_3/2
    x2_4 = c1_4*zt2 + x1_4/2
    x2_5 = c1_5*zt2 + x1_5/2
    x2_6 = c1_6*zt2 + x1_6/2
    x2_7 = c1_7*zt2 + x1_7/2
    x2_8 = c1_8*zt2 + x1_8/2
    c2_0 = x2_4*x2_8 - x2_5*x2_7
    c2_1 = -x2_3*x2_8 + x2_5*x2_6
    c2_2 = x2_3*x2_7 - x2_4*x2_6
    c2_3 = -x2_1*x2_8 + x2_2*x2_7
    c2_4 = x2_0*x2_8 - x2_2*x2_6
    c2_5 = -x2_0*x2_7 + x2_1*x2_6
    c2_6 = x2_1*x2_5 - x2_2*x2_4
    c2_7 = -x2_0*x2_5 + x2_2*x2_3
    c2_8 = x2_0*x2_4 - x2_1*x2_3
    d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2
    zt3 = 1/(2*d2)
    x3_0 = c2_0*zt3 + x2_0/2
    x3_1 = c2_1*zt3 + x2_1/2
    x3_2 = c2_2*zt3 + x2_2/2
    x3_3 = c2_3*zt3 + x2_3/2
    x3_4 = c2_4*zt3 + x2_4/2
    x3_5 = c2_5*zt3 + x2_5/2
    x3_6 = c2_6*zt3 + x2_6/2
    x3_7 = c2_7*zt3 + x2_7/2
    x3_8 = c2_8*zt3 + x2_8/2
    c3_0 = x3_4*x3_8 - x3_5*x3_7
    c3_1 = -x3_3*x3_8 + x3_5*x3_6
    c3_2 = x3_3*x3_7 - x3_4*x3_6
    c3_3 = -x3_1*x3_8 + x3_2*x3_7
    c3_4 = x3_0*x3_8 - x3_2*x3_6
    c3_5 = -x3_0*x3_7 + x3_1*x3_6
    c3_6 = x3_1*x3_5 - x3_2*x3_4
    c3_7 = -x3_0*x3_5 + x3_2*x3_3
    c3_8 = x3_0*x3_4 - x3_1*x3_3
    d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2
    zt4 = 1/(2*d3)
    x4_0 = c3_0*zt4 + x3_0/2
    x4_1 = c3_1*zt4 + x3_1/2
    x4_2 = c3_2*zt4 + x3_2/2
    x4_3 = c3_3*zt4 + x3_3/2
    x4_4 = c3_4*zt4 + x3_4/2
    x4_5 = c3_5*zt4 + x3_5/2
    x4_6 = c3_6*zt4 + x3_6/2
    x4_7 = c3_7*zt4 + x3_7/2
    x4_8 = c3_8*zt4 + x3_8/2
    c4_0 = x4_4*x4_8 - x4_5*x4_7
    c4_1 = -x4_3*x4_8 + x4_5*x4_6
    c4_2 = x4_3*x4_7 - x4_4*x4_6
    c4_3 = -x4_1*x4_8 + x4_2*x4_7
    c4_4 = x4_0*x4_8 - x4_2*x4_6
    c4_5 = -x4_0*x4_7 + x4_1*x4_6
    c4_6 = x4_1*x4_5 - x4_2*x4_4
    c4_7 = -x4_0*x4_5 + x4_2*x4_3
    c4_8 = x4_0*x4_4 - x4_1*x4_3
    d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2
    zt5 = 1/(2*d4)
    x5_0 = c4_0*zt5 + x4_0/2
    x5_1 = c4_1*zt5 + x4_1/2
    x5_2 = c4_2*zt5 + x4_2/2
    x5_3 = c4_3*zt5 + x4_3/2
    x5_4 = c4_4*zt5 + x4_4/2
    x5_5 = c4_5*zt5 + x4_5/2
    x5_6 = c4_6*zt5 + x4_6/2
    x5_7 = c4_7*zt5 + x4_7/2
    x5_8 = c4_8*zt5 + x4_8/2
    c5_0 = x5_4*x5_8 - x5_5*x5_7
    c5_1 = -x5_3*x5_8 + x5_5*x5_6
    c5_2 = x5_3*x5_7 - x5_4*x5_6
    c5_3 = -x5_1*x5_8 + x5_2*x5_7
    c5_4 = x5_0*x5_8 - x5_2*x5_6
    c5_5 = -x5_0*x5_7 + x5_1*x5_6
    c5_6 = x5_1*x5_5 - x5_2*x5_4
    c5_7 = -x5_0*x5_5 + x5_2*x5_3
    c5_8 = x5_0*x5_4 - x5_1*x5_3
    d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2
    zt6 = 1/(2*d5)
    x6_0 = c5_0*zt6 + x5_0/2
    x6_1 = c5_1*zt6 + x5_1/2
    x6_2 = c5_2*zt6 + x5_2/2
    x6_3 = c5_3*zt6 + x5_3/2
    x6_4 = c5_4*zt6 + x5_4/2
    x6_5 = c5_5*zt6 + x5_5/2
    x6_6 = c5_6*zt6 + x5_6/2
    x6_7 = c5_7*zt6 + x5_7/2
    x6_8 = c5_8*zt6 + x5_8/2
    c6_0 = x6_4*x6_8 - x6_5*x6_7
    c6_1 = -x6_3*x6_8 + x6_5*x6_6
    c6_2 = x6_3*x6_7 - x6_4*x6_6
    c6_3 = -x6_1*x6_8 + x6_2*x6_7
    c6_4 = x6_0*x6_8 - x6_2*x6_6
    c6_5 = -x6_0*x6_7 + x6_1*x6_6
    c6_6 = x6_1*x6_5 - x6_2*x6_4
    c6_7 = -x6_0*x6_5 + x6_2*x6_3
    c6_8 = x6_0*x6_4 - x6_1*x6_3
    d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2
    zt7 = 1/(2*d6)
    x7_0 = c6_0*zt7 + x6_0/2
    x7_1 = c6_1*zt7 + x6_1/2
    x7_2 = c6_2*zt7 + x6_2/2
    x7_3 = c6_3*zt7 + x6_3/2
    x7_4 = c6_4*zt7 + x6_4/2
    x7_5 = c6_5*zt7 + x6_5/2
    x7_6 = c6_6*zt7 + x6_6/2
    x7_7 = c6_7*zt7 + x6_7/2
    x7_8 = c6_8*zt7 + x6_8/2
    c7_0 = x7_4*x7_8 - x7_5*x7_7
    c7_1 = -x7_3*x7_8 + x7_5*x7_6
    c7_2 = x7_3*x7_7 - x7_4*x7_6
    c7_3 = -x7_1*x7_8 + x7_2*x7_7
    c7_4 = x7_0*x7_8 - x7_2*x7_6
    c7_5 = -x7_0*x7_7 + x7_1*x7_6
    c7_6 = x7_1*x7_5 - x7_2*x7_4
    c7_7 = -x7_0*x7_5 + x7_2*x7_3
    c7_8 = x7_0*x7_4 - x7_1*x7_3
    d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2
    zt8 = 1/(2*d7)
    x8_0 = c7_0*zt8 + x7_0/2
    x8_1 = c7_1*zt8 + x7_1/2
    x8_2 = c7_2*zt8 + x7_2/2
    x8_3 = c7_3*zt8 + x7_3/2
    x8_4 = c7_4*zt8 + x7_4/2
    x8_5 = c7_5*zt8 + x7_5/2
    x8_6 = c7_6*zt8 + x7_6/2
    x8_7 = c7_7*zt8 + x7_7/2
    x8_8 = c7_8*zt8 + x7_8/2
    return (x8_0, x8_1, x8_2, x8_3, x8_4, x8_5, x8_6, x8_7, x8_8)


def dcm_orthonormalize(R):
    """Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q H (U V^T of the SVD). Method: X0 = sqrt(3) R / ||R||_F, then 8 Newton steps X <- (X + cof(X) / det X) / 2 (= (X + X^-T) / 2), the count derived so that every R with sigma_max / sigma_min <= 10 converges to 2^-60 (quadratic: an error e of a singular value becomes e^2 / (2 (1 + e))); a drifted or rounded DCM converges in 4. Scale-invariant; the nearest rotation of R^T is Q^T. det R <= 0 (a reflection or singular matrix has no nearby rotation) and non-finite R are rejected: NaN in C and CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R in float64 first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not overflow or underflow.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite R with det R > 0.  Seed equation: -.

    Args:
        R: 3x3 matrix, row-major semantics, matrix near a rotation, row-major, det R > 0.

    Returns:
        Q: 3x3 matrix, row-major semantics, nearest rotation matrix, row-major.
    """
    return _run("dcm_orthonormalize", (R,))


# ---------------------------------------------------------------- skew_jacobian
def _skew_jacobian(v0, v1, v2):
    """Scalar body of skew_jacobian: row-major input entries -> row-major outputs."""
    return (0, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0)


def skew_jacobian(v):
    """Jacobian of skew with respect to v: J[i, j] = d out_i / d v_j, rows = S (9) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from skew's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all v.  Seed equation: 41.

    Args:
        v: 3x1 column vector, vector.

    Returns:
        J: 9x3 matrix, row-major semantics, d(S) / dv, row-major (9 outputs x 3 inputs).
    """
    return _run("skew_jacobian", (v,))


# ---------------------------------------------------------------- rodrigues_rotate_jacobian_k
def _rodrigues_rotate_jacobian_k(k0, k1, k2, theta, v0, v1, v2):
    """Scalar body of rodrigues_rotate_jacobian_k: row-major input entries -> row-major outputs."""
    s = ca.sin(theta)
    h = ca.sin(theta/2)
    oc = 2*h**2
    d = oc*(k0*v0 + k1*v1 + k2*v2)
    D_d_0 = oc*v0
    D_d_1 = oc*v1
    D_d_2 = oc*v2
    zt0 = s*v2
    zt1 = s*v1
    zt2 = s*v0
    return (D_d_0*k0 + d, D_d_1*k0 + zt0, D_d_2*k0 - zt1, D_d_0*k1 - zt0, D_d_1*k1 + d, D_d_2*k1 + zt2, D_d_0*k2 + zt1, D_d_1*k2 - zt2, D_d_2*k2 + d)


def rodrigues_rotate_jacobian_k(k, theta, v):
    """Jacobian of rodrigues_rotate with respect to k: J[i, j] = d out_i / d k_j, rows = v_rot (3) flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation form extended off |k| = 1 as written (not homogeneous). Derived from rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 1, 10.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / dk, row-major (3 outputs x 3 inputs).
    """
    return _run("rodrigues_rotate_jacobian_k", (k, theta, v,))


# ---------------------------------------------------------------- rodrigues_rotate_jacobian_theta
def _rodrigues_rotate_jacobian_theta(k0, k1, k2, theta, v0, v1, v2):
    """Scalar body of rodrigues_rotate_jacobian_theta: row-major input entries -> row-major outputs."""
    zt0 = theta/2
    h = ca.sin(zt0)
    D_c_0 = -ca.sin(theta)
    D_s_0 = ca.cos(theta)
    D_h_0 = ca.cos(zt0)/2
    D_oc_0 = 4*D_h_0*h
    D_d_0 = D_oc_0*(k0*v0 + k1*v1 + k2*v2)
    return (D_c_0*v0 + D_d_0*k0 + D_s_0*(k1*v2 - k2*v1), D_c_0*v1 + D_d_0*k1 + D_s_0*(-k0*v2 + k2*v0), D_c_0*v2 + D_d_0*k2 + D_s_0*(k0*v1 - k1*v0))


def rodrigues_rotate_jacobian_theta(k, theta, v):
    """Jacobian of rodrigues_rotate with respect to theta: J[i, j] = d out_i / d theta_j, rows = v_rot (3) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 1, 10.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x1 column vector, d(v_rot) / dtheta, row-major (3 outputs x 1 inputs).
    """
    return _run("rodrigues_rotate_jacobian_theta", (k, theta, v,))


# ---------------------------------------------------------------- rodrigues_rotate_jacobian_v
def _rodrigues_rotate_jacobian_v(k0, k1, k2, theta, v0, v1, v2):
    """Scalar body of rodrigues_rotate_jacobian_v: row-major input entries -> row-major outputs."""
    c = ca.cos(theta)
    s = ca.sin(theta)
    h = ca.sin(theta/2)
    oc = 2*h**2
    D_d_0 = k0*oc
    D_d_1 = k1*oc
    D_d_2 = k2*oc
    zt0 = k2*s
    zt1 = k1*s
    zt2 = k0*s
    return (D_d_0*k0 + c, D_d_1*k0 - zt0, D_d_2*k0 + zt1, D_d_0*k1 + zt0, D_d_1*k1 + c, D_d_2*k1 - zt2, D_d_0*k2 - zt1, D_d_1*k2 + zt2, D_d_2*k2 + c)


def rodrigues_rotate_jacobian_v(k, theta, v):
    """Jacobian of rodrigues_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 1, 10.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / dv, row-major (3 outputs x 3 inputs).
    """
    return _run("rodrigues_rotate_jacobian_v", (k, theta, v,))


# ---------------------------------------------------------------- axis_angle_to_dcm_jacobian_k
def _axis_angle_to_dcm_jacobian_k(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_dcm_jacobian_k: row-major input entries -> row-major outputs."""
    s = ca.sin(theta)
    h = ca.sin(theta/2)
    oc = 2*h**2
    zt0 = k0*oc
    zt1 = k1*oc
    zt2 = -s
    zt3 = k2*oc
    return (2*zt0, 0, 0, zt1, zt0, zt2, zt3, s, zt0, zt1, zt0, s, 0, 2*zt1, 0, zt2, zt3, zt1, zt3, zt2, zt0, s, zt3, zt1, 0, 0, 2*zt3)


def axis_angle_to_dcm_jacobian_k(k, theta):
    """Jacobian of axis_angle_to_dcm with respect to k: J[i, j] = d out_i / d k_j, rows = R (9) flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 2.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dk, row-major (9 outputs x 3 inputs).
    """
    return _run("axis_angle_to_dcm_jacobian_k", (k, theta,))


# ---------------------------------------------------------------- axis_angle_to_dcm_jacobian_theta
def _axis_angle_to_dcm_jacobian_theta(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_dcm_jacobian_theta: row-major input entries -> row-major outputs."""
    zt0 = theta/2
    h = ca.sin(zt0)
    D_s_0 = ca.cos(theta)
    D_h_0 = ca.cos(zt0)/2
    D_oc_0 = 4*D_h_0*h
    zt1 = D_s_0*k2
    zt2 = D_oc_0*k0
    zt3 = k1*zt2
    zt4 = D_s_0*k1
    zt5 = k2*zt2
    zt6 = D_s_0*k0
    zt7 = D_oc_0*k1*k2
    return (D_oc_0*(k0**2 - 1), -zt1 + zt3, zt4 + zt5, zt1 + zt3, D_oc_0*(k1**2 - 1), -zt6 + zt7, -zt4 + zt5, zt6 + zt7, D_oc_0*(k2**2 - 1))


def axis_angle_to_dcm_jacobian_theta(k, theta):
    """Jacobian of axis_angle_to_dcm with respect to theta: J[i, j] = d out_i / d theta_j, rows = R (9) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: |k| = 1.  Seed equation: 2.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        J: 9x1 column vector, d(R) / dtheta, row-major (9 outputs x 1 inputs).
    """
    return _run("axis_angle_to_dcm_jacobian_theta", (k, theta,))


# ---------------------------------------------------------------- axis_angle_to_quat_jacobian_k
def _axis_angle_to_quat_jacobian_k(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_quat_jacobian_k: row-major input entries -> row-major outputs."""
    s = ca.sin(theta/2)
    return (0, 0, 0, s, 0, 0, 0, s, 0, 0, 0, s)


def axis_angle_to_quat_jacobian_k(k, theta):
    """Jacobian of axis_angle_to_quat with respect to k: J[i, j] = d out_i / d k_j, rows = q (4) flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |k| = 1.  Seed equation: 29, 30.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dk, row-major (4 outputs x 3 inputs).
    """
    return _run("axis_angle_to_quat_jacobian_k", (k, theta,))


# ---------------------------------------------------------------- axis_angle_to_quat_jacobian_theta
def _axis_angle_to_quat_jacobian_theta(k0, k1, k2, theta):
    """Scalar body of axis_angle_to_quat_jacobian_theta: row-major input entries -> row-major outputs."""
    zt0 = theta/2
    D_c_0 = -ca.sin(zt0)/2
    D_s_0 = ca.cos(zt0)/2
    return (D_c_0, D_s_0*k0, D_s_0*k1, D_s_0*k2)


def axis_angle_to_quat_jacobian_theta(k, theta):
    """Jacobian of axis_angle_to_quat with respect to theta: J[i, j] = d out_i / d theta_j, rows = q (4) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |k| = 1.  Seed equation: 29, 30.

    Args:
        k: 3x1 column vector, unit rotation axis.
        theta: 1x1 scalar, rotation angle [rad].

    Returns:
        J: 4x1 column vector, d(q) / dtheta, row-major (4 outputs x 1 inputs).
    """
    return _run("axis_angle_to_quat_jacobian_theta", (k, theta,))


# ---------------------------------------------------------------- quat_to_dcm_jacobian
def _quat_to_dcm_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    t1 = 2*q1
    t2 = 2*q2
    t3 = 2*q3
    zt0 = 2*q2
    zt1 = -t2 - zt0
    zt2 = -2*q3 - t3
    zt3 = 2*q1
    zt4 = 2*q0
    zt5 = -zt4
    zt6 = -t1 - zt3
    return (0, 0, zt1, zt2, -t3, t2, zt3, zt5, t2, t3, zt4, zt3, t3, t2, zt3, zt4, 0, zt6, 0, zt2, -t1, zt5, t3, zt0, -t2, t3, zt5, zt3, t1, zt4, t3, zt0, 0, zt6, zt1, 0)


def quat_to_dcm_jacobian(q):
    """Jacobian of quat_to_dcm with respect to q: J[i, j] = d out_i / d q_j, rows = R (9) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form extended off |q| = 1 as written (not homogeneous); the attitude-error form is quat_to_dcm_tangent_jacobian. Derived from quat_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 9x4 matrix, row-major semantics, d(R) / dq, row-major (9 outputs x 4 inputs).
    """
    return _run("quat_to_dcm_jacobian", (q,))


# ---------------------------------------------------------------- quat_multiply_jacobian_p
def _quat_multiply_jacobian_p(p0, p1, p2, p3, q0, q1, q2, q3):
    """Scalar body of quat_multiply_jacobian_p: row-major input entries -> row-major outputs."""
    zt0 = -q1
    zt1 = -q2
    zt2 = -q3
    return (q0, zt0, zt1, zt2, q1, q0, q3, zt1, q2, zt2, q0, q1, q3, q2, zt0, q0)


def quat_multiply_jacobian_p(p, q):
    """Jacobian of quat_multiply with respect to p: J[i, j] = d out_i / d p_j, rows = r (4) flattened row-major, columns = p flattened row-major; d/dp in R^4. Derived from quat_multiply's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all p, q.  Seed equation: 32.

    Args:
        p: 4x1 column vector, unit quaternion [w, x, y, z].
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 4x4 matrix, row-major semantics, d(r) / dp, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_multiply_jacobian_p", (p, q,))


# ---------------------------------------------------------------- quat_multiply_jacobian_q
def _quat_multiply_jacobian_q(p0, p1, p2, p3, q0, q1, q2, q3):
    """Scalar body of quat_multiply_jacobian_q: row-major input entries -> row-major outputs."""
    zt0 = -p1
    zt1 = -p2
    zt2 = -p3
    return (p0, zt0, zt1, zt2, p1, p0, zt2, p2, p2, p3, p0, zt0, p3, zt1, p1, p0)


def quat_multiply_jacobian_q(p, q):
    """Jacobian of quat_multiply with respect to q: J[i, j] = d out_i / d q_j, rows = r (4) flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_multiply's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all p, q.  Seed equation: 32.

    Args:
        p: 4x1 column vector, unit quaternion [w, x, y, z].
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 4x4 matrix, row-major semantics, d(r) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_multiply_jacobian_q", (p, q,))


# ---------------------------------------------------------------- quat_conjugate_jacobian
def _quat_conjugate_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_conjugate_jacobian: row-major input entries -> row-major outputs."""
    return (1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1)


def quat_conjugate_jacobian(q):
    """Jacobian of quat_conjugate with respect to q: J[i, j] = d out_i / d q_j, rows = qc (4) flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_conjugate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all q.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 4x4 matrix, row-major semantics, d(qc) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_conjugate_jacobian", (q,))


# ---------------------------------------------------------------- quat_normalize_jacobian
def _quat_normalize_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_normalize_jacobian: row-major input entries -> row-major outputs."""
    n2r = q0**2 + q1**2 + q2**2 + q3**2
    D_n2r_0 = 2*q0
    D_n2r_1 = 2*q1
    D_n2r_2 = 2*q2
    D_n2r_3 = 2*q3
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select b0, b1, b2, b3, n2: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    b0 = ca.if_else(cond2_0, q0, u0)
    b1 = ca.if_else(cond2_0, q1, u1)
    b2 = ca.if_else(cond2_0, q2, u2)
    b3 = ca.if_else(cond2_0, q3, u3)
    n2 = ca.if_else(cond2_0, n2r, u0**2 + u1**2 + u2**2 + u3**2)
    # select D_b0_0, D_b1_1, D_b2_2, D_b3_3, D_n2_0, D_n2_1, D_n2_2, D_n2_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_b0_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_b1_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_b2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_b3_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_n2_0 = ca.if_else(cond3_0, D_n2r_0, 2*D_u0_0*u0)
    D_n2_1 = ca.if_else(cond3_0, D_n2r_1, 2*D_u1_1*u1)
    D_n2_2 = ca.if_else(cond3_0, D_n2r_2, 2*D_u2_2*u2)
    D_n2_3 = ca.if_else(cond3_0, D_n2r_3, 2*D_u3_3*u3)
    inv = 1/ca.sqrt(n2)
    zt4 = inv/(2*n2)
    D_inv_0 = -D_n2_0*zt4
    D_inv_1 = -D_n2_1*zt4
    D_inv_2 = -D_n2_2*zt4
    D_inv_3 = -D_n2_3*zt4
    return (D_b0_0*inv + D_inv_0*b0, D_inv_1*b0, D_inv_2*b0, D_inv_3*b0, D_inv_0*b1, D_b1_1*inv + D_inv_1*b1, D_inv_2*b1, D_inv_3*b1, D_inv_0*b2, D_inv_1*b2, D_b2_2*inv + D_inv_2*b2, D_inv_3*b2, D_inv_0*b3, D_inv_1*b3, D_inv_2*b3, D_b3_3*inv + D_inv_3*b3)


def quat_normalize_jacobian(q):
    """Jacobian of quat_normalize with respect to q: J[i, j] = d out_i / d q_j, rows = qn (4) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_normalize's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: q != 0 (any finite scale).  Seed equation: 30.

    Args:
        q: 4x1 column vector, non-zero quaternion.

    Returns:
        J: 4x4 matrix, row-major semantics, d(qn) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_normalize_jacobian", (q,))


# ---------------------------------------------------------------- quat_rotate_jacobian_q
def _quat_rotate_jacobian_q(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_rotate_jacobian_q: row-major input entries -> row-major outputs."""
    zt0 = q2*v2
    zt1 = q3*v0
    zt2 = q1*v1
    tx = -q3*v1 + zt0
    ty = -q1*v2 + zt1
    tz = -q2*v0 + zt2
    D_tx_3 = -v1
    D_ty_1 = -v2
    D_tz_2 = -v0
    D_sx_1 = -D_ty_1*q3 + q2*v1
    D_sx_2 = D_tz_2*q2 + q0*v2 + tz
    D_sx_3 = D_tx_3*q0 - ty - zt1
    D_sy_1 = D_ty_1*q0 - tz - zt2
    D_sy_2 = -D_tz_2*q1 + q3*v2
    D_sy_3 = D_tx_3*q3 + q0*v0 + tx
    D_sz_1 = D_ty_1*q1 + q0*v1 + ty
    D_sz_2 = D_tz_2*q0 - tx - zt0
    D_sz_3 = -D_tx_3*q2 + q1*v0
    return (2*tx, 2*D_sx_1, 2*D_sx_2, 2*D_sx_3, 2*ty, 2*D_sy_1, 2*D_sy_2, 2*D_sy_3, 2*tz, 2*D_sz_1, 2*D_sz_2, 2*D_sz_3)


def quat_rotate_jacobian_q(q, v):
    """Jacobian of quat_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form extended off |q| = 1 as written (not homogeneous); the attitude-error form is quat_rotate_tangent_jacobian_q. Derived from quat_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x4 matrix, row-major semantics, d(v_rot) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_rotate_jacobian_q", (q, v,))


# ---------------------------------------------------------------- quat_rotate_jacobian_v
def _quat_rotate_jacobian_v(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_rotate_jacobian_v: row-major input entries -> row-major outputs."""
    D_tx_1 = -q3
    D_ty_2 = -q1
    D_tz_0 = -q2
    D_sx_0 = D_tz_0*q2 - q3**2
    D_sx_1 = D_tx_1*q0 + q1*q2
    D_sx_2 = -D_ty_2*q3 + q0*q2
    D_sy_0 = -D_tz_0*q1 + q0*q3
    D_sy_1 = D_tx_1*q3 - q1**2
    D_sy_2 = D_ty_2*q0 + q2*q3
    D_sz_0 = D_tz_0*q0 + q1*q3
    D_sz_1 = -D_tx_1*q2 + q0*q1
    D_sz_2 = D_ty_2*q1 - q2**2
    D_gx_0 = D_sx_0 + 1/2
    D_gy_1 = D_sy_1 + 1/2
    D_gz_2 = D_sz_2 + 1/2
    return (2*D_gx_0, 2*D_sx_1, 2*D_sx_2, 2*D_sy_0, 2*D_gy_1, 2*D_sy_2, 2*D_sz_0, 2*D_sz_1, 2*D_gz_2)


def quat_rotate_jacobian_v(q, v):
    """Jacobian of quat_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / dv, row-major (3 outputs x 3 inputs).
    """
    return _run("quat_rotate_jacobian_v", (q, v,))


# ---------------------------------------------------------------- dcm_to_quat_jacobian
def _dcm_to_quat_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = R11 + R22
    sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0
    hp = R00 + 1
    hs = zt0
    hm = 1 - R00
    hd = R11 - R22
    t0 = hp + hs
    t1 = hp - hs
    t2 = hd + hm
    t3 = -hd + hm
    # select qw, D_root0, D_root1, D_root2, D_root3: q0 largest | q1 largest | q2 largest | q3 largest
    cond0_0 = ca.logic_and((t0 >= t1), ca.logic_and((t0 >= t2), (t0 >= t3)))  # q0 largest
    cond0_1 = ca.logic_and((t1 >= t2), (t1 >= t3))  # q1 largest
    cond0_2 = (t2 >= t3)  # q2 largest
    t0_safe0_0 = ca.if_else(cond0_0, t0, 1)
    zt1 = ca.sqrt(t0_safe0_0)
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # q1 largest
    t1_safe0_1 = ca.if_else(taken0_1, t1, 1)
    zt2 = ca.sqrt(t1_safe0_1)
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # q2 largest
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    zt3 = ca.sqrt(t2_safe0_2)
    taken0_3 = ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2)))  # q3 largest
    t3_safe0_3 = ca.if_else(taken0_3, t3, 1)
    zt4 = ca.sqrt(t3_safe0_3)
    qw = ca.if_else(cond0_0, zt1/2, ca.if_else(cond0_1, (-R12 + R21)/(2*zt2), ca.if_else(cond0_2, (R02 - R20)/(2*zt3), (-R01 + R10)/(2*zt4))))
    D_root0 = ca.if_else(cond0_0, zt1, ca.if_else(cond0_1, 1, ca.if_else(cond0_2, 1, 1)))
    D_root1 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, zt2, ca.if_else(cond0_2, 1, 1)))
    D_root2 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, 1, ca.if_else(cond0_2, zt3, 1)))
    D_root3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, 1, ca.if_else(cond0_2, 1, zt4)))
    # select D_qw_0, D_qw_1, D_qw_2, D_qw_3, D_qw_4, D_qw_5, D_qw_6, D_qw_7, D_qw_8, D_qx_0, D_qx_1, D_qx_2, D_qx_3, D_qx_4, D_qx_5, D_qx_6, D_qx_7, D_qx_8, D_qy_0, D_qy_1, D_qy_2, D_qy_3, D_qy_4, D_qy_5, D_qy_6, D_qy_7, D_qy_8, D_qz_0, D_qz_1, D_qz_2, D_qz_3, D_qz_4, D_qz_5, D_qz_6, D_qz_7, D_qz_8: q0 largest | q1 largest | q2 largest | q3 largest
    cond1_0 = ca.logic_and((t0 >= t1), ca.logic_and((t0 >= t2), (t0 >= t3)))  # q0 largest
    cond1_1 = ca.logic_and((t1 >= t2), (t1 >= t3))  # q1 largest
    cond1_2 = (t2 >= t3)  # q2 largest
    zt5 = 1/D_root0
    zt6 = zt5/4
    zt7 = 1/(4*D_root0**3)
    zt8 = -zt7*(-R12 + R21)
    zt9 = zt5/2
    zt10 = -zt9
    zt11 = -zt7*(R02 - R20)
    zt12 = -zt7*(-R01 + R10)
    zt13 = 1/(4*D_root1**3)
    zt14 = zt13*(-R12 + R21)
    zt15 = 1/D_root1
    zt16 = zt15/2
    zt17 = zt15/4
    zt18 = -zt17
    zt19 = zt13*(R01 + R10)
    zt20 = zt13*(R02 + R20)
    zt21 = 1/(4*D_root2**3)
    zt22 = zt21*(R02 - R20)
    zt23 = 1/D_root2
    zt24 = zt23/2
    zt25 = zt21*(R01 + R10)
    zt26 = zt23/4
    zt27 = -zt26
    zt28 = zt21*(R12 + R21)
    zt29 = 1/(4*D_root3**3)
    zt30 = zt29*(-R01 + R10)
    zt31 = 1/D_root3
    zt32 = zt31/2
    zt33 = zt29*(R02 + R20)
    zt34 = zt29*(R12 + R21)
    zt35 = zt31/4
    zt36 = -zt35
    D_qw_0 = ca.if_else(cond1_0, zt6, ca.if_else(cond1_1, -zt14, ca.if_else(cond1_2, zt22, zt30)))
    D_qw_1 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, -zt32)))
    D_qw_2 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, zt24, 0)))
    D_qw_3 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, zt32)))
    D_qw_4 = ca.if_else(cond1_0, zt6, ca.if_else(cond1_1, zt14, ca.if_else(cond1_2, -zt22, zt30)))
    D_qw_5 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, -zt16, ca.if_else(cond1_2, 0, 0)))
    D_qw_6 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, -zt24, 0)))
    D_qw_7 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, zt16, ca.if_else(cond1_2, 0, 0)))
    D_qw_8 = ca.if_else(cond1_0, zt6, ca.if_else(cond1_1, zt14, ca.if_else(cond1_2, zt22, -zt30)))
    D_qx_0 = ca.if_else(cond1_0, zt8, ca.if_else(cond1_1, zt17, ca.if_else(cond1_2, zt25, zt33)))
    D_qx_1 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, zt24, 0)))
    D_qx_2 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, zt32)))
    D_qx_3 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, zt24, 0)))
    D_qx_4 = ca.if_else(cond1_0, zt8, ca.if_else(cond1_1, zt18, ca.if_else(cond1_2, -zt25, zt33)))
    D_qx_5 = ca.if_else(cond1_0, zt10, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qx_6 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, zt32)))
    D_qx_7 = ca.if_else(cond1_0, zt9, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qx_8 = ca.if_else(cond1_0, zt8, ca.if_else(cond1_1, zt18, ca.if_else(cond1_2, zt25, -zt33)))
    D_qy_0 = ca.if_else(cond1_0, zt11, ca.if_else(cond1_1, -zt19, ca.if_else(cond1_2, zt27, zt34)))
    D_qy_1 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, zt16, ca.if_else(cond1_2, 0, 0)))
    D_qy_2 = ca.if_else(cond1_0, zt9, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qy_3 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, zt16, ca.if_else(cond1_2, 0, 0)))
    D_qy_4 = ca.if_else(cond1_0, zt11, ca.if_else(cond1_1, zt19, ca.if_else(cond1_2, zt26, zt34)))
    D_qy_5 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, zt32)))
    D_qy_6 = ca.if_else(cond1_0, zt10, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qy_7 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, zt32)))
    D_qy_8 = ca.if_else(cond1_0, zt11, ca.if_else(cond1_1, zt19, ca.if_else(cond1_2, zt27, -zt34)))
    D_qz_0 = ca.if_else(cond1_0, zt12, ca.if_else(cond1_1, -zt20, ca.if_else(cond1_2, zt28, zt36)))
    D_qz_1 = ca.if_else(cond1_0, zt10, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qz_2 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, zt16, ca.if_else(cond1_2, 0, 0)))
    D_qz_3 = ca.if_else(cond1_0, zt9, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, 0, 0)))
    D_qz_4 = ca.if_else(cond1_0, zt12, ca.if_else(cond1_1, zt20, ca.if_else(cond1_2, -zt28, zt36)))
    D_qz_5 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, zt24, 0)))
    D_qz_6 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, zt16, ca.if_else(cond1_2, 0, 0)))
    D_qz_7 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, 0, ca.if_else(cond1_2, zt24, 0)))
    D_qz_8 = ca.if_else(cond1_0, zt12, ca.if_else(cond1_1, zt20, ca.if_else(cond1_2, zt28, zt35)))
    # select D_w_0, D_w_1, D_w_2, D_w_3, D_w_4, D_w_5, D_w_6, D_w_7, D_w_8, D_x_0, D_x_1, D_x_2, D_x_3, D_x_4, D_x_5, D_x_6, D_x_7, D_x_8, D_y_0, D_y_1, D_y_2, D_y_3, D_y_4, D_y_5, D_y_6, D_y_7, D_y_8, D_z_0, D_z_1, D_z_2, D_z_3, D_z_4, D_z_5, D_z_6, D_z_7, D_z_8: w < 0 | w >= 0 | non-finite entry: NaN
    cond2_0 = ca.logic_and((qw < 0), (ca.fabs(sum9) <= 9))  # w < 0
    cond2_1 = (ca.fabs(sum9) <= 9)  # w >= 0
    D_w_0 = ca.if_else(cond2_0, -D_qw_0, ca.if_else(cond2_1, D_qw_0, float("nan")))
    D_w_1 = ca.if_else(cond2_0, -D_qw_1, ca.if_else(cond2_1, D_qw_1, float("nan")))
    D_w_2 = ca.if_else(cond2_0, -D_qw_2, ca.if_else(cond2_1, D_qw_2, float("nan")))
    D_w_3 = ca.if_else(cond2_0, -D_qw_3, ca.if_else(cond2_1, D_qw_3, float("nan")))
    D_w_4 = ca.if_else(cond2_0, -D_qw_4, ca.if_else(cond2_1, D_qw_4, float("nan")))
    D_w_5 = ca.if_else(cond2_0, -D_qw_5, ca.if_else(cond2_1, D_qw_5, float("nan")))
    D_w_6 = ca.if_else(cond2_0, -D_qw_6, ca.if_else(cond2_1, D_qw_6, float("nan")))
    D_w_7 = ca.if_else(cond2_0, -D_qw_7, ca.if_else(cond2_1, D_qw_7, float("nan")))
    D_w_8 = ca.if_else(cond2_0, -D_qw_8, ca.if_else(cond2_1, D_qw_8, float("nan")))
    D_x_0 = ca.if_else(cond2_0, -D_qx_0, ca.if_else(cond2_1, D_qx_0, float("nan")))
    D_x_1 = ca.if_else(cond2_0, -D_qx_1, ca.if_else(cond2_1, D_qx_1, float("nan")))
    D_x_2 = ca.if_else(cond2_0, -D_qx_2, ca.if_else(cond2_1, D_qx_2, float("nan")))
    D_x_3 = ca.if_else(cond2_0, -D_qx_3, ca.if_else(cond2_1, D_qx_3, float("nan")))
    D_x_4 = ca.if_else(cond2_0, -D_qx_4, ca.if_else(cond2_1, D_qx_4, float("nan")))
    D_x_5 = ca.if_else(cond2_0, -D_qx_5, ca.if_else(cond2_1, D_qx_5, float("nan")))
    D_x_6 = ca.if_else(cond2_0, -D_qx_6, ca.if_else(cond2_1, D_qx_6, float("nan")))
    D_x_7 = ca.if_else(cond2_0, -D_qx_7, ca.if_else(cond2_1, D_qx_7, float("nan")))
    D_x_8 = ca.if_else(cond2_0, -D_qx_8, ca.if_else(cond2_1, D_qx_8, float("nan")))
    D_y_0 = ca.if_else(cond2_0, -D_qy_0, ca.if_else(cond2_1, D_qy_0, float("nan")))
    D_y_1 = ca.if_else(cond2_0, -D_qy_1, ca.if_else(cond2_1, D_qy_1, float("nan")))
    D_y_2 = ca.if_else(cond2_0, -D_qy_2, ca.if_else(cond2_1, D_qy_2, float("nan")))
    D_y_3 = ca.if_else(cond2_0, -D_qy_3, ca.if_else(cond2_1, D_qy_3, float("nan")))
    D_y_4 = ca.if_else(cond2_0, -D_qy_4, ca.if_else(cond2_1, D_qy_4, float("nan")))
    D_y_5 = ca.if_else(cond2_0, -D_qy_5, ca.if_else(cond2_1, D_qy_5, float("nan")))
    D_y_6 = ca.if_else(cond2_0, -D_qy_6, ca.if_else(cond2_1, D_qy_6, float("nan")))
    D_y_7 = ca.if_else(cond2_0, -D_qy_7, ca.if_else(cond2_1, D_qy_7, float("nan")))
    D_y_8 = ca.if_else(cond2_0, -D_qy_8, ca.if_else(cond2_1, D_qy_8, float("nan")))
    D_z_0 = ca.if_else(cond2_0, -D_qz_0, ca.if_else(cond2_1, D_qz_0, float("nan")))
    D_z_1 = ca.if_else(cond2_0, -D_qz_1, ca.if_else(cond2_1, D_qz_1, float("nan")))
    D_z_2 = ca.if_else(cond2_0, -D_qz_2, ca.if_else(cond2_1, D_qz_2, float("nan")))
    D_z_3 = ca.if_else(cond2_0, -D_qz_3, ca.if_else(cond2_1, D_qz_3, float("nan")))
    D_z_4 = ca.if_else(cond2_0, -D_qz_4, ca.if_else(cond2_1, D_qz_4, float("nan")))
    D_z_5 = ca.if_else(cond2_0, -D_qz_5, ca.if_else(cond2_1, D_qz_5, float("nan")))
    D_z_6 = ca.if_else(cond2_0, -D_qz_6, ca.if_else(cond2_1, D_qz_6, float("nan")))
    D_z_7 = ca.if_else(cond2_0, -D_qz_7, ca.if_else(cond2_1, D_qz_7, float("nan")))
    D_z_8 = ca.if_else(cond2_0, -D_qz_8, ca.if_else(cond2_1, D_qz_8, float("nan")))
    return (D_w_0, D_w_1, D_w_2, D_w_3, D_w_4, D_w_5, D_w_6, D_w_7, D_w_8, D_x_0, D_x_1, D_x_2, D_x_3, D_x_4, D_x_5, D_x_6, D_x_7, D_x_8, D_y_0, D_y_1, D_y_2, D_y_3, D_y_4, D_y_5, D_y_6, D_y_7, D_y_8, D_z_0, D_z_1, D_z_2, D_z_3, D_z_4, D_z_5, D_z_6, D_z_7, D_z_8)


def dcm_to_quat_jacobian(R):
    """Jacobian of dcm_to_quat with respect to R: J[i, j] = d out_i / d R_j, rows = q (4) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 31 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 4x9 matrix, row-major semantics, d(q) / dR, row-major (4 outputs x 9 inputs).
    """
    return _run("dcm_to_quat_jacobian", (R,))


# ---------------------------------------------------------------- rotvec_to_quat_jacobian
def _rotvec_to_quat_jacobian(phi0, phi1, phi2):
    """Scalar body of rotvec_to_quat_jacobian: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    D_t2_0 = 2*phi0
    D_t2_1 = 2*phi1
    D_t2_2 = 2*phi2
    # select u0, u1, u2, mh: |phi|^2 finite: unused
    u0 = 0
    u1 = 0
    u2 = 0
    mh = 0
    # select D_u0_0, D_u1_1, D_u2_2: |phi|^2 finite: unused
    D_u0_0 = 0
    D_u1_1 = 0
    D_u2_2 = 0
    # select D_root0, D_root1: Taylor | closed form
    cond2_0 = (t2 < _ROTVEC_SMALL_F64)  # Taylor
    taken2_1 = ca.logic_not(cond2_0)  # closed form
    t2_safe2_1 = ca.if_else(taken2_1, t2, 1)
    D_root0 = ca.if_else(cond2_0, 1, ca.sqrt(t2_safe2_1))
    D_root1 = ca.if_else(cond2_0, 1, 1)
    # select D_w_0, D_w_1, D_w_2, D_x_0, D_x_1, D_x_2, D_y_0, D_y_1, D_y_2, D_z_0, D_z_1, D_z_2: Taylor | closed form
    cond3_0 = (t2 < _ROTVEC_SMALL_F64)  # Taylor
    zt5 = t2*(1/192 - t2/15360) - 1/8
    zt6 = t2*(1/1920 - t2/215040) - 1/48
    zt7 = phi0*zt6
    zt8 = t2*(t2/3840 - 1/48) + 1/2
    zt9 = phi1*zt6
    zt10 = phi2*zt6
    taken3_1 = ca.logic_not(cond3_0)  # closed form
    t2_safe3_1 = ca.if_else(taken3_1, t2, 1)
    zt11 = D_root0/2
    zt12 = ca.sin(zt11)
    zt13 = zt12/D_root0
    zt14 = zt13/4
    zt15 = zt12/(2*D_root0**3)
    zt16 = ca.cos(zt11)/(4*t2_safe3_1)
    zt17 = -phi0*zt15 + phi0*zt16
    zt18 = -phi1*zt15 + phi1*zt16
    zt19 = -phi2*zt15 + phi2*zt16
    D_w_0 = ca.if_else(cond3_0, D_t2_0*zt5, -D_t2_0*zt14)
    D_w_1 = ca.if_else(cond3_0, D_t2_1*zt5, -D_t2_1*zt14)
    D_w_2 = ca.if_else(cond3_0, D_t2_2*zt5, -D_t2_2*zt14)
    D_x_0 = ca.if_else(cond3_0, D_t2_0*zt7 + zt8, D_t2_0*zt17 + zt13)
    D_x_1 = ca.if_else(cond3_0, D_t2_1*zt7, D_t2_1*zt17)
    D_x_2 = ca.if_else(cond3_0, D_t2_2*zt7, D_t2_2*zt17)
    D_y_0 = ca.if_else(cond3_0, D_t2_0*zt9, D_t2_0*zt18)
    D_y_1 = ca.if_else(cond3_0, D_t2_1*zt9 + zt8, D_t2_1*zt18 + zt13)
    D_y_2 = ca.if_else(cond3_0, D_t2_2*zt9, D_t2_2*zt18)
    D_z_0 = ca.if_else(cond3_0, D_t2_0*zt10, D_t2_0*zt19)
    D_z_1 = ca.if_else(cond3_0, D_t2_1*zt10, D_t2_1*zt19)
    D_z_2 = ca.if_else(cond3_0, D_t2_2*zt10 + zt8, D_t2_2*zt19 + zt13)
    return (D_w_0, D_w_1, D_w_2, D_x_0, D_x_1, D_x_2, D_y_0, D_y_1, D_y_2, D_z_0, D_z_1, D_z_2)


def rotvec_to_quat_jacobian(phi):
    """Jacobian of rotvec_to_quat with respect to phi: J[i, j] = d out_i / d phi_j, rows = q (4) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from rotvec_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.  Seed equation: 29, 23.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dphi, row-major (4 outputs x 3 inputs).
    """
    return _run("rotvec_to_quat_jacobian", (phi,))


# ---------------------------------------------------------------- rotvec_to_dcm_jacobian
def _rotvec_to_dcm_jacobian(phi0, phi1, phi2):
    """Scalar body of rotvec_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    qw, qx, qy, qz = _rotvec_to_quat(phi0, phi1, phi2)
    J1phi_0_0, J1phi_0_1, J1phi_0_2, J1phi_1_0, J1phi_1_1, J1phi_1_2, J1phi_2_0, J1phi_2_1, J1phi_2_2, J1phi_3_0, J1phi_3_1, J1phi_3_2 = _rotvec_to_quat_jacobian(phi0, phi1, phi2)
    J3q_0_0, J3q_0_1, J3q_0_2, J3q_0_3, J3q_1_0, J3q_1_1, J3q_1_2, J3q_1_3, J3q_2_0, J3q_2_1, J3q_2_2, J3q_2_3, J3q_3_0, J3q_3_1, J3q_3_2, J3q_3_3, J3q_4_0, J3q_4_1, J3q_4_2, J3q_4_3, J3q_5_0, J3q_5_1, J3q_5_2, J3q_5_3, J3q_6_0, J3q_6_1, J3q_6_2, J3q_6_3, J3q_7_0, J3q_7_1, J3q_7_2, J3q_7_3, J3q_8_0, J3q_8_1, J3q_8_2, J3q_8_3 = _quat_to_dcm_jacobian(qw, qx, qy, qz)
    D_r0_0 = J1phi_0_0*J3q_0_0 + J1phi_1_0*J3q_0_1 + J1phi_2_0*J3q_0_2 + J1phi_3_0*J3q_0_3
    D_r0_1 = J1phi_0_1*J3q_0_0 + J1phi_1_1*J3q_0_1 + J1phi_2_1*J3q_0_2 + J1phi_3_1*J3q_0_3
    D_r0_2 = J1phi_0_2*J3q_0_0 + J1phi_1_2*J3q_0_1 + J1phi_2_2*J3q_0_2 + J1phi_3_2*J3q_0_3
    D_r1_0 = J1phi_0_0*J3q_1_0 + J1phi_1_0*J3q_1_1 + J1phi_2_0*J3q_1_2 + J1phi_3_0*J3q_1_3
    D_r1_1 = J1phi_0_1*J3q_1_0 + J1phi_1_1*J3q_1_1 + J1phi_2_1*J3q_1_2 + J1phi_3_1*J3q_1_3
    D_r1_2 = J1phi_0_2*J3q_1_0 + J1phi_1_2*J3q_1_1 + J1phi_2_2*J3q_1_2 + J1phi_3_2*J3q_1_3
    D_r2_0 = J1phi_0_0*J3q_2_0 + J1phi_1_0*J3q_2_1 + J1phi_2_0*J3q_2_2 + J1phi_3_0*J3q_2_3
    D_r2_1 = J1phi_0_1*J3q_2_0 + J1phi_1_1*J3q_2_1 + J1phi_2_1*J3q_2_2 + J1phi_3_1*J3q_2_3
    D_r2_2 = J1phi_0_2*J3q_2_0 + J1phi_1_2*J3q_2_1 + J1phi_2_2*J3q_2_2 + J1phi_3_2*J3q_2_3
    D_r3_0 = J1phi_0_0*J3q_3_0 + J1phi_1_0*J3q_3_1 + J1phi_2_0*J3q_3_2 + J1phi_3_0*J3q_3_3
    D_r3_1 = J1phi_0_1*J3q_3_0 + J1phi_1_1*J3q_3_1 + J1phi_2_1*J3q_3_2 + J1phi_3_1*J3q_3_3
    D_r3_2 = J1phi_0_2*J3q_3_0 + J1phi_1_2*J3q_3_1 + J1phi_2_2*J3q_3_2 + J1phi_3_2*J3q_3_3
    D_r4_0 = J1phi_0_0*J3q_4_0 + J1phi_1_0*J3q_4_1 + J1phi_2_0*J3q_4_2 + J1phi_3_0*J3q_4_3
    D_r4_1 = J1phi_0_1*J3q_4_0 + J1phi_1_1*J3q_4_1 + J1phi_2_1*J3q_4_2 + J1phi_3_1*J3q_4_3
    D_r4_2 = J1phi_0_2*J3q_4_0 + J1phi_1_2*J3q_4_1 + J1phi_2_2*J3q_4_2 + J1phi_3_2*J3q_4_3
    D_r5_0 = J1phi_0_0*J3q_5_0 + J1phi_1_0*J3q_5_1 + J1phi_2_0*J3q_5_2 + J1phi_3_0*J3q_5_3
    D_r5_1 = J1phi_0_1*J3q_5_0 + J1phi_1_1*J3q_5_1 + J1phi_2_1*J3q_5_2 + J1phi_3_1*J3q_5_3
    D_r5_2 = J1phi_0_2*J3q_5_0 + J1phi_1_2*J3q_5_1 + J1phi_2_2*J3q_5_2 + J1phi_3_2*J3q_5_3
    D_r6_0 = J1phi_0_0*J3q_6_0 + J1phi_1_0*J3q_6_1 + J1phi_2_0*J3q_6_2 + J1phi_3_0*J3q_6_3
    D_r6_1 = J1phi_0_1*J3q_6_0 + J1phi_1_1*J3q_6_1 + J1phi_2_1*J3q_6_2 + J1phi_3_1*J3q_6_3
    D_r6_2 = J1phi_0_2*J3q_6_0 + J1phi_1_2*J3q_6_1 + J1phi_2_2*J3q_6_2 + J1phi_3_2*J3q_6_3
    D_r7_0 = J1phi_0_0*J3q_7_0 + J1phi_1_0*J3q_7_1 + J1phi_2_0*J3q_7_2 + J1phi_3_0*J3q_7_3
    D_r7_1 = J1phi_0_1*J3q_7_0 + J1phi_1_1*J3q_7_1 + J1phi_2_1*J3q_7_2 + J1phi_3_1*J3q_7_3
    D_r7_2 = J1phi_0_2*J3q_7_0 + J1phi_1_2*J3q_7_1 + J1phi_2_2*J3q_7_2 + J1phi_3_2*J3q_7_3
    D_r8_0 = J1phi_0_0*J3q_8_0 + J1phi_1_0*J3q_8_1 + J1phi_2_0*J3q_8_2 + J1phi_3_0*J3q_8_3
    D_r8_1 = J1phi_0_1*J3q_8_0 + J1phi_1_1*J3q_8_1 + J1phi_2_1*J3q_8_2 + J1phi_3_1*J3q_8_3
    D_r8_2 = J1phi_0_2*J3q_8_0 + J1phi_1_2*J3q_8_1 + J1phi_2_2*J3q_8_2 + J1phi_3_2*J3q_8_3
    return (D_r0_0, D_r0_1, D_r0_2, D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2, D_r4_0, D_r4_1, D_r4_2, D_r5_0, D_r5_1, D_r5_2, D_r6_0, D_r6_1, D_r6_2, D_r7_0, D_r7_1, D_r7_2, D_r8_0, D_r8_1, D_r8_2)


def rotvec_to_dcm_jacobian(phi):
    """Jacobian of rotvec_to_dcm with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from rotvec_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi.  Seed equation: 22, 24, 37.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("rotvec_to_dcm_jacobian", (phi,))


# ---------------------------------------------------------------- rotvec_to_dcm_small_jacobian
def _rotvec_to_dcm_small_jacobian(phi0, phi1, phi2):
    """Scalar body of rotvec_to_dcm_small_jacobian: row-major input entries -> row-major outputs."""
    return (0, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0)


def rotvec_to_dcm_small_jacobian(phi):
    """Jacobian of rotvec_to_dcm_small with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from rotvec_to_dcm_small's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: small |phi|.  Seed equation: 25 (approximation).

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("rotvec_to_dcm_small_jacobian", (phi,))


# ---------------------------------------------------------------- quat_to_rotvec_jacobian
def _quat_to_rotvec_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_rotvec_jacobian: row-major input entries -> row-major outputs."""
    # select a0, a1, a2, a3: w < 0 | w >= 0
    cond0_0 = (q0 < 0)  # w < 0
    a0 = ca.if_else(cond0_0, -q0, q0)
    a1 = ca.if_else(cond0_0, -q1, q1)
    a2 = ca.if_else(cond0_0, -q2, q2)
    a3 = ca.if_else(cond0_0, -q3, q3)
    # select D_a0_0, D_a1_1, D_a2_2, D_a3_3: w < 0 | w >= 0
    cond1_0 = (q0 < 0)  # w < 0
    D_a0_0 = ca.if_else(cond1_0, -1, 1)
    D_a1_1 = ca.if_else(cond1_0, -1, 1)
    D_a2_2 = ca.if_else(cond1_0, -1, 1)
    D_a3_3 = ca.if_else(cond1_0, -1, 1)
    ww = a0**2
    vv = a1**2 + a2**2 + a3**2
    D_ww_0 = 2*D_a0_0*a0
    D_vv_1 = 2*D_a1_1*a1
    D_vv_2 = 2*D_a2_2*a2
    D_vv_3 = 2*D_a3_3*a3
    n2r = vv + ww
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4 + ca.fabs(a3)/4)
    u0 = a0*zt1
    u1 = a1*zt1
    u2 = a2*zt1
    u3 = a3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4 + ca.fabs(a3)/4)
    D_u0_0 = D_a0_0*zt3
    D_u1_1 = D_a1_1*zt3
    D_u2_2 = D_a2_2*zt3
    D_u3_3 = D_a3_3*zt3
    # select b0, b1, b2, b3, w2, s2: |x|^2 in range | from the rescaled x
    cond4_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    b0 = ca.if_else(cond4_0, a0, u0)
    b1 = ca.if_else(cond4_0, a1, u1)
    b2 = ca.if_else(cond4_0, a2, u2)
    b3 = ca.if_else(cond4_0, a3, u3)
    w2 = ca.if_else(cond4_0, ww, u0**2)
    s2 = ca.if_else(cond4_0, vv, u1**2 + u2**2 + u3**2)
    # select D_b0_0, D_b1_1, D_b2_2, D_b3_3, D_w2_0, D_s2_1, D_s2_2, D_s2_3: |x|^2 in range | from the rescaled x
    cond5_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_b0_0 = ca.if_else(cond5_0, D_a0_0, D_u0_0)
    D_b1_1 = ca.if_else(cond5_0, D_a1_1, D_u1_1)
    D_b2_2 = ca.if_else(cond5_0, D_a2_2, D_u2_2)
    D_b3_3 = ca.if_else(cond5_0, D_a3_3, D_u3_3)
    D_w2_0 = ca.if_else(cond5_0, D_ww_0, 2*D_u0_0*u0)
    D_s2_1 = ca.if_else(cond5_0, D_vv_1, 2*D_u1_1*u1)
    D_s2_2 = ca.if_else(cond5_0, D_vv_2, 2*D_u2_2*u2)
    D_s2_3 = ca.if_else(cond5_0, D_vv_3, 2*D_u3_3*u3)
    # select f, D_root0: Taylor | closed form
    cond6_0 = (s2 < _ATAN_SMALL_F64*w2)  # Taylor
    b0_safe6_0 = ca.if_else(cond6_0, b0, 1)
    w2_safe6_0 = ca.if_else(cond6_0, w2, 1)
    zt4 = s2/w2_safe6_0
    taken6_1 = ca.logic_not(cond6_0)  # closed form
    s2_safe6_1 = ca.if_else(taken6_1, s2, 1)
    zt5 = ca.sqrt(s2_safe6_1)
    f = ca.if_else(cond6_0, 2*(zt4*(zt4/5 - 1/3) + 1)/b0_safe6_0, 2*ca.atan2(zt5, b0)/zt5)
    D_root0 = ca.if_else(cond6_0, 1, zt5)
    # select D_f_0, D_f_1, D_f_2, D_f_3: Taylor | closed form
    cond7_0 = (s2 < _ATAN_SMALL_F64*w2)  # Taylor
    b0_safe7_0 = ca.if_else(cond7_0, b0, 1)
    w2_safe7_0 = ca.if_else(cond7_0, w2, 1)
    zt6 = 1/w2_safe7_0
    zt7 = s2*zt6
    zt8 = 2*(zt7*(zt7*(4*zt7/9 - 3/7) + 2/5) - 1/3)/b0_safe7_0
    zt9 = zt6*zt8
    taken7_1 = ca.logic_not(cond7_0)  # closed form
    s2_safe7_1 = ca.if_else(taken7_1, s2, 1)
    zt10 = 1/(b0**2 + s2_safe7_1)
    zt11 = b0*zt10/s2_safe7_1 - ca.atan2(D_root0, b0)/D_root0**3
    D_f_0 = ca.if_else(cond7_0, -2*D_b0_0*(zt7*(zt7/5 - 1/3) + 1)/b0_safe7_0**2 - D_w2_0*s2*zt8/w2_safe7_0**2, -2*D_b0_0*zt10)
    D_f_1 = ca.if_else(cond7_0, D_s2_1*zt9, D_s2_1*zt11)
    D_f_2 = ca.if_else(cond7_0, D_s2_2*zt9, D_s2_2*zt11)
    D_f_3 = ca.if_else(cond7_0, D_s2_3*zt9, D_s2_3*zt11)
    return (D_f_0*b1, D_b1_1*f + D_f_1*b1, D_f_2*b1, D_f_3*b1, D_f_0*b2, D_f_1*b2, D_b2_2*f + D_f_2*b2, D_f_3*b2, D_f_0*b3, D_f_1*b3, D_f_2*b3, D_b3_3*f + D_f_3*b3)


def quat_to_rotvec_jacobian(q):
    """Jacobian of quat_to_rotvec with respect to q: J[i, j] = d out_i / d q_j, rows = phi (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_rotvec's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 29, 30 (inverted).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(phi) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_rotvec_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_rotvec_jacobian
def _dcm_to_rotvec_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_rotvec_jacobian: row-major input entries -> row-major outputs."""
    qw, qx, qy, qz = _dcm_to_quat(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    J1R_0_0, J1R_0_1, J1R_0_2, J1R_0_3, J1R_0_4, J1R_0_5, J1R_0_6, J1R_0_7, J1R_0_8, J1R_1_0, J1R_1_1, J1R_1_2, J1R_1_3, J1R_1_4, J1R_1_5, J1R_1_6, J1R_1_7, J1R_1_8, J1R_2_0, J1R_2_1, J1R_2_2, J1R_2_3, J1R_2_4, J1R_2_5, J1R_2_6, J1R_2_7, J1R_2_8, J1R_3_0, J1R_3_1, J1R_3_2, J1R_3_3, J1R_3_4, J1R_3_5, J1R_3_6, J1R_3_7, J1R_3_8 = _dcm_to_quat_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    J3q_0_0, J3q_0_1, J3q_0_2, J3q_0_3, J3q_1_0, J3q_1_1, J3q_1_2, J3q_1_3, J3q_2_0, J3q_2_1, J3q_2_2, J3q_2_3 = _quat_to_rotvec_jacobian(qw, qx, qy, qz)
    D_p0_0 = J1R_0_0*J3q_0_0 + J1R_1_0*J3q_0_1 + J1R_2_0*J3q_0_2 + J1R_3_0*J3q_0_3
    D_p0_1 = J1R_0_1*J3q_0_0 + J1R_1_1*J3q_0_1 + J1R_2_1*J3q_0_2 + J1R_3_1*J3q_0_3
    D_p0_2 = J1R_0_2*J3q_0_0 + J1R_1_2*J3q_0_1 + J1R_2_2*J3q_0_2 + J1R_3_2*J3q_0_3
    D_p0_3 = J1R_0_3*J3q_0_0 + J1R_1_3*J3q_0_1 + J1R_2_3*J3q_0_2 + J1R_3_3*J3q_0_3
    D_p0_4 = J1R_0_4*J3q_0_0 + J1R_1_4*J3q_0_1 + J1R_2_4*J3q_0_2 + J1R_3_4*J3q_0_3
    D_p0_5 = J1R_0_5*J3q_0_0 + J1R_1_5*J3q_0_1 + J1R_2_5*J3q_0_2 + J1R_3_5*J3q_0_3
    D_p0_6 = J1R_0_6*J3q_0_0 + J1R_1_6*J3q_0_1 + J1R_2_6*J3q_0_2 + J1R_3_6*J3q_0_3
    D_p0_7 = J1R_0_7*J3q_0_0 + J1R_1_7*J3q_0_1 + J1R_2_7*J3q_0_2 + J1R_3_7*J3q_0_3
    D_p0_8 = J1R_0_8*J3q_0_0 + J1R_1_8*J3q_0_1 + J1R_2_8*J3q_0_2 + J1R_3_8*J3q_0_3
    D_p1_0 = J1R_0_0*J3q_1_0 + J1R_1_0*J3q_1_1 + J1R_2_0*J3q_1_2 + J1R_3_0*J3q_1_3
    D_p1_1 = J1R_0_1*J3q_1_0 + J1R_1_1*J3q_1_1 + J1R_2_1*J3q_1_2 + J1R_3_1*J3q_1_3
    D_p1_2 = J1R_0_2*J3q_1_0 + J1R_1_2*J3q_1_1 + J1R_2_2*J3q_1_2 + J1R_3_2*J3q_1_3
    D_p1_3 = J1R_0_3*J3q_1_0 + J1R_1_3*J3q_1_1 + J1R_2_3*J3q_1_2 + J1R_3_3*J3q_1_3
    D_p1_4 = J1R_0_4*J3q_1_0 + J1R_1_4*J3q_1_1 + J1R_2_4*J3q_1_2 + J1R_3_4*J3q_1_3
    D_p1_5 = J1R_0_5*J3q_1_0 + J1R_1_5*J3q_1_1 + J1R_2_5*J3q_1_2 + J1R_3_5*J3q_1_3
    D_p1_6 = J1R_0_6*J3q_1_0 + J1R_1_6*J3q_1_1 + J1R_2_6*J3q_1_2 + J1R_3_6*J3q_1_3
    D_p1_7 = J1R_0_7*J3q_1_0 + J1R_1_7*J3q_1_1 + J1R_2_7*J3q_1_2 + J1R_3_7*J3q_1_3
    D_p1_8 = J1R_0_8*J3q_1_0 + J1R_1_8*J3q_1_1 + J1R_2_8*J3q_1_2 + J1R_3_8*J3q_1_3
    D_p2_0 = J1R_0_0*J3q_2_0 + J1R_1_0*J3q_2_1 + J1R_2_0*J3q_2_2 + J1R_3_0*J3q_2_3
    D_p2_1 = J1R_0_1*J3q_2_0 + J1R_1_1*J3q_2_1 + J1R_2_1*J3q_2_2 + J1R_3_1*J3q_2_3
    D_p2_2 = J1R_0_2*J3q_2_0 + J1R_1_2*J3q_2_1 + J1R_2_2*J3q_2_2 + J1R_3_2*J3q_2_3
    D_p2_3 = J1R_0_3*J3q_2_0 + J1R_1_3*J3q_2_1 + J1R_2_3*J3q_2_2 + J1R_3_3*J3q_2_3
    D_p2_4 = J1R_0_4*J3q_2_0 + J1R_1_4*J3q_2_1 + J1R_2_4*J3q_2_2 + J1R_3_4*J3q_2_3
    D_p2_5 = J1R_0_5*J3q_2_0 + J1R_1_5*J3q_2_1 + J1R_2_5*J3q_2_2 + J1R_3_5*J3q_2_3
    D_p2_6 = J1R_0_6*J3q_2_0 + J1R_1_6*J3q_2_1 + J1R_2_6*J3q_2_2 + J1R_3_6*J3q_2_3
    D_p2_7 = J1R_0_7*J3q_2_0 + J1R_1_7*J3q_2_1 + J1R_2_7*J3q_2_2 + J1R_3_7*J3q_2_3
    D_p2_8 = J1R_0_8*J3q_2_0 + J1R_1_8*J3q_2_1 + J1R_2_8*J3q_2_2 + J1R_3_8*J3q_2_3
    return (D_p0_0, D_p0_1, D_p0_2, D_p0_3, D_p0_4, D_p0_5, D_p0_6, D_p0_7, D_p0_8, D_p1_0, D_p1_1, D_p1_2, D_p1_3, D_p1_4, D_p1_5, D_p1_6, D_p1_7, D_p1_8, D_p2_0, D_p2_1, D_p2_2, D_p2_3, D_p2_4, D_p2_5, D_p2_6, D_p2_7, D_p2_8)


def dcm_to_rotvec_jacobian(R):
    """Jacobian of dcm_to_rotvec with respect to R: J[i, j] = d out_i / d R_j, rows = phi (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rotvec's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 24 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(phi) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_rotvec_jacobian", (R,))


# ---------------------------------------------------------------- euler_xyz_to_dcm_jacobian
def _euler_xyz_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xyz_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt14 = zt0*zt1
    zt2 = zt14
    zt3 = ca.sin(angles2)
    zt4 = ca.cos(angles1)
    zt5 = zt3*zt4
    zt6 = zt0*zt3
    zt7 = zt1*zt4
    zt8 = ca.sin(angles0)
    zt9 = ca.cos(angles0)
    zt10 = zt14*zt9 - zt3*zt8
    zt11 = zt1*zt9 - zt6*zt8
    zt12 = zt1*zt8 + zt6*zt9
    zt13 = zt2*zt8 + zt3*zt9
    return (0, -zt2, -zt5, 0, zt6, -zt7, 0, zt4, 0, zt10, zt7*zt8, zt11, -zt12, -zt5*zt8, -zt13, -zt4*zt9, zt0*zt8, 0, zt13, -zt7*zt9, zt12, zt11, zt5*zt9, zt10, -zt4*zt8, -zt0*zt9, 0)


def euler_xyz_to_dcm_jacobian(angles):
    """Jacobian of euler_xyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyz_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_xyz_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_xyz_to_quat_jacobian
def _euler_xyz_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xyz_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles1/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.sin(zt0)/2
    zt10 = ca.cos(zt5)
    zt26 = zt10*zt4
    zt11 = ca.sin(zt3)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 - zt8
    zt15 = zt7*zt9
    zt16 = zt12*zt2
    zt17 = zt11*zt6
    zt18 = zt17*zt2
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = -zt18 - zt20
    zt22 = zt17*zt9
    zt23 = -zt22 + zt25*zt26
    zt24 = -zt15 + zt16
    return (zt14, -zt15 - zt16, zt21, zt23, -zt18 + zt20, zt24, zt21, zt19*zt2 + zt22, zt14, zt24, -zt13 + zt8, zt23)


def euler_xyz_to_quat_jacobian(angles):
    """Jacobian of euler_xyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyz_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_xyz_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xyz_jacobian
def _quat_to_euler_xyz_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyz_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q2
    zt0 = 2*p1
    p2 = q1 + q3
    zt1 = 2*p2
    m1 = q0 - q2
    zt2 = 2*m1
    m2 = q1 - q3
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = zt1
    D_sPr_2 = zt0
    D_sPr_3 = zt1
    D_sMr_0 = zt2
    D_sMr_1 = zt3
    D_sMr_2 = -zt2
    D_sMr_3 = -zt3
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u2
    zt9 = u1 + u3
    zt10 = u0 - u2
    zt11 = u1 - u3
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_2, D_P2_1, D_P2_3, D_M1_0, D_M1_2, D_M2_1, D_M2_3, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u2
    zt14 = zt12 + zt13
    zt15 = 2*u1
    zt16 = 2*u3
    zt17 = zt15 + zt16
    zt18 = zt12 - zt13
    zt19 = zt15 - zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_P2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_P2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_2 = ca.if_else(cond3_0, -1, -D_u2_2)
    D_M2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M2_3 = ca.if_else(cond3_0, -1, -D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt17)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, D_u2_2*zt14)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, D_u3_3*zt17)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, D_u1_1*zt19)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, -D_u2_2*zt18)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, -D_u3_3*zt19)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = -zt38
    zt42 = zt39*zt41
    zt43 = P1_safe4_2*zt42 + P2_safe4_2*zt40
    zt44 = M1_safe4_2*zt42 - M2_safe4_2*zt40
    zt45 = M1_safe4_2*zt40 + M2_safe4_2*zt42
    zt46 = -P1_safe4_2*zt40 + P2_safe4_2*zt39*zt41
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt35 + D_P2_1*zt36))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*zt33 + D_P1_2*zt34))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt35 + D_P2_3*zt36))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt44))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt46 + D_P2_1*zt45))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*zt43 + D_P1_2*zt44))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt46 + D_P2_3*zt45))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_xyz_jacobian(q):
    """Jacobian of quat_to_euler_xyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_xyz_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xyz_jacobian
def _dcm_to_euler_xyz_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xyz_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R01
    x3 = R00
    y1 = -R12
    x1 = R22
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R02**2 + n1**2)
    zt2 = R02*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x3_safe1_1*zt0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, zt1, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R10*s3 + R11*c3
    zt4 = R20*s3 + R21*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt3*zt5
    zt7 = -zt4*zt5
    zt8 = R11*zt7 + R21*zt6
    zt9 = R10*zt7 + R20*zt6
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + s3*zt7
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt7
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 + s3*zt6
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt6
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_xyz_jacobian(R):
    """Jacobian of dcm_to_euler_xyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_xyz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_xyz_jacobian", (R,))


# ---------------------------------------------------------------- euler_xzy_to_dcm_jacobian
def _euler_xzy_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xzy_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles2)
    zt4 = ca.cos(angles1)
    zt5 = zt3*zt4
    zt6 = zt0*zt3
    zt7 = zt1*zt4
    zt8 = ca.cos(angles0)
    zt9 = ca.sin(angles0)
    zt10 = zt2*zt9 - zt3*zt8
    zt11 = zt1*zt9 - zt6*zt8
    zt12 = -zt1*zt8 - zt6*zt9
    zt13 = zt2*zt8 + zt3*zt9
    return (0, -zt2, -zt5, 0, -zt4, 0, 0, -zt6, zt7, -zt10, zt7*zt8, zt11, -zt4*zt9, -zt0*zt8, 0, zt12, zt5*zt8, zt13, zt13, zt7*zt9, zt12, zt4*zt8, -zt0*zt9, 0, -zt11, zt5*zt9, zt10)


def euler_xzy_to_dcm_jacobian(angles):
    """Jacobian of euler_xzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzy_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_xzy_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_xzy_to_quat_jacobian
def _euler_xzy_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xzy_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = zt1*zt3
    zt5 = angles2/2
    zt6 = ca.cos(zt5)
    zt25 = zt6/2
    zt7 = zt25
    zt8 = zt4*zt7
    zt9 = ca.sin(zt5)/2
    zt10 = ca.cos(zt2)
    zt26 = zt1*zt10
    zt11 = ca.sin(zt0)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 + zt8
    zt15 = zt4*zt9
    zt16 = zt12*zt7
    zt17 = zt11*zt3
    zt18 = zt17*zt7
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = zt18 - zt20
    zt22 = zt17*zt9
    zt23 = zt19*zt7 + zt22
    zt24 = -zt15 - zt16
    return (-zt14, zt15 - zt16, zt21, zt23, -zt18 - zt20, zt24, zt24, -zt13 - zt8, zt23, -zt21, -zt22 + zt25*zt26, zt14)


def euler_xzy_to_quat_jacobian(angles):
    """Jacobian of euler_xzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzy_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_xzy_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xzy_jacobian
def _quat_to_euler_xzy_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzy_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q3
    zt0 = 2*p1
    p2 = q1 - q2
    zt1 = 2*p2
    m1 = q0 - q3
    zt2 = 2*m1
    m2 = q1 + q2
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = zt1
    D_sPr_2 = -zt1
    D_sPr_3 = zt0
    D_sMr_0 = zt2
    D_sMr_1 = zt3
    D_sMr_2 = zt3
    D_sMr_3 = -zt2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u3
    zt9 = u1 - u2
    zt10 = u0 - u3
    zt11 = u1 + u2
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_3, D_P2_1, D_P2_2, D_M1_0, D_M1_3, D_M2_1, D_M2_2, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u3
    zt14 = zt12 + zt13
    zt15 = 2*u1
    zt16 = 2*u2
    zt17 = zt15 - zt16
    zt18 = zt12 - zt13
    zt19 = zt15 + zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_P2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_P2_2 = ca.if_else(cond3_0, -1, -D_u2_2)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_3 = ca.if_else(cond3_0, -1, -D_u3_3)
    D_M2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt17)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, -D_u2_2*zt17)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, D_u3_3*zt14)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, D_u1_1*zt19)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, D_u2_2*zt19)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, -D_u3_3*zt18)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = zt38*zt39
    zt42 = M1_safe4_2*zt41 + M2_safe4_2*zt40
    zt43 = P1_safe4_2*zt41 - P2_safe4_2*zt40
    zt44 = P1_safe4_2*zt40 + P2_safe4_2*zt41
    zt45 = -M1_safe4_2*zt40 + M2_safe4_2*zt38*zt39
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt35 + D_P2_1*zt36))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt35 + D_P2_2*zt36))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*zt33 + D_P1_3*zt34))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt42))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt44 + D_P2_1*zt45))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt44 + D_P2_2*zt45))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*zt43 + D_P1_3*zt42))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_xzy_jacobian(q):
    """Jacobian of quat_to_euler_xzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_xzy_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xzy_jacobian
def _dcm_to_euler_xzy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xzy_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = R00
    y1 = R21
    x1 = R11
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R01**2 + n1**2)
    zt2 = R01*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R10*s3 - R12*c3
    zt4 = -R20*s3 + R22*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = -zt3
    zt8 = -R12*zt6 + R22*zt5*zt7
    zt9 = zt5*zt7
    zt10 = R10*zt6 - R20*zt9
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt10
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt10
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt10
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt10 + s3*zt6
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt10
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt10 - c3*zt6
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt10 - s3*zt9
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt10
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt10 + c3*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_xzy_jacobian(R):
    """Jacobian of dcm_to_euler_xzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_xzy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_xzy_jacobian", (R,))


# ---------------------------------------------------------------- euler_yxz_to_dcm_jacobian
def _euler_yxz_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yxz_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles1)
    zt4 = ca.sin(angles2)
    zt5 = ca.cos(angles0)
    zt14 = zt4*zt5
    zt6 = -zt14*zt3 + zt2
    zt7 = ca.cos(angles1)
    zt8 = zt0*zt4
    zt9 = zt14
    zt10 = zt2*zt3 - zt9
    zt11 = zt1*zt5
    zt12 = zt11*zt3 + zt8
    zt13 = -zt11 - zt3*zt8
    return (-zt6, zt7*zt8, zt10, zt12, zt2*zt7, zt13, zt5*zt7, -zt0*zt3, 0, 0, -zt3*zt4, zt1*zt7, 0, -zt1*zt3, -zt4*zt7, 0, -zt7, 0, zt13, zt7*zt9, zt12, -zt10, zt11*zt7, zt6, -zt0*zt7, -zt3*zt5, 0)


def euler_yxz_to_dcm_jacobian(angles):
    """Jacobian of euler_yxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxz_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_yxz_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_yxz_to_quat_jacobian
def _euler_yxz_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yxz_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = zt1*zt3
    zt5 = angles2/2
    zt6 = ca.cos(zt5)
    zt25 = zt6/2
    zt7 = zt25
    zt8 = zt4*zt7
    zt9 = ca.sin(zt5)/2
    zt10 = ca.cos(zt2)
    zt26 = zt1*zt10
    zt11 = ca.sin(zt0)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 + zt8
    zt15 = zt4*zt9
    zt16 = zt12*zt7
    zt17 = zt11*zt3
    zt18 = zt17*zt7
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = zt18 - zt20
    zt22 = zt17*zt9
    zt23 = zt19*zt7 + zt22
    zt24 = -zt15 - zt16
    return (-zt14, zt15 - zt16, zt21, -zt21, -zt22 + zt25*zt26, zt14, zt23, -zt18 - zt20, zt24, zt24, -zt13 - zt8, zt23)


def euler_yxz_to_quat_jacobian(angles):
    """Jacobian of euler_yxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxz_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_yxz_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yxz_jacobian
def _quat_to_euler_yxz_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxz_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q1
    zt0 = 2*p1
    p2 = q2 - q3
    zt1 = 2*p2
    m1 = q0 - q1
    zt2 = 2*m1
    m2 = q2 + q3
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = zt0
    D_sPr_2 = zt1
    D_sPr_3 = -zt1
    D_sMr_0 = zt2
    D_sMr_1 = -zt2
    D_sMr_2 = zt3
    D_sMr_3 = zt3
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u1
    zt9 = u2 - u3
    zt10 = u0 - u1
    zt11 = u2 + u3
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_1, D_P2_2, D_P2_3, D_M1_0, D_M1_1, D_M2_2, D_M2_3, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u1
    zt14 = zt12 + zt13
    zt15 = 2*u2
    zt16 = 2*u3
    zt17 = zt15 - zt16
    zt18 = zt12 - zt13
    zt19 = zt15 + zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_P2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_P2_3 = ca.if_else(cond3_0, -1, -D_u3_3)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_1 = ca.if_else(cond3_0, -1, -D_u1_1)
    D_M2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt14)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, D_u2_2*zt17)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, -D_u3_3*zt17)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, -D_u1_1*zt18)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, D_u2_2*zt19)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, D_u3_3*zt19)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = zt38*zt39
    zt42 = M1_safe4_2*zt41 + M2_safe4_2*zt40
    zt43 = P1_safe4_2*zt41 - P2_safe4_2*zt40
    zt44 = P1_safe4_2*zt40 + P2_safe4_2*zt41
    zt45 = -M1_safe4_2*zt40 + M2_safe4_2*zt38*zt39
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*zt33 + D_P1_1*zt34))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt35 + D_P2_2*zt36))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt35 + D_P2_3*zt36))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt42))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*zt43 + D_P1_1*zt42))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt44 + D_P2_2*zt45))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt44 + D_P2_3*zt45))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_yxz_jacobian(q):
    """Jacobian of quat_to_euler_yxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_yxz_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yxz_jacobian
def _dcm_to_euler_yxz_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yxz_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = R11
    y1 = R02
    x1 = R22
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R12**2 + n1**2)
    zt2 = R12*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R00*c3 - R01*s3
    zt4 = R20*c3 - R21*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = zt3*zt5
    zt8 = R00*zt6 - R20*zt7
    zt9 = -R01*zt6 + R21*zt3*zt5
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_yxz_jacobian(R):
    """Jacobian of dcm_to_euler_yxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_yxz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_yxz_jacobian", (R,))


# ---------------------------------------------------------------- euler_yzx_to_dcm_jacobian
def _euler_yzx_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yzx_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles1)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles1)
    zt4 = ca.cos(angles0)
    zt5 = zt3*zt4
    zt6 = ca.sin(angles2)
    zt7 = zt4*zt6
    zt8 = ca.cos(angles2)
    zt9 = zt0*zt8
    zt10 = zt3*zt9 + zt7
    zt11 = zt5*zt6 + zt9
    zt12 = zt0*zt6
    zt13 = -zt12*zt3 + zt4*zt8
    zt14 = -zt12 + zt3*zt4*zt8
    return (-zt2, -zt5, 0, zt10, -zt1*zt4*zt8, zt11, zt13, zt1*zt7, zt14, 0, zt1, 0, 0, -zt3*zt8, -zt1*zt6, 0, zt3*zt6, -zt1*zt8, -zt1*zt4, zt0*zt3, 0, zt14, zt2*zt8, zt13, -zt11, -zt2*zt6, -zt10)


def euler_yzx_to_dcm_jacobian(angles):
    """Jacobian of euler_yzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzx_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_yzx_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_yzx_to_quat_jacobian
def _euler_yzx_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yzx_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles1/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.sin(zt0)/2
    zt10 = ca.cos(zt5)
    zt26 = zt10*zt4
    zt11 = ca.sin(zt3)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 - zt8
    zt15 = zt7*zt9
    zt16 = zt12*zt2
    zt17 = zt11*zt6
    zt18 = zt17*zt2
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = -zt18 - zt20
    zt22 = -zt15 + zt16
    zt23 = zt17*zt9
    zt24 = -zt23 + zt25*zt26
    return (zt14, -zt15 - zt16, zt21, zt22, -zt13 + zt8, zt24, zt24, -zt18 + zt20, zt22, zt21, zt19*zt2 + zt23, zt14)


def euler_yzx_to_quat_jacobian(angles):
    """Jacobian of euler_yzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzx_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_yzx_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yzx_jacobian
def _quat_to_euler_yzx_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzx_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q3
    zt0 = 2*p1
    p2 = q1 + q2
    zt1 = 2*p2
    m1 = q0 - q3
    zt2 = 2*m1
    m2 = -q1 + q2
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = zt1
    D_sPr_2 = zt1
    D_sPr_3 = zt0
    D_sMr_0 = zt2
    D_sMr_1 = -zt3
    D_sMr_2 = zt3
    D_sMr_3 = -zt2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u3
    zt9 = u1 + u2
    zt10 = u0 - u3
    zt11 = -u1 + u2
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_3, D_P2_1, D_P2_2, D_M1_0, D_M1_3, D_M2_1, D_M2_2, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u3
    zt14 = zt12 + zt13
    zt15 = 2*u1
    zt16 = 2*u2
    zt17 = zt15 + zt16
    zt18 = zt12 - zt13
    zt19 = zt15 - zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_P2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_P2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_3 = ca.if_else(cond3_0, -1, -D_u3_3)
    D_M2_1 = ca.if_else(cond3_0, -1, -D_u1_1)
    D_M2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt17)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, D_u2_2*zt17)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, D_u3_3*zt14)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, D_u1_1*zt19)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, -D_u2_2*zt19)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, -D_u3_3*zt18)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = -zt38
    zt42 = zt39*zt41
    zt43 = P1_safe4_2*zt42 + P2_safe4_2*zt40
    zt44 = M1_safe4_2*zt42 - M2_safe4_2*zt40
    zt45 = M1_safe4_2*zt40 + M2_safe4_2*zt42
    zt46 = -P1_safe4_2*zt40 + P2_safe4_2*zt39*zt41
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt35 + D_P2_1*zt36))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt35 + D_P2_2*zt36))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*zt33 + D_P1_3*zt34))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt44))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt46 + D_P2_1*zt45))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt46 + D_P2_2*zt45))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*zt43 + D_P1_3*zt44))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_yzx_jacobian(q):
    """Jacobian of quat_to_euler_yzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_yzx_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yzx_jacobian
def _dcm_to_euler_yzx_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yzx_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R12
    x3 = R11
    y1 = -R20
    x1 = R00
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R10**2 + n1**2)
    zt2 = R10*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x3_safe1_1*zt0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, zt1, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R01*s3 + R02*c3
    zt4 = R21*s3 + R22*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = -zt3*zt5
    zt8 = R02*zt6 + R22*zt7
    zt9 = R01*zt6 + R21*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 + s3*zt6
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_yzx_jacobian(R):
    """Jacobian of dcm_to_euler_yzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_yzx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_yzx_jacobian", (R,))


# ---------------------------------------------------------------- euler_zxy_to_dcm_jacobian
def _euler_zxy_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zxy_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles1)
    zt4 = ca.sin(angles2)
    zt5 = ca.cos(angles0)
    zt15 = zt1*zt5
    zt6 = zt4*zt5
    zt7 = zt2 + zt3*zt6
    zt8 = ca.cos(angles1)
    zt9 = zt0*zt4
    zt10 = zt2*zt3 + zt6
    zt11 = zt5*zt8
    zt12 = zt0*zt3
    zt13 = zt15*zt3 - zt9
    zt14 = -zt12*zt4 + zt15
    return (-zt7, -zt8*zt9, -zt10, -zt11, zt12, 0, zt13, zt2*zt8, zt14, zt14, zt6*zt8, zt13, -zt0*zt8, -zt3*zt5, 0, zt10, -zt1*zt11, zt7, 0, zt3*zt4, -zt1*zt8, 0, zt8, 0, 0, -zt1*zt3, -zt4*zt8)


def euler_zxy_to_dcm_jacobian(angles):
    """Jacobian of euler_zxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxy_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 35.

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_zxy_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_zxy_to_quat_jacobian
def _euler_zxy_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zxy_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles1/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.sin(zt0)/2
    zt10 = ca.cos(zt5)
    zt26 = zt10*zt4
    zt11 = ca.sin(zt3)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 - zt8
    zt15 = zt7*zt9
    zt16 = zt12*zt2
    zt17 = zt11*zt6
    zt18 = zt17*zt2
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = -zt18 - zt20
    zt22 = zt17*zt9
    zt23 = -zt15 + zt16
    zt24 = -zt22 + zt25*zt26
    return (zt14, -zt15 - zt16, zt21, zt21, zt19*zt2 + zt22, zt14, zt23, -zt13 + zt8, zt24, zt24, -zt18 + zt20, zt23)


def euler_zxy_to_quat_jacobian(angles):
    """Jacobian of euler_zxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxy_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 36.

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_zxy_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zxy_jacobian
def _quat_to_euler_zxy_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxy_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q1
    zt0 = 2*p1
    p2 = q2 + q3
    zt1 = 2*p2
    m1 = q0 - q1
    zt2 = 2*m1
    m2 = -q2 + q3
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = zt0
    D_sPr_2 = zt1
    D_sPr_3 = zt1
    D_sMr_0 = zt2
    D_sMr_1 = -zt2
    D_sMr_2 = -zt3
    D_sMr_3 = zt3
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u1
    zt9 = u2 + u3
    zt10 = u0 - u1
    zt11 = -u2 + u3
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_1, D_P2_2, D_P2_3, D_M1_0, D_M1_1, D_M2_2, D_M2_3, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u1
    zt14 = zt12 + zt13
    zt15 = 2*u2
    zt16 = 2*u3
    zt17 = zt15 + zt16
    zt18 = zt12 - zt13
    zt19 = zt15 - zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_P2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_P2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_1 = ca.if_else(cond3_0, -1, -D_u1_1)
    D_M2_2 = ca.if_else(cond3_0, -1, -D_u2_2)
    D_M2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt14)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, D_u2_2*zt17)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, D_u3_3*zt17)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, -D_u1_1*zt18)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, D_u2_2*zt19)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, -D_u3_3*zt19)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = -zt38
    zt42 = zt39*zt41
    zt43 = P1_safe4_2*zt42 + P2_safe4_2*zt40
    zt44 = M1_safe4_2*zt42 - M2_safe4_2*zt40
    zt45 = M1_safe4_2*zt40 + M2_safe4_2*zt42
    zt46 = -P1_safe4_2*zt40 + P2_safe4_2*zt39*zt41
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*zt33 + D_P1_1*zt34))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt35 + D_P2_2*zt36))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt35 + D_P2_3*zt36))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt44))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*zt43 + D_P1_1*zt44))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*zt46 + D_P2_2*zt45))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt46 + D_P2_3*zt45))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_zxy_jacobian(q):
    """Jacobian of quat_to_euler_zxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_zxy_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zxy_jacobian
def _dcm_to_euler_zxy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zxy_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = -R20
    x3 = R22
    y1 = -R01
    x1 = R11
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R21**2 + n1**2)
    zt2 = R21*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x3_safe1_1*zt0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, zt1, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R00*c3 + R02*s3
    zt4 = R10*c3 + R12*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = -zt4*zt5
    zt7 = zt3*zt5
    zt8 = R00*zt6 + R10*zt7
    zt9 = R02*zt6 + R12*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 + s3*zt7
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_zxy_jacobian(R):
    """Jacobian of dcm_to_euler_zxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_zxy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 35 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_zxy_jacobian", (R,))


# ---------------------------------------------------------------- euler_zyx_to_dcm_jacobian
def _euler_zyx_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zyx_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles1)
    zt2 = zt0*zt1
    zt3 = ca.sin(angles1)
    zt4 = ca.cos(angles0)
    zt5 = zt3*zt4
    zt6 = ca.cos(angles2)
    zt7 = zt4*zt6
    zt8 = ca.sin(angles2)
    zt15 = zt4*zt8
    zt9 = zt0*zt8
    zt10 = -zt3*zt9 - zt7
    zt11 = zt5*zt6 + zt9
    zt12 = zt0*zt6
    zt13 = zt12*zt3 - zt15
    zt14 = zt12 - zt5*zt8
    return (-zt2, -zt5, 0, zt10, zt1*zt15, zt11, -zt13, zt1*zt7, zt14, zt1*zt4, -zt0*zt3, 0, -zt14, zt2*zt8, zt13, zt11, zt2*zt6, zt10, 0, -zt1, 0, 0, -zt3*zt8, zt1*zt6, 0, -zt3*zt6, -zt1*zt8)


def euler_zyx_to_dcm_jacobian(angles):
    """Jacobian of euler_zyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyx_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_zyx_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_zyx_to_quat_jacobian
def _euler_zyx_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zyx_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = zt1*zt3
    zt5 = angles2/2
    zt6 = ca.cos(zt5)
    zt25 = zt6/2
    zt7 = zt25
    zt8 = zt4*zt7
    zt9 = ca.sin(zt5)/2
    zt10 = ca.cos(zt2)
    zt26 = zt1*zt10
    zt11 = ca.sin(zt0)
    zt12 = zt10*zt11
    zt13 = zt12*zt9
    zt14 = -zt13 + zt8
    zt15 = zt4*zt9
    zt16 = zt12*zt7
    zt17 = zt11*zt3
    zt18 = zt17*zt7
    zt19 = zt26
    zt20 = zt19*zt9
    zt21 = zt18 - zt20
    zt22 = -zt15 - zt16
    zt23 = zt17*zt9
    zt24 = zt19*zt7 + zt23
    return (-zt14, zt15 - zt16, zt21, zt22, -zt13 - zt8, zt24, -zt21, -zt23 + zt25*zt26, zt14, zt24, -zt18 - zt20, zt22)


def euler_zyx_to_quat_jacobian(angles):
    """Jacobian of euler_zyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyx_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_zyx_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zyx_jacobian
def _quat_to_euler_zyx_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyx_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0 + q2
    zt0 = 2*p1
    p2 = -q1 + q3
    zt1 = 2*p2
    m1 = q0 - q2
    zt2 = 2*m1
    m2 = q1 + q3
    zt3 = 2*m2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = zt0
    D_sPr_1 = -zt1
    D_sPr_2 = zt0
    D_sPr_3 = zt1
    D_sMr_0 = zt2
    D_sMr_1 = zt3
    D_sMr_2 = -zt2
    D_sMr_3 = zt3
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt5 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt5
    u1 = q1*zt5
    u2 = q2*zt5
    u3 = q3*zt5
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt7 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt7
    D_u1_1 = zt7
    D_u2_2 = zt7
    D_u3_3 = zt7
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt8 = u0 + u2
    zt9 = -u1 + u3
    zt10 = u0 - u2
    zt11 = u1 + u3
    P1 = ca.if_else(cond2_0, p1, zt8)
    P2 = ca.if_else(cond2_0, p2, zt9)
    M1 = ca.if_else(cond2_0, m1, zt10)
    M2 = ca.if_else(cond2_0, m2, zt11)
    sP = ca.if_else(cond2_0, sPr, zt8**2 + zt9**2)
    sM = ca.if_else(cond2_0, sMr, zt10**2 + zt11**2)
    # select D_P1_0, D_P1_2, D_P2_1, D_P2_3, D_M1_0, D_M1_2, D_M2_1, D_M2_3, D_sP_0, D_sP_1, D_sP_2, D_sP_3, D_sM_0, D_sM_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    zt12 = 2*u0
    zt13 = 2*u2
    zt14 = zt12 + zt13
    zt15 = 2*u1
    zt16 = 2*u3
    zt17 = zt15 - zt16
    zt18 = zt12 - zt13
    zt19 = zt15 + zt16
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P1_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_P2_1 = ca.if_else(cond3_0, -1, -D_u1_1)
    D_P2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_M1_2 = ca.if_else(cond3_0, -1, -D_u2_2)
    D_M2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, D_u0_0*zt14)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, D_u1_1*zt17)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, D_u2_2*zt14)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, -D_u3_3*zt17)
    D_sM_0 = ca.if_else(cond3_0, D_sMr_0, D_u0_0*zt18)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, D_u1_1*zt19)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, -D_u2_2*zt18)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, D_u3_3*zt19)
    nP = ca.sqrt(sP)
    zt20 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt21 = nM/(2*sM)
    zt22 = 1/(nM**2 + nP**2)
    zt23 = 2*nP*zt22
    D_nP_0 = D_sP_0*zt20
    D_nP_1 = D_sP_1*zt20
    D_nP_2 = D_sP_2*zt20
    D_nP_3 = D_sP_3*zt20
    D_nM_0 = D_sM_0*zt21
    D_nM_1 = D_sM_1*zt21
    D_nM_2 = D_sM_2*zt21
    D_nM_3 = D_sM_3*zt21
    D_e2_0 = -D_nM_0*zt23 + 2*D_nP_0*nM*zt22
    D_e2_1 = -D_nM_1*zt23 + 2*D_nP_1*nM*zt22
    D_e2_2 = -D_nM_2*zt23 + 2*D_nP_2*nM*zt22
    D_e2_3 = -D_nM_3*zt23 + 2*D_nP_3*nM*zt22
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt24 = M1_safe4_2*P2_safe4_2
    zt25 = M2_safe4_2*P1_safe4_2
    zt26 = zt24 + zt25
    zt27 = M1_safe4_2*P1_safe4_2
    zt28 = M2_safe4_2*P2_safe4_2
    zt29 = zt27 - zt28
    zt30 = 1/(zt26**2 + zt29**2)
    zt31 = zt29*zt30
    zt32 = -zt26*zt30
    zt33 = P1_safe4_2*zt32 + P2_safe4_2*zt31
    zt34 = M1_safe4_2*zt32 + M2_safe4_2*zt31
    zt35 = P1_safe4_2*zt31 - P2_safe4_2*zt32
    zt36 = M1_safe4_2*zt31 - M2_safe4_2*zt32
    zt37 = zt27 + zt28
    zt38 = zt24 - zt25
    zt39 = 1/(zt37**2 + zt38**2)
    zt40 = zt37*zt39
    zt41 = zt38*zt39
    zt42 = M1_safe4_2*zt41 + M2_safe4_2*zt40
    zt43 = P1_safe4_2*zt41 - P2_safe4_2*zt40
    zt44 = P1_safe4_2*zt40 + P2_safe4_2*zt41
    zt45 = -M1_safe4_2*zt40 + M2_safe4_2*zt38*zt39
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt33 + D_P1_0*zt34))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt35 + D_P2_1*zt36))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*zt33 + D_P1_2*zt34))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt35 + D_P2_3*zt36))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_0*zt43 + D_P1_0*zt42))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*zt44 + D_P2_1*zt45))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*zt43 + D_P1_2*zt42))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*zt44 + D_P2_3*zt45))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_zyx_jacobian(q):
    """Jacobian of quat_to_euler_zyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (generalised).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_zyx_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zyx_jacobian
def _dcm_to_euler_zyx_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zyx_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = R22
    y1 = R10
    x1 = R00
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R20**2 + n1**2)
    zt2 = R20*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R01*c3 - R02*s3
    zt4 = R11*c3 - R12*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = -R01*zt6 + R11*zt3*zt5
    zt8 = zt3*zt5
    zt9 = R02*zt6 - R12*zt8
    D_r1_0 = D_c3_0*zt7 + D_s3_0*zt9
    D_r1_1 = D_c3_1*zt7 + D_s3_1*zt9 - c3*zt6
    D_r1_2 = D_c3_2*zt7 + D_s3_2*zt9 + s3*zt6
    D_r1_3 = D_c3_3*zt7 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt7 + D_s3_4*zt9 + c3*zt8
    D_r1_5 = D_c3_5*zt7 + D_s3_5*zt9 - s3*zt8
    D_r1_6 = D_c3_6*zt7 + D_s3_6*zt9
    D_r1_7 = D_c3_7*zt7 + D_s3_7*zt9
    D_r1_8 = D_c3_8*zt7 + D_s3_8*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_zyx_jacobian(R):
    """Jacobian of dcm_to_euler_zyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_zyx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_zyx_jacobian", (R,))


# ---------------------------------------------------------------- euler_xyx_to_dcm_jacobian
def _euler_xyx_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xyx_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.sin(angles2)
    zt2 = ca.cos(angles1)
    zt3 = zt1*zt2
    zt4 = ca.cos(angles2)
    zt5 = zt0*zt4
    zt6 = zt2*zt4
    zt7 = zt0*zt1
    zt8 = ca.cos(angles0)
    zt9 = ca.sin(angles0)
    zt10 = -zt3*zt8 - zt4*zt9
    zt11 = -zt1*zt8 - zt6*zt9
    zt12 = zt1*zt9 - zt6*zt8
    zt13 = zt3*zt9 - zt4*zt8
    return (0, -zt0, 0, 0, zt3, zt5, 0, zt6, -zt7, zt0*zt8, zt2*zt9, 0, zt10, zt7*zt9, zt11, zt12, zt5*zt9, zt13, zt0*zt9, -zt2*zt8, 0, -zt13, -zt7*zt8, -zt12, zt11, -zt5*zt8, zt10)


def euler_xyx_to_dcm_jacobian(angles):
    """Jacobian of euler_xyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyx_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_xyx_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_xyx_to_quat_jacobian
def _euler_xyx_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xyx_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles1/2
    zt5 = ca.cos(zt4)
    zt25 = zt5/2
    zt6 = zt25
    zt7 = zt3*zt6
    zt8 = zt1*zt7
    zt9 = ca.sin(zt0)
    zt10 = ca.cos(zt2)
    zt11 = zt10*zt6
    zt12 = zt11*zt9
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt4)/2
    zt15 = zt14*zt9
    zt16 = zt15*zt3
    zt17 = zt1*zt14
    zt18 = zt10*zt17
    zt19 = zt7*zt9
    zt20 = zt1*zt10*zt25 - zt19
    zt21 = zt17*zt3
    zt22 = zt10*zt15
    zt23 = zt21 - zt22
    zt24 = zt16 + zt18
    return (zt13, zt16 - zt18, zt13, zt20, -zt21 - zt22, zt20, -zt23, zt1*zt11 + zt19, zt23, zt24, -zt12 + zt8, -zt24)


def euler_xyx_to_quat_jacobian(angles):
    """Jacobian of euler_xyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyx_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_xyx_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xyx_jacobian
def _quat_to_euler_xyx_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyx_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q1
    m1 = q2
    m2 = q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_1 = 2*p2
    D_sMr_2 = 2*m1
    D_sMr_3 = 2*m2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u1)
    M1 = ca.if_else(cond2_0, m1, u2)
    M2 = ca.if_else(cond2_0, m2, u3)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u1**2)
    sM = ca.if_else(cond2_0, sMr, u2**2 + u3**2)
    # select D_P1_0, D_P2_1, D_M1_2, D_M2_3, D_sP_0, D_sP_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M1_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, 2*D_u1_1*u1)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, 2*D_u2_2*u2)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, 2*D_u3_3*u3)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_1 = D_sP_1*zt4
    D_nM_2 = D_sM_2*zt5
    D_nM_3 = D_sM_3*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = -D_nP_1*zt7
    D_e2_2 = D_nM_2*zt8
    D_e2_3 = D_nM_3*zt8
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P1_safe4_2
    zt10 = M2_safe4_2*P2_safe4_2
    zt11 = -zt10 + zt9
    zt12 = M1_safe4_2*P2_safe4_2
    zt13 = M2_safe4_2*P1_safe4_2
    zt14 = zt12 + zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = M2_safe4_2*zt15
    zt17 = -zt14
    zt18 = M1_safe4_2*zt15
    zt19 = P2_safe4_2*zt15
    zt20 = P1_safe4_2*zt15
    zt21 = zt12 - zt13
    zt22 = -zt21
    zt23 = zt10 + zt9
    zt24 = 1/(zt21**2 + zt23**2)
    zt25 = M1_safe4_2*zt24
    zt26 = M2_safe4_2*zt24
    zt27 = zt23*zt24
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(zt11*zt16 + zt17*zt18)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_1*(zt11*zt18 - zt16*zt17)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*(zt11*zt19 + zt17*zt20)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*(zt11*zt20 - zt17*zt19)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(zt22*zt25 - zt23*zt26)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_1*(zt22*zt26 + zt23*zt25)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*(P1_safe4_2*zt22*zt24 + P2_safe4_2*zt27)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*(-P1_safe4_2*zt27 + P2_safe4_2*zt22*zt24)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_xyx_jacobian(q):
    """Jacobian of quat_to_euler_xyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_xyx_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xyx_jacobian
def _dcm_to_euler_xyx_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xyx_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R01
    x3 = R02
    y1 = R10
    x1 = -R20
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R00**2 + n1**2)
    zt2 = R00*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R11*c3 - R12*s3
    zt4 = R21*c3 - R22*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = -zt4*zt5
    zt7 = zt3*zt5
    zt8 = R11*zt6 + R21*zt7
    zt9 = -R12*zt6 - R22*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt6
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 - s3*zt6
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt7
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_xyx_jacobian(R):
    """Jacobian of dcm_to_euler_xyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_xyx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_xyx_jacobian", (R,))


# ---------------------------------------------------------------- euler_xzx_to_dcm_jacobian
def _euler_xzx_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xzx_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles1)
    zt2 = ca.cos(angles2)
    zt3 = zt1*zt2
    zt4 = ca.sin(angles2)
    zt5 = zt0*zt4
    zt6 = zt1*zt4
    zt7 = zt0*zt2
    zt8 = ca.sin(angles0)
    zt9 = ca.cos(angles0)
    zt10 = -zt3*zt8 - zt4*zt9
    zt11 = -zt2*zt8 - zt6*zt9
    zt12 = -zt2*zt9 + zt6*zt8
    zt13 = -zt3*zt9 + zt4*zt8
    return (0, -zt0, 0, 0, -zt3, zt5, 0, zt6, zt7, -zt0*zt8, zt1*zt9, 0, zt10, -zt7*zt9, zt11, zt12, zt5*zt9, zt13, zt0*zt9, zt1*zt8, 0, -zt13, -zt7*zt8, -zt12, zt11, zt5*zt8, zt10)


def euler_xzx_to_dcm_jacobian(angles):
    """Jacobian of euler_xzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzx_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_xzx_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_xzx_to_quat_jacobian
def _euler_xzx_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_xzx_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles1/2
    zt5 = ca.cos(zt4)
    zt25 = zt5/2
    zt6 = zt25
    zt7 = zt3*zt6
    zt8 = zt1*zt7
    zt9 = ca.sin(zt0)
    zt10 = ca.cos(zt2)
    zt11 = zt10*zt6
    zt12 = zt11*zt9
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt4)/2
    zt15 = zt14*zt9
    zt16 = zt15*zt3
    zt17 = zt1*zt14
    zt18 = zt10*zt17
    zt19 = zt7*zt9
    zt20 = zt1*zt10*zt25 - zt19
    zt21 = zt17*zt3
    zt22 = zt10*zt15
    zt23 = zt16 + zt18
    zt24 = zt21 - zt22
    return (zt13, zt16 - zt18, zt13, zt20, -zt21 - zt22, zt20, -zt23, zt12 - zt8, zt23, -zt24, zt1*zt11 + zt19, zt24)


def euler_xzx_to_quat_jacobian(angles):
    """Jacobian of euler_xzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzx_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_xzx_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_xzx_jacobian
def _quat_to_euler_xzx_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzx_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q1
    m1 = q3
    m2 = -q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_1 = 2*p2
    D_sMr_2 = -2*m2
    D_sMr_3 = 2*m1
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u1)
    M1 = ca.if_else(cond2_0, m1, u3)
    M2 = ca.if_else(cond2_0, m2, -u2)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u1**2)
    sM = ca.if_else(cond2_0, sMr, u2**2 + u3**2)
    # select D_P1_0, D_P2_1, D_M1_3, D_M2_2, D_sP_0, D_sP_1, D_sM_2, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M1_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M2_2 = ca.if_else(cond3_0, -1, -D_u2_2)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_1 = ca.if_else(cond3_0, D_sPr_1, 2*D_u1_1*u1)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, 2*D_u2_2*u2)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, 2*D_u3_3*u3)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_1 = D_sP_1*zt4
    D_nM_2 = D_sM_2*zt5
    D_nM_3 = D_sM_3*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = -D_nP_1*zt7
    D_e2_2 = D_nM_2*zt8
    D_e2_3 = D_nM_3*zt8
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P1_safe4_2
    zt10 = M2_safe4_2*P2_safe4_2
    zt11 = -zt10 + zt9
    zt12 = M1_safe4_2*P2_safe4_2
    zt13 = M2_safe4_2*P1_safe4_2
    zt14 = zt12 + zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = M2_safe4_2*zt15
    zt17 = -zt14
    zt18 = M1_safe4_2*zt15
    zt19 = P1_safe4_2*zt15
    zt20 = P2_safe4_2*zt15
    zt21 = zt12 - zt13
    zt22 = -zt21
    zt23 = zt10 + zt9
    zt24 = 1/(zt21**2 + zt23**2)
    zt25 = M1_safe4_2*zt24
    zt26 = M2_safe4_2*zt24
    zt27 = zt23*zt24
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(zt11*zt16 + zt17*zt18)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_1*(zt11*zt18 - zt16*zt17)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*(zt11*zt19 - zt17*zt20)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*(zt11*zt20 + zt17*zt19)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(zt22*zt25 - zt23*zt26)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_1*(zt22*zt26 + zt23*zt25)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*(-P1_safe4_2*zt27 + P2_safe4_2*zt22*zt24)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*(P1_safe4_2*zt22*zt24 + P2_safe4_2*zt27)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_xzx_jacobian(q):
    """Jacobian of quat_to_euler_xzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_xzx_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_xzx_jacobian
def _dcm_to_euler_xzx_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_xzx_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R02
    x3 = -R01
    y1 = R20
    x1 = R10
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R00**2 + n1**2)
    zt2 = R00*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y3_safe1_1*zt0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R21*s3 + R22*c3
    zt4 = R11*s3 + R12*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt3*zt5
    zt7 = -R12*zt6 + R22*zt4*zt5
    zt8 = -R11*zt6 + R21*zt4*zt5
    zt9 = zt4*zt5
    D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8
    D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8
    D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8
    D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8
    D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 - s3*zt6
    D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8 - c3*zt6
    D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8
    D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8 + s3*zt9
    D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8 + c3*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_xzx_jacobian(R):
    """Jacobian of dcm_to_euler_xzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_xzx's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_xzx_jacobian", (R,))


# ---------------------------------------------------------------- euler_yxy_to_dcm_jacobian
def _euler_yxy_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yxy_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles1)
    zt4 = ca.sin(angles2)
    zt5 = ca.cos(angles0)
    zt15 = zt1*zt5
    zt6 = zt4*zt5
    zt7 = -zt2 - zt3*zt6
    zt8 = ca.sin(angles1)
    zt9 = zt0*zt4
    zt10 = -zt2*zt3 - zt6
    zt11 = zt5*zt8
    zt12 = zt0*zt3
    zt13 = -zt15*zt3 + zt9
    zt14 = zt12*zt4 - zt15
    return (zt7, zt8*zt9, zt10, zt11, zt12, 0, -zt13, -zt2*zt8, -zt14, 0, zt3*zt4, zt1*zt8, 0, -zt8, 0, 0, -zt1*zt3, zt4*zt8, zt14, zt6*zt8, zt13, -zt0*zt8, zt3*zt5, 0, zt10, -zt1*zt11, zt7)


def euler_yxy_to_dcm_jacobian(angles):
    """Jacobian of euler_yxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxy_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_yxy_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_yxy_to_quat_jacobian
def _euler_yxy_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yxy_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles2/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.cos(zt5)
    zt26 = zt4*zt9
    zt10 = ca.sin(zt3)
    zt11 = zt10*zt9
    zt12 = zt11*zt2
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt0)/2
    zt15 = zt10*zt6
    zt16 = zt14*zt15
    zt17 = zt26
    zt18 = zt14*zt17
    zt19 = zt14*zt7
    zt20 = zt11*zt14
    zt21 = zt19 - zt20
    zt22 = zt15*zt2
    zt23 = -zt22 + zt25*zt26
    zt24 = zt16 + zt18
    return (zt13, zt16 - zt18, zt13, -zt21, zt17*zt2 + zt22, zt21, zt23, -zt19 - zt20, zt23, -zt24, zt12 - zt8, zt24)


def euler_yxy_to_quat_jacobian(angles):
    """Jacobian of euler_yxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxy_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_yxy_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yxy_jacobian
def _quat_to_euler_yxy_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxy_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q2
    m1 = q1
    m2 = -q3
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_2 = 2*p2
    D_sMr_1 = 2*m1
    D_sMr_3 = -2*m2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u2)
    M1 = ca.if_else(cond2_0, m1, u1)
    M2 = ca.if_else(cond2_0, m2, -u3)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u2**2)
    sM = ca.if_else(cond2_0, sMr, u1**2 + u3**2)
    # select D_P1_0, D_P2_2, D_M1_1, D_M2_3, D_sP_0, D_sP_2, D_sM_1, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M1_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M2_3 = ca.if_else(cond3_0, -1, -D_u3_3)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, 2*D_u2_2*u2)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, 2*D_u1_1*u1)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, 2*D_u3_3*u3)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_2 = D_sP_2*zt4
    D_nM_1 = D_sM_1*zt5
    D_nM_3 = D_sM_3*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = D_nM_1*zt8
    D_e2_2 = -D_nP_2*zt7
    D_e2_3 = D_nM_3*zt8
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P2_safe4_2
    zt10 = M2_safe4_2*P1_safe4_2
    zt11 = zt10 + zt9
    zt12 = M1_safe4_2*P1_safe4_2
    zt13 = M2_safe4_2*P2_safe4_2
    zt14 = zt12 - zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = zt14*zt15
    zt17 = -zt11*zt15
    zt18 = zt12 + zt13
    zt19 = -zt10 + zt9
    zt20 = 1/(zt18**2 + zt19**2)
    zt21 = -zt19
    zt22 = zt20*zt21
    zt23 = zt18*zt20
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt17 + M2_safe4_2*zt16)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*(P1_safe4_2*zt17 + P2_safe4_2*zt16)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_2*(M1_safe4_2*zt16 - M2_safe4_2*zt17)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*(P1_safe4_2*zt16 - P2_safe4_2*zt17)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt22 - M2_safe4_2*zt23)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*(P1_safe4_2*zt22 + P2_safe4_2*zt23)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_2*(M1_safe4_2*zt23 + M2_safe4_2*zt22)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_3*(-P1_safe4_2*zt23 + P2_safe4_2*zt20*zt21)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_yxy_jacobian(q):
    """Jacobian of quat_to_euler_yxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_yxy_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yxy_jacobian
def _dcm_to_euler_yxy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yxy_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R10
    x3 = -R12
    y1 = R01
    x1 = R21
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R11**2 + n1**2)
    zt2 = R11*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y3_safe1_1*zt0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R00*c3 + R02*s3
    zt4 = R20*c3 + R22*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = zt3*zt5
    zt8 = R00*zt6 - R20*zt7
    zt9 = R02*zt6 - R22*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_yxy_jacobian(R):
    """Jacobian of dcm_to_euler_yxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_yxy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_yxy_jacobian", (R,))


# ---------------------------------------------------------------- euler_yzy_to_dcm_jacobian
def _euler_yzy_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yzy_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles2)
    zt1 = ca.cos(angles0)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles1)
    zt4 = ca.sin(angles0)
    zt5 = ca.cos(angles2)
    zt14 = zt1*zt5
    zt6 = zt4*zt5
    zt7 = -zt2 - zt3*zt6
    zt8 = ca.sin(angles1)
    zt9 = -zt2*zt3 - zt6
    zt10 = zt4*zt8
    zt11 = zt0*zt4
    zt12 = zt11*zt3 - zt14
    zt13 = zt11 - zt14*zt3
    return (zt7, -zt14*zt8, zt9, zt10, -zt1*zt3, 0, -zt12, -zt2*zt8, -zt13, 0, zt3*zt5, -zt0*zt8, 0, -zt8, 0, 0, zt0*zt3, zt5*zt8, zt13, zt6*zt8, zt12, zt1*zt8, zt3*zt4, 0, zt9, zt0*zt10, zt7)


def euler_yzy_to_dcm_jacobian(angles):
    """Jacobian of euler_yzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzy_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_yzy_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_yzy_to_quat_jacobian
def _euler_yzy_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_yzy_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles2/2
    zt1 = ca.cos(zt0)
    zt2 = angles0/2
    zt3 = ca.sin(zt2)
    zt4 = angles1/2
    zt5 = ca.cos(zt4)
    zt25 = zt5/2
    zt6 = zt25
    zt7 = zt3*zt6
    zt8 = zt1*zt7
    zt9 = ca.sin(zt0)
    zt10 = ca.cos(zt2)
    zt11 = zt10*zt6
    zt12 = zt11*zt9
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt4)/2
    zt15 = zt14*zt9
    zt16 = zt15*zt3
    zt17 = zt1*zt14
    zt18 = zt10*zt17
    zt19 = zt16 + zt18
    zt20 = zt7*zt9
    zt21 = zt1*zt10*zt25 - zt20
    zt22 = zt17*zt3
    zt23 = zt10*zt15
    zt24 = zt22 - zt23
    return (zt13, zt16 - zt18, zt13, zt19, -zt12 + zt8, -zt19, zt21, -zt22 - zt23, zt21, -zt24, zt1*zt11 + zt20, zt24)


def euler_yzy_to_quat_jacobian(angles):
    """Jacobian of euler_yzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzy_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_yzy_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_yzy_jacobian
def _quat_to_euler_yzy_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzy_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q2
    m1 = q3
    m2 = q1
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_2 = 2*p2
    D_sMr_1 = 2*m2
    D_sMr_3 = 2*m1
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u2)
    M1 = ca.if_else(cond2_0, m1, u3)
    M2 = ca.if_else(cond2_0, m2, u1)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u2**2)
    sM = ca.if_else(cond2_0, sMr, u1**2 + u3**2)
    # select D_P1_0, D_P2_2, D_M1_3, D_M2_1, D_sP_0, D_sP_2, D_sM_1, D_sM_3: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M1_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M2_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_2 = ca.if_else(cond3_0, D_sPr_2, 2*D_u2_2*u2)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, 2*D_u1_1*u1)
    D_sM_3 = ca.if_else(cond3_0, D_sMr_3, 2*D_u3_3*u3)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_2 = D_sP_2*zt4
    D_nM_1 = D_sM_1*zt5
    D_nM_3 = D_sM_3*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = D_nM_1*zt8
    D_e2_2 = -D_nP_2*zt7
    D_e2_3 = D_nM_3*zt8
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P2_safe4_2
    zt10 = M2_safe4_2*P1_safe4_2
    zt11 = zt10 + zt9
    zt12 = M1_safe4_2*P1_safe4_2
    zt13 = M2_safe4_2*P2_safe4_2
    zt14 = zt12 - zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = zt14*zt15
    zt17 = -zt11*zt15
    zt18 = zt12 + zt13
    zt19 = -zt10 + zt9
    zt20 = 1/(zt18**2 + zt19**2)
    zt21 = -zt19
    zt22 = zt20*zt21
    zt23 = zt18*zt20
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt17 + M2_safe4_2*zt16)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*(P1_safe4_2*zt16 - P2_safe4_2*zt17)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_2*(M1_safe4_2*zt16 - M2_safe4_2*zt17)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*(P1_safe4_2*zt17 + P2_safe4_2*zt16)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt22 - M2_safe4_2*zt23)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*(-P1_safe4_2*zt23 + P2_safe4_2*zt20*zt21)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_2*(M1_safe4_2*zt23 + M2_safe4_2*zt22)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_3*(P1_safe4_2*zt22 + P2_safe4_2*zt23)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_yzy_jacobian(q):
    """Jacobian of quat_to_euler_yzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_yzy_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_yzy_jacobian
def _dcm_to_euler_yzy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_yzy_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R12
    x3 = R10
    y1 = R21
    x1 = -R01
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R11**2 + n1**2)
    zt2 = R11*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R00*s3 - R02*c3
    zt4 = -R20*s3 + R22*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt4*zt5
    zt7 = zt3*zt5
    zt8 = R02*zt6 + R22*zt7
    zt9 = -R00*zt6 - R20*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 - s3*zt6
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - s3*zt7
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_yzy_jacobian(R):
    """Jacobian of dcm_to_euler_yzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_yzy's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_yzy_jacobian", (R,))


# ---------------------------------------------------------------- euler_zxz_to_dcm_jacobian
def _euler_zxz_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zxz_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles0)
    zt1 = ca.cos(angles2)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles1)
    zt4 = ca.sin(angles2)
    zt5 = ca.cos(angles0)
    zt6 = zt4*zt5
    zt7 = -zt2 - zt3*zt6
    zt8 = ca.sin(angles1)
    zt9 = zt0*zt4
    zt10 = -zt2*zt3 - zt6
    zt11 = zt1*zt5
    zt12 = -zt11*zt3 + zt9
    zt13 = -zt11 + zt3*zt9
    return (zt7, zt8*zt9, zt10, zt12, zt2*zt8, zt13, zt5*zt8, zt0*zt3, 0, -zt13, -zt6*zt8, -zt12, zt10, -zt11*zt8, zt7, zt0*zt8, -zt3*zt5, 0, 0, zt3*zt4, zt1*zt8, 0, zt1*zt3, -zt4*zt8, 0, -zt8, 0)


def euler_zxz_to_dcm_jacobian(angles):
    """Jacobian of euler_zxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxz_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_zxz_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_zxz_to_quat_jacobian
def _euler_zxz_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zxz_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles2/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.cos(zt5)
    zt26 = zt4*zt9
    zt10 = ca.sin(zt3)
    zt11 = zt10*zt9
    zt12 = zt11*zt2
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt0)/2
    zt15 = zt10*zt6
    zt16 = zt14*zt15
    zt17 = zt26
    zt18 = zt14*zt17
    zt19 = zt14*zt7
    zt20 = zt11*zt14
    zt21 = zt19 - zt20
    zt22 = zt15*zt2
    zt23 = zt16 + zt18
    zt24 = -zt22 + zt25*zt26
    return (zt13, zt16 - zt18, zt13, -zt21, zt17*zt2 + zt22, zt21, zt23, -zt12 + zt8, -zt23, zt24, -zt19 - zt20, zt24)


def euler_zxz_to_quat_jacobian(angles):
    """Jacobian of euler_zxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxz_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_zxz_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zxz_jacobian
def _quat_to_euler_zxz_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxz_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q3
    m1 = q1
    m2 = q2
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_3 = 2*p2
    D_sMr_1 = 2*m1
    D_sMr_2 = 2*m2
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u3)
    M1 = ca.if_else(cond2_0, m1, u1)
    M2 = ca.if_else(cond2_0, m2, u2)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u3**2)
    sM = ca.if_else(cond2_0, sMr, u1**2 + u2**2)
    # select D_P1_0, D_P2_3, D_M1_1, D_M2_2, D_sP_0, D_sP_3, D_sM_1, D_sM_2: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M1_1 = ca.if_else(cond3_0, 1, D_u1_1)
    D_M2_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, 2*D_u3_3*u3)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, 2*D_u1_1*u1)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, 2*D_u2_2*u2)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_3 = D_sP_3*zt4
    D_nM_1 = D_sM_1*zt5
    D_nM_2 = D_sM_2*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = D_nM_1*zt8
    D_e2_2 = D_nM_2*zt8
    D_e2_3 = -D_nP_3*zt7
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P2_safe4_2
    zt10 = M2_safe4_2*P1_safe4_2
    zt11 = zt10 + zt9
    zt12 = M1_safe4_2*P1_safe4_2
    zt13 = M2_safe4_2*P2_safe4_2
    zt14 = zt12 - zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = zt14*zt15
    zt17 = -zt11*zt15
    zt18 = zt12 + zt13
    zt19 = -zt10 + zt9
    zt20 = 1/(zt18**2 + zt19**2)
    zt21 = -zt19
    zt22 = zt20*zt21
    zt23 = zt18*zt20
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt17 + M2_safe4_2*zt16)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*(P1_safe4_2*zt17 + P2_safe4_2*zt16)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*(P1_safe4_2*zt16 - P2_safe4_2*zt17)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_3*(M1_safe4_2*zt16 - M2_safe4_2*zt17)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt22 - M2_safe4_2*zt23)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_1*(P1_safe4_2*zt22 + P2_safe4_2*zt23)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_2*(-P1_safe4_2*zt23 + P2_safe4_2*zt20*zt21)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_3*(M1_safe4_2*zt23 + M2_safe4_2*zt22)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_zxz_jacobian(q):
    """Jacobian of quat_to_euler_zxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_zxz_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zxz_jacobian
def _dcm_to_euler_zxz_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zxz_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R20
    x3 = R21
    y1 = R02
    x1 = -R12
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R22**2 + n1**2)
    zt2 = R22*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -y3_safe1_1*zt0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -x1*zt2, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R00*c3 - R01*s3
    zt4 = R10*c3 - R11*s3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = -zt4*zt5
    zt7 = zt3*zt5
    zt8 = R00*zt6 + R10*zt7
    zt9 = -R01*zt6 - R11*zt7
    D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6
    D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6
    D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9
    D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7
    D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 - s3*zt7
    D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9
    D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9
    D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9
    D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_zxz_jacobian(R):
    """Jacobian of dcm_to_euler_zxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_zxz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_zxz_jacobian", (R,))


# ---------------------------------------------------------------- euler_zyz_to_dcm_jacobian
def _euler_zyz_to_dcm_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zyz_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles2)
    zt1 = ca.cos(angles0)
    zt2 = zt0*zt1
    zt3 = ca.cos(angles1)
    zt4 = ca.sin(angles0)
    zt5 = ca.cos(angles2)
    zt6 = zt4*zt5
    zt7 = -zt2 - zt3*zt6
    zt8 = ca.sin(angles1)
    zt9 = zt1*zt5
    zt10 = -zt2*zt3 - zt6
    zt11 = zt0*zt4
    zt12 = zt11*zt3 - zt9
    zt13 = zt11 - zt3*zt9
    return (zt7, -zt8*zt9, zt10, zt12, zt2*zt8, zt13, -zt4*zt8, zt1*zt3, 0, -zt13, -zt6*zt8, -zt12, zt10, zt11*zt8, zt7, zt1*zt8, zt3*zt4, 0, 0, -zt3*zt5, zt0*zt8, 0, zt0*zt3, zt5*zt8, 0, -zt8, 0)


def euler_zyz_to_dcm_jacobian(angles):
    """Jacobian of euler_zyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyz_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / dangles, row-major (9 outputs x 3 inputs).
    """
    return _run("euler_zyz_to_dcm_jacobian", (angles,))


# ---------------------------------------------------------------- euler_zyz_to_quat_jacobian
def _euler_zyz_to_quat_jacobian(angles0, angles1, angles2):
    """Scalar body of euler_zyz_to_quat_jacobian: row-major input entries -> row-major outputs."""
    zt0 = angles1/2
    zt1 = ca.cos(zt0)
    zt25 = zt1/2
    zt2 = zt25
    zt3 = angles2/2
    zt4 = ca.cos(zt3)
    zt5 = angles0/2
    zt6 = ca.sin(zt5)
    zt7 = zt4*zt6
    zt8 = zt2*zt7
    zt9 = ca.cos(zt5)
    zt26 = zt4*zt9
    zt10 = ca.sin(zt3)
    zt11 = zt10*zt9
    zt12 = zt11*zt2
    zt13 = -zt12 - zt8
    zt14 = ca.sin(zt0)/2
    zt15 = zt10*zt6
    zt16 = zt14*zt15
    zt17 = zt26
    zt18 = zt14*zt17
    zt19 = zt16 + zt18
    zt20 = zt14*zt7
    zt21 = zt11*zt14
    zt22 = zt20 - zt21
    zt23 = zt15*zt2
    zt24 = -zt23 + zt25*zt26
    return (zt13, zt16 - zt18, zt13, -zt19, zt12 - zt8, zt19, -zt22, zt17*zt2 + zt23, zt22, zt24, -zt20 - zt21, zt24)


def euler_zyz_to_quat_jacobian(angles):
    """Jacobian of euler_zyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyz_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: - (IV).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / dangles, row-major (4 outputs x 3 inputs).
    """
    return _run("euler_zyz_to_quat_jacobian", (angles,))


# ---------------------------------------------------------------- quat_to_euler_zyz_jacobian
def _quat_to_euler_zyz_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyz_jacobian: row-major input entries -> row-major outputs."""
    p1 = q0
    p2 = q3
    m1 = q2
    m2 = -q1
    sPr = p1**2 + p2**2
    sMr = m1**2 + m2**2
    D_sPr_0 = 2*p1
    D_sPr_3 = 2*p2
    D_sMr_1 = -2*m2
    D_sMr_2 = 2*m1
    n2r = sMr + sPr
    # select u0, u1, u2, u3: huge (also NaN, inf): x / m
    zt1 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    u0 = q0*zt1
    u1 = q1*zt1
    u2 = q2*zt1
    u3 = q3*zt1
    # select D_u0_0, D_u1_1, D_u2_2, D_u3_3: huge (also NaN, inf): x / m
    zt3 = 1/(ca.fabs(q0)/4 + ca.fabs(q1)/4 + ca.fabs(q2)/4 + ca.fabs(q3)/4)
    D_u0_0 = zt3
    D_u1_1 = zt3
    D_u2_2 = zt3
    D_u3_3 = zt3
    # select P1, P2, M1, M2, sP, sM: |x|^2 in range | from the rescaled x
    cond2_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    P1 = ca.if_else(cond2_0, p1, u0)
    P2 = ca.if_else(cond2_0, p2, u3)
    M1 = ca.if_else(cond2_0, m1, u2)
    M2 = ca.if_else(cond2_0, m2, -u1)
    sP = ca.if_else(cond2_0, sPr, u0**2 + u3**2)
    sM = ca.if_else(cond2_0, sMr, u1**2 + u2**2)
    # select D_P1_0, D_P2_3, D_M1_2, D_M2_1, D_sP_0, D_sP_3, D_sM_1, D_sM_2: |x|^2 in range | from the rescaled x
    cond3_0 = ca.logic_and((n2r >= _SQ_LO_F64), (n2r <= _SQ_HI_F64))  # |x|^2 in range
    D_P1_0 = ca.if_else(cond3_0, 1, D_u0_0)
    D_P2_3 = ca.if_else(cond3_0, 1, D_u3_3)
    D_M1_2 = ca.if_else(cond3_0, 1, D_u2_2)
    D_M2_1 = ca.if_else(cond3_0, -1, -D_u1_1)
    D_sP_0 = ca.if_else(cond3_0, D_sPr_0, 2*D_u0_0*u0)
    D_sP_3 = ca.if_else(cond3_0, D_sPr_3, 2*D_u3_3*u3)
    D_sM_1 = ca.if_else(cond3_0, D_sMr_1, 2*D_u1_1*u1)
    D_sM_2 = ca.if_else(cond3_0, D_sMr_2, 2*D_u2_2*u2)
    nP = ca.sqrt(sP)
    zt4 = nP/(2*sP)
    nM = ca.sqrt(sM)
    zt5 = nM/(2*sM)
    zt6 = 2/(nM**2 + nP**2)
    zt7 = nM*zt6
    zt8 = nP*zt6
    D_nP_0 = D_sP_0*zt4
    D_nP_3 = D_sP_3*zt4
    D_nM_1 = D_sM_1*zt5
    D_nM_2 = D_sM_2*zt5
    D_e2_0 = -D_nP_0*zt7
    D_e2_1 = D_nM_1*zt8
    D_e2_2 = D_nM_2*zt8
    D_e2_3 = -D_nP_3*zt7
    # select D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_lock0: lock: |M| = 0, first = 2 sigma, third 0 | lock: |P| = 0, first = 2 delta, third 0 | regular
    cond4_0 = (nM <= _GIMBAL_LOCK_F64*nP)  # lock: |M| = 0, first = 2 sigma, third 0
    cond4_1 = (nP <= _GIMBAL_LOCK_F64*nM)  # lock: |P| = 0, first = 2 delta, third 0
    taken4_2 = ca.logic_not(ca.logic_or(cond4_0, cond4_1))  # regular
    P1_safe4_2 = ca.if_else(taken4_2, P1, 1)
    P2_safe4_2 = ca.if_else(taken4_2, P2, 0)
    M1_safe4_2 = ca.if_else(taken4_2, M1, 1)
    M2_safe4_2 = ca.if_else(taken4_2, M2, 0)
    zt9 = M1_safe4_2*P2_safe4_2
    zt10 = M2_safe4_2*P1_safe4_2
    zt11 = zt10 + zt9
    zt12 = M1_safe4_2*P1_safe4_2
    zt13 = M2_safe4_2*P2_safe4_2
    zt14 = zt12 - zt13
    zt15 = 1/(zt11**2 + zt14**2)
    zt16 = zt14*zt15
    zt17 = -zt11*zt15
    zt18 = zt12 + zt13
    zt19 = -zt10 + zt9
    zt20 = 1/(zt18**2 + zt19**2)
    zt21 = -zt19
    zt22 = zt20*zt21
    zt23 = zt18*zt20
    D_r1_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt17 + M2_safe4_2*zt16)))
    D_r1_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*(P1_safe4_2*zt16 - P2_safe4_2*zt17)))
    D_r1_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*(P1_safe4_2*zt17 + P2_safe4_2*zt16)))
    D_r1_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_3*(M1_safe4_2*zt16 - M2_safe4_2*zt17)))
    D_r3_0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P1_0*(M1_safe4_2*zt22 - M2_safe4_2*zt23)))
    D_r3_1 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M2_1*(-P1_safe4_2*zt23 + P2_safe4_2*zt20*zt21)))
    D_r3_2 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_M1_2*(P1_safe4_2*zt22 + P2_safe4_2*zt23)))
    D_r3_3 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), D_P2_3*(M1_safe4_2*zt23 + M2_safe4_2*zt22)))
    D_lock0 = ca.if_else(cond4_0, float("nan"), ca.if_else(cond4_1, float("nan"), 0))
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3)


def quat_to_euler_zyz_jacobian(q):
    """Jacobian of quat_to_euler_zyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(angles) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_euler_zyz_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_euler_zyz_jacobian
def _dcm_to_euler_zyz_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_euler_zyz_jacobian: row-major input entries -> row-major outputs."""
    sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22
    y3 = R21
    x3 = -R20
    y1 = R12
    x1 = R02
    n1 = ca.sqrt(x1**2 + y1**2)
    # select c3, s3: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond0_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond0_1 = (ca.fabs(sum9) <= 9)  # regular
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # regular
    y3_safe0_1 = ca.if_else(taken0_1, y3, 0)
    x3_safe0_1 = ca.if_else(taken0_1, x3, 1)
    c3 = ca.if_else(cond0_0, 1, ca.if_else(cond0_1, x3_safe0_1, float("nan")))
    s3 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, y3_safe0_1, float("nan")))
    # select D_r3_0, D_r3_1, D_r3_2, D_r3_3, D_r3_4, D_r3_5, D_r3_6, D_r3_7, D_r3_8, D_c3_0, D_c3_1, D_c3_2, D_c3_3, D_c3_4, D_c3_5, D_c3_6, D_c3_7, D_c3_8, D_s3_0, D_s3_1, D_s3_2, D_s3_3, D_s3_4, D_s3_5, D_s3_6, D_s3_7, D_s3_8, D_e2_0, D_e2_1, D_e2_2, D_e2_3, D_e2_4, D_e2_5, D_e2_6, D_e2_7, D_e2_8, D_lock0: lock: n = 0, third angle 0 | regular | non-finite entry: NaN
    cond1_0 = ca.logic_and((ca.fabs(sum9) <= 9), (x3**2 + y3**2 <= _GIMBAL_LOCK_SQ_F64))  # lock: n = 0, third angle 0
    cond1_1 = (ca.fabs(sum9) <= 9)  # regular
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # regular
    y3_safe1_1 = ca.if_else(taken1_1, y3, 0)
    x3_safe1_1 = ca.if_else(taken1_1, x3, 1)
    zt0 = 1/(x3_safe1_1**2 + y3_safe1_1**2)
    zt1 = n1/(R22**2 + n1**2)
    zt2 = R22*zt1/(x1**2 + y1**2)
    D_r3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_r3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y3_safe1_1*zt0, float("nan")))
    D_r3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x3_safe1_1*zt0, float("nan")))
    D_r3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -1, float("nan")))
    D_c3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_c3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_s3_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 1, float("nan")))
    D_s3_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_1 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_2 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, x1*zt2, float("nan")))
    D_e2_3 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_4 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_5 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, y1*zt2, float("nan")))
    D_e2_6 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_7 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, float("nan")))
    D_e2_8 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, -zt1, float("nan")))
    D_lock0 = ca.if_else(cond1_0, float("nan"), ca.if_else(cond1_1, 0, 0))
    zt3 = R10*s3 + R11*c3
    zt4 = R00*s3 + R01*c3
    zt5 = 1/(zt3**2 + zt4**2)
    zt6 = zt3*zt5
    zt7 = -R01*zt6 + R11*zt4*zt5
    zt8 = -R00*zt6 + R10*zt4*zt5
    zt9 = zt4*zt5
    D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8 - s3*zt6
    D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8 - c3*zt6
    D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8
    D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8 + s3*zt9
    D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 + c3*zt9
    D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8
    D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8
    D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8
    D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8
    return (D_lock0 + D_r1_0, D_lock0 + D_r1_1, D_lock0 + D_r1_2, D_lock0 + D_r1_3, D_lock0 + D_r1_4, D_lock0 + D_r1_5, D_lock0 + D_r1_6, D_lock0 + D_r1_7, D_lock0 + D_r1_8, D_e2_0 + D_lock0, D_e2_1 + D_lock0, D_e2_2 + D_lock0, D_e2_3 + D_lock0, D_e2_4 + D_lock0, D_e2_5 + D_lock0, D_e2_6 + D_lock0, D_e2_7 + D_lock0, D_e2_8 + D_lock0, D_lock0 + D_r3_0, D_lock0 + D_r3_1, D_lock0 + D_r3_2, D_lock0 + D_r3_3, D_lock0 + D_r3_4, D_lock0 + D_r3_5, D_lock0 + D_r3_6, D_lock0 + D_r3_7, D_lock0 + D_r3_8)


def dcm_to_euler_zyz_jacobian(R):
    """Jacobian of dcm_to_euler_zyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_euler_zyz's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the derivative does not exist there).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: - (IV).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(angles) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_euler_zyz_jacobian", (R,))


# ---------------------------------------------------------------- rpy_to_dcm_jacobian
def _rpy_to_dcm_jacobian(rpy0, rpy1, rpy2):
    """Scalar body of rpy_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2, J1angles_3_0, J1angles_3_1, J1angles_3_2, J1angles_4_0, J1angles_4_1, J1angles_4_2, J1angles_5_0, J1angles_5_1, J1angles_5_2, J1angles_6_0, J1angles_6_1, J1angles_6_2, J1angles_7_0, J1angles_7_1, J1angles_7_2, J1angles_8_0, J1angles_8_1, J1angles_8_2 = _euler_zyx_to_dcm_jacobian(rpy2, rpy1, rpy0)
    return (J1angles_0_2, J1angles_0_1, J1angles_0_0, J1angles_1_2, J1angles_1_1, J1angles_1_0, J1angles_2_2, J1angles_2_1, J1angles_2_0, J1angles_3_2, J1angles_3_1, J1angles_3_0, J1angles_4_2, J1angles_4_1, J1angles_4_0, J1angles_5_2, J1angles_5_1, J1angles_5_0, J1angles_6_2, J1angles_6_1, J1angles_6_0, J1angles_7_2, J1angles_7_1, J1angles_7_0, J1angles_8_2, J1angles_8_1, J1angles_8_0)


def rpy_to_dcm_jacobian(rpy):
    """Jacobian of rpy_to_dcm with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = R (9) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from rpy_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 34 (inverse).

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / drpy, row-major (9 outputs x 3 inputs).
    """
    return _run("rpy_to_dcm_jacobian", (rpy,))


# ---------------------------------------------------------------- rpy_to_quat_jacobian
def _rpy_to_quat_jacobian(rpy0, rpy1, rpy2):
    """Scalar body of rpy_to_quat_jacobian: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2, J1angles_3_0, J1angles_3_1, J1angles_3_2 = _euler_zyx_to_quat_jacobian(rpy2, rpy1, rpy0)
    return (J1angles_0_2, J1angles_0_1, J1angles_0_0, J1angles_1_2, J1angles_1_1, J1angles_1_0, J1angles_2_2, J1angles_2_1, J1angles_2_0, J1angles_3_2, J1angles_3_1, J1angles_3_0)


def rpy_to_quat_jacobian(rpy):
    """Jacobian of rpy_to_quat with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = q (4) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from rpy_to_quat's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 34 (inverse).

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / drpy, row-major (4 outputs x 3 inputs).
    """
    return _run("rpy_to_quat_jacobian", (rpy,))


# ---------------------------------------------------------------- quat_to_rpy_jacobian
def _quat_to_rpy_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_rpy_jacobian: row-major input entries -> row-major outputs."""
    J1q_0_0, J1q_0_1, J1q_0_2, J1q_0_3, J1q_1_0, J1q_1_1, J1q_1_2, J1q_1_3, J1q_2_0, J1q_2_1, J1q_2_2, J1q_2_3 = _quat_to_euler_zyx_jacobian(q0, q1, q2, q3)
    return (J1q_2_0, J1q_2_1, J1q_2_2, J1q_2_3, J1q_1_0, J1q_1_1, J1q_1_2, J1q_1_3, J1q_0_0, J1q_0_1, J1q_0_2, J1q_0_3)


def quat_to_rpy_jacobian(q):
    """Jacobian of quat_to_rpy with respect to q: J[i, j] = d out_i / d q_j, rows = rpy (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of degree 0, so J q = 0. Derived from quat_to_rpy's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (corrected: atan2).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x4 matrix, row-major semantics, d(rpy) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_to_rpy_jacobian", (q,))


# ---------------------------------------------------------------- dcm_to_rpy_jacobian
def _dcm_to_rpy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_rpy_jacobian: row-major input entries -> row-major outputs."""
    J1R_0_0, J1R_0_1, J1R_0_2, J1R_0_3, J1R_0_4, J1R_0_5, J1R_0_6, J1R_0_7, J1R_0_8, J1R_1_0, J1R_1_1, J1R_1_2, J1R_1_3, J1R_1_4, J1R_1_5, J1R_1_6, J1R_1_7, J1R_1_8, J1R_2_0, J1R_2_1, J1R_2_2, J1R_2_3, J1R_2_4, J1R_2_5, J1R_2_6, J1R_2_7, J1R_2_8 = _dcm_to_euler_zyx_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (J1R_2_0, J1R_2_1, J1R_2_2, J1R_2_3, J1R_2_4, J1R_2_5, J1R_2_6, J1R_2_7, J1R_2_8, J1R_1_0, J1R_1_1, J1R_1_2, J1R_1_3, J1R_1_4, J1R_1_5, J1R_1_6, J1R_1_7, J1R_1_8, J1R_0_0, J1R_0_1, J1R_0_2, J1R_0_3, J1R_0_4, J1R_0_5, J1R_0_6, J1R_0_7, J1R_0_8)


def dcm_to_rpy_jacobian(R):
    """Jacobian of dcm_to_rpy with respect to R: J[i, j] = d out_i / d R_j, rows = rpy (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rpy's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 34.

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(rpy) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_rpy_jacobian", (R,))


# ---------------------------------------------------------------- att_to_dcm_jacobian
def _att_to_dcm_jacobian(att0, att1, att2):
    """Scalar body of att_to_dcm_jacobian: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2, J1angles_3_0, J1angles_3_1, J1angles_3_2, J1angles_4_0, J1angles_4_1, J1angles_4_2, J1angles_5_0, J1angles_5_1, J1angles_5_2, J1angles_6_0, J1angles_6_1, J1angles_6_2, J1angles_7_0, J1angles_7_1, J1angles_7_2, J1angles_8_0, J1angles_8_1, J1angles_8_2 = _euler_zxy_to_dcm_jacobian(att2, att0, att1)
    return (J1angles_0_1, J1angles_0_2, J1angles_0_0, J1angles_1_1, J1angles_1_2, J1angles_1_0, J1angles_2_1, J1angles_2_2, J1angles_2_0, J1angles_3_1, J1angles_3_2, J1angles_3_0, J1angles_4_1, J1angles_4_2, J1angles_4_0, J1angles_5_1, J1angles_5_2, J1angles_5_0, J1angles_6_1, J1angles_6_2, J1angles_6_0, J1angles_7_1, J1angles_7_2, J1angles_7_0, J1angles_8_1, J1angles_8_2, J1angles_8_0)


def att_to_dcm_jacobian(att):
    """Jacobian of att_to_dcm with respect to att: J[i, j] = d out_i / d att_j, rows = R (9) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from att_to_dcm's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all angles.  Seed equation: 35.

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / datt, row-major (9 outputs x 3 inputs).
    """
    return _run("att_to_dcm_jacobian", (att,))


# ---------------------------------------------------------------- dcm_to_att_jacobian
def _dcm_to_att_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_to_att_jacobian: row-major input entries -> row-major outputs."""
    J1R_0_0, J1R_0_1, J1R_0_2, J1R_0_3, J1R_0_4, J1R_0_5, J1R_0_6, J1R_0_7, J1R_0_8, J1R_1_0, J1R_1_1, J1R_1_2, J1R_1_3, J1R_1_4, J1R_1_5, J1R_1_6, J1R_1_7, J1R_1_8, J1R_2_0, J1R_2_1, J1R_2_2, J1R_2_3, J1R_2_4, J1R_2_5, J1R_2_6, J1R_2_7, J1R_2_8 = _dcm_to_euler_zxy_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22)
    return (J1R_1_0, J1R_1_1, J1R_1_2, J1R_1_3, J1R_1_4, J1R_1_5, J1R_1_6, J1R_1_7, J1R_1_8, J1R_2_0, J1R_2_1, J1R_2_2, J1R_2_3, J1R_2_4, J1R_2_5, J1R_2_6, J1R_2_7, J1R_2_8, J1R_0_0, J1R_0_1, J1R_0_2, J1R_0_3, J1R_0_4, J1R_0_5, J1R_0_6, J1R_0_7, J1R_0_8)


def dcm_to_att_jacobian(R):
    """Jacobian of dcm_to_att with respect to R: J[i, j] = d out_i / d R_j, rows = att (3) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_att's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: R orthonormal, det R = 1.  Seed equation: 35 (inverted).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(att) / dR, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_to_att_jacobian", (R,))


# ---------------------------------------------------------------- quat_derivative_jacobian_q
def _quat_derivative_jacobian_q(q0, q1, q2, q3, omega0, omega1, omega2):
    """Scalar body of quat_derivative_jacobian_q: row-major input entries -> row-major outputs."""
    hx = omega0/2
    hy = omega1/2
    hz = omega2/2
    zt0 = -hx
    zt1 = -hy
    zt2 = -hz
    return (0, zt0, zt1, zt2, hx, 0, hz, zt1, hy, zt2, 0, hx, hz, hy, zt0, 0)


def quat_derivative_jacobian_q(q, omega):
    """Jacobian of quat_derivative with respect to q: J[i, j] = d out_i / d q_j, rows = qdot (4) flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: all q, omega.  Seed equation: - (32 applied).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 4x4 matrix, row-major semantics, d(qdot) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_derivative_jacobian_q", (q, omega,))


# ---------------------------------------------------------------- quat_derivative_jacobian_omega
def _quat_derivative_jacobian_omega(q0, q1, q2, q3, omega0, omega1, omega2):
    """Scalar body of quat_derivative_jacobian_omega: row-major input entries -> row-major outputs."""
    zt0 = q1/2
    zt1 = -zt0
    zt2 = q2/2
    zt3 = -zt2
    zt4 = q3/2
    zt5 = -zt4
    zt6 = q0/2
    return (zt1, zt3, zt5, zt6, zt5, zt2, zt4, zt6, zt1, zt3, zt0, zt6)


def quat_derivative_jacobian_omega(q, omega):
    """Jacobian of quat_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = qdot (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from quat_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: all q, omega.  Seed equation: - (32 applied).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 4x3 matrix, row-major semantics, d(qdot) / domega, row-major (4 outputs x 3 inputs).
    """
    return _run("quat_derivative_jacobian_omega", (q, omega,))


# ---------------------------------------------------------------- dcm_derivative_jacobian_R
def _dcm_derivative_jacobian_R(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2):
    """Scalar body of dcm_derivative_jacobian_R: row-major input entries -> row-major outputs."""
    zt0 = -omega1
    zt1 = -omega2
    zt2 = -omega0
    return (0, omega2, zt0, 0, 0, 0, 0, 0, 0, zt1, 0, omega0, 0, 0, 0, 0, 0, 0, omega1, zt2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, omega2, zt0, 0, 0, 0, 0, 0, 0, zt1, 0, omega0, 0, 0, 0, 0, 0, 0, omega1, zt2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, omega2, zt0, 0, 0, 0, 0, 0, 0, zt1, 0, omega0, 0, 0, 0, 0, 0, 0, omega1, zt2, 0)


def dcm_derivative_jacobian_R(R, omega):
    """Jacobian of dcm_derivative with respect to R: J[i, j] = d out_i / d R_j, rows = Rdot (9) flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from dcm_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all R, omega.  Seed equation: - (21 applied).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 9x9 matrix, row-major semantics, d(Rdot) / dR, row-major (9 outputs x 9 inputs).
    """
    return _run("dcm_derivative_jacobian_R", (R, omega,))


# ---------------------------------------------------------------- dcm_derivative_jacobian_omega
def _dcm_derivative_jacobian_omega(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2):
    """Scalar body of dcm_derivative_jacobian_omega: row-major input entries -> row-major outputs."""
    return (0, -R02, R01, R02, 0, -R00, -R01, R00, 0, 0, -R12, R11, R12, 0, -R10, -R11, R10, 0, 0, -R22, R21, R22, 0, -R20, -R21, R20, 0)


def dcm_derivative_jacobian_omega(R, omega):
    """Jacobian of dcm_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = Rdot (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from dcm_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all R, omega.  Seed equation: - (21 applied).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 9x3 matrix, row-major semantics, d(Rdot) / domega, row-major (9 outputs x 3 inputs).
    """
    return _run("dcm_derivative_jacobian_omega", (R, omega,))


# ---------------------------------------------------------------- quat_integrate_jacobian_q
def _quat_integrate_jacobian_q(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    """Scalar body of quat_integrate_jacobian_q: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat(phi0, phi1, phi2)
    r0, r1, r2, r3 = _quat_multiply(q0, q1, q2, q3, d0, d1, d2, d3)
    J3p_0_0, J3p_0_1, J3p_0_2, J3p_0_3, J3p_1_0, J3p_1_1, J3p_1_2, J3p_1_3, J3p_2_0, J3p_2_1, J3p_2_2, J3p_2_3, J3p_3_0, J3p_3_1, J3p_3_2, J3p_3_3 = _quat_multiply_jacobian_p(q0, q1, q2, q3, d0, d1, d2, d3)
    J5q_0_0, J5q_0_1, J5q_0_2, J5q_0_3, J5q_1_0, J5q_1_1, J5q_1_2, J5q_1_3, J5q_2_0, J5q_2_1, J5q_2_2, J5q_2_3, J5q_3_0, J5q_3_1, J5q_3_2, J5q_3_3 = _quat_normalize_jacobian(r0, r1, r2, r3)
    D_qn0_0 = J3p_0_0*J5q_0_0 + J3p_1_0*J5q_0_1 + J3p_2_0*J5q_0_2 + J3p_3_0*J5q_0_3
    D_qn0_1 = J3p_0_1*J5q_0_0 + J3p_1_1*J5q_0_1 + J3p_2_1*J5q_0_2 + J3p_3_1*J5q_0_3
    D_qn0_2 = J3p_0_2*J5q_0_0 + J3p_1_2*J5q_0_1 + J3p_2_2*J5q_0_2 + J3p_3_2*J5q_0_3
    D_qn0_3 = J3p_0_3*J5q_0_0 + J3p_1_3*J5q_0_1 + J3p_2_3*J5q_0_2 + J3p_3_3*J5q_0_3
    D_qn1_0 = J3p_0_0*J5q_1_0 + J3p_1_0*J5q_1_1 + J3p_2_0*J5q_1_2 + J3p_3_0*J5q_1_3
    D_qn1_1 = J3p_0_1*J5q_1_0 + J3p_1_1*J5q_1_1 + J3p_2_1*J5q_1_2 + J3p_3_1*J5q_1_3
    D_qn1_2 = J3p_0_2*J5q_1_0 + J3p_1_2*J5q_1_1 + J3p_2_2*J5q_1_2 + J3p_3_2*J5q_1_3
    D_qn1_3 = J3p_0_3*J5q_1_0 + J3p_1_3*J5q_1_1 + J3p_2_3*J5q_1_2 + J3p_3_3*J5q_1_3
    D_qn2_0 = J3p_0_0*J5q_2_0 + J3p_1_0*J5q_2_1 + J3p_2_0*J5q_2_2 + J3p_3_0*J5q_2_3
    D_qn2_1 = J3p_0_1*J5q_2_0 + J3p_1_1*J5q_2_1 + J3p_2_1*J5q_2_2 + J3p_3_1*J5q_2_3
    D_qn2_2 = J3p_0_2*J5q_2_0 + J3p_1_2*J5q_2_1 + J3p_2_2*J5q_2_2 + J3p_3_2*J5q_2_3
    D_qn2_3 = J3p_0_3*J5q_2_0 + J3p_1_3*J5q_2_1 + J3p_2_3*J5q_2_2 + J3p_3_3*J5q_2_3
    D_qn3_0 = J3p_0_0*J5q_3_0 + J3p_1_0*J5q_3_1 + J3p_2_0*J5q_3_2 + J3p_3_0*J5q_3_3
    D_qn3_1 = J3p_0_1*J5q_3_0 + J3p_1_1*J5q_3_1 + J3p_2_1*J5q_3_2 + J3p_3_1*J5q_3_3
    D_qn3_2 = J3p_0_2*J5q_3_0 + J3p_1_2*J5q_3_1 + J3p_2_2*J5q_3_2 + J3p_3_2*J5q_3_3
    D_qn3_3 = J3p_0_3*J5q_3_0 + J3p_1_3*J5q_3_1 + J3p_2_3*J5q_3_2 + J3p_3_3*J5q_3_3
    return (D_qn0_0, D_qn0_1, D_qn0_2, D_qn0_3, D_qn1_0, D_qn1_1, D_qn1_2, D_qn1_3, D_qn2_0, D_qn2_1, D_qn2_2, D_qn2_3, D_qn3_0, D_qn3_1, D_qn3_2, D_qn3_3)


def quat_integrate_jacobian_q(q, omega, dt):
    """Jacobian of quat_integrate with respect to q: J[i, j] = d out_i / d q_j, rows = q_next (4) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form extended off |q| = 1 as written (homogeneous of degree 0 in q). Derived from quat_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: |q| = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 4x4 matrix, row-major semantics, d(q_next) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_integrate_jacobian_q", (q, omega, dt,))


# ---------------------------------------------------------------- quat_integrate_jacobian_omega
def _quat_integrate_jacobian_omega(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    """Scalar body of quat_integrate_jacobian_omega: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat(phi0, phi1, phi2)
    J2phi_0_0, J2phi_0_1, J2phi_0_2, J2phi_1_0, J2phi_1_1, J2phi_1_2, J2phi_2_0, J2phi_2_1, J2phi_2_2, J2phi_3_0, J2phi_3_1, J2phi_3_2 = _rotvec_to_quat_jacobian(phi0, phi1, phi2)
    D_d0_0 = J2phi_0_0*dt
    D_d0_1 = J2phi_0_1*dt
    D_d0_2 = J2phi_0_2*dt
    D_d1_0 = J2phi_1_0*dt
    D_d1_1 = J2phi_1_1*dt
    D_d1_2 = J2phi_1_2*dt
    D_d2_0 = J2phi_2_0*dt
    D_d2_1 = J2phi_2_1*dt
    D_d2_2 = J2phi_2_2*dt
    D_d3_0 = J2phi_3_0*dt
    D_d3_1 = J2phi_3_1*dt
    D_d3_2 = J2phi_3_2*dt
    r0, r1, r2, r3 = _quat_multiply(q0, q1, q2, q3, d0, d1, d2, d3)
    J5q_0_0, J5q_0_1, J5q_0_2, J5q_0_3, J5q_1_0, J5q_1_1, J5q_1_2, J5q_1_3, J5q_2_0, J5q_2_1, J5q_2_2, J5q_2_3, J5q_3_0, J5q_3_1, J5q_3_2, J5q_3_3 = _quat_multiply_jacobian_q(q0, q1, q2, q3, d0, d1, d2, d3)
    D_r0_0 = D_d0_0*J5q_0_0 + D_d1_0*J5q_0_1 + D_d2_0*J5q_0_2 + D_d3_0*J5q_0_3
    D_r0_1 = D_d0_1*J5q_0_0 + D_d1_1*J5q_0_1 + D_d2_1*J5q_0_2 + D_d3_1*J5q_0_3
    D_r0_2 = D_d0_2*J5q_0_0 + D_d1_2*J5q_0_1 + D_d2_2*J5q_0_2 + D_d3_2*J5q_0_3
    D_r1_0 = D_d0_0*J5q_1_0 + D_d1_0*J5q_1_1 + D_d2_0*J5q_1_2 + D_d3_0*J5q_1_3
    D_r1_1 = D_d0_1*J5q_1_0 + D_d1_1*J5q_1_1 + D_d2_1*J5q_1_2 + D_d3_1*J5q_1_3
    D_r1_2 = D_d0_2*J5q_1_0 + D_d1_2*J5q_1_1 + D_d2_2*J5q_1_2 + D_d3_2*J5q_1_3
    D_r2_0 = D_d0_0*J5q_2_0 + D_d1_0*J5q_2_1 + D_d2_0*J5q_2_2 + D_d3_0*J5q_2_3
    D_r2_1 = D_d0_1*J5q_2_0 + D_d1_1*J5q_2_1 + D_d2_1*J5q_2_2 + D_d3_1*J5q_2_3
    D_r2_2 = D_d0_2*J5q_2_0 + D_d1_2*J5q_2_1 + D_d2_2*J5q_2_2 + D_d3_2*J5q_2_3
    D_r3_0 = D_d0_0*J5q_3_0 + D_d1_0*J5q_3_1 + D_d2_0*J5q_3_2 + D_d3_0*J5q_3_3
    D_r3_1 = D_d0_1*J5q_3_0 + D_d1_1*J5q_3_1 + D_d2_1*J5q_3_2 + D_d3_1*J5q_3_3
    D_r3_2 = D_d0_2*J5q_3_0 + D_d1_2*J5q_3_1 + D_d2_2*J5q_3_2 + D_d3_2*J5q_3_3
    J8q_0_0, J8q_0_1, J8q_0_2, J8q_0_3, J8q_1_0, J8q_1_1, J8q_1_2, J8q_1_3, J8q_2_0, J8q_2_1, J8q_2_2, J8q_2_3, J8q_3_0, J8q_3_1, J8q_3_2, J8q_3_3 = _quat_normalize_jacobian(r0, r1, r2, r3)
    D_qn0_0 = D_r0_0*J8q_0_0 + D_r1_0*J8q_0_1 + D_r2_0*J8q_0_2 + D_r3_0*J8q_0_3
    D_qn0_1 = D_r0_1*J8q_0_0 + D_r1_1*J8q_0_1 + D_r2_1*J8q_0_2 + D_r3_1*J8q_0_3
    D_qn0_2 = D_r0_2*J8q_0_0 + D_r1_2*J8q_0_1 + D_r2_2*J8q_0_2 + D_r3_2*J8q_0_3
    D_qn1_0 = D_r0_0*J8q_1_0 + D_r1_0*J8q_1_1 + D_r2_0*J8q_1_2 + D_r3_0*J8q_1_3
    D_qn1_1 = D_r0_1*J8q_1_0 + D_r1_1*J8q_1_1 + D_r2_1*J8q_1_2 + D_r3_1*J8q_1_3
    D_qn1_2 = D_r0_2*J8q_1_0 + D_r1_2*J8q_1_1 + D_r2_2*J8q_1_2 + D_r3_2*J8q_1_3
    D_qn2_0 = D_r0_0*J8q_2_0 + D_r1_0*J8q_2_1 + D_r2_0*J8q_2_2 + D_r3_0*J8q_2_3
    D_qn2_1 = D_r0_1*J8q_2_0 + D_r1_1*J8q_2_1 + D_r2_1*J8q_2_2 + D_r3_1*J8q_2_3
    D_qn2_2 = D_r0_2*J8q_2_0 + D_r1_2*J8q_2_1 + D_r2_2*J8q_2_2 + D_r3_2*J8q_2_3
    D_qn3_0 = D_r0_0*J8q_3_0 + D_r1_0*J8q_3_1 + D_r2_0*J8q_3_2 + D_r3_0*J8q_3_3
    D_qn3_1 = D_r0_1*J8q_3_0 + D_r1_1*J8q_3_1 + D_r2_1*J8q_3_2 + D_r3_1*J8q_3_3
    D_qn3_2 = D_r0_2*J8q_3_0 + D_r1_2*J8q_3_1 + D_r2_2*J8q_3_2 + D_r3_2*J8q_3_3
    return (D_qn0_0, D_qn0_1, D_qn0_2, D_qn1_0, D_qn1_1, D_qn1_2, D_qn2_0, D_qn2_1, D_qn2_2, D_qn3_0, D_qn3_1, D_qn3_2)


def quat_integrate_jacobian_omega(q, omega, dt):
    """Jacobian of quat_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows = q_next (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from quat_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: |q| = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 4x3 matrix, row-major semantics, d(q_next) / domega, row-major (4 outputs x 3 inputs).
    """
    return _run("quat_integrate_jacobian_omega", (q, omega, dt,))


# ---------------------------------------------------------------- quat_integrate_jacobian_dt
def _quat_integrate_jacobian_dt(q0, q1, q2, q3, omega0, omega1, omega2, dt):
    """Scalar body of quat_integrate_jacobian_dt: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    d0, d1, d2, d3 = _rotvec_to_quat(phi0, phi1, phi2)
    J2phi_0_0, J2phi_0_1, J2phi_0_2, J2phi_1_0, J2phi_1_1, J2phi_1_2, J2phi_2_0, J2phi_2_1, J2phi_2_2, J2phi_3_0, J2phi_3_1, J2phi_3_2 = _rotvec_to_quat_jacobian(phi0, phi1, phi2)
    D_d0_0 = J2phi_0_0*omega0 + J2phi_0_1*omega1 + J2phi_0_2*omega2
    D_d1_0 = J2phi_1_0*omega0 + J2phi_1_1*omega1 + J2phi_1_2*omega2
    D_d2_0 = J2phi_2_0*omega0 + J2phi_2_1*omega1 + J2phi_2_2*omega2
    D_d3_0 = J2phi_3_0*omega0 + J2phi_3_1*omega1 + J2phi_3_2*omega2
    r0, r1, r2, r3 = _quat_multiply(q0, q1, q2, q3, d0, d1, d2, d3)
    J5q_0_0, J5q_0_1, J5q_0_2, J5q_0_3, J5q_1_0, J5q_1_1, J5q_1_2, J5q_1_3, J5q_2_0, J5q_2_1, J5q_2_2, J5q_2_3, J5q_3_0, J5q_3_1, J5q_3_2, J5q_3_3 = _quat_multiply_jacobian_q(q0, q1, q2, q3, d0, d1, d2, d3)
    D_r0_0 = D_d0_0*J5q_0_0 + D_d1_0*J5q_0_1 + D_d2_0*J5q_0_2 + D_d3_0*J5q_0_3
    D_r1_0 = D_d0_0*J5q_1_0 + D_d1_0*J5q_1_1 + D_d2_0*J5q_1_2 + D_d3_0*J5q_1_3
    D_r2_0 = D_d0_0*J5q_2_0 + D_d1_0*J5q_2_1 + D_d2_0*J5q_2_2 + D_d3_0*J5q_2_3
    D_r3_0 = D_d0_0*J5q_3_0 + D_d1_0*J5q_3_1 + D_d2_0*J5q_3_2 + D_d3_0*J5q_3_3
    J8q_0_0, J8q_0_1, J8q_0_2, J8q_0_3, J8q_1_0, J8q_1_1, J8q_1_2, J8q_1_3, J8q_2_0, J8q_2_1, J8q_2_2, J8q_2_3, J8q_3_0, J8q_3_1, J8q_3_2, J8q_3_3 = _quat_normalize_jacobian(r0, r1, r2, r3)
    D_qn0_0 = D_r0_0*J8q_0_0 + D_r1_0*J8q_0_1 + D_r2_0*J8q_0_2 + D_r3_0*J8q_0_3
    D_qn1_0 = D_r0_0*J8q_1_0 + D_r1_0*J8q_1_1 + D_r2_0*J8q_1_2 + D_r3_0*J8q_1_3
    D_qn2_0 = D_r0_0*J8q_2_0 + D_r1_0*J8q_2_1 + D_r2_0*J8q_2_2 + D_r3_0*J8q_2_3
    D_qn3_0 = D_r0_0*J8q_3_0 + D_r1_0*J8q_3_1 + D_r2_0*J8q_3_2 + D_r3_0*J8q_3_3
    return (D_qn0_0, D_qn1_0, D_qn2_0, D_qn3_0)


def quat_integrate_jacobian_dt(q, omega, dt):
    """Jacobian of quat_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = q_next (4) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from quat_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s].
    Domain: |q| = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 4x1 column vector, d(q_next) / ddt, row-major (4 outputs x 1 inputs).
    """
    return _run("quat_integrate_jacobian_dt", (q, omega, dt,))


# ---------------------------------------------------------------- dcm_integrate_jacobian_R
def _dcm_integrate_jacobian_R(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    """Scalar body of dcm_integrate_jacobian_R: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    D0, D1, D2, D3, D4, D5, D6, D7, D8 = _rotvec_to_dcm(phi0, phi1, phi2)
    return (D0, D3, D6, 0, 0, 0, 0, 0, 0, D1, D4, D7, 0, 0, 0, 0, 0, 0, D2, D5, D8, 0, 0, 0, 0, 0, 0, 0, 0, 0, D0, D3, D6, 0, 0, 0, 0, 0, 0, D1, D4, D7, 0, 0, 0, 0, 0, 0, D2, D5, D8, 0, 0, 0, 0, 0, 0, 0, 0, 0, D0, D3, D6, 0, 0, 0, 0, 0, 0, D1, D4, D7, 0, 0, 0, 0, 0, 0, D2, D5, D8)


def dcm_integrate_jacobian_R(R, omega, dt):
    """Jacobian of dcm_integrate with respect to R: J[i, j] = d out_i / d R_j, rows = R_next (9) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: R orthonormal, det R = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 9x9 matrix, row-major semantics, d(R_next) / dR, row-major (9 outputs x 9 inputs).
    """
    return _run("dcm_integrate_jacobian_R", (R, omega, dt,))


# ---------------------------------------------------------------- dcm_integrate_jacobian_omega
def _dcm_integrate_jacobian_omega(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    """Scalar body of dcm_integrate_jacobian_omega: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    J2phi_0_0, J2phi_0_1, J2phi_0_2, J2phi_1_0, J2phi_1_1, J2phi_1_2, J2phi_2_0, J2phi_2_1, J2phi_2_2, J2phi_3_0, J2phi_3_1, J2phi_3_2, J2phi_4_0, J2phi_4_1, J2phi_4_2, J2phi_5_0, J2phi_5_1, J2phi_5_2, J2phi_6_0, J2phi_6_1, J2phi_6_2, J2phi_7_0, J2phi_7_1, J2phi_7_2, J2phi_8_0, J2phi_8_1, J2phi_8_2 = _rotvec_to_dcm_jacobian(phi0, phi1, phi2)
    D_D0_0 = J2phi_0_0*dt
    D_D0_1 = J2phi_0_1*dt
    D_D0_2 = J2phi_0_2*dt
    D_D1_0 = J2phi_1_0*dt
    D_D1_1 = J2phi_1_1*dt
    D_D1_2 = J2phi_1_2*dt
    D_D2_0 = J2phi_2_0*dt
    D_D2_1 = J2phi_2_1*dt
    D_D2_2 = J2phi_2_2*dt
    D_D3_0 = J2phi_3_0*dt
    D_D3_1 = J2phi_3_1*dt
    D_D3_2 = J2phi_3_2*dt
    D_D4_0 = J2phi_4_0*dt
    D_D4_1 = J2phi_4_1*dt
    D_D4_2 = J2phi_4_2*dt
    D_D5_0 = J2phi_5_0*dt
    D_D5_1 = J2phi_5_1*dt
    D_D5_2 = J2phi_5_2*dt
    D_D6_0 = J2phi_6_0*dt
    D_D6_1 = J2phi_6_1*dt
    D_D6_2 = J2phi_6_2*dt
    D_D7_0 = J2phi_7_0*dt
    D_D7_1 = J2phi_7_1*dt
    D_D7_2 = J2phi_7_2*dt
    D_D8_0 = J2phi_8_0*dt
    D_D8_1 = J2phi_8_1*dt
    D_D8_2 = J2phi_8_2*dt
    return (D_D0_0*R00 + D_D3_0*R01 + D_D6_0*R02, D_D0_1*R00 + D_D3_1*R01 + D_D6_1*R02, D_D0_2*R00 + D_D3_2*R01 + D_D6_2*R02, D_D1_0*R00 + D_D4_0*R01 + D_D7_0*R02, D_D1_1*R00 + D_D4_1*R01 + D_D7_1*R02, D_D1_2*R00 + D_D4_2*R01 + D_D7_2*R02, D_D2_0*R00 + D_D5_0*R01 + D_D8_0*R02, D_D2_1*R00 + D_D5_1*R01 + D_D8_1*R02, D_D2_2*R00 + D_D5_2*R01 + D_D8_2*R02, D_D0_0*R10 + D_D3_0*R11 + D_D6_0*R12, D_D0_1*R10 + D_D3_1*R11 + D_D6_1*R12, D_D0_2*R10 + D_D3_2*R11 + D_D6_2*R12, D_D1_0*R10 + D_D4_0*R11 + D_D7_0*R12, D_D1_1*R10 + D_D4_1*R11 + D_D7_1*R12, D_D1_2*R10 + D_D4_2*R11 + D_D7_2*R12, D_D2_0*R10 + D_D5_0*R11 + D_D8_0*R12, D_D2_1*R10 + D_D5_1*R11 + D_D8_1*R12, D_D2_2*R10 + D_D5_2*R11 + D_D8_2*R12, D_D0_0*R20 + D_D3_0*R21 + D_D6_0*R22, D_D0_1*R20 + D_D3_1*R21 + D_D6_1*R22, D_D0_2*R20 + D_D3_2*R21 + D_D6_2*R22, D_D1_0*R20 + D_D4_0*R21 + D_D7_0*R22, D_D1_1*R20 + D_D4_1*R21 + D_D7_1*R22, D_D1_2*R20 + D_D4_2*R21 + D_D7_2*R22, D_D2_0*R20 + D_D5_0*R21 + D_D8_0*R22, D_D2_1*R20 + D_D5_1*R21 + D_D8_1*R22, D_D2_2*R20 + D_D5_2*R21 + D_D8_2*R22)


def dcm_integrate_jacobian_omega(R, omega, dt):
    """Jacobian of dcm_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows = R_next (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from dcm_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: R orthonormal, det R = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R_next) / domega, row-major (9 outputs x 3 inputs).
    """
    return _run("dcm_integrate_jacobian_omega", (R, omega, dt,))


# ---------------------------------------------------------------- dcm_integrate_jacobian_dt
def _dcm_integrate_jacobian_dt(R00, R01, R02, R10, R11, R12, R20, R21, R22, omega0, omega1, omega2, dt):
    """Scalar body of dcm_integrate_jacobian_dt: row-major input entries -> row-major outputs."""
    phi0 = dt*omega0
    phi1 = dt*omega1
    phi2 = dt*omega2
    J2phi_0_0, J2phi_0_1, J2phi_0_2, J2phi_1_0, J2phi_1_1, J2phi_1_2, J2phi_2_0, J2phi_2_1, J2phi_2_2, J2phi_3_0, J2phi_3_1, J2phi_3_2, J2phi_4_0, J2phi_4_1, J2phi_4_2, J2phi_5_0, J2phi_5_1, J2phi_5_2, J2phi_6_0, J2phi_6_1, J2phi_6_2, J2phi_7_0, J2phi_7_1, J2phi_7_2, J2phi_8_0, J2phi_8_1, J2phi_8_2 = _rotvec_to_dcm_jacobian(phi0, phi1, phi2)
    D_D0_0 = J2phi_0_0*omega0 + J2phi_0_1*omega1 + J2phi_0_2*omega2
    D_D1_0 = J2phi_1_0*omega0 + J2phi_1_1*omega1 + J2phi_1_2*omega2
    D_D2_0 = J2phi_2_0*omega0 + J2phi_2_1*omega1 + J2phi_2_2*omega2
    D_D3_0 = J2phi_3_0*omega0 + J2phi_3_1*omega1 + J2phi_3_2*omega2
    D_D4_0 = J2phi_4_0*omega0 + J2phi_4_1*omega1 + J2phi_4_2*omega2
    D_D5_0 = J2phi_5_0*omega0 + J2phi_5_1*omega1 + J2phi_5_2*omega2
    D_D6_0 = J2phi_6_0*omega0 + J2phi_6_1*omega1 + J2phi_6_2*omega2
    D_D7_0 = J2phi_7_0*omega0 + J2phi_7_1*omega1 + J2phi_7_2*omega2
    D_D8_0 = J2phi_8_0*omega0 + J2phi_8_1*omega1 + J2phi_8_2*omega2
    return (D_D0_0*R00 + D_D3_0*R01 + D_D6_0*R02, D_D1_0*R00 + D_D4_0*R01 + D_D7_0*R02, D_D2_0*R00 + D_D5_0*R01 + D_D8_0*R02, D_D0_0*R10 + D_D3_0*R11 + D_D6_0*R12, D_D1_0*R10 + D_D4_0*R11 + D_D7_0*R12, D_D2_0*R10 + D_D5_0*R11 + D_D8_0*R12, D_D0_0*R20 + D_D3_0*R21 + D_D6_0*R22, D_D1_0*R20 + D_D4_0*R21 + D_D7_0*R22, D_D2_0*R20 + D_D5_0*R21 + D_D8_0*R22)


def dcm_integrate_jacobian_dt(R, omega, dt):
    """Jacobian of dcm_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = R_next (9) flattened row-major, columns = dt flattened row-major; d/ddt. Derived from dcm_integrate's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: R orthonormal, det R = 1, all finite omega, dt.  Seed equation: 25 (extension: exact, not first order).

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.
        dt: 1x1 scalar, time step [s].

    Returns:
        J: 9x1 column vector, d(R_next) / ddt, row-major (9 outputs x 1 inputs).
    """
    return _run("dcm_integrate_jacobian_dt", (R, omega, dt,))


# ---------------------------------------------------------------- euler_xyz_rates_to_omega_jacobian_angles
def _euler_xyz_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyz_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, -s3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*rates1 - D_s3_2*zt4, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, D_s2_1*rates0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xyz_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_xyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xyz_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_xyz_rates_to_omega_jacobian_rates
def _euler_xyz_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyz_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, -c2*s3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, s2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xyz_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_xyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xyz_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xyz_rates_jacobian_angles
def _omega_to_euler_xyz_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyz_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt9 = omega1*s3
    zt4 = dj_safe0_0**(-2)
    zt10 = zt4*zt9
    zt5 = c3*omega0
    zt6 = zt4*zt5
    zt7 = 1/dj_safe0_0
    zt11 = D_s3_2*omega1*zt7
    zt8 = D_c3_2*omega0*zt7
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(zt10 - zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, -zt11 + zt8, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega1 + D_s3_2*omega0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt10 + s2*zt6) + D_s2_1*(-zt5*zt7 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt11 - s2*zt8, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xyz_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_xyz_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xyz_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_xyz_rates_jacobian_omega
def _omega_to_euler_xyz_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyz_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, -zt2, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, s3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, -s2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, s2*zt2, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xyz_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_xyz_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xyz_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_xzy_rates_to_omega_jacobian_angles
def _euler_xzy_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzy_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, -D_s2_1*rates0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xzy_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_xzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xzy_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_xzy_rates_to_omega_jacobian_rates
def _euler_xzy_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzy_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, -s2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c2*s3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xzy_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_xzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xzy_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xzy_rates_jacobian_angles
def _omega_to_euler_xzy_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzy_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega0
    zt6 = zt4*zt5
    zt7 = omega2*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega0*zt9
    zt11 = D_s3_2*omega2*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega2 - D_s3_2*omega0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt10 + s2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xzy_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_xzy_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xzy_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_xzy_rates_jacobian_omega
def _omega_to_euler_xzy_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzy_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, c3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, s2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xzy_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_xzy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xzy_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_yxz_rates_to_omega_jacobian_angles
def _euler_yxz_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxz_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, -D_s2_1*rates0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yxz_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_yxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yxz_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_yxz_rates_to_omega_jacobian_rates
def _euler_yxz_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxz_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c2*s3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, -s2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yxz_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_yxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yxz_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yxz_rates_jacobian_angles
def _omega_to_euler_yxz_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxz_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega1
    zt6 = zt4*zt5
    zt7 = omega0*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega1*zt9
    zt11 = D_s3_2*omega0*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega0 - D_s3_2*omega1, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt10 + s2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yxz_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_yxz_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yxz_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_yxz_rates_jacobian_omega
def _omega_to_euler_yxz_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxz_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, s2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, s2*zt2, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yxz_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_yxz_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yxz_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_yzx_rates_to_omega_jacobian_angles
def _euler_yzx_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzx_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, D_s2_1*rates0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, -s3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*rates1 - D_s3_2*zt4, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yzx_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_yzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yzx_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_yzx_rates_to_omega_jacobian_rates
def _euler_yzx_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzx_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, s2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, -c2*s3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yzx_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_yzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yzx_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yzx_rates_jacobian_angles
def _omega_to_euler_yzx_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzx_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt9 = omega2*s3
    zt4 = dj_safe0_0**(-2)
    zt10 = zt4*zt9
    zt5 = c3*omega1
    zt6 = zt4*zt5
    zt7 = 1/dj_safe0_0
    zt11 = D_s3_2*omega2*zt7
    zt8 = D_c3_2*omega1*zt7
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(zt10 - zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, -zt11 + zt8, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega2 + D_s3_2*omega1, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt10 + s2*zt6) + D_s2_1*(-zt5*zt7 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt11 - s2*zt8, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yzx_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_yzx_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yzx_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_yzx_rates_jacobian_omega
def _omega_to_euler_yzx_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzx_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, -zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, c3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, -s2*zt1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yzx_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_yzx_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yzx_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_zxy_rates_to_omega_jacobian_angles
def _euler_zxy_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxy_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, -s3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*rates1 - D_s3_2*zt4, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, D_s2_1*rates0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zxy_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_zxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zxy_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_zxy_rates_to_omega_jacobian_rates
def _euler_zxy_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxy_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, -c2*s3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, s2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zxy_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_zxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zxy_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zxy_rates_jacobian_angles
def _omega_to_euler_zxy_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxy_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt9 = omega0*s3
    zt4 = dj_safe0_0**(-2)
    zt10 = zt4*zt9
    zt5 = c3*omega2
    zt6 = zt4*zt5
    zt7 = 1/dj_safe0_0
    zt11 = D_s3_2*omega0*zt7
    zt8 = D_c3_2*omega2*zt7
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(zt10 - zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, -zt11 + zt8, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega0 + D_s3_2*omega2, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt10 + s2*zt6) + D_s2_1*(-zt5*zt7 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt11 - s2*zt8, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zxy_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_zxy_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zxy_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_zxy_rates_jacobian_omega
def _omega_to_euler_zxy_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxy_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, -zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, s3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, s2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -s2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zxy_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_zxy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zxy_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_zyx_rates_to_omega_jacobian_angles
def _euler_zyx_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyx_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    c2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -ca.sin(angles1)
    D_s2_1 = zt0
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_c2_1*rates0
    zt4 = c2*rates0
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, -D_s2_1*rates0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zyx_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_zyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zyx_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_zyx_rates_to_omega_jacobian_rates
def _euler_zyx_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyx_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, -s2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c2*s3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c2*c3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zyx_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_zyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zyx_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zyx_rates_jacobian_angles
def _omega_to_euler_zyx_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyx_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega2
    zt6 = zt4*zt5
    zt7 = omega1*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega2*zt9
    zt11 = D_s3_2*omega1*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_c2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega1 - D_s3_2*omega2, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt10 + s2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zyx_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_zyx_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zyx_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_zyx_rates_jacobian_omega
def _omega_to_euler_zyx_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyx_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = c2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, s2*zt1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, s2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zyx_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_zyx_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zyx_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_xyx_rates_to_omega_jacobian_angles
def _euler_xyx_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyx_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xyx_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_xyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xyx_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_xyx_rates_to_omega_jacobian_rates
def _euler_xyx_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xyx_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c3*s2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xyx_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_xyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xyx_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xyx_rates_jacobian_angles
def _omega_to_euler_xyx_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyx_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega2
    zt6 = zt4*zt5
    zt7 = omega1*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega2*zt9
    zt11 = D_s3_2*omega1*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega1 - D_s3_2*omega2, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt10 - c2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xyx_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_xyx_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xyx_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_xyx_rates_jacobian_omega
def _omega_to_euler_xyx_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xyx_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, -c2*zt1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xyx_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_xyx_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xyx_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_xzx_rates_to_omega_jacobian_angles
def _euler_xzx_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzx_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, -c3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, -D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xzx_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_xzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xzx_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_xzx_rates_to_omega_jacobian_rates
def _euler_xzx_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_xzx_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, -c3*s2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_xzx_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_xzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_xzx_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_xzx_rates_jacobian_angles
def _omega_to_euler_xzx_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzx_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt10 = omega2*s3
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega1
    zt6 = zt4*zt5
    zt7 = zt10
    zt8 = 1/dj_safe0_0
    zt11 = D_s3_2*omega2*zt8
    zt9 = D_c3_2*omega1*zt8
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt4*zt7 + zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt11 - zt9, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega2 + D_s3_2*omega1, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt11 + c2*zt9, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xzx_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_xzx_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xzx_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_xzx_rates_jacobian_omega
def _omega_to_euler_xzx_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_xzx_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, -zt1, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, c3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, c2*zt1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_xzx_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_xzx_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_xzx_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_yxy_rates_to_omega_jacobian_angles
def _euler_yxy_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxy_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, -c3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, -D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yxy_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_yxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yxy_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_yxy_rates_to_omega_jacobian_rates
def _euler_yxy_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yxy_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, -c3*s2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yxy_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_yxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yxy_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yxy_rates_jacobian_angles
def _omega_to_euler_yxy_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxy_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt10 = omega0*s3
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega2
    zt6 = zt4*zt5
    zt7 = zt10
    zt8 = 1/dj_safe0_0
    zt11 = D_s3_2*omega0*zt8
    zt9 = D_c3_2*omega2*zt8
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt4*zt7 + zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt11 - zt9, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega0 + D_s3_2*omega2, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt11 + c2*zt9, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yxy_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_yxy_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yxy_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_yxy_rates_jacobian_omega
def _omega_to_euler_yxy_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yxy_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, -zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, s3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, -c2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, c2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yxy_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_yxy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yxy_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_yzy_rates_to_omega_jacobian_angles
def _euler_yzy_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzy_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yzy_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_yzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yzy_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_yzy_rates_to_omega_jacobian_rates
def _euler_yzy_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_yzy_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, c3*s2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_yzy_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_yzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_yzy_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_yzy_rates_jacobian_angles
def _omega_to_euler_yzy_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzy_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega0
    zt6 = zt4*zt5
    zt7 = omega2*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega0*zt9
    zt11 = D_s3_2*omega2*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega2 - D_s3_2*omega0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt10 - c2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yzy_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_yzy_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yzy_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_yzy_rates_jacobian_omega
def _omega_to_euler_yzy_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_yzy_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, c3, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, -c2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, 1, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt2, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_yzy_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_yzy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_yzy_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_zxz_rates_to_omega_jacobian_angles
def _euler_zxz_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxz_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*zt4 - D_s3_2*rates1, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zxz_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_zxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zxz_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_zxz_rates_to_omega_jacobian_rates
def _euler_zxz_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zxz_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, c3*s2, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zxz_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_zxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zxz_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zxz_rates_jacobian_angles
def _omega_to_euler_zxz_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxz_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega1
    zt6 = zt4*zt5
    zt7 = omega0*s3
    zt8 = zt4*zt7
    zt9 = 1/dj_safe0_0
    zt10 = D_c3_2*omega1*zt9
    zt11 = D_s3_2*omega0*zt9
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt6 - zt8), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt10 + zt11, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega0 - D_s3_2*omega1, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt10 - c2*zt11, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zxz_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_zxz_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zxz_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_zxz_rates_jacobian_omega
def _omega_to_euler_zxz_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zxz_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = s3*zt0
    zt2 = c3*zt0
    D_r1_0 = ca.if_else(cond0_0, zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, -s3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, -c2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, -c2*zt2, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zxz_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_zxz_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zxz_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- euler_zyz_rates_to_omega_jacobian_angles
def _euler_zyz_rates_to_omega_jacobian_angles(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyz_rates_to_omega_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.sin(angles1)
    zt1 = ca.cos(angles2)
    zt2 = ca.sin(angles2)
    s2 = zt0
    c3 = zt1
    s3 = zt2
    D_c2_1 = -zt0
    D_s2_1 = ca.cos(angles1)
    D_c3_2 = -zt2
    D_s3_2 = zt1
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    zt3 = D_s2_1*rates0
    zt4 = rates0*s2
    D_w0_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, -c3*zt3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, -D_c3_2*zt4 + D_s3_2*rates1, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, s3*zt3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, D_c3_2*rates1 + D_s3_2*zt4, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, D_c2_1*rates0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 0, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zyz_rates_to_omega_jacobian_angles(angles, rates):
    """Jacobian of euler_zyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j, rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zyz_rates_to_omega_jacobian_angles", (angles, rates,))


# ---------------------------------------------------------------- euler_zyz_rates_to_omega_jacobian_rates
def _euler_zyz_rates_to_omega_jacobian_rates(angles0, angles1, angles2, rates0, rates1, rates2):
    """Scalar body of euler_zyz_rates_to_omega_jacobian_rates: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    # select D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2: first angle finite | non-finite first angle: NaN
    cond0_0 = (ca.fabs(angles0) <= _FINITE_F64)  # first angle finite
    D_w0_0 = ca.if_else(cond0_0, -c3*s2, float("nan"))
    D_w0_1 = ca.if_else(cond0_0, s3, float("nan"))
    D_w0_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w1_0 = ca.if_else(cond0_0, s2*s3, float("nan"))
    D_w1_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_w1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_0 = ca.if_else(cond0_0, c2, float("nan"))
    D_w2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_w2_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_w0_0, D_w0_1, D_w0_2, D_w1_0, D_w1_1, D_w1_2, D_w2_0, D_w2_1, D_w2_2)


def euler_zyz_rates_to_omega_jacobian_rates(angles, rates):
    """Jacobian of euler_zyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j, rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3. Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rates.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        rates: 3x1 column vector, Euler angle rates in sequence order [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drates, row-major (3 outputs x 3 inputs).
    """
    return _run("euler_zyz_rates_to_omega_jacobian_rates", (angles, rates,))


# ---------------------------------------------------------------- omega_to_euler_zyz_rates_jacobian_angles
def _omega_to_euler_zyz_rates_jacobian_angles(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyz_rates_jacobian_angles: row-major input entries -> row-major outputs."""
    zt0 = ca.cos(angles1)
    zt1 = ca.sin(angles1)
    zt2 = ca.cos(angles2)
    zt3 = ca.sin(angles2)
    c2 = zt0
    s2 = zt1
    c3 = zt2
    s3 = zt3
    D_c2_1 = -zt1
    D_s2_1 = zt0
    D_c3_2 = -zt3
    D_s3_2 = zt2
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt10 = omega1*s3
    zt4 = dj_safe0_0**(-2)
    zt5 = c3*omega0
    zt6 = zt4*zt5
    zt7 = zt10
    zt8 = 1/dj_safe0_0
    zt11 = D_s3_2*omega1*zt8
    zt9 = D_c3_2*omega0*zt8
    D_r1_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, D_s2_1*(-zt4*zt7 + zt6), float("nan"))
    D_r1_2 = ca.if_else(cond0_0, zt11 - zt9, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, D_c3_2*omega1 + D_s3_2*omega0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6), float("nan"))
    D_r3_2 = ca.if_else(cond0_0, -c2*zt11 + c2*zt9, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zyz_rates_jacobian_angles(angles, omega):
    """Jacobian of omega_to_euler_zyz_rates with respect to angles: J[i, j] = d out_i / d angles_j, rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / dangles, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zyz_rates_jacobian_angles", (angles, omega,))


# ---------------------------------------------------------------- omega_to_euler_zyz_rates_jacobian_omega
def _omega_to_euler_zyz_rates_jacobian_omega(angles0, angles1, angles2, omega0, omega1, omega2):
    """Scalar body of omega_to_euler_zyz_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    c2 = ca.cos(angles1)
    s2 = ca.sin(angles1)
    c3 = ca.cos(angles2)
    s3 = ca.sin(angles2)
    dj = s2
    # select D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2: regular | gimbal lock (or non-finite input): NaN
    cond0_0 = ca.logic_and((ca.fabs(angles0) <= _FINITE_F64), (ca.fabs(dj) > _RATE_LOCK_F64))  # regular
    dj_safe0_0 = ca.if_else(cond0_0, dj, 1)
    zt0 = 1/dj_safe0_0
    zt1 = c3*zt0
    zt2 = s3*zt0
    D_r1_0 = ca.if_else(cond0_0, -zt1, float("nan"))
    D_r1_1 = ca.if_else(cond0_0, zt2, float("nan"))
    D_r1_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r2_0 = ca.if_else(cond0_0, s3, float("nan"))
    D_r2_1 = ca.if_else(cond0_0, c3, float("nan"))
    D_r2_2 = ca.if_else(cond0_0, 0, float("nan"))
    D_r3_0 = ca.if_else(cond0_0, c2*zt1, float("nan"))
    D_r3_1 = ca.if_else(cond0_0, -c2*zt2, float("nan"))
    D_r3_2 = ca.if_else(cond0_0, 1, float("nan"))
    return (D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def omega_to_euler_zyz_rates_jacobian_omega(angles, omega):
    """Jacobian of omega_to_euler_zyz_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: - (IV extension).

    Args:
        angles: 3x1 column vector, Euler angles in sequence order [rad].
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_euler_zyz_rates_jacobian_omega", (angles, omega,))


# ---------------------------------------------------------------- rpy_rates_to_omega_jacobian_rpy
def _rpy_rates_to_omega_jacobian_rpy(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    """Scalar body of rpy_rates_to_omega_jacobian_rpy: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2 = _euler_zyx_rates_to_omega_jacobian_angles(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (J1angles_0_2, J1angles_0_1, J1angles_0_0, J1angles_1_2, J1angles_1_1, J1angles_1_0, J1angles_2_2, J1angles_2_1, J1angles_2_0)


def rpy_rates_to_omega_jacobian_rpy(rpy, rpy_rates):
    """Jacobian of rpy_rates_to_omega with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = omega (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from rpy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rpy_rates.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        rpy_rates: 3x1 column vector, [roll rate, pitch rate, yaw rate] [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drpy, row-major (3 outputs x 3 inputs).
    """
    return _run("rpy_rates_to_omega_jacobian_rpy", (rpy, rpy_rates,))


# ---------------------------------------------------------------- rpy_rates_to_omega_jacobian_rpy_rates
def _rpy_rates_to_omega_jacobian_rpy_rates(rpy0, rpy1, rpy2, rpy_rates0, rpy_rates1, rpy_rates2):
    """Scalar body of rpy_rates_to_omega_jacobian_rpy_rates: row-major input entries -> row-major outputs."""
    J1rates_0_0, J1rates_0_1, J1rates_0_2, J1rates_1_0, J1rates_1_1, J1rates_1_2, J1rates_2_0, J1rates_2_1, J1rates_2_2 = _euler_zyx_rates_to_omega_jacobian_rates(rpy2, rpy1, rpy0, rpy_rates2, rpy_rates1, rpy_rates0)
    return (J1rates_0_2, J1rates_0_1, J1rates_0_0, J1rates_1_2, J1rates_1_1, J1rates_1_0, J1rates_2_2, J1rates_2_1, J1rates_2_0)


def rpy_rates_to_omega_jacobian_rpy_rates(rpy, rpy_rates):
    """Jacobian of rpy_rates_to_omega with respect to rpy_rates: J[i, j] = d out_i / d rpy_rates_j, rows = omega (3) flattened row-major, columns = rpy_rates flattened row-major; d/drpy_rates in R^3. Derived from rpy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all rpy_rates.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        rpy_rates: 3x1 column vector, [roll rate, pitch rate, yaw rate] [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / drpy_rates, row-major (3 outputs x 3 inputs).
    """
    return _run("rpy_rates_to_omega_jacobian_rpy_rates", (rpy, rpy_rates,))


# ---------------------------------------------------------------- omega_to_rpy_rates_jacobian_rpy
def _omega_to_rpy_rates_jacobian_rpy(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    """Scalar body of omega_to_rpy_rates_jacobian_rpy: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2 = _omega_to_euler_zyx_rates_jacobian_angles(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (J1angles_2_2, J1angles_2_1, J1angles_2_0, J1angles_1_2, J1angles_1_1, J1angles_1_0, J1angles_0_2, J1angles_0_1, J1angles_0_0)


def omega_to_rpy_rates_jacobian_rpy(rpy, omega):
    """Jacobian of omega_to_rpy_rates with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = rpy_rates (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rpy_rates) / drpy, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_rpy_rates_jacobian_rpy", (rpy, omega,))


# ---------------------------------------------------------------- omega_to_rpy_rates_jacobian_omega
def _omega_to_rpy_rates_jacobian_omega(rpy0, rpy1, rpy2, omega0, omega1, omega2):
    """Scalar body of omega_to_rpy_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    J1omega_0_0, J1omega_0_1, J1omega_0_2, J1omega_1_0, J1omega_1_1, J1omega_1_2, J1omega_2_0, J1omega_2_1, J1omega_2_2 = _omega_to_euler_zyx_rates_jacobian_omega(rpy2, rpy1, rpy0, omega0, omega1, omega2)
    return (J1omega_2_0, J1omega_2_1, J1omega_2_2, J1omega_1_0, J1omega_1_1, J1omega_1_2, J1omega_0_0, J1omega_0_1, J1omega_0_2)


def omega_to_rpy_rates_jacobian_omega(rpy, omega):
    """Jacobian of omega_to_rpy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = rpy_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: -.

    Args:
        rpy: 3x1 column vector, [roll, pitch, yaw] [rad], R = Rz(yaw) Ry(pitch) Rx(roll).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(rpy_rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_rpy_rates_jacobian_omega", (rpy, omega,))


# ---------------------------------------------------------------- att_rates_to_omega_jacobian_att
def _att_rates_to_omega_jacobian_att(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    """Scalar body of att_rates_to_omega_jacobian_att: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2 = _euler_zxy_rates_to_omega_jacobian_angles(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (J1angles_0_1, J1angles_0_2, J1angles_0_0, J1angles_1_1, J1angles_1_2, J1angles_1_0, J1angles_2_1, J1angles_2_2, J1angles_2_0)


def att_rates_to_omega_jacobian_att(att, att_rates):
    """Jacobian of att_rates_to_omega with respect to att: J[i, j] = d out_i / d att_j, rows = omega (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from att_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all att_rates.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        att_rates: 3x1 column vector, [pitch rate, roll rate, yaw rate] [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / datt, row-major (3 outputs x 3 inputs).
    """
    return _run("att_rates_to_omega_jacobian_att", (att, att_rates,))


# ---------------------------------------------------------------- att_rates_to_omega_jacobian_att_rates
def _att_rates_to_omega_jacobian_att_rates(att0, att1, att2, att_rates0, att_rates1, att_rates2):
    """Scalar body of att_rates_to_omega_jacobian_att_rates: row-major input entries -> row-major outputs."""
    J1rates_0_0, J1rates_0_1, J1rates_0_2, J1rates_1_0, J1rates_1_1, J1rates_1_2, J1rates_2_0, J1rates_2_1, J1rates_2_2 = _euler_zxy_rates_to_omega_jacobian_rates(att2, att0, att1, att_rates2, att_rates0, att_rates1)
    return (J1rates_0_1, J1rates_0_2, J1rates_0_0, J1rates_1_1, J1rates_1_2, J1rates_1_0, J1rates_2_1, J1rates_2_2, J1rates_2_0)


def att_rates_to_omega_jacobian_att_rates(att, att_rates):
    """Jacobian of att_rates_to_omega with respect to att_rates: J[i, j] = d out_i / d att_rates_j, rows = omega (3) flattened row-major, columns = att_rates flattened row-major; d/datt_rates in R^3. Derived from att_rates_to_omega's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all att_rates.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        att_rates: 3x1 column vector, [pitch rate, roll rate, yaw rate] [rad/s].

    Returns:
        J: 3x3 matrix, row-major semantics, d(omega) / datt_rates, row-major (3 outputs x 3 inputs).
    """
    return _run("att_rates_to_omega_jacobian_att_rates", (att, att_rates,))


# ---------------------------------------------------------------- omega_to_att_rates_jacobian_att
def _omega_to_att_rates_jacobian_att(att0, att1, att2, omega0, omega1, omega2):
    """Scalar body of omega_to_att_rates_jacobian_att: row-major input entries -> row-major outputs."""
    J1angles_0_0, J1angles_0_1, J1angles_0_2, J1angles_1_0, J1angles_1_1, J1angles_1_2, J1angles_2_0, J1angles_2_1, J1angles_2_2 = _omega_to_euler_zxy_rates_jacobian_angles(att2, att0, att1, omega0, omega1, omega2)
    return (J1angles_1_1, J1angles_1_2, J1angles_1_0, J1angles_2_1, J1angles_2_2, J1angles_2_0, J1angles_0_1, J1angles_0_2, J1angles_0_0)


def omega_to_att_rates_jacobian_att(att, omega):
    """Jacobian of omega_to_att_rates with respect to att: J[i, j] = d out_i / d att_j, rows = att_rates (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from omega_to_att_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(att_rates) / datt, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_att_rates_jacobian_att", (att, omega,))


# ---------------------------------------------------------------- omega_to_att_rates_jacobian_omega
def _omega_to_att_rates_jacobian_omega(att0, att1, att2, omega0, omega1, omega2):
    """Scalar body of omega_to_att_rates_jacobian_omega: row-major input entries -> row-major outputs."""
    J1omega_0_0, J1omega_0_1, J1omega_0_2, J1omega_1_0, J1omega_1_1, J1omega_1_2, J1omega_2_0, J1omega_2_1, J1omega_2_2 = _omega_to_euler_zxy_rates_jacobian_omega(att2, att0, att1, omega0, omega1, omega2)
    return (J1omega_1_0, J1omega_1_1, J1omega_1_2, J1omega_2_0, J1omega_2_1, J1omega_2_2, J1omega_0_0, J1omega_0_1, J1omega_0_2)


def omega_to_att_rates_jacobian_omega(att, omega):
    """Jacobian of omega_to_att_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows = att_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from omega_to_att_rates's steps (same branches; Taylor arms with their own derived series). NaN at gimbal lock (the derivative does not exist there).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s].
    Domain: all angles, all omega.  Seed equation: 35 (extension).

    Args:
        att: 3x1 column vector, [pitch theta, roll gamma, yaw psi] [rad], R = Rz(psi) Rx(theta) Ry(gamma).
        omega: 3x1 column vector, body angular velocity [rad/s], body frame.

    Returns:
        J: 3x3 matrix, row-major semantics, d(att_rates) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("omega_to_att_rates_jacobian_omega", (att, omega,))


# ---------------------------------------------------------------- rotvec_derivative_jacobian_phi
def _rotvec_derivative_jacobian_phi(phi0, phi1, phi2, omega0, omega1, omega2):
    """Scalar body of rotvec_derivative_jacobian_phi: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    cx = -omega1*phi2 + omega2*phi1
    cy = omega0*phi2 - omega2*phi0
    cz = -omega0*phi1 + omega1*phi0
    D_t2_0 = 2*phi0
    D_t2_1 = 2*phi1
    D_t2_2 = 2*phi2
    D_cx_2 = -omega1
    D_cy_0 = -omega2
    D_cz_1 = -omega0
    # select dc: Taylor | closed form
    cond0_0 = (t2 < _BORTZ_SMALL_F64)  # Taylor
    taken0_1 = ca.logic_not(cond0_0)  # closed form
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    zt0 = ca.sqrt(t2_safe0_1)/2
    dc = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3392780147*t2/37893265687455865519472640000000 + 657931/186134520519971831808000000) + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, (-zt0/ca.tan(zt0) + 1)/t2_safe0_1)
    # select D_dc_0, D_dc_1, D_dc_2: Taylor | closed form
    cond1_0 = (t2 < _BORTZ_SMALL_F64)  # Taylor
    zt1 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(26315271553053477373*t2/41995639578935912797200580052741259264000000000 + 151628697551/6512488214108914871638645800960000000) + 7709321041217/8946448455745580025685412413440000000) + 1723168255201/54270735117574290596988715008000000) + 3392780147/2914866591342758886113280000000) + 657931/15511210043330985984000000) + 236364091/153984012430158515404800000) + 77683/1410110003939180544000) + 174611/89206406966476800000) + 43867/638636777146368000) + 3617/1524374691840000) + 1/12454041600) + 691/261534873600) + 1/11975040) + 1/403200) + 1/15120) + 1/720
    taken1_1 = ca.logic_not(cond1_0)  # closed form
    t2_safe1_1 = ca.if_else(taken1_1, t2, 1)
    zt2 = ca.sqrt(t2_safe1_1)
    zt3 = zt2/2
    zt4 = ca.tan(zt3)
    zt5 = 1/zt4
    zt6 = zt4**2
    zt7 = ((zt6 + 1)/(8*zt6) - zt5/(4*zt2))/t2_safe1_1 - (-zt3*zt5 + 1)/t2_safe1_1**2
    D_dc_0 = ca.if_else(cond1_0, D_t2_0*zt1, D_t2_0*zt7)
    D_dc_1 = ca.if_else(cond1_0, D_t2_1*zt1, D_t2_1*zt7)
    D_dc_2 = ca.if_else(cond1_0, D_t2_2*zt1, D_t2_2*zt7)
    zt8 = dc*phi1
    zt9 = dc*phi2
    zt10 = -cy*phi2 + cz*phi1
    zt11 = cz*dc
    zt12 = cy*dc
    zt13 = dc*phi0
    zt14 = cx*phi2 - cz*phi0
    zt15 = cx*dc
    zt16 = -cx*phi1 + cy*phi0
    return (-D_cy_0*zt9 + D_dc_0*zt10 + omega1*zt8, D_cz_1*zt8 + D_dc_1*zt10 + omega2/2 + zt11, D_cx_2/2 + D_dc_2*zt10 - omega0*zt9 - zt12, D_cy_0/2 + D_dc_0*zt14 - omega1*zt13 - zt11, -D_cz_1*zt13 + D_dc_1*zt14 + omega2*zt9, D_cx_2*zt9 + D_dc_2*zt14 + omega0/2 + zt15, D_cy_0*zt13 + D_dc_0*zt16 + omega1/2 + zt12, D_cz_1/2 + D_dc_1*zt16 - omega2*zt8 - zt15, -D_cx_2*zt8 + D_dc_2*zt16 + omega0*zt13)


def rotvec_derivative_jacobian_phi(phi, omega):
    """Jacobian of rotvec_derivative with respect to phi: J[i, j] = d out_i / d phi_j, rows = phi_dot (3) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi with |phi| < 2 pi, all omega.  Seed equation: - (extends 25).

    Args:
        phi: 3x1 column vector, rotation vector theta*axis, |phi| < 2 pi.
        omega: 3x1 column vector, body angular rate [rad/s] (R^T dR/dt = [omega]x).

    Returns:
        J: 3x3 matrix, row-major semantics, d(phi_dot) / dphi, row-major (3 outputs x 3 inputs).
    """
    return _run("rotvec_derivative_jacobian_phi", (phi, omega,))


# ---------------------------------------------------------------- rotvec_derivative_jacobian_omega
def _rotvec_derivative_jacobian_omega(phi0, phi1, phi2, omega0, omega1, omega2):
    """Scalar body of rotvec_derivative_jacobian_omega: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    D_cx_1 = -phi2
    D_cy_2 = -phi0
    D_cz_0 = -phi1
    # select dc: Taylor | closed form
    cond0_0 = (t2 < _BORTZ_SMALL_F64)  # Taylor
    taken0_1 = ca.logic_not(cond0_0)  # closed form
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    zt0 = ca.sqrt(t2_safe0_1)/2
    dc = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3392780147*t2/37893265687455865519472640000000 + 657931/186134520519971831808000000) + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, (-zt0/ca.tan(zt0) + 1)/t2_safe0_1)
    zt1 = dc*phi1
    zt2 = dc*phi2
    zt3 = dc*phi0
    return (D_cz_0*zt1 - dc*phi2**2 + 1, D_cx_1/2 + phi0*zt1, -D_cy_2*zt2 + phi1/2, -D_cz_0*zt3 + phi2/2, D_cx_1*zt2 - dc*phi0**2 + 1, D_cy_2/2 + phi2*zt1, D_cz_0/2 + phi0*zt2, -D_cx_1*zt1 + phi0/2, D_cy_2*zt3 - dc*phi1**2 + 1)


def rotvec_derivative_jacobian_omega(phi, omega):
    """Jacobian of rotvec_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = phi_dot (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite phi with |phi| < 2 pi, all omega.  Seed equation: - (extends 25).

    Args:
        phi: 3x1 column vector, rotation vector theta*axis, |phi| < 2 pi.
        omega: 3x1 column vector, body angular rate [rad/s] (R^T dR/dt = [omega]x).

    Returns:
        J: 3x3 matrix, row-major semantics, d(phi_dot) / domega, row-major (3 outputs x 3 inputs).
    """
    return _run("rotvec_derivative_jacobian_omega", (phi, omega,))


# ---------------------------------------------------------------- coning_rotvec_n1_jacobian
def _coning_rotvec_n1_jacobian(dtheta00, dtheta01, dtheta02):
    """Scalar body of coning_rotvec_n1_jacobian: row-major input entries -> row-major outputs."""
    return (1, 0, 0, 0, 1, 0, 0, 0, 1)


def coning_rotvec_n1_jacobian(dtheta):
    """Jacobian of coning_rotvec_n1 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from coning_rotvec_n1's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 1x3 matrix, row-major semantics, 1 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x3 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 3 inputs).
    """
    return _run("coning_rotvec_n1_jacobian", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n2_jacobian
def _coning_rotvec_n2_jacobian(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12):
    """Scalar body of coning_rotvec_n2_jacobian: row-major input entries -> row-major outputs."""
    cx = 2*dtheta00/3
    cy = 2*dtheta01/3
    cz = 2*dtheta02/3
    zt0 = 2*dtheta12/3
    zt1 = 2*dtheta11/3
    zt2 = 2*dtheta10/3
    return (1, zt0, -zt1, 1, -cz, cy, -zt0, 1, zt2, cz, 1, -cx, zt1, -zt2, 1, -cy, cx, 1)


def coning_rotvec_n2_jacobian(dtheta):
    """Jacobian of coning_rotvec_n2 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^6. Derived from coning_rotvec_n2's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 2x3 matrix, row-major semantics, 2 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x6 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 6 inputs).
    """
    return _run("coning_rotvec_n2_jacobian", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n3_jacobian
def _coning_rotvec_n3_jacobian(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22):
    """Scalar body of coning_rotvec_n3_jacobian: row-major input entries -> row-major outputs."""
    cx = 9*dtheta00/20 + 27*dtheta10/20
    cy = 9*dtheta01/20 + 27*dtheta11/20
    cz = 9*dtheta02/20 + 27*dtheta12/20
    zt0 = 9*dtheta22/20
    zt1 = 9*dtheta21/20
    zt2 = 27*dtheta22/20
    zt3 = 27*dtheta21/20
    zt4 = 9*dtheta20/20
    zt5 = 27*dtheta20/20
    return (1, zt0, -zt1, 1, zt2, -zt3, 1, -cz, cy, -zt0, 1, zt4, -zt2, 1, zt5, cz, 1, -cx, zt1, -zt4, 1, zt3, -zt5, 1, -cy, cx, 1)


def coning_rotvec_n3_jacobian(dtheta):
    """Jacobian of coning_rotvec_n3 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^9. Derived from coning_rotvec_n3's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 3x3 matrix, row-major semantics, 3 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x9 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 9 inputs).
    """
    return _run("coning_rotvec_n3_jacobian", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n4_jacobian
def _coning_rotvec_n4_jacobian(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32):
    """Scalar body of coning_rotvec_n4_jacobian: row-major input entries -> row-major outputs."""
    cx = 18*dtheta00/35 + 92*dtheta10/105 + 214*dtheta20/105
    cy = 18*dtheta01/35 + 92*dtheta11/105 + 214*dtheta21/105
    cz = 18*dtheta02/35 + 92*dtheta12/105 + 214*dtheta22/105
    zt0 = 18*dtheta32/35
    zt1 = 18*dtheta31/35
    zt2 = 92*dtheta32/105
    zt3 = 92*dtheta31/105
    zt4 = 214*dtheta32/105
    zt5 = 214*dtheta31/105
    zt6 = 18*dtheta30/35
    zt7 = 92*dtheta30/105
    zt8 = 214*dtheta30/105
    return (1, zt0, -zt1, 1, zt2, -zt3, 1, zt4, -zt5, 1, -cz, cy, -zt0, 1, zt6, -zt2, 1, zt7, -zt4, 1, zt8, cz, 1, -cx, zt1, -zt6, 1, zt3, -zt7, 1, zt5, -zt8, 1, -cy, cx, 1)


def coning_rotvec_n4_jacobian(dtheta):
    """Jacobian of coning_rotvec_n4 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^12. Derived from coning_rotvec_n4's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 4x3 matrix, row-major semantics, 4 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x12 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 12 inputs).
    """
    return _run("coning_rotvec_n4_jacobian", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n5_jacobian
def _coning_rotvec_n5_jacobian(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42):
    """Scalar body of coning_rotvec_n5_jacobian: row-major input entries -> row-major outputs."""
    cx = 125*dtheta00/252 + 25*dtheta10/24 + 325*dtheta20/252 + 1375*dtheta30/504
    cy = 125*dtheta01/252 + 25*dtheta11/24 + 325*dtheta21/252 + 1375*dtheta31/504
    cz = 125*dtheta02/252 + 25*dtheta12/24 + 325*dtheta22/252 + 1375*dtheta32/504
    zt0 = 125*dtheta42/252
    zt1 = 125*dtheta41/252
    zt2 = 25*dtheta42/24
    zt3 = 25*dtheta41/24
    zt4 = 325*dtheta42/252
    zt5 = 325*dtheta41/252
    zt6 = 1375*dtheta42/504
    zt7 = 1375*dtheta41/504
    zt8 = 125*dtheta40/252
    zt9 = 25*dtheta40/24
    zt10 = 325*dtheta40/252
    zt11 = 1375*dtheta40/504
    return (1, zt0, -zt1, 1, zt2, -zt3, 1, zt4, -zt5, 1, zt6, -zt7, 1, -cz, cy, -zt0, 1, zt8, -zt2, 1, zt9, -zt4, 1, zt10, -zt6, 1, zt11, cz, 1, -cx, zt1, -zt8, 1, zt3, -zt9, 1, zt5, -zt10, 1, zt7, -zt11, 1, -cy, cx, 1)


def coning_rotvec_n5_jacobian(dtheta):
    """Jacobian of coning_rotvec_n5 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^15. Derived from coning_rotvec_n5's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 5x3 matrix, row-major semantics, 5 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x15 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 15 inputs).
    """
    return _run("coning_rotvec_n5_jacobian", (dtheta,))


# ---------------------------------------------------------------- coning_rotvec_n6_jacobian
def _coning_rotvec_n6_jacobian(dtheta00, dtheta01, dtheta02, dtheta10, dtheta11, dtheta12, dtheta20, dtheta21, dtheta22, dtheta30, dtheta31, dtheta32, dtheta40, dtheta41, dtheta42, dtheta50, dtheta51, dtheta52):
    """Scalar body of coning_rotvec_n6_jacobian: row-major input entries -> row-major outputs."""
    cx = 463*dtheta00/924 + 2279*dtheta10/2310 + 608*dtheta20/385 + 3917*dtheta30/2310 + 15797*dtheta40/4620
    cy = 463*dtheta01/924 + 2279*dtheta11/2310 + 608*dtheta21/385 + 3917*dtheta31/2310 + 15797*dtheta41/4620
    cz = 463*dtheta02/924 + 2279*dtheta12/2310 + 608*dtheta22/385 + 3917*dtheta32/2310 + 15797*dtheta42/4620
    zt0 = 463*dtheta52/924
    zt1 = 463*dtheta51/924
    zt2 = 2279*dtheta52/2310
    zt3 = 2279*dtheta51/2310
    zt4 = 608*dtheta52/385
    zt5 = 608*dtheta51/385
    zt6 = 3917*dtheta52/2310
    zt7 = 3917*dtheta51/2310
    zt8 = 15797*dtheta52/4620
    zt9 = 15797*dtheta51/4620
    zt10 = 463*dtheta50/924
    zt11 = 2279*dtheta50/2310
    zt12 = 608*dtheta50/385
    zt13 = 3917*dtheta50/2310
    zt14 = 15797*dtheta50/4620
    return (1, zt0, -zt1, 1, zt2, -zt3, 1, zt4, -zt5, 1, zt6, -zt7, 1, zt8, -zt9, 1, -cz, cy, -zt0, 1, zt10, -zt2, 1, zt11, -zt4, 1, zt12, -zt6, 1, zt13, -zt8, 1, zt14, cz, 1, -cx, zt1, -zt10, 1, zt3, -zt11, 1, zt5, -zt12, 1, zt7, -zt13, 1, zt9, -zt14, 1, -cy, cx, 1)


def coning_rotvec_n6_jacobian(dtheta):
    """Jacobian of coning_rotvec_n6 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^18. Derived from coning_rotvec_n6's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: all finite dtheta.  Seed equation: - (extends 25).

    Args:
        dtheta: 6x3 matrix, row-major semantics, 6 gyro angle increments over equal subintervals [rad], row i = increment i (oldest first).

    Returns:
        J: 3x18 matrix, row-major semantics, d(phi) / ddtheta, row-major (3 outputs x 18 inputs).
    """
    return _run("coning_rotvec_n6_jacobian", (dtheta,))


# ---------------------------------------------------------------- so3_right_jacobian_jacobian
def _so3_right_jacobian_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_right_jacobian_jacobian: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    D_t2_0 = 2*phi0
    D_t2_1 = 2*phi1
    D_t2_2 = 2*phi2
    tn = ca.sqrt(t2)
    # select a, b: Taylor | closed form, Taylor | closed form
    cond0_0 = (t2 < _JR_SMALL_F64)  # Taylor
    cond0_1 = (t2 < _JR_SERIES_F64)  # closed form, Taylor
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # closed form, Taylor
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    tn_safe0_1 = ca.if_else(taken0_1, tn, 1)
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    a = ca.if_else(cond0_0, t2*(t2/720 - 1/24) + 1/2, ca.if_else(cond0_1, 2*ca.sin(tn_safe0_1/2)**2/tn_safe0_1**2, 2*ca.sin(tn_safe0_2/2)**2/tn_safe0_2**2))
    b = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6, ca.if_else(cond0_1, t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6, (tn_safe0_2 - ca.sin(tn_safe0_2))/tn_safe0_2**3))
    # select D_s_0, D_s_1, D_s_2, D_a_0, D_a_1, D_a_2, D_b_0, D_b_1, D_b_2: Taylor | closed form, Taylor | closed form
    cond1_0 = (t2 < _JR_SMALL_F64)  # Taylor
    cond1_1 = (t2 < _JR_SERIES_F64)  # closed form, Taylor
    zt0 = t2*(1/60 - t2/1680) - 1/6
    zt1 = t2*(1/360 - t2/13440) - 1/24
    zt2 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(1/15205637551104000 - t2/5676771352412160000) - 1/50812489728000) + 1/217945728000) - 1/1245404160) + 1/9979200) - 1/120960) + 1/2520) - 1/120
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # closed form, Taylor
    t2_safe1_1 = ca.if_else(taken1_1, t2, 1)
    tn_safe1_1 = ca.if_else(taken1_1, tn, 1)
    zt3 = t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(1/15205637551104000 - t2_safe1_1/5676771352412160000) - 1/50812489728000) + 1/217945728000) - 1/1245404160) + 1/9979200) - 1/120960) + 1/2520) - 1/120
    zt4 = -t2_safe1_1*zt3 - t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) - 1/6
    zt5 = tn_safe1_1/2
    zt6 = ca.sin(zt5)
    zt7 = zt5*(2*zt6*ca.cos(zt5)/tn_safe1_1**2 - 4*zt6**2/tn_safe1_1**3)/t2_safe1_1
    taken1_2 = ca.logic_not(ca.logic_or(cond1_0, cond1_1))  # closed form
    tn_safe1_2 = ca.if_else(taken1_2, tn, 1)
    zt8 = ca.cos(tn_safe1_2)
    zt9 = ca.sin(tn_safe1_2)
    zt10 = tn_safe1_2**(-2)
    zt11 = tn_safe1_2/2
    zt12 = zt11/t2
    zt13 = zt12*(-zt10*zt9 + zt8/tn_safe1_2)
    zt14 = tn_safe1_2**(-3)
    zt15 = ca.sin(zt11)
    zt16 = zt12*(2*zt10*zt15*ca.cos(zt11) - 4*zt14*zt15**2)
    zt17 = zt12*(zt14*(1 - zt8) - 3*(tn_safe1_2 - zt9)/tn_safe1_2**4)
    D_s_0 = ca.if_else(cond1_0, D_t2_0*zt0, ca.if_else(cond1_1, D_t2_0*zt4, D_t2_0*zt13))
    D_s_1 = ca.if_else(cond1_0, D_t2_1*zt0, ca.if_else(cond1_1, D_t2_1*zt4, D_t2_1*zt13))
    D_s_2 = ca.if_else(cond1_0, D_t2_2*zt0, ca.if_else(cond1_1, D_t2_2*zt4, D_t2_2*zt13))
    D_a_0 = ca.if_else(cond1_0, D_t2_0*zt1, ca.if_else(cond1_1, D_t2_0*zt7, D_t2_0*zt16))
    D_a_1 = ca.if_else(cond1_0, D_t2_1*zt1, ca.if_else(cond1_1, D_t2_1*zt7, D_t2_1*zt16))
    D_a_2 = ca.if_else(cond1_0, D_t2_2*zt1, ca.if_else(cond1_1, D_t2_2*zt7, D_t2_2*zt16))
    D_b_0 = ca.if_else(cond1_0, D_t2_0*zt2, ca.if_else(cond1_1, D_t2_0*zt3, D_t2_0*zt17))
    D_b_1 = ca.if_else(cond1_0, D_t2_1*zt2, ca.if_else(cond1_1, D_t2_1*zt3, D_t2_1*zt17))
    D_b_2 = ca.if_else(cond1_0, D_t2_2*zt2, ca.if_else(cond1_1, D_t2_2*zt3, D_t2_2*zt17))
    zt42 = phi0*phi1
    zt43 = phi0*phi2
    zt44 = phi1*phi2
    zt18 = b*phi0
    zt19 = phi0**2
    zt20 = D_a_0*phi2
    zt21 = b*phi1
    zt22 = zt42
    zt23 = D_b_0*zt22 + zt21
    zt24 = D_a_1*phi2
    zt25 = D_b_1*zt22 + zt18
    zt26 = D_a_2*phi2 + a
    zt27 = D_a_0*phi1
    zt28 = b*phi2
    zt29 = zt43
    zt30 = D_b_0*zt29 + zt28
    zt31 = D_a_1*phi1 + a
    zt32 = D_a_2*phi1
    zt33 = D_b_2*zt29 + zt18
    zt34 = phi1**2
    zt35 = zt44
    zt36 = D_a_0*phi0 + a
    zt37 = D_a_1*phi0
    zt38 = D_b_1*zt35 + zt28
    zt39 = D_a_2*phi0
    zt40 = D_b_2*zt35 + zt21
    zt41 = phi2**2
    return (D_b_0*zt19 + D_s_0 + 2*zt18, D_b_1*zt19 + D_s_1, D_b_2*zt19 + D_s_2, zt20 + zt23, zt24 + zt25, D_b_2*zt22 + zt26, -zt27 + zt30, D_b_1*zt43 - zt31, -zt32 + zt33, -zt20 + zt23, -zt24 + zt25, D_b_2*zt42 - zt26, D_b_0*zt34 + D_s_0, D_b_1*zt34 + D_s_1 + 2*zt21, D_b_2*zt34 + D_s_2, D_b_0*zt35 + zt36, zt37 + zt38, zt39 + zt40, zt27 + zt30, D_b_1*zt29 + zt31, zt32 + zt33, D_b_0*zt44 - zt36, -zt37 + zt38, -zt39 + zt40, D_b_0*zt41 + D_s_0, D_b_1*zt41 + D_s_1, D_b_2*zt41 + D_s_2 + 2*zt28)


def so3_right_jacobian_jacobian(phi):
    """Jacobian of so3_right_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jr (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from so3_right_jacobian's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(Jr) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("so3_right_jacobian_jacobian", (phi,))


# ---------------------------------------------------------------- so3_left_jacobian_jacobian
def _so3_left_jacobian_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_left_jacobian_jacobian: row-major input entries -> row-major outputs."""
    J1phi_0_0, J1phi_0_1, J1phi_0_2, J1phi_1_0, J1phi_1_1, J1phi_1_2, J1phi_2_0, J1phi_2_1, J1phi_2_2, J1phi_3_0, J1phi_3_1, J1phi_3_2, J1phi_4_0, J1phi_4_1, J1phi_4_2, J1phi_5_0, J1phi_5_1, J1phi_5_2, J1phi_6_0, J1phi_6_1, J1phi_6_2, J1phi_7_0, J1phi_7_1, J1phi_7_2, J1phi_8_0, J1phi_8_1, J1phi_8_2 = _so3_right_jacobian_jacobian(-phi0, -phi1, -phi2)
    D_j0_0 = -J1phi_0_0
    D_j0_1 = -J1phi_0_1
    D_j0_2 = -J1phi_0_2
    D_j1_0 = -J1phi_1_0
    D_j1_1 = -J1phi_1_1
    D_j1_2 = -J1phi_1_2
    D_j2_0 = -J1phi_2_0
    D_j2_1 = -J1phi_2_1
    D_j2_2 = -J1phi_2_2
    D_j3_0 = -J1phi_3_0
    D_j3_1 = -J1phi_3_1
    D_j3_2 = -J1phi_3_2
    D_j4_0 = -J1phi_4_0
    D_j4_1 = -J1phi_4_1
    D_j4_2 = -J1phi_4_2
    D_j5_0 = -J1phi_5_0
    D_j5_1 = -J1phi_5_1
    D_j5_2 = -J1phi_5_2
    D_j6_0 = -J1phi_6_0
    D_j6_1 = -J1phi_6_1
    D_j6_2 = -J1phi_6_2
    D_j7_0 = -J1phi_7_0
    D_j7_1 = -J1phi_7_1
    D_j7_2 = -J1phi_7_2
    D_j8_0 = -J1phi_8_0
    D_j8_1 = -J1phi_8_1
    D_j8_2 = -J1phi_8_2
    return (D_j0_0, D_j0_1, D_j0_2, D_j1_0, D_j1_1, D_j1_2, D_j2_0, D_j2_1, D_j2_2, D_j3_0, D_j3_1, D_j3_2, D_j4_0, D_j4_1, D_j4_2, D_j5_0, D_j5_1, D_j5_2, D_j6_0, D_j6_1, D_j6_2, D_j7_0, D_j7_1, D_j7_2, D_j8_0, D_j8_1, D_j8_2)


def so3_left_jacobian_jacobian(phi):
    """Jacobian of so3_left_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from so3_left_jacobian's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(Jl) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("so3_left_jacobian_jacobian", (phi,))


# ---------------------------------------------------------------- so3_right_jacobian_inv_jacobian
def _so3_right_jacobian_inv_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_right_jacobian_inv_jacobian: row-major input entries -> row-major outputs."""
    t2 = phi0**2 + phi1**2 + phi2**2
    D_t2_0 = 2*phi0
    D_t2_1 = 2*phi1
    D_t2_2 = 2*phi2
    tn = ca.sqrt(t2)
    # select c: Taylor | closed form, Taylor | closed form
    cond0_0 = (t2 < _JRINV_SMALL_F64)  # Taylor
    cond0_1 = (t2 < _JRINV_SERIES_F64)  # closed form, Taylor
    taken0_1 = ca.logic_and(cond0_1, ca.logic_not(cond0_0))  # closed form, Taylor
    t2_safe0_1 = ca.if_else(taken0_1, t2, 1)
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    zt0 = tn_safe0_2/2
    c = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(657931*t2/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, ca.if_else(cond0_1, t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(657931*t2_safe0_1/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, (-zt0/ca.tan(zt0) + 1)/tn_safe0_2**2))
    # select D_g_0, D_g_1, D_g_2, D_c_0, D_c_1, D_c_2: Taylor | closed form, Taylor | closed form
    cond1_0 = (t2 < _JRINV_SMALL_F64)  # Taylor
    cond1_1 = (t2 < _JRINV_SERIES_F64)  # closed form, Taylor
    zt1 = t2*(-t2/10080 - 1/360) - 1/12
    zt2 = t2*(657931*t2/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000
    zt3 = t2*zt2 + 174611/802857662698291200000
    zt4 = t2*zt3 + 43867/5109094217170944000
    zt5 = t2*zt4 + 3617/10670622842880000
    zt6 = t2*zt5 + 1/74724249600
    zt7 = t2*zt6 + 691/1307674368000
    zt8 = t2*zt7 + 1/47900160
    zt9 = t2*zt8 + 1/1209600
    zt10 = t2*zt9 + 1/30240
    zt11 = t2*zt10 + t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(657931*t2/93067260259985915904000000 + 236364091/1693824136731743669452800000) + zt2) + zt3) + zt4) + zt5) + zt6) + zt7) + zt8) + zt9) + zt10) + 1/720
    taken1_1 = ca.logic_and(cond1_1, ca.logic_not(cond1_0))  # closed form, Taylor
    t2_safe1_1 = ca.if_else(taken1_1, t2, 1)
    zt12 = t2_safe1_1*(657931*t2_safe1_1/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000
    zt13 = t2_safe1_1*zt12 + 174611/802857662698291200000
    zt14 = t2_safe1_1*zt13 + 43867/5109094217170944000
    zt15 = t2_safe1_1*zt14 + 3617/10670622842880000
    zt16 = t2_safe1_1*zt15 + 1/74724249600
    zt17 = t2_safe1_1*zt16 + 691/1307674368000
    zt18 = t2_safe1_1*zt17 + 1/47900160
    zt19 = t2_safe1_1*zt18 + 1/1209600
    zt20 = t2_safe1_1*zt19 + 1/30240
    zt21 = t2_safe1_1*zt20 + 1/720
    zt22 = t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(t2_safe1_1*(657931*t2_safe1_1/93067260259985915904000000 + 236364091/1693824136731743669452800000) + zt12) + zt13) + zt14) + zt15) + zt16) + zt17) + zt18) + zt19) + zt20) + zt21
    zt23 = -t2_safe1_1*zt21 - t2_safe1_1*zt22 - 1/12
    taken1_2 = ca.logic_not(ca.logic_or(cond1_0, cond1_1))  # closed form
    tn_safe1_2 = ca.if_else(taken1_2, tn, 1)
    zt24 = tn_safe1_2/2
    zt25 = ca.tan(zt24)
    zt26 = 1/zt25
    zt27 = zt25**2
    zt28 = zt24*(-zt27/2 - 1/2)/zt27 + zt26/2
    zt29 = zt24/t2
    zt30 = zt28*zt29
    zt31 = zt29*(-zt28/tn_safe1_2**2 - 2*(-zt24*zt26 + 1)/tn_safe1_2**3)
    D_g_0 = ca.if_else(cond1_0, D_t2_0*zt1, ca.if_else(cond1_1, D_t2_0*zt23, D_t2_0*zt30))
    D_g_1 = ca.if_else(cond1_0, D_t2_1*zt1, ca.if_else(cond1_1, D_t2_1*zt23, D_t2_1*zt30))
    D_g_2 = ca.if_else(cond1_0, D_t2_2*zt1, ca.if_else(cond1_1, D_t2_2*zt23, D_t2_2*zt30))
    D_c_0 = ca.if_else(cond1_0, D_t2_0*zt11, ca.if_else(cond1_1, D_t2_0*zt22, D_t2_0*zt31))
    D_c_1 = ca.if_else(cond1_0, D_t2_1*zt11, ca.if_else(cond1_1, D_t2_1*zt22, D_t2_1*zt31))
    D_c_2 = ca.if_else(cond1_0, D_t2_2*zt11, ca.if_else(cond1_1, D_t2_2*zt22, D_t2_2*zt31))
    zt32 = c*phi0
    zt33 = phi0**2
    zt34 = c*phi1
    zt35 = phi0*phi1
    zt36 = D_c_0*zt35 + zt34
    zt37 = D_c_1*zt35 + zt32
    zt38 = D_c_2*zt35
    zt39 = c*phi2
    zt40 = phi0*phi2
    zt41 = D_c_0*zt40 + zt39
    zt42 = D_c_1*zt40
    zt43 = D_c_2*zt40 + zt32
    zt44 = phi1**2
    zt45 = phi1*phi2
    zt46 = D_c_0*zt45
    zt47 = D_c_1*zt45 + zt39
    zt48 = D_c_2*zt45 + zt34
    zt49 = phi2**2
    return (D_c_0*zt33 + D_g_0 + 2*zt32, D_c_1*zt33 + D_g_1, D_c_2*zt33 + D_g_2, zt36, zt37, zt38 - 1/2, zt41, zt42 + 1/2, zt43, zt36, zt37, zt38 + 1/2, D_c_0*zt44 + D_g_0, D_c_1*zt44 + D_g_1 + 2*zt34, D_c_2*zt44 + D_g_2, zt46 - 1/2, zt47, zt48, zt41, zt42 - 1/2, zt43, zt46 + 1/2, zt47, zt48, D_c_0*zt49 + D_g_0, D_c_1*zt49 + D_g_1, D_c_2*zt49 + D_g_2 + 2*zt39)


def so3_right_jacobian_inv_jacobian(phi):
    """Jacobian of so3_right_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jr_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from so3_right_jacobian_inv's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(Jr_inv) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("so3_right_jacobian_inv_jacobian", (phi,))


# ---------------------------------------------------------------- so3_left_jacobian_inv_jacobian
def _so3_left_jacobian_inv_jacobian(phi0, phi1, phi2):
    """Scalar body of so3_left_jacobian_inv_jacobian: row-major input entries -> row-major outputs."""
    J1phi_0_0, J1phi_0_1, J1phi_0_2, J1phi_1_0, J1phi_1_1, J1phi_1_2, J1phi_2_0, J1phi_2_1, J1phi_2_2, J1phi_3_0, J1phi_3_1, J1phi_3_2, J1phi_4_0, J1phi_4_1, J1phi_4_2, J1phi_5_0, J1phi_5_1, J1phi_5_2, J1phi_6_0, J1phi_6_1, J1phi_6_2, J1phi_7_0, J1phi_7_1, J1phi_7_2, J1phi_8_0, J1phi_8_1, J1phi_8_2 = _so3_right_jacobian_inv_jacobian(-phi0, -phi1, -phi2)
    D_j0_0 = -J1phi_0_0
    D_j0_1 = -J1phi_0_1
    D_j0_2 = -J1phi_0_2
    D_j1_0 = -J1phi_1_0
    D_j1_1 = -J1phi_1_1
    D_j1_2 = -J1phi_1_2
    D_j2_0 = -J1phi_2_0
    D_j2_1 = -J1phi_2_1
    D_j2_2 = -J1phi_2_2
    D_j3_0 = -J1phi_3_0
    D_j3_1 = -J1phi_3_1
    D_j3_2 = -J1phi_3_2
    D_j4_0 = -J1phi_4_0
    D_j4_1 = -J1phi_4_1
    D_j4_2 = -J1phi_4_2
    D_j5_0 = -J1phi_5_0
    D_j5_1 = -J1phi_5_1
    D_j5_2 = -J1phi_5_2
    D_j6_0 = -J1phi_6_0
    D_j6_1 = -J1phi_6_1
    D_j6_2 = -J1phi_6_2
    D_j7_0 = -J1phi_7_0
    D_j7_1 = -J1phi_7_1
    D_j7_2 = -J1phi_7_2
    D_j8_0 = -J1phi_8_0
    D_j8_1 = -J1phi_8_1
    D_j8_2 = -J1phi_8_2
    return (D_j0_0, D_j0_1, D_j0_2, D_j1_0, D_j1_1, D_j1_2, D_j2_0, D_j2_1, D_j2_2, D_j3_0, D_j3_1, D_j3_2, D_j4_0, D_j4_1, D_j4_2, D_j5_0, D_j5_1, D_j5_2, D_j6_0, D_j6_1, D_j6_2, D_j7_0, D_j7_1, D_j7_2, D_j8_0, D_j8_1, D_j8_2)


def so3_left_jacobian_inv_jacobian(phi):
    """Jacobian of so3_left_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from so3_left_jacobian_inv's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite phi with |phi| < 2 pi.  Seed equation: -.

    Args:
        phi: 3x1 column vector, rotation vector theta*axis.

    Returns:
        J: 9x3 matrix, row-major semantics, d(Jl_inv) / dphi, row-major (9 outputs x 3 inputs).
    """
    return _run("so3_left_jacobian_inv_jacobian", (phi,))


# ---------------------------------------------------------------- quat_boxplus_jacobian_q
def _quat_boxplus_jacobian_q(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    """Scalar body of quat_boxplus_jacobian_q: row-major input entries -> row-major outputs."""
    e0, e1, e2, e3 = _rotvec_to_quat(dtheta0, dtheta1, dtheta2)
    J2p_0_0, J2p_0_1, J2p_0_2, J2p_0_3, J2p_1_0, J2p_1_1, J2p_1_2, J2p_1_3, J2p_2_0, J2p_2_1, J2p_2_2, J2p_2_3, J2p_3_0, J2p_3_1, J2p_3_2, J2p_3_3 = _quat_multiply_jacobian_p(q0, q1, q2, q3, e0, e1, e2, e3)
    return (J2p_0_0, J2p_0_1, J2p_0_2, J2p_0_3, J2p_1_0, J2p_1_1, J2p_1_2, J2p_1_3, J2p_2_0, J2p_2_1, J2p_2_2, J2p_2_3, J2p_3_0, J2p_3_1, J2p_3_2, J2p_3_3)


def quat_boxplus_jacobian_q(q, dtheta):
    """Jacobian of quat_boxplus with respect to q: J[i, j] = d out_i / d q_j, rows = qp (4) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form extended off |q| = 1 as written (homogeneous of degree 1 in q). Derived from quat_boxplus's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all finite dtheta, |q| = 1.  Seed equation: -.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        J: 4x4 matrix, row-major semantics, d(qp) / dq, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_boxplus_jacobian_q", (q, dtheta,))


# ---------------------------------------------------------------- quat_boxplus_jacobian_dtheta
def _quat_boxplus_jacobian_dtheta(q0, q1, q2, q3, dtheta0, dtheta1, dtheta2):
    """Scalar body of quat_boxplus_jacobian_dtheta: row-major input entries -> row-major outputs."""
    e0, e1, e2, e3 = _rotvec_to_quat(dtheta0, dtheta1, dtheta2)
    J1phi_0_0, J1phi_0_1, J1phi_0_2, J1phi_1_0, J1phi_1_1, J1phi_1_2, J1phi_2_0, J1phi_2_1, J1phi_2_2, J1phi_3_0, J1phi_3_1, J1phi_3_2 = _rotvec_to_quat_jacobian(dtheta0, dtheta1, dtheta2)
    J3q_0_0, J3q_0_1, J3q_0_2, J3q_0_3, J3q_1_0, J3q_1_1, J3q_1_2, J3q_1_3, J3q_2_0, J3q_2_1, J3q_2_2, J3q_2_3, J3q_3_0, J3q_3_1, J3q_3_2, J3q_3_3 = _quat_multiply_jacobian_q(q0, q1, q2, q3, e0, e1, e2, e3)
    D_r0_0 = J1phi_0_0*J3q_0_0 + J1phi_1_0*J3q_0_1 + J1phi_2_0*J3q_0_2 + J1phi_3_0*J3q_0_3
    D_r0_1 = J1phi_0_1*J3q_0_0 + J1phi_1_1*J3q_0_1 + J1phi_2_1*J3q_0_2 + J1phi_3_1*J3q_0_3
    D_r0_2 = J1phi_0_2*J3q_0_0 + J1phi_1_2*J3q_0_1 + J1phi_2_2*J3q_0_2 + J1phi_3_2*J3q_0_3
    D_r1_0 = J1phi_0_0*J3q_1_0 + J1phi_1_0*J3q_1_1 + J1phi_2_0*J3q_1_2 + J1phi_3_0*J3q_1_3
    D_r1_1 = J1phi_0_1*J3q_1_0 + J1phi_1_1*J3q_1_1 + J1phi_2_1*J3q_1_2 + J1phi_3_1*J3q_1_3
    D_r1_2 = J1phi_0_2*J3q_1_0 + J1phi_1_2*J3q_1_1 + J1phi_2_2*J3q_1_2 + J1phi_3_2*J3q_1_3
    D_r2_0 = J1phi_0_0*J3q_2_0 + J1phi_1_0*J3q_2_1 + J1phi_2_0*J3q_2_2 + J1phi_3_0*J3q_2_3
    D_r2_1 = J1phi_0_1*J3q_2_0 + J1phi_1_1*J3q_2_1 + J1phi_2_1*J3q_2_2 + J1phi_3_1*J3q_2_3
    D_r2_2 = J1phi_0_2*J3q_2_0 + J1phi_1_2*J3q_2_1 + J1phi_2_2*J3q_2_2 + J1phi_3_2*J3q_2_3
    D_r3_0 = J1phi_0_0*J3q_3_0 + J1phi_1_0*J3q_3_1 + J1phi_2_0*J3q_3_2 + J1phi_3_0*J3q_3_3
    D_r3_1 = J1phi_0_1*J3q_3_0 + J1phi_1_1*J3q_3_1 + J1phi_2_1*J3q_3_2 + J1phi_3_1*J3q_3_3
    D_r3_2 = J1phi_0_2*J3q_3_0 + J1phi_1_2*J3q_3_1 + J1phi_2_2*J3q_3_2 + J1phi_3_2*J3q_3_3
    return (D_r0_0, D_r0_1, D_r0_2, D_r1_0, D_r1_1, D_r1_2, D_r2_0, D_r2_1, D_r2_2, D_r3_0, D_r3_1, D_r3_2)


def quat_boxplus_jacobian_dtheta(q, dtheta):
    """Jacobian of quat_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = qp (4) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from quat_boxplus's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all finite dtheta, |q| = 1.  Seed equation: -.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        J: 4x3 matrix, row-major semantics, d(qp) / ddtheta, row-major (4 outputs x 3 inputs).
    """
    return _run("quat_boxplus_jacobian_dtheta", (q, dtheta,))


# ---------------------------------------------------------------- dcm_boxplus_jacobian_R
def _dcm_boxplus_jacobian_R(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    """Scalar body of dcm_boxplus_jacobian_R: row-major input entries -> row-major outputs."""
    e0, e1, e2, e3, e4, e5, e6, e7, e8 = _rotvec_to_dcm(dtheta0, dtheta1, dtheta2)
    return (e0, e3, e6, 0, 0, 0, 0, 0, 0, e1, e4, e7, 0, 0, 0, 0, 0, 0, e2, e5, e8, 0, 0, 0, 0, 0, 0, 0, 0, 0, e0, e3, e6, 0, 0, 0, 0, 0, 0, e1, e4, e7, 0, 0, 0, 0, 0, 0, e2, e5, e8, 0, 0, 0, 0, 0, 0, 0, 0, 0, e0, e3, e6, 0, 0, 0, 0, 0, 0, e1, e4, e7, 0, 0, 0, 0, 0, 0, e2, e5, e8)


def dcm_boxplus_jacobian_R(R, dtheta):
    """Jacobian of dcm_boxplus with respect to R: J[i, j] = d out_i / d R_j, rows = Rp (9) flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R [e_i]x) is independent of that extension. Derived from dcm_boxplus's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite dtheta, R orthonormal, det R = 1.  Seed equation: -.

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        J: 9x9 matrix, row-major semantics, d(Rp) / dR, row-major (9 outputs x 9 inputs).
    """
    return _run("dcm_boxplus_jacobian_R", (R, dtheta,))


# ---------------------------------------------------------------- dcm_boxplus_jacobian_dtheta
def _dcm_boxplus_jacobian_dtheta(R00, R01, R02, R10, R11, R12, R20, R21, R22, dtheta0, dtheta1, dtheta2):
    """Scalar body of dcm_boxplus_jacobian_dtheta: row-major input entries -> row-major outputs."""
    J1phi_0_0, J1phi_0_1, J1phi_0_2, J1phi_1_0, J1phi_1_1, J1phi_1_2, J1phi_2_0, J1phi_2_1, J1phi_2_2, J1phi_3_0, J1phi_3_1, J1phi_3_2, J1phi_4_0, J1phi_4_1, J1phi_4_2, J1phi_5_0, J1phi_5_1, J1phi_5_2, J1phi_6_0, J1phi_6_1, J1phi_6_2, J1phi_7_0, J1phi_7_1, J1phi_7_2, J1phi_8_0, J1phi_8_1, J1phi_8_2 = _rotvec_to_dcm_jacobian(dtheta0, dtheta1, dtheta2)
    return (J1phi_0_0*R00 + J1phi_3_0*R01 + J1phi_6_0*R02, J1phi_0_1*R00 + J1phi_3_1*R01 + J1phi_6_1*R02, J1phi_0_2*R00 + J1phi_3_2*R01 + J1phi_6_2*R02, J1phi_1_0*R00 + J1phi_4_0*R01 + J1phi_7_0*R02, J1phi_1_1*R00 + J1phi_4_1*R01 + J1phi_7_1*R02, J1phi_1_2*R00 + J1phi_4_2*R01 + J1phi_7_2*R02, J1phi_2_0*R00 + J1phi_5_0*R01 + J1phi_8_0*R02, J1phi_2_1*R00 + J1phi_5_1*R01 + J1phi_8_1*R02, J1phi_2_2*R00 + J1phi_5_2*R01 + J1phi_8_2*R02, J1phi_0_0*R10 + J1phi_3_0*R11 + J1phi_6_0*R12, J1phi_0_1*R10 + J1phi_3_1*R11 + J1phi_6_1*R12, J1phi_0_2*R10 + J1phi_3_2*R11 + J1phi_6_2*R12, J1phi_1_0*R10 + J1phi_4_0*R11 + J1phi_7_0*R12, J1phi_1_1*R10 + J1phi_4_1*R11 + J1phi_7_1*R12, J1phi_1_2*R10 + J1phi_4_2*R11 + J1phi_7_2*R12, J1phi_2_0*R10 + J1phi_5_0*R11 + J1phi_8_0*R12, J1phi_2_1*R10 + J1phi_5_1*R11 + J1phi_8_1*R12, J1phi_2_2*R10 + J1phi_5_2*R11 + J1phi_8_2*R12, J1phi_0_0*R20 + J1phi_3_0*R21 + J1phi_6_0*R22, J1phi_0_1*R20 + J1phi_3_1*R21 + J1phi_6_1*R22, J1phi_0_2*R20 + J1phi_3_2*R21 + J1phi_6_2*R22, J1phi_1_0*R20 + J1phi_4_0*R21 + J1phi_7_0*R22, J1phi_1_1*R20 + J1phi_4_1*R21 + J1phi_7_1*R22, J1phi_1_2*R20 + J1phi_4_2*R21 + J1phi_7_2*R22, J1phi_2_0*R20 + J1phi_5_0*R21 + J1phi_8_0*R22, J1phi_2_1*R20 + J1phi_5_1*R21 + J1phi_8_1*R22, J1phi_2_2*R20 + J1phi_5_2*R21 + J1phi_8_2*R22)


def dcm_boxplus_jacobian_dtheta(R, dtheta):
    """Jacobian of dcm_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = Rp (9) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from dcm_boxplus's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite dtheta, R orthonormal, det R = 1.  Seed equation: -.

    Args:
        R: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        dtheta: 3x1 column vector, rotation vector increment (body frame).

    Returns:
        J: 9x3 matrix, row-major semantics, d(Rp) / ddtheta, row-major (9 outputs x 3 inputs).
    """
    return _run("dcm_boxplus_jacobian_dtheta", (R, dtheta,))


# ---------------------------------------------------------------- dcm_boxminus_jacobian_R1
def _dcm_boxminus_jacobian_R1(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    """Scalar body of dcm_boxminus_jacobian_R1: row-major input entries -> row-major outputs."""
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    J2R_0_0, J2R_0_1, J2R_0_2, J2R_0_3, J2R_0_4, J2R_0_5, J2R_0_6, J2R_0_7, J2R_0_8, J2R_1_0, J2R_1_1, J2R_1_2, J2R_1_3, J2R_1_4, J2R_1_5, J2R_1_6, J2R_1_7, J2R_1_8, J2R_2_0, J2R_2_1, J2R_2_2, J2R_2_3, J2R_2_4, J2R_2_5, J2R_2_6, J2R_2_7, J2R_2_8 = _dcm_to_rotvec_jacobian(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    D_p0_0 = J2R_0_0*R000 + J2R_0_3*R001 + J2R_0_6*R002
    D_p0_1 = J2R_0_1*R000 + J2R_0_4*R001 + J2R_0_7*R002
    D_p0_2 = J2R_0_2*R000 + J2R_0_5*R001 + J2R_0_8*R002
    D_p0_3 = J2R_0_0*R010 + J2R_0_3*R011 + J2R_0_6*R012
    D_p0_4 = J2R_0_1*R010 + J2R_0_4*R011 + J2R_0_7*R012
    D_p0_5 = J2R_0_2*R010 + J2R_0_5*R011 + J2R_0_8*R012
    D_p0_6 = J2R_0_0*R020 + J2R_0_3*R021 + J2R_0_6*R022
    D_p0_7 = J2R_0_1*R020 + J2R_0_4*R021 + J2R_0_7*R022
    D_p0_8 = J2R_0_2*R020 + J2R_0_5*R021 + J2R_0_8*R022
    D_p1_0 = J2R_1_0*R000 + J2R_1_3*R001 + J2R_1_6*R002
    D_p1_1 = J2R_1_1*R000 + J2R_1_4*R001 + J2R_1_7*R002
    D_p1_2 = J2R_1_2*R000 + J2R_1_5*R001 + J2R_1_8*R002
    D_p1_3 = J2R_1_0*R010 + J2R_1_3*R011 + J2R_1_6*R012
    D_p1_4 = J2R_1_1*R010 + J2R_1_4*R011 + J2R_1_7*R012
    D_p1_5 = J2R_1_2*R010 + J2R_1_5*R011 + J2R_1_8*R012
    D_p1_6 = J2R_1_0*R020 + J2R_1_3*R021 + J2R_1_6*R022
    D_p1_7 = J2R_1_1*R020 + J2R_1_4*R021 + J2R_1_7*R022
    D_p1_8 = J2R_1_2*R020 + J2R_1_5*R021 + J2R_1_8*R022
    D_p2_0 = J2R_2_0*R000 + J2R_2_3*R001 + J2R_2_6*R002
    D_p2_1 = J2R_2_1*R000 + J2R_2_4*R001 + J2R_2_7*R002
    D_p2_2 = J2R_2_2*R000 + J2R_2_5*R001 + J2R_2_8*R002
    D_p2_3 = J2R_2_0*R010 + J2R_2_3*R011 + J2R_2_6*R012
    D_p2_4 = J2R_2_1*R010 + J2R_2_4*R011 + J2R_2_7*R012
    D_p2_5 = J2R_2_2*R010 + J2R_2_5*R011 + J2R_2_8*R012
    D_p2_6 = J2R_2_0*R020 + J2R_2_3*R021 + J2R_2_6*R022
    D_p2_7 = J2R_2_1*R020 + J2R_2_4*R021 + J2R_2_7*R022
    D_p2_8 = J2R_2_2*R020 + J2R_2_5*R021 + J2R_2_8*R022
    return (D_p0_0, D_p0_1, D_p0_2, D_p0_3, D_p0_4, D_p0_5, D_p0_6, D_p0_7, D_p0_8, D_p1_0, D_p1_1, D_p1_2, D_p1_3, D_p1_4, D_p1_5, D_p1_6, D_p1_7, D_p1_8, D_p2_0, D_p2_1, D_p2_2, D_p2_3, D_p2_4, D_p2_5, D_p2_6, D_p2_7, D_p2_8)


def dcm_boxminus_jacobian_R1(R1, R0):
    """Jacobian of dcm_boxminus with respect to R1: J[i, j] = d out_i / d R1_j, rows = dtheta (3) flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from dcm_boxminus's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.  Seed equation: -.

    Args:
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(dtheta) / dR1, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_boxminus_jacobian_R1", (R1, R0,))


# ---------------------------------------------------------------- dcm_boxminus_jacobian_R0
def _dcm_boxminus_jacobian_R0(R100, R101, R102, R110, R111, R112, R120, R121, R122, R000, R001, R002, R010, R011, R012, R020, R021, R022):
    """Scalar body of dcm_boxminus_jacobian_R0: row-major input entries -> row-major outputs."""
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    J2R_0_0, J2R_0_1, J2R_0_2, J2R_0_3, J2R_0_4, J2R_0_5, J2R_0_6, J2R_0_7, J2R_0_8, J2R_1_0, J2R_1_1, J2R_1_2, J2R_1_3, J2R_1_4, J2R_1_5, J2R_1_6, J2R_1_7, J2R_1_8, J2R_2_0, J2R_2_1, J2R_2_2, J2R_2_3, J2R_2_4, J2R_2_5, J2R_2_6, J2R_2_7, J2R_2_8 = _dcm_to_rotvec_jacobian(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    D_p0_0 = J2R_0_0*R100 + J2R_0_1*R101 + J2R_0_2*R102
    D_p0_1 = J2R_0_3*R100 + J2R_0_4*R101 + J2R_0_5*R102
    D_p0_2 = J2R_0_6*R100 + J2R_0_7*R101 + J2R_0_8*R102
    D_p0_3 = J2R_0_0*R110 + J2R_0_1*R111 + J2R_0_2*R112
    D_p0_4 = J2R_0_3*R110 + J2R_0_4*R111 + J2R_0_5*R112
    D_p0_5 = J2R_0_6*R110 + J2R_0_7*R111 + J2R_0_8*R112
    D_p0_6 = J2R_0_0*R120 + J2R_0_1*R121 + J2R_0_2*R122
    D_p0_7 = J2R_0_3*R120 + J2R_0_4*R121 + J2R_0_5*R122
    D_p0_8 = J2R_0_6*R120 + J2R_0_7*R121 + J2R_0_8*R122
    D_p1_0 = J2R_1_0*R100 + J2R_1_1*R101 + J2R_1_2*R102
    D_p1_1 = J2R_1_3*R100 + J2R_1_4*R101 + J2R_1_5*R102
    D_p1_2 = J2R_1_6*R100 + J2R_1_7*R101 + J2R_1_8*R102
    D_p1_3 = J2R_1_0*R110 + J2R_1_1*R111 + J2R_1_2*R112
    D_p1_4 = J2R_1_3*R110 + J2R_1_4*R111 + J2R_1_5*R112
    D_p1_5 = J2R_1_6*R110 + J2R_1_7*R111 + J2R_1_8*R112
    D_p1_6 = J2R_1_0*R120 + J2R_1_1*R121 + J2R_1_2*R122
    D_p1_7 = J2R_1_3*R120 + J2R_1_4*R121 + J2R_1_5*R122
    D_p1_8 = J2R_1_6*R120 + J2R_1_7*R121 + J2R_1_8*R122
    D_p2_0 = J2R_2_0*R100 + J2R_2_1*R101 + J2R_2_2*R102
    D_p2_1 = J2R_2_3*R100 + J2R_2_4*R101 + J2R_2_5*R102
    D_p2_2 = J2R_2_6*R100 + J2R_2_7*R101 + J2R_2_8*R102
    D_p2_3 = J2R_2_0*R110 + J2R_2_1*R111 + J2R_2_2*R112
    D_p2_4 = J2R_2_3*R110 + J2R_2_4*R111 + J2R_2_5*R112
    D_p2_5 = J2R_2_6*R110 + J2R_2_7*R111 + J2R_2_8*R112
    D_p2_6 = J2R_2_0*R120 + J2R_2_1*R121 + J2R_2_2*R122
    D_p2_7 = J2R_2_3*R120 + J2R_2_4*R121 + J2R_2_5*R122
    D_p2_8 = J2R_2_6*R120 + J2R_2_7*R121 + J2R_2_8*R122
    return (D_p0_0, D_p0_1, D_p0_2, D_p0_3, D_p0_4, D_p0_5, D_p0_6, D_p0_7, D_p0_8, D_p1_0, D_p1_1, D_p1_2, D_p1_3, D_p1_4, D_p1_5, D_p1_6, D_p1_7, D_p1_8, D_p2_0, D_p2_1, D_p2_2, D_p2_3, D_p2_4, D_p2_5, D_p2_6, D_p2_7, D_p2_8)


def dcm_boxminus_jacobian_R0(R1, R0):
    """Jacobian of dcm_boxminus with respect to R0: J[i, j] = d out_i / d R0_j, rows = dtheta (3) flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from dcm_boxminus's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R1 orthonormal, det R1 = 1, R0 orthonormal, det R0 = 1.  Seed equation: -.

    Args:
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 3x9 matrix, row-major semantics, d(dtheta) / dR0, row-major (3 outputs x 9 inputs).
    """
    return _run("dcm_boxminus_jacobian_R0", (R1, R0,))


# ---------------------------------------------------------------- quat_inverse_rotate_jacobian_q
def _quat_inverse_rotate_jacobian_q(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_inverse_rotate_jacobian_q: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3 = _quat_conjugate(q0, q1, q2, q3)
    J1q_0_0, J1q_0_1, J1q_0_2, J1q_0_3, J1q_1_0, J1q_1_1, J1q_1_2, J1q_1_3, J1q_2_0, J1q_2_1, J1q_2_2, J1q_2_3, J1q_3_0, J1q_3_1, J1q_3_2, J1q_3_3 = _quat_conjugate_jacobian(q0, q1, q2, q3)
    J3q_0_0, J3q_0_1, J3q_0_2, J3q_0_3, J3q_1_0, J3q_1_1, J3q_1_2, J3q_1_3, J3q_2_0, J3q_2_1, J3q_2_2, J3q_2_3 = _quat_rotate_jacobian_q(c0, c1, c2, c3, v0, v1, v2)
    D_o0_0 = J1q_0_0*J3q_0_0 + J1q_1_0*J3q_0_1 + J1q_2_0*J3q_0_2 + J1q_3_0*J3q_0_3
    D_o0_1 = J1q_0_1*J3q_0_0 + J1q_1_1*J3q_0_1 + J1q_2_1*J3q_0_2 + J1q_3_1*J3q_0_3
    D_o0_2 = J1q_0_2*J3q_0_0 + J1q_1_2*J3q_0_1 + J1q_2_2*J3q_0_2 + J1q_3_2*J3q_0_3
    D_o0_3 = J1q_0_3*J3q_0_0 + J1q_1_3*J3q_0_1 + J1q_2_3*J3q_0_2 + J1q_3_3*J3q_0_3
    D_o1_0 = J1q_0_0*J3q_1_0 + J1q_1_0*J3q_1_1 + J1q_2_0*J3q_1_2 + J1q_3_0*J3q_1_3
    D_o1_1 = J1q_0_1*J3q_1_0 + J1q_1_1*J3q_1_1 + J1q_2_1*J3q_1_2 + J1q_3_1*J3q_1_3
    D_o1_2 = J1q_0_2*J3q_1_0 + J1q_1_2*J3q_1_1 + J1q_2_2*J3q_1_2 + J1q_3_2*J3q_1_3
    D_o1_3 = J1q_0_3*J3q_1_0 + J1q_1_3*J3q_1_1 + J1q_2_3*J3q_1_2 + J1q_3_3*J3q_1_3
    D_o2_0 = J1q_0_0*J3q_2_0 + J1q_1_0*J3q_2_1 + J1q_2_0*J3q_2_2 + J1q_3_0*J3q_2_3
    D_o2_1 = J1q_0_1*J3q_2_0 + J1q_1_1*J3q_2_1 + J1q_2_1*J3q_2_2 + J1q_3_1*J3q_2_3
    D_o2_2 = J1q_0_2*J3q_2_0 + J1q_1_2*J3q_2_1 + J1q_2_2*J3q_2_2 + J1q_3_2*J3q_2_3
    D_o2_3 = J1q_0_3*J3q_2_0 + J1q_1_3*J3q_2_1 + J1q_2_3*J3q_2_2 + J1q_3_3*J3q_2_3
    return (D_o0_0, D_o0_1, D_o0_2, D_o0_3, D_o1_0, D_o1_1, D_o1_2, D_o1_3, D_o2_0, D_o2_1, D_o2_2, D_o2_3)


def quat_inverse_rotate_jacobian_q(q, v):
    """Jacobian of quat_inverse_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3) flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form extended off |q| = 1 as written (not homogeneous); the attitude-error form is quat_inverse_rotate_tangent_jacobian_q. Derived from quat_inverse_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q| = 1.  Seed equation: 33 (inverse).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x4 matrix, row-major semantics, d(v_rot) / dq, row-major (3 outputs x 4 inputs).
    """
    return _run("quat_inverse_rotate_jacobian_q", (q, v,))


# ---------------------------------------------------------------- quat_inverse_rotate_jacobian_v
def _quat_inverse_rotate_jacobian_v(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_inverse_rotate_jacobian_v: row-major input entries -> row-major outputs."""
    c0, c1, c2, c3 = _quat_conjugate(q0, q1, q2, q3)
    J2v_0_0, J2v_0_1, J2v_0_2, J2v_1_0, J2v_1_1, J2v_1_2, J2v_2_0, J2v_2_1, J2v_2_2 = _quat_rotate_jacobian_v(c0, c1, c2, c3, v0, v1, v2)
    return (J2v_0_0, J2v_0_1, J2v_0_2, J2v_1_0, J2v_1_1, J2v_1_2, J2v_2_0, J2v_2_1, J2v_2_2)


def quat_inverse_rotate_jacobian_v(q, v):
    """Jacobian of quat_inverse_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3) flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_inverse_rotate's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q| = 1.  Seed equation: 33 (inverse).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / dv, row-major (3 outputs x 3 inputs).
    """
    return _run("quat_inverse_rotate_jacobian_v", (q, v,))


# ---------------------------------------------------------------- quat_angle_jacobian_q0
def _quat_angle_jacobian_q0(q00, q01, q02, q03, q10, q11, q12, q13):
    """Scalar body of quat_angle_jacobian_q0: row-major input entries -> row-major outputs."""
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    J2p_0_0, J2p_0_1, J2p_0_2, J2p_0_3, J2p_1_0, J2p_1_1, J2p_1_2, J2p_1_3, J2p_2_0, J2p_2_1, J2p_2_2, J2p_2_3, J2p_3_0, J2p_3_1, J2p_3_2, J2p_3_3 = _quat_multiply_jacobian_p(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    zt0 = 2*d1
    zt1 = 2*d2
    zt2 = 2*d3
    D_d0_1 = -J2p_0_1
    D_d0_2 = -J2p_0_2
    D_d0_3 = -J2p_0_3
    D_d1_1 = -J2p_1_1
    D_d1_2 = -J2p_1_2
    D_d1_3 = -J2p_1_3
    D_d2_1 = -J2p_2_1
    D_d2_2 = -J2p_2_2
    D_d2_3 = -J2p_2_3
    D_d3_1 = -J2p_3_1
    D_d3_2 = -J2p_3_2
    D_d3_3 = -J2p_3_3
    vv = d1**2 + d2**2 + d3**2
    D_vv_0 = J2p_1_0*zt0 + J2p_2_0*zt1 + J2p_3_0*zt2
    D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2
    D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2
    D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2
    # select D_ang_0, D_ang_1, D_ang_2, D_ang_3, D_lock0: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum8) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum8) <= _FINITE_F64)  # finite input
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    zt3 = ca.sqrt(vv_safe0_2)
    zt4 = 1/(d0**2 + vv_safe0_2)
    zt5 = d0*zt4/zt3
    zt6 = 2*zt3*zt4
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    zt7 = ca.sqrt(vv_safe0_3)
    zt8 = 1/(d0**2 + vv_safe0_3)
    zt9 = 2*zt7*zt8
    zt10 = 1/zt7
    D_ang_0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, -D_vv_0*zt5 + 2*J2p_0_0*zt3*zt4, ca.if_else(cond0_3, D_vv_0*d0*zt10*zt8 - J2p_0_0*zt9, float("nan")))))
    D_ang_1 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_1*zt6 - D_vv_1*zt5, ca.if_else(cond0_3, -D_d0_1*zt9 + D_vv_1*d0*zt10*zt8, float("nan")))))
    D_ang_2 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_2*zt6 - D_vv_2*zt5, ca.if_else(cond0_3, -D_d0_2*zt9 + D_vv_2*d0*zt10*zt8, float("nan")))))
    D_ang_3 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_3*zt6 - D_vv_3*zt5, ca.if_else(cond0_3, -D_d0_3*zt9 + D_vv_3*d0*zt10*zt8, float("nan")))))
    D_lock0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, 0, ca.if_else(cond0_3, 0, 0))))
    return (D_ang_0 + D_lock0, D_ang_1 + D_lock0, D_ang_2 + D_lock0, D_ang_3 + D_lock0)


def quat_angle_jacobian_q0(q0, q1):
    """Jacobian of quat_angle with respect to q0: J[i, j] = d out_i / d q0_j, rows = angle (1) flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation form extended off |q0| = 1 as written (homogeneous of degree 0 in q0). Derived from quat_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 1x4 matrix, row-major semantics, d(angle) / dq0, row-major (1 outputs x 4 inputs).
    """
    return _run("quat_angle_jacobian_q0", (q0, q1,))


# ---------------------------------------------------------------- quat_angle_jacobian_q1
def _quat_angle_jacobian_q1(q00, q01, q02, q03, q10, q11, q12, q13):
    """Scalar body of quat_angle_jacobian_q1: row-major input entries -> row-major outputs."""
    sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    J2q_0_0, J2q_0_1, J2q_0_2, J2q_0_3, J2q_1_0, J2q_1_1, J2q_1_2, J2q_1_3, J2q_2_0, J2q_2_1, J2q_2_2, J2q_2_3, J2q_3_0, J2q_3_1, J2q_3_2, J2q_3_3 = _quat_multiply_jacobian_q(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    zt0 = 2*d1
    zt1 = 2*d2
    zt2 = 2*d3
    vv = d1**2 + d2**2 + d3**2
    D_vv_0 = J2q_1_0*zt0 + J2q_2_0*zt1 + J2q_3_0*zt2
    D_vv_1 = J2q_1_1*zt0 + J2q_2_1*zt1 + J2q_3_1*zt2
    D_vv_2 = J2q_1_2*zt0 + J2q_2_2*zt1 + J2q_3_2*zt2
    D_vv_3 = J2q_1_3*zt0 + J2q_2_3*zt1 + J2q_3_3*zt2
    # select D_ang_0, D_ang_1, D_ang_2, D_ang_3, D_lock0: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum8) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum8) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum8) <= _FINITE_F64)  # finite input
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    zt3 = ca.sqrt(vv_safe0_2)
    zt4 = 1/(d0**2 + vv_safe0_2)
    zt5 = d0*zt4/zt3
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    zt6 = ca.sqrt(vv_safe0_3)
    zt7 = 1/(d0**2 + vv_safe0_3)
    zt8 = 2*zt6*zt7
    zt9 = d0*zt7/zt6
    D_ang_0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, -D_vv_0*zt5 + 2*J2q_0_0*zt3*zt4, ca.if_else(cond0_3, D_vv_0*zt9 - J2q_0_0*zt8, float("nan")))))
    D_ang_1 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, -D_vv_1*zt5 + 2*J2q_0_1*zt3*zt4, ca.if_else(cond0_3, D_vv_1*zt9 - J2q_0_1*zt8, float("nan")))))
    D_ang_2 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, -D_vv_2*zt5 + 2*J2q_0_2*zt3*zt4, ca.if_else(cond0_3, D_vv_2*zt9 - J2q_0_2*zt8, float("nan")))))
    D_ang_3 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, -D_vv_3*zt5 + 2*J2q_0_3*zt3*zt4, ca.if_else(cond0_3, D_vv_3*zt9 - J2q_0_3*zt8, float("nan")))))
    D_lock0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, 0, ca.if_else(cond0_3, 0, 0))))
    return (D_ang_0 + D_lock0, D_ang_1 + D_lock0, D_ang_2 + D_lock0, D_ang_3 + D_lock0)


def quat_angle_jacobian_q1(q0, q1):
    """Jacobian of quat_angle with respect to q1: J[i, j] = d out_i / d q1_j, rows = angle (1) flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 1x4 matrix, row-major semantics, d(angle) / dq1, row-major (1 outputs x 4 inputs).
    """
    return _run("quat_angle_jacobian_q1", (q0, q1,))


# ---------------------------------------------------------------- dcm_angle_jacobian_R0
def _dcm_angle_jacobian_R0(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    """Scalar body of dcm_angle_jacobian_R0: row-major input entries -> row-major outputs."""
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    d0, d1, d2, d3 = _dcm_to_quat(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    J3R_0_0, J3R_0_1, J3R_0_2, J3R_0_3, J3R_0_4, J3R_0_5, J3R_0_6, J3R_0_7, J3R_0_8, J3R_1_0, J3R_1_1, J3R_1_2, J3R_1_3, J3R_1_4, J3R_1_5, J3R_1_6, J3R_1_7, J3R_1_8, J3R_2_0, J3R_2_1, J3R_2_2, J3R_2_3, J3R_2_4, J3R_2_5, J3R_2_6, J3R_2_7, J3R_2_8, J3R_3_0, J3R_3_1, J3R_3_2, J3R_3_3, J3R_3_4, J3R_3_5, J3R_3_6, J3R_3_7, J3R_3_8 = _dcm_to_quat_jacobian(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    zt0 = 2*d1
    zt1 = 2*d2
    zt2 = 2*d3
    D_d0_0 = J3R_0_0*R100 + J3R_0_1*R101 + J3R_0_2*R102
    D_d0_1 = J3R_0_3*R100 + J3R_0_4*R101 + J3R_0_5*R102
    D_d0_2 = J3R_0_6*R100 + J3R_0_7*R101 + J3R_0_8*R102
    D_d0_3 = J3R_0_0*R110 + J3R_0_1*R111 + J3R_0_2*R112
    D_d0_4 = J3R_0_3*R110 + J3R_0_4*R111 + J3R_0_5*R112
    D_d0_5 = J3R_0_6*R110 + J3R_0_7*R111 + J3R_0_8*R112
    D_d0_6 = J3R_0_0*R120 + J3R_0_1*R121 + J3R_0_2*R122
    D_d0_7 = J3R_0_3*R120 + J3R_0_4*R121 + J3R_0_5*R122
    D_d0_8 = J3R_0_6*R120 + J3R_0_7*R121 + J3R_0_8*R122
    D_d1_0 = J3R_1_0*R100 + J3R_1_1*R101 + J3R_1_2*R102
    D_d1_1 = J3R_1_3*R100 + J3R_1_4*R101 + J3R_1_5*R102
    D_d1_2 = J3R_1_6*R100 + J3R_1_7*R101 + J3R_1_8*R102
    D_d1_3 = J3R_1_0*R110 + J3R_1_1*R111 + J3R_1_2*R112
    D_d1_4 = J3R_1_3*R110 + J3R_1_4*R111 + J3R_1_5*R112
    D_d1_5 = J3R_1_6*R110 + J3R_1_7*R111 + J3R_1_8*R112
    D_d1_6 = J3R_1_0*R120 + J3R_1_1*R121 + J3R_1_2*R122
    D_d1_7 = J3R_1_3*R120 + J3R_1_4*R121 + J3R_1_5*R122
    D_d1_8 = J3R_1_6*R120 + J3R_1_7*R121 + J3R_1_8*R122
    D_d2_0 = J3R_2_0*R100 + J3R_2_1*R101 + J3R_2_2*R102
    D_d2_1 = J3R_2_3*R100 + J3R_2_4*R101 + J3R_2_5*R102
    D_d2_2 = J3R_2_6*R100 + J3R_2_7*R101 + J3R_2_8*R102
    D_d2_3 = J3R_2_0*R110 + J3R_2_1*R111 + J3R_2_2*R112
    D_d2_4 = J3R_2_3*R110 + J3R_2_4*R111 + J3R_2_5*R112
    D_d2_5 = J3R_2_6*R110 + J3R_2_7*R111 + J3R_2_8*R112
    D_d2_6 = J3R_2_0*R120 + J3R_2_1*R121 + J3R_2_2*R122
    D_d2_7 = J3R_2_3*R120 + J3R_2_4*R121 + J3R_2_5*R122
    D_d2_8 = J3R_2_6*R120 + J3R_2_7*R121 + J3R_2_8*R122
    D_d3_0 = J3R_3_0*R100 + J3R_3_1*R101 + J3R_3_2*R102
    D_d3_1 = J3R_3_3*R100 + J3R_3_4*R101 + J3R_3_5*R102
    D_d3_2 = J3R_3_6*R100 + J3R_3_7*R101 + J3R_3_8*R102
    D_d3_3 = J3R_3_0*R110 + J3R_3_1*R111 + J3R_3_2*R112
    D_d3_4 = J3R_3_3*R110 + J3R_3_4*R111 + J3R_3_5*R112
    D_d3_5 = J3R_3_6*R110 + J3R_3_7*R111 + J3R_3_8*R112
    D_d3_6 = J3R_3_0*R120 + J3R_3_1*R121 + J3R_3_2*R122
    D_d3_7 = J3R_3_3*R120 + J3R_3_4*R121 + J3R_3_5*R122
    D_d3_8 = J3R_3_6*R120 + J3R_3_7*R121 + J3R_3_8*R122
    vv = d1**2 + d2**2 + d3**2
    D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2
    D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2
    D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2
    D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2
    D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2
    D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2
    D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2
    D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2
    D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2
    # select D_ang_0, D_ang_1, D_ang_2, D_ang_3, D_ang_4, D_ang_5, D_ang_6, D_ang_7, D_ang_8, D_lock0: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum18) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum18) <= _FINITE_F64)  # finite input
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    zt3 = ca.sqrt(vv_safe0_2)
    zt4 = 1/(d0**2 + vv_safe0_2)
    zt5 = 2*zt3*zt4
    zt6 = d0*zt4/zt3
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    zt7 = ca.sqrt(vv_safe0_3)
    zt8 = 1/(d0**2 + vv_safe0_3)
    zt9 = 2*zt7*zt8
    zt10 = 1/zt7
    D_ang_0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_0*zt5 - D_vv_0*zt6, ca.if_else(cond0_3, -D_d0_0*zt9 + D_vv_0*d0*zt10*zt8, float("nan")))))
    D_ang_1 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_1*zt5 - D_vv_1*zt6, ca.if_else(cond0_3, -D_d0_1*zt9 + D_vv_1*d0*zt10*zt8, float("nan")))))
    D_ang_2 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_2*zt5 - D_vv_2*zt6, ca.if_else(cond0_3, -D_d0_2*zt9 + D_vv_2*d0*zt10*zt8, float("nan")))))
    D_ang_3 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_3*zt5 - D_vv_3*zt6, ca.if_else(cond0_3, -D_d0_3*zt9 + D_vv_3*d0*zt10*zt8, float("nan")))))
    D_ang_4 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_4*zt5 - D_vv_4*zt6, ca.if_else(cond0_3, -D_d0_4*zt9 + D_vv_4*d0*zt10*zt8, float("nan")))))
    D_ang_5 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_5*zt5 - D_vv_5*zt6, ca.if_else(cond0_3, -D_d0_5*zt9 + D_vv_5*d0*zt10*zt8, float("nan")))))
    D_ang_6 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_6*zt5 - D_vv_6*zt6, ca.if_else(cond0_3, -D_d0_6*zt9 + D_vv_6*d0*zt10*zt8, float("nan")))))
    D_ang_7 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_7*zt5 - D_vv_7*zt6, ca.if_else(cond0_3, -D_d0_7*zt9 + D_vv_7*d0*zt10*zt8, float("nan")))))
    D_ang_8 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_8*zt5 - D_vv_8*zt6, ca.if_else(cond0_3, -D_d0_8*zt9 + D_vv_8*d0*zt10*zt8, float("nan")))))
    D_lock0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, 0, ca.if_else(cond0_3, 0, 0))))
    return (D_ang_0 + D_lock0, D_ang_1 + D_lock0, D_ang_2 + D_lock0, D_ang_3 + D_lock0, D_ang_4 + D_lock0, D_ang_5 + D_lock0, D_ang_6 + D_lock0, D_ang_7 + D_lock0, D_ang_8 + D_lock0)


def dcm_angle_jacobian_R0(R0, R1):
    """Jacobian of dcm_angle with respect to R0: J[i, j] = d out_i / d R0_j, rows = angle (1) flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from dcm_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.  Seed equation: -.

    Args:
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 1x9 matrix, row-major semantics, d(angle) / dR0, row-major (1 outputs x 9 inputs).
    """
    return _run("dcm_angle_jacobian_R0", (R0, R1,))


# ---------------------------------------------------------------- dcm_angle_jacobian_R1
def _dcm_angle_jacobian_R1(R000, R001, R002, R010, R011, R012, R020, R021, R022, R100, R101, R102, R110, R111, R112, R120, R121, R122):
    """Scalar body of dcm_angle_jacobian_R1: row-major input entries -> row-major outputs."""
    sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122
    m0 = R000*R100 + R010*R110 + R020*R120
    m1 = R000*R101 + R010*R111 + R020*R121
    m2 = R000*R102 + R010*R112 + R020*R122
    m3 = R001*R100 + R011*R110 + R021*R120
    m4 = R001*R101 + R011*R111 + R021*R121
    m5 = R001*R102 + R011*R112 + R021*R122
    m6 = R002*R100 + R012*R110 + R022*R120
    m7 = R002*R101 + R012*R111 + R022*R121
    m8 = R002*R102 + R012*R112 + R022*R122
    d0, d1, d2, d3 = _dcm_to_quat(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    J3R_0_0, J3R_0_1, J3R_0_2, J3R_0_3, J3R_0_4, J3R_0_5, J3R_0_6, J3R_0_7, J3R_0_8, J3R_1_0, J3R_1_1, J3R_1_2, J3R_1_3, J3R_1_4, J3R_1_5, J3R_1_6, J3R_1_7, J3R_1_8, J3R_2_0, J3R_2_1, J3R_2_2, J3R_2_3, J3R_2_4, J3R_2_5, J3R_2_6, J3R_2_7, J3R_2_8, J3R_3_0, J3R_3_1, J3R_3_2, J3R_3_3, J3R_3_4, J3R_3_5, J3R_3_6, J3R_3_7, J3R_3_8 = _dcm_to_quat_jacobian(m0, m1, m2, m3, m4, m5, m6, m7, m8)
    zt0 = 2*d1
    zt1 = 2*d2
    zt2 = 2*d3
    D_d0_0 = J3R_0_0*R000 + J3R_0_3*R001 + J3R_0_6*R002
    D_d0_1 = J3R_0_1*R000 + J3R_0_4*R001 + J3R_0_7*R002
    D_d0_2 = J3R_0_2*R000 + J3R_0_5*R001 + J3R_0_8*R002
    D_d0_3 = J3R_0_0*R010 + J3R_0_3*R011 + J3R_0_6*R012
    D_d0_4 = J3R_0_1*R010 + J3R_0_4*R011 + J3R_0_7*R012
    D_d0_5 = J3R_0_2*R010 + J3R_0_5*R011 + J3R_0_8*R012
    D_d0_6 = J3R_0_0*R020 + J3R_0_3*R021 + J3R_0_6*R022
    D_d0_7 = J3R_0_1*R020 + J3R_0_4*R021 + J3R_0_7*R022
    D_d0_8 = J3R_0_2*R020 + J3R_0_5*R021 + J3R_0_8*R022
    D_d1_0 = J3R_1_0*R000 + J3R_1_3*R001 + J3R_1_6*R002
    D_d1_1 = J3R_1_1*R000 + J3R_1_4*R001 + J3R_1_7*R002
    D_d1_2 = J3R_1_2*R000 + J3R_1_5*R001 + J3R_1_8*R002
    D_d1_3 = J3R_1_0*R010 + J3R_1_3*R011 + J3R_1_6*R012
    D_d1_4 = J3R_1_1*R010 + J3R_1_4*R011 + J3R_1_7*R012
    D_d1_5 = J3R_1_2*R010 + J3R_1_5*R011 + J3R_1_8*R012
    D_d1_6 = J3R_1_0*R020 + J3R_1_3*R021 + J3R_1_6*R022
    D_d1_7 = J3R_1_1*R020 + J3R_1_4*R021 + J3R_1_7*R022
    D_d1_8 = J3R_1_2*R020 + J3R_1_5*R021 + J3R_1_8*R022
    D_d2_0 = J3R_2_0*R000 + J3R_2_3*R001 + J3R_2_6*R002
    D_d2_1 = J3R_2_1*R000 + J3R_2_4*R001 + J3R_2_7*R002
    D_d2_2 = J3R_2_2*R000 + J3R_2_5*R001 + J3R_2_8*R002
    D_d2_3 = J3R_2_0*R010 + J3R_2_3*R011 + J3R_2_6*R012
    D_d2_4 = J3R_2_1*R010 + J3R_2_4*R011 + J3R_2_7*R012
    D_d2_5 = J3R_2_2*R010 + J3R_2_5*R011 + J3R_2_8*R012
    D_d2_6 = J3R_2_0*R020 + J3R_2_3*R021 + J3R_2_6*R022
    D_d2_7 = J3R_2_1*R020 + J3R_2_4*R021 + J3R_2_7*R022
    D_d2_8 = J3R_2_2*R020 + J3R_2_5*R021 + J3R_2_8*R022
    D_d3_0 = J3R_3_0*R000 + J3R_3_3*R001 + J3R_3_6*R002
    D_d3_1 = J3R_3_1*R000 + J3R_3_4*R001 + J3R_3_7*R002
    D_d3_2 = J3R_3_2*R000 + J3R_3_5*R001 + J3R_3_8*R002
    D_d3_3 = J3R_3_0*R010 + J3R_3_3*R011 + J3R_3_6*R012
    D_d3_4 = J3R_3_1*R010 + J3R_3_4*R011 + J3R_3_7*R012
    D_d3_5 = J3R_3_2*R010 + J3R_3_5*R011 + J3R_3_8*R012
    D_d3_6 = J3R_3_0*R020 + J3R_3_3*R021 + J3R_3_6*R022
    D_d3_7 = J3R_3_1*R020 + J3R_3_4*R021 + J3R_3_7*R022
    D_d3_8 = J3R_3_2*R020 + J3R_3_5*R021 + J3R_3_8*R022
    vv = d1**2 + d2**2 + d3**2
    D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2
    D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2
    D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2
    D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2
    D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2
    D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2
    D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2
    D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2
    D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2
    # select D_ang_0, D_ang_1, D_ang_2, D_ang_3, D_ang_4, D_ang_5, D_ang_6, D_ang_7, D_ang_8, D_lock0: angle 0: no derivative | angle pi: no derivative | finite input, w < 0 | finite input | non-finite input: NaN
    cond0_0 = ca.logic_and((vv <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle 0: no derivative
    cond0_1 = ca.logic_and((ca.fabs(d0) <= 0), (ca.fabs(sum18) <= _FINITE_F64))  # angle pi: no derivative
    cond0_2 = ca.logic_and((d0 < 0), (ca.fabs(sum18) <= _FINITE_F64))  # finite input, w < 0
    cond0_3 = (ca.fabs(sum18) <= _FINITE_F64)  # finite input
    taken0_2 = ca.logic_and(cond0_2, ca.logic_not(ca.logic_or(cond0_0, cond0_1)))  # finite input, w < 0
    vv_safe0_2 = ca.if_else(taken0_2, vv, 1)
    zt3 = ca.sqrt(vv_safe0_2)
    zt4 = 1/(d0**2 + vv_safe0_2)
    zt5 = 2*zt3*zt4
    zt6 = d0*zt4/zt3
    taken0_3 = ca.logic_and(cond0_3, ca.logic_not(ca.logic_or(cond0_0, ca.logic_or(cond0_1, cond0_2))))  # finite input
    vv_safe0_3 = ca.if_else(taken0_3, vv, 1)
    zt7 = ca.sqrt(vv_safe0_3)
    zt8 = 1/(d0**2 + vv_safe0_3)
    zt9 = 2*zt7*zt8
    zt10 = 1/zt7
    D_ang_0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_0*zt5 - D_vv_0*zt6, ca.if_else(cond0_3, -D_d0_0*zt9 + D_vv_0*d0*zt10*zt8, float("nan")))))
    D_ang_1 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_1*zt5 - D_vv_1*zt6, ca.if_else(cond0_3, -D_d0_1*zt9 + D_vv_1*d0*zt10*zt8, float("nan")))))
    D_ang_2 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_2*zt5 - D_vv_2*zt6, ca.if_else(cond0_3, -D_d0_2*zt9 + D_vv_2*d0*zt10*zt8, float("nan")))))
    D_ang_3 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_3*zt5 - D_vv_3*zt6, ca.if_else(cond0_3, -D_d0_3*zt9 + D_vv_3*d0*zt10*zt8, float("nan")))))
    D_ang_4 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_4*zt5 - D_vv_4*zt6, ca.if_else(cond0_3, -D_d0_4*zt9 + D_vv_4*d0*zt10*zt8, float("nan")))))
    D_ang_5 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_5*zt5 - D_vv_5*zt6, ca.if_else(cond0_3, -D_d0_5*zt9 + D_vv_5*d0*zt10*zt8, float("nan")))))
    D_ang_6 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_6*zt5 - D_vv_6*zt6, ca.if_else(cond0_3, -D_d0_6*zt9 + D_vv_6*d0*zt10*zt8, float("nan")))))
    D_ang_7 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_7*zt5 - D_vv_7*zt6, ca.if_else(cond0_3, -D_d0_7*zt9 + D_vv_7*d0*zt10*zt8, float("nan")))))
    D_ang_8 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, D_d0_8*zt5 - D_vv_8*zt6, ca.if_else(cond0_3, -D_d0_8*zt9 + D_vv_8*d0*zt10*zt8, float("nan")))))
    D_lock0 = ca.if_else(cond0_0, float("nan"), ca.if_else(cond0_1, float("nan"), ca.if_else(cond0_2, 0, ca.if_else(cond0_3, 0, 0))))
    return (D_ang_0 + D_lock0, D_ang_1 + D_lock0, D_ang_2 + D_lock0, D_ang_3 + D_lock0, D_ang_4 + D_lock0, D_ang_5 + D_lock0, D_ang_6 + D_lock0, D_ang_7 + D_lock0, D_ang_8 + D_lock0)


def dcm_angle_jacobian_R1(R0, R1):
    """Jacobian of dcm_angle with respect to R1: J[i, j] = d out_i / d R1_j, rows = angle (1) flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation form as written off the rotations (it depends on the branch taken there); only J applied to tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from dcm_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: R0 orthonormal, det R0 = 1, R1 orthonormal, det R1 = 1.  Seed equation: -.

    Args:
        R0: 3x3 matrix, row-major semantics, rotation matrix, row-major.
        R1: 3x3 matrix, row-major semantics, rotation matrix, row-major.

    Returns:
        J: 1x9 matrix, row-major semantics, d(angle) / dR1, row-major (1 outputs x 9 inputs).
    """
    return _run("dcm_angle_jacobian_R1", (R0, R1,))


# ---------------------------------------------------------------- quat_slerp_jacobian_q0
def _quat_slerp_jacobian_q0(q00, q01, q02, q03, q10, q11, q12, q13, t):
    """Scalar body of quat_slerp_jacobian_q0: row-major input entries -> row-major outputs."""
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    J1p_0_0, J1p_0_1, J1p_0_2, J1p_0_3, J1p_1_0, J1p_1_1, J1p_1_2, J1p_1_3, J1p_2_0, J1p_2_1, J1p_2_2, J1p_2_3, J1p_3_0, J1p_3_1, J1p_3_2, J1p_3_3 = _quat_multiply_jacobian_p(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    D_d0_1 = -J1p_0_1
    D_d0_2 = -J1p_0_2
    D_d0_3 = -J1p_0_3
    D_d1_1 = -J1p_1_1
    D_d1_2 = -J1p_1_2
    D_d1_3 = -J1p_1_3
    D_d2_1 = -J1p_2_1
    D_d2_2 = -J1p_2_2
    D_d2_3 = -J1p_2_3
    D_d3_1 = -J1p_3_1
    D_d3_2 = -J1p_3_2
    D_d3_3 = -J1p_3_3
    p0, p1, p2 = _quat_to_rotvec(d0, d1, d2, d3)
    J4q_0_0, J4q_0_1, J4q_0_2, J4q_0_3, J4q_1_0, J4q_1_1, J4q_1_2, J4q_1_3, J4q_2_0, J4q_2_1, J4q_2_2, J4q_2_3 = _quat_to_rotvec_jacobian(d0, d1, d2, d3)
    D_p0_0 = J1p_0_0*J4q_0_0 + J1p_1_0*J4q_0_1 + J1p_2_0*J4q_0_2 + J1p_3_0*J4q_0_3
    D_p0_1 = D_d0_1*J4q_0_0 + D_d1_1*J4q_0_1 + D_d2_1*J4q_0_2 + D_d3_1*J4q_0_3
    D_p0_2 = D_d0_2*J4q_0_0 + D_d1_2*J4q_0_1 + D_d2_2*J4q_0_2 + D_d3_2*J4q_0_3
    D_p0_3 = D_d0_3*J4q_0_0 + D_d1_3*J4q_0_1 + D_d2_3*J4q_0_2 + D_d3_3*J4q_0_3
    D_p1_0 = J1p_0_0*J4q_1_0 + J1p_1_0*J4q_1_1 + J1p_2_0*J4q_1_2 + J1p_3_0*J4q_1_3
    D_p1_1 = D_d0_1*J4q_1_0 + D_d1_1*J4q_1_1 + D_d2_1*J4q_1_2 + D_d3_1*J4q_1_3
    D_p1_2 = D_d0_2*J4q_1_0 + D_d1_2*J4q_1_1 + D_d2_2*J4q_1_2 + D_d3_2*J4q_1_3
    D_p1_3 = D_d0_3*J4q_1_0 + D_d1_3*J4q_1_1 + D_d2_3*J4q_1_2 + D_d3_3*J4q_1_3
    D_p2_0 = J1p_0_0*J4q_2_0 + J1p_1_0*J4q_2_1 + J1p_2_0*J4q_2_2 + J1p_3_0*J4q_2_3
    D_p2_1 = D_d0_1*J4q_2_0 + D_d1_1*J4q_2_1 + D_d2_1*J4q_2_2 + D_d3_1*J4q_2_3
    D_p2_2 = D_d0_2*J4q_2_0 + D_d1_2*J4q_2_1 + D_d2_2*J4q_2_2 + D_d3_2*J4q_2_3
    D_p2_3 = D_d0_3*J4q_2_0 + D_d1_3*J4q_2_1 + D_d2_3*J4q_2_2 + D_d3_3*J4q_2_3
    e0, e1, e2, e3 = _rotvec_to_quat(p0*t, p1*t, p2*t)
    J7phi_0_0, J7phi_0_1, J7phi_0_2, J7phi_1_0, J7phi_1_1, J7phi_1_2, J7phi_2_0, J7phi_2_1, J7phi_2_2, J7phi_3_0, J7phi_3_1, J7phi_3_2 = _rotvec_to_quat_jacobian(p0*t, p1*t, p2*t)
    zt0 = J7phi_0_0*t
    zt1 = J7phi_0_1*t
    zt2 = J7phi_0_2*t
    zt3 = J7phi_1_0*t
    zt4 = J7phi_1_1*t
    zt5 = J7phi_1_2*t
    zt6 = J7phi_2_0*t
    zt7 = J7phi_2_1*t
    zt8 = J7phi_2_2*t
    zt9 = J7phi_3_0*t
    zt10 = J7phi_3_1*t
    zt11 = J7phi_3_2*t
    D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2
    D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2
    D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2
    D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2
    D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5
    D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5
    D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5
    D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5
    D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8
    D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8
    D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8
    D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8
    D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11
    D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11
    D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11
    D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11
    J10p_0_0, J10p_0_1, J10p_0_2, J10p_0_3, J10p_1_0, J10p_1_1, J10p_1_2, J10p_1_3, J10p_2_0, J10p_2_1, J10p_2_2, J10p_2_3, J10p_3_0, J10p_3_1, J10p_3_2, J10p_3_3 = _quat_multiply_jacobian_p(q00, q01, q02, q03, e0, e1, e2, e3)
    J11q_0_0, J11q_0_1, J11q_0_2, J11q_0_3, J11q_1_0, J11q_1_1, J11q_1_2, J11q_1_3, J11q_2_0, J11q_2_1, J11q_2_2, J11q_2_3, J11q_3_0, J11q_3_1, J11q_3_2, J11q_3_3 = _quat_multiply_jacobian_q(q00, q01, q02, q03, e0, e1, e2, e3)
    D_r0_0 = D_e0_0*J11q_0_0 + D_e1_0*J11q_0_1 + D_e2_0*J11q_0_2 + D_e3_0*J11q_0_3 + J10p_0_0
    D_r0_1 = D_e0_1*J11q_0_0 + D_e1_1*J11q_0_1 + D_e2_1*J11q_0_2 + D_e3_1*J11q_0_3 + J10p_0_1
    D_r0_2 = D_e0_2*J11q_0_0 + D_e1_2*J11q_0_1 + D_e2_2*J11q_0_2 + D_e3_2*J11q_0_3 + J10p_0_2
    D_r0_3 = D_e0_3*J11q_0_0 + D_e1_3*J11q_0_1 + D_e2_3*J11q_0_2 + D_e3_3*J11q_0_3 + J10p_0_3
    D_r1_0 = D_e0_0*J11q_1_0 + D_e1_0*J11q_1_1 + D_e2_0*J11q_1_2 + D_e3_0*J11q_1_3 + J10p_1_0
    D_r1_1 = D_e0_1*J11q_1_0 + D_e1_1*J11q_1_1 + D_e2_1*J11q_1_2 + D_e3_1*J11q_1_3 + J10p_1_1
    D_r1_2 = D_e0_2*J11q_1_0 + D_e1_2*J11q_1_1 + D_e2_2*J11q_1_2 + D_e3_2*J11q_1_3 + J10p_1_2
    D_r1_3 = D_e0_3*J11q_1_0 + D_e1_3*J11q_1_1 + D_e2_3*J11q_1_2 + D_e3_3*J11q_1_3 + J10p_1_3
    D_r2_0 = D_e0_0*J11q_2_0 + D_e1_0*J11q_2_1 + D_e2_0*J11q_2_2 + D_e3_0*J11q_2_3 + J10p_2_0
    D_r2_1 = D_e0_1*J11q_2_0 + D_e1_1*J11q_2_1 + D_e2_1*J11q_2_2 + D_e3_1*J11q_2_3 + J10p_2_1
    D_r2_2 = D_e0_2*J11q_2_0 + D_e1_2*J11q_2_1 + D_e2_2*J11q_2_2 + D_e3_2*J11q_2_3 + J10p_2_2
    D_r2_3 = D_e0_3*J11q_2_0 + D_e1_3*J11q_2_1 + D_e2_3*J11q_2_2 + D_e3_3*J11q_2_3 + J10p_2_3
    D_r3_0 = D_e0_0*J11q_3_0 + D_e1_0*J11q_3_1 + D_e2_0*J11q_3_2 + D_e3_0*J11q_3_3 + J10p_3_0
    D_r3_1 = D_e0_1*J11q_3_0 + D_e1_1*J11q_3_1 + D_e2_1*J11q_3_2 + D_e3_1*J11q_3_3 + J10p_3_1
    D_r3_2 = D_e0_2*J11q_3_0 + D_e1_2*J11q_3_1 + D_e2_2*J11q_3_2 + D_e3_2*J11q_3_3 + J10p_3_2
    D_r3_3 = D_e0_3*J11q_3_0 + D_e1_3*J11q_3_1 + D_e2_3*J11q_3_2 + D_e3_3*J11q_3_3 + J10p_3_3
    return (D_r0_0, D_r0_1, D_r0_2, D_r0_3, D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r2_0, D_r2_1, D_r2_2, D_r2_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3)


def quat_slerp_jacobian_q0(q0, q1, t):
    """Jacobian of quat_slerp with respect to q0: J[i, j] = d out_i / d q0_j, rows = q (4) flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation form extended off |q0| = 1 as written (homogeneous of degree 1 in q0). Derived from quat_slerp's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1, all finite t.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        t: 1x1 scalar, interpolation parameter (0: q0, 1: q1; outside extrapolates).

    Returns:
        J: 4x4 matrix, row-major semantics, d(q) / dq0, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_slerp_jacobian_q0", (q0, q1, t,))


# ---------------------------------------------------------------- quat_slerp_jacobian_q1
def _quat_slerp_jacobian_q1(q00, q01, q02, q03, q10, q11, q12, q13, t):
    """Scalar body of quat_slerp_jacobian_q1: row-major input entries -> row-major outputs."""
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    J1q_0_0, J1q_0_1, J1q_0_2, J1q_0_3, J1q_1_0, J1q_1_1, J1q_1_2, J1q_1_3, J1q_2_0, J1q_2_1, J1q_2_2, J1q_2_3, J1q_3_0, J1q_3_1, J1q_3_2, J1q_3_3 = _quat_multiply_jacobian_q(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec(d0, d1, d2, d3)
    J3q_0_0, J3q_0_1, J3q_0_2, J3q_0_3, J3q_1_0, J3q_1_1, J3q_1_2, J3q_1_3, J3q_2_0, J3q_2_1, J3q_2_2, J3q_2_3 = _quat_to_rotvec_jacobian(d0, d1, d2, d3)
    D_p0_0 = J1q_0_0*J3q_0_0 + J1q_1_0*J3q_0_1 + J1q_2_0*J3q_0_2 + J1q_3_0*J3q_0_3
    D_p0_1 = J1q_0_1*J3q_0_0 + J1q_1_1*J3q_0_1 + J1q_2_1*J3q_0_2 + J1q_3_1*J3q_0_3
    D_p0_2 = J1q_0_2*J3q_0_0 + J1q_1_2*J3q_0_1 + J1q_2_2*J3q_0_2 + J1q_3_2*J3q_0_3
    D_p0_3 = J1q_0_3*J3q_0_0 + J1q_1_3*J3q_0_1 + J1q_2_3*J3q_0_2 + J1q_3_3*J3q_0_3
    D_p1_0 = J1q_0_0*J3q_1_0 + J1q_1_0*J3q_1_1 + J1q_2_0*J3q_1_2 + J1q_3_0*J3q_1_3
    D_p1_1 = J1q_0_1*J3q_1_0 + J1q_1_1*J3q_1_1 + J1q_2_1*J3q_1_2 + J1q_3_1*J3q_1_3
    D_p1_2 = J1q_0_2*J3q_1_0 + J1q_1_2*J3q_1_1 + J1q_2_2*J3q_1_2 + J1q_3_2*J3q_1_3
    D_p1_3 = J1q_0_3*J3q_1_0 + J1q_1_3*J3q_1_1 + J1q_2_3*J3q_1_2 + J1q_3_3*J3q_1_3
    D_p2_0 = J1q_0_0*J3q_2_0 + J1q_1_0*J3q_2_1 + J1q_2_0*J3q_2_2 + J1q_3_0*J3q_2_3
    D_p2_1 = J1q_0_1*J3q_2_0 + J1q_1_1*J3q_2_1 + J1q_2_1*J3q_2_2 + J1q_3_1*J3q_2_3
    D_p2_2 = J1q_0_2*J3q_2_0 + J1q_1_2*J3q_2_1 + J1q_2_2*J3q_2_2 + J1q_3_2*J3q_2_3
    D_p2_3 = J1q_0_3*J3q_2_0 + J1q_1_3*J3q_2_1 + J1q_2_3*J3q_2_2 + J1q_3_3*J3q_2_3
    e0, e1, e2, e3 = _rotvec_to_quat(p0*t, p1*t, p2*t)
    J6phi_0_0, J6phi_0_1, J6phi_0_2, J6phi_1_0, J6phi_1_1, J6phi_1_2, J6phi_2_0, J6phi_2_1, J6phi_2_2, J6phi_3_0, J6phi_3_1, J6phi_3_2 = _rotvec_to_quat_jacobian(p0*t, p1*t, p2*t)
    zt0 = J6phi_0_0*t
    zt1 = J6phi_0_1*t
    zt2 = J6phi_0_2*t
    zt3 = J6phi_1_0*t
    zt4 = J6phi_1_1*t
    zt5 = J6phi_1_2*t
    zt6 = J6phi_2_0*t
    zt7 = J6phi_2_1*t
    zt8 = J6phi_2_2*t
    zt9 = J6phi_3_0*t
    zt10 = J6phi_3_1*t
    zt11 = J6phi_3_2*t
    D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2
    D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2
    D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2
    D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2
    D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5
    D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5
    D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5
    D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5
    D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8
    D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8
    D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8
    D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8
    D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11
    D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11
    D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11
    D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11
    J9q_0_0, J9q_0_1, J9q_0_2, J9q_0_3, J9q_1_0, J9q_1_1, J9q_1_2, J9q_1_3, J9q_2_0, J9q_2_1, J9q_2_2, J9q_2_3, J9q_3_0, J9q_3_1, J9q_3_2, J9q_3_3 = _quat_multiply_jacobian_q(q00, q01, q02, q03, e0, e1, e2, e3)
    D_r0_0 = D_e0_0*J9q_0_0 + D_e1_0*J9q_0_1 + D_e2_0*J9q_0_2 + D_e3_0*J9q_0_3
    D_r0_1 = D_e0_1*J9q_0_0 + D_e1_1*J9q_0_1 + D_e2_1*J9q_0_2 + D_e3_1*J9q_0_3
    D_r0_2 = D_e0_2*J9q_0_0 + D_e1_2*J9q_0_1 + D_e2_2*J9q_0_2 + D_e3_2*J9q_0_3
    D_r0_3 = D_e0_3*J9q_0_0 + D_e1_3*J9q_0_1 + D_e2_3*J9q_0_2 + D_e3_3*J9q_0_3
    D_r1_0 = D_e0_0*J9q_1_0 + D_e1_0*J9q_1_1 + D_e2_0*J9q_1_2 + D_e3_0*J9q_1_3
    D_r1_1 = D_e0_1*J9q_1_0 + D_e1_1*J9q_1_1 + D_e2_1*J9q_1_2 + D_e3_1*J9q_1_3
    D_r1_2 = D_e0_2*J9q_1_0 + D_e1_2*J9q_1_1 + D_e2_2*J9q_1_2 + D_e3_2*J9q_1_3
    D_r1_3 = D_e0_3*J9q_1_0 + D_e1_3*J9q_1_1 + D_e2_3*J9q_1_2 + D_e3_3*J9q_1_3
    D_r2_0 = D_e0_0*J9q_2_0 + D_e1_0*J9q_2_1 + D_e2_0*J9q_2_2 + D_e3_0*J9q_2_3
    D_r2_1 = D_e0_1*J9q_2_0 + D_e1_1*J9q_2_1 + D_e2_1*J9q_2_2 + D_e3_1*J9q_2_3
    D_r2_2 = D_e0_2*J9q_2_0 + D_e1_2*J9q_2_1 + D_e2_2*J9q_2_2 + D_e3_2*J9q_2_3
    D_r2_3 = D_e0_3*J9q_2_0 + D_e1_3*J9q_2_1 + D_e2_3*J9q_2_2 + D_e3_3*J9q_2_3
    D_r3_0 = D_e0_0*J9q_3_0 + D_e1_0*J9q_3_1 + D_e2_0*J9q_3_2 + D_e3_0*J9q_3_3
    D_r3_1 = D_e0_1*J9q_3_0 + D_e1_1*J9q_3_1 + D_e2_1*J9q_3_2 + D_e3_1*J9q_3_3
    D_r3_2 = D_e0_2*J9q_3_0 + D_e1_2*J9q_3_1 + D_e2_2*J9q_3_2 + D_e3_2*J9q_3_3
    D_r3_3 = D_e0_3*J9q_3_0 + D_e1_3*J9q_3_1 + D_e2_3*J9q_3_2 + D_e3_3*J9q_3_3
    return (D_r0_0, D_r0_1, D_r0_2, D_r0_3, D_r1_0, D_r1_1, D_r1_2, D_r1_3, D_r2_0, D_r2_1, D_r2_2, D_r2_3, D_r3_0, D_r3_1, D_r3_2, D_r3_3)


def quat_slerp_jacobian_q1(q0, q1, t):
    """Jacobian of quat_slerp with respect to q1: J[i, j] = d out_i / d q1_j, rows = q (4) flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_slerp's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1, all finite t.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        t: 1x1 scalar, interpolation parameter (0: q0, 1: q1; outside extrapolates).

    Returns:
        J: 4x4 matrix, row-major semantics, d(q) / dq1, row-major (4 outputs x 4 inputs).
    """
    return _run("quat_slerp_jacobian_q1", (q0, q1, t,))


# ---------------------------------------------------------------- quat_slerp_jacobian_t
def _quat_slerp_jacobian_t(q00, q01, q02, q03, q10, q11, q12, q13, t):
    """Scalar body of quat_slerp_jacobian_t: row-major input entries -> row-major outputs."""
    d0, d1, d2, d3 = _quat_multiply(q00, -q01, -q02, -q03, q10, q11, q12, q13)
    p0, p1, p2 = _quat_to_rotvec(d0, d1, d2, d3)
    e0, e1, e2, e3 = _rotvec_to_quat(p0*t, p1*t, p2*t)
    J3phi_0_0, J3phi_0_1, J3phi_0_2, J3phi_1_0, J3phi_1_1, J3phi_1_2, J3phi_2_0, J3phi_2_1, J3phi_2_2, J3phi_3_0, J3phi_3_1, J3phi_3_2 = _rotvec_to_quat_jacobian(p0*t, p1*t, p2*t)
    D_e0_0 = J3phi_0_0*p0 + J3phi_0_1*p1 + J3phi_0_2*p2
    D_e1_0 = J3phi_1_0*p0 + J3phi_1_1*p1 + J3phi_1_2*p2
    D_e2_0 = J3phi_2_0*p0 + J3phi_2_1*p1 + J3phi_2_2*p2
    D_e3_0 = J3phi_3_0*p0 + J3phi_3_1*p1 + J3phi_3_2*p2
    J6q_0_0, J6q_0_1, J6q_0_2, J6q_0_3, J6q_1_0, J6q_1_1, J6q_1_2, J6q_1_3, J6q_2_0, J6q_2_1, J6q_2_2, J6q_2_3, J6q_3_0, J6q_3_1, J6q_3_2, J6q_3_3 = _quat_multiply_jacobian_q(q00, q01, q02, q03, e0, e1, e2, e3)
    D_r0_0 = D_e0_0*J6q_0_0 + D_e1_0*J6q_0_1 + D_e2_0*J6q_0_2 + D_e3_0*J6q_0_3
    D_r1_0 = D_e0_0*J6q_1_0 + D_e1_0*J6q_1_1 + D_e2_0*J6q_1_2 + D_e3_0*J6q_1_3
    D_r2_0 = D_e0_0*J6q_2_0 + D_e1_0*J6q_2_1 + D_e2_0*J6q_2_2 + D_e3_0*J6q_2_3
    D_r3_0 = D_e0_0*J6q_3_0 + D_e1_0*J6q_3_1 + D_e2_0*J6q_3_2 + D_e3_0*J6q_3_3
    return (D_r0_0, D_r1_0, D_r2_0, D_r3_0)


def quat_slerp_jacobian_t(q0, q1, t):
    """Jacobian of quat_slerp with respect to t: J[i, j] = d out_i / d t_j, rows = q (4) flattened row-major, columns = t flattened row-major; d/dt. Derived from quat_slerp's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q0| = 1, |q1| = 1, all finite t.  Seed equation: -.

    Args:
        q0: 4x1 column vector, unit quaternion [w, x, y, z].
        q1: 4x1 column vector, unit quaternion [w, x, y, z].
        t: 1x1 scalar, interpolation parameter (0: q0, 1: q1; outside extrapolates).

    Returns:
        J: 4x1 column vector, d(q) / dt, row-major (4 outputs x 1 inputs).
    """
    return _run("quat_slerp_jacobian_t", (q0, q1, t,))


# ---------------------------------------------------------------- quat_from_two_vectors_jacobian_a
def _quat_from_two_vectors_jacobian_a(a0, a1, a2, b0, b1, b2):
    """Scalar body of quat_from_two_vectors_jacobian_a: row-major input entries -> row-major outputs."""
    ma = ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4
    zt0 = 1/ma
    mb = ca.fabs(b0)/4 + ca.fabs(b1)/4 + ca.fabs(b2)/4
    zt1 = 1/mb
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    zt2 = sa0**2 + sa1**2 + sa2**2
    zt3 = 1/zt2
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    D_sa0_0 = zt0
    D_sa1_1 = zt0
    D_sa2_2 = zt0
    ia = 1/ca.sqrt(zt2)
    zt4 = ia*sa0
    zt5 = ia*sa1
    zt6 = ia*sa2
    ib = 1/ca.sqrt(sb0**2 + sb1**2 + sb2**2)
    D_ia_0 = -D_sa0_0*zt3*zt4
    D_ia_1 = -D_sa1_1*zt3*zt5
    D_ia_2 = -D_sa2_2*zt3*zt6
    u0 = zt4
    u1 = zt5
    u2 = zt6
    w0 = ib*sb0
    w1 = ib*sb1
    w2 = ib*sb2
    D_u0_0 = D_ia_0*sa0 + D_sa0_0*ia
    D_u0_1 = D_ia_1*sa0
    D_u0_2 = D_ia_2*sa0
    D_u1_0 = D_ia_0*sa1
    D_u1_1 = D_ia_1*sa1 + D_sa1_1*ia
    D_u1_2 = D_ia_2*sa1
    D_u2_0 = D_ia_0*sa2
    D_u2_1 = D_ia_1*sa2
    D_u2_2 = D_ia_2*sa2 + D_sa2_2*ia
    x0 = u1*w2 - u2*w1
    zt7 = 2*x0
    x1 = -u0*w2 + u2*w0
    zt8 = 2*x1
    x2 = u0*w1 - u1*w0
    zt9 = 2*x2
    c = u0*w0 + u1*w1 + u2*w2
    D_x0_0 = D_u1_0*w2 - D_u2_0*w1
    D_x0_1 = D_u1_1*w2 - D_u2_1*w1
    D_x0_2 = D_u1_2*w2 - D_u2_2*w1
    D_x1_0 = -D_u0_0*w2 + D_u2_0*w0
    D_x1_1 = -D_u0_1*w2 + D_u2_1*w0
    D_x1_2 = -D_u0_2*w2 + D_u2_2*w0
    D_x2_0 = D_u0_0*w1 - D_u1_0*w0
    D_x2_1 = D_u0_1*w1 - D_u1_1*w0
    D_x2_2 = D_u0_2*w1 - D_u1_2*w0
    D_c_0 = D_u0_0*w0 + D_u1_0*w1 + D_u2_0*w2
    D_c_1 = D_u0_1*w0 + D_u1_1*w1 + D_u2_1*w2
    D_c_2 = D_u0_2*w0 + D_u1_2*w1 + D_u2_2*w2
    s2 = x0**2 + x1**2 + x2**2
    D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9
    D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9
    D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9
    # select n0, n1, n2: x smallest | y smallest | z smallest
    cond0_0 = ca.logic_and((ca.fabs(u0) <= ca.fabs(u1)), (ca.fabs(u0) <= ca.fabs(u2)))  # x smallest
    cond0_1 = (ca.fabs(u1) <= ca.fabs(u2))  # y smallest
    n0 = ca.if_else(cond0_0, 0, ca.if_else(cond0_1, -u2, u1))
    n1 = ca.if_else(cond0_0, u2, ca.if_else(cond0_1, 0, -u0))
    n2 = ca.if_else(cond0_0, -u1, ca.if_else(cond0_1, u0, 0))
    # select D_n0_0, D_n0_1, D_n0_2, D_n1_0, D_n1_1, D_n1_2, D_n2_0, D_n2_1, D_n2_2: x smallest | y smallest | z smallest
    cond1_0 = ca.logic_and((ca.fabs(u0) <= ca.fabs(u1)), (ca.fabs(u0) <= ca.fabs(u2)))  # x smallest
    cond1_1 = (ca.fabs(u1) <= ca.fabs(u2))  # y smallest
    D_n0_0 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, -D_u2_0, D_u1_0))
    D_n0_1 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, -D_u2_1, D_u1_1))
    D_n0_2 = ca.if_else(cond1_0, 0, ca.if_else(cond1_1, -D_u2_2, D_u1_2))
    D_n1_0 = ca.if_else(cond1_0, D_u2_0, ca.if_else(cond1_1, 0, -D_u0_0))
    D_n1_1 = ca.if_else(cond1_0, D_u2_1, ca.if_else(cond1_1, 0, -D_u0_1))
    D_n1_2 = ca.if_else(cond1_0, D_u2_2, ca.if_else(cond1_1, 0, -D_u0_2))
    D_n2_0 = ca.if_else(cond1_0, -D_u1_0, ca.if_else(cond1_1, D_u0_0, 0))
    D_n2_1 = ca.if_else(cond1_0, -D_u1_1, ca.if_else(cond1_1, D_u0_1, 0))
    D_n2_2 = ca.if_else(cond1_0, -D_u1_2, ca.if_else(cond1_1, D_u0_2, 0))
    pn = 1/ca.sqrt(n0**2 + n1**2 + n2**2)
    # select qw, D_root0: angle <= 90 degrees | angle > 90 degrees
    cond2_0 = (c >= 0)  # angle <= 90 degrees
    c_safe2_0 = ca.if_else(cond2_0, c, 1)
    taken2_1 = ca.logic_not(cond2_0)  # angle > 90 degrees
    c_safe2_1 = ca.if_else(taken2_1, c, -1)
    s2_safe2_1 = ca.if_else(taken2_1, s2, 1)
    zt10 = ca.sqrt(2 - 2*c_safe2_1)
    qw = ca.if_else(cond2_0, ca.sqrt(c_safe2_0/2 + 1/2), ca.sqrt(s2_safe2_1)/zt10)
    D_root0 = ca.if_else(cond2_0, 1, zt10)
    # select D_qw_0, D_qw_1, D_qw_2: angle <= 90 degrees | angle > 90 degrees
    cond3_0 = (c >= 0)  # angle <= 90 degrees
    c_safe3_0 = ca.if_else(cond3_0, c, 1)
    zt11 = qw/(4*(c_safe3_0/2 + 1/2))
    taken3_1 = ca.logic_not(cond3_0)  # angle > 90 degrees
    s2_safe3_1 = ca.if_else(taken3_1, s2, 1)
    zt12 = ca.sqrt(s2_safe3_1)
    zt13 = zt12/D_root0**3
    zt14 = 1/(2*D_root0*zt12)
    D_qw_0 = ca.if_else(cond3_0, D_c_0*zt11, D_c_0*zt13 + D_s2_0*zt14)
    D_qw_1 = ca.if_else(cond3_0, D_c_1*zt11, D_c_1*zt13 + D_s2_1*zt14)
    D_qw_2 = ca.if_else(cond3_0, D_c_2*zt11, D_c_2*zt13 + D_s2_2*zt14)
    # select D_qa0_0, D_qa0_1, D_qa0_2, D_qa1_0, D_qa1_1, D_qa1_2, D_qa2_0, D_qa2_1, D_qa2_2, D_qa3_0, D_qa3_1, D_qa3_2: antiparallel | general
    cond4_0 = ca.logic_and((c < 0), (s2 < _ANTIPARALLEL_F64))  # antiparallel
    zt15 = 2*n0
    zt16 = 2*n1
    zt17 = 2*n2
    zt18 = D_n0_0*zt15 + D_n1_0*zt16 + D_n2_0*zt17
    zt19 = pn/(2*(n0**2 + n1**2 + n2**2))
    zt20 = n0*zt19
    zt21 = D_n0_1*zt15 + D_n1_1*zt16 + D_n2_1*zt17
    zt22 = D_n0_2*zt15 + D_n1_2*zt16 + D_n2_2*zt17
    zt23 = n1*zt19
    zt24 = n2*zt19
    taken4_1 = ca.logic_not(cond4_0)  # general
    qw_safe4_1 = ca.if_else(taken4_1, qw, 1)
    zt25 = 1/qw_safe4_1
    zt26 = 1/(2*qw_safe4_1**2)
    zt27 = x0*zt26
    zt28 = x1*zt26
    zt29 = x2*zt26
    D_qa0_0 = ca.if_else(cond4_0, 0, D_qw_0)
    D_qa0_1 = ca.if_else(cond4_0, 0, D_qw_1)
    D_qa0_2 = ca.if_else(cond4_0, 0, D_qw_2)
    D_qa1_0 = ca.if_else(cond4_0, D_n0_0*pn - zt18*zt20, -D_qw_0*zt27 + D_x0_0*zt25/2)
    D_qa1_1 = ca.if_else(cond4_0, D_n0_1*pn - zt20*zt21, -D_qw_1*zt27 + D_x0_1*zt25/2)
    D_qa1_2 = ca.if_else(cond4_0, D_n0_2*pn - zt20*zt22, -D_qw_2*zt27 + D_x0_2*zt25/2)
    D_qa2_0 = ca.if_else(cond4_0, D_n1_0*pn - zt18*zt23, -D_qw_0*zt28 + D_x1_0*zt25/2)
    D_qa2_1 = ca.if_else(cond4_0, D_n1_1*pn - zt21*zt23, -D_qw_1*zt28 + D_x1_1*zt25/2)
    D_qa2_2 = ca.if_else(cond4_0, D_n1_2*pn - zt22*zt23, -D_qw_2*zt28 + D_x1_2*zt25/2)
    D_qa3_0 = ca.if_else(cond4_0, D_n2_0*pn - zt18*zt24, -D_qw_0*zt29 + D_x2_0*zt25/2)
    D_qa3_1 = ca.if_else(cond4_0, D_n2_1*pn - zt21*zt24, -D_qw_1*zt29 + D_x2_1*zt25/2)
    D_qa3_2 = ca.if_else(cond4_0, D_n2_2*pn - zt22*zt24, -D_qw_2*zt29 + D_x2_2*zt25/2)
    return (D_qa0_0, D_qa0_1, D_qa0_2, D_qa1_0, D_qa1_1, D_qa1_2, D_qa2_0, D_qa2_1, D_qa2_2, D_qa3_0, D_qa3_1, D_qa3_2)


def quat_from_two_vectors_jacobian_a(a, b):
    """Jacobian of quat_from_two_vectors with respect to a: J[i, j] = d out_i / d a_j, rows = q (4) flattened row-major, columns = a flattened row-major; ambient: d/da in R^3; the result is homogeneous of degree 0, so J a = 0. Derived from quat_from_two_vectors's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: a != 0 (any finite scale), b != 0 (any finite scale).  Seed equation: -.

    Args:
        a: 3x1 column vector, non-zero vector.
        b: 3x1 column vector, non-zero vector.

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / da, row-major (4 outputs x 3 inputs).
    """
    return _run("quat_from_two_vectors_jacobian_a", (a, b,))


# ---------------------------------------------------------------- quat_from_two_vectors_jacobian_b
def _quat_from_two_vectors_jacobian_b(a0, a1, a2, b0, b1, b2):
    """Scalar body of quat_from_two_vectors_jacobian_b: row-major input entries -> row-major outputs."""
    ma = ca.fabs(a0)/4 + ca.fabs(a1)/4 + ca.fabs(a2)/4
    zt0 = 1/ma
    mb = ca.fabs(b0)/4 + ca.fabs(b1)/4 + ca.fabs(b2)/4
    zt1 = 1/mb
    sa0 = a0*zt0
    sa1 = a1*zt0
    sa2 = a2*zt0
    sb0 = b0*zt1
    sb1 = b1*zt1
    sb2 = b2*zt1
    zt2 = sb0**2 + sb1**2 + sb2**2
    zt3 = 1/zt2
    D_sb0_0 = zt1
    D_sb1_1 = zt1
    D_sb2_2 = zt1
    ia = 1/ca.sqrt(sa0**2 + sa1**2 + sa2**2)
    ib = 1/ca.sqrt(zt2)
    zt4 = ib*sb0
    zt5 = ib*sb1
    zt6 = ib*sb2
    D_ib_0 = -D_sb0_0*zt3*zt4
    D_ib_1 = -D_sb1_1*zt3*zt5
    D_ib_2 = -D_sb2_2*zt3*zt6
    u0 = ia*sa0
    u1 = ia*sa1
    u2 = ia*sa2
    w0 = zt4
    w1 = zt5
    w2 = zt6
    D_w0_0 = D_ib_0*sb0 + D_sb0_0*ib
    D_w0_1 = D_ib_1*sb0
    D_w0_2 = D_ib_2*sb0
    D_w1_0 = D_ib_0*sb1
    D_w1_1 = D_ib_1*sb1 + D_sb1_1*ib
    D_w1_2 = D_ib_2*sb1
    D_w2_0 = D_ib_0*sb2
    D_w2_1 = D_ib_1*sb2
    D_w2_2 = D_ib_2*sb2 + D_sb2_2*ib
    x0 = u1*w2 - u2*w1
    zt7 = 2*x0
    x1 = -u0*w2 + u2*w0
    zt8 = 2*x1
    x2 = u0*w1 - u1*w0
    zt9 = 2*x2
    c = u0*w0 + u1*w1 + u2*w2
    D_x0_0 = -D_w1_0*u2 + D_w2_0*u1
    D_x0_1 = -D_w1_1*u2 + D_w2_1*u1
    D_x0_2 = -D_w1_2*u2 + D_w2_2*u1
    D_x1_0 = D_w0_0*u2 - D_w2_0*u0
    D_x1_1 = D_w0_1*u2 - D_w2_1*u0
    D_x1_2 = D_w0_2*u2 - D_w2_2*u0
    D_x2_0 = -D_w0_0*u1 + D_w1_0*u0
    D_x2_1 = -D_w0_1*u1 + D_w1_1*u0
    D_x2_2 = -D_w0_2*u1 + D_w1_2*u0
    D_c_0 = D_w0_0*u0 + D_w1_0*u1 + D_w2_0*u2
    D_c_1 = D_w0_1*u0 + D_w1_1*u1 + D_w2_1*u2
    D_c_2 = D_w0_2*u0 + D_w1_2*u1 + D_w2_2*u2
    s2 = x0**2 + x1**2 + x2**2
    D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9
    D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9
    D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9
    # select qw, D_root0: angle <= 90 degrees | angle > 90 degrees
    cond0_0 = (c >= 0)  # angle <= 90 degrees
    c_safe0_0 = ca.if_else(cond0_0, c, 1)
    taken0_1 = ca.logic_not(cond0_0)  # angle > 90 degrees
    c_safe0_1 = ca.if_else(taken0_1, c, -1)
    s2_safe0_1 = ca.if_else(taken0_1, s2, 1)
    zt10 = ca.sqrt(2 - 2*c_safe0_1)
    qw = ca.if_else(cond0_0, ca.sqrt(c_safe0_0/2 + 1/2), ca.sqrt(s2_safe0_1)/zt10)
    D_root0 = ca.if_else(cond0_0, 1, zt10)
    # select D_qw_0, D_qw_1, D_qw_2: angle <= 90 degrees | angle > 90 degrees
    cond1_0 = (c >= 0)  # angle <= 90 degrees
    c_safe1_0 = ca.if_else(cond1_0, c, 1)
    zt11 = qw/(4*(c_safe1_0/2 + 1/2))
    taken1_1 = ca.logic_not(cond1_0)  # angle > 90 degrees
    s2_safe1_1 = ca.if_else(taken1_1, s2, 1)
    zt12 = ca.sqrt(s2_safe1_1)
    zt13 = zt12/D_root0**3
    zt14 = 1/(2*D_root0*zt12)
    D_qw_0 = ca.if_else(cond1_0, D_c_0*zt11, D_c_0*zt13 + D_s2_0*zt14)
    D_qw_1 = ca.if_else(cond1_0, D_c_1*zt11, D_c_1*zt13 + D_s2_1*zt14)
    D_qw_2 = ca.if_else(cond1_0, D_c_2*zt11, D_c_2*zt13 + D_s2_2*zt14)
    # select D_qa0_0, D_qa0_1, D_qa0_2, D_qa1_0, D_qa1_1, D_qa1_2, D_qa2_0, D_qa2_1, D_qa2_2, D_qa3_0, D_qa3_1, D_qa3_2: antiparallel | general
    cond2_0 = ca.logic_and((c < 0), (s2 < _ANTIPARALLEL_F64))  # antiparallel
    taken2_1 = ca.logic_not(cond2_0)  # general
    qw_safe2_1 = ca.if_else(taken2_1, qw, 1)
    zt15 = 1/qw_safe2_1
    zt16 = 1/(2*qw_safe2_1**2)
    zt17 = x0*zt16
    zt18 = x1*zt16
    zt19 = x2*zt16
    D_qa0_0 = ca.if_else(cond2_0, 0, D_qw_0)
    D_qa0_1 = ca.if_else(cond2_0, 0, D_qw_1)
    D_qa0_2 = ca.if_else(cond2_0, 0, D_qw_2)
    D_qa1_0 = ca.if_else(cond2_0, 0, -D_qw_0*zt17 + D_x0_0*zt15/2)
    D_qa1_1 = ca.if_else(cond2_0, 0, -D_qw_1*zt17 + D_x0_1*zt15/2)
    D_qa1_2 = ca.if_else(cond2_0, 0, -D_qw_2*zt17 + D_x0_2*zt15/2)
    D_qa2_0 = ca.if_else(cond2_0, 0, -D_qw_0*zt18 + D_x1_0*zt15/2)
    D_qa2_1 = ca.if_else(cond2_0, 0, -D_qw_1*zt18 + D_x1_1*zt15/2)
    D_qa2_2 = ca.if_else(cond2_0, 0, -D_qw_2*zt18 + D_x1_2*zt15/2)
    D_qa3_0 = ca.if_else(cond2_0, 0, -D_qw_0*zt19 + D_x2_0*zt15/2)
    D_qa3_1 = ca.if_else(cond2_0, 0, -D_qw_1*zt19 + D_x2_1*zt15/2)
    D_qa3_2 = ca.if_else(cond2_0, 0, -D_qw_2*zt19 + D_x2_2*zt15/2)
    return (D_qa0_0, D_qa0_1, D_qa0_2, D_qa1_0, D_qa1_1, D_qa1_2, D_qa2_0, D_qa2_1, D_qa2_2, D_qa3_0, D_qa3_1, D_qa3_2)


def quat_from_two_vectors_jacobian_b(a, b):
    """Jacobian of quat_from_two_vectors with respect to b: J[i, j] = d out_i / d b_j, rows = q (4) flattened row-major, columns = b flattened row-major; ambient: d/db in R^3; the result is homogeneous of degree 0, so J b = 0. Derived from quat_from_two_vectors's steps (same branches; Taylor arms with their own derived series).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: a != 0 (any finite scale), b != 0 (any finite scale).  Seed equation: -.

    Args:
        a: 3x1 column vector, non-zero vector.
        b: 3x1 column vector, non-zero vector.

    Returns:
        J: 4x3 matrix, row-major semantics, d(q) / db, row-major (4 outputs x 3 inputs).
    """
    return _run("quat_from_two_vectors_jacobian_b", (a, b,))


# ---------------------------------------------------------------- dcm_orthonormalize_jacobian
def _dcm_orthonormalize_jacobian(R00, R01, R02, R10, R11, R12, R20, R21, R22):
    """Scalar body of dcm_orthonormalize_jacobian: row-major input entries -> row-major outputs."""
    nf2 = R00**2 + R01**2 + R02**2 + R10**2 + R11**2 + R12**2 + R20**2 + R21**2 + R22**2
    zt0 = ca.sqrt(3)*ca.sqrt(1/nf2)
    D_nf2_0 = 2*R00
    D_nf2_1 = 2*R01
    D_nf2_2 = 2*R02
    D_nf2_3 = 2*R10
    D_nf2_4 = 2*R11
    D_nf2_5 = 2*R12
    D_nf2_6 = 2*R20
    D_nf2_7 = 2*R21
    D_nf2_8 = 2*R22
    xr0 = R00*zt0
    xr1 = R01*zt0
    xr2 = R02*zt0
    xr3 = R10*zt0
    xr4 = R11*zt0
    xr5 = R12*zt0
    xr6 = R20*zt0
    xr7 = R21*zt0
    xr8 = R22*zt0
    det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(-xr3*xr8 + xr5*xr6) + xr2*(xr3*xr7 - xr4*xr6)
    # select x0_0, x0_1, x0_2, x0_3, x0_4, x0_5, x0_6, x0_7, x0_8: det R > 0 | det R <= 0 (or non-finite): NaN
    cond0_0 = (det0 > 0)  # det R > 0
    x0_0 = ca.if_else(cond0_0, xr0, float("nan"))
    x0_1 = ca.if_else(cond0_0, xr1, float("nan"))
    x0_2 = ca.if_else(cond0_0, xr2, float("nan"))
    x0_3 = ca.if_else(cond0_0, xr3, float("nan"))
    x0_4 = ca.if_else(cond0_0, xr4, float("nan"))
    x0_5 = ca.if_else(cond0_0, xr5, float("nan"))
    x0_6 = ca.if_else(cond0_0, xr6, float("nan"))
    x0_7 = ca.if_else(cond0_0, xr7, float("nan"))
    x0_8 = ca.if_else(cond0_0, xr8, float("nan"))
    # select D_x0_0_0, D_x0_0_1, D_x0_0_2, D_x0_0_3, D_x0_0_4, D_x0_0_5, D_x0_0_6, D_x0_0_7, D_x0_0_8, D_x0_1_0, D_x0_1_1, D_x0_1_2, D_x0_1_3, D_x0_1_4, D_x0_1_5, D_x0_1_6, D_x0_1_7, D_x0_1_8, D_x0_2_0, D_x0_2_1, D_x0_2_2, D_x0_2_3, D_x0_2_4, D_x0_2_5, D_x0_2_6, D_x0_2_7, D_x0_2_8, D_x0_3_0, D_x0_3_1, D_x0_3_2, D_x0_3_3, D_x0_3_4, D_x0_3_5, D_x0_3_6, D_x0_3_7, D_x0_3_8, D_x0_4_0, D_x0_4_1, D_x0_4_2, D_x0_4_3, D_x0_4_4, D_x0_4_5, D_x0_4_6, D_x0_4_7, D_x0_4_8, D_x0_5_0, D_x0_5_1, D_x0_5_2, D_x0_5_3, D_x0_5_4, D_x0_5_5, D_x0_5_6, D_x0_5_7, D_x0_5_8, D_x0_6_0, D_x0_6_1, D_x0_6_2, D_x0_6_3, D_x0_6_4, D_x0_6_5, D_x0_6_6, D_x0_6_7, D_x0_6_8, D_x0_7_0, D_x0_7_1, D_x0_7_2, D_x0_7_3, D_x0_7_4, D_x0_7_5, D_x0_7_6, D_x0_7_7, D_x0_7_8, D_x0_8_0, D_x0_8_1, D_x0_8_2, D_x0_8_3, D_x0_8_4, D_x0_8_5, D_x0_8_6, D_x0_8_7, D_x0_8_8: det R > 0 | det R <= 0 (or non-finite): NaN
    cond1_0 = (det0 > 0)  # det R > 0
    zt1 = ca.sqrt(3)
    zt2 = 1/nf2
    zt3 = ca.sqrt(zt2)
    zt15 = zt1*zt3
    zt4 = -zt15
    zt5 = zt15*zt2/2
    zt6 = R00*zt5
    zt7 = R01*zt5
    zt8 = R02*zt5
    zt9 = R10*zt5
    zt10 = R11*zt5
    zt11 = R12*zt5
    zt12 = R20*zt5
    zt13 = R21*zt5
    zt14 = R22*zt5
    D_x0_0_0 = ca.if_else(cond1_0, -D_nf2_0*zt6 - zt4, float("nan"))
    D_x0_0_1 = ca.if_else(cond1_0, -D_nf2_1*zt6, float("nan"))
    D_x0_0_2 = ca.if_else(cond1_0, -D_nf2_2*zt6, float("nan"))
    D_x0_0_3 = ca.if_else(cond1_0, -D_nf2_3*zt6, float("nan"))
    D_x0_0_4 = ca.if_else(cond1_0, -D_nf2_4*zt6, float("nan"))
    D_x0_0_5 = ca.if_else(cond1_0, -D_nf2_5*zt6, float("nan"))
    D_x0_0_6 = ca.if_else(cond1_0, -D_nf2_6*zt6, float("nan"))
    D_x0_0_7 = ca.if_else(cond1_0, -D_nf2_7*zt6, float("nan"))
    D_x0_0_8 = ca.if_else(cond1_0, -D_nf2_8*zt6, float("nan"))
    D_x0_1_0 = ca.if_else(cond1_0, -D_nf2_0*zt7, float("nan"))
    D_x0_1_1 = ca.if_else(cond1_0, -D_nf2_1*zt7 - zt4, float("nan"))
    D_x0_1_2 = ca.if_else(cond1_0, -D_nf2_2*zt7, float("nan"))
    D_x0_1_3 = ca.if_else(cond1_0, -D_nf2_3*zt7, float("nan"))
    D_x0_1_4 = ca.if_else(cond1_0, -D_nf2_4*zt7, float("nan"))
    D_x0_1_5 = ca.if_else(cond1_0, -D_nf2_5*zt7, float("nan"))
    D_x0_1_6 = ca.if_else(cond1_0, -D_nf2_6*zt7, float("nan"))
    D_x0_1_7 = ca.if_else(cond1_0, -D_nf2_7*zt7, float("nan"))
    D_x0_1_8 = ca.if_else(cond1_0, -D_nf2_8*zt7, float("nan"))
    D_x0_2_0 = ca.if_else(cond1_0, -D_nf2_0*zt8, float("nan"))
    D_x0_2_1 = ca.if_else(cond1_0, -D_nf2_1*zt8, float("nan"))
    D_x0_2_2 = ca.if_else(cond1_0, -D_nf2_2*zt8 - zt4, float("nan"))
    D_x0_2_3 = ca.if_else(cond1_0, -D_nf2_3*zt8, float("nan"))
    D_x0_2_4 = ca.if_else(cond1_0, -D_nf2_4*zt8, float("nan"))
    D_x0_2_5 = ca.if_else(cond1_0, -D_nf2_5*zt8, float("nan"))
    D_x0_2_6 = ca.if_else(cond1_0, -D_nf2_6*zt8, float("nan"))
    D_x0_2_7 = ca.if_else(cond1_0, -D_nf2_7*zt8, float("nan"))
    D_x0_2_8 = ca.if_else(cond1_0, -D_nf2_8*zt8, float("nan"))
    D_x0_3_0 = ca.if_else(cond1_0, -D_nf2_0*zt9, float("nan"))
    D_x0_3_1 = ca.if_else(cond1_0, -D_nf2_1*zt9, float("nan"))
    D_x0_3_2 = ca.if_else(cond1_0, -D_nf2_2*zt9, float("nan"))
    D_x0_3_3 = ca.if_else(cond1_0, -D_nf2_3*zt9 - zt4, float("nan"))
    D_x0_3_4 = ca.if_else(cond1_0, -D_nf2_4*zt9, float("nan"))
    D_x0_3_5 = ca.if_else(cond1_0, -D_nf2_5*zt9, float("nan"))
    D_x0_3_6 = ca.if_else(cond1_0, -D_nf2_6*zt9, float("nan"))
    D_x0_3_7 = ca.if_else(cond1_0, -D_nf2_7*zt9, float("nan"))
    D_x0_3_8 = ca.if_else(cond1_0, -D_nf2_8*zt9, float("nan"))
    D_x0_4_0 = ca.if_else(cond1_0, -D_nf2_0*zt10, float("nan"))
    D_x0_4_1 = ca.if_else(cond1_0, -D_nf2_1*zt10, float("nan"))
    D_x0_4_2 = ca.if_else(cond1_0, -D_nf2_2*zt10, float("nan"))
    D_x0_4_3 = ca.if_else(cond1_0, -D_nf2_3*zt10, float("nan"))
    D_x0_4_4 = ca.if_else(cond1_0, -D_nf2_4*zt10 - zt4, float("nan"))
    D_x0_4_5 = ca.if_else(cond1_0, -D_nf2_5*zt10, float("nan"))
    D_x0_4_6 = ca.if_else(cond1_0, -D_nf2_6*zt10, float("nan"))
    D_x0_4_7 = ca.if_else(cond1_0, -D_nf2_7*zt10, float("nan"))
    D_x0_4_8 = ca.if_else(cond1_0, -D_nf2_8*zt10, float("nan"))
    D_x0_5_0 = ca.if_else(cond1_0, -D_nf2_0*zt11, float("nan"))
    D_x0_5_1 = ca.if_else(cond1_0, -D_nf2_1*zt11, float("nan"))
    D_x0_5_2 = ca.if_else(cond1_0, -D_nf2_2*zt11, float("nan"))
    D_x0_5_3 = ca.if_else(cond1_0, -D_nf2_3*zt11, float("nan"))
    D_x0_5_4 = ca.if_else(cond1_0, -D_nf2_4*zt11, float("nan"))
    D_x0_5_5 = ca.if_else(cond1_0, -D_nf2_5*zt11 - zt4, float("nan"))
    D_x0_5_6 = ca.if_else(cond1_0, -D_nf2_6*zt11, float("nan"))
    D_x0_5_7 = ca.if_else(cond1_0, -D_nf2_7*zt11, float("nan"))
    D_x0_5_8 = ca.if_else(cond1_0, -D_nf2_8*zt11, float("nan"))
    D_x0_6_0 = ca.if_else(cond1_0, -D_nf2_0*zt12, float("nan"))
    D_x0_6_1 = ca.if_else(cond1_0, -D_nf2_1*zt12, float("nan"))
    D_x0_6_2 = ca.if_else(cond1_0, -D_nf2_2*zt12, float("nan"))
    D_x0_6_3 = ca.if_else(cond1_0, -D_nf2_3*zt12, float("nan"))
    D_x0_6_4 = ca.if_else(cond1_0, -D_nf2_4*zt12, float("nan"))
    D_x0_6_5 = ca.if_else(cond1_0, -D_nf2_5*zt12, float("nan"))
    D_x0_6_6 = ca.if_else(cond1_0, -D_nf2_6*zt12 - zt4, float("nan"))
    D_x0_6_7 = ca.if_else(cond1_0, -D_nf2_7*zt12, float("nan"))
    D_x0_6_8 = ca.if_else(cond1_0, -D_nf2_8*zt12, float("nan"))
    D_x0_7_0 = ca.if_else(cond1_0, -D_nf2_0*zt13, float("nan"))
    D_x0_7_1 = ca.if_else(cond1_0, -D_nf2_1*zt13, float("nan"))
    D_x0_7_2 = ca.if_else(cond1_0, -D_nf2_2*zt13, float("nan"))
    D_x0_7_3 = ca.if_else(cond1_0, -D_nf2_3*zt13, float("nan"))
    D_x0_7_4 = ca.if_else(cond1_0, -D_nf2_4*zt13, float("nan"))
    D_x0_7_5 = ca.if_else(cond1_0, -D_nf2_5*zt13, float("nan"))
    D_x0_7_6 = ca.if_else(cond1_0, -D_nf2_6*zt13, float("nan"))
    D_x0_7_7 = ca.if_else(cond1_0, -D_nf2_7*zt13 - zt4, float("nan"))
    D_x0_7_8 = ca.if_else(cond1_0, -D_nf2_8*zt13, float("nan"))
    D_x0_8_0 = ca.if_else(cond1_0, -D_nf2_0*zt14, float("nan"))
    D_x0_8_1 = ca.if_else(cond1_0, -D_nf2_1*zt14, float("nan"))
    D_x0_8_2 = ca.if_else(cond1_0, -D_nf2_2*zt14, float("nan"))
    D_x0_8_3 = ca.if_else(cond1_0, -D_nf2_3*zt14, float("nan"))
    D_x0_8_4 = ca.if_else(cond1_0, -D_nf2_4*zt14, float("nan"))
    D_x0_8_5 = ca.if_else(cond1_0, -D_nf2_5*zt14, float("nan"))
    D_x0_8_6 = ca.if_else(cond1_0, -D_nf2_6*zt14, float("nan"))
    D_x0_8_7 = ca.if_else(cond1_0, -D_nf2_7*zt14, float("nan"))
    D_x0_8_8 = ca.if_else(cond1_0, -D_nf2_8*zt14 - zt4, float("nan"))
    c0_0 = x0_4*x0_8 - x0_5*x0_7
    c0_1 = -x0_3*x0_8 + x0_5*x0_6
    c0_2 = x0_3*x0_7 - x0_4*x0_6
    c0_3 = -x0_1*x0_8 + x0_2*x0_7
    c0_4 = x0_0*x0_8 - x0_2*x0_6
    c0_5 = -x0_0*x0_7 + x0_1*x0_6
    c0_6 = x0_1*x0_5 - x0_2*x0_4
    c0_7 = -x0_0*x0_5 + x0_2*x0_3
    c0_8 = x0_0*x0_4 - x0_1*x0_3
    D_c0_0_0 = D_x0_4_0*x0_8 - D_x0_5_0*x0_7 - D_x0_7_0*x0_5 + D_x0_8_0*x0_4
    D_c0_0_1 = D_x0_4_1*x0_8 - D_x0_5_1*x0_7 - D_x0_7_1*x0_5 + D_x0_8_1*x0_4
    D_c0_0_2 = D_x0_4_2*x0_8 - D_x0_5_2*x0_7 - D_x0_7_2*x0_5 + D_x0_8_2*x0_4
    D_c0_0_3 = D_x0_4_3*x0_8 - D_x0_5_3*x0_7 - D_x0_7_3*x0_5 + D_x0_8_3*x0_4
    D_c0_0_4 = D_x0_4_4*x0_8 - D_x0_5_4*x0_7 - D_x0_7_4*x0_5 + D_x0_8_4*x0_4
    D_c0_0_5 = D_x0_4_5*x0_8 - D_x0_5_5*x0_7 - D_x0_7_5*x0_5 + D_x0_8_5*x0_4
    D_c0_0_6 = D_x0_4_6*x0_8 - D_x0_5_6*x0_7 - D_x0_7_6*x0_5 + D_x0_8_6*x0_4
    D_c0_0_7 = D_x0_4_7*x0_8 - D_x0_5_7*x0_7 - D_x0_7_7*x0_5 + D_x0_8_7*x0_4
    D_c0_0_8 = D_x0_4_8*x0_8 - D_x0_5_8*x0_7 - D_x0_7_8*x0_5 + D_x0_8_8*x0_4
    D_c0_1_0 = -D_x0_3_0*x0_8 + D_x0_5_0*x0_6 + D_x0_6_0*x0_5 - D_x0_8_0*x0_3
    D_c0_1_1 = -D_x0_3_1*x0_8 + D_x0_5_1*x0_6 + D_x0_6_1*x0_5 - D_x0_8_1*x0_3
    D_c0_1_2 = -D_x0_3_2*x0_8 + D_x0_5_2*x0_6 + D_x0_6_2*x0_5 - D_x0_8_2*x0_3
    D_c0_1_3 = -D_x0_3_3*x0_8 + D_x0_5_3*x0_6 + D_x0_6_3*x0_5 - D_x0_8_3*x0_3
    D_c0_1_4 = -D_x0_3_4*x0_8 + D_x0_5_4*x0_6 + D_x0_6_4*x0_5 - D_x0_8_4*x0_3
    D_c0_1_5 = -D_x0_3_5*x0_8 + D_x0_5_5*x0_6 + D_x0_6_5*x0_5 - D_x0_8_5*x0_3
    D_c0_1_6 = -D_x0_3_6*x0_8 + D_x0_5_6*x0_6 + D_x0_6_6*x0_5 - D_x0_8_6*x0_3
    D_c0_1_7 = -D_x0_3_7*x0_8 + D_x0_5_7*x0_6 + D_x0_6_7*x0_5 - D_x0_8_7*x0_3
    D_c0_1_8 = -D_x0_3_8*x0_8 + D_x0_5_8*x0_6 + D_x0_6_8*x0_5 - D_x0_8_8*x0_3
    D_c0_2_0 = D_x0_3_0*x0_7 - D_x0_4_0*x0_6 - D_x0_6_0*x0_4 + D_x0_7_0*x0_3
    D_c0_2_1 = D_x0_3_1*x0_7 - D_x0_4_1*x0_6 - D_x0_6_1*x0_4 + D_x0_7_1*x0_3
    D_c0_2_2 = D_x0_3_2*x0_7 - D_x0_4_2*x0_6 - D_x0_6_2*x0_4 + D_x0_7_2*x0_3
    D_c0_2_3 = D_x0_3_3*x0_7 - D_x0_4_3*x0_6 - D_x0_6_3*x0_4 + D_x0_7_3*x0_3
    D_c0_2_4 = D_x0_3_4*x0_7 - D_x0_4_4*x0_6 - D_x0_6_4*x0_4 + D_x0_7_4*x0_3
    D_c0_2_5 = D_x0_3_5*x0_7 - D_x0_4_5*x0_6 - D_x0_6_5*x0_4 + D_x0_7_5*x0_3
    D_c0_2_6 = D_x0_3_6*x0_7 - D_x0_4_6*x0_6 - D_x0_6_6*x0_4 + D_x0_7_6*x0_3
    D_c0_2_7 = D_x0_3_7*x0_7 - D_x0_4_7*x0_6 - D_x0_6_7*x0_4 + D_x0_7_7*x0_3
    D_c0_2_8 = D_x0_3_8*x0_7 - D_x0_4_8*x0_6 - D_x0_6_8*x0_4 + D_x0_7_8*x0_3
    D_c0_3_0 = -D_x0_1_0*x0_8 + D_x0_2_0*x0_7 + D_x0_7_0*x0_2 - D_x0_8_0*x0_1
    D_c0_3_1 = -D_x0_1_1*x0_8 + D_x0_2_1*x0_7 + D_x0_7_1*x0_2 - D_x0_8_1*x0_1
    D_c0_3_2 = -D_x0_1_2*x0_8 + D_x0_2_2*x0_7 + D_x0_7_2*x0_2 - D_x0_8_2*x0_1
    D_c0_3_3 = -D_x0_1_3*x0_8 + D_x0_2_3*x0_7 + D_x0_7_3*x0_2 - D_x0_8_3*x0_1
    D_c0_3_4 = -D_x0_1_4*x0_8 + D_x0_2_4*x0_7 + D_x0_7_4*x0_2 - D_x0_8_4*x0_1
    D_c0_3_5 = -D_x0_1_5*x0_8 + D_x0_2_5*x0_7 + D_x0_7_5*x0_2 - D_x0_8_5*x0_1
    D_c0_3_6 = -D_x0_1_6*x0_8 + D_x0_2_6*x0_7 + D_x0_7_6*x0_2 - D_x0_8_6*x0_1
    D_c0_3_7 = -D_x0_1_7*x0_8 + D_x0_2_7*x0_7 + D_x0_7_7*x0_2 - D_x0_8_7*x0_1
    D_c0_3_8 = -D_x0_1_8*x0_8 + D_x0_2_8*x0_7 + D_x0_7_8*x0_2 - D_x0_8_8*x0_1
    D_c0_4_0 = D_x0_0_0*x0_8 - D_x0_2_0*x0_6 - D_x0_6_0*x0_2 + D_x0_8_0*x0_0
    D_c0_4_1 = D_x0_0_1*x0_8 - D_x0_2_1*x0_6 - D_x0_6_1*x0_2 + D_x0_8_1*x0_0
    D_c0_4_2 = D_x0_0_2*x0_8 - D_x0_2_2*x0_6 - D_x0_6_2*x0_2 + D_x0_8_2*x0_0
    D_c0_4_3 = D_x0_0_3*x0_8 - D_x0_2_3*x0_6 - D_x0_6_3*x0_2 + D_x0_8_3*x0_0
    D_c0_4_4 = D_x0_0_4*x0_8 - D_x0_2_4*x0_6 - D_x0_6_4*x0_2 + D_x0_8_4*x0_0
    D_c0_4_5 = D_x0_0_5*x0_8 - D_x0_2_5*x0_6 - D_x0_6_5*x0_2 + D_x0_8_5*x0_0
    D_c0_4_6 = D_x0_0_6*x0_8 - D_x0_2_6*x0_6 - D_x0_6_6*x0_2 + D_x0_8_6*x0_0
    D_c0_4_7 = D_x0_0_7*x0_8 - D_x0_2_7*x0_6 - D_x0_6_7*x0_2 + D_x0_8_7*x0_0
    D_c0_4_8 = D_x0_0_8*x0_8 - D_x0_2_8*x0_6 - D_x0_6_8*x0_2 + D_x0_8_8*x0_0
    D_c0_5_0 = -D_x0_0_0*x0_7 + D_x0_1_0*x0_6 + D_x0_6_0*x0_1 - D_x0_7_0*x0_0
    D_c0_5_1 = -D_x0_0_1*x0_7 + D_x0_1_1*x0_6 + D_x0_6_1*x0_1 - D_x0_7_1*x0_0
    D_c0_5_2 = -D_x0_0_2*x0_7 + D_x0_1_2*x0_6 + D_x0_6_2*x0_1 - D_x0_7_2*x0_0
    D_c0_5_3 = -D_x0_0_3*x0_7 + D_x0_1_3*x0_6 + D_x0_6_3*x0_1 - D_x0_7_3*x0_0
    D_c0_5_4 = -D_x0_0_4*x0_7 + D_x0_1_4*x0_6 + D_x0_6_4*x0_1 - D_x0_7_4*x0_0
    D_c0_5_5 = -D_x0_0_5*x0_7 + D_x0_1_5*x0_6 + D_x0_6_5*x0_1 - D_x0_7_5*x0_0
    D_c0_5_6 = -D_x0_0_6*x0_7 + D_x0_1_6*x0_6 + D_x0_6_6*x0_1 - D_x0_7_6*x0_0
    D_c0_5_7 = -D_x0_0_7*x0_7 + D_x0_1_7*x0_6 + D_x0_6_7*x0_1 - D_x0_7_7*x0_0
    D_c0_5_8 = -D_x0_0_8*x0_7 + D_x0_1_8*x0_6 + D_x0_6_8*x0_1 - D_x0_7_8*x0_0
    D_c0_6_0 = D_x0_1_0*x0_5 - D_x0_2_0*x0_4 - D_x0_4_0*x0_2 + D_x0_5_0*x0_1
    D_c0_6_1 = D_x0_1_1*x0_5 - D_x0_2_1*x0_4 - D_x0_4_1*x0_2 + D_x0_5_1*x0_1
    D_c0_6_2 = D_x0_1_2*x0_5 - D_x0_2_2*x0_4 - D_x0_4_2*x0_2 + D_x0_5_2*x0_1
    D_c0_6_3 = D_x0_1_3*x0_5 - D_x0_2_3*x0_4 - D_x0_4_3*x0_2 + D_x0_5_3*x0_1
    D_c0_6_4 = D_x0_1_4*x0_5 - D_x0_2_4*x0_4 - D_x0_4_4*x0_2 + D_x0_5_4*x0_1
    D_c0_6_5 = D_x0_1_5*x0_5 - D_x0_2_5*x0_4 - D_x0_4_5*x0_2 + D_x0_5_5*x0_1
    D_c0_6_6 = D_x0_1_6*x0_5 - D_x0_2_6*x0_4 - D_x0_4_6*x0_2 + D_x0_5_6*x0_1
    D_c0_6_7 = D_x0_1_7*x0_5 - D_x0_2_7*x0_4 - D_x0_4_7*x0_2 + D_x0_5_7*x0_1
    D_c0_6_8 = D_x0_1_8*x0_5 - D_x0_2_8*x0_4 - D_x0_4_8*x0_2 + D_x0_5_8*x0_1
    D_c0_7_0 = -D_x0_0_0*x0_5 + D_x0_2_0*x0_3 + D_x0_3_0*x0_2 - D_x0_5_0*x0_0
    D_c0_7_1 = -D_x0_0_1*x0_5 + D_x0_2_1*x0_3 + D_x0_3_1*x0_2 - D_x0_5_1*x0_0
    D_c0_7_2 = -D_x0_0_2*x0_5 + D_x0_2_2*x0_3 + D_x0_3_2*x0_2 - D_x0_5_2*x0_0
    D_c0_7_3 = -D_x0_0_3*x0_5 + D_x0_2_3*x0_3 + D_x0_3_3*x0_2 - D_x0_5_3*x0_0
    D_c0_7_4 = -D_x0_0_4*x0_5 + D_x0_2_4*x0_3 + D_x0_3_4*x0_2 - D_x0_5_4*x0_0
    D_c0_7_5 = -D_x0_0_5*x0_5 + D_x0_2_5*x0_3 + D_x0_3_5*x0_2 - D_x0_5_5*x0_0
    D_c0_7_6 = -D_x0_0_6*x0_5 + D_x0_2_6*x0_3 + D_x0_3_6*x0_2 - D_x0_5_6*x0_0
    D_c0_7_7 = -D_x0_0_7*x0_5 + D_x0_2_7*x0_3 + D_x0_3_7*x0_2 - D_x0_5_7*x0_0
    D_c0_7_8 = -D_x0_0_8*x0_5 + D_x0_2_8*x0_3 + D_x0_3_8*x0_2 - D_x0_5_8*x0_0
    D_c0_8_0 = D_x0_0_0*x0_4 - D_x0_1_0*x0_3 - D_x0_3_0*x0_1 + D_x0_4_0*x0_0
    D_c0_8_1 = D_x0_0_1*x0_4 - D_x0_1_1*x0_3 - D_x0_3_1*x0_1 + D_x0_4_1*x0_0
    D_c0_8_2 = D_x0_0_2*x0_4 - D_x0_1_2*x0_3 - D_x0_3_2*x0_1 + D_x0_4_2*x0_0
    D_c0_8_3 = D_x0_0_3*x0_4 - D_x0_1_3*x0_3 - D_x0_3_3*x0_1 + D_x0_4_3*x0_0
    D_c0_8_4 = D_x0_0_4*x0_4 - D_x0_1_4*x0_3 - D_x0_3_4*x0_1 + D_x0_4_4*x0_0
    D_c0_8_5 = D_x0_0_5*x0_4 - D_x0_1_5*x0_3 - D_x0_3_5*x0_1 + D_x0_4_5*x0_0
    D_c0_8_6 = D_x0_0_6*x0_4 - D_x0_1_6*x0_3 - D_x0_3_6*x0_1 + D_x0_4_6*x0_0
    D_c0_8_7 = D_x0_0_7*x0_4 - D_x0_1_7*x0_3 - D_x0_3_7*x0_1 + D_x0_4_7*x0_0
    D_c0_8_8 = D_x0_0_8*x0_4 - D_x0_1_8*x0_3 - D_x0_3_8*x0_1 + D_x0_4_8*x0_0
    d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2
    zt16 = 1/(2*d0)
    zt17 = 1/(2*d0**2)
    zt18 = c0_0*zt17
    zt19 = c0_1*zt17
    zt20 = c0_2*zt17
    zt21 = c0_3*zt17
    zt22 = c0_4*zt17
    zt23 = c0_5*zt17
    zt24 = c0_6*zt17
    zt25 = c0_7*zt17
    zt26 = c0_8*zt17
    D_d0_0 = D_c0_0_0*x0_0 + D_c0_1_0*x0_1 + D_c0_2_0*x0_2 + D_x0_0_0*c0_0 + D_x0_1_0*c0_1 + D_x0_2_0*c0_2
    D_d0_1 = D_c0_0_1*x0_0 + D_c0_1_1*x0_1 + D_c0_2_1*x0_2 + D_x0_0_1*c0_0 + D_x0_1_1*c0_1 + D_x0_2_1*c0_2
    D_d0_2 = D_c0_0_2*x0_0 + D_c0_1_2*x0_1 + D_c0_2_2*x0_2 + D_x0_0_2*c0_0 + D_x0_1_2*c0_1 + D_x0_2_2*c0_2
    D_d0_3 = D_c0_0_3*x0_0 + D_c0_1_3*x0_1 + D_c0_2_3*x0_2 + D_x0_0_3*c0_0 + D_x0_1_3*c0_1 + D_x0_2_3*c0_2
    D_d0_4 = D_c0_0_4*x0_0 + D_c0_1_4*x0_1 + D_c0_2_4*x0_2 + D_x0_0_4*c0_0 + D_x0_1_4*c0_1 + D_x0_2_4*c0_2
    D_d0_5 = D_c0_0_5*x0_0 + D_c0_1_5*x0_1 + D_c0_2_5*x0_2 + D_x0_0_5*c0_0 + D_x0_1_5*c0_1 + D_x0_2_5*c0_2
    D_d0_6 = D_c0_0_6*x0_0 + D_c0_1_6*x0_1 + D_c0_2_6*x0_2 + D_x0_0_6*c0_0 + D_x0_1_6*c0_1 + D_x0_2_6*c0_2
    D_d0_7 = D_c0_0_7*x0_0 + D_c0_1_7*x0_1 + D_c0_2_7*x0_2 + D_x0_0_7*c0_0 + D_x0_1_7*c0_1 + D_x0_2_7*c0_2
    D_d0_8 = D_c0_0_8*x0_0 + D_c0_1_8*x0_1 + D_c0_2_8*x0_2 + D_x0_0_8*c0_0 + D_x0_1_8*c0_1 + D_x0_2_8*c0_2
    x1_0 = c0_0*zt16 + x0_0/2
    x1_1 = c0_1*zt16 + x0_1/2
    x1_2 = c0_2*zt16 + x0_2/2
    x1_3 = c0_3*zt16 + x0_3/2
    x1_4 = c0_4*zt16 + x0_4/2
    x1_5 = c0_5*zt16 + x0_5/2
    x1_6 = c0_6*zt16 + x0_6/2
    x1_7 = c0_7*zt16 + x0_7/2
    x1_8 = c0_8*zt16 + x0_8/2
    D_x1_0_0 = D_c0_0_0*zt16 - D_d0_0*zt18 + D_x0_0_0/2
    D_x1_0_1 = D_c0_0_1*zt16 - D_d0_1*zt18 + D_x0_0_1/2
    D_x1_0_2 = D_c0_0_2*zt16 - D_d0_2*zt18 + D_x0_0_2/2
    D_x1_0_3 = D_c0_0_3*zt16 - D_d0_3*zt18 + D_x0_0_3/2
    D_x1_0_4 = D_c0_0_4*zt16 - D_d0_4*zt18 + D_x0_0_4/2
    D_x1_0_5 = D_c0_0_5*zt16 - D_d0_5*zt18 + D_x0_0_5/2
    D_x1_0_6 = D_c0_0_6*zt16 - D_d0_6*zt18 + D_x0_0_6/2
    D_x1_0_7 = D_c0_0_7*zt16 - D_d0_7*zt18 + D_x0_0_7/2
    D_x1_0_8 = D_c0_0_8*zt16 - D_d0_8*zt18 + D_x0_0_8/2
    D_x1_1_0 = D_c0_1_0*zt16 - D_d0_0*zt19 + D_x0_1_0/2
    D_x1_1_1 = D_c0_1_1*zt16 - D_d0_1*zt19 + D_x0_1_1/2
    D_x1_1_2 = D_c0_1_2*zt16 - D_d0_2*zt19 + D_x0_1_2/2
    D_x1_1_3 = D_c0_1_3*zt16 - D_d0_3*zt19 + D_x0_1_3/2
    D_x1_1_4 = D_c0_1_4*zt16 - D_d0_4*zt19 + D_x0_1_4/2
    D_x1_1_5 = D_c0_1_5*zt16 - D_d0_5*zt19 + D_x0_1_5/2
    D_x1_1_6 = D_c0_1_6*zt16 - D_d0_6*zt19 + D_x0_1_6/2
    D_x1_1_7 = D_c0_1_7*zt16 - D_d0_7*zt19 + D_x0_1_7/2
    D_x1_1_8 = D_c0_1_8*zt16 - D_d0_8*zt19 + D_x0_1_8/2
    D_x1_2_0 = D_c0_2_0*zt16 - D_d0_0*zt20 + D_x0_2_0/2
    D_x1_2_1 = D_c0_2_1*zt16 - D_d0_1*zt20 + D_x0_2_1/2
    D_x1_2_2 = D_c0_2_2*zt16 - D_d0_2*zt20 + D_x0_2_2/2
    D_x1_2_3 = D_c0_2_3*zt16 - D_d0_3*zt20 + D_x0_2_3/2
    D_x1_2_4 = D_c0_2_4*zt16 - D_d0_4*zt20 + D_x0_2_4/2
    D_x1_2_5 = D_c0_2_5*zt16 - D_d0_5*zt20 + D_x0_2_5/2
    D_x1_2_6 = D_c0_2_6*zt16 - D_d0_6*zt20 + D_x0_2_6/2
    D_x1_2_7 = D_c0_2_7*zt16 - D_d0_7*zt20 + D_x0_2_7/2
    D_x1_2_8 = D_c0_2_8*zt16 - D_d0_8*zt20 + D_x0_2_8/2
    D_x1_3_0 = D_c0_3_0*zt16 - D_d0_0*zt21 + D_x0_3_0/2
    D_x1_3_1 = D_c0_3_1*zt16 - D_d0_1*zt21 + D_x0_3_1/2
    D_x1_3_2 = D_c0_3_2*zt16 - D_d0_2*zt21 + D_x0_3_2/2
    D_x1_3_3 = D_c0_3_3*zt16 - D_d0_3*zt21 + D_x0_3_3/2
    D_x1_3_4 = D_c0_3_4*zt16 - D_d0_4*zt21 + D_x0_3_4/2
    D_x1_3_5 = D_c0_3_5*zt16 - D_d0_5*zt21 + D_x0_3_5/2
    D_x1_3_6 = D_c0_3_6*zt16 - D_d0_6*zt21 + D_x0_3_6/2
    D_x1_3_7 = D_c0_3_7*zt16 - D_d0_7*zt21 + D_x0_3_7/2
    D_x1_3_8 = D_c0_3_8*zt16 - D_d0_8*zt21 + D_x0_3_8/2
    D_x1_4_0 = D_c0_4_0*zt16 - D_d0_0*zt22 + D_x0_4_0/2
    D_x1_4_1 = D_c0_4_1*zt16 - D_d0_1*zt22 + D_x0_4_1/2
    D_x1_4_2 = D_c0_4_2*zt16 - D_d0_2*zt22 + D_x0_4_2/2
    D_x1_4_3 = D_c0_4_3*zt16 - D_d0_3*zt22 + D_x0_4_3/2
    D_x1_4_4 = D_c0_4_4*zt16 - D_d0_4*zt22 + D_x0_4_4/2
    D_x1_4_5 = D_c0_4_5*zt16 - D_d0_5*zt22 + D_x0_4_5/2
    D_x1_4_6 = D_c0_4_6*zt16 - D_d0_6*zt22 + D_x0_4_6/2
    D_x1_4_7 = D_c0_4_7*zt16 - D_d0_7*zt22 + D_x0_4_7/2
    D_x1_4_8 = D_c0_4_8*zt16 - D_d0_8*zt22 + D_x0_4_8/2
    D_x1_5_0 = D_c0_5_0*zt16 - D_d0_0*zt23 + D_x0_5_0/2
    D_x1_5_1 = D_c0_5_1*zt16 - D_d0_1*zt23 + D_x0_5_1/2
    D_x1_5_2 = D_c0_5_2*zt16 - D_d0_2*zt23 + D_x0_5_2/2
    D_x1_5_3 = D_c0_5_3*zt16 - D_d0_3*zt23 + D_x0_5_3/2
    D_x1_5_4 = D_c0_5_4*zt16 - D_d0_4*zt23 + D_x0_5_4/2
    D_x1_5_5 = D_c0_5_5*zt16 - D_d0_5*zt23 + D_x0_5_5/2
    D_x1_5_6 = D_c0_5_6*zt16 - D_d0_6*zt23 + D_x0_5_6/2
    D_x1_5_7 = D_c0_5_7*zt16 - D_d0_7*zt23 + D_x0_5_7/2
    D_x1_5_8 = D_c0_5_8*zt16 - D_d0_8*zt23 + D_x0_5_8/2
    D_x1_6_0 = D_c0_6_0*zt16 - D_d0_0*zt24 + D_x0_6_0/2
    D_x1_6_1 = D_c0_6_1*zt16 - D_d0_1*zt24 + D_x0_6_1/2
    D_x1_6_2 = D_c0_6_2*zt16 - D_d0_2*zt24 + D_x0_6_2/2
    D_x1_6_3 = D_c0_6_3*zt16 - D_d0_3*zt24 + D_x0_6_3/2
    D_x1_6_4 = D_c0_6_4*zt16 - D_d0_4*zt24 + D_x0_6_4/2
    D_x1_6_5 = D_c0_6_5*zt16 - D_d0_5*zt24 + D_x0_6_5/2
    D_x1_6_6 = D_c0_6_6*zt16 - D_d0_6*zt24 + D_x0_6_6/2
    D_x1_6_7 = D_c0_6_7*zt16 - D_d0_7*zt24 + D_x0_6_7/2
    D_x1_6_8 = D_c0_6_8*zt16 - D_d0_8*zt24 + D_x0_6_8/2
    D_x1_7_0 = D_c0_7_0*zt16 - D_d0_0*zt25 + D_x0_7_0/2
    D_x1_7_1 = D_c0_7_1*zt16 - D_d0_1*zt25 + D_x0_7_1/2
    D_x1_7_2 = D_c0_7_2*zt16 - D_d0_2*zt25 + D_x0_7_2/2
    D_x1_7_3 = D_c0_7_3*zt16 - D_d0_3*zt25 + D_x0_7_3/2
    D_x1_7_4 = D_c0_7_4*zt16 - D_d0_4*zt25 + D_x0_7_4/2
    D_x1_7_5 = D_c0_7_5*zt16 - D_d0_5*zt25 + D_x0_7_5/2
    D_x1_7_6 = D_c0_7_6*zt16 - D_d0_6*zt25 + D_x0_7_6/2
    D_x1_7_7 = D_c0_7_7*zt16 - D_d0_7*zt25 + D_x0_7_7/2
    D_x1_7_8 = D_c0_7_8*zt16 - D_d0_8*zt25 + D_x0_7_8/2
    D_x1_8_0 = D_c0_8_0*zt16 - D_d0_0*zt26 + D_x0_8_0/2
    D_x1_8_1 = D_c0_8_1*zt16 - D_d0_1*zt26 + D_x0_8_1/2
    D_x1_8_2 = D_c0_8_2*zt16 - D_d0_2*zt26 + D_x0_8_2/2
    D_x1_8_3 = D_c0_8_3*zt16 - D_d0_3*zt26 + D_x0_8_3/2
    D_x1_8_4 = D_c0_8_4*zt16 - D_d0_4*zt26 + D_x0_8_4/2
    D_x1_8_5 = D_c0_8_5*zt16 - D_d0_5*zt26 + D_x0_8_5/2
    D_x1_8_6 = D_c0_8_6*zt16 - D_d0_6*zt26 + D_x0_8_6/2
    D_x1_8_7 = D_c0_8_7*zt16 - D_d0_7*zt26 + D_x0_8_7/2
    D_x1_8_8 = D_c0_8_8*zt16 - D_d0_8*zt26 + D_x0_8_8/2
    c1_0 = x1_4*x1_8 - x1_5*x1_7
    c1_1 = -x1_3*x1_8 + x1_5*x1_6
    c1_2 = x1_3*x1_7 - x1_4*x1_6
    c1_3 = -x1_1*x1_8 + x1_2*x1_7
    c1_4 = x1_0*x1_8 - x1_2*x1_6
    c1_5 = -x1_0*x1_7 + x1_1*x1_6
    c1_6 = x1_1*x1_5 - x1_2*x1_4
    c1_7 = -x1_0*x1_5 + x1_2*x1_3
    c1_8 = x1_0*x1_4 - x1_1*x1_3
    D_c1_0_0 = D_x1_4_0*x1_8 - D_x1_5_0*x1_7 - D_x1_7_0*x1_5 + D_x1_8_0*x1_4
    D_c1_0_1 = D_x1_4_1*x1_8 - D_x1_5_1*x1_7 - D_x1_7_1*x1_5 + D_x1_8_1*x1_4
    D_c1_0_2 = D_x1_4_2*x1_8 - D_x1_5_2*x1_7 - D_x1_7_2*x1_5 + D_x1_8_2*x1_4
    D_c1_0_3 = D_x1_4_3*x1_8 - D_x1_5_3*x1_7 - D_x1_7_3*x1_5 + D_x1_8_3*x1_4
    D_c1_0_4 = D_x1_4_4*x1_8 - D_x1_5_4*x1_7 - D_x1_7_4*x1_5 + D_x1_8_4*x1_4
    D_c1_0_5 = D_x1_4_5*x1_8 - D_x1_5_5*x1_7 - D_x1_7_5*x1_5 + D_x1_8_5*x1_4
    D_c1_0_6 = D_x1_4_6*x1_8 - D_x1_5_6*x1_7 - D_x1_7_6*x1_5 + D_x1_8_6*x1_4
    D_c1_0_7 = D_x1_4_7*x1_8 - D_x1_5_7*x1_7 - D_x1_7_7*x1_5 + D_x1_8_7*x1_4
    D_c1_0_8 = D_x1_4_8*x1_8 - D_x1_5_8*x1_7 - D_x1_7_8*x1_5 + D_x1_8_8*x1_4
    D_c1_1_0 = -D_x1_3_0*x1_8 + D_x1_5_0*x1_6 + D_x1_6_0*x1_5 - D_x1_8_0*x1_3
    D_c1_1_1 = -D_x1_3_1*x1_8 + D_x1_5_1*x1_6 + D_x1_6_1*x1_5 - D_x1_8_1*x1_3
    D_c1_1_2 = -D_x1_3_2*x1_8 + D_x1_5_2*x1_6 + D_x1_6_2*x1_5 - D_x1_8_2*x1_3
    D_c1_1_3 = -D_x1_3_3*x1_8 + D_x1_5_3*x1_6 + D_x1_6_3*x1_5 - D_x1_8_3*x1_3
    D_c1_1_4 = -D_x1_3_4*x1_8 + D_x1_5_4*x1_6 + D_x1_6_4*x1_5 - D_x1_8_4*x1_3
    D_c1_1_5 = -D_x1_3_5*x1_8 + D_x1_5_5*x1_6 + D_x1_6_5*x1_5 - D_x1_8_5*x1_3
    D_c1_1_6 = -D_x1_3_6*x1_8 + D_x1_5_6*x1_6 + D_x1_6_6*x1_5 - D_x1_8_6*x1_3
    D_c1_1_7 = -D_x1_3_7*x1_8 + D_x1_5_7*x1_6 + D_x1_6_7*x1_5 - D_x1_8_7*x1_3
    D_c1_1_8 = -D_x1_3_8*x1_8 + D_x1_5_8*x1_6 + D_x1_6_8*x1_5 - D_x1_8_8*x1_3
    D_c1_2_0 = D_x1_3_0*x1_7 - D_x1_4_0*x1_6 - D_x1_6_0*x1_4 + D_x1_7_0*x1_3
    D_c1_2_1 = D_x1_3_1*x1_7 - D_x1_4_1*x1_6 - D_x1_6_1*x1_4 + D_x1_7_1*x1_3
    D_c1_2_2 = D_x1_3_2*x1_7 - D_x1_4_2*x1_6 - D_x1_6_2*x1_4 + D_x1_7_2*x1_3
    D_c1_2_3 = D_x1_3_3*x1_7 - D_x1_4_3*x1_6 - D_x1_6_3*x1_4 + D_x1_7_3*x1_3
    D_c1_2_4 = D_x1_3_4*x1_7 - D_x1_4_4*x1_6 - D_x1_6_4*x1_4 + D_x1_7_4*x1_3
    D_c1_2_5 = D_x1_3_5*x1_7 - D_x1_4_5*x1_6 - D_x1_6_5*x1_4 + D_x1_7_5*x1_3
    D_c1_2_6 = D_x1_3_6*x1_7 - D_x1_4_6*x1_6 - D_x1_6_6*x1_4 + D_x1_7_6*x1_3
    D_c1_2_7 = D_x1_3_7*x1_7 - D_x1_4_7*x1_6 - D_x1_6_7*x1_4 + D_x1_7_7*x1_3
    D_c1_2_8 = D_x1_3_8*x1_7 - D_x1_4_8*x1_6 - D_x1_6_8*x1_4 + D_x1_7_8*x1_3
    D_c1_3_0 = -D_x1_1_0*x1_8 + D_x1_2_0*x1_7 + D_x1_7_0*x1_2 - D_x1_8_0*x1_1
    D_c1_3_1 = -D_x1_1_1*x1_8 + D_x1_2_1*x1_7 + D_x1_7_1*x1_2 - D_x1_8_1*x1_1
    D_c1_3_2 = -D_x1_1_2*x1_8 + D_x1_2_2*x1_7 + D_x1_7_2*x1_2 - D_x1_8_2*x1_1
    D_c1_3_3 = -D_x1_1_3*x1_8 + D_x1_2_3*x1_7 + D_x1_7_3*x1_2 - D_x1_8_3*x1_1
    D_c1_3_4 = -D_x1_1_4*x1_8 + D_x1_2_4*x1_7 + D_x1_7_4*x1_2 - D_x1_8_4*x1_1
    D_c1_3_5 = -D_x1_1_5*x1_8 + D_x1_2_5*x1_7 + D_x1_7_5*x1_2 - D_x1_8_5*x1_1
    D_c1_3_6 = -D_x1_1_6*x1_8 + D_x1_2_6*x1_7 + D_x1_7_6*x1_2 - D_x1_8_6*x1_1
    D_c1_3_7 = -D_x1_1_7*x1_8 + D_x1_2_7*x1_7 + D_x1_7_7*x1_2 - D_x1_8_7*x1_1
    D_c1_3_8 = -D_x1_1_8*x1_8 + D_x1_2_8*x1_7 + D_x1_7_8*x1_2 - D_x1_8_8*x1_1
    D_c1_4_0 = D_x1_0_0*x1_8 - D_x1_2_0*x1_6 - D_x1_6_0*x1_2 + D_x1_8_0*x1_0
    D_c1_4_1 = D_x1_0_1*x1_8 - D_x1_2_1*x1_6 - D_x1_6_1*x1_2 + D_x1_8_1*x1_0
    D_c1_4_2 = D_x1_0_2*x1_8 - D_x1_2_2*x1_6 - D_x1_6_2*x1_2 + D_x1_8_2*x1_0
    D_c1_4_3 = D_x1_0_3*x1_8 - D_x1_2_3*x1_6 - D_x1_6_3*x1_2 + D_x1_8_3*x1_0
    D_c1_4_4 = D_x1_0_4*x1_8 - D_x1_2_4*x1_6 - D_x1_6_4*x1_2 + D_x1_8_4*x1_0
    D_c1_4_5 = D_x1_0_5*x1_8 - D_x1_2_5*x1_6 - D_x1_6_5*x1_2 + D_x1_8_5*x1_0
    D_c1_4_6 = D_x1_0_6*x1_8 - D_x1_2_6*x1_6 - D_x1_6_6*x1_2 + D_x1_8_6*x1_0
    D_c1_4_7 = D_x1_0_7*x1_8 - D_x1_2_7*x1_6 - D_x1_6_7*x1_2 + D_x1_8_7*x1_0
    D_c1_4_8 = D_x1_0_8*x1_8 - D_x1_2_8*x1_6 - D_x1_6_8*x1_2 + D_x1_8_8*x1_0
    D_c1_5_0 = -D_x1_0_0*x1_7 + D_x1_1_0*x1_6 + D_x1_6_0*x1_1 - D_x1_7_0*x1_0
    D_c1_5_1 = -D_x1_0_1*x1_7 + D_x1_1_1*x1_6 + D_x1_6_1*x1_1 - D_x1_7_1*x1_0
    D_c1_5_2 = -D_x1_0_2*x1_7 + D_x1_1_2*x1_6 + D_x1_6_2*x1_1 - D_x1_7_2*x1_0
    D_c1_5_3 = -D_x1_0_3*x1_7 + D_x1_1_3*x1_6 + D_x1_6_3*x1_1 - D_x1_7_3*x1_0
    D_c1_5_4 = -D_x1_0_4*x1_7 + D_x1_1_4*x1_6 + D_x1_6_4*x1_1 - D_x1_7_4*x1_0
    D_c1_5_5 = -D_x1_0_5*x1_7 + D_x1_1_5*x1_6 + D_x1_6_5*x1_1 - D_x1_7_5*x1_0
    D_c1_5_6 = -D_x1_0_6*x1_7 + D_x1_1_6*x1_6 + D_x1_6_6*x1_1 - D_x1_7_6*x1_0
    D_c1_5_7 = -D_x1_0_7*x1_7 + D_x1_1_7*x1_6 + D_x1_6_7*x1_1 - D_x1_7_7*x1_0
    D_c1_5_8 = -D_x1_0_8*x1_7 + D_x1_1_8*x1_6 + D_x1_6_8*x1_1 - D_x1_7_8*x1_0
    D_c1_6_0 = D_x1_1_0*x1_5 - D_x1_2_0*x1_4 - D_x1_4_0*x1_2 + D_x1_5_0*x1_1
    D_c1_6_1 = D_x1_1_1*x1_5 - D_x1_2_1*x1_4 - D_x1_4_1*x1_2 + D_x1_5_1*x1_1
    D_c1_6_2 = D_x1_1_2*x1_5 - D_x1_2_2*x1_4 - D_x1_4_2*x1_2 + D_x1_5_2*x1_1
    D_c1_6_3 = D_x1_1_3*x1_5 - D_x1_2_3*x1_4 - D_x1_4_3*x1_2 + D_x1_5_3*x1_1
    D_c1_6_4 = D_x1_1_4*x1_5 - D_x1_2_4*x1_4 - D_x1_4_4*x1_2 + D_x1_5_4*x1_1
    D_c1_6_5 = D_x1_1_5*x1_5 - D_x1_2_5*x1_4 - D_x1_4_5*x1_2 + D_x1_5_5*x1_1
    D_c1_6_6 = D_x1_1_6*x1_5 - D_x1_2_6*x1_4 - D_x1_4_6*x1_2 + D_x1_5_6*x1_1
    D_c1_6_7 = D_x1_1_7*x1_5 - D_x1_2_7*x1_4 - D_x1_4_7*x1_2 + D_x1_5_7*x1_1
    D_c1_6_8 = D_x1_1_8*x1_5 - D_x1_2_8*x1_4 - D_x1_4_8*x1_2 + D_x1_5_8*x1_1
    D_c1_7_0 = -D_x1_0_0*x1_5 + D_x1_2_0*x1_3 + D_x1_3_0*x1_2 - D_x1_5_0*x1_0
    D_c1_7_1 = -D_x1_0_1*x1_5 + D_x1_2_1*x1_3 + D_x1_3_1*x1_2 - D_x1_5_1*x1_0
    D_c1_7_2 = -D_x1_0_2*x1_5 + D_x1_2_2*x1_3 + D_x1_3_2*x1_2 - D_x1_5_2*x1_0
    D_c1_7_3 = -D_x1_0_3*x1_5 + D_x1_2_3*x1_3 + D_x1_3_3*x1_2 - D_x1_5_3*x1_0
    D_c1_7_4 = -D_x1_0_4*x1_5 + D_x1_2_4*x1_3 + D_x1_3_4*x1_2 - D_x1_5_4*x1_0
    D_c1_7_5 = -D_x1_0_5*x1_5 + D_x1_2_5*x1_3 + D_x1_3_5*x1_2 - D_x1_5_5*x1_0
    D_c1_7_6 = -D_x1_0_6*x1_5 + D_x1_2_6*x1_3 + D_x1_3_6*x1_2 - D_x1_5_6*x1_0
    D_c1_7_7 = -D_x1_0_7*x1_5 + D_x1_2_7*x1_3 + D_x1_3_7*x1_2 - D_x1_5_7*x1_0
    D_c1_7_8 = -D_x1_0_8*x1_5 + D_x1_2_8*x1_3 + D_x1_3_8*x1_2 - D_x1_5_8*x1_0
    D_c1_8_0 = D_x1_0_0*x1_4 - D_x1_1_0*x1_3 - D_x1_3_0*x1_1 + D_x1_4_0*x1_0
    D_c1_8_1 = D_x1_0_1*x1_4 - D_x1_1_1*x1_3 - D_x1_3_1*x1_1 + D_x1_4_1*x1_0
    D_c1_8_2 = D_x1_0_2*x1_4 - D_x1_1_2*x1_3 - D_x1_3_2*x1_1 + D_x1_4_2*x1_0
    D_c1_8_3 = D_x1_0_3*x1_4 - D_x1_1_3*x1_3 - D_x1_3_3*x1_1 + D_x1_4_3*x1_0
    D_c1_8_4 = D_x1_0_4*x1_4 - D_x1_1_4*x1_3 - D_x1_3_4*x1_1 + D_x1_4_4*x1_0
    D_c1_8_5 = D_x1_0_5*x1_4 - D_x1_1_5*x1_3 - D_x1_3_5*x1_1 + D_x1_4_5*x1_0
    D_c1_8_6 = D_x1_0_6*x1_4 - D_x1_1_6*x1_3 - D_x1_3_6*x1_1 + D_x1_4_6*x1_0
    D_c1_8_7 = D_x1_0_7*x1_4 - D_x1_1_7*x1_3 - D_x1_3_7*x1_1 + D_x1_4_7*x1_0
    D_c1_8_8 = D_x1_0_8*x1_4 - D_x1_1_8*x1_3 - D_x1_3_8*x1_1 + D_x1_4_8*x1_0
    d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2
    zt27 = 1/(2*d1)
    zt28 = 1/(2*d1**2)
    zt29 = c1_0*zt28
    zt30 = c1_1*zt28
    zt31 = c1_2*zt28
    zt32 = c1_3*zt28
    zt33 = c1_4*zt28
    zt34 = c1_5*zt28
    zt35 = c1_6*zt28
    zt36 = c1_7*zt28
    zt37 = c1_8*zt28
    D_d1_0 = D_c1_0_0*x1_0 + D_c1_1_0*x1_1 + D_c1_2_0*x1_2 + D_x1_0_0*c1_0 + D_x1_1_0*c1_1 + D_x1_2_0*c1_2
    D_d1_1 = D_c1_0_1*x1_0 + D_c1_1_1*x1_1 + D_c1_2_1*x1_2 + D_x1_0_1*c1_0 + D_x1_1_1*c1_1 + D_x1_2_1*c1_2
    D_d1_2 = D_c1_0_2*x1_0 + D_c1_1_2*x1_1 + D_c1_2_2*x1_2 + D_x1_0_2*c1_0 + D_x1_1_2*c1_1 + D_x1_2_2*c1_2
    D_d1_3 = D_c1_0_3*x1_0 + D_c1_1_3*x1_1 + D_c1_2_3*x1_2 + D_x1_0_3*c1_0 + D_x1_1_3*c1_1 + D_x1_2_3*c1_2
    D_d1_4 = D_c1_0_4*x1_0 + D_c1_1_4*x1_1 + D_c1_2_4*x1_2 + D_x1_0_4*c1_0 + D_x1_1_4*c1_1 + D_x1_2_4*c1_2
    D_d1_5 = D_c1_0_5*x1_0 + D_c1_1_5*x1_1 + D_c1_2_5*x1_2 + D_x1_0_5*c1_0 + D_x1_1_5*c1_1 + D_x1_2_5*c1_2
    D_d1_6 = D_c1_0_6*x1_0 + D_c1_1_6*x1_1 + D_c1_2_6*x1_2 + D_x1_0_6*c1_0 + D_x1_1_6*c1_1 + D_x1_2_6*c1_2
    D_d1_7 = D_c1_0_7*x1_0 + D_c1_1_7*x1_1 + D_c1_2_7*x1_2 + D_x1_0_7*c1_0 + D_x1_1_7*c1_1 + D_x1_2_7*c1_2
    D_d1_8 = D_c1_0_8*x1_0 + D_c1_1_8*x1_1 + D_c1_2_8*x1_2 + D_x1_0_8*c1_0 + D_x1_1_8*c1_1 + D_x1_2_8*c1_2
    x2_0 = c1_0*zt27 + x1_0/2
    x2_1 = c1_1*zt27 + x1_1/2
    x2_2 = c1_2*zt27 + x1_2/2
    x2_3 = c1_3*zt27 + x1_3/2
    x2_4 = c1_4*zt27 + x1_4/2
    x2_5 = c1_5*zt27 + x1_5/2
    x2_6 = c1_6*zt27 + x1_6/2
    x2_7 = c1_7*zt27 + x1_7/2
    x2_8 = c1_8*zt27 + x1_8/2
    D_x2_0_0 = D_c1_0_0*zt27 - D_d1_0*zt29 + D_x1_0_0/2
    D_x2_0_1 = D_c1_0_1*zt27 - D_d1_1*zt29 + D_x1_0_1/2
    D_x2_0_2 = D_c1_0_2*zt27 - D_d1_2*zt29 + D_x1_0_2/2
    D_x2_0_3 = D_c1_0_3*zt27 - D_d1_3*zt29 + D_x1_0_3/2
    D_x2_0_4 = D_c1_0_4*zt27 - D_d1_4*zt29 + D_x1_0_4/2
    D_x2_0_5 = D_c1_0_5*zt27 - D_d1_5*zt29 + D_x1_0_5/2
    D_x2_0_6 = D_c1_0_6*zt27 - D_d1_6*zt29 + D_x1_0_6/2
    D_x2_0_7 = D_c1_0_7*zt27 - D_d1_7*zt29 + D_x1_0_7/2
    D_x2_0_8 = D_c1_0_8*zt27 - D_d1_8*zt29 + D_x1_0_8/2
    D_x2_1_0 = D_c1_1_0*zt27 - D_d1_0*zt30 + D_x1_1_0/2
    D_x2_1_1 = D_c1_1_1*zt27 - D_d1_1*zt30 + D_x1_1_1/2
    D_x2_1_2 = D_c1_1_2*zt27 - D_d1_2*zt30 + D_x1_1_2/2
    D_x2_1_3 = D_c1_1_3*zt27 - D_d1_3*zt30 + D_x1_1_3/2
    D_x2_1_4 = D_c1_1_4*zt27 - D_d1_4*zt30 + D_x1_1_4/2
    D_x2_1_5 = D_c1_1_5*zt27 - D_d1_5*zt30 + D_x1_1_5/2
    D_x2_1_6 = D_c1_1_6*zt27 - D_d1_6*zt30 + D_x1_1_6/2
    D_x2_1_7 = D_c1_1_7*zt27 - D_d1_7*zt30 + D_x1_1_7/2
    D_x2_1_8 = D_c1_1_8*zt27 - D_d1_8*zt30 + D_x1_1_8/2
    D_x2_2_0 = D_c1_2_0*zt27 - D_d1_0*zt31 + D_x1_2_0/2
    D_x2_2_1 = D_c1_2_1*zt27 - D_d1_1*zt31 + D_x1_2_1/2
    D_x2_2_2 = D_c1_2_2*zt27 - D_d1_2*zt31 + D_x1_2_2/2
    D_x2_2_3 = D_c1_2_3*zt27 - D_d1_3*zt31 + D_x1_2_3/2
    D_x2_2_4 = D_c1_2_4*zt27 - D_d1_4*zt31 + D_x1_2_4/2
    D_x2_2_5 = D_c1_2_5*zt27 - D_d1_5*zt31 + D_x1_2_5/2
    D_x2_2_6 = D_c1_2_6*zt27 - D_d1_6*zt31 + D_x1_2_6/2
    D_x2_2_7 = D_c1_2_7*zt27 - D_d1_7*zt31 + D_x1_2_7/2
    D_x2_2_8 = D_c1_2_8*zt27 - D_d1_8*zt31 + D_x1_2_8/2
    D_x2_3_0 = D_c1_3_0*zt27 - D_d1_0*zt32 + D_x1_3_0/2
    D_x2_3_1 = D_c1_3_1*zt27 - D_d1_1*zt32 + D_x1_3_1/2
    D_x2_3_2 = D_c1_3_2*zt27 - D_d1_2*zt32 + D_x1_3_2/2
    D_x2_3_3 = D_c1_3_3*zt27 - D_d1_3*zt32 + D_x1_3_3/2
    D_x2_3_4 = D_c1_3_4*zt27 - D_d1_4*zt32 + D_x1_3_4/2
    D_x2_3_5 = D_c1_3_5*zt27 - D_d1_5*zt32 + D_x1_3_5/2
    D_x2_3_6 = D_c1_3_6*zt27 - D_d1_6*zt32 + D_x1_3_6/2
    D_x2_3_7 = D_c1_3_7*zt27 - D_d1_7*zt32 + D_x1_3_7/2
    D_x2_3_8 = D_c1_3_8*zt27 - D_d1_8*zt32 + D_x1_3_8/2
    D_x2_4_0 = D_c1_4_0*zt27 - D_d1_0*zt33 + D_x1_4_0/2
    D_x2_4_1 = D_c1_4_1*zt27 - D_d1_1*zt33 + D_x1_4_1/2
    D_x2_4_2 = D_c1_4_2*zt27 - D_d1_2*zt33 + D_x1_4_2/2
    D_x2_4_3 = D_c1_4_3*zt27 - D_d1_3*zt33 + D_x1_4_3/2
    D_x2_4_4 = D_c1_4_4*zt27 - D_d1_4*zt33 + D_x1_4_4/2
    D_x2_4_5 = D_c1_4_5*zt27 - D_d1_5*zt33 + D_x1_4_5/2
    D_x2_4_6 = D_c1_4_6*zt27 - D_d1_6*zt33 + D_x1_4_6/2
    D_x2_4_7 = D_c1_4_7*zt27 - D_d1_7*zt33 + D_x1_4_7/2
    D_x2_4_8 = D_c1_4_8*zt27 - D_d1_8*zt33 + D_x1_4_8/2
    D_x2_5_0 = D_c1_5_0*zt27 - D_d1_0*zt34 + D_x1_5_0/2
    D_x2_5_1 = D_c1_5_1*zt27 - D_d1_1*zt34 + D_x1_5_1/2
    D_x2_5_2 = D_c1_5_2*zt27 - D_d1_2*zt34 + D_x1_5_2/2
    D_x2_5_3 = D_c1_5_3*zt27 - D_d1_3*zt34 + D_x1_5_3/2
    D_x2_5_4 = D_c1_5_4*zt27 - D_d1_4*zt34 + D_x1_5_4/2
    D_x2_5_5 = D_c1_5_5*zt27 - D_d1_5*zt34 + D_x1_5_5/2
    D_x2_5_6 = D_c1_5_6*zt27 - D_d1_6*zt34 + D_x1_5_6/2
    D_x2_5_7 = D_c1_5_7*zt27 - D_d1_7*zt34 + D_x1_5_7/2
    D_x2_5_8 = D_c1_5_8*zt27 - D_d1_8*zt34 + D_x1_5_8/2
    D_x2_6_0 = D_c1_6_0*zt27 - D_d1_0*zt35 + D_x1_6_0/2
    D_x2_6_1 = D_c1_6_1*zt27 - D_d1_1*zt35 + D_x1_6_1/2
    D_x2_6_2 = D_c1_6_2*zt27 - D_d1_2*zt35 + D_x1_6_2/2
    D_x2_6_3 = D_c1_6_3*zt27 - D_d1_3*zt35 + D_x1_6_3/2
    D_x2_6_4 = D_c1_6_4*zt27 - D_d1_4*zt35 + D_x1_6_4/2
    D_x2_6_5 = D_c1_6_5*zt27 - D_d1_5*zt35 + D_x1_6_5/2
    D_x2_6_6 = D_c1_6_6*zt27 - D_d1_6*zt35 + D_x1_6_6/2
    D_x2_6_7 = D_c1_6_7*zt27 - D_d1_7*zt35 + D_x1_6_7/2
    D_x2_6_8 = D_c1_6_8*zt27 - D_d1_8*zt35 + D_x1_6_8/2
    D_x2_7_0 = D_c1_7_0*zt27 - D_d1_0*zt36 + D_x1_7_0/2
    D_x2_7_1 = D_c1_7_1*zt27 - D_d1_1*zt36 + D_x1_7_1/2
    D_x2_7_2 = D_c1_7_2*zt27 - D_d1_2*zt36 + D_x1_7_2/2
    D_x2_7_3 = D_c1_7_3*zt27 - D_d1_3*zt36 + D_x1_7_3/2
    D_x2_7_4 = D_c1_7_4*zt27 - D_d1_4*zt36 + D_x1_7_4/2
    D_x2_7_5 = D_c1_7_5*zt27 - D_d1_5*zt36 + D_x1_7_5/2
    D_x2_7_6 = D_c1_7_6*zt27 - D_d1_6*zt36 + D_x1_7_6/2
    D_x2_7_7 = D_c1_7_7*zt27 - D_d1_7*zt36 + D_x1_7_7/2
    D_x2_7_8 = D_c1_7_8*zt27 - D_d1_8*zt36 + D_x1_7_8/2
    D_x2_8_0 = D_c1_8_0*zt27 - D_d1_0*zt37 + D_x1_8_0/2
    D_x2_8_1 = D_c1_8_1*zt27 - D_d1_1*zt37 + D_x1_8_1/2
    D_x2_8_2 = D_c1_8_2*zt27 - D_d1_2*zt37 + D_x1_8_2/2
    D_x2_8_3 = D_c1_8_3*zt27 - D_d1_3*zt37 + D_x1_8_3/2
    D_x2_8_4 = D_c1_8_4*zt27 - D_d1_4*zt37 + D_x1_8_4/2
    D_x2_8_5 = D_c1_8_5*zt27 - D_d1_5*zt37 + D_x1_8_5/2
    D_x2_8_6 = D_c1_8_6*zt27 - D_d1_6*zt37 + D_x1_8_6/2
    D_x2_8_7 = D_c1_8_7*zt27 - D_d1_7*zt37 + D_x1_8_7/2
    D_x2_8_8 = D_c1_8_8*zt27 - D_d1_8*zt37 + D_x1_8_8/2
    c2_0 = x2_4*x2_8 - x2_5*x2_7
    c2_1 = -x2_3*x2_8 + x2_5*x2_6
    c2_2 = x2_3*x2_7 - x2_4*x2_6
    c2_3 = -x2_1*x2_8 + x2_2*x2_7
    c2_4 = x2_0*x2_8 - x2_2*x2_6
    c2_5 = -x2_0*x2_7 + x2_1*x2_6
    c2_6 = x2_1*x2_5 - x2_2*x2_4
    c2_7 = -x2_0*x2_5 + x2_2*x2_3
    c2_8 = x2_0*x2_4 - x2_1*x2_3
    D_c2_0_0 = D_x2_4_0*x2_8 - D_x2_5_0*x2_7 - D_x2_7_0*x2_5 + D_x2_8_0*x2_4
    D_c2_0_1 = D_x2_4_1*x2_8 - D_x2_5_1*x2_7 - D_x2_7_1*x2_5 + D_x2_8_1*x2_4
    D_c2_0_2 = D_x2_4_2*x2_8 - D_x2_5_2*x2_7 - D_x2_7_2*x2_5 + D_x2_8_2*x2_4
    D_c2_0_3 = D_x2_4_3*x2_8 - D_x2_5_3*x2_7 - D_x2_7_3*x2_5 + D_x2_8_3*x2_4
    D_c2_0_4 = D_x2_4_4*x2_8 - D_x2_5_4*x2_7 - D_x2_7_4*x2_5 + D_x2_8_4*x2_4
    D_c2_0_5 = D_x2_4_5*x2_8 - D_x2_5_5*x2_7 - D_x2_7_5*x2_5 + D_x2_8_5*x2_4
    D_c2_0_6 = D_x2_4_6*x2_8 - D_x2_5_6*x2_7 - D_x2_7_6*x2_5 + D_x2_8_6*x2_4
    D_c2_0_7 = D_x2_4_7*x2_8 - D_x2_5_7*x2_7 - D_x2_7_7*x2_5 + D_x2_8_7*x2_4
    D_c2_0_8 = D_x2_4_8*x2_8 - D_x2_5_8*x2_7 - D_x2_7_8*x2_5 + D_x2_8_8*x2_4
    D_c2_1_0 = -D_x2_3_0*x2_8 + D_x2_5_0*x2_6 + D_x2_6_0*x2_5 - D_x2_8_0*x2_3
    D_c2_1_1 = -D_x2_3_1*x2_8 + D_x2_5_1*x2_6 + D_x2_6_1*x2_5 - D_x2_8_1*x2_3
    D_c2_1_2 = -D_x2_3_2*x2_8 + D_x2_5_2*x2_6 + D_x2_6_2*x2_5 - D_x2_8_2*x2_3
    D_c2_1_3 = -D_x2_3_3*x2_8 + D_x2_5_3*x2_6 + D_x2_6_3*x2_5 - D_x2_8_3*x2_3
    D_c2_1_4 = -D_x2_3_4*x2_8 + D_x2_5_4*x2_6 + D_x2_6_4*x2_5 - D_x2_8_4*x2_3
    D_c2_1_5 = -D_x2_3_5*x2_8 + D_x2_5_5*x2_6 + D_x2_6_5*x2_5 - D_x2_8_5*x2_3
    D_c2_1_6 = -D_x2_3_6*x2_8 + D_x2_5_6*x2_6 + D_x2_6_6*x2_5 - D_x2_8_6*x2_3
    D_c2_1_7 = -D_x2_3_7*x2_8 + D_x2_5_7*x2_6 + D_x2_6_7*x2_5 - D_x2_8_7*x2_3
    D_c2_1_8 = -D_x2_3_8*x2_8 + D_x2_5_8*x2_6 + D_x2_6_8*x2_5 - D_x2_8_8*x2_3
    D_c2_2_0 = D_x2_3_0*x2_7 - D_x2_4_0*x2_6 - D_x2_6_0*x2_4 + D_x2_7_0*x2_3
    D_c2_2_1 = D_x2_3_1*x2_7 - D_x2_4_1*x2_6 - D_x2_6_1*x2_4 + D_x2_7_1*x2_3
    D_c2_2_2 = D_x2_3_2*x2_7 - D_x2_4_2*x2_6 - D_x2_6_2*x2_4 + D_x2_7_2*x2_3
    D_c2_2_3 = D_x2_3_3*x2_7 - D_x2_4_3*x2_6 - D_x2_6_3*x2_4 + D_x2_7_3*x2_3
    D_c2_2_4 = D_x2_3_4*x2_7 - D_x2_4_4*x2_6 - D_x2_6_4*x2_4 + D_x2_7_4*x2_3
    D_c2_2_5 = D_x2_3_5*x2_7 - D_x2_4_5*x2_6 - D_x2_6_5*x2_4 + D_x2_7_5*x2_3
    D_c2_2_6 = D_x2_3_6*x2_7 - D_x2_4_6*x2_6 - D_x2_6_6*x2_4 + D_x2_7_6*x2_3
    D_c2_2_7 = D_x2_3_7*x2_7 - D_x2_4_7*x2_6 - D_x2_6_7*x2_4 + D_x2_7_7*x2_3
    D_c2_2_8 = D_x2_3_8*x2_7 - D_x2_4_8*x2_6 - D_x2_6_8*x2_4 + D_x2_7_8*x2_3
    D_c2_3_0 = -D_x2_1_0*x2_8 + D_x2_2_0*x2_7 + D_x2_7_0*x2_2 - D_x2_8_0*x2_1
    D_c2_3_1 = -D_x2_1_1*x2_8 + D_x2_2_1*x2_7 + D_x2_7_1*x2_2 - D_x2_8_1*x2_1
    D_c2_3_2 = -D_x2_1_2*x2_8 + D_x2_2_2*x2_7 + D_x2_7_2*x2_2 - D_x2_8_2*x2_1
    D_c2_3_3 = -D_x2_1_3*x2_8 + D_x2_2_3*x2_7 + D_x2_7_3*x2_2 - D_x2_8_3*x2_1
    D_c2_3_4 = -D_x2_1_4*x2_8 + D_x2_2_4*x2_7 + D_x2_7_4*x2_2 - D_x2_8_4*x2_1
    D_c2_3_5 = -D_x2_1_5*x2_8 + D_x2_2_5*x2_7 + D_x2_7_5*x2_2 - D_x2_8_5*x2_1
    D_c2_3_6 = -D_x2_1_6*x2_8 + D_x2_2_6*x2_7 + D_x2_7_6*x2_2 - D_x2_8_6*x2_1
    D_c2_3_7 = -D_x2_1_7*x2_8 + D_x2_2_7*x2_7 + D_x2_7_7*x2_2 - D_x2_8_7*x2_1
    D_c2_3_8 = -D_x2_1_8*x2_8 + D_x2_2_8*x2_7 + D_x2_7_8*x2_2 - D_x2_8_8*x2_1
    D_c2_4_0 = D_x2_0_0*x2_8 - D_x2_2_0*x2_6 - D_x2_6_0*x2_2 + D_x2_8_0*x2_0
    D_c2_4_1 = D_x2_0_1*x2_8 - D_x2_2_1*x2_6 - D_x2_6_1*x2_2 + D_x2_8_1*x2_0
    D_c2_4_2 = D_x2_0_2*x2_8 - D_x2_2_2*x2_6 - D_x2_6_2*x2_2 + D_x2_8_2*x2_0
    D_c2_4_3 = D_x2_0_3*x2_8 - D_x2_2_3*x2_6 - D_x2_6_3*x2_2 + D_x2_8_3*x2_0
    D_c2_4_4 = D_x2_0_4*x2_8 - D_x2_2_4*x2_6 - D_x2_6_4*x2_2 + D_x2_8_4*x2_0
    D_c2_4_5 = D_x2_0_5*x2_8 - D_x2_2_5*x2_6 - D_x2_6_5*x2_2 + D_x2_8_5*x2_0
    D_c2_4_6 = D_x2_0_6*x2_8 - D_x2_2_6*x2_6 - D_x2_6_6*x2_2 + D_x2_8_6*x2_0
    D_c2_4_7 = D_x2_0_7*x2_8 - D_x2_2_7*x2_6 - D_x2_6_7*x2_2 + D_x2_8_7*x2_0
    D_c2_4_8 = D_x2_0_8*x2_8 - D_x2_2_8*x2_6 - D_x2_6_8*x2_2 + D_x2_8_8*x2_0
    D_c2_5_0 = -D_x2_0_0*x2_7 + D_x2_1_0*x2_6 + D_x2_6_0*x2_1 - D_x2_7_0*x2_0
    D_c2_5_1 = -D_x2_0_1*x2_7 + D_x2_1_1*x2_6 + D_x2_6_1*x2_1 - D_x2_7_1*x2_0
    D_c2_5_2 = -D_x2_0_2*x2_7 + D_x2_1_2*x2_6 + D_x2_6_2*x2_1 - D_x2_7_2*x2_0
    D_c2_5_3 = -D_x2_0_3*x2_7 + D_x2_1_3*x2_6 + D_x2_6_3*x2_1 - D_x2_7_3*x2_0
    D_c2_5_4 = -D_x2_0_4*x2_7 + D_x2_1_4*x2_6 + D_x2_6_4*x2_1 - D_x2_7_4*x2_0
    D_c2_5_5 = -D_x2_0_5*x2_7 + D_x2_1_5*x2_6 + D_x2_6_5*x2_1 - D_x2_7_5*x2_0
    D_c2_5_6 = -D_x2_0_6*x2_7 + D_x2_1_6*x2_6 + D_x2_6_6*x2_1 - D_x2_7_6*x2_0
    D_c2_5_7 = -D_x2_0_7*x2_7 + D_x2_1_7*x2_6 + D_x2_6_7*x2_1 - D_x2_7_7*x2_0
    D_c2_5_8 = -D_x2_0_8*x2_7 + D_x2_1_8*x2_6 + D_x2_6_8*x2_1 - D_x2_7_8*x2_0
    D_c2_6_0 = D_x2_1_0*x2_5 - D_x2_2_0*x2_4 - D_x2_4_0*x2_2 + D_x2_5_0*x2_1
    D_c2_6_1 = D_x2_1_1*x2_5 - D_x2_2_1*x2_4 - D_x2_4_1*x2_2 + D_x2_5_1*x2_1
    D_c2_6_2 = D_x2_1_2*x2_5 - D_x2_2_2*x2_4 - D_x2_4_2*x2_2 + D_x2_5_2*x2_1
    D_c2_6_3 = D_x2_1_3*x2_5 - D_x2_2_3*x2_4 - D_x2_4_3*x2_2 + D_x2_5_3*x2_1
    D_c2_6_4 = D_x2_1_4*x2_5 - D_x2_2_4*x2_4 - D_x2_4_4*x2_2 + D_x2_5_4*x2_1
    D_c2_6_5 = D_x2_1_5*x2_5 - D_x2_2_5*x2_4 - D_x2_4_5*x2_2 + D_x2_5_5*x2_1
    D_c2_6_6 = D_x2_1_6*x2_5 - D_x2_2_6*x2_4 - D_x2_4_6*x2_2 + D_x2_5_6*x2_1
    D_c2_6_7 = D_x2_1_7*x2_5 - D_x2_2_7*x2_4 - D_x2_4_7*x2_2 + D_x2_5_7*x2_1
    D_c2_6_8 = D_x2_1_8*x2_5 - D_x2_2_8*x2_4 - D_x2_4_8*x2_2 + D_x2_5_8*x2_1
    D_c2_7_0 = -D_x2_0_0*x2_5 + D_x2_2_0*x2_3 + D_x2_3_0*x2_2 - D_x2_5_0*x2_0
    D_c2_7_1 = -D_x2_0_1*x2_5 + D_x2_2_1*x2_3 + D_x2_3_1*x2_2 - D_x2_5_1*x2_0
    D_c2_7_2 = -D_x2_0_2*x2_5 + D_x2_2_2*x2_3 + D_x2_3_2*x2_2 - D_x2_5_2*x2_0
    D_c2_7_3 = -D_x2_0_3*x2_5 + D_x2_2_3*x2_3 + D_x2_3_3*x2_2 - D_x2_5_3*x2_0
    D_c2_7_4 = -D_x2_0_4*x2_5 + D_x2_2_4*x2_3 + D_x2_3_4*x2_2 - D_x2_5_4*x2_0
    D_c2_7_5 = -D_x2_0_5*x2_5 + D_x2_2_5*x2_3 + D_x2_3_5*x2_2 - D_x2_5_5*x2_0
    D_c2_7_6 = -D_x2_0_6*x2_5 + D_x2_2_6*x2_3 + D_x2_3_6*x2_2 - D_x2_5_6*x2_0
    D_c2_7_7 = -D_x2_0_7*x2_5 + D_x2_2_7*x2_3 + D_x2_3_7*x2_2 - D_x2_5_7*x2_0
    D_c2_7_8 = -D_x2_0_8*x2_5 + D_x2_2_8*x2_3 + D_x2_3_8*x2_2 - D_x2_5_8*x2_0
    D_c2_8_0 = D_x2_0_0*x2_4 - D_x2_1_0*x2_3 - D_x2_3_0*x2_1 + D_x2_4_0*x2_0
    D_c2_8_1 = D_x2_0_1*x2_4 - D_x2_1_1*x2_3 - D_x2_3_1*x2_1 + D_x2_4_1*x2_0
    D_c2_8_2 = D_x2_0_2*x2_4 - D_x2_1_2*x2_3 - D_x2_3_2*x2_1 + D_x2_4_2*x2_0
    D_c2_8_3 = D_x2_0_3*x2_4 - D_x2_1_3*x2_3 - D_x2_3_3*x2_1 + D_x2_4_3*x2_0
    D_c2_8_4 = D_x2_0_4*x2_4 - D_x2_1_4*x2_3 - D_x2_3_4*x2_1 + D_x2_4_4*x2_0
    D_c2_8_5 = D_x2_0_5*x2_4 - D_x2_1_5*x2_3 - D_x2_3_5*x2_1 + D_x2_4_5*x2_0
    D_c2_8_6 = D_x2_0_6*x2_4 - D_x2_1_6*x2_3 - D_x2_3_6*x2_1 + D_x2_4_6*x2_0
    D_c2_8_7 = D_x2_0_7*x2_4 - D_x2_1_7*x2_3 - D_x2_3_7*x2_1 + D_x2_4_7*x2_0
    D_c2_8_8 = D_x2_0_8*x2_4 - D_x2_1_8*x2_3 - D_x2_3_8*x2_1 + D_x2_4_8*x2_0
    d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2
    zt38 = 1/(2*d2)
    zt39 = 1/(2*d2**2)
    zt40 = c2_0*zt39
    zt41 = c2_1*zt39
    zt42 = c2_2*zt39
    zt43 = c2_3*zt39
    zt44 = c2_4*zt39
    zt45 = c2_5*zt39
    zt46 = c2_6*zt39
    zt47 = c2_7*zt39
    zt48 = c2_8*zt39
    D_d2_0 = D_c2_0_0*x2_0 + D_c2_1_0*x2_1 + D_c2_2_0*x2_2 + D_x2_0_0*c2_0 + D_x2_1_0*c2_1 + D_x2_2_0*c2_2
    D_d2_1 = D_c2_0_1*x2_0 + D_c2_1_1*x2_1 + D_c2_2_1*x2_2 + D_x2_0_1*c2_0 + D_x2_1_1*c2_1 + D_x2_2_1*c2_2
    D_d2_2 = D_c2_0_2*x2_0 + D_c2_1_2*x2_1 + D_c2_2_2*x2_2 + D_x2_0_2*c2_0 + D_x2_1_2*c2_1 + D_x2_2_2*c2_2
    D_d2_3 = D_c2_0_3*x2_0 + D_c2_1_3*x2_1 + D_c2_2_3*x2_2 + D_x2_0_3*c2_0 + D_x2_1_3*c2_1 + D_x2_2_3*c2_2
    D_d2_4 = D_c2_0_4*x2_0 + D_c2_1_4*x2_1 + D_c2_2_4*x2_2 + D_x2_0_4*c2_0 + D_x2_1_4*c2_1 + D_x2_2_4*c2_2
    D_d2_5 = D_c2_0_5*x2_0 + D_c2_1_5*x2_1 + D_c2_2_5*x2_2 + D_x2_0_5*c2_0 + D_x2_1_5*c2_1 + D_x2_2_5*c2_2
    D_d2_6 = D_c2_0_6*x2_0 + D_c2_1_6*x2_1 + D_c2_2_6*x2_2 + D_x2_0_6*c2_0 + D_x2_1_6*c2_1 + D_x2_2_6*c2_2
    D_d2_7 = D_c2_0_7*x2_0 + D_c2_1_7*x2_1 + D_c2_2_7*x2_2 + D_x2_0_7*c2_0 + D_x2_1_7*c2_1 + D_x2_2_7*c2_2
    D_d2_8 = D_c2_0_8*x2_0 + D_c2_1_8*x2_1 + D_c2_2_8*x2_2 + D_x2_0_8*c2_0 + D_x2_1_8*c2_1 + D_x2_2_8*c2_2
    x3_0 = c2_0*zt38 + x2_0/2
    x3_1 = c2_1*zt38 + x2_1/2
    x3_2 = c2_2*zt38 + x2_2/2
    x3_3 = c2_3*zt38 + x2_3/2
    x3_4 = c2_4*zt38 + x2_4/2
    x3_5 = c2_5*zt38 + x2_5/2
    x3_6 = c2_6*zt38 + x2_6/2
    x3_7 = c2_7*zt38 + x2_7/2
    x3_8 = c2_8*zt38 + x2_8/2
    D_x3_0_0 = D_c2_0_0*zt38 - D_d2_0*zt40 + D_x2_0_0/2
    D_x3_0_1 = D_c2_0_1*zt38 - D_d2_1*zt40 + D_x2_0_1/2
    D_x3_0_2 = D_c2_0_2*zt38 - D_d2_2*zt40 + D_x2_0_2/2
    D_x3_0_3 = D_c2_0_3*zt38 - D_d2_3*zt40 + D_x2_0_3/2
    D_x3_0_4 = D_c2_0_4*zt38 - D_d2_4*zt40 + D_x2_0_4/2
    D_x3_0_5 = D_c2_0_5*zt38 - D_d2_5*zt40 + D_x2_0_5/2
    D_x3_0_6 = D_c2_0_6*zt38 - D_d2_6*zt40 + D_x2_0_6/2
    D_x3_0_7 = D_c2_0_7*zt38 - D_d2_7*zt40 + D_x2_0_7/2
    D_x3_0_8 = D_c2_0_8*zt38 - D_d2_8*zt40 + D_x2_0_8/2
    D_x3_1_0 = D_c2_1_0*zt38 - D_d2_0*zt41 + D_x2_1_0/2
    D_x3_1_1 = D_c2_1_1*zt38 - D_d2_1*zt41 + D_x2_1_1/2
    D_x3_1_2 = D_c2_1_2*zt38 - D_d2_2*zt41 + D_x2_1_2/2
    D_x3_1_3 = D_c2_1_3*zt38 - D_d2_3*zt41 + D_x2_1_3/2
    D_x3_1_4 = D_c2_1_4*zt38 - D_d2_4*zt41 + D_x2_1_4/2
    D_x3_1_5 = D_c2_1_5*zt38 - D_d2_5*zt41 + D_x2_1_5/2
    D_x3_1_6 = D_c2_1_6*zt38 - D_d2_6*zt41 + D_x2_1_6/2
    D_x3_1_7 = D_c2_1_7*zt38 - D_d2_7*zt41 + D_x2_1_7/2
    D_x3_1_8 = D_c2_1_8*zt38 - D_d2_8*zt41 + D_x2_1_8/2
    D_x3_2_0 = D_c2_2_0*zt38 - D_d2_0*zt42 + D_x2_2_0/2
    D_x3_2_1 = D_c2_2_1*zt38 - D_d2_1*zt42 + D_x2_2_1/2
    D_x3_2_2 = D_c2_2_2*zt38 - D_d2_2*zt42 + D_x2_2_2/2
    D_x3_2_3 = D_c2_2_3*zt38 - D_d2_3*zt42 + D_x2_2_3/2
    D_x3_2_4 = D_c2_2_4*zt38 - D_d2_4*zt42 + D_x2_2_4/2
    D_x3_2_5 = D_c2_2_5*zt38 - D_d2_5*zt42 + D_x2_2_5/2
    D_x3_2_6 = D_c2_2_6*zt38 - D_d2_6*zt42 + D_x2_2_6/2
    D_x3_2_7 = D_c2_2_7*zt38 - D_d2_7*zt42 + D_x2_2_7/2
    D_x3_2_8 = D_c2_2_8*zt38 - D_d2_8*zt42 + D_x2_2_8/2
    D_x3_3_0 = D_c2_3_0*zt38 - D_d2_0*zt43 + D_x2_3_0/2
    D_x3_3_1 = D_c2_3_1*zt38 - D_d2_1*zt43 + D_x2_3_1/2
    D_x3_3_2 = D_c2_3_2*zt38 - D_d2_2*zt43 + D_x2_3_2/2
    D_x3_3_3 = D_c2_3_3*zt38 - D_d2_3*zt43 + D_x2_3_3/2
    D_x3_3_4 = D_c2_3_4*zt38 - D_d2_4*zt43 + D_x2_3_4/2
    D_x3_3_5 = D_c2_3_5*zt38 - D_d2_5*zt43 + D_x2_3_5/2
    D_x3_3_6 = D_c2_3_6*zt38 - D_d2_6*zt43 + D_x2_3_6/2
    D_x3_3_7 = D_c2_3_7*zt38 - D_d2_7*zt43 + D_x2_3_7/2
    D_x3_3_8 = D_c2_3_8*zt38 - D_d2_8*zt43 + D_x2_3_8/2
    D_x3_4_0 = D_c2_4_0*zt38 - D_d2_0*zt44 + D_x2_4_0/2
    D_x3_4_1 = D_c2_4_1*zt38 - D_d2_1*zt44 + D_x2_4_1/2
    D_x3_4_2 = D_c2_4_2*zt38 - D_d2_2*zt44 + D_x2_4_2/2
    D_x3_4_3 = D_c2_4_3*zt38 - D_d2_3*zt44 + D_x2_4_3/2
    D_x3_4_4 = D_c2_4_4*zt38 - D_d2_4*zt44 + D_x2_4_4/2
    D_x3_4_5 = D_c2_4_5*zt38 - D_d2_5*zt44 + D_x2_4_5/2
    D_x3_4_6 = D_c2_4_6*zt38 - D_d2_6*zt44 + D_x2_4_6/2
    D_x3_4_7 = D_c2_4_7*zt38 - D_d2_7*zt44 + D_x2_4_7/2
    D_x3_4_8 = D_c2_4_8*zt38 - D_d2_8*zt44 + D_x2_4_8/2
    D_x3_5_0 = D_c2_5_0*zt38 - D_d2_0*zt45 + D_x2_5_0/2
    D_x3_5_1 = D_c2_5_1*zt38 - D_d2_1*zt45 + D_x2_5_1/2
    D_x3_5_2 = D_c2_5_2*zt38 - D_d2_2*zt45 + D_x2_5_2/2
    D_x3_5_3 = D_c2_5_3*zt38 - D_d2_3*zt45 + D_x2_5_3/2
    D_x3_5_4 = D_c2_5_4*zt38 - D_d2_4*zt45 + D_x2_5_4/2
    D_x3_5_5 = D_c2_5_5*zt38 - D_d2_5*zt45 + D_x2_5_5/2
    D_x3_5_6 = D_c2_5_6*zt38 - D_d2_6*zt45 + D_x2_5_6/2
    D_x3_5_7 = D_c2_5_7*zt38 - D_d2_7*zt45 + D_x2_5_7/2
    D_x3_5_8 = D_c2_5_8*zt38 - D_d2_8*zt45 + D_x2_5_8/2
    D_x3_6_0 = D_c2_6_0*zt38 - D_d2_0*zt46 + D_x2_6_0/2
    D_x3_6_1 = D_c2_6_1*zt38 - D_d2_1*zt46 + D_x2_6_1/2
    D_x3_6_2 = D_c2_6_2*zt38 - D_d2_2*zt46 + D_x2_6_2/2
    D_x3_6_3 = D_c2_6_3*zt38 - D_d2_3*zt46 + D_x2_6_3/2
    D_x3_6_4 = D_c2_6_4*zt38 - D_d2_4*zt46 + D_x2_6_4/2
    D_x3_6_5 = D_c2_6_5*zt38 - D_d2_5*zt46 + D_x2_6_5/2
    D_x3_6_6 = D_c2_6_6*zt38 - D_d2_6*zt46 + D_x2_6_6/2
    D_x3_6_7 = D_c2_6_7*zt38 - D_d2_7*zt46 + D_x2_6_7/2
    D_x3_6_8 = D_c2_6_8*zt38 - D_d2_8*zt46 + D_x2_6_8/2
    D_x3_7_0 = D_c2_7_0*zt38 - D_d2_0*zt47 + D_x2_7_0/2
    D_x3_7_1 = D_c2_7_1*zt38 - D_d2_1*zt47 + D_x2_7_1/2
    D_x3_7_2 = D_c2_7_2*zt38 - D_d2_2*zt47 + D_x2_7_2/2
    D_x3_7_3 = D_c2_7_3*zt38 - D_d2_3*zt47 + D_x2_7_3/2
    D_x3_7_4 = D_c2_7_4*zt38 - D_d2_4*zt47 + D_x2_7_4/2
    D_x3_7_5 = D_c2_7_5*zt38 - D_d2_5*zt47 + D_x2_7_5/2
    D_x3_7_6 = D_c2_7_6*zt38 - D_d2_6*zt47 + D_x2_7_6/2
    D_x3_7_7 = D_c2_7_7*zt38 - D_d2_7*zt47 + D_x2_7_7/2
    D_x3_7_8 = D_c2_7_8*zt38 - D_d2_8*zt47 + D_x2_7_8/2
    D_x3_8_0 = D_c2_8_0*zt38 - D_d2_0*zt48 + D_x2_8_0/2
    D_x3_8_1 = D_c2_8_1*zt38 - D_d2_1*zt48 + D_x2_8_1/2
    D_x3_8_2 = D_c2_8_2*zt38 - D_d2_2*zt48 + D_x2_8_2/2
    D_x3_8_3 = D_c2_8_3*zt38 - D_d2_3*zt48 + D_x2_8_3/2
    D_x3_8_4 = D_c2_8_4*zt38 - D_d2_4*zt48 + D_x2_8_4/2
    D_x3_8_5 = D_c2_8_5*zt38 - D_d2_5*zt48 + D_x2_8_5/2
    D_x3_8_6 = D_c2_8_6*zt38 - D_d2_6*zt48 + D_x2_8_6/2
    D_x3_8_7 = D_c2_8_7*zt38 - D_d2_7*zt48 + D_x2_8_7/2
    D_x3_8_8 = D_c2_8_8*zt38 - D_d2_8*zt48 + D_x2_8_8/2
    c3_0 = x3_4*x3_8 - x3_5*x3_7
    c3_1 = -x3_3*x3_8 + x3_5*x3_6
    c3_2 = x3_3*x3_7 - x3_4*x3_6
    c3_3 = -x3_1*x3_8 + x3_2*x3_7
    c3_4 = x3_0*x3_8 - x3_2*x3_6
    c3_5 = -x3_0*x3_7 + x3_1*x3_6
    c3_6 = x3_1*x3_5 - x3_2*x3_4
    c3_7 = -x3_0*x3_5 + x3_2*x3_3
    c3_8 = x3_0*x3_4 - x3_1*x3_3
    D_c3_0_0 = D_x3_4_0*x3_8 - D_x3_5_0*x3_7 - D_x3_7_0*x3_5 + D_x3_8_0*x3_4
    D_c3_0_1 = D_x3_4_1*x3_8 - D_x3_5_1*x3_7 - D_x3_7_1*x3_5 + D_x3_8_1*x3_4
    D_c3_0_2 = D_x3_4_2*x3_8 - D_x3_5_2*x3_7 - D_x3_7_2*x3_5 + D_x3_8_2*x3_4
    D_c3_0_3 = D_x3_4_3*x3_8 - D_x3_5_3*x3_7 - D_x3_7_3*x3_5 + D_x3_8_3*x3_4
    D_c3_0_4 = D_x3_4_4*x3_8 - D_x3_5_4*x3_7 - D_x3_7_4*x3_5 + D_x3_8_4*x3_4
    D_c3_0_5 = D_x3_4_5*x3_8 - D_x3_5_5*x3_7 - D_x3_7_5*x3_5 + D_x3_8_5*x3_4
    D_c3_0_6 = D_x3_4_6*x3_8 - D_x3_5_6*x3_7 - D_x3_7_6*x3_5 + D_x3_8_6*x3_4
    D_c3_0_7 = D_x3_4_7*x3_8 - D_x3_5_7*x3_7 - D_x3_7_7*x3_5 + D_x3_8_7*x3_4
    D_c3_0_8 = D_x3_4_8*x3_8 - D_x3_5_8*x3_7 - D_x3_7_8*x3_5 + D_x3_8_8*x3_4
    D_c3_1_0 = -D_x3_3_0*x3_8 + D_x3_5_0*x3_6 + D_x3_6_0*x3_5 - D_x3_8_0*x3_3
    D_c3_1_1 = -D_x3_3_1*x3_8 + D_x3_5_1*x3_6 + D_x3_6_1*x3_5 - D_x3_8_1*x3_3
    D_c3_1_2 = -D_x3_3_2*x3_8 + D_x3_5_2*x3_6 + D_x3_6_2*x3_5 - D_x3_8_2*x3_3
    D_c3_1_3 = -D_x3_3_3*x3_8 + D_x3_5_3*x3_6 + D_x3_6_3*x3_5 - D_x3_8_3*x3_3
    D_c3_1_4 = -D_x3_3_4*x3_8 + D_x3_5_4*x3_6 + D_x3_6_4*x3_5 - D_x3_8_4*x3_3
    D_c3_1_5 = -D_x3_3_5*x3_8 + D_x3_5_5*x3_6 + D_x3_6_5*x3_5 - D_x3_8_5*x3_3
    D_c3_1_6 = -D_x3_3_6*x3_8 + D_x3_5_6*x3_6 + D_x3_6_6*x3_5 - D_x3_8_6*x3_3
    D_c3_1_7 = -D_x3_3_7*x3_8 + D_x3_5_7*x3_6 + D_x3_6_7*x3_5 - D_x3_8_7*x3_3
    D_c3_1_8 = -D_x3_3_8*x3_8 + D_x3_5_8*x3_6 + D_x3_6_8*x3_5 - D_x3_8_8*x3_3
    D_c3_2_0 = D_x3_3_0*x3_7 - D_x3_4_0*x3_6 - D_x3_6_0*x3_4 + D_x3_7_0*x3_3
    D_c3_2_1 = D_x3_3_1*x3_7 - D_x3_4_1*x3_6 - D_x3_6_1*x3_4 + D_x3_7_1*x3_3
    D_c3_2_2 = D_x3_3_2*x3_7 - D_x3_4_2*x3_6 - D_x3_6_2*x3_4 + D_x3_7_2*x3_3
    D_c3_2_3 = D_x3_3_3*x3_7 - D_x3_4_3*x3_6 - D_x3_6_3*x3_4 + D_x3_7_3*x3_3
    D_c3_2_4 = D_x3_3_4*x3_7 - D_x3_4_4*x3_6 - D_x3_6_4*x3_4 + D_x3_7_4*x3_3
    D_c3_2_5 = D_x3_3_5*x3_7 - D_x3_4_5*x3_6 - D_x3_6_5*x3_4 + D_x3_7_5*x3_3
    D_c3_2_6 = D_x3_3_6*x3_7 - D_x3_4_6*x3_6 - D_x3_6_6*x3_4 + D_x3_7_6*x3_3
    D_c3_2_7 = D_x3_3_7*x3_7 - D_x3_4_7*x3_6 - D_x3_6_7*x3_4 + D_x3_7_7*x3_3
    D_c3_2_8 = D_x3_3_8*x3_7 - D_x3_4_8*x3_6 - D_x3_6_8*x3_4 + D_x3_7_8*x3_3
    D_c3_3_0 = -D_x3_1_0*x3_8 + D_x3_2_0*x3_7 + D_x3_7_0*x3_2 - D_x3_8_0*x3_1
    D_c3_3_1 = -D_x3_1_1*x3_8 + D_x3_2_1*x3_7 + D_x3_7_1*x3_2 - D_x3_8_1*x3_1
    D_c3_3_2 = -D_x3_1_2*x3_8 + D_x3_2_2*x3_7 + D_x3_7_2*x3_2 - D_x3_8_2*x3_1
    D_c3_3_3 = -D_x3_1_3*x3_8 + D_x3_2_3*x3_7 + D_x3_7_3*x3_2 - D_x3_8_3*x3_1
    D_c3_3_4 = -D_x3_1_4*x3_8 + D_x3_2_4*x3_7 + D_x3_7_4*x3_2 - D_x3_8_4*x3_1
    D_c3_3_5 = -D_x3_1_5*x3_8 + D_x3_2_5*x3_7 + D_x3_7_5*x3_2 - D_x3_8_5*x3_1
    D_c3_3_6 = -D_x3_1_6*x3_8 + D_x3_2_6*x3_7 + D_x3_7_6*x3_2 - D_x3_8_6*x3_1
    D_c3_3_7 = -D_x3_1_7*x3_8 + D_x3_2_7*x3_7 + D_x3_7_7*x3_2 - D_x3_8_7*x3_1
    D_c3_3_8 = -D_x3_1_8*x3_8 + D_x3_2_8*x3_7 + D_x3_7_8*x3_2 - D_x3_8_8*x3_1
    D_c3_4_0 = D_x3_0_0*x3_8 - D_x3_2_0*x3_6 - D_x3_6_0*x3_2 + D_x3_8_0*x3_0
    D_c3_4_1 = D_x3_0_1*x3_8 - D_x3_2_1*x3_6 - D_x3_6_1*x3_2 + D_x3_8_1*x3_0
    D_c3_4_2 = D_x3_0_2*x3_8 - D_x3_2_2*x3_6 - D_x3_6_2*x3_2 + D_x3_8_2*x3_0
    D_c3_4_3 = D_x3_0_3*x3_8 - D_x3_2_3*x3_6 - D_x3_6_3*x3_2 + D_x3_8_3*x3_0
    D_c3_4_4 = D_x3_0_4*x3_8 - D_x3_2_4*x3_6 - D_x3_6_4*x3_2 + D_x3_8_4*x3_0
    D_c3_4_5 = D_x3_0_5*x3_8 - D_x3_2_5*x3_6 - D_x3_6_5*x3_2 + D_x3_8_5*x3_0
    D_c3_4_6 = D_x3_0_6*x3_8 - D_x3_2_6*x3_6 - D_x3_6_6*x3_2 + D_x3_8_6*x3_0
    D_c3_4_7 = D_x3_0_7*x3_8 - D_x3_2_7*x3_6 - D_x3_6_7*x3_2 + D_x3_8_7*x3_0
    D_c3_4_8 = D_x3_0_8*x3_8 - D_x3_2_8*x3_6 - D_x3_6_8*x3_2 + D_x3_8_8*x3_0
    D_c3_5_0 = -D_x3_0_0*x3_7 + D_x3_1_0*x3_6 + D_x3_6_0*x3_1 - D_x3_7_0*x3_0
    D_c3_5_1 = -D_x3_0_1*x3_7 + D_x3_1_1*x3_6 + D_x3_6_1*x3_1 - D_x3_7_1*x3_0
    D_c3_5_2 = -D_x3_0_2*x3_7 + D_x3_1_2*x3_6 + D_x3_6_2*x3_1 - D_x3_7_2*x3_0
    D_c3_5_3 = -D_x3_0_3*x3_7 + D_x3_1_3*x3_6 + D_x3_6_3*x3_1 - D_x3_7_3*x3_0
    D_c3_5_4 = -D_x3_0_4*x3_7 + D_x3_1_4*x3_6 + D_x3_6_4*x3_1 - D_x3_7_4*x3_0
    D_c3_5_5 = -D_x3_0_5*x3_7 + D_x3_1_5*x3_6 + D_x3_6_5*x3_1 - D_x3_7_5*x3_0
    D_c3_5_6 = -D_x3_0_6*x3_7 + D_x3_1_6*x3_6 + D_x3_6_6*x3_1 - D_x3_7_6*x3_0
    D_c3_5_7 = -D_x3_0_7*x3_7 + D_x3_1_7*x3_6 + D_x3_6_7*x3_1 - D_x3_7_7*x3_0
    D_c3_5_8 = -D_x3_0_8*x3_7 + D_x3_1_8*x3_6 + D_x3_6_8*x3_1 - D_x3_7_8*x3_0
    D_c3_6_0 = D_x3_1_0*x3_5 - D_x3_2_0*x3_4 - D_x3_4_0*x3_2 + D_x3_5_0*x3_1
    D_c3_6_1 = D_x3_1_1*x3_5 - D_x3_2_1*x3_4 - D_x3_4_1*x3_2 + D_x3_5_1*x3_1
    D_c3_6_2 = D_x3_1_2*x3_5 - D_x3_2_2*x3_4 - D_x3_4_2*x3_2 + D_x3_5_2*x3_1
    D_c3_6_3 = D_x3_1_3*x3_5 - D_x3_2_3*x3_4 - D_x3_4_3*x3_2 + D_x3_5_3*x3_1
    D_c3_6_4 = D_x3_1_4*x3_5 - D_x3_2_4*x3_4 - D_x3_4_4*x3_2 + D_x3_5_4*x3_1
    D_c3_6_5 = D_x3_1_5*x3_5 - D_x3_2_5*x3_4 - D_x3_4_5*x3_2 + D_x3_5_5*x3_1
    D_c3_6_6 = D_x3_1_6*x3_5 - D_x3_2_6*x3_4 - D_x3_4_6*x3_2 + D_x3_5_6*x3_1
    D_c3_6_7 = D_x3_1_7*x3_5 - D_x3_2_7*x3_4 - D_x3_4_7*x3_2 + D_x3_5_7*x3_1
    D_c3_6_8 = D_x3_1_8*x3_5 - D_x3_2_8*x3_4 - D_x3_4_8*x3_2 + D_x3_5_8*x3_1
    D_c3_7_0 = -D_x3_0_0*x3_5 + D_x3_2_0*x3_3 + D_x3_3_0*x3_2 - D_x3_5_0*x3_0
    D_c3_7_1 = -D_x3_0_1*x3_5 + D_x3_2_1*x3_3 + D_x3_3_1*x3_2 - D_x3_5_1*x3_0
    D_c3_7_2 = -D_x3_0_2*x3_5 + D_x3_2_2*x3_3 + D_x3_3_2*x3_2 - D_x3_5_2*x3_0
    D_c3_7_3 = -D_x3_0_3*x3_5 + D_x3_2_3*x3_3 + D_x3_3_3*x3_2 - D_x3_5_3*x3_0
    D_c3_7_4 = -D_x3_0_4*x3_5 + D_x3_2_4*x3_3 + D_x3_3_4*x3_2 - D_x3_5_4*x3_0
    D_c3_7_5 = -D_x3_0_5*x3_5 + D_x3_2_5*x3_3 + D_x3_3_5*x3_2 - D_x3_5_5*x3_0
    D_c3_7_6 = -D_x3_0_6*x3_5 + D_x3_2_6*x3_3 + D_x3_3_6*x3_2 - D_x3_5_6*x3_0
    D_c3_7_7 = -D_x3_0_7*x3_5 + D_x3_2_7*x3_3 + D_x3_3_7*x3_2 - D_x3_5_7*x3_0
    D_c3_7_8 = -D_x3_0_8*x3_5 + D_x3_2_8*x3_3 + D_x3_3_8*x3_2 - D_x3_5_8*x3_0
    D_c3_8_0 = D_x3_0_0*x3_4 - D_x3_1_0*x3_3 - D_x3_3_0*x3_1 + D_x3_4_0*x3_0
    D_c3_8_1 = D_x3_0_1*x3_4 - D_x3_1_1*x3_3 - D_x3_3_1*x3_1 + D_x3_4_1*x3_0
    D_c3_8_2 = D_x3_0_2*x3_4 - D_x3_1_2*x3_3 - D_x3_3_2*x3_1 + D_x3_4_2*x3_0
    D_c3_8_3 = D_x3_0_3*x3_4 - D_x3_1_3*x3_3 - D_x3_3_3*x3_1 + D_x3_4_3*x3_0
    D_c3_8_4 = D_x3_0_4*x3_4 - D_x3_1_4*x3_3 - D_x3_3_4*x3_1 + D_x3_4_4*x3_0
    D_c3_8_5 = D_x3_0_5*x3_4 - D_x3_1_5*x3_3 - D_x3_3_5*x3_1 + D_x3_4_5*x3_0
    D_c3_8_6 = D_x3_0_6*x3_4 - D_x3_1_6*x3_3 - D_x3_3_6*x3_1 + D_x3_4_6*x3_0
    D_c3_8_7 = D_x3_0_7*x3_4 - D_x3_1_7*x3_3 - D_x3_3_7*x3_1 + D_x3_4_7*x3_0
    D_c3_8_8 = D_x3_0_8*x3_4 - D_x3_1_8*x3_3 - D_x3_3_8*x3_1 + D_x3_4_8*x3_0
    d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2
    zt49 = 1/(2*d3)
    zt50 = 1/(2*d3**2)
    zt51 = c3_0*zt50
    zt52 = c3_1*zt50
    zt53 = c3_2*zt50
    zt54 = c3_3*zt50
    zt55 = c3_4*zt50
    zt56 = c3_5*zt50
    zt57 = c3_6*zt50
    zt58 = c3_7*zt50
    zt59 = c3_8*zt50
    D_d3_0 = D_c3_0_0*x3_0 + D_c3_1_0*x3_1 + D_c3_2_0*x3_2 + D_x3_0_0*c3_0 + D_x3_1_0*c3_1 + D_x3_2_0*c3_2
    D_d3_1 = D_c3_0_1*x3_0 + D_c3_1_1*x3_1 + D_c3_2_1*x3_2 + D_x3_0_1*c3_0 + D_x3_1_1*c3_1 + D_x3_2_1*c3_2
    D_d3_2 = D_c3_0_2*x3_0 + D_c3_1_2*x3_1 + D_c3_2_2*x3_2 + D_x3_0_2*c3_0 + D_x3_1_2*c3_1 + D_x3_2_2*c3_2
    D_d3_3 = D_c3_0_3*x3_0 + D_c3_1_3*x3_1 + D_c3_2_3*x3_2 + D_x3_0_3*c3_0 + D_x3_1_3*c3_1 + D_x3_2_3*c3_2
    D_d3_4 = D_c3_0_4*x3_0 + D_c3_1_4*x3_1 + D_c3_2_4*x3_2 + D_x3_0_4*c3_0 + D_x3_1_4*c3_1 + D_x3_2_4*c3_2
    D_d3_5 = D_c3_0_5*x3_0 + D_c3_1_5*x3_1 + D_c3_2_5*x3_2 + D_x3_0_5*c3_0 + D_x3_1_5*c3_1 + D_x3_2_5*c3_2
    D_d3_6 = D_c3_0_6*x3_0 + D_c3_1_6*x3_1 + D_c3_2_6*x3_2 + D_x3_0_6*c3_0 + D_x3_1_6*c3_1 + D_x3_2_6*c3_2
    D_d3_7 = D_c3_0_7*x3_0 + D_c3_1_7*x3_1 + D_c3_2_7*x3_2 + D_x3_0_7*c3_0 + D_x3_1_7*c3_1 + D_x3_2_7*c3_2
    D_d3_8 = D_c3_0_8*x3_0 + D_c3_1_8*x3_1 + D_c3_2_8*x3_2 + D_x3_0_8*c3_0 + D_x3_1_8*c3_1 + D_x3_2_8*c3_2
    x4_0 = c3_0*zt49 + x3_0/2
    x4_1 = c3_1*zt49 + x3_1/2
    x4_2 = c3_2*zt49 + x3_2/2
    x4_3 = c3_3*zt49 + x3_3/2
    x4_4 = c3_4*zt49 + x3_4/2
    x4_5 = c3_5*zt49 + x3_5/2
    x4_6 = c3_6*zt49 + x3_6/2
    x4_7 = c3_7*zt49 + x3_7/2
    x4_8 = c3_8*zt49 + x3_8/2
    D_x4_0_0 = D_c3_0_0*zt49 - D_d3_0*zt51 + D_x3_0_0/2
    D_x4_0_1 = D_c3_0_1*zt49 - D_d3_1*zt51 + D_x3_0_1/2
    D_x4_0_2 = D_c3_0_2*zt49 - D_d3_2*zt51 + D_x3_0_2/2
    D_x4_0_3 = D_c3_0_3*zt49 - D_d3_3*zt51 + D_x3_0_3/2
    D_x4_0_4 = D_c3_0_4*zt49 - D_d3_4*zt51 + D_x3_0_4/2
    D_x4_0_5 = D_c3_0_5*zt49 - D_d3_5*zt51 + D_x3_0_5/2
    D_x4_0_6 = D_c3_0_6*zt49 - D_d3_6*zt51 + D_x3_0_6/2
    D_x4_0_7 = D_c3_0_7*zt49 - D_d3_7*zt51 + D_x3_0_7/2
    D_x4_0_8 = D_c3_0_8*zt49 - D_d3_8*zt51 + D_x3_0_8/2
    D_x4_1_0 = D_c3_1_0*zt49 - D_d3_0*zt52 + D_x3_1_0/2
    D_x4_1_1 = D_c3_1_1*zt49 - D_d3_1*zt52 + D_x3_1_1/2
    D_x4_1_2 = D_c3_1_2*zt49 - D_d3_2*zt52 + D_x3_1_2/2
    D_x4_1_3 = D_c3_1_3*zt49 - D_d3_3*zt52 + D_x3_1_3/2
    D_x4_1_4 = D_c3_1_4*zt49 - D_d3_4*zt52 + D_x3_1_4/2
    D_x4_1_5 = D_c3_1_5*zt49 - D_d3_5*zt52 + D_x3_1_5/2
    D_x4_1_6 = D_c3_1_6*zt49 - D_d3_6*zt52 + D_x3_1_6/2
    D_x4_1_7 = D_c3_1_7*zt49 - D_d3_7*zt52 + D_x3_1_7/2
    D_x4_1_8 = D_c3_1_8*zt49 - D_d3_8*zt52 + D_x3_1_8/2
    D_x4_2_0 = D_c3_2_0*zt49 - D_d3_0*zt53 + D_x3_2_0/2
    D_x4_2_1 = D_c3_2_1*zt49 - D_d3_1*zt53 + D_x3_2_1/2
    D_x4_2_2 = D_c3_2_2*zt49 - D_d3_2*zt53 + D_x3_2_2/2
    D_x4_2_3 = D_c3_2_3*zt49 - D_d3_3*zt53 + D_x3_2_3/2
    D_x4_2_4 = D_c3_2_4*zt49 - D_d3_4*zt53 + D_x3_2_4/2
    D_x4_2_5 = D_c3_2_5*zt49 - D_d3_5*zt53 + D_x3_2_5/2
    D_x4_2_6 = D_c3_2_6*zt49 - D_d3_6*zt53 + D_x3_2_6/2
    D_x4_2_7 = D_c3_2_7*zt49 - D_d3_7*zt53 + D_x3_2_7/2
    D_x4_2_8 = D_c3_2_8*zt49 - D_d3_8*zt53 + D_x3_2_8/2
    D_x4_3_0 = D_c3_3_0*zt49 - D_d3_0*zt54 + D_x3_3_0/2
    D_x4_3_1 = D_c3_3_1*zt49 - D_d3_1*zt54 + D_x3_3_1/2
    D_x4_3_2 = D_c3_3_2*zt49 - D_d3_2*zt54 + D_x3_3_2/2
    D_x4_3_3 = D_c3_3_3*zt49 - D_d3_3*zt54 + D_x3_3_3/2
    D_x4_3_4 = D_c3_3_4*zt49 - D_d3_4*zt54 + D_x3_3_4/2
    D_x4_3_5 = D_c3_3_5*zt49 - D_d3_5*zt54 + D_x3_3_5/2
    D_x4_3_6 = D_c3_3_6*zt49 - D_d3_6*zt54 + D_x3_3_6/2
    D_x4_3_7 = D_c3_3_7*zt49 - D_d3_7*zt54 + D_x3_3_7/2
    D_x4_3_8 = D_c3_3_8*zt49 - D_d3_8*zt54 + D_x3_3_8/2
    D_x4_4_0 = D_c3_4_0*zt49 - D_d3_0*zt55 + D_x3_4_0/2
    D_x4_4_1 = D_c3_4_1*zt49 - D_d3_1*zt55 + D_x3_4_1/2
    D_x4_4_2 = D_c3_4_2*zt49 - D_d3_2*zt55 + D_x3_4_2/2
    D_x4_4_3 = D_c3_4_3*zt49 - D_d3_3*zt55 + D_x3_4_3/2
    D_x4_4_4 = D_c3_4_4*zt49 - D_d3_4*zt55 + D_x3_4_4/2
    D_x4_4_5 = D_c3_4_5*zt49 - D_d3_5*zt55 + D_x3_4_5/2
    D_x4_4_6 = D_c3_4_6*zt49 - D_d3_6*zt55 + D_x3_4_6/2
    D_x4_4_7 = D_c3_4_7*zt49 - D_d3_7*zt55 + D_x3_4_7/2
    D_x4_4_8 = D_c3_4_8*zt49 - D_d3_8*zt55 + D_x3_4_8/2
    D_x4_5_0 = D_c3_5_0*zt49 - D_d3_0*zt56 + D_x3_5_0/2
    D_x4_5_1 = D_c3_5_1*zt49 - D_d3_1*zt56 + D_x3_5_1/2
    D_x4_5_2 = D_c3_5_2*zt49 - D_d3_2*zt56 + D_x3_5_2/2
    D_x4_5_3 = D_c3_5_3*zt49 - D_d3_3*zt56 + D_x3_5_3/2
    D_x4_5_4 = D_c3_5_4*zt49 - D_d3_4*zt56 + D_x3_5_4/2
    D_x4_5_5 = D_c3_5_5*zt49 - D_d3_5*zt56 + D_x3_5_5/2
    D_x4_5_6 = D_c3_5_6*zt49 - D_d3_6*zt56 + D_x3_5_6/2
    D_x4_5_7 = D_c3_5_7*zt49 - D_d3_7*zt56 + D_x3_5_7/2
    D_x4_5_8 = D_c3_5_8*zt49 - D_d3_8*zt56 + D_x3_5_8/2
    D_x4_6_0 = D_c3_6_0*zt49 - D_d3_0*zt57 + D_x3_6_0/2
    D_x4_6_1 = D_c3_6_1*zt49 - D_d3_1*zt57 + D_x3_6_1/2
    D_x4_6_2 = D_c3_6_2*zt49 - D_d3_2*zt57 + D_x3_6_2/2
    D_x4_6_3 = D_c3_6_3*zt49 - D_d3_3*zt57 + D_x3_6_3/2
    D_x4_6_4 = D_c3_6_4*zt49 - D_d3_4*zt57 + D_x3_6_4/2
    D_x4_6_5 = D_c3_6_5*zt49 - D_d3_5*zt57 + D_x3_6_5/2
    D_x4_6_6 = D_c3_6_6*zt49 - D_d3_6*zt57 + D_x3_6_6/2
    D_x4_6_7 = D_c3_6_7*zt49 - D_d3_7*zt57 + D_x3_6_7/2
    D_x4_6_8 = D_c3_6_8*zt49 - D_d3_8*zt57 + D_x3_6_8/2
    D_x4_7_0 = D_c3_7_0*zt49 - D_d3_0*zt58 + D_x3_7_0/2
    D_x4_7_1 = D_c3_7_1*zt49 - D_d3_1*zt58 + D_x3_7_1/2
    D_x4_7_2 = D_c3_7_2*zt49 - D_d3_2*zt58 + D_x3_7_2/2
    D_x4_7_3 = D_c3_7_3*zt49 - D_d3_3*zt58 + D_x3_7_3/2
    D_x4_7_4 = D_c3_7_4*zt49 - D_d3_4*zt58 + D_x3_7_4/2
    D_x4_7_5 = D_c3_7_5*zt49 - D_d3_5*zt58 + D_x3_7_5/2
    D_x4_7_6 = D_c3_7_6*zt49 - D_d3_6*zt58 + D_x3_7_6/2
    D_x4_7_7 = D_c3_7_7*zt49 - D_d3_7*zt58 + D_x3_7_7/2
    D_x4_7_8 = D_c3_7_8*zt49 - D_d3_8*zt58 + D_x3_7_8/2
    D_x4_8_0 = D_c3_8_0*zt49 - D_d3_0*zt59 + D_x3_8_0/2
    D_x4_8_1 = D_c3_8_1*zt49 - D_d3_1*zt59 + D_x3_8_1/2
    D_x4_8_2 = D_c3_8_2*zt49 - D_d3_2*zt59 + D_x3_8_2/2
    D_x4_8_3 = D_c3_8_3*zt49 - D_d3_3*zt59 + D_x3_8_3/2
    D_x4_8_4 = D_c3_8_4*zt49 - D_d3_4*zt59 + D_x3_8_4/2
    D_x4_8_5 = D_c3_8_5*zt49 - D_d3_5*zt59 + D_x3_8_5/2
    D_x4_8_6 = D_c3_8_6*zt49 - D_d3_6*zt59 + D_x3_8_6/2
    D_x4_8_7 = D_c3_8_7*zt49 - D_d3_7*zt59 + D_x3_8_7/2
    D_x4_8_8 = D_c3_8_8*zt49 - D_d3_8*zt59 + D_x3_8_8/2
    c4_0 = x4_4*x4_8 - x4_5*x4_7
    c4_1 = -x4_3*x4_8 + x4_5*x4_6
    c4_2 = x4_3*x4_7 - x4_4*x4_6
    c4_3 = -x4_1*x4_8 + x4_2*x4_7
    c4_4 = x4_0*x4_8 - x4_2*x4_6
    c4_5 = -x4_0*x4_7 + x4_1*x4_6
    c4_6 = x4_1*x4_5 - x4_2*x4_4
    c4_7 = -x4_0*x4_5 + x4_2*x4_3
    c4_8 = x4_0*x4_4 - x4_1*x4_3
    D_c4_0_0 = D_x4_4_0*x4_8 - D_x4_5_0*x4_7 - D_x4_7_0*x4_5 + D_x4_8_0*x4_4
    D_c4_0_1 = D_x4_4_1*x4_8 - D_x4_5_1*x4_7 - D_x4_7_1*x4_5 + D_x4_8_1*x4_4
    D_c4_0_2 = D_x4_4_2*x4_8 - D_x4_5_2*x4_7 - D_x4_7_2*x4_5 + D_x4_8_2*x4_4
    D_c4_0_3 = D_x4_4_3*x4_8 - D_x4_5_3*x4_7 - D_x4_7_3*x4_5 + D_x4_8_3*x4_4
    D_c4_0_4 = D_x4_4_4*x4_8 - D_x4_5_4*x4_7 - D_x4_7_4*x4_5 + D_x4_8_4*x4_4
    D_c4_0_5 = D_x4_4_5*x4_8 - D_x4_5_5*x4_7 - D_x4_7_5*x4_5 + D_x4_8_5*x4_4
    D_c4_0_6 = D_x4_4_6*x4_8 - D_x4_5_6*x4_7 - D_x4_7_6*x4_5 + D_x4_8_6*x4_4
    D_c4_0_7 = D_x4_4_7*x4_8 - D_x4_5_7*x4_7 - D_x4_7_7*x4_5 + D_x4_8_7*x4_4
    D_c4_0_8 = D_x4_4_8*x4_8 - D_x4_5_8*x4_7 - D_x4_7_8*x4_5 + D_x4_8_8*x4_4
    D_c4_1_0 = -D_x4_3_0*x4_8 + D_x4_5_0*x4_6 + D_x4_6_0*x4_5 - D_x4_8_0*x4_3
    D_c4_1_1 = -D_x4_3_1*x4_8 + D_x4_5_1*x4_6 + D_x4_6_1*x4_5 - D_x4_8_1*x4_3
    D_c4_1_2 = -D_x4_3_2*x4_8 + D_x4_5_2*x4_6 + D_x4_6_2*x4_5 - D_x4_8_2*x4_3
    D_c4_1_3 = -D_x4_3_3*x4_8 + D_x4_5_3*x4_6 + D_x4_6_3*x4_5 - D_x4_8_3*x4_3
    D_c4_1_4 = -D_x4_3_4*x4_8 + D_x4_5_4*x4_6 + D_x4_6_4*x4_5 - D_x4_8_4*x4_3
    D_c4_1_5 = -D_x4_3_5*x4_8 + D_x4_5_5*x4_6 + D_x4_6_5*x4_5 - D_x4_8_5*x4_3
    D_c4_1_6 = -D_x4_3_6*x4_8 + D_x4_5_6*x4_6 + D_x4_6_6*x4_5 - D_x4_8_6*x4_3
    D_c4_1_7 = -D_x4_3_7*x4_8 + D_x4_5_7*x4_6 + D_x4_6_7*x4_5 - D_x4_8_7*x4_3
    D_c4_1_8 = -D_x4_3_8*x4_8 + D_x4_5_8*x4_6 + D_x4_6_8*x4_5 - D_x4_8_8*x4_3
    D_c4_2_0 = D_x4_3_0*x4_7 - D_x4_4_0*x4_6 - D_x4_6_0*x4_4 + D_x4_7_0*x4_3
    D_c4_2_1 = D_x4_3_1*x4_7 - D_x4_4_1*x4_6 - D_x4_6_1*x4_4 + D_x4_7_1*x4_3
    D_c4_2_2 = D_x4_3_2*x4_7 - D_x4_4_2*x4_6 - D_x4_6_2*x4_4 + D_x4_7_2*x4_3
    D_c4_2_3 = D_x4_3_3*x4_7 - D_x4_4_3*x4_6 - D_x4_6_3*x4_4 + D_x4_7_3*x4_3
    D_c4_2_4 = D_x4_3_4*x4_7 - D_x4_4_4*x4_6 - D_x4_6_4*x4_4 + D_x4_7_4*x4_3
    D_c4_2_5 = D_x4_3_5*x4_7 - D_x4_4_5*x4_6 - D_x4_6_5*x4_4 + D_x4_7_5*x4_3
    D_c4_2_6 = D_x4_3_6*x4_7 - D_x4_4_6*x4_6 - D_x4_6_6*x4_4 + D_x4_7_6*x4_3
    D_c4_2_7 = D_x4_3_7*x4_7 - D_x4_4_7*x4_6 - D_x4_6_7*x4_4 + D_x4_7_7*x4_3
    D_c4_2_8 = D_x4_3_8*x4_7 - D_x4_4_8*x4_6 - D_x4_6_8*x4_4 + D_x4_7_8*x4_3
    D_c4_3_0 = -D_x4_1_0*x4_8 + D_x4_2_0*x4_7 + D_x4_7_0*x4_2 - D_x4_8_0*x4_1
    D_c4_3_1 = -D_x4_1_1*x4_8 + D_x4_2_1*x4_7 + D_x4_7_1*x4_2 - D_x4_8_1*x4_1
    D_c4_3_2 = -D_x4_1_2*x4_8 + D_x4_2_2*x4_7 + D_x4_7_2*x4_2 - D_x4_8_2*x4_1
    D_c4_3_3 = -D_x4_1_3*x4_8 + D_x4_2_3*x4_7 + D_x4_7_3*x4_2 - D_x4_8_3*x4_1
    D_c4_3_4 = -D_x4_1_4*x4_8 + D_x4_2_4*x4_7 + D_x4_7_4*x4_2 - D_x4_8_4*x4_1
    D_c4_3_5 = -D_x4_1_5*x4_8 + D_x4_2_5*x4_7 + D_x4_7_5*x4_2 - D_x4_8_5*x4_1
    D_c4_3_6 = -D_x4_1_6*x4_8 + D_x4_2_6*x4_7 + D_x4_7_6*x4_2 - D_x4_8_6*x4_1
    D_c4_3_7 = -D_x4_1_7*x4_8 + D_x4_2_7*x4_7 + D_x4_7_7*x4_2 - D_x4_8_7*x4_1
    D_c4_3_8 = -D_x4_1_8*x4_8 + D_x4_2_8*x4_7 + D_x4_7_8*x4_2 - D_x4_8_8*x4_1
    D_c4_4_0 = D_x4_0_0*x4_8 - D_x4_2_0*x4_6 - D_x4_6_0*x4_2 + D_x4_8_0*x4_0
    D_c4_4_1 = D_x4_0_1*x4_8 - D_x4_2_1*x4_6 - D_x4_6_1*x4_2 + D_x4_8_1*x4_0
    D_c4_4_2 = D_x4_0_2*x4_8 - D_x4_2_2*x4_6 - D_x4_6_2*x4_2 + D_x4_8_2*x4_0
    D_c4_4_3 = D_x4_0_3*x4_8 - D_x4_2_3*x4_6 - D_x4_6_3*x4_2 + D_x4_8_3*x4_0
    D_c4_4_4 = D_x4_0_4*x4_8 - D_x4_2_4*x4_6 - D_x4_6_4*x4_2 + D_x4_8_4*x4_0
    D_c4_4_5 = D_x4_0_5*x4_8 - D_x4_2_5*x4_6 - D_x4_6_5*x4_2 + D_x4_8_5*x4_0
    D_c4_4_6 = D_x4_0_6*x4_8 - D_x4_2_6*x4_6 - D_x4_6_6*x4_2 + D_x4_8_6*x4_0
    D_c4_4_7 = D_x4_0_7*x4_8 - D_x4_2_7*x4_6 - D_x4_6_7*x4_2 + D_x4_8_7*x4_0
    D_c4_4_8 = D_x4_0_8*x4_8 - D_x4_2_8*x4_6 - D_x4_6_8*x4_2 + D_x4_8_8*x4_0
    D_c4_5_0 = -D_x4_0_0*x4_7 + D_x4_1_0*x4_6 + D_x4_6_0*x4_1 - D_x4_7_0*x4_0
    D_c4_5_1 = -D_x4_0_1*x4_7 + D_x4_1_1*x4_6 + D_x4_6_1*x4_1 - D_x4_7_1*x4_0
    D_c4_5_2 = -D_x4_0_2*x4_7 + D_x4_1_2*x4_6 + D_x4_6_2*x4_1 - D_x4_7_2*x4_0
    D_c4_5_3 = -D_x4_0_3*x4_7 + D_x4_1_3*x4_6 + D_x4_6_3*x4_1 - D_x4_7_3*x4_0
    D_c4_5_4 = -D_x4_0_4*x4_7 + D_x4_1_4*x4_6 + D_x4_6_4*x4_1 - D_x4_7_4*x4_0
    D_c4_5_5 = -D_x4_0_5*x4_7 + D_x4_1_5*x4_6 + D_x4_6_5*x4_1 - D_x4_7_5*x4_0
    D_c4_5_6 = -D_x4_0_6*x4_7 + D_x4_1_6*x4_6 + D_x4_6_6*x4_1 - D_x4_7_6*x4_0
    D_c4_5_7 = -D_x4_0_7*x4_7 + D_x4_1_7*x4_6 + D_x4_6_7*x4_1 - D_x4_7_7*x4_0
    D_c4_5_8 = -D_x4_0_8*x4_7 + D_x4_1_8*x4_6 + D_x4_6_8*x4_1 - D_x4_7_8*x4_0
    D_c4_6_0 = D_x4_1_0*x4_5 - D_x4_2_0*x4_4 - D_x4_4_0*x4_2 + D_x4_5_0*x4_1
    D_c4_6_1 = D_x4_1_1*x4_5 - D_x4_2_1*x4_4 - D_x4_4_1*x4_2 + D_x4_5_1*x4_1
    D_c4_6_2 = D_x4_1_2*x4_5 - D_x4_2_2*x4_4 - D_x4_4_2*x4_2 + D_x4_5_2*x4_1
    D_c4_6_3 = D_x4_1_3*x4_5 - D_x4_2_3*x4_4 - D_x4_4_3*x4_2 + D_x4_5_3*x4_1
    D_c4_6_4 = D_x4_1_4*x4_5 - D_x4_2_4*x4_4 - D_x4_4_4*x4_2 + D_x4_5_4*x4_1
    D_c4_6_5 = D_x4_1_5*x4_5 - D_x4_2_5*x4_4 - D_x4_4_5*x4_2 + D_x4_5_5*x4_1
    D_c4_6_6 = D_x4_1_6*x4_5 - D_x4_2_6*x4_4 - D_x4_4_6*x4_2 + D_x4_5_6*x4_1
    D_c4_6_7 = D_x4_1_7*x4_5 - D_x4_2_7*x4_4 - D_x4_4_7*x4_2 + D_x4_5_7*x4_1
    D_c4_6_8 = D_x4_1_8*x4_5 - D_x4_2_8*x4_4 - D_x4_4_8*x4_2 + D_x4_5_8*x4_1
    D_c4_7_0 = -D_x4_0_0*x4_5 + D_x4_2_0*x4_3 + D_x4_3_0*x4_2 - D_x4_5_0*x4_0
    D_c4_7_1 = -D_x4_0_1*x4_5 + D_x4_2_1*x4_3 + D_x4_3_1*x4_2 - D_x4_5_1*x4_0
    D_c4_7_2 = -D_x4_0_2*x4_5 + D_x4_2_2*x4_3 + D_x4_3_2*x4_2 - D_x4_5_2*x4_0
    D_c4_7_3 = -D_x4_0_3*x4_5 + D_x4_2_3*x4_3 + D_x4_3_3*x4_2 - D_x4_5_3*x4_0
    D_c4_7_4 = -D_x4_0_4*x4_5 + D_x4_2_4*x4_3 + D_x4_3_4*x4_2 - D_x4_5_4*x4_0
    D_c4_7_5 = -D_x4_0_5*x4_5 + D_x4_2_5*x4_3 + D_x4_3_5*x4_2 - D_x4_5_5*x4_0
    D_c4_7_6 = -D_x4_0_6*x4_5 + D_x4_2_6*x4_3 + D_x4_3_6*x4_2 - D_x4_5_6*x4_0
    D_c4_7_7 = -D_x4_0_7*x4_5 + D_x4_2_7*x4_3 + D_x4_3_7*x4_2 - D_x4_5_7*x4_0
    D_c4_7_8 = -D_x4_0_8*x4_5 + D_x4_2_8*x4_3 + D_x4_3_8*x4_2 - D_x4_5_8*x4_0
    D_c4_8_0 = D_x4_0_0*x4_4 - D_x4_1_0*x4_3 - D_x4_3_0*x4_1 + D_x4_4_0*x4_0
    D_c4_8_1 = D_x4_0_1*x4_4 - D_x4_1_1*x4_3 - D_x4_3_1*x4_1 + D_x4_4_1*x4_0
    D_c4_8_2 = D_x4_0_2*x4_4 - D_x4_1_2*x4_3 - D_x4_3_2*x4_1 + D_x4_4_2*x4_0
    D_c4_8_3 = D_x4_0_3*x4_4 - D_x4_1_3*x4_3 - D_x4_3_3*x4_1 + D_x4_4_3*x4_0
    D_c4_8_4 = D_x4_0_4*x4_4 - D_x4_1_4*x4_3 - D_x4_3_4*x4_1 + D_x4_4_4*x4_0
    D_c4_8_5 = D_x4_0_5*x4_4 - D_x4_1_5*x4_3 - D_x4_3_5*x4_1 + D_x4_4_5*x4_0
    D_c4_8_6 = D_x4_0_6*x4_4 - D_x4_1_6*x4_3 - D_x4_3_6*x4_1 + D_x4_4_6*x4_0
    D_c4_8_7 = D_x4_0_7*x4_4 - D_x4_1_7*x4_3 - D_x4_3_7*x4_1 + D_x4_4_7*x4_0
    D_c4_8_8 = D_x4_0_8*x4_4 - D_x4_1_8*x4_3 - D_x4_3_8*x4_1 + D_x4_4_8*x4_0
    d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2
    zt60 = 1/(2*d4)
    zt61 = 1/(2*d4**2)
    zt62 = c4_0*zt61
    zt63 = c4_1*zt61
    zt64 = c4_2*zt61
    zt65 = c4_3*zt61
    zt66 = c4_4*zt61
    zt67 = c4_5*zt61
    zt68 = c4_6*zt61
    zt69 = c4_7*zt61
    zt70 = c4_8*zt61
    D_d4_0 = D_c4_0_0*x4_0 + D_c4_1_0*x4_1 + D_c4_2_0*x4_2 + D_x4_0_0*c4_0 + D_x4_1_0*c4_1 + D_x4_2_0*c4_2
    D_d4_1 = D_c4_0_1*x4_0 + D_c4_1_1*x4_1 + D_c4_2_1*x4_2 + D_x4_0_1*c4_0 + D_x4_1_1*c4_1 + D_x4_2_1*c4_2
    D_d4_2 = D_c4_0_2*x4_0 + D_c4_1_2*x4_1 + D_c4_2_2*x4_2 + D_x4_0_2*c4_0 + D_x4_1_2*c4_1 + D_x4_2_2*c4_2
    D_d4_3 = D_c4_0_3*x4_0 + D_c4_1_3*x4_1 + D_c4_2_3*x4_2 + D_x4_0_3*c4_0 + D_x4_1_3*c4_1 + D_x4_2_3*c4_2
    D_d4_4 = D_c4_0_4*x4_0 + D_c4_1_4*x4_1 + D_c4_2_4*x4_2 + D_x4_0_4*c4_0 + D_x4_1_4*c4_1 + D_x4_2_4*c4_2
    D_d4_5 = D_c4_0_5*x4_0 + D_c4_1_5*x4_1 + D_c4_2_5*x4_2 + D_x4_0_5*c4_0 + D_x4_1_5*c4_1 + D_x4_2_5*c4_2
    D_d4_6 = D_c4_0_6*x4_0 + D_c4_1_6*x4_1 + D_c4_2_6*x4_2 + D_x4_0_6*c4_0 + D_x4_1_6*c4_1 + D_x4_2_6*c4_2
    D_d4_7 = D_c4_0_7*x4_0 + D_c4_1_7*x4_1 + D_c4_2_7*x4_2 + D_x4_0_7*c4_0 + D_x4_1_7*c4_1 + D_x4_2_7*c4_2
    D_d4_8 = D_c4_0_8*x4_0 + D_c4_1_8*x4_1 + D_c4_2_8*x4_2 + D_x4_0_8*c4_0 + D_x4_1_8*c4_1 + D_x4_2_8*c4_2
    x5_0 = c4_0*zt60 + x4_0/2
    x5_1 = c4_1*zt60 + x4_1/2
    x5_2 = c4_2*zt60 + x4_2/2
    x5_3 = c4_3*zt60 + x4_3/2
    x5_4 = c4_4*zt60 + x4_4/2
    x5_5 = c4_5*zt60 + x4_5/2
    x5_6 = c4_6*zt60 + x4_6/2
    x5_7 = c4_7*zt60 + x4_7/2
    x5_8 = c4_8*zt60 + x4_8/2
    D_x5_0_0 = D_c4_0_0*zt60 - D_d4_0*zt62 + D_x4_0_0/2
    D_x5_0_1 = D_c4_0_1*zt60 - D_d4_1*zt62 + D_x4_0_1/2
    D_x5_0_2 = D_c4_0_2*zt60 - D_d4_2*zt62 + D_x4_0_2/2
    D_x5_0_3 = D_c4_0_3*zt60 - D_d4_3*zt62 + D_x4_0_3/2
    D_x5_0_4 = D_c4_0_4*zt60 - D_d4_4*zt62 + D_x4_0_4/2
    D_x5_0_5 = D_c4_0_5*zt60 - D_d4_5*zt62 + D_x4_0_5/2
    D_x5_0_6 = D_c4_0_6*zt60 - D_d4_6*zt62 + D_x4_0_6/2
    D_x5_0_7 = D_c4_0_7*zt60 - D_d4_7*zt62 + D_x4_0_7/2
    D_x5_0_8 = D_c4_0_8*zt60 - D_d4_8*zt62 + D_x4_0_8/2
    D_x5_1_0 = D_c4_1_0*zt60 - D_d4_0*zt63 + D_x4_1_0/2
    D_x5_1_1 = D_c4_1_1*zt60 - D_d4_1*zt63 + D_x4_1_1/2
    D_x5_1_2 = D_c4_1_2*zt60 - D_d4_2*zt63 + D_x4_1_2/2
    D_x5_1_3 = D_c4_1_3*zt60 - D_d4_3*zt63 + D_x4_1_3/2
    D_x5_1_4 = D_c4_1_4*zt60 - D_d4_4*zt63 + D_x4_1_4/2
    D_x5_1_5 = D_c4_1_5*zt60 - D_d4_5*zt63 + D_x4_1_5/2
    D_x5_1_6 = D_c4_1_6*zt60 - D_d4_6*zt63 + D_x4_1_6/2
    D_x5_1_7 = D_c4_1_7*zt60 - D_d4_7*zt63 + D_x4_1_7/2
    D_x5_1_8 = D_c4_1_8*zt60 - D_d4_8*zt63 + D_x4_1_8/2
    D_x5_2_0 = D_c4_2_0*zt60 - D_d4_0*zt64 + D_x4_2_0/2
    D_x5_2_1 = D_c4_2_1*zt60 - D_d4_1*zt64 + D_x4_2_1/2
    D_x5_2_2 = D_c4_2_2*zt60 - D_d4_2*zt64 + D_x4_2_2/2
    D_x5_2_3 = D_c4_2_3*zt60 - D_d4_3*zt64 + D_x4_2_3/2
    D_x5_2_4 = D_c4_2_4*zt60 - D_d4_4*zt64 + D_x4_2_4/2
    D_x5_2_5 = D_c4_2_5*zt60 - D_d4_5*zt64 + D_x4_2_5/2
    D_x5_2_6 = D_c4_2_6*zt60 - D_d4_6*zt64 + D_x4_2_6/2
    D_x5_2_7 = D_c4_2_7*zt60 - D_d4_7*zt64 + D_x4_2_7/2
    D_x5_2_8 = D_c4_2_8*zt60 - D_d4_8*zt64 + D_x4_2_8/2
    D_x5_3_0 = D_c4_3_0*zt60 - D_d4_0*zt65 + D_x4_3_0/2
    D_x5_3_1 = D_c4_3_1*zt60 - D_d4_1*zt65 + D_x4_3_1/2
    D_x5_3_2 = D_c4_3_2*zt60 - D_d4_2*zt65 + D_x4_3_2/2
    D_x5_3_3 = D_c4_3_3*zt60 - D_d4_3*zt65 + D_x4_3_3/2
    D_x5_3_4 = D_c4_3_4*zt60 - D_d4_4*zt65 + D_x4_3_4/2
    D_x5_3_5 = D_c4_3_5*zt60 - D_d4_5*zt65 + D_x4_3_5/2
    D_x5_3_6 = D_c4_3_6*zt60 - D_d4_6*zt65 + D_x4_3_6/2
    D_x5_3_7 = D_c4_3_7*zt60 - D_d4_7*zt65 + D_x4_3_7/2
    D_x5_3_8 = D_c4_3_8*zt60 - D_d4_8*zt65 + D_x4_3_8/2
    D_x5_4_0 = D_c4_4_0*zt60 - D_d4_0*zt66 + D_x4_4_0/2
    D_x5_4_1 = D_c4_4_1*zt60 - D_d4_1*zt66 + D_x4_4_1/2
    D_x5_4_2 = D_c4_4_2*zt60 - D_d4_2*zt66 + D_x4_4_2/2
    D_x5_4_3 = D_c4_4_3*zt60 - D_d4_3*zt66 + D_x4_4_3/2
    D_x5_4_4 = D_c4_4_4*zt60 - D_d4_4*zt66 + D_x4_4_4/2
    D_x5_4_5 = D_c4_4_5*zt60 - D_d4_5*zt66 + D_x4_4_5/2
    D_x5_4_6 = D_c4_4_6*zt60 - D_d4_6*zt66 + D_x4_4_6/2
    D_x5_4_7 = D_c4_4_7*zt60 - D_d4_7*zt66 + D_x4_4_7/2
    D_x5_4_8 = D_c4_4_8*zt60 - D_d4_8*zt66 + D_x4_4_8/2
    D_x5_5_0 = D_c4_5_0*zt60 - D_d4_0*zt67 + D_x4_5_0/2
    D_x5_5_1 = D_c4_5_1*zt60 - D_d4_1*zt67 + D_x4_5_1/2
    D_x5_5_2 = D_c4_5_2*zt60 - D_d4_2*zt67 + D_x4_5_2/2
    D_x5_5_3 = D_c4_5_3*zt60 - D_d4_3*zt67 + D_x4_5_3/2
    D_x5_5_4 = D_c4_5_4*zt60 - D_d4_4*zt67 + D_x4_5_4/2
    D_x5_5_5 = D_c4_5_5*zt60 - D_d4_5*zt67 + D_x4_5_5/2
    D_x5_5_6 = D_c4_5_6*zt60 - D_d4_6*zt67 + D_x4_5_6/2
    D_x5_5_7 = D_c4_5_7*zt60 - D_d4_7*zt67 + D_x4_5_7/2
    D_x5_5_8 = D_c4_5_8*zt60 - D_d4_8*zt67 + D_x4_5_8/2
    D_x5_6_0 = D_c4_6_0*zt60 - D_d4_0*zt68 + D_x4_6_0/2
    D_x5_6_1 = D_c4_6_1*zt60 - D_d4_1*zt68 + D_x4_6_1/2
    D_x5_6_2 = D_c4_6_2*zt60 - D_d4_2*zt68 + D_x4_6_2/2
    D_x5_6_3 = D_c4_6_3*zt60 - D_d4_3*zt68 + D_x4_6_3/2
    D_x5_6_4 = D_c4_6_4*zt60 - D_d4_4*zt68 + D_x4_6_4/2
    D_x5_6_5 = D_c4_6_5*zt60 - D_d4_5*zt68 + D_x4_6_5/2
    D_x5_6_6 = D_c4_6_6*zt60 - D_d4_6*zt68 + D_x4_6_6/2
    D_x5_6_7 = D_c4_6_7*zt60 - D_d4_7*zt68 + D_x4_6_7/2
    D_x5_6_8 = D_c4_6_8*zt60 - D_d4_8*zt68 + D_x4_6_8/2
    D_x5_7_0 = D_c4_7_0*zt60 - D_d4_0*zt69 + D_x4_7_0/2
    D_x5_7_1 = D_c4_7_1*zt60 - D_d4_1*zt69 + D_x4_7_1/2
    D_x5_7_2 = D_c4_7_2*zt60 - D_d4_2*zt69 + D_x4_7_2/2
    D_x5_7_3 = D_c4_7_3*zt60 - D_d4_3*zt69 + D_x4_7_3/2
    D_x5_7_4 = D_c4_7_4*zt60 - D_d4_4*zt69 + D_x4_7_4/2
    D_x5_7_5 = D_c4_7_5*zt60 - D_d4_5*zt69 + D_x4_7_5/2
    D_x5_7_6 = D_c4_7_6*zt60 - D_d4_6*zt69 + D_x4_7_6/2
    D_x5_7_7 = D_c4_7_7*zt60 - D_d4_7*zt69 + D_x4_7_7/2
    D_x5_7_8 = D_c4_7_8*zt60 - D_d4_8*zt69 + D_x4_7_8/2
    D_x5_8_0 = D_c4_8_0*zt60 - D_d4_0*zt70 + D_x4_8_0/2
    D_x5_8_1 = D_c4_8_1*zt60 - D_d4_1*zt70 + D_x4_8_1/2
    D_x5_8_2 = D_c4_8_2*zt60 - D_d4_2*zt70 + D_x4_8_2/2
    D_x5_8_3 = D_c4_8_3*zt60 - D_d4_3*zt70 + D_x4_8_3/2
    D_x5_8_4 = D_c4_8_4*zt60 - D_d4_4*zt70 + D_x4_8_4/2
    D_x5_8_5 = D_c4_8_5*zt60 - D_d4_5*zt70 + D_x4_8_5/2
    D_x5_8_6 = D_c4_8_6*zt60 - D_d4_6*zt70 + D_x4_8_6/2
    D_x5_8_7 = D_c4_8_7*zt60 - D_d4_7*zt70 + D_x4_8_7/2
    D_x5_8_8 = D_c4_8_8*zt60 - D_d4_8*zt70 + D_x4_8_8/2
    c5_0 = x5_4*x5_8 - x5_5*x5_7
    c5_1 = -x5_3*x5_8 + x5_5*x5_6
    c5_2 = x5_3*x5_7 - x5_4*x5_6
    c5_3 = -x5_1*x5_8 + x5_2*x5_7
    c5_4 = x5_0*x5_8 - x5_2*x5_6
    c5_5 = -x5_0*x5_7 + x5_1*x5_6
    c5_6 = x5_1*x5_5 - x5_2*x5_4
    c5_7 = -x5_0*x5_5 + x5_2*x5_3
    c5_8 = x5_0*x5_4 - x5_1*x5_3
    D_c5_0_0 = D_x5_4_0*x5_8 - D_x5_5_0*x5_7 - D_x5_7_0*x5_5 + D_x5_8_0*x5_4
    D_c5_0_1 = D_x5_4_1*x5_8 - D_x5_5_1*x5_7 - D_x5_7_1*x5_5 + D_x5_8_1*x5_4
    D_c5_0_2 = D_x5_4_2*x5_8 - D_x5_5_2*x5_7 - D_x5_7_2*x5_5 + D_x5_8_2*x5_4
    D_c5_0_3 = D_x5_4_3*x5_8 - D_x5_5_3*x5_7 - D_x5_7_3*x5_5 + D_x5_8_3*x5_4
    D_c5_0_4 = D_x5_4_4*x5_8 - D_x5_5_4*x5_7 - D_x5_7_4*x5_5 + D_x5_8_4*x5_4
    D_c5_0_5 = D_x5_4_5*x5_8 - D_x5_5_5*x5_7 - D_x5_7_5*x5_5 + D_x5_8_5*x5_4
    D_c5_0_6 = D_x5_4_6*x5_8 - D_x5_5_6*x5_7 - D_x5_7_6*x5_5 + D_x5_8_6*x5_4
    D_c5_0_7 = D_x5_4_7*x5_8 - D_x5_5_7*x5_7 - D_x5_7_7*x5_5 + D_x5_8_7*x5_4
    D_c5_0_8 = D_x5_4_8*x5_8 - D_x5_5_8*x5_7 - D_x5_7_8*x5_5 + D_x5_8_8*x5_4
    D_c5_1_0 = -D_x5_3_0*x5_8 + D_x5_5_0*x5_6 + D_x5_6_0*x5_5 - D_x5_8_0*x5_3
    D_c5_1_1 = -D_x5_3_1*x5_8 + D_x5_5_1*x5_6 + D_x5_6_1*x5_5 - D_x5_8_1*x5_3
    D_c5_1_2 = -D_x5_3_2*x5_8 + D_x5_5_2*x5_6 + D_x5_6_2*x5_5 - D_x5_8_2*x5_3
    D_c5_1_3 = -D_x5_3_3*x5_8 + D_x5_5_3*x5_6 + D_x5_6_3*x5_5 - D_x5_8_3*x5_3
    D_c5_1_4 = -D_x5_3_4*x5_8 + D_x5_5_4*x5_6 + D_x5_6_4*x5_5 - D_x5_8_4*x5_3
    D_c5_1_5 = -D_x5_3_5*x5_8 + D_x5_5_5*x5_6 + D_x5_6_5*x5_5 - D_x5_8_5*x5_3
    D_c5_1_6 = -D_x5_3_6*x5_8 + D_x5_5_6*x5_6 + D_x5_6_6*x5_5 - D_x5_8_6*x5_3
    D_c5_1_7 = -D_x5_3_7*x5_8 + D_x5_5_7*x5_6 + D_x5_6_7*x5_5 - D_x5_8_7*x5_3
    D_c5_1_8 = -D_x5_3_8*x5_8 + D_x5_5_8*x5_6 + D_x5_6_8*x5_5 - D_x5_8_8*x5_3
    D_c5_2_0 = D_x5_3_0*x5_7 - D_x5_4_0*x5_6 - D_x5_6_0*x5_4 + D_x5_7_0*x5_3
    D_c5_2_1 = D_x5_3_1*x5_7 - D_x5_4_1*x5_6 - D_x5_6_1*x5_4 + D_x5_7_1*x5_3
    D_c5_2_2 = D_x5_3_2*x5_7 - D_x5_4_2*x5_6 - D_x5_6_2*x5_4 + D_x5_7_2*x5_3
    D_c5_2_3 = D_x5_3_3*x5_7 - D_x5_4_3*x5_6 - D_x5_6_3*x5_4 + D_x5_7_3*x5_3
    D_c5_2_4 = D_x5_3_4*x5_7 - D_x5_4_4*x5_6 - D_x5_6_4*x5_4 + D_x5_7_4*x5_3
    D_c5_2_5 = D_x5_3_5*x5_7 - D_x5_4_5*x5_6 - D_x5_6_5*x5_4 + D_x5_7_5*x5_3
    D_c5_2_6 = D_x5_3_6*x5_7 - D_x5_4_6*x5_6 - D_x5_6_6*x5_4 + D_x5_7_6*x5_3
    D_c5_2_7 = D_x5_3_7*x5_7 - D_x5_4_7*x5_6 - D_x5_6_7*x5_4 + D_x5_7_7*x5_3
    D_c5_2_8 = D_x5_3_8*x5_7 - D_x5_4_8*x5_6 - D_x5_6_8*x5_4 + D_x5_7_8*x5_3
    D_c5_3_0 = -D_x5_1_0*x5_8 + D_x5_2_0*x5_7 + D_x5_7_0*x5_2 - D_x5_8_0*x5_1
    D_c5_3_1 = -D_x5_1_1*x5_8 + D_x5_2_1*x5_7 + D_x5_7_1*x5_2 - D_x5_8_1*x5_1
    D_c5_3_2 = -D_x5_1_2*x5_8 + D_x5_2_2*x5_7 + D_x5_7_2*x5_2 - D_x5_8_2*x5_1
    D_c5_3_3 = -D_x5_1_3*x5_8 + D_x5_2_3*x5_7 + D_x5_7_3*x5_2 - D_x5_8_3*x5_1
    D_c5_3_4 = -D_x5_1_4*x5_8 + D_x5_2_4*x5_7 + D_x5_7_4*x5_2 - D_x5_8_4*x5_1
    D_c5_3_5 = -D_x5_1_5*x5_8 + D_x5_2_5*x5_7 + D_x5_7_5*x5_2 - D_x5_8_5*x5_1
    D_c5_3_6 = -D_x5_1_6*x5_8 + D_x5_2_6*x5_7 + D_x5_7_6*x5_2 - D_x5_8_6*x5_1
    D_c5_3_7 = -D_x5_1_7*x5_8 + D_x5_2_7*x5_7 + D_x5_7_7*x5_2 - D_x5_8_7*x5_1
    D_c5_3_8 = -D_x5_1_8*x5_8 + D_x5_2_8*x5_7 + D_x5_7_8*x5_2 - D_x5_8_8*x5_1
    D_c5_4_0 = D_x5_0_0*x5_8 - D_x5_2_0*x5_6 - D_x5_6_0*x5_2 + D_x5_8_0*x5_0
    D_c5_4_1 = D_x5_0_1*x5_8 - D_x5_2_1*x5_6 - D_x5_6_1*x5_2 + D_x5_8_1*x5_0
    D_c5_4_2 = D_x5_0_2*x5_8 - D_x5_2_2*x5_6 - D_x5_6_2*x5_2 + D_x5_8_2*x5_0
    D_c5_4_3 = D_x5_0_3*x5_8 - D_x5_2_3*x5_6 - D_x5_6_3*x5_2 + D_x5_8_3*x5_0
    D_c5_4_4 = D_x5_0_4*x5_8 - D_x5_2_4*x5_6 - D_x5_6_4*x5_2 + D_x5_8_4*x5_0
    D_c5_4_5 = D_x5_0_5*x5_8 - D_x5_2_5*x5_6 - D_x5_6_5*x5_2 + D_x5_8_5*x5_0
    D_c5_4_6 = D_x5_0_6*x5_8 - D_x5_2_6*x5_6 - D_x5_6_6*x5_2 + D_x5_8_6*x5_0
    D_c5_4_7 = D_x5_0_7*x5_8 - D_x5_2_7*x5_6 - D_x5_6_7*x5_2 + D_x5_8_7*x5_0
    D_c5_4_8 = D_x5_0_8*x5_8 - D_x5_2_8*x5_6 - D_x5_6_8*x5_2 + D_x5_8_8*x5_0
    D_c5_5_0 = -D_x5_0_0*x5_7 + D_x5_1_0*x5_6 + D_x5_6_0*x5_1 - D_x5_7_0*x5_0
    D_c5_5_1 = -D_x5_0_1*x5_7 + D_x5_1_1*x5_6 + D_x5_6_1*x5_1 - D_x5_7_1*x5_0
    D_c5_5_2 = -D_x5_0_2*x5_7 + D_x5_1_2*x5_6 + D_x5_6_2*x5_1 - D_x5_7_2*x5_0
    D_c5_5_3 = -D_x5_0_3*x5_7 + D_x5_1_3*x5_6 + D_x5_6_3*x5_1 - D_x5_7_3*x5_0
    D_c5_5_4 = -D_x5_0_4*x5_7 + D_x5_1_4*x5_6 + D_x5_6_4*x5_1 - D_x5_7_4*x5_0
    D_c5_5_5 = -D_x5_0_5*x5_7 + D_x5_1_5*x5_6 + D_x5_6_5*x5_1 - D_x5_7_5*x5_0
    D_c5_5_6 = -D_x5_0_6*x5_7 + D_x5_1_6*x5_6 + D_x5_6_6*x5_1 - D_x5_7_6*x5_0
    D_c5_5_7 = -D_x5_0_7*x5_7 + D_x5_1_7*x5_6 + D_x5_6_7*x5_1 - D_x5_7_7*x5_0
    D_c5_5_8 = -D_x5_0_8*x5_7 + D_x5_1_8*x5_6 + D_x5_6_8*x5_1 - D_x5_7_8*x5_0
    D_c5_6_0 = D_x5_1_0*x5_5 - D_x5_2_0*x5_4 - D_x5_4_0*x5_2 + D_x5_5_0*x5_1
    D_c5_6_1 = D_x5_1_1*x5_5 - D_x5_2_1*x5_4 - D_x5_4_1*x5_2 + D_x5_5_1*x5_1
    D_c5_6_2 = D_x5_1_2*x5_5 - D_x5_2_2*x5_4 - D_x5_4_2*x5_2 + D_x5_5_2*x5_1
    D_c5_6_3 = D_x5_1_3*x5_5 - D_x5_2_3*x5_4 - D_x5_4_3*x5_2 + D_x5_5_3*x5_1
    D_c5_6_4 = D_x5_1_4*x5_5 - D_x5_2_4*x5_4 - D_x5_4_4*x5_2 + D_x5_5_4*x5_1
    D_c5_6_5 = D_x5_1_5*x5_5 - D_x5_2_5*x5_4 - D_x5_4_5*x5_2 + D_x5_5_5*x5_1
    D_c5_6_6 = D_x5_1_6*x5_5 - D_x5_2_6*x5_4 - D_x5_4_6*x5_2 + D_x5_5_6*x5_1
    D_c5_6_7 = D_x5_1_7*x5_5 - D_x5_2_7*x5_4 - D_x5_4_7*x5_2 + D_x5_5_7*x5_1
    D_c5_6_8 = D_x5_1_8*x5_5 - D_x5_2_8*x5_4 - D_x5_4_8*x5_2 + D_x5_5_8*x5_1
    D_c5_7_0 = -D_x5_0_0*x5_5 + D_x5_2_0*x5_3 + D_x5_3_0*x5_2 - D_x5_5_0*x5_0
    D_c5_7_1 = -D_x5_0_1*x5_5 + D_x5_2_1*x5_3 + D_x5_3_1*x5_2 - D_x5_5_1*x5_0
    D_c5_7_2 = -D_x5_0_2*x5_5 + D_x5_2_2*x5_3 + D_x5_3_2*x5_2 - D_x5_5_2*x5_0
    D_c5_7_3 = -D_x5_0_3*x5_5 + D_x5_2_3*x5_3 + D_x5_3_3*x5_2 - D_x5_5_3*x5_0
    D_c5_7_4 = -D_x5_0_4*x5_5 + D_x5_2_4*x5_3 + D_x5_3_4*x5_2 - D_x5_5_4*x5_0
    D_c5_7_5 = -D_x5_0_5*x5_5 + D_x5_2_5*x5_3 + D_x5_3_5*x5_2 - D_x5_5_5*x5_0
    D_c5_7_6 = -D_x5_0_6*x5_5 + D_x5_2_6*x5_3 + D_x5_3_6*x5_2 - D_x5_5_6*x5_0
    D_c5_7_7 = -D_x5_0_7*x5_5 + D_x5_2_7*x5_3 + D_x5_3_7*x5_2 - D_x5_5_7*x5_0
    D_c5_7_8 = -D_x5_0_8*x5_5 + D_x5_2_8*x5_3 + D_x5_3_8*x5_2 - D_x5_5_8*x5_0
    D_c5_8_0 = D_x5_0_0*x5_4 - D_x5_1_0*x5_3 - D_x5_3_0*x5_1 + D_x5_4_0*x5_0
    D_c5_8_1 = D_x5_0_1*x5_4 - D_x5_1_1*x5_3 - D_x5_3_1*x5_1 + D_x5_4_1*x5_0
    D_c5_8_2 = D_x5_0_2*x5_4 - D_x5_1_2*x5_3 - D_x5_3_2*x5_1 + D_x5_4_2*x5_0
    D_c5_8_3 = D_x5_0_3*x5_4 - D_x5_1_3*x5_3 - D_x5_3_3*x5_1 + D_x5_4_3*x5_0
    D_c5_8_4 = D_x5_0_4*x5_4 - D_x5_1_4*x5_3 - D_x5_3_4*x5_1 + D_x5_4_4*x5_0
    D_c5_8_5 = D_x5_0_5*x5_4 - D_x5_1_5*x5_3 - D_x5_3_5*x5_1 + D_x5_4_5*x5_0
    D_c5_8_6 = D_x5_0_6*x5_4 - D_x5_1_6*x5_3 - D_x5_3_6*x5_1 + D_x5_4_6*x5_0
    D_c5_8_7 = D_x5_0_7*x5_4 - D_x5_1_7*x5_3 - D_x5_3_7*x5_1 + D_x5_4_7*x5_0
    D_c5_8_8 = D_x5_0_8*x5_4 - D_x5_1_8*x5_3 - D_x5_3_8*x5_1 + D_x5_4_8*x5_0
    d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2
    zt71 = 1/(2*d5)
    zt72 = 1/(2*d5**2)
    zt73 = c5_0*zt72
    zt74 = c5_1*zt72
    zt75 = c5_2*zt72
    zt76 = c5_3*zt72
    zt77 = c5_4*zt72
    zt78 = c5_5*zt72
    zt79 = c5_6*zt72
    zt80 = c5_7*zt72
    zt81 = c5_8*zt72
    D_d5_0 = D_c5_0_0*x5_0 + D_c5_1_0*x5_1 + D_c5_2_0*x5_2 + D_x5_0_0*c5_0 + D_x5_1_0*c5_1 + D_x5_2_0*c5_2
    D_d5_1 = D_c5_0_1*x5_0 + D_c5_1_1*x5_1 + D_c5_2_1*x5_2 + D_x5_0_1*c5_0 + D_x5_1_1*c5_1 + D_x5_2_1*c5_2
    D_d5_2 = D_c5_0_2*x5_0 + D_c5_1_2*x5_1 + D_c5_2_2*x5_2 + D_x5_0_2*c5_0 + D_x5_1_2*c5_1 + D_x5_2_2*c5_2
    D_d5_3 = D_c5_0_3*x5_0 + D_c5_1_3*x5_1 + D_c5_2_3*x5_2 + D_x5_0_3*c5_0 + D_x5_1_3*c5_1 + D_x5_2_3*c5_2
    D_d5_4 = D_c5_0_4*x5_0 + D_c5_1_4*x5_1 + D_c5_2_4*x5_2 + D_x5_0_4*c5_0 + D_x5_1_4*c5_1 + D_x5_2_4*c5_2
    D_d5_5 = D_c5_0_5*x5_0 + D_c5_1_5*x5_1 + D_c5_2_5*x5_2 + D_x5_0_5*c5_0 + D_x5_1_5*c5_1 + D_x5_2_5*c5_2
    D_d5_6 = D_c5_0_6*x5_0 + D_c5_1_6*x5_1 + D_c5_2_6*x5_2 + D_x5_0_6*c5_0 + D_x5_1_6*c5_1 + D_x5_2_6*c5_2
    D_d5_7 = D_c5_0_7*x5_0 + D_c5_1_7*x5_1 + D_c5_2_7*x5_2 + D_x5_0_7*c5_0 + D_x5_1_7*c5_1 + D_x5_2_7*c5_2
    D_d5_8 = D_c5_0_8*x5_0 + D_c5_1_8*x5_1 + D_c5_2_8*x5_2 + D_x5_0_8*c5_0 + D_x5_1_8*c5_1 + D_x5_2_8*c5_2
    x6_0 = c5_0*zt71 + x5_0/2
    x6_1 = c5_1*zt71 + x5_1/2
    x6_2 = c5_2*zt71 + x5_2/2
    x6_3 = c5_3*zt71 + x5_3/2
    x6_4 = c5_4*zt71 + x5_4/2
    x6_5 = c5_5*zt71 + x5_5/2
    x6_6 = c5_6*zt71 + x5_6/2
    x6_7 = c5_7*zt71 + x5_7/2
    x6_8 = c5_8*zt71 + x5_8/2
    D_x6_0_0 = D_c5_0_0*zt71 - D_d5_0*zt73 + D_x5_0_0/2
    D_x6_0_1 = D_c5_0_1*zt71 - D_d5_1*zt73 + D_x5_0_1/2
    D_x6_0_2 = D_c5_0_2*zt71 - D_d5_2*zt73 + D_x5_0_2/2
    D_x6_0_3 = D_c5_0_3*zt71 - D_d5_3*zt73 + D_x5_0_3/2
    D_x6_0_4 = D_c5_0_4*zt71 - D_d5_4*zt73 + D_x5_0_4/2
    D_x6_0_5 = D_c5_0_5*zt71 - D_d5_5*zt73 + D_x5_0_5/2
    D_x6_0_6 = D_c5_0_6*zt71 - D_d5_6*zt73 + D_x5_0_6/2
    D_x6_0_7 = D_c5_0_7*zt71 - D_d5_7*zt73 + D_x5_0_7/2
    D_x6_0_8 = D_c5_0_8*zt71 - D_d5_8*zt73 + D_x5_0_8/2
    D_x6_1_0 = D_c5_1_0*zt71 - D_d5_0*zt74 + D_x5_1_0/2
    D_x6_1_1 = D_c5_1_1*zt71 - D_d5_1*zt74 + D_x5_1_1/2
    D_x6_1_2 = D_c5_1_2*zt71 - D_d5_2*zt74 + D_x5_1_2/2
    D_x6_1_3 = D_c5_1_3*zt71 - D_d5_3*zt74 + D_x5_1_3/2
    D_x6_1_4 = D_c5_1_4*zt71 - D_d5_4*zt74 + D_x5_1_4/2
    D_x6_1_5 = D_c5_1_5*zt71 - D_d5_5*zt74 + D_x5_1_5/2
    D_x6_1_6 = D_c5_1_6*zt71 - D_d5_6*zt74 + D_x5_1_6/2
    D_x6_1_7 = D_c5_1_7*zt71 - D_d5_7*zt74 + D_x5_1_7/2
    D_x6_1_8 = D_c5_1_8*zt71 - D_d5_8*zt74 + D_x5_1_8/2
    D_x6_2_0 = D_c5_2_0*zt71 - D_d5_0*zt75 + D_x5_2_0/2
    D_x6_2_1 = D_c5_2_1*zt71 - D_d5_1*zt75 + D_x5_2_1/2
    D_x6_2_2 = D_c5_2_2*zt71 - D_d5_2*zt75 + D_x5_2_2/2
    D_x6_2_3 = D_c5_2_3*zt71 - D_d5_3*zt75 + D_x5_2_3/2
    D_x6_2_4 = D_c5_2_4*zt71 - D_d5_4*zt75 + D_x5_2_4/2
    D_x6_2_5 = D_c5_2_5*zt71 - D_d5_5*zt75 + D_x5_2_5/2
    D_x6_2_6 = D_c5_2_6*zt71 - D_d5_6*zt75 + D_x5_2_6/2
    D_x6_2_7 = D_c5_2_7*zt71 - D_d5_7*zt75 + D_x5_2_7/2
    D_x6_2_8 = D_c5_2_8*zt71 - D_d5_8*zt75 + D_x5_2_8/2
    D_x6_3_0 = D_c5_3_0*zt71 - D_d5_0*zt76 + D_x5_3_0/2
    D_x6_3_1 = D_c5_3_1*zt71 - D_d5_1*zt76 + D_x5_3_1/2
    D_x6_3_2 = D_c5_3_2*zt71 - D_d5_2*zt76 + D_x5_3_2/2
    D_x6_3_3 = D_c5_3_3*zt71 - D_d5_3*zt76 + D_x5_3_3/2
    D_x6_3_4 = D_c5_3_4*zt71 - D_d5_4*zt76 + D_x5_3_4/2
    D_x6_3_5 = D_c5_3_5*zt71 - D_d5_5*zt76 + D_x5_3_5/2
    D_x6_3_6 = D_c5_3_6*zt71 - D_d5_6*zt76 + D_x5_3_6/2
    D_x6_3_7 = D_c5_3_7*zt71 - D_d5_7*zt76 + D_x5_3_7/2
    D_x6_3_8 = D_c5_3_8*zt71 - D_d5_8*zt76 + D_x5_3_8/2
    D_x6_4_0 = D_c5_4_0*zt71 - D_d5_0*zt77 + D_x5_4_0/2
    D_x6_4_1 = D_c5_4_1*zt71 - D_d5_1*zt77 + D_x5_4_1/2
    D_x6_4_2 = D_c5_4_2*zt71 - D_d5_2*zt77 + D_x5_4_2/2
    D_x6_4_3 = D_c5_4_3*zt71 - D_d5_3*zt77 + D_x5_4_3/2
    D_x6_4_4 = D_c5_4_4*zt71 - D_d5_4*zt77 + D_x5_4_4/2
    D_x6_4_5 = D_c5_4_5*zt71 - D_d5_5*zt77 + D_x5_4_5/2
    D_x6_4_6 = D_c5_4_6*zt71 - D_d5_6*zt77 + D_x5_4_6/2
    D_x6_4_7 = D_c5_4_7*zt71 - D_d5_7*zt77 + D_x5_4_7/2
    D_x6_4_8 = D_c5_4_8*zt71 - D_d5_8*zt77 + D_x5_4_8/2
    D_x6_5_0 = D_c5_5_0*zt71 - D_d5_0*zt78 + D_x5_5_0/2
    D_x6_5_1 = D_c5_5_1*zt71 - D_d5_1*zt78 + D_x5_5_1/2
    D_x6_5_2 = D_c5_5_2*zt71 - D_d5_2*zt78 + D_x5_5_2/2
    D_x6_5_3 = D_c5_5_3*zt71 - D_d5_3*zt78 + D_x5_5_3/2
    D_x6_5_4 = D_c5_5_4*zt71 - D_d5_4*zt78 + D_x5_5_4/2
    D_x6_5_5 = D_c5_5_5*zt71 - D_d5_5*zt78 + D_x5_5_5/2
    D_x6_5_6 = D_c5_5_6*zt71 - D_d5_6*zt78 + D_x5_5_6/2
    D_x6_5_7 = D_c5_5_7*zt71 - D_d5_7*zt78 + D_x5_5_7/2
    D_x6_5_8 = D_c5_5_8*zt71 - D_d5_8*zt78 + D_x5_5_8/2
    D_x6_6_0 = D_c5_6_0*zt71 - D_d5_0*zt79 + D_x5_6_0/2
    D_x6_6_1 = D_c5_6_1*zt71 - D_d5_1*zt79 + D_x5_6_1/2
    D_x6_6_2 = D_c5_6_2*zt71 - D_d5_2*zt79 + D_x5_6_2/2
    D_x6_6_3 = D_c5_6_3*zt71 - D_d5_3*zt79 + D_x5_6_3/2
    D_x6_6_4 = D_c5_6_4*zt71 - D_d5_4*zt79 + D_x5_6_4/2
    D_x6_6_5 = D_c5_6_5*zt71 - D_d5_5*zt79 + D_x5_6_5/2
    D_x6_6_6 = D_c5_6_6*zt71 - D_d5_6*zt79 + D_x5_6_6/2
    D_x6_6_7 = D_c5_6_7*zt71 - D_d5_7*zt79 + D_x5_6_7/2
    D_x6_6_8 = D_c5_6_8*zt71 - D_d5_8*zt79 + D_x5_6_8/2
    D_x6_7_0 = D_c5_7_0*zt71 - D_d5_0*zt80 + D_x5_7_0/2
    D_x6_7_1 = D_c5_7_1*zt71 - D_d5_1*zt80 + D_x5_7_1/2
    D_x6_7_2 = D_c5_7_2*zt71 - D_d5_2*zt80 + D_x5_7_2/2
    D_x6_7_3 = D_c5_7_3*zt71 - D_d5_3*zt80 + D_x5_7_3/2
    D_x6_7_4 = D_c5_7_4*zt71 - D_d5_4*zt80 + D_x5_7_4/2
    D_x6_7_5 = D_c5_7_5*zt71 - D_d5_5*zt80 + D_x5_7_5/2
    D_x6_7_6 = D_c5_7_6*zt71 - D_d5_6*zt80 + D_x5_7_6/2
    D_x6_7_7 = D_c5_7_7*zt71 - D_d5_7*zt80 + D_x5_7_7/2
    D_x6_7_8 = D_c5_7_8*zt71 - D_d5_8*zt80 + D_x5_7_8/2
    D_x6_8_0 = D_c5_8_0*zt71 - D_d5_0*zt81 + D_x5_8_0/2
    D_x6_8_1 = D_c5_8_1*zt71 - D_d5_1*zt81 + D_x5_8_1/2
    D_x6_8_2 = D_c5_8_2*zt71 - D_d5_2*zt81 + D_x5_8_2/2
    D_x6_8_3 = D_c5_8_3*zt71 - D_d5_3*zt81 + D_x5_8_3/2
    D_x6_8_4 = D_c5_8_4*zt71 - D_d5_4*zt81 + D_x5_8_4/2
    D_x6_8_5 = D_c5_8_5*zt71 - D_d5_5*zt81 + D_x5_8_5/2
    D_x6_8_6 = D_c5_8_6*zt71 - D_d5_6*zt81 + D_x5_8_6/2
    D_x6_8_7 = D_c5_8_7*zt71 - D_d5_7*zt81 + D_x5_8_7/2
    D_x6_8_8 = D_c5_8_8*zt71 - D_d5_8*zt81 + D_x5_8_8/2
    c6_0 = x6_4*x6_8 - x6_5*x6_7
    c6_1 = -x6_3*x6_8 + x6_5*x6_6
    c6_2 = x6_3*x6_7 - x6_4*x6_6
    c6_3 = -x6_1*x6_8 + x6_2*x6_7
    c6_4 = x6_0*x6_8 - x6_2*x6_6
    c6_5 = -x6_0*x6_7 + x6_1*x6_6
    c6_6 = x6_1*x6_5 - x6_2*x6_4
    c6_7 = -x6_0*x6_5 + x6_2*x6_3
    c6_8 = x6_0*x6_4 - x6_1*x6_3
    D_c6_0_0 = D_x6_4_0*x6_8 - D_x6_5_0*x6_7 - D_x6_7_0*x6_5 + D_x6_8_0*x6_4
    D_c6_0_1 = D_x6_4_1*x6_8 - D_x6_5_1*x6_7 - D_x6_7_1*x6_5 + D_x6_8_1*x6_4
    D_c6_0_2 = D_x6_4_2*x6_8 - D_x6_5_2*x6_7 - D_x6_7_2*x6_5 + D_x6_8_2*x6_4
    D_c6_0_3 = D_x6_4_3*x6_8 - D_x6_5_3*x6_7 - D_x6_7_3*x6_5 + D_x6_8_3*x6_4
    D_c6_0_4 = D_x6_4_4*x6_8 - D_x6_5_4*x6_7 - D_x6_7_4*x6_5 + D_x6_8_4*x6_4
    D_c6_0_5 = D_x6_4_5*x6_8 - D_x6_5_5*x6_7 - D_x6_7_5*x6_5 + D_x6_8_5*x6_4
    D_c6_0_6 = D_x6_4_6*x6_8 - D_x6_5_6*x6_7 - D_x6_7_6*x6_5 + D_x6_8_6*x6_4
    D_c6_0_7 = D_x6_4_7*x6_8 - D_x6_5_7*x6_7 - D_x6_7_7*x6_5 + D_x6_8_7*x6_4
    D_c6_0_8 = D_x6_4_8*x6_8 - D_x6_5_8*x6_7 - D_x6_7_8*x6_5 + D_x6_8_8*x6_4
    D_c6_1_0 = -D_x6_3_0*x6_8 + D_x6_5_0*x6_6 + D_x6_6_0*x6_5 - D_x6_8_0*x6_3
    D_c6_1_1 = -D_x6_3_1*x6_8 + D_x6_5_1*x6_6 + D_x6_6_1*x6_5 - D_x6_8_1*x6_3
    D_c6_1_2 = -D_x6_3_2*x6_8 + D_x6_5_2*x6_6 + D_x6_6_2*x6_5 - D_x6_8_2*x6_3
    D_c6_1_3 = -D_x6_3_3*x6_8 + D_x6_5_3*x6_6 + D_x6_6_3*x6_5 - D_x6_8_3*x6_3
    D_c6_1_4 = -D_x6_3_4*x6_8 + D_x6_5_4*x6_6 + D_x6_6_4*x6_5 - D_x6_8_4*x6_3
    D_c6_1_5 = -D_x6_3_5*x6_8 + D_x6_5_5*x6_6 + D_x6_6_5*x6_5 - D_x6_8_5*x6_3
    D_c6_1_6 = -D_x6_3_6*x6_8 + D_x6_5_6*x6_6 + D_x6_6_6*x6_5 - D_x6_8_6*x6_3
    D_c6_1_7 = -D_x6_3_7*x6_8 + D_x6_5_7*x6_6 + D_x6_6_7*x6_5 - D_x6_8_7*x6_3
    D_c6_1_8 = -D_x6_3_8*x6_8 + D_x6_5_8*x6_6 + D_x6_6_8*x6_5 - D_x6_8_8*x6_3
    D_c6_2_0 = D_x6_3_0*x6_7 - D_x6_4_0*x6_6 - D_x6_6_0*x6_4 + D_x6_7_0*x6_3
    D_c6_2_1 = D_x6_3_1*x6_7 - D_x6_4_1*x6_6 - D_x6_6_1*x6_4 + D_x6_7_1*x6_3
    D_c6_2_2 = D_x6_3_2*x6_7 - D_x6_4_2*x6_6 - D_x6_6_2*x6_4 + D_x6_7_2*x6_3
    D_c6_2_3 = D_x6_3_3*x6_7 - D_x6_4_3*x6_6 - D_x6_6_3*x6_4 + D_x6_7_3*x6_3
    D_c6_2_4 = D_x6_3_4*x6_7 - D_x6_4_4*x6_6 - D_x6_6_4*x6_4 + D_x6_7_4*x6_3
    D_c6_2_5 = D_x6_3_5*x6_7 - D_x6_4_5*x6_6 - D_x6_6_5*x6_4 + D_x6_7_5*x6_3
    D_c6_2_6 = D_x6_3_6*x6_7 - D_x6_4_6*x6_6 - D_x6_6_6*x6_4 + D_x6_7_6*x6_3
    D_c6_2_7 = D_x6_3_7*x6_7 - D_x6_4_7*x6_6 - D_x6_6_7*x6_4 + D_x6_7_7*x6_3
    D_c6_2_8 = D_x6_3_8*x6_7 - D_x6_4_8*x6_6 - D_x6_6_8*x6_4 + D_x6_7_8*x6_3
    D_c6_3_0 = -D_x6_1_0*x6_8 + D_x6_2_0*x6_7 + D_x6_7_0*x6_2 - D_x6_8_0*x6_1
    D_c6_3_1 = -D_x6_1_1*x6_8 + D_x6_2_1*x6_7 + D_x6_7_1*x6_2 - D_x6_8_1*x6_1
    D_c6_3_2 = -D_x6_1_2*x6_8 + D_x6_2_2*x6_7 + D_x6_7_2*x6_2 - D_x6_8_2*x6_1
    D_c6_3_3 = -D_x6_1_3*x6_8 + D_x6_2_3*x6_7 + D_x6_7_3*x6_2 - D_x6_8_3*x6_1
    D_c6_3_4 = -D_x6_1_4*x6_8 + D_x6_2_4*x6_7 + D_x6_7_4*x6_2 - D_x6_8_4*x6_1
    D_c6_3_5 = -D_x6_1_5*x6_8 + D_x6_2_5*x6_7 + D_x6_7_5*x6_2 - D_x6_8_5*x6_1
    D_c6_3_6 = -D_x6_1_6*x6_8 + D_x6_2_6*x6_7 + D_x6_7_6*x6_2 - D_x6_8_6*x6_1
    D_c6_3_7 = -D_x6_1_7*x6_8 + D_x6_2_7*x6_7 + D_x6_7_7*x6_2 - D_x6_8_7*x6_1
    D_c6_3_8 = -D_x6_1_8*x6_8 + D_x6_2_8*x6_7 + D_x6_7_8*x6_2 - D_x6_8_8*x6_1
    D_c6_4_0 = D_x6_0_0*x6_8 - D_x6_2_0*x6_6 - D_x6_6_0*x6_2 + D_x6_8_0*x6_0
    D_c6_4_1 = D_x6_0_1*x6_8 - D_x6_2_1*x6_6 - D_x6_6_1*x6_2 + D_x6_8_1*x6_0
    D_c6_4_2 = D_x6_0_2*x6_8 - D_x6_2_2*x6_6 - D_x6_6_2*x6_2 + D_x6_8_2*x6_0
    D_c6_4_3 = D_x6_0_3*x6_8 - D_x6_2_3*x6_6 - D_x6_6_3*x6_2 + D_x6_8_3*x6_0
    D_c6_4_4 = D_x6_0_4*x6_8 - D_x6_2_4*x6_6 - D_x6_6_4*x6_2 + D_x6_8_4*x6_0
    D_c6_4_5 = D_x6_0_5*x6_8 - D_x6_2_5*x6_6 - D_x6_6_5*x6_2 + D_x6_8_5*x6_0
    D_c6_4_6 = D_x6_0_6*x6_8 - D_x6_2_6*x6_6 - D_x6_6_6*x6_2 + D_x6_8_6*x6_0
    D_c6_4_7 = D_x6_0_7*x6_8 - D_x6_2_7*x6_6 - D_x6_6_7*x6_2 + D_x6_8_7*x6_0
    D_c6_4_8 = D_x6_0_8*x6_8 - D_x6_2_8*x6_6 - D_x6_6_8*x6_2 + D_x6_8_8*x6_0
    D_c6_5_0 = -D_x6_0_0*x6_7 + D_x6_1_0*x6_6 + D_x6_6_0*x6_1 - D_x6_7_0*x6_0
    D_c6_5_1 = -D_x6_0_1*x6_7 + D_x6_1_1*x6_6 + D_x6_6_1*x6_1 - D_x6_7_1*x6_0
    D_c6_5_2 = -D_x6_0_2*x6_7 + D_x6_1_2*x6_6 + D_x6_6_2*x6_1 - D_x6_7_2*x6_0
    D_c6_5_3 = -D_x6_0_3*x6_7 + D_x6_1_3*x6_6 + D_x6_6_3*x6_1 - D_x6_7_3*x6_0
    D_c6_5_4 = -D_x6_0_4*x6_7 + D_x6_1_4*x6_6 + D_x6_6_4*x6_1 - D_x6_7_4*x6_0
    D_c6_5_5 = -D_x6_0_5*x6_7 + D_x6_1_5*x6_6 + D_x6_6_5*x6_1 - D_x6_7_5*x6_0
    D_c6_5_6 = -D_x6_0_6*x6_7 + D_x6_1_6*x6_6 + D_x6_6_6*x6_1 - D_x6_7_6*x6_0
    D_c6_5_7 = -D_x6_0_7*x6_7 + D_x6_1_7*x6_6 + D_x6_6_7*x6_1 - D_x6_7_7*x6_0
    D_c6_5_8 = -D_x6_0_8*x6_7 + D_x6_1_8*x6_6 + D_x6_6_8*x6_1 - D_x6_7_8*x6_0
    D_c6_6_0 = D_x6_1_0*x6_5 - D_x6_2_0*x6_4 - D_x6_4_0*x6_2 + D_x6_5_0*x6_1
    D_c6_6_1 = D_x6_1_1*x6_5 - D_x6_2_1*x6_4 - D_x6_4_1*x6_2 + D_x6_5_1*x6_1
    D_c6_6_2 = D_x6_1_2*x6_5 - D_x6_2_2*x6_4 - D_x6_4_2*x6_2 + D_x6_5_2*x6_1
    D_c6_6_3 = D_x6_1_3*x6_5 - D_x6_2_3*x6_4 - D_x6_4_3*x6_2 + D_x6_5_3*x6_1
    D_c6_6_4 = D_x6_1_4*x6_5 - D_x6_2_4*x6_4 - D_x6_4_4*x6_2 + D_x6_5_4*x6_1
    D_c6_6_5 = D_x6_1_5*x6_5 - D_x6_2_5*x6_4 - D_x6_4_5*x6_2 + D_x6_5_5*x6_1
    D_c6_6_6 = D_x6_1_6*x6_5 - D_x6_2_6*x6_4 - D_x6_4_6*x6_2 + D_x6_5_6*x6_1
    D_c6_6_7 = D_x6_1_7*x6_5 - D_x6_2_7*x6_4 - D_x6_4_7*x6_2 + D_x6_5_7*x6_1
    D_c6_6_8 = D_x6_1_8*x6_5 - D_x6_2_8*x6_4 - D_x6_4_8*x6_2 + D_x6_5_8*x6_1
    D_c6_7_0 = -D_x6_0_0*x6_5 + D_x6_2_0*x6_3 + D_x6_3_0*x6_2 - D_x6_5_0*x6_0
    D_c6_7_1 = -D_x6_0_1*x6_5 + D_x6_2_1*x6_3 + D_x6_3_1*x6_2 - D_x6_5_1*x6_0
    D_c6_7_2 = -D_x6_0_2*x6_5 + D_x6_2_2*x6_3 + D_x6_3_2*x6_2 - D_x6_5_2*x6_0
    D_c6_7_3 = -D_x6_0_3*x6_5 + D_x6_2_3*x6_3 + D_x6_3_3*x6_2 - D_x6_5_3*x6_0
    D_c6_7_4 = -D_x6_0_4*x6_5 + D_x6_2_4*x6_3 + D_x6_3_4*x6_2 - D_x6_5_4*x6_0
    D_c6_7_5 = -D_x6_0_5*x6_5 + D_x6_2_5*x6_3 + D_x6_3_5*x6_2 - D_x6_5_5*x6_0
    D_c6_7_6 = -D_x6_0_6*x6_5 + D_x6_2_6*x6_3 + D_x6_3_6*x6_2 - D_x6_5_6*x6_0
    D_c6_7_7 = -D_x6_0_7*x6_5 + D_x6_2_7*x6_3 + D_x6_3_7*x6_2 - D_x6_5_7*x6_0
    D_c6_7_8 = -D_x6_0_8*x6_5 + D_x6_2_8*x6_3 + D_x6_3_8*x6_2 - D_x6_5_8*x6_0
    D_c6_8_0 = D_x6_0_0*x6_4 - D_x6_1_0*x6_3 - D_x6_3_0*x6_1 + D_x6_4_0*x6_0
    D_c6_8_1 = D_x6_0_1*x6_4 - D_x6_1_1*x6_3 - D_x6_3_1*x6_1 + D_x6_4_1*x6_0
    D_c6_8_2 = D_x6_0_2*x6_4 - D_x6_1_2*x6_3 - D_x6_3_2*x6_1 + D_x6_4_2*x6_0
    D_c6_8_3 = D_x6_0_3*x6_4 - D_x6_1_3*x6_3 - D_x6_3_3*x6_1 + D_x6_4_3*x6_0
    D_c6_8_4 = D_x6_0_4*x6_4 - D_x6_1_4*x6_3 - D_x6_3_4*x6_1 + D_x6_4_4*x6_0
    D_c6_8_5 = D_x6_0_5*x6_4 - D_x6_1_5*x6_3 - D_x6_3_5*x6_1 + D_x6_4_5*x6_0
    D_c6_8_6 = D_x6_0_6*x6_4 - D_x6_1_6*x6_3 - D_x6_3_6*x6_1 + D_x6_4_6*x6_0
    D_c6_8_7 = D_x6_0_7*x6_4 - D_x6_1_7*x6_3 - D_x6_3_7*x6_1 + D_x6_4_7*x6_0
    D_c6_8_8 = D_x6_0_8*x6_4 - D_x6_1_8*x6_3 - D_x6_3_8*x6_1 + D_x6_4_8*x6_0
    d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2
    zt82 = 1/(2*d6)
    zt83 = 1/(2*d6**2)
    zt84 = c6_0*zt83
    zt85 = c6_1*zt83
    zt86 = c6_2*zt83
    zt87 = c6_3*zt83
    zt88 = c6_4*zt83
    zt89 = c6_5*zt83
    zt90 = c6_6*zt83
    zt91 = c6_7*zt83
    zt92 = c6_8*zt83
    D_d6_0 = D_c6_0_0*x6_0 + D_c6_1_0*x6_1 + D_c6_2_0*x6_2 + D_x6_0_0*c6_0 + D_x6_1_0*c6_1 + D_x6_2_0*c6_2
    D_d6_1 = D_c6_0_1*x6_0 + D_c6_1_1*x6_1 + D_c6_2_1*x6_2 + D_x6_0_1*c6_0 + D_x6_1_1*c6_1 + D_x6_2_1*c6_2
    D_d6_2 = D_c6_0_2*x6_0 + D_c6_1_2*x6_1 + D_c6_2_2*x6_2 + D_x6_0_2*c6_0 + D_x6_1_2*c6_1 + D_x6_2_2*c6_2
    D_d6_3 = D_c6_0_3*x6_0 + D_c6_1_3*x6_1 + D_c6_2_3*x6_2 + D_x6_0_3*c6_0 + D_x6_1_3*c6_1 + D_x6_2_3*c6_2
    D_d6_4 = D_c6_0_4*x6_0 + D_c6_1_4*x6_1 + D_c6_2_4*x6_2 + D_x6_0_4*c6_0 + D_x6_1_4*c6_1 + D_x6_2_4*c6_2
    D_d6_5 = D_c6_0_5*x6_0 + D_c6_1_5*x6_1 + D_c6_2_5*x6_2 + D_x6_0_5*c6_0 + D_x6_1_5*c6_1 + D_x6_2_5*c6_2
    D_d6_6 = D_c6_0_6*x6_0 + D_c6_1_6*x6_1 + D_c6_2_6*x6_2 + D_x6_0_6*c6_0 + D_x6_1_6*c6_1 + D_x6_2_6*c6_2
    D_d6_7 = D_c6_0_7*x6_0 + D_c6_1_7*x6_1 + D_c6_2_7*x6_2 + D_x6_0_7*c6_0 + D_x6_1_7*c6_1 + D_x6_2_7*c6_2
    D_d6_8 = D_c6_0_8*x6_0 + D_c6_1_8*x6_1 + D_c6_2_8*x6_2 + D_x6_0_8*c6_0 + D_x6_1_8*c6_1 + D_x6_2_8*c6_2
    x7_0 = c6_0*zt82 + x6_0/2
    x7_1 = c6_1*zt82 + x6_1/2
    x7_2 = c6_2*zt82 + x6_2/2
    x7_3 = c6_3*zt82 + x6_3/2
    x7_4 = c6_4*zt82 + x6_4/2
    x7_5 = c6_5*zt82 + x6_5/2
    x7_6 = c6_6*zt82 + x6_6/2
    x7_7 = c6_7*zt82 + x6_7/2
    x7_8 = c6_8*zt82 + x6_8/2
    D_x7_0_0 = D_c6_0_0*zt82 - D_d6_0*zt84 + D_x6_0_0/2
    D_x7_0_1 = D_c6_0_1*zt82 - D_d6_1*zt84 + D_x6_0_1/2
    D_x7_0_2 = D_c6_0_2*zt82 - D_d6_2*zt84 + D_x6_0_2/2
    D_x7_0_3 = D_c6_0_3*zt82 - D_d6_3*zt84 + D_x6_0_3/2
    D_x7_0_4 = D_c6_0_4*zt82 - D_d6_4*zt84 + D_x6_0_4/2
    D_x7_0_5 = D_c6_0_5*zt82 - D_d6_5*zt84 + D_x6_0_5/2
    D_x7_0_6 = D_c6_0_6*zt82 - D_d6_6*zt84 + D_x6_0_6/2
    D_x7_0_7 = D_c6_0_7*zt82 - D_d6_7*zt84 + D_x6_0_7/2
    D_x7_0_8 = D_c6_0_8*zt82 - D_d6_8*zt84 + D_x6_0_8/2
    D_x7_1_0 = D_c6_1_0*zt82 - D_d6_0*zt85 + D_x6_1_0/2
    D_x7_1_1 = D_c6_1_1*zt82 - D_d6_1*zt85 + D_x6_1_1/2
    D_x7_1_2 = D_c6_1_2*zt82 - D_d6_2*zt85 + D_x6_1_2/2
    D_x7_1_3 = D_c6_1_3*zt82 - D_d6_3*zt85 + D_x6_1_3/2
    D_x7_1_4 = D_c6_1_4*zt82 - D_d6_4*zt85 + D_x6_1_4/2
    D_x7_1_5 = D_c6_1_5*zt82 - D_d6_5*zt85 + D_x6_1_5/2
    D_x7_1_6 = D_c6_1_6*zt82 - D_d6_6*zt85 + D_x6_1_6/2
    D_x7_1_7 = D_c6_1_7*zt82 - D_d6_7*zt85 + D_x6_1_7/2
    D_x7_1_8 = D_c6_1_8*zt82 - D_d6_8*zt85 + D_x6_1_8/2
    D_x7_2_0 = D_c6_2_0*zt82 - D_d6_0*zt86 + D_x6_2_0/2
    D_x7_2_1 = D_c6_2_1*zt82 - D_d6_1*zt86 + D_x6_2_1/2
    D_x7_2_2 = D_c6_2_2*zt82 - D_d6_2*zt86 + D_x6_2_2/2
    D_x7_2_3 = D_c6_2_3*zt82 - D_d6_3*zt86 + D_x6_2_3/2
    D_x7_2_4 = D_c6_2_4*zt82 - D_d6_4*zt86 + D_x6_2_4/2
    D_x7_2_5 = D_c6_2_5*zt82 - D_d6_5*zt86 + D_x6_2_5/2
    D_x7_2_6 = D_c6_2_6*zt82 - D_d6_6*zt86 + D_x6_2_6/2
    D_x7_2_7 = D_c6_2_7*zt82 - D_d6_7*zt86 + D_x6_2_7/2
    D_x7_2_8 = D_c6_2_8*zt82 - D_d6_8*zt86 + D_x6_2_8/2
    D_x7_3_0 = D_c6_3_0*zt82 - D_d6_0*zt87 + D_x6_3_0/2
    D_x7_3_1 = D_c6_3_1*zt82 - D_d6_1*zt87 + D_x6_3_1/2
    D_x7_3_2 = D_c6_3_2*zt82 - D_d6_2*zt87 + D_x6_3_2/2
    D_x7_3_3 = D_c6_3_3*zt82 - D_d6_3*zt87 + D_x6_3_3/2
    D_x7_3_4 = D_c6_3_4*zt82 - D_d6_4*zt87 + D_x6_3_4/2
    D_x7_3_5 = D_c6_3_5*zt82 - D_d6_5*zt87 + D_x6_3_5/2
    D_x7_3_6 = D_c6_3_6*zt82 - D_d6_6*zt87 + D_x6_3_6/2
    D_x7_3_7 = D_c6_3_7*zt82 - D_d6_7*zt87 + D_x6_3_7/2
    D_x7_3_8 = D_c6_3_8*zt82 - D_d6_8*zt87 + D_x6_3_8/2
    D_x7_4_0 = D_c6_4_0*zt82 - D_d6_0*zt88 + D_x6_4_0/2
    D_x7_4_1 = D_c6_4_1*zt82 - D_d6_1*zt88 + D_x6_4_1/2
    D_x7_4_2 = D_c6_4_2*zt82 - D_d6_2*zt88 + D_x6_4_2/2
    D_x7_4_3 = D_c6_4_3*zt82 - D_d6_3*zt88 + D_x6_4_3/2
    D_x7_4_4 = D_c6_4_4*zt82 - D_d6_4*zt88 + D_x6_4_4/2
    D_x7_4_5 = D_c6_4_5*zt82 - D_d6_5*zt88 + D_x6_4_5/2
    D_x7_4_6 = D_c6_4_6*zt82 - D_d6_6*zt88 + D_x6_4_6/2
    D_x7_4_7 = D_c6_4_7*zt82 - D_d6_7*zt88 + D_x6_4_7/2
    D_x7_4_8 = D_c6_4_8*zt82 - D_d6_8*zt88 + D_x6_4_8/2
    D_x7_5_0 = D_c6_5_0*zt82 - D_d6_0*zt89 + D_x6_5_0/2
    D_x7_5_1 = D_c6_5_1*zt82 - D_d6_1*zt89 + D_x6_5_1/2
    D_x7_5_2 = D_c6_5_2*zt82 - D_d6_2*zt89 + D_x6_5_2/2
    D_x7_5_3 = D_c6_5_3*zt82 - D_d6_3*zt89 + D_x6_5_3/2
    D_x7_5_4 = D_c6_5_4*zt82 - D_d6_4*zt89 + D_x6_5_4/2
    D_x7_5_5 = D_c6_5_5*zt82 - D_d6_5*zt89 + D_x6_5_5/2
    D_x7_5_6 = D_c6_5_6*zt82 - D_d6_6*zt89 + D_x6_5_6/2
    D_x7_5_7 = D_c6_5_7*zt82 - D_d6_7*zt89 + D_x6_5_7/2
    D_x7_5_8 = D_c6_5_8*zt82 - D_d6_8*zt89 + D_x6_5_8/2
    D_x7_6_0 = D_c6_6_0*zt82 - D_d6_0*zt90 + D_x6_6_0/2
    D_x7_6_1 = D_c6_6_1*zt82 - D_d6_1*zt90 + D_x6_6_1/2
    D_x7_6_2 = D_c6_6_2*zt82 - D_d6_2*zt90 + D_x6_6_2/2
    D_x7_6_3 = D_c6_6_3*zt82 - D_d6_3*zt90 + D_x6_6_3/2
    D_x7_6_4 = D_c6_6_4*zt82 - D_d6_4*zt90 + D_x6_6_4/2
    D_x7_6_5 = D_c6_6_5*zt82 - D_d6_5*zt90 + D_x6_6_5/2
    D_x7_6_6 = D_c6_6_6*zt82 - D_d6_6*zt90 + D_x6_6_6/2
    D_x7_6_7 = D_c6_6_7*zt82 - D_d6_7*zt90 + D_x6_6_7/2
    D_x7_6_8 = D_c6_6_8*zt82 - D_d6_8*zt90 + D_x6_6_8/2
    D_x7_7_0 = D_c6_7_0*zt82 - D_d6_0*zt91 + D_x6_7_0/2
    D_x7_7_1 = D_c6_7_1*zt82 - D_d6_1*zt91 + D_x6_7_1/2
    D_x7_7_2 = D_c6_7_2*zt82 - D_d6_2*zt91 + D_x6_7_2/2
    D_x7_7_3 = D_c6_7_3*zt82 - D_d6_3*zt91 + D_x6_7_3/2
    D_x7_7_4 = D_c6_7_4*zt82 - D_d6_4*zt91 + D_x6_7_4/2
    D_x7_7_5 = D_c6_7_5*zt82 - D_d6_5*zt91 + D_x6_7_5/2
    D_x7_7_6 = D_c6_7_6*zt82 - D_d6_6*zt91 + D_x6_7_6/2
    D_x7_7_7 = D_c6_7_7*zt82 - D_d6_7*zt91 + D_x6_7_7/2
    D_x7_7_8 = D_c6_7_8*zt82 - D_d6_8*zt91 + D_x6_7_8/2
    D_x7_8_0 = D_c6_8_0*zt82 - D_d6_0*zt92 + D_x6_8_0/2
    D_x7_8_1 = D_c6_8_1*zt82 - D_d6_1*zt92 + D_x6_8_1/2
    D_x7_8_2 = D_c6_8_2*zt82 - D_d6_2*zt92 + D_x6_8_2/2
    D_x7_8_3 = D_c6_8_3*zt82 - D_d6_3*zt92 + D_x6_8_3/2
    D_x7_8_4 = D_c6_8_4*zt82 - D_d6_4*zt92 + D_x6_8_4/2
    D_x7_8_5 = D_c6_8_5*zt82 - D_d6_5*zt92 + D_x6_8_5/2
    D_x7_8_6 = D_c6_8_6*zt82 - D_d6_6*zt92 + D_x6_8_6/2
    D_x7_8_7 = D_c6_8_7*zt82 - D_d6_7*zt92 + D_x6_8_7/2
    D_x7_8_8 = D_c6_8_8*zt82 - D_d6_8*zt92 + D_x6_8_8/2
    c7_0 = x7_4*x7_8 - x7_5*x7_7
    c7_1 = -x7_3*x7_8 + x7_5*x7_6
    c7_2 = x7_3*x7_7 - x7_4*x7_6
    c7_3 = -x7_1*x7_8 + x7_2*x7_7
    c7_4 = x7_0*x7_8 - x7_2*x7_6
    c7_5 = -x7_0*x7_7 + x7_1*x7_6
    c7_6 = x7_1*x7_5 - x7_2*x7_4
    c7_7 = -x7_0*x7_5 + x7_2*x7_3
    c7_8 = x7_0*x7_4 - x7_1*x7_3
    D_c7_0_0 = D_x7_4_0*x7_8 - D_x7_5_0*x7_7 - D_x7_7_0*x7_5 + D_x7_8_0*x7_4
    D_c7_0_1 = D_x7_4_1*x7_8 - D_x7_5_1*x7_7 - D_x7_7_1*x7_5 + D_x7_8_1*x7_4
    D_c7_0_2 = D_x7_4_2*x7_8 - D_x7_5_2*x7_7 - D_x7_7_2*x7_5 + D_x7_8_2*x7_4
    D_c7_0_3 = D_x7_4_3*x7_8 - D_x7_5_3*x7_7 - D_x7_7_3*x7_5 + D_x7_8_3*x7_4
    D_c7_0_4 = D_x7_4_4*x7_8 - D_x7_5_4*x7_7 - D_x7_7_4*x7_5 + D_x7_8_4*x7_4
    D_c7_0_5 = D_x7_4_5*x7_8 - D_x7_5_5*x7_7 - D_x7_7_5*x7_5 + D_x7_8_5*x7_4
    D_c7_0_6 = D_x7_4_6*x7_8 - D_x7_5_6*x7_7 - D_x7_7_6*x7_5 + D_x7_8_6*x7_4
    D_c7_0_7 = D_x7_4_7*x7_8 - D_x7_5_7*x7_7 - D_x7_7_7*x7_5 + D_x7_8_7*x7_4
    D_c7_0_8 = D_x7_4_8*x7_8 - D_x7_5_8*x7_7 - D_x7_7_8*x7_5 + D_x7_8_8*x7_4
    D_c7_1_0 = -D_x7_3_0*x7_8 + D_x7_5_0*x7_6 + D_x7_6_0*x7_5 - D_x7_8_0*x7_3
    D_c7_1_1 = -D_x7_3_1*x7_8 + D_x7_5_1*x7_6 + D_x7_6_1*x7_5 - D_x7_8_1*x7_3
    D_c7_1_2 = -D_x7_3_2*x7_8 + D_x7_5_2*x7_6 + D_x7_6_2*x7_5 - D_x7_8_2*x7_3
    D_c7_1_3 = -D_x7_3_3*x7_8 + D_x7_5_3*x7_6 + D_x7_6_3*x7_5 - D_x7_8_3*x7_3
    D_c7_1_4 = -D_x7_3_4*x7_8 + D_x7_5_4*x7_6 + D_x7_6_4*x7_5 - D_x7_8_4*x7_3
    D_c7_1_5 = -D_x7_3_5*x7_8 + D_x7_5_5*x7_6 + D_x7_6_5*x7_5 - D_x7_8_5*x7_3
    D_c7_1_6 = -D_x7_3_6*x7_8 + D_x7_5_6*x7_6 + D_x7_6_6*x7_5 - D_x7_8_6*x7_3
    D_c7_1_7 = -D_x7_3_7*x7_8 + D_x7_5_7*x7_6 + D_x7_6_7*x7_5 - D_x7_8_7*x7_3
    D_c7_1_8 = -D_x7_3_8*x7_8 + D_x7_5_8*x7_6 + D_x7_6_8*x7_5 - D_x7_8_8*x7_3
    D_c7_2_0 = D_x7_3_0*x7_7 - D_x7_4_0*x7_6 - D_x7_6_0*x7_4 + D_x7_7_0*x7_3
    D_c7_2_1 = D_x7_3_1*x7_7 - D_x7_4_1*x7_6 - D_x7_6_1*x7_4 + D_x7_7_1*x7_3
    D_c7_2_2 = D_x7_3_2*x7_7 - D_x7_4_2*x7_6 - D_x7_6_2*x7_4 + D_x7_7_2*x7_3
    D_c7_2_3 = D_x7_3_3*x7_7 - D_x7_4_3*x7_6 - D_x7_6_3*x7_4 + D_x7_7_3*x7_3
    D_c7_2_4 = D_x7_3_4*x7_7 - D_x7_4_4*x7_6 - D_x7_6_4*x7_4 + D_x7_7_4*x7_3
    D_c7_2_5 = D_x7_3_5*x7_7 - D_x7_4_5*x7_6 - D_x7_6_5*x7_4 + D_x7_7_5*x7_3
    D_c7_2_6 = D_x7_3_6*x7_7 - D_x7_4_6*x7_6 - D_x7_6_6*x7_4 + D_x7_7_6*x7_3
    D_c7_2_7 = D_x7_3_7*x7_7 - D_x7_4_7*x7_6 - D_x7_6_7*x7_4 + D_x7_7_7*x7_3
    D_c7_2_8 = D_x7_3_8*x7_7 - D_x7_4_8*x7_6 - D_x7_6_8*x7_4 + D_x7_7_8*x7_3
    D_c7_3_0 = -D_x7_1_0*x7_8 + D_x7_2_0*x7_7 + D_x7_7_0*x7_2 - D_x7_8_0*x7_1
    D_c7_3_1 = -D_x7_1_1*x7_8 + D_x7_2_1*x7_7 + D_x7_7_1*x7_2 - D_x7_8_1*x7_1
    D_c7_3_2 = -D_x7_1_2*x7_8 + D_x7_2_2*x7_7 + D_x7_7_2*x7_2 - D_x7_8_2*x7_1
    D_c7_3_3 = -D_x7_1_3*x7_8 + D_x7_2_3*x7_7 + D_x7_7_3*x7_2 - D_x7_8_3*x7_1
    D_c7_3_4 = -D_x7_1_4*x7_8 + D_x7_2_4*x7_7 + D_x7_7_4*x7_2 - D_x7_8_4*x7_1
    D_c7_3_5 = -D_x7_1_5*x7_8 + D_x7_2_5*x7_7 + D_x7_7_5*x7_2 - D_x7_8_5*x7_1
    D_c7_3_6 = -D_x7_1_6*x7_8 + D_x7_2_6*x7_7 + D_x7_7_6*x7_2 - D_x7_8_6*x7_1
    D_c7_3_7 = -D_x7_1_7*x7_8 + D_x7_2_7*x7_7 + D_x7_7_7*x7_2 - D_x7_8_7*x7_1
    D_c7_3_8 = -D_x7_1_8*x7_8 + D_x7_2_8*x7_7 + D_x7_7_8*x7_2 - D_x7_8_8*x7_1
    D_c7_4_0 = D_x7_0_0*x7_8 - D_x7_2_0*x7_6 - D_x7_6_0*x7_2 + D_x7_8_0*x7_0
    D_c7_4_1 = D_x7_0_1*x7_8 - D_x7_2_1*x7_6 - D_x7_6_1*x7_2 + D_x7_8_1*x7_0
    D_c7_4_2 = D_x7_0_2*x7_8 - D_x7_2_2*x7_6 - D_x7_6_2*x7_2 + D_x7_8_2*x7_0
    D_c7_4_3 = D_x7_0_3*x7_8 - D_x7_2_3*x7_6 - D_x7_6_3*x7_2 + D_x7_8_3*x7_0
    D_c7_4_4 = D_x7_0_4*x7_8 - D_x7_2_4*x7_6 - D_x7_6_4*x7_2 + D_x7_8_4*x7_0
    D_c7_4_5 = D_x7_0_5*x7_8 - D_x7_2_5*x7_6 - D_x7_6_5*x7_2 + D_x7_8_5*x7_0
    D_c7_4_6 = D_x7_0_6*x7_8 - D_x7_2_6*x7_6 - D_x7_6_6*x7_2 + D_x7_8_6*x7_0
    D_c7_4_7 = D_x7_0_7*x7_8 - D_x7_2_7*x7_6 - D_x7_6_7*x7_2 + D_x7_8_7*x7_0
    D_c7_4_8 = D_x7_0_8*x7_8 - D_x7_2_8*x7_6 - D_x7_6_8*x7_2 + D_x7_8_8*x7_0
    D_c7_5_0 = -D_x7_0_0*x7_7 + D_x7_1_0*x7_6 + D_x7_6_0*x7_1 - D_x7_7_0*x7_0
    D_c7_5_1 = -D_x7_0_1*x7_7 + D_x7_1_1*x7_6 + D_x7_6_1*x7_1 - D_x7_7_1*x7_0
    D_c7_5_2 = -D_x7_0_2*x7_7 + D_x7_1_2*x7_6 + D_x7_6_2*x7_1 - D_x7_7_2*x7_0
    D_c7_5_3 = -D_x7_0_3*x7_7 + D_x7_1_3*x7_6 + D_x7_6_3*x7_1 - D_x7_7_3*x7_0
    D_c7_5_4 = -D_x7_0_4*x7_7 + D_x7_1_4*x7_6 + D_x7_6_4*x7_1 - D_x7_7_4*x7_0
    D_c7_5_5 = -D_x7_0_5*x7_7 + D_x7_1_5*x7_6 + D_x7_6_5*x7_1 - D_x7_7_5*x7_0
    D_c7_5_6 = -D_x7_0_6*x7_7 + D_x7_1_6*x7_6 + D_x7_6_6*x7_1 - D_x7_7_6*x7_0
    D_c7_5_7 = -D_x7_0_7*x7_7 + D_x7_1_7*x7_6 + D_x7_6_7*x7_1 - D_x7_7_7*x7_0
    D_c7_5_8 = -D_x7_0_8*x7_7 + D_x7_1_8*x7_6 + D_x7_6_8*x7_1 - D_x7_7_8*x7_0
    D_c7_6_0 = D_x7_1_0*x7_5 - D_x7_2_0*x7_4 - D_x7_4_0*x7_2 + D_x7_5_0*x7_1
    D_c7_6_1 = D_x7_1_1*x7_5 - D_x7_2_1*x7_4 - D_x7_4_1*x7_2 + D_x7_5_1*x7_1
    D_c7_6_2 = D_x7_1_2*x7_5 - D_x7_2_2*x7_4 - D_x7_4_2*x7_2 + D_x7_5_2*x7_1
    D_c7_6_3 = D_x7_1_3*x7_5 - D_x7_2_3*x7_4 - D_x7_4_3*x7_2 + D_x7_5_3*x7_1
    D_c7_6_4 = D_x7_1_4*x7_5 - D_x7_2_4*x7_4 - D_x7_4_4*x7_2 + D_x7_5_4*x7_1
    D_c7_6_5 = D_x7_1_5*x7_5 - D_x7_2_5*x7_4 - D_x7_4_5*x7_2 + D_x7_5_5*x7_1
    D_c7_6_6 = D_x7_1_6*x7_5 - D_x7_2_6*x7_4 - D_x7_4_6*x7_2 + D_x7_5_6*x7_1
    D_c7_6_7 = D_x7_1_7*x7_5 - D_x7_2_7*x7_4 - D_x7_4_7*x7_2 + D_x7_5_7*x7_1
    D_c7_6_8 = D_x7_1_8*x7_5 - D_x7_2_8*x7_4 - D_x7_4_8*x7_2 + D_x7_5_8*x7_1
    D_c7_7_0 = -D_x7_0_0*x7_5 + D_x7_2_0*x7_3 + D_x7_3_0*x7_2 - D_x7_5_0*x7_0
    D_c7_7_1 = -D_x7_0_1*x7_5 + D_x7_2_1*x7_3 + D_x7_3_1*x7_2 - D_x7_5_1*x7_0
    D_c7_7_2 = -D_x7_0_2*x7_5 + D_x7_2_2*x7_3 + D_x7_3_2*x7_2 - D_x7_5_2*x7_0
    D_c7_7_3 = -D_x7_0_3*x7_5 + D_x7_2_3*x7_3 + D_x7_3_3*x7_2 - D_x7_5_3*x7_0
    D_c7_7_4 = -D_x7_0_4*x7_5 + D_x7_2_4*x7_3 + D_x7_3_4*x7_2 - D_x7_5_4*x7_0
    D_c7_7_5 = -D_x7_0_5*x7_5 + D_x7_2_5*x7_3 + D_x7_3_5*x7_2 - D_x7_5_5*x7_0
    D_c7_7_6 = -D_x7_0_6*x7_5 + D_x7_2_6*x7_3 + D_x7_3_6*x7_2 - D_x7_5_6*x7_0
    D_c7_7_7 = -D_x7_0_7*x7_5 + D_x7_2_7*x7_3 + D_x7_3_7*x7_2 - D_x7_5_7*x7_0
    D_c7_7_8 = -D_x7_0_8*x7_5 + D_x7_2_8*x7_3 + D_x7_3_8*x7_2 - D_x7_5_8*x7_0
    D_c7_8_0 = D_x7_0_0*x7_4 - D_x7_1_0*x7_3 - D_x7_3_0*x7_1 + D_x7_4_0*x7_0
    D_c7_8_1 = D_x7_0_1*x7_4 - D_x7_1_1*x7_3 - D_x7_3_1*x7_1 + D_x7_4_1*x7_0
    D_c7_8_2 = D_x7_0_2*x7_4 - D_x7_1_2*x7_3 - D_x7_3_2*x7_1 + D_x7_4_2*x7_0
    D_c7_8_3 = D_x7_0_3*x7_4 - D_x7_1_3*x7_3 - D_x7_3_3*x7_1 + D_x7_4_3*x7_0
    D_c7_8_4 = D_x7_0_4*x7_4 - D_x7_1_4*x7_3 - D_x7_3_4*x7_1 + D_x7_4_4*x7_0
    D_c7_8_5 = D_x7_0_5*x7_4 - D_x7_1_5*x7_3 - D_x7_3_5*x7_1 + D_x7_4_5*x7_0
    D_c7_8_6 = D_x7_0_6*x7_4 - D_x7_1_6*x7_3 - D_x7_3_6*x7_1 + D_x7_4_6*x7_0
    D_c7_8_7 = D_x7_0_7*x7_4 - D_x7_1_7*x7_3 - D_x7_3_7*x7_1 + D_x7_4_7*x7_0
    D_c7_8_8 = D_x7_0_8*x7_4 - D_x7_1_8*x7_3 - D_x7_3_8*x7_1 + D_x7_4_8*x7_0
    d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2
    zt93 = 1/(2*d7)
    zt94 = 1/(2*d7**2)
    zt95 = c7_0*zt94
    zt96 = c7_1*zt94
    zt97 = c7_2*zt94
    zt98 = c7_3*zt94
    zt99 = c7_4*zt94
    zt100 = c7_5*zt94
    zt101 = c7_6*zt94
    zt102 = c7_7*zt94
    zt103 = c7_8*zt94
    D_d7_0 = D_c7_0_0*x7_0 + D_c7_1_0*x7_1 + D_c7_2_0*x7_2 + D_x7_0_0*c7_0 + D_x7_1_0*c7_1 + D_x7_2_0*c7_2
    D_d7_1 = D_c7_0_1*x7_0 + D_c7_1_1*x7_1 + D_c7_2_1*x7_2 + D_x7_0_1*c7_0 + D_x7_1_1*c7_1 + D_x7_2_1*c7_2
    D_d7_2 = D_c7_0_2*x7_0 + D_c7_1_2*x7_1 + D_c7_2_2*x7_2 + D_x7_0_2*c7_0 + D_x7_1_2*c7_1 + D_x7_2_2*c7_2
    D_d7_3 = D_c7_0_3*x7_0 + D_c7_1_3*x7_1 + D_c7_2_3*x7_2 + D_x7_0_3*c7_0 + D_x7_1_3*c7_1 + D_x7_2_3*c7_2
    D_d7_4 = D_c7_0_4*x7_0 + D_c7_1_4*x7_1 + D_c7_2_4*x7_2 + D_x7_0_4*c7_0 + D_x7_1_4*c7_1 + D_x7_2_4*c7_2
    D_d7_5 = D_c7_0_5*x7_0 + D_c7_1_5*x7_1 + D_c7_2_5*x7_2 + D_x7_0_5*c7_0 + D_x7_1_5*c7_1 + D_x7_2_5*c7_2
    D_d7_6 = D_c7_0_6*x7_0 + D_c7_1_6*x7_1 + D_c7_2_6*x7_2 + D_x7_0_6*c7_0 + D_x7_1_6*c7_1 + D_x7_2_6*c7_2
    D_d7_7 = D_c7_0_7*x7_0 + D_c7_1_7*x7_1 + D_c7_2_7*x7_2 + D_x7_0_7*c7_0 + D_x7_1_7*c7_1 + D_x7_2_7*c7_2
    D_d7_8 = D_c7_0_8*x7_0 + D_c7_1_8*x7_1 + D_c7_2_8*x7_2 + D_x7_0_8*c7_0 + D_x7_1_8*c7_1 + D_x7_2_8*c7_2
    D_x8_0_0 = D_c7_0_0*zt93 - D_d7_0*zt95 + D_x7_0_0/2
    D_x8_0_1 = D_c7_0_1*zt93 - D_d7_1*zt95 + D_x7_0_1/2
    D_x8_0_2 = D_c7_0_2*zt93 - D_d7_2*zt95 + D_x7_0_2/2
    D_x8_0_3 = D_c7_0_3*zt93 - D_d7_3*zt95 + D_x7_0_3/2
    D_x8_0_4 = D_c7_0_4*zt93 - D_d7_4*zt95 + D_x7_0_4/2
    D_x8_0_5 = D_c7_0_5*zt93 - D_d7_5*zt95 + D_x7_0_5/2
    D_x8_0_6 = D_c7_0_6*zt93 - D_d7_6*zt95 + D_x7_0_6/2
    D_x8_0_7 = D_c7_0_7*zt93 - D_d7_7*zt95 + D_x7_0_7/2
    D_x8_0_8 = D_c7_0_8*zt93 - D_d7_8*zt95 + D_x7_0_8/2
    D_x8_1_0 = D_c7_1_0*zt93 - D_d7_0*zt96 + D_x7_1_0/2
    D_x8_1_1 = D_c7_1_1*zt93 - D_d7_1*zt96 + D_x7_1_1/2
    D_x8_1_2 = D_c7_1_2*zt93 - D_d7_2*zt96 + D_x7_1_2/2
    D_x8_1_3 = D_c7_1_3*zt93 - D_d7_3*zt96 + D_x7_1_3/2
    D_x8_1_4 = D_c7_1_4*zt93 - D_d7_4*zt96 + D_x7_1_4/2
    D_x8_1_5 = D_c7_1_5*zt93 - D_d7_5*zt96 + D_x7_1_5/2
    D_x8_1_6 = D_c7_1_6*zt93 - D_d7_6*zt96 + D_x7_1_6/2
    D_x8_1_7 = D_c7_1_7*zt93 - D_d7_7*zt96 + D_x7_1_7/2
    D_x8_1_8 = D_c7_1_8*zt93 - D_d7_8*zt96 + D_x7_1_8/2
    D_x8_2_0 = D_c7_2_0*zt93 - D_d7_0*zt97 + D_x7_2_0/2
    D_x8_2_1 = D_c7_2_1*zt93 - D_d7_1*zt97 + D_x7_2_1/2
    D_x8_2_2 = D_c7_2_2*zt93 - D_d7_2*zt97 + D_x7_2_2/2
    D_x8_2_3 = D_c7_2_3*zt93 - D_d7_3*zt97 + D_x7_2_3/2
    D_x8_2_4 = D_c7_2_4*zt93 - D_d7_4*zt97 + D_x7_2_4/2
    D_x8_2_5 = D_c7_2_5*zt93 - D_d7_5*zt97 + D_x7_2_5/2
    D_x8_2_6 = D_c7_2_6*zt93 - D_d7_6*zt97 + D_x7_2_6/2
    D_x8_2_7 = D_c7_2_7*zt93 - D_d7_7*zt97 + D_x7_2_7/2
    D_x8_2_8 = D_c7_2_8*zt93 - D_d7_8*zt97 + D_x7_2_8/2
    D_x8_3_0 = D_c7_3_0*zt93 - D_d7_0*zt98 + D_x7_3_0/2
    D_x8_3_1 = D_c7_3_1*zt93 - D_d7_1*zt98 + D_x7_3_1/2
    D_x8_3_2 = D_c7_3_2*zt93 - D_d7_2*zt98 + D_x7_3_2/2
    D_x8_3_3 = D_c7_3_3*zt93 - D_d7_3*zt98 + D_x7_3_3/2
    D_x8_3_4 = D_c7_3_4*zt93 - D_d7_4*zt98 + D_x7_3_4/2
    D_x8_3_5 = D_c7_3_5*zt93 - D_d7_5*zt98 + D_x7_3_5/2
    D_x8_3_6 = D_c7_3_6*zt93 - D_d7_6*zt98 + D_x7_3_6/2
    D_x8_3_7 = D_c7_3_7*zt93 - D_d7_7*zt98 + D_x7_3_7/2
    D_x8_3_8 = D_c7_3_8*zt93 - D_d7_8*zt98 + D_x7_3_8/2
    D_x8_4_0 = D_c7_4_0*zt93 - D_d7_0*zt99 + D_x7_4_0/2
    D_x8_4_1 = D_c7_4_1*zt93 - D_d7_1*zt99 + D_x7_4_1/2
    D_x8_4_2 = D_c7_4_2*zt93 - D_d7_2*zt99 + D_x7_4_2/2
    D_x8_4_3 = D_c7_4_3*zt93 - D_d7_3*zt99 + D_x7_4_3/2
    D_x8_4_4 = D_c7_4_4*zt93 - D_d7_4*zt99 + D_x7_4_4/2
    D_x8_4_5 = D_c7_4_5*zt93 - D_d7_5*zt99 + D_x7_4_5/2
    D_x8_4_6 = D_c7_4_6*zt93 - D_d7_6*zt99 + D_x7_4_6/2
    D_x8_4_7 = D_c7_4_7*zt93 - D_d7_7*zt99 + D_x7_4_7/2
    D_x8_4_8 = D_c7_4_8*zt93 - D_d7_8*zt99 + D_x7_4_8/2
    D_x8_5_0 = D_c7_5_0*zt93 - D_d7_0*zt100 + D_x7_5_0/2
    D_x8_5_1 = D_c7_5_1*zt93 - D_d7_1*zt100 + D_x7_5_1/2
    D_x8_5_2 = D_c7_5_2*zt93 - D_d7_2*zt100 + D_x7_5_2/2
    D_x8_5_3 = D_c7_5_3*zt93 - D_d7_3*zt100 + D_x7_5_3/2
    D_x8_5_4 = D_c7_5_4*zt93 - D_d7_4*zt100 + D_x7_5_4/2
    D_x8_5_5 = D_c7_5_5*zt93 - D_d7_5*zt100 + D_x7_5_5/2
    D_x8_5_6 = D_c7_5_6*zt93 - D_d7_6*zt100 + D_x7_5_6/2
    D_x8_5_7 = D_c7_5_7*zt93 - D_d7_7*zt100 + D_x7_5_7/2
    D_x8_5_8 = D_c7_5_8*zt93 - D_d7_8*zt100 + D_x7_5_8/2
    D_x8_6_0 = D_c7_6_0*zt93 - D_d7_0*zt101 + D_x7_6_0/2
    D_x8_6_1 = D_c7_6_1*zt93 - D_d7_1*zt101 + D_x7_6_1/2
    D_x8_6_2 = D_c7_6_2*zt93 - D_d7_2*zt101 + D_x7_6_2/2
    D_x8_6_3 = D_c7_6_3*zt93 - D_d7_3*zt101 + D_x7_6_3/2
    D_x8_6_4 = D_c7_6_4*zt93 - D_d7_4*zt101 + D_x7_6_4/2
    D_x8_6_5 = D_c7_6_5*zt93 - D_d7_5*zt101 + D_x7_6_5/2
    D_x8_6_6 = D_c7_6_6*zt93 - D_d7_6*zt101 + D_x7_6_6/2
    D_x8_6_7 = D_c7_6_7*zt93 - D_d7_7*zt101 + D_x7_6_7/2
    D_x8_6_8 = D_c7_6_8*zt93 - D_d7_8*zt101 + D_x7_6_8/2
    D_x8_7_0 = D_c7_7_0*zt93 - D_d7_0*zt102 + D_x7_7_0/2
    D_x8_7_1 = D_c7_7_1*zt93 - D_d7_1*zt102 + D_x7_7_1/2
    D_x8_7_2 = D_c7_7_2*zt93 - D_d7_2*zt102 + D_x7_7_2/2
    D_x8_7_3 = D_c7_7_3*zt93 - D_d7_3*zt102 + D_x7_7_3/2
    D_x8_7_4 = D_c7_7_4*zt93 - D_d7_4*zt102 + D_x7_7_4/2
    D_x8_7_5 = D_c7_7_5*zt93 - D_d7_5*zt102 + D_x7_7_5/2
    D_x8_7_6 = D_c7_7_6*zt93 - D_d7_6*zt102 + D_x7_7_6/2
    D_x8_7_7 = D_c7_7_7*zt93 - D_d7_7*zt102 + D_x7_7_7/2
    D_x8_7_8 = D_c7_7_8*zt93 - D_d7_8*zt102 + D_x7_7_8/2
    D_x8_8_0 = D_c7_8_0*zt93 - D_d7_0*zt103 + D_x7_8_0/2
    D_x8_8_1 = D_c7_8_1*zt93 - D_d7_1*zt103 + D_x7_8_1/2
    D_x8_8_2 = D_c7_8_2*zt93 - D_d7_2*zt103 + D_x7_8_2/2
    D_x8_8_3 = D_c7_8_3*zt93 - D_d7_3*zt103 + D_x7_8_3/2
    D_x8_8_4 = D_c7_8_4*zt93 - D_d7_4*zt103 + D_x7_8_4/2
    D_x8_8_5 = D_c7_8_5*zt93 - D_d7_5*zt103 + D_x7_8_5/2
    D_x8_8_6 = D_c7_8_6*zt93 - D_d7_6*zt103 + D_x7_8_6/2
    D_x8_8_7 = D_c7_8_7*zt93 - D_d7_7*zt103 + D_x7_8_7/2
    D_x8_8_8 = D_c7_8_8*zt93 - D_d7_8*zt103 + D_x7_8_8/2
    return (D_x8_0_0, D_x8_0_1, D_x8_0_2, D_x8_0_3, D_x8_0_4, D_x8_0_5, D_x8_0_6, D_x8_0_7, D_x8_0_8, D_x8_1_0, D_x8_1_1, D_x8_1_2, D_x8_1_3, D_x8_1_4, D_x8_1_5, D_x8_1_6, D_x8_1_7, D_x8_1_8, D_x8_2_0, D_x8_2_1, D_x8_2_2, D_x8_2_3, D_x8_2_4, D_x8_2_5, D_x8_2_6, D_x8_2_7, D_x8_2_8, D_x8_3_0, D_x8_3_1, D_x8_3_2, D_x8_3_3, D_x8_3_4, D_x8_3_5, D_x8_3_6, D_x8_3_7, D_x8_3_8, D_x8_4_0, D_x8_4_1, D_x8_4_2, D_x8_4_3, D_x8_4_4, D_x8_4_5, D_x8_4_6, D_x8_4_7, D_x8_4_8, D_x8_5_0, D_x8_5_1, D_x8_5_2, D_x8_5_3, D_x8_5_4, D_x8_5_5, D_x8_5_6, D_x8_5_7, D_x8_5_8, D_x8_6_0, D_x8_6_1, D_x8_6_2, D_x8_6_3, D_x8_6_4, D_x8_6_5, D_x8_6_6, D_x8_6_7, D_x8_6_8, D_x8_7_0, D_x8_7_1, D_x8_7_2, D_x8_7_3, D_x8_7_4, D_x8_7_5, D_x8_7_6, D_x8_7_7, D_x8_7_8, D_x8_8_0, D_x8_8_1, D_x8_8_2, D_x8_8_3, D_x8_8_4, D_x8_8_5, D_x8_8_6, D_x8_8_7, D_x8_8_8)


def dcm_orthonormalize_jacobian(R):
    """Jacobian of dcm_orthonormalize with respect to R: J[i, j] = d out_i / d R_j, rows = Q (9) flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from dcm_orthonormalize's steps (same branches; Taylor arms with their own derived series).

    Convention: active rotation, R = C_b^n (v_n = R v_b), row-major.
    Domain: all finite R with det R > 0.  Seed equation: -.

    Args:
        R: 3x3 matrix, row-major semantics, matrix near a rotation, row-major, det R > 0.

    Returns:
        J: 9x9 matrix, row-major semantics, d(Q) / dR, row-major (9 outputs x 9 inputs).
    """
    return _run("dcm_orthonormalize_jacobian", (R,))


# ---------------------------------------------------------------- quat_to_dcm_tangent_jacobian
def _quat_to_dcm_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_dcm_tangent_jacobian: row-major input entries -> row-major outputs."""
    Y0, Y1, Y2, Y3, Y4, Y5, Y6, Y7, Y8 = _quat_to_dcm(q0, q1, q2, q3)
    return (0, -Y2, Y1, Y2, 0, -Y0, -Y1, Y0, 0, 0, -Y5, Y4, Y5, 0, -Y3, -Y4, Y3, 0, 0, -Y8, Y7, Y8, 0, -Y6, -Y7, Y6, 0)


def quat_to_dcm_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_dcm: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_dcm(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = R (9) flattened row-major. Evaluated from quat_to_dcm's outputs (a linear combination found and proven equal to J_q E on |q| = 1).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 31, 36 (corrected: entry (2,3) is 2(q2 q3 - q0 q1)).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 9x3 matrix, row-major semantics, d(R) / d dtheta, row-major (9 outputs x 3).
    """
    return _run("quat_to_dcm_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_rotate_tangent_jacobian_q
def _quat_rotate_tangent_jacobian_q(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_rotate_tangent_jacobian_q: row-major input entries -> row-major outputs."""
    Y0, Y1, Y2, Y3, Y4, Y5, Y6, Y7, Y8 = _quat_to_dcm(q0, q1, q2, q3)
    return (-Y1*v2 + Y2*v1, Y0*v2 - Y2*v0, -Y0*v1 + Y1*v0, -Y4*v2 + Y5*v1, Y3*v2 - Y5*v0, -Y3*v1 + Y4*v0, -Y7*v2 + Y8*v1, Y6*v2 - Y8*v0, -Y6*v1 + Y7*v0)


def quat_rotate_tangent_jacobian_q(q, v):
    """Tangent (attitude-error) Jacobian of quat_rotate: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_to_dcm's outputs (a linear combination found and proven equal to J_q E on |q| = 1).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: |q| = 1.  Seed equation: 33.

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_rotate_tangent_jacobian_q", (q, v,))


# ---------------------------------------------------------------- quat_to_rotvec_tangent_jacobian
def _quat_to_rotvec_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_rotvec_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_rotvec_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_rotvec_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_rotvec: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_rotvec(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = phi (3) flattened row-major. Evaluated as quat_to_rotvec_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat).

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 29, 30 (inverted).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(phi) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_rotvec_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_xyz_tangent_jacobian
def _quat_to_euler_xyz_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyz_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_xyz_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_xyz_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_xyz: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_xyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_xyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_xyz_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_xzy_tangent_jacobian
def _quat_to_euler_xzy_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzy_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_xzy_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_xzy_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_xzy: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_xzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_xzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_xzy_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_yxz_tangent_jacobian
def _quat_to_euler_yxz_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxz_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_yxz_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_yxz_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_yxz: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_yxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_yxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_yxz_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_yzx_tangent_jacobian
def _quat_to_euler_yzx_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzx_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_yzx_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_yzx_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_yzx: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_yzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_yzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_yzx_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_zxy_tangent_jacobian
def _quat_to_euler_zxy_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxy_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_zxy_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_zxy_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_zxy: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_zxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_zxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_zxy_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_zyx_tangent_jacobian
def _quat_to_euler_zyx_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyx_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_zyx_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_zyx_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_zyx: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_zyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_zyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (generalised).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_zyx_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_xyx_tangent_jacobian
def _quat_to_euler_xyx_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xyx_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_xyx_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_xyx_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_xyx: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_xyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_xyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_xyx_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_xzx_tangent_jacobian
def _quat_to_euler_xzx_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_xzx_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_xzx_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_xzx_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_xzx: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_xzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_xzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_xzx_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_yxy_tangent_jacobian
def _quat_to_euler_yxy_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yxy_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_yxy_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_yxy_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_yxy: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_yxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_yxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_yxy_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_yzy_tangent_jacobian
def _quat_to_euler_yzy_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_yzy_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_yzy_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_yzy_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_yzy: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_yzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_yzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_yzy_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_zxz_tangent_jacobian
def _quat_to_euler_zxz_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zxz_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_zxz_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_zxz_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_zxz: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_zxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_zxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_zxz_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_euler_zyz_tangent_jacobian
def _quat_to_euler_zyz_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_euler_zyz_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_euler_zyz_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_euler_zyz_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_euler_zyz: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_euler_zyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = angles (3) flattened row-major. Evaluated as quat_to_euler_zyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: - (IV).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(angles) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_euler_zyz_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_to_rpy_tangent_jacobian
def _quat_to_rpy_tangent_jacobian(q0, q1, q2, q3):
    """Scalar body of quat_to_rpy_tangent_jacobian: row-major input entries -> row-major outputs."""
    Ja0, Ja1, Ja2, Ja3, Ja4, Ja5, Ja6, Ja7, Ja8, Ja9, Ja10, Ja11 = _quat_to_rpy_jacobian(q0, q1, q2, q3)
    zt0 = q1/2
    zt1 = q2/2
    zt2 = q3/2
    zt3 = q0/2
    return (-Ja0*zt0 + Ja1*q0/2 + Ja2*q3/2 - Ja3*zt1, -Ja0*zt1 - Ja1*zt2 + Ja2*q0/2 + Ja3*q1/2, -Ja0*zt2 + Ja1*q2/2 - Ja2*zt0 + Ja3*q0/2, -Ja4*zt0 + Ja5*q0/2 + Ja6*q3/2 - Ja7*zt1, -Ja4*zt1 - Ja5*zt2 + Ja6*q0/2 + Ja7*q1/2, -Ja4*zt2 + Ja5*q2/2 - Ja6*zt0 + Ja7*q0/2, Ja10*zt2 - Ja11*zt1 - Ja8*zt0 + Ja9*zt3, Ja10*zt3 + Ja11*zt0 - Ja8*zt1 - Ja9*zt2, -Ja10*zt0 + Ja11*q0/2 - Ja8*zt2 + Ja9*q2/2)


def quat_to_rpy_tangent_jacobian(q):
    """Tangent (attitude-error) Jacobian of quat_to_rpy: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_to_rpy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = rpy (3) flattened row-major. Evaluated as quat_to_rpy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal lock.

    Convention: Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n.
    Domain: q != 0 (any finite scale).  Seed equation: 34 (corrected: atan2).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].

    Returns:
        J: 3x3 matrix, row-major semantics, d(rpy) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_to_rpy_tangent_jacobian", (q,))


# ---------------------------------------------------------------- quat_inverse_rotate_tangent_jacobian_q
def _quat_inverse_rotate_tangent_jacobian_q(q0, q1, q2, q3, v0, v1, v2):
    """Scalar body of quat_inverse_rotate_tangent_jacobian_q: row-major input entries -> row-major outputs."""
    Y0, Y1, Y2 = _quat_inverse_rotate(q0, q1, q2, q3, v0, v1, v2)
    return (0, -Y2, Y1, Y2, 0, -Y0, -Y1, Y0, 0)


def quat_inverse_rotate_tangent_jacobian_q(q, v):
    """Tangent (attitude-error) Jacobian of quat_inverse_rotate: J[i, j] = d out_i / d dtheta_j at dtheta = 0 of quat_inverse_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_inverse_rotate's outputs (a linear combination found and proven equal to J_q E on |q| = 1).

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: |q| = 1.  Seed equation: 33 (inverse).

    Args:
        q: 4x1 column vector, unit quaternion [w, x, y, z].
        v: 3x1 column vector, vector.

    Returns:
        J: 3x3 matrix, row-major semantics, d(v_rot) / d dtheta, row-major (3 outputs x 3).
    """
    return _run("quat_inverse_rotate_tangent_jacobian_q", (q, v,))


_SPECS = {  # name -> (scalar body, ((input, shape), ...), ((output, shape), ...))
    "skew": (_skew, (("v", (3, 1)),), (("S", (3, 3)),)),
    "rodrigues_rotate": (_rodrigues_rotate, (("k", (3, 1)), ("theta", (1, 1)), ("v", (3, 1)),), (("v_rot", (3, 1)),)),
    "axis_angle_to_dcm": (_axis_angle_to_dcm, (("k", (3, 1)), ("theta", (1, 1)),), (("R", (3, 3)),)),
    "axis_angle_to_quat": (_axis_angle_to_quat, (("k", (3, 1)), ("theta", (1, 1)),), (("q", (4, 1)),)),
    "quat_to_dcm": (_quat_to_dcm, (("q", (4, 1)),), (("R", (3, 3)),)),
    "quat_multiply": (_quat_multiply, (("p", (4, 1)), ("q", (4, 1)),), (("r", (4, 1)),)),
    "quat_conjugate": (_quat_conjugate, (("q", (4, 1)),), (("qc", (4, 1)),)),
    "quat_normalize": (_quat_normalize, (("q", (4, 1)),), (("qn", (4, 1)),)),
    "quat_rotate": (_quat_rotate, (("q", (4, 1)), ("v", (3, 1)),), (("v_rot", (3, 1)),)),
    "dcm_to_quat": (_dcm_to_quat, (("R", (3, 3)),), (("q", (4, 1)),)),
    "rotvec_to_quat": (_rotvec_to_quat, (("phi", (3, 1)),), (("q", (4, 1)),)),
    "rotvec_to_dcm": (_rotvec_to_dcm, (("phi", (3, 1)),), (("R", (3, 3)),)),
    "rotvec_to_dcm_small": (_rotvec_to_dcm_small, (("phi", (3, 1)),), (("R", (3, 3)),)),
    "quat_to_rotvec": (_quat_to_rotvec, (("q", (4, 1)),), (("phi", (3, 1)),)),
    "dcm_to_rotvec": (_dcm_to_rotvec, (("R", (3, 3)),), (("phi", (3, 1)),)),
    "euler_xyz_to_dcm": (_euler_xyz_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_xyz_to_quat": (_euler_xyz_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_xyz": (_quat_to_euler_xyz, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_xyz": (_dcm_to_euler_xyz, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_xzy_to_dcm": (_euler_xzy_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_xzy_to_quat": (_euler_xzy_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_xzy": (_quat_to_euler_xzy, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_xzy": (_dcm_to_euler_xzy, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_yxz_to_dcm": (_euler_yxz_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_yxz_to_quat": (_euler_yxz_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_yxz": (_quat_to_euler_yxz, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_yxz": (_dcm_to_euler_yxz, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_yzx_to_dcm": (_euler_yzx_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_yzx_to_quat": (_euler_yzx_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_yzx": (_quat_to_euler_yzx, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_yzx": (_dcm_to_euler_yzx, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_zxy_to_dcm": (_euler_zxy_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_zxy_to_quat": (_euler_zxy_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_zxy": (_quat_to_euler_zxy, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_zxy": (_dcm_to_euler_zxy, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_zyx_to_dcm": (_euler_zyx_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_zyx_to_quat": (_euler_zyx_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_zyx": (_quat_to_euler_zyx, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_zyx": (_dcm_to_euler_zyx, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_xyx_to_dcm": (_euler_xyx_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_xyx_to_quat": (_euler_xyx_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_xyx": (_quat_to_euler_xyx, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_xyx": (_dcm_to_euler_xyx, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_xzx_to_dcm": (_euler_xzx_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_xzx_to_quat": (_euler_xzx_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_xzx": (_quat_to_euler_xzx, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_xzx": (_dcm_to_euler_xzx, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_yxy_to_dcm": (_euler_yxy_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_yxy_to_quat": (_euler_yxy_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_yxy": (_quat_to_euler_yxy, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_yxy": (_dcm_to_euler_yxy, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_yzy_to_dcm": (_euler_yzy_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_yzy_to_quat": (_euler_yzy_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_yzy": (_quat_to_euler_yzy, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_yzy": (_dcm_to_euler_yzy, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_zxz_to_dcm": (_euler_zxz_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_zxz_to_quat": (_euler_zxz_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_zxz": (_quat_to_euler_zxz, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_zxz": (_dcm_to_euler_zxz, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "euler_zyz_to_dcm": (_euler_zyz_to_dcm, (("angles", (3, 1)),), (("R", (3, 3)),)),
    "euler_zyz_to_quat": (_euler_zyz_to_quat, (("angles", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_euler_zyz": (_quat_to_euler_zyz, (("q", (4, 1)),), (("angles", (3, 1)),)),
    "dcm_to_euler_zyz": (_dcm_to_euler_zyz, (("R", (3, 3)),), (("angles", (3, 1)),)),
    "rpy_to_dcm": (_rpy_to_dcm, (("rpy", (3, 1)),), (("R", (3, 3)),)),
    "rpy_to_quat": (_rpy_to_quat, (("rpy", (3, 1)),), (("q", (4, 1)),)),
    "quat_to_rpy": (_quat_to_rpy, (("q", (4, 1)),), (("rpy", (3, 1)),)),
    "dcm_to_rpy": (_dcm_to_rpy, (("R", (3, 3)),), (("rpy", (3, 1)),)),
    "att_to_dcm": (_att_to_dcm, (("att", (3, 1)),), (("R", (3, 3)),)),
    "dcm_to_att": (_dcm_to_att, (("R", (3, 3)),), (("att", (3, 1)),)),
    "quat_derivative": (_quat_derivative, (("q", (4, 1)), ("omega", (3, 1)),), (("qdot", (4, 1)),)),
    "dcm_derivative": (_dcm_derivative, (("R", (3, 3)), ("omega", (3, 1)),), (("Rdot", (3, 3)),)),
    "quat_integrate": (_quat_integrate, (("q", (4, 1)), ("omega", (3, 1)), ("dt", (1, 1)),), (("q_next", (4, 1)),)),
    "dcm_integrate": (_dcm_integrate, (("R", (3, 3)), ("omega", (3, 1)), ("dt", (1, 1)),), (("R_next", (3, 3)),)),
    "euler_xyz_rates_to_omega": (_euler_xyz_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_xyz_rates": (_omega_to_euler_xyz_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_xzy_rates_to_omega": (_euler_xzy_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_xzy_rates": (_omega_to_euler_xzy_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_yxz_rates_to_omega": (_euler_yxz_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_yxz_rates": (_omega_to_euler_yxz_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_yzx_rates_to_omega": (_euler_yzx_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_yzx_rates": (_omega_to_euler_yzx_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_zxy_rates_to_omega": (_euler_zxy_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_zxy_rates": (_omega_to_euler_zxy_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_zyx_rates_to_omega": (_euler_zyx_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_zyx_rates": (_omega_to_euler_zyx_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_xyx_rates_to_omega": (_euler_xyx_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_xyx_rates": (_omega_to_euler_xyx_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_xzx_rates_to_omega": (_euler_xzx_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_xzx_rates": (_omega_to_euler_xzx_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_yxy_rates_to_omega": (_euler_yxy_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_yxy_rates": (_omega_to_euler_yxy_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_yzy_rates_to_omega": (_euler_yzy_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_yzy_rates": (_omega_to_euler_yzy_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_zxz_rates_to_omega": (_euler_zxz_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_zxz_rates": (_omega_to_euler_zxz_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "euler_zyz_rates_to_omega": (_euler_zyz_rates_to_omega, (("angles", (3, 1)), ("rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_euler_zyz_rates": (_omega_to_euler_zyz_rates, (("angles", (3, 1)), ("omega", (3, 1)),), (("rates", (3, 1)),)),
    "rpy_rates_to_omega": (_rpy_rates_to_omega, (("rpy", (3, 1)), ("rpy_rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_rpy_rates": (_omega_to_rpy_rates, (("rpy", (3, 1)), ("omega", (3, 1)),), (("rpy_rates", (3, 1)),)),
    "att_rates_to_omega": (_att_rates_to_omega, (("att", (3, 1)), ("att_rates", (3, 1)),), (("omega", (3, 1)),)),
    "omega_to_att_rates": (_omega_to_att_rates, (("att", (3, 1)), ("omega", (3, 1)),), (("att_rates", (3, 1)),)),
    "rotvec_derivative": (_rotvec_derivative, (("phi", (3, 1)), ("omega", (3, 1)),), (("phi_dot", (3, 1)),)),
    "coning_rotvec_n1": (_coning_rotvec_n1, (("dtheta", (1, 3)),), (("phi", (3, 1)),)),
    "coning_rotvec_n2": (_coning_rotvec_n2, (("dtheta", (2, 3)),), (("phi", (3, 1)),)),
    "coning_rotvec_n3": (_coning_rotvec_n3, (("dtheta", (3, 3)),), (("phi", (3, 1)),)),
    "coning_rotvec_n4": (_coning_rotvec_n4, (("dtheta", (4, 3)),), (("phi", (3, 1)),)),
    "coning_rotvec_n5": (_coning_rotvec_n5, (("dtheta", (5, 3)),), (("phi", (3, 1)),)),
    "coning_rotvec_n6": (_coning_rotvec_n6, (("dtheta", (6, 3)),), (("phi", (3, 1)),)),
    "so3_right_jacobian": (_so3_right_jacobian, (("phi", (3, 1)),), (("Jr", (3, 3)),)),
    "so3_left_jacobian": (_so3_left_jacobian, (("phi", (3, 1)),), (("Jl", (3, 3)),)),
    "so3_right_jacobian_inv": (_so3_right_jacobian_inv, (("phi", (3, 1)),), (("Jr_inv", (3, 3)),)),
    "so3_left_jacobian_inv": (_so3_left_jacobian_inv, (("phi", (3, 1)),), (("Jl_inv", (3, 3)),)),
    "quat_boxplus": (_quat_boxplus, (("q", (4, 1)), ("dtheta", (3, 1)),), (("qp", (4, 1)),)),
    "quat_boxminus": (_quat_boxminus, (("q1", (4, 1)), ("q0", (4, 1)),), (("dtheta", (3, 1)),)),
    "dcm_boxplus": (_dcm_boxplus, (("R", (3, 3)), ("dtheta", (3, 1)),), (("Rp", (3, 3)),)),
    "dcm_boxminus": (_dcm_boxminus, (("R1", (3, 3)), ("R0", (3, 3)),), (("dtheta", (3, 1)),)),
    "quat_boxminus_jacobian_q1": (_quat_boxminus_jacobian_q1, (("q1", (4, 1)), ("q0", (4, 1)),), (("J", (3, 3)),)),
    "quat_boxminus_jacobian_q0": (_quat_boxminus_jacobian_q0, (("q1", (4, 1)), ("q0", (4, 1)),), (("J", (3, 3)),)),
    "quat_inverse_rotate": (_quat_inverse_rotate, (("q", (4, 1)), ("v", (3, 1)),), (("v_rot", (3, 1)),)),
    "quat_angle": (_quat_angle, (("q0", (4, 1)), ("q1", (4, 1)),), (("angle", (1, 1)),)),
    "dcm_angle": (_dcm_angle, (("R0", (3, 3)), ("R1", (3, 3)),), (("angle", (1, 1)),)),
    "quat_slerp": (_quat_slerp, (("q0", (4, 1)), ("q1", (4, 1)), ("t", (1, 1)),), (("q", (4, 1)),)),
    "quat_from_two_vectors": (_quat_from_two_vectors, (("a", (3, 1)), ("b", (3, 1)),), (("q", (4, 1)),)),
    "dcm_orthonormalize": (_dcm_orthonormalize, (("R", (3, 3)),), (("Q", (3, 3)),)),
    "skew_jacobian": (_skew_jacobian, (("v", (3, 1)),), (("J", (9, 3)),)),
    "rodrigues_rotate_jacobian_k": (_rodrigues_rotate_jacobian_k, (("k", (3, 1)), ("theta", (1, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
    "rodrigues_rotate_jacobian_theta": (_rodrigues_rotate_jacobian_theta, (("k", (3, 1)), ("theta", (1, 1)), ("v", (3, 1)),), (("J", (3, 1)),)),
    "rodrigues_rotate_jacobian_v": (_rodrigues_rotate_jacobian_v, (("k", (3, 1)), ("theta", (1, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
    "axis_angle_to_dcm_jacobian_k": (_axis_angle_to_dcm_jacobian_k, (("k", (3, 1)), ("theta", (1, 1)),), (("J", (9, 3)),)),
    "axis_angle_to_dcm_jacobian_theta": (_axis_angle_to_dcm_jacobian_theta, (("k", (3, 1)), ("theta", (1, 1)),), (("J", (9, 1)),)),
    "axis_angle_to_quat_jacobian_k": (_axis_angle_to_quat_jacobian_k, (("k", (3, 1)), ("theta", (1, 1)),), (("J", (4, 3)),)),
    "axis_angle_to_quat_jacobian_theta": (_axis_angle_to_quat_jacobian_theta, (("k", (3, 1)), ("theta", (1, 1)),), (("J", (4, 1)),)),
    "quat_to_dcm_jacobian": (_quat_to_dcm_jacobian, (("q", (4, 1)),), (("J", (9, 4)),)),
    "quat_multiply_jacobian_p": (_quat_multiply_jacobian_p, (("p", (4, 1)), ("q", (4, 1)),), (("J", (4, 4)),)),
    "quat_multiply_jacobian_q": (_quat_multiply_jacobian_q, (("p", (4, 1)), ("q", (4, 1)),), (("J", (4, 4)),)),
    "quat_conjugate_jacobian": (_quat_conjugate_jacobian, (("q", (4, 1)),), (("J", (4, 4)),)),
    "quat_normalize_jacobian": (_quat_normalize_jacobian, (("q", (4, 1)),), (("J", (4, 4)),)),
    "quat_rotate_jacobian_q": (_quat_rotate_jacobian_q, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 4)),)),
    "quat_rotate_jacobian_v": (_quat_rotate_jacobian_v, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
    "dcm_to_quat_jacobian": (_dcm_to_quat_jacobian, (("R", (3, 3)),), (("J", (4, 9)),)),
    "rotvec_to_quat_jacobian": (_rotvec_to_quat_jacobian, (("phi", (3, 1)),), (("J", (4, 3)),)),
    "rotvec_to_dcm_jacobian": (_rotvec_to_dcm_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "rotvec_to_dcm_small_jacobian": (_rotvec_to_dcm_small_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "quat_to_rotvec_jacobian": (_quat_to_rotvec_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_rotvec_jacobian": (_dcm_to_rotvec_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_xyz_to_dcm_jacobian": (_euler_xyz_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_xyz_to_quat_jacobian": (_euler_xyz_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_xyz_jacobian": (_quat_to_euler_xyz_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_xyz_jacobian": (_dcm_to_euler_xyz_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_xzy_to_dcm_jacobian": (_euler_xzy_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_xzy_to_quat_jacobian": (_euler_xzy_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_xzy_jacobian": (_quat_to_euler_xzy_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_xzy_jacobian": (_dcm_to_euler_xzy_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_yxz_to_dcm_jacobian": (_euler_yxz_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_yxz_to_quat_jacobian": (_euler_yxz_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_yxz_jacobian": (_quat_to_euler_yxz_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_yxz_jacobian": (_dcm_to_euler_yxz_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_yzx_to_dcm_jacobian": (_euler_yzx_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_yzx_to_quat_jacobian": (_euler_yzx_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_yzx_jacobian": (_quat_to_euler_yzx_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_yzx_jacobian": (_dcm_to_euler_yzx_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_zxy_to_dcm_jacobian": (_euler_zxy_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_zxy_to_quat_jacobian": (_euler_zxy_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_zxy_jacobian": (_quat_to_euler_zxy_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_zxy_jacobian": (_dcm_to_euler_zxy_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_zyx_to_dcm_jacobian": (_euler_zyx_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_zyx_to_quat_jacobian": (_euler_zyx_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_zyx_jacobian": (_quat_to_euler_zyx_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_zyx_jacobian": (_dcm_to_euler_zyx_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_xyx_to_dcm_jacobian": (_euler_xyx_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_xyx_to_quat_jacobian": (_euler_xyx_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_xyx_jacobian": (_quat_to_euler_xyx_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_xyx_jacobian": (_dcm_to_euler_xyx_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_xzx_to_dcm_jacobian": (_euler_xzx_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_xzx_to_quat_jacobian": (_euler_xzx_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_xzx_jacobian": (_quat_to_euler_xzx_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_xzx_jacobian": (_dcm_to_euler_xzx_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_yxy_to_dcm_jacobian": (_euler_yxy_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_yxy_to_quat_jacobian": (_euler_yxy_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_yxy_jacobian": (_quat_to_euler_yxy_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_yxy_jacobian": (_dcm_to_euler_yxy_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_yzy_to_dcm_jacobian": (_euler_yzy_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_yzy_to_quat_jacobian": (_euler_yzy_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_yzy_jacobian": (_quat_to_euler_yzy_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_yzy_jacobian": (_dcm_to_euler_yzy_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_zxz_to_dcm_jacobian": (_euler_zxz_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_zxz_to_quat_jacobian": (_euler_zxz_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_zxz_jacobian": (_quat_to_euler_zxz_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_zxz_jacobian": (_dcm_to_euler_zxz_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "euler_zyz_to_dcm_jacobian": (_euler_zyz_to_dcm_jacobian, (("angles", (3, 1)),), (("J", (9, 3)),)),
    "euler_zyz_to_quat_jacobian": (_euler_zyz_to_quat_jacobian, (("angles", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_euler_zyz_jacobian": (_quat_to_euler_zyz_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_euler_zyz_jacobian": (_dcm_to_euler_zyz_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "rpy_to_dcm_jacobian": (_rpy_to_dcm_jacobian, (("rpy", (3, 1)),), (("J", (9, 3)),)),
    "rpy_to_quat_jacobian": (_rpy_to_quat_jacobian, (("rpy", (3, 1)),), (("J", (4, 3)),)),
    "quat_to_rpy_jacobian": (_quat_to_rpy_jacobian, (("q", (4, 1)),), (("J", (3, 4)),)),
    "dcm_to_rpy_jacobian": (_dcm_to_rpy_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "att_to_dcm_jacobian": (_att_to_dcm_jacobian, (("att", (3, 1)),), (("J", (9, 3)),)),
    "dcm_to_att_jacobian": (_dcm_to_att_jacobian, (("R", (3, 3)),), (("J", (3, 9)),)),
    "quat_derivative_jacobian_q": (_quat_derivative_jacobian_q, (("q", (4, 1)), ("omega", (3, 1)),), (("J", (4, 4)),)),
    "quat_derivative_jacobian_omega": (_quat_derivative_jacobian_omega, (("q", (4, 1)), ("omega", (3, 1)),), (("J", (4, 3)),)),
    "dcm_derivative_jacobian_R": (_dcm_derivative_jacobian_R, (("R", (3, 3)), ("omega", (3, 1)),), (("J", (9, 9)),)),
    "dcm_derivative_jacobian_omega": (_dcm_derivative_jacobian_omega, (("R", (3, 3)), ("omega", (3, 1)),), (("J", (9, 3)),)),
    "quat_integrate_jacobian_q": (_quat_integrate_jacobian_q, (("q", (4, 1)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (4, 4)),)),
    "quat_integrate_jacobian_omega": (_quat_integrate_jacobian_omega, (("q", (4, 1)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (4, 3)),)),
    "quat_integrate_jacobian_dt": (_quat_integrate_jacobian_dt, (("q", (4, 1)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (4, 1)),)),
    "dcm_integrate_jacobian_R": (_dcm_integrate_jacobian_R, (("R", (3, 3)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (9, 9)),)),
    "dcm_integrate_jacobian_omega": (_dcm_integrate_jacobian_omega, (("R", (3, 3)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (9, 3)),)),
    "dcm_integrate_jacobian_dt": (_dcm_integrate_jacobian_dt, (("R", (3, 3)), ("omega", (3, 1)), ("dt", (1, 1)),), (("J", (9, 1)),)),
    "euler_xyz_rates_to_omega_jacobian_angles": (_euler_xyz_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_xyz_rates_to_omega_jacobian_rates": (_euler_xyz_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xyz_rates_jacobian_angles": (_omega_to_euler_xyz_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xyz_rates_jacobian_omega": (_omega_to_euler_xyz_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_xzy_rates_to_omega_jacobian_angles": (_euler_xzy_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_xzy_rates_to_omega_jacobian_rates": (_euler_xzy_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xzy_rates_jacobian_angles": (_omega_to_euler_xzy_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xzy_rates_jacobian_omega": (_omega_to_euler_xzy_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_yxz_rates_to_omega_jacobian_angles": (_euler_yxz_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_yxz_rates_to_omega_jacobian_rates": (_euler_yxz_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yxz_rates_jacobian_angles": (_omega_to_euler_yxz_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yxz_rates_jacobian_omega": (_omega_to_euler_yxz_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_yzx_rates_to_omega_jacobian_angles": (_euler_yzx_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_yzx_rates_to_omega_jacobian_rates": (_euler_yzx_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yzx_rates_jacobian_angles": (_omega_to_euler_yzx_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yzx_rates_jacobian_omega": (_omega_to_euler_yzx_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_zxy_rates_to_omega_jacobian_angles": (_euler_zxy_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_zxy_rates_to_omega_jacobian_rates": (_euler_zxy_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zxy_rates_jacobian_angles": (_omega_to_euler_zxy_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zxy_rates_jacobian_omega": (_omega_to_euler_zxy_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_zyx_rates_to_omega_jacobian_angles": (_euler_zyx_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_zyx_rates_to_omega_jacobian_rates": (_euler_zyx_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zyx_rates_jacobian_angles": (_omega_to_euler_zyx_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zyx_rates_jacobian_omega": (_omega_to_euler_zyx_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_xyx_rates_to_omega_jacobian_angles": (_euler_xyx_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_xyx_rates_to_omega_jacobian_rates": (_euler_xyx_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xyx_rates_jacobian_angles": (_omega_to_euler_xyx_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xyx_rates_jacobian_omega": (_omega_to_euler_xyx_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_xzx_rates_to_omega_jacobian_angles": (_euler_xzx_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_xzx_rates_to_omega_jacobian_rates": (_euler_xzx_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xzx_rates_jacobian_angles": (_omega_to_euler_xzx_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_xzx_rates_jacobian_omega": (_omega_to_euler_xzx_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_yxy_rates_to_omega_jacobian_angles": (_euler_yxy_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_yxy_rates_to_omega_jacobian_rates": (_euler_yxy_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yxy_rates_jacobian_angles": (_omega_to_euler_yxy_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yxy_rates_jacobian_omega": (_omega_to_euler_yxy_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_yzy_rates_to_omega_jacobian_angles": (_euler_yzy_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_yzy_rates_to_omega_jacobian_rates": (_euler_yzy_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yzy_rates_jacobian_angles": (_omega_to_euler_yzy_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_yzy_rates_jacobian_omega": (_omega_to_euler_yzy_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_zxz_rates_to_omega_jacobian_angles": (_euler_zxz_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_zxz_rates_to_omega_jacobian_rates": (_euler_zxz_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zxz_rates_jacobian_angles": (_omega_to_euler_zxz_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zxz_rates_jacobian_omega": (_omega_to_euler_zxz_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "euler_zyz_rates_to_omega_jacobian_angles": (_euler_zyz_rates_to_omega_jacobian_angles, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "euler_zyz_rates_to_omega_jacobian_rates": (_euler_zyz_rates_to_omega_jacobian_rates, (("angles", (3, 1)), ("rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zyz_rates_jacobian_angles": (_omega_to_euler_zyz_rates_jacobian_angles, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_euler_zyz_rates_jacobian_omega": (_omega_to_euler_zyz_rates_jacobian_omega, (("angles", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "rpy_rates_to_omega_jacobian_rpy": (_rpy_rates_to_omega_jacobian_rpy, (("rpy", (3, 1)), ("rpy_rates", (3, 1)),), (("J", (3, 3)),)),
    "rpy_rates_to_omega_jacobian_rpy_rates": (_rpy_rates_to_omega_jacobian_rpy_rates, (("rpy", (3, 1)), ("rpy_rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_rpy_rates_jacobian_rpy": (_omega_to_rpy_rates_jacobian_rpy, (("rpy", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_rpy_rates_jacobian_omega": (_omega_to_rpy_rates_jacobian_omega, (("rpy", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "att_rates_to_omega_jacobian_att": (_att_rates_to_omega_jacobian_att, (("att", (3, 1)), ("att_rates", (3, 1)),), (("J", (3, 3)),)),
    "att_rates_to_omega_jacobian_att_rates": (_att_rates_to_omega_jacobian_att_rates, (("att", (3, 1)), ("att_rates", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_att_rates_jacobian_att": (_omega_to_att_rates_jacobian_att, (("att", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "omega_to_att_rates_jacobian_omega": (_omega_to_att_rates_jacobian_omega, (("att", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "rotvec_derivative_jacobian_phi": (_rotvec_derivative_jacobian_phi, (("phi", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "rotvec_derivative_jacobian_omega": (_rotvec_derivative_jacobian_omega, (("phi", (3, 1)), ("omega", (3, 1)),), (("J", (3, 3)),)),
    "coning_rotvec_n1_jacobian": (_coning_rotvec_n1_jacobian, (("dtheta", (1, 3)),), (("J", (3, 3)),)),
    "coning_rotvec_n2_jacobian": (_coning_rotvec_n2_jacobian, (("dtheta", (2, 3)),), (("J", (3, 6)),)),
    "coning_rotvec_n3_jacobian": (_coning_rotvec_n3_jacobian, (("dtheta", (3, 3)),), (("J", (3, 9)),)),
    "coning_rotvec_n4_jacobian": (_coning_rotvec_n4_jacobian, (("dtheta", (4, 3)),), (("J", (3, 12)),)),
    "coning_rotvec_n5_jacobian": (_coning_rotvec_n5_jacobian, (("dtheta", (5, 3)),), (("J", (3, 15)),)),
    "coning_rotvec_n6_jacobian": (_coning_rotvec_n6_jacobian, (("dtheta", (6, 3)),), (("J", (3, 18)),)),
    "so3_right_jacobian_jacobian": (_so3_right_jacobian_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "so3_left_jacobian_jacobian": (_so3_left_jacobian_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "so3_right_jacobian_inv_jacobian": (_so3_right_jacobian_inv_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "so3_left_jacobian_inv_jacobian": (_so3_left_jacobian_inv_jacobian, (("phi", (3, 1)),), (("J", (9, 3)),)),
    "quat_boxplus_jacobian_q": (_quat_boxplus_jacobian_q, (("q", (4, 1)), ("dtheta", (3, 1)),), (("J", (4, 4)),)),
    "quat_boxplus_jacobian_dtheta": (_quat_boxplus_jacobian_dtheta, (("q", (4, 1)), ("dtheta", (3, 1)),), (("J", (4, 3)),)),
    "dcm_boxplus_jacobian_R": (_dcm_boxplus_jacobian_R, (("R", (3, 3)), ("dtheta", (3, 1)),), (("J", (9, 9)),)),
    "dcm_boxplus_jacobian_dtheta": (_dcm_boxplus_jacobian_dtheta, (("R", (3, 3)), ("dtheta", (3, 1)),), (("J", (9, 3)),)),
    "dcm_boxminus_jacobian_R1": (_dcm_boxminus_jacobian_R1, (("R1", (3, 3)), ("R0", (3, 3)),), (("J", (3, 9)),)),
    "dcm_boxminus_jacobian_R0": (_dcm_boxminus_jacobian_R0, (("R1", (3, 3)), ("R0", (3, 3)),), (("J", (3, 9)),)),
    "quat_inverse_rotate_jacobian_q": (_quat_inverse_rotate_jacobian_q, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 4)),)),
    "quat_inverse_rotate_jacobian_v": (_quat_inverse_rotate_jacobian_v, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
    "quat_angle_jacobian_q0": (_quat_angle_jacobian_q0, (("q0", (4, 1)), ("q1", (4, 1)),), (("J", (1, 4)),)),
    "quat_angle_jacobian_q1": (_quat_angle_jacobian_q1, (("q0", (4, 1)), ("q1", (4, 1)),), (("J", (1, 4)),)),
    "dcm_angle_jacobian_R0": (_dcm_angle_jacobian_R0, (("R0", (3, 3)), ("R1", (3, 3)),), (("J", (1, 9)),)),
    "dcm_angle_jacobian_R1": (_dcm_angle_jacobian_R1, (("R0", (3, 3)), ("R1", (3, 3)),), (("J", (1, 9)),)),
    "quat_slerp_jacobian_q0": (_quat_slerp_jacobian_q0, (("q0", (4, 1)), ("q1", (4, 1)), ("t", (1, 1)),), (("J", (4, 4)),)),
    "quat_slerp_jacobian_q1": (_quat_slerp_jacobian_q1, (("q0", (4, 1)), ("q1", (4, 1)), ("t", (1, 1)),), (("J", (4, 4)),)),
    "quat_slerp_jacobian_t": (_quat_slerp_jacobian_t, (("q0", (4, 1)), ("q1", (4, 1)), ("t", (1, 1)),), (("J", (4, 1)),)),
    "quat_from_two_vectors_jacobian_a": (_quat_from_two_vectors_jacobian_a, (("a", (3, 1)), ("b", (3, 1)),), (("J", (4, 3)),)),
    "quat_from_two_vectors_jacobian_b": (_quat_from_two_vectors_jacobian_b, (("a", (3, 1)), ("b", (3, 1)),), (("J", (4, 3)),)),
    "dcm_orthonormalize_jacobian": (_dcm_orthonormalize_jacobian, (("R", (3, 3)),), (("J", (9, 9)),)),
    "quat_to_dcm_tangent_jacobian": (_quat_to_dcm_tangent_jacobian, (("q", (4, 1)),), (("J", (9, 3)),)),
    "quat_rotate_tangent_jacobian_q": (_quat_rotate_tangent_jacobian_q, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
    "quat_to_rotvec_tangent_jacobian": (_quat_to_rotvec_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_xyz_tangent_jacobian": (_quat_to_euler_xyz_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_xzy_tangent_jacobian": (_quat_to_euler_xzy_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_yxz_tangent_jacobian": (_quat_to_euler_yxz_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_yzx_tangent_jacobian": (_quat_to_euler_yzx_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_zxy_tangent_jacobian": (_quat_to_euler_zxy_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_zyx_tangent_jacobian": (_quat_to_euler_zyx_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_xyx_tangent_jacobian": (_quat_to_euler_xyx_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_xzx_tangent_jacobian": (_quat_to_euler_xzx_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_yxy_tangent_jacobian": (_quat_to_euler_yxy_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_yzy_tangent_jacobian": (_quat_to_euler_yzy_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_zxz_tangent_jacobian": (_quat_to_euler_zxz_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_euler_zyz_tangent_jacobian": (_quat_to_euler_zyz_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_to_rpy_tangent_jacobian": (_quat_to_rpy_tangent_jacobian, (("q", (4, 1)),), (("J", (3, 3)),)),
    "quat_inverse_rotate_tangent_jacobian_q": (_quat_inverse_rotate_tangent_jacobian_q, (("q", (4, 1)), ("v", (3, 1)),), (("J", (3, 3)),)),
}
KERNELS = tuple(_SPECS)
