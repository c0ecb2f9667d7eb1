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
    d = (1 - c)*(k0*v0 + k1*v1 + k2*v2)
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
    c = ca.cos(theta)
    s = ca.sin(theta)
    oc = 1 - c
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
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    zt0 = ca.sin(tn_safe0_2)
    s = ca.if_else(cond0_0, t2*(t2/120 - 1/6) + 1, ca.if_else(cond0_1, ca.sin(tn_safe0_1)/tn_safe0_1, zt0/tn_safe0_2))
    a = ca.if_else(cond0_0, t2*(t2/720 - 1/24) + 1/2, ca.if_else(cond0_1, 2*ca.sin(tn_safe0_1/2)**2/tn_safe0_1**2, 2*ca.sin(tn_safe0_2/2)**2/tn_safe0_2**2))
    b = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6, ca.if_else(cond0_1, t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1/121645100408832000 - 1/355687428096000) + 1/1307674368000) - 1/6227020800) + 1/39916800) - 1/362880) + 1/5040) - 1/120) + 1/6, (tn_safe0_2 - zt0)/tn_safe0_2**3))
    zt5 = b*phi0
    zt6 = b*phi1*phi2
    zt1 = a*phi2
    zt2 = zt5
    zt3 = a*phi1
    zt4 = a*phi0
    return (b*phi0**2 + s, phi1*zt2 + zt1, phi2*zt5 - zt3, phi1*zt5 - zt1, b*phi1**2 + s, zt4 + zt6, phi2*zt2 + zt3, -zt4 + zt6, b*phi2**2 + s)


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
    zt0 = tn_safe0_1/2
    taken0_2 = ca.logic_not(ca.logic_or(cond0_0, cond0_1))  # closed form
    t2_safe0_2 = ca.if_else(taken0_2, t2, 1)
    tn_safe0_2 = ca.if_else(taken0_2, tn, 1)
    zt1 = tn_safe0_2/2
    zt2 = zt1/ca.tan(zt1)
    g = ca.if_else(cond0_0, t2*(-t2/720 - 1/12) + 1, ca.if_else(cond0_1, zt0/ca.tan(zt0), zt2))
    c = ca.if_else(cond0_0, t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(657931*t2/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, ca.if_else(cond0_1, t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(t2_safe0_1*(657931*t2_safe0_1/186134520519971831808000000 + 236364091/1693824136731743669452800000) + 77683/14101100039391805440000) + 174611/802857662698291200000) + 43867/5109094217170944000) + 3617/10670622842880000) + 1/74724249600) + 691/1307674368000) + 1/47900160) + 1/1209600) + 1/30240) + 1/720) + 1/12, (1 - zt2)/tn_safe0_2**2))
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
    s = ca.sqrt(d1**2 + d2**2 + d3**2)
    # select ang: finite input | non-finite input: NaN
    cond0_0 = (ca.fabs(sum8) <= _FINITE_F64)  # finite input
    ang = ca.if_else(cond0_0, 2*ca.atan2(s, ca.fabs(d0)), float("nan"))
    return (ang,)


def quat_angle(q0, q1):
    """Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input.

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
    y0 = -R001*R102 + R002*R101 - R011*R112 + R012*R111 - R021*R122 + R022*R121
    y1 = R000*R102 - R002*R100 + R010*R112 - R012*R110 + R020*R122 - R022*R120
    y2 = -R000*R101 + R001*R100 - R010*R111 + R011*R110 - R020*R121 + R021*R120
    x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 - 1
    y = ca.sqrt(y0**2 + y1**2 + y2**2)
    # select ang: finite input | non-finite input: NaN
    cond0_0 = (ca.fabs(sum18) <= _FINITE_F64)  # finite input
    ang = ca.if_else(cond0_0, ca.atan2(y, x), float("nan"))
    return (ang,)


def dcm_angle(R0, R1):
    """Angle of the rotation R0^T R1: atan2(|vee(M - M^T)|, trace M - 1), M = R0^T R1 (2 sin and 2 cos of the angle; not acos of the trace: accurate near 0 and pi). NaN for non-finite input.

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
    """Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180 degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates.

    Convention: Hamilton, scalar-first [w, x, y, z].
    Domain: all q1, all q0, all finite t.  Seed equation: -.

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
}
KERNELS = tuple(_SPECS)
