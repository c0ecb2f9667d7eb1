"""attitude: 3-D attitude conversions, generated from SymPy derivations.

GENERATED FILE: written by `python -m derive` from
templates/python/init.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
derivations in derive/.
Do not edit; change the derivation or the template and regenerate.
`attitude.NAME` is the compiled implementation (NumPy gufuncs over the generated
C, `attitude.gufuncs`) where the extension was built, else the NumPy one
(float64 / float32, batched; same checks, errors and results to rounding);
`attitude.backend` says which ("compiled" or "numpy", ATTITUDE_BACKEND=numpy
forces NumPy), `attitude.backend_reason` why;
`attitude.casadi.NAME` the symbolic one (import it explicitly).

Conventions
-----------
* Quaternions: Hamilton algebra, scalar first q = [w, x, y, z]; q and -q are
  the same rotation; dcm_to_quat returns w >= 0.
* DCMs: active rotations R = C_b^n (v_n = R v_b), shape (..., 3, 3).
* Rotation vectors: phi = theta * axis; returned with |phi| <= pi.
* Euler angles: intrinsic sequences a1 a2 a3, R = R_a1(alpha1) R_a2(alpha2)
  R_a3(alpha3), angles in sequence order; returned first/third angles in
  (-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper Euler);
  at gimbal lock the third angle is 0.
* rpy = [roll, pitch, yaw], R = Rz(yaw) Ry(pitch) Rx(roll) (seed eq. 34);
  att = [pitch, roll, yaw], R = Rz(psi) Rx(theta) Ry(gamma) (seed eq. 35).
* Kernel conventions as registered:
    - Hamilton, scalar-first [w, x, y, z]
    - Hamilton, scalar-first [w, x, y, z]; active rotation R = C_b^n
    - Hamilton, scalar-first [w, x, y, z]; omega: body angular velocity (body frame) [rad/s]
    - active rotation, R = C_b^n (v_n = R v_b), row-major
    - active rotation, R = C_b^n (v_n = R v_b), row-major; omega: body angular velocity (body frame) [rad/s]

Arrays
------
Inputs have the trailing shapes documented per function and any leading
shape (broadcast between inputs); a single rotation (e.g. q of shape (4,))
gives a single result (e.g. R of shape (3, 3)); results are C-contiguous.
float32 inputs give float32 results computed in float32 arithmetic with the
float32 switch points, whether batched or single, as the C `_f32` functions
(atan2 rounded once from double); any other input (float64,
float16, integers, lists, float32 mixed with float64) gives float64; Python
scalars (theta) do not change the precision (one beyond the float32 range
beside float32 inputs is an error).  Returned angles lie in their ranges as
rounded: first/third in (-fl(pi), fl(pi)], fl = rounding to the precision.

Errors
------
Wrong shapes, non-finite inputs (the message names the first bad row) and a
bad `tol` raise ValueError, non-numeric and masked inputs TypeError;
functions whose domain is q != 0 reject zero quaternions.  Unit-norm inputs
(q of quat_to_dcm and quat_rotate, axes k) with ||q| - 1| <= tol (default
0.001: quaternions rounded to 3 decimals) are accepted and used as q / |q|;
others are rejected, naming quat_normalize.  dcm_to_* functions reject
reflections and matrices whose ||R^T R - I|| exceeds `tol` (default 1e-06
for float64, 0.0001 for float32), naming dcm_orthonormalize, the nearest
rotation (SVD).
"""
from ._numpy import (
    att_rates_to_omega,
    att_to_dcm,
    axis_angle_to_dcm,
    axis_angle_to_quat,
    coning_rotvec_n1,
    coning_rotvec_n2,
    coning_rotvec_n3,
    coning_rotvec_n4,
    coning_rotvec_n5,
    coning_rotvec_n6,
    dcm_angle,
    dcm_boxminus,
    dcm_boxplus,
    dcm_derivative,
    dcm_integrate,
    dcm_to_att,
    dcm_to_euler_xyx,
    dcm_to_euler_xyz,
    dcm_to_euler_xzx,
    dcm_to_euler_xzy,
    dcm_to_euler_yxy,
    dcm_to_euler_yxz,
    dcm_to_euler_yzx,
    dcm_to_euler_yzy,
    dcm_to_euler_zxy,
    dcm_to_euler_zxz,
    dcm_to_euler_zyx,
    dcm_to_euler_zyz,
    dcm_to_quat,
    dcm_to_rotvec,
    dcm_to_rpy,
    euler_xyx_rates_to_omega,
    euler_xyx_to_dcm,
    euler_xyx_to_quat,
    euler_xyz_rates_to_omega,
    euler_xyz_to_dcm,
    euler_xyz_to_quat,
    euler_xzx_rates_to_omega,
    euler_xzx_to_dcm,
    euler_xzx_to_quat,
    euler_xzy_rates_to_omega,
    euler_xzy_to_dcm,
    euler_xzy_to_quat,
    euler_yxy_rates_to_omega,
    euler_yxy_to_dcm,
    euler_yxy_to_quat,
    euler_yxz_rates_to_omega,
    euler_yxz_to_dcm,
    euler_yxz_to_quat,
    euler_yzx_rates_to_omega,
    euler_yzx_to_dcm,
    euler_yzx_to_quat,
    euler_yzy_rates_to_omega,
    euler_yzy_to_dcm,
    euler_yzy_to_quat,
    euler_zxy_rates_to_omega,
    euler_zxy_to_dcm,
    euler_zxy_to_quat,
    euler_zxz_rates_to_omega,
    euler_zxz_to_dcm,
    euler_zxz_to_quat,
    euler_zyx_rates_to_omega,
    euler_zyx_to_dcm,
    euler_zyx_to_quat,
    euler_zyz_rates_to_omega,
    euler_zyz_to_dcm,
    euler_zyz_to_quat,
    omega_to_att_rates,
    omega_to_euler_xyx_rates,
    omega_to_euler_xyz_rates,
    omega_to_euler_xzx_rates,
    omega_to_euler_xzy_rates,
    omega_to_euler_yxy_rates,
    omega_to_euler_yxz_rates,
    omega_to_euler_yzx_rates,
    omega_to_euler_yzy_rates,
    omega_to_euler_zxy_rates,
    omega_to_euler_zxz_rates,
    omega_to_euler_zyx_rates,
    omega_to_euler_zyz_rates,
    omega_to_rpy_rates,
    quat_angle,
    quat_boxminus,
    quat_boxminus_jacobian_q0,
    quat_boxminus_jacobian_q1,
    quat_boxplus,
    quat_conjugate,
    quat_derivative,
    quat_from_two_vectors,
    quat_integrate,
    quat_inverse_rotate,
    quat_multiply,
    quat_normalize,
    quat_rotate,
    quat_slerp,
    quat_to_dcm,
    quat_to_euler_xyx,
    quat_to_euler_xyz,
    quat_to_euler_xzx,
    quat_to_euler_xzy,
    quat_to_euler_yxy,
    quat_to_euler_yxz,
    quat_to_euler_yzx,
    quat_to_euler_yzy,
    quat_to_euler_zxy,
    quat_to_euler_zxz,
    quat_to_euler_zyx,
    quat_to_euler_zyz,
    quat_to_rotvec,
    quat_to_rpy,
    rodrigues_rotate,
    rotvec_derivative,
    rotvec_to_dcm,
    rotvec_to_dcm_small,
    rotvec_to_quat,
    rpy_rates_to_omega,
    rpy_to_dcm,
    rpy_to_quat,
    skew,
    so3_left_jacobian,
    so3_left_jacobian_inv,
    so3_right_jacobian,
    so3_right_jacobian_inv,
)
from ._orthonormalize import dcm_orthonormalize
from ._coning import coning_rotvec

from ._backend import select as _select

# attitude.backend: "compiled" (the gufuncs of the extension, attitude.gufuncs)
# or "numpy" (the code above); ATTITUDE_BACKEND=numpy forces the latter
backend, backend_reason, _compiled_functions = _select()
globals().update(_compiled_functions)

__all__ = [
    "att_rates_to_omega",
    "att_to_dcm",
    "axis_angle_to_dcm",
    "axis_angle_to_quat",
    "coning_rotvec",
    "coning_rotvec_n1",
    "coning_rotvec_n2",
    "coning_rotvec_n3",
    "coning_rotvec_n4",
    "coning_rotvec_n5",
    "coning_rotvec_n6",
    "dcm_angle",
    "dcm_boxminus",
    "dcm_boxplus",
    "dcm_derivative",
    "dcm_integrate",
    "dcm_orthonormalize",
    "dcm_to_att",
    "dcm_to_euler_xyx",
    "dcm_to_euler_xyz",
    "dcm_to_euler_xzx",
    "dcm_to_euler_xzy",
    "dcm_to_euler_yxy",
    "dcm_to_euler_yxz",
    "dcm_to_euler_yzx",
    "dcm_to_euler_yzy",
    "dcm_to_euler_zxy",
    "dcm_to_euler_zxz",
    "dcm_to_euler_zyx",
    "dcm_to_euler_zyz",
    "dcm_to_quat",
    "dcm_to_rotvec",
    "dcm_to_rpy",
    "euler_xyx_rates_to_omega",
    "euler_xyx_to_dcm",
    "euler_xyx_to_quat",
    "euler_xyz_rates_to_omega",
    "euler_xyz_to_dcm",
    "euler_xyz_to_quat",
    "euler_xzx_rates_to_omega",
    "euler_xzx_to_dcm",
    "euler_xzx_to_quat",
    "euler_xzy_rates_to_omega",
    "euler_xzy_to_dcm",
    "euler_xzy_to_quat",
    "euler_yxy_rates_to_omega",
    "euler_yxy_to_dcm",
    "euler_yxy_to_quat",
    "euler_yxz_rates_to_omega",
    "euler_yxz_to_dcm",
    "euler_yxz_to_quat",
    "euler_yzx_rates_to_omega",
    "euler_yzx_to_dcm",
    "euler_yzx_to_quat",
    "euler_yzy_rates_to_omega",
    "euler_yzy_to_dcm",
    "euler_yzy_to_quat",
    "euler_zxy_rates_to_omega",
    "euler_zxy_to_dcm",
    "euler_zxy_to_quat",
    "euler_zxz_rates_to_omega",
    "euler_zxz_to_dcm",
    "euler_zxz_to_quat",
    "euler_zyx_rates_to_omega",
    "euler_zyx_to_dcm",
    "euler_zyx_to_quat",
    "euler_zyz_rates_to_omega",
    "euler_zyz_to_dcm",
    "euler_zyz_to_quat",
    "omega_to_att_rates",
    "omega_to_euler_xyx_rates",
    "omega_to_euler_xyz_rates",
    "omega_to_euler_xzx_rates",
    "omega_to_euler_xzy_rates",
    "omega_to_euler_yxy_rates",
    "omega_to_euler_yxz_rates",
    "omega_to_euler_yzx_rates",
    "omega_to_euler_yzy_rates",
    "omega_to_euler_zxy_rates",
    "omega_to_euler_zxz_rates",
    "omega_to_euler_zyx_rates",
    "omega_to_euler_zyz_rates",
    "omega_to_rpy_rates",
    "quat_angle",
    "quat_boxminus",
    "quat_boxminus_jacobian_q0",
    "quat_boxminus_jacobian_q1",
    "quat_boxplus",
    "quat_conjugate",
    "quat_derivative",
    "quat_from_two_vectors",
    "quat_integrate",
    "quat_inverse_rotate",
    "quat_multiply",
    "quat_normalize",
    "quat_rotate",
    "quat_slerp",
    "quat_to_dcm",
    "quat_to_euler_xyx",
    "quat_to_euler_xyz",
    "quat_to_euler_xzx",
    "quat_to_euler_xzy",
    "quat_to_euler_yxy",
    "quat_to_euler_yxz",
    "quat_to_euler_yzx",
    "quat_to_euler_yzy",
    "quat_to_euler_zxy",
    "quat_to_euler_zxz",
    "quat_to_euler_zyx",
    "quat_to_euler_zyz",
    "quat_to_rotvec",
    "quat_to_rpy",
    "rodrigues_rotate",
    "rotvec_derivative",
    "rotvec_to_dcm",
    "rotvec_to_dcm_small",
    "rotvec_to_quat",
    "rpy_rates_to_omega",
    "rpy_to_dcm",
    "rpy_to_quat",
    "skew",
    "so3_left_jacobian",
    "so3_left_jacobian_inv",
    "so3_right_jacobian",
    "so3_right_jacobian_inv",
]
