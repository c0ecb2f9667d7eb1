"""The attitude kernels as NumPy generalized ufuncs (compiled backend only).

GENERATED FILE: written by `python -m derive` from
templates/ext/gufuncs.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
derivations in derive/.
Do not edit; change the derivation or the template and regenerate.

`attitude.gufuncs.NAME` is the np.ufunc behind attitude.NAME: float64 and
float32 loops, signature SIGNATURES[NAME] (e.g. quat_to_dcm `(4)->(3,3)`),
broadcasting, `out=`, non-contiguous inputs, `axes=` and `__array_ufunc__`
dispatch (dask arrays, xarray's apply_ufunc) as any ufunc.  Rows are checked
as by attitude.NAME with the default tolerances (unit-norm inputs accepted to
||x| - 1| <= 0.001 and used as x / |x|); a bad row raises DomainError (a
ValueError) without naming it: attitude.NAME does.  Importing this module
without the compiled extension raises ImportError saying why.
"""
from ._compiled import SIGNATURES, load

_ext, _why = load()
if _ext is None:
    raise ImportError(f"attitude.gufuncs needs the compiled backend: {_why}")

DomainError = _ext.DomainError
skew = _ext.skew
rodrigues_rotate = _ext.rodrigues_rotate
axis_angle_to_dcm = _ext.axis_angle_to_dcm
axis_angle_to_quat = _ext.axis_angle_to_quat
quat_to_dcm = _ext.quat_to_dcm
quat_multiply = _ext.quat_multiply
quat_conjugate = _ext.quat_conjugate
quat_normalize = _ext.quat_normalize
quat_rotate = _ext.quat_rotate
dcm_to_quat = _ext.dcm_to_quat
rotvec_to_quat = _ext.rotvec_to_quat
rotvec_to_dcm = _ext.rotvec_to_dcm
rotvec_to_dcm_small = _ext.rotvec_to_dcm_small
quat_to_rotvec = _ext.quat_to_rotvec
dcm_to_rotvec = _ext.dcm_to_rotvec
euler_xyz_to_dcm = _ext.euler_xyz_to_dcm
euler_xyz_to_quat = _ext.euler_xyz_to_quat
quat_to_euler_xyz = _ext.quat_to_euler_xyz
dcm_to_euler_xyz = _ext.dcm_to_euler_xyz
euler_xzy_to_dcm = _ext.euler_xzy_to_dcm
euler_xzy_to_quat = _ext.euler_xzy_to_quat
quat_to_euler_xzy = _ext.quat_to_euler_xzy
dcm_to_euler_xzy = _ext.dcm_to_euler_xzy
euler_yxz_to_dcm = _ext.euler_yxz_to_dcm
euler_yxz_to_quat = _ext.euler_yxz_to_quat
quat_to_euler_yxz = _ext.quat_to_euler_yxz
dcm_to_euler_yxz = _ext.dcm_to_euler_yxz
euler_yzx_to_dcm = _ext.euler_yzx_to_dcm
euler_yzx_to_quat = _ext.euler_yzx_to_quat
quat_to_euler_yzx = _ext.quat_to_euler_yzx
dcm_to_euler_yzx = _ext.dcm_to_euler_yzx
euler_zxy_to_dcm = _ext.euler_zxy_to_dcm
euler_zxy_to_quat = _ext.euler_zxy_to_quat
quat_to_euler_zxy = _ext.quat_to_euler_zxy
dcm_to_euler_zxy = _ext.dcm_to_euler_zxy
euler_zyx_to_dcm = _ext.euler_zyx_to_dcm
euler_zyx_to_quat = _ext.euler_zyx_to_quat
quat_to_euler_zyx = _ext.quat_to_euler_zyx
dcm_to_euler_zyx = _ext.dcm_to_euler_zyx
euler_xyx_to_dcm = _ext.euler_xyx_to_dcm
euler_xyx_to_quat = _ext.euler_xyx_to_quat
quat_to_euler_xyx = _ext.quat_to_euler_xyx
dcm_to_euler_xyx = _ext.dcm_to_euler_xyx
euler_xzx_to_dcm = _ext.euler_xzx_to_dcm
euler_xzx_to_quat = _ext.euler_xzx_to_quat
quat_to_euler_xzx = _ext.quat_to_euler_xzx
dcm_to_euler_xzx = _ext.dcm_to_euler_xzx
euler_yxy_to_dcm = _ext.euler_yxy_to_dcm
euler_yxy_to_quat = _ext.euler_yxy_to_quat
quat_to_euler_yxy = _ext.quat_to_euler_yxy
dcm_to_euler_yxy = _ext.dcm_to_euler_yxy
euler_yzy_to_dcm = _ext.euler_yzy_to_dcm
euler_yzy_to_quat = _ext.euler_yzy_to_quat
quat_to_euler_yzy = _ext.quat_to_euler_yzy
dcm_to_euler_yzy = _ext.dcm_to_euler_yzy
euler_zxz_to_dcm = _ext.euler_zxz_to_dcm
euler_zxz_to_quat = _ext.euler_zxz_to_quat
quat_to_euler_zxz = _ext.quat_to_euler_zxz
dcm_to_euler_zxz = _ext.dcm_to_euler_zxz
euler_zyz_to_dcm = _ext.euler_zyz_to_dcm
euler_zyz_to_quat = _ext.euler_zyz_to_quat
quat_to_euler_zyz = _ext.quat_to_euler_zyz
dcm_to_euler_zyz = _ext.dcm_to_euler_zyz
rpy_to_dcm = _ext.rpy_to_dcm
rpy_to_quat = _ext.rpy_to_quat
quat_to_rpy = _ext.quat_to_rpy
dcm_to_rpy = _ext.dcm_to_rpy
att_to_dcm = _ext.att_to_dcm
dcm_to_att = _ext.dcm_to_att
quat_derivative = _ext.quat_derivative
dcm_derivative = _ext.dcm_derivative
quat_integrate = _ext.quat_integrate
dcm_integrate = _ext.dcm_integrate
euler_xyz_rates_to_omega = _ext.euler_xyz_rates_to_omega
omega_to_euler_xyz_rates = _ext.omega_to_euler_xyz_rates
euler_xzy_rates_to_omega = _ext.euler_xzy_rates_to_omega
omega_to_euler_xzy_rates = _ext.omega_to_euler_xzy_rates
euler_yxz_rates_to_omega = _ext.euler_yxz_rates_to_omega
omega_to_euler_yxz_rates = _ext.omega_to_euler_yxz_rates
euler_yzx_rates_to_omega = _ext.euler_yzx_rates_to_omega
omega_to_euler_yzx_rates = _ext.omega_to_euler_yzx_rates
euler_zxy_rates_to_omega = _ext.euler_zxy_rates_to_omega
omega_to_euler_zxy_rates = _ext.omega_to_euler_zxy_rates
euler_zyx_rates_to_omega = _ext.euler_zyx_rates_to_omega
omega_to_euler_zyx_rates = _ext.omega_to_euler_zyx_rates
euler_xyx_rates_to_omega = _ext.euler_xyx_rates_to_omega
omega_to_euler_xyx_rates = _ext.omega_to_euler_xyx_rates
euler_xzx_rates_to_omega = _ext.euler_xzx_rates_to_omega
omega_to_euler_xzx_rates = _ext.omega_to_euler_xzx_rates
euler_yxy_rates_to_omega = _ext.euler_yxy_rates_to_omega
omega_to_euler_yxy_rates = _ext.omega_to_euler_yxy_rates
euler_yzy_rates_to_omega = _ext.euler_yzy_rates_to_omega
omega_to_euler_yzy_rates = _ext.omega_to_euler_yzy_rates
euler_zxz_rates_to_omega = _ext.euler_zxz_rates_to_omega
omega_to_euler_zxz_rates = _ext.omega_to_euler_zxz_rates
euler_zyz_rates_to_omega = _ext.euler_zyz_rates_to_omega
omega_to_euler_zyz_rates = _ext.omega_to_euler_zyz_rates
rpy_rates_to_omega = _ext.rpy_rates_to_omega
omega_to_rpy_rates = _ext.omega_to_rpy_rates
att_rates_to_omega = _ext.att_rates_to_omega
omega_to_att_rates = _ext.omega_to_att_rates
rotvec_derivative = _ext.rotvec_derivative
coning_rotvec_n1 = _ext.coning_rotvec_n1
coning_rotvec_n2 = _ext.coning_rotvec_n2
coning_rotvec_n3 = _ext.coning_rotvec_n3
coning_rotvec_n4 = _ext.coning_rotvec_n4
coning_rotvec_n5 = _ext.coning_rotvec_n5
coning_rotvec_n6 = _ext.coning_rotvec_n6
so3_right_jacobian = _ext.so3_right_jacobian
so3_left_jacobian = _ext.so3_left_jacobian
so3_right_jacobian_inv = _ext.so3_right_jacobian_inv
so3_left_jacobian_inv = _ext.so3_left_jacobian_inv
quat_boxplus = _ext.quat_boxplus
quat_boxminus = _ext.quat_boxminus
dcm_boxplus = _ext.dcm_boxplus
dcm_boxminus = _ext.dcm_boxminus
quat_boxminus_jacobian_q1 = _ext.quat_boxminus_jacobian_q1
quat_boxminus_jacobian_q0 = _ext.quat_boxminus_jacobian_q0
quat_inverse_rotate = _ext.quat_inverse_rotate
quat_angle = _ext.quat_angle
dcm_angle = _ext.dcm_angle
quat_slerp = _ext.quat_slerp
quat_from_two_vectors = _ext.quat_from_two_vectors
dcm_orthonormalize = _ext.dcm_orthonormalize
skew_jacobian = _ext.skew_jacobian
rodrigues_rotate_jacobian_k = _ext.rodrigues_rotate_jacobian_k
rodrigues_rotate_jacobian_theta = _ext.rodrigues_rotate_jacobian_theta
rodrigues_rotate_jacobian_v = _ext.rodrigues_rotate_jacobian_v
axis_angle_to_dcm_jacobian_k = _ext.axis_angle_to_dcm_jacobian_k
axis_angle_to_dcm_jacobian_theta = _ext.axis_angle_to_dcm_jacobian_theta
axis_angle_to_quat_jacobian_k = _ext.axis_angle_to_quat_jacobian_k
axis_angle_to_quat_jacobian_theta = _ext.axis_angle_to_quat_jacobian_theta
quat_to_dcm_jacobian = _ext.quat_to_dcm_jacobian
quat_multiply_jacobian_p = _ext.quat_multiply_jacobian_p
quat_multiply_jacobian_q = _ext.quat_multiply_jacobian_q
quat_conjugate_jacobian = _ext.quat_conjugate_jacobian
quat_normalize_jacobian = _ext.quat_normalize_jacobian
quat_rotate_jacobian_q = _ext.quat_rotate_jacobian_q
quat_rotate_jacobian_v = _ext.quat_rotate_jacobian_v
dcm_to_quat_jacobian = _ext.dcm_to_quat_jacobian
rotvec_to_quat_jacobian = _ext.rotvec_to_quat_jacobian
rotvec_to_dcm_jacobian = _ext.rotvec_to_dcm_jacobian
rotvec_to_dcm_small_jacobian = _ext.rotvec_to_dcm_small_jacobian
quat_to_rotvec_jacobian = _ext.quat_to_rotvec_jacobian
dcm_to_rotvec_jacobian = _ext.dcm_to_rotvec_jacobian
euler_xyz_to_dcm_jacobian = _ext.euler_xyz_to_dcm_jacobian
euler_xyz_to_quat_jacobian = _ext.euler_xyz_to_quat_jacobian
quat_to_euler_xyz_jacobian = _ext.quat_to_euler_xyz_jacobian
dcm_to_euler_xyz_jacobian = _ext.dcm_to_euler_xyz_jacobian
euler_xzy_to_dcm_jacobian = _ext.euler_xzy_to_dcm_jacobian
euler_xzy_to_quat_jacobian = _ext.euler_xzy_to_quat_jacobian
quat_to_euler_xzy_jacobian = _ext.quat_to_euler_xzy_jacobian
dcm_to_euler_xzy_jacobian = _ext.dcm_to_euler_xzy_jacobian
euler_yxz_to_dcm_jacobian = _ext.euler_yxz_to_dcm_jacobian
euler_yxz_to_quat_jacobian = _ext.euler_yxz_to_quat_jacobian
quat_to_euler_yxz_jacobian = _ext.quat_to_euler_yxz_jacobian
dcm_to_euler_yxz_jacobian = _ext.dcm_to_euler_yxz_jacobian
euler_yzx_to_dcm_jacobian = _ext.euler_yzx_to_dcm_jacobian
euler_yzx_to_quat_jacobian = _ext.euler_yzx_to_quat_jacobian
quat_to_euler_yzx_jacobian = _ext.quat_to_euler_yzx_jacobian
dcm_to_euler_yzx_jacobian = _ext.dcm_to_euler_yzx_jacobian
euler_zxy_to_dcm_jacobian = _ext.euler_zxy_to_dcm_jacobian
euler_zxy_to_quat_jacobian = _ext.euler_zxy_to_quat_jacobian
quat_to_euler_zxy_jacobian = _ext.quat_to_euler_zxy_jacobian
dcm_to_euler_zxy_jacobian = _ext.dcm_to_euler_zxy_jacobian
euler_zyx_to_dcm_jacobian = _ext.euler_zyx_to_dcm_jacobian
euler_zyx_to_quat_jacobian = _ext.euler_zyx_to_quat_jacobian
quat_to_euler_zyx_jacobian = _ext.quat_to_euler_zyx_jacobian
dcm_to_euler_zyx_jacobian = _ext.dcm_to_euler_zyx_jacobian
euler_xyx_to_dcm_jacobian = _ext.euler_xyx_to_dcm_jacobian
euler_xyx_to_quat_jacobian = _ext.euler_xyx_to_quat_jacobian
quat_to_euler_xyx_jacobian = _ext.quat_to_euler_xyx_jacobian
dcm_to_euler_xyx_jacobian = _ext.dcm_to_euler_xyx_jacobian
euler_xzx_to_dcm_jacobian = _ext.euler_xzx_to_dcm_jacobian
euler_xzx_to_quat_jacobian = _ext.euler_xzx_to_quat_jacobian
quat_to_euler_xzx_jacobian = _ext.quat_to_euler_xzx_jacobian
dcm_to_euler_xzx_jacobian = _ext.dcm_to_euler_xzx_jacobian
euler_yxy_to_dcm_jacobian = _ext.euler_yxy_to_dcm_jacobian
euler_yxy_to_quat_jacobian = _ext.euler_yxy_to_quat_jacobian
quat_to_euler_yxy_jacobian = _ext.quat_to_euler_yxy_jacobian
dcm_to_euler_yxy_jacobian = _ext.dcm_to_euler_yxy_jacobian
euler_yzy_to_dcm_jacobian = _ext.euler_yzy_to_dcm_jacobian
euler_yzy_to_quat_jacobian = _ext.euler_yzy_to_quat_jacobian
quat_to_euler_yzy_jacobian = _ext.quat_to_euler_yzy_jacobian
dcm_to_euler_yzy_jacobian = _ext.dcm_to_euler_yzy_jacobian
euler_zxz_to_dcm_jacobian = _ext.euler_zxz_to_dcm_jacobian
euler_zxz_to_quat_jacobian = _ext.euler_zxz_to_quat_jacobian
quat_to_euler_zxz_jacobian = _ext.quat_to_euler_zxz_jacobian
dcm_to_euler_zxz_jacobian = _ext.dcm_to_euler_zxz_jacobian
euler_zyz_to_dcm_jacobian = _ext.euler_zyz_to_dcm_jacobian
euler_zyz_to_quat_jacobian = _ext.euler_zyz_to_quat_jacobian
quat_to_euler_zyz_jacobian = _ext.quat_to_euler_zyz_jacobian
dcm_to_euler_zyz_jacobian = _ext.dcm_to_euler_zyz_jacobian
rpy_to_dcm_jacobian = _ext.rpy_to_dcm_jacobian
rpy_to_quat_jacobian = _ext.rpy_to_quat_jacobian
quat_to_rpy_jacobian = _ext.quat_to_rpy_jacobian
dcm_to_rpy_jacobian = _ext.dcm_to_rpy_jacobian
att_to_dcm_jacobian = _ext.att_to_dcm_jacobian
dcm_to_att_jacobian = _ext.dcm_to_att_jacobian
quat_derivative_jacobian_q = _ext.quat_derivative_jacobian_q
quat_derivative_jacobian_omega = _ext.quat_derivative_jacobian_omega
dcm_derivative_jacobian_R = _ext.dcm_derivative_jacobian_R
dcm_derivative_jacobian_omega = _ext.dcm_derivative_jacobian_omega
quat_integrate_jacobian_q = _ext.quat_integrate_jacobian_q
quat_integrate_jacobian_omega = _ext.quat_integrate_jacobian_omega
quat_integrate_jacobian_dt = _ext.quat_integrate_jacobian_dt
dcm_integrate_jacobian_R = _ext.dcm_integrate_jacobian_R
dcm_integrate_jacobian_omega = _ext.dcm_integrate_jacobian_omega
dcm_integrate_jacobian_dt = _ext.dcm_integrate_jacobian_dt
euler_xyz_rates_to_omega_jacobian_angles = _ext.euler_xyz_rates_to_omega_jacobian_angles
euler_xyz_rates_to_omega_jacobian_rates = _ext.euler_xyz_rates_to_omega_jacobian_rates
omega_to_euler_xyz_rates_jacobian_angles = _ext.omega_to_euler_xyz_rates_jacobian_angles
omega_to_euler_xyz_rates_jacobian_omega = _ext.omega_to_euler_xyz_rates_jacobian_omega
euler_xzy_rates_to_omega_jacobian_angles = _ext.euler_xzy_rates_to_omega_jacobian_angles
euler_xzy_rates_to_omega_jacobian_rates = _ext.euler_xzy_rates_to_omega_jacobian_rates
omega_to_euler_xzy_rates_jacobian_angles = _ext.omega_to_euler_xzy_rates_jacobian_angles
omega_to_euler_xzy_rates_jacobian_omega = _ext.omega_to_euler_xzy_rates_jacobian_omega
euler_yxz_rates_to_omega_jacobian_angles = _ext.euler_yxz_rates_to_omega_jacobian_angles
euler_yxz_rates_to_omega_jacobian_rates = _ext.euler_yxz_rates_to_omega_jacobian_rates
omega_to_euler_yxz_rates_jacobian_angles = _ext.omega_to_euler_yxz_rates_jacobian_angles
omega_to_euler_yxz_rates_jacobian_omega = _ext.omega_to_euler_yxz_rates_jacobian_omega
euler_yzx_rates_to_omega_jacobian_angles = _ext.euler_yzx_rates_to_omega_jacobian_angles
euler_yzx_rates_to_omega_jacobian_rates = _ext.euler_yzx_rates_to_omega_jacobian_rates
omega_to_euler_yzx_rates_jacobian_angles = _ext.omega_to_euler_yzx_rates_jacobian_angles
omega_to_euler_yzx_rates_jacobian_omega = _ext.omega_to_euler_yzx_rates_jacobian_omega
euler_zxy_rates_to_omega_jacobian_angles = _ext.euler_zxy_rates_to_omega_jacobian_angles
euler_zxy_rates_to_omega_jacobian_rates = _ext.euler_zxy_rates_to_omega_jacobian_rates
omega_to_euler_zxy_rates_jacobian_angles = _ext.omega_to_euler_zxy_rates_jacobian_angles
omega_to_euler_zxy_rates_jacobian_omega = _ext.omega_to_euler_zxy_rates_jacobian_omega
euler_zyx_rates_to_omega_jacobian_angles = _ext.euler_zyx_rates_to_omega_jacobian_angles
euler_zyx_rates_to_omega_jacobian_rates = _ext.euler_zyx_rates_to_omega_jacobian_rates
omega_to_euler_zyx_rates_jacobian_angles = _ext.omega_to_euler_zyx_rates_jacobian_angles
omega_to_euler_zyx_rates_jacobian_omega = _ext.omega_to_euler_zyx_rates_jacobian_omega
euler_xyx_rates_to_omega_jacobian_angles = _ext.euler_xyx_rates_to_omega_jacobian_angles
euler_xyx_rates_to_omega_jacobian_rates = _ext.euler_xyx_rates_to_omega_jacobian_rates
omega_to_euler_xyx_rates_jacobian_angles = _ext.omega_to_euler_xyx_rates_jacobian_angles
omega_to_euler_xyx_rates_jacobian_omega = _ext.omega_to_euler_xyx_rates_jacobian_omega
euler_xzx_rates_to_omega_jacobian_angles = _ext.euler_xzx_rates_to_omega_jacobian_angles
euler_xzx_rates_to_omega_jacobian_rates = _ext.euler_xzx_rates_to_omega_jacobian_rates
omega_to_euler_xzx_rates_jacobian_angles = _ext.omega_to_euler_xzx_rates_jacobian_angles
omega_to_euler_xzx_rates_jacobian_omega = _ext.omega_to_euler_xzx_rates_jacobian_omega
euler_yxy_rates_to_omega_jacobian_angles = _ext.euler_yxy_rates_to_omega_jacobian_angles
euler_yxy_rates_to_omega_jacobian_rates = _ext.euler_yxy_rates_to_omega_jacobian_rates
omega_to_euler_yxy_rates_jacobian_angles = _ext.omega_to_euler_yxy_rates_jacobian_angles
omega_to_euler_yxy_rates_jacobian_omega = _ext.omega_to_euler_yxy_rates_jacobian_omega
euler_yzy_rates_to_omega_jacobian_angles = _ext.euler_yzy_rates_to_omega_jacobian_angles
euler_yzy_rates_to_omega_jacobian_rates = _ext.euler_yzy_rates_to_omega_jacobian_rates
omega_to_euler_yzy_rates_jacobian_angles = _ext.omega_to_euler_yzy_rates_jacobian_angles
omega_to_euler_yzy_rates_jacobian_omega = _ext.omega_to_euler_yzy_rates_jacobian_omega
euler_zxz_rates_to_omega_jacobian_angles = _ext.euler_zxz_rates_to_omega_jacobian_angles
euler_zxz_rates_to_omega_jacobian_rates = _ext.euler_zxz_rates_to_omega_jacobian_rates
omega_to_euler_zxz_rates_jacobian_angles = _ext.omega_to_euler_zxz_rates_jacobian_angles
omega_to_euler_zxz_rates_jacobian_omega = _ext.omega_to_euler_zxz_rates_jacobian_omega
euler_zyz_rates_to_omega_jacobian_angles = _ext.euler_zyz_rates_to_omega_jacobian_angles
euler_zyz_rates_to_omega_jacobian_rates = _ext.euler_zyz_rates_to_omega_jacobian_rates
omega_to_euler_zyz_rates_jacobian_angles = _ext.omega_to_euler_zyz_rates_jacobian_angles
omega_to_euler_zyz_rates_jacobian_omega = _ext.omega_to_euler_zyz_rates_jacobian_omega
rpy_rates_to_omega_jacobian_rpy = _ext.rpy_rates_to_omega_jacobian_rpy
rpy_rates_to_omega_jacobian_rpy_rates = _ext.rpy_rates_to_omega_jacobian_rpy_rates
omega_to_rpy_rates_jacobian_rpy = _ext.omega_to_rpy_rates_jacobian_rpy
omega_to_rpy_rates_jacobian_omega = _ext.omega_to_rpy_rates_jacobian_omega
att_rates_to_omega_jacobian_att = _ext.att_rates_to_omega_jacobian_att
att_rates_to_omega_jacobian_att_rates = _ext.att_rates_to_omega_jacobian_att_rates
omega_to_att_rates_jacobian_att = _ext.omega_to_att_rates_jacobian_att
omega_to_att_rates_jacobian_omega = _ext.omega_to_att_rates_jacobian_omega
rotvec_derivative_jacobian_phi = _ext.rotvec_derivative_jacobian_phi
rotvec_derivative_jacobian_omega = _ext.rotvec_derivative_jacobian_omega
coning_rotvec_n1_jacobian = _ext.coning_rotvec_n1_jacobian
coning_rotvec_n2_jacobian = _ext.coning_rotvec_n2_jacobian
coning_rotvec_n3_jacobian = _ext.coning_rotvec_n3_jacobian
coning_rotvec_n4_jacobian = _ext.coning_rotvec_n4_jacobian
coning_rotvec_n5_jacobian = _ext.coning_rotvec_n5_jacobian
coning_rotvec_n6_jacobian = _ext.coning_rotvec_n6_jacobian
so3_right_jacobian_jacobian = _ext.so3_right_jacobian_jacobian
so3_left_jacobian_jacobian = _ext.so3_left_jacobian_jacobian
so3_right_jacobian_inv_jacobian = _ext.so3_right_jacobian_inv_jacobian
so3_left_jacobian_inv_jacobian = _ext.so3_left_jacobian_inv_jacobian
quat_boxplus_jacobian_q = _ext.quat_boxplus_jacobian_q
quat_boxplus_jacobian_dtheta = _ext.quat_boxplus_jacobian_dtheta
dcm_boxplus_jacobian_R = _ext.dcm_boxplus_jacobian_R
dcm_boxplus_jacobian_dtheta = _ext.dcm_boxplus_jacobian_dtheta
dcm_boxminus_jacobian_R1 = _ext.dcm_boxminus_jacobian_R1
dcm_boxminus_jacobian_R0 = _ext.dcm_boxminus_jacobian_R0
quat_inverse_rotate_jacobian_q = _ext.quat_inverse_rotate_jacobian_q
quat_inverse_rotate_jacobian_v = _ext.quat_inverse_rotate_jacobian_v
quat_angle_jacobian_q0 = _ext.quat_angle_jacobian_q0
quat_angle_jacobian_q1 = _ext.quat_angle_jacobian_q1
dcm_angle_jacobian_R0 = _ext.dcm_angle_jacobian_R0
dcm_angle_jacobian_R1 = _ext.dcm_angle_jacobian_R1
quat_slerp_jacobian_q0 = _ext.quat_slerp_jacobian_q0
quat_slerp_jacobian_q1 = _ext.quat_slerp_jacobian_q1
quat_slerp_jacobian_t = _ext.quat_slerp_jacobian_t
quat_from_two_vectors_jacobian_a = _ext.quat_from_two_vectors_jacobian_a
quat_from_two_vectors_jacobian_b = _ext.quat_from_two_vectors_jacobian_b
dcm_orthonormalize_jacobian = _ext.dcm_orthonormalize_jacobian
quat_to_dcm_tangent_jacobian = _ext.quat_to_dcm_tangent_jacobian
quat_rotate_tangent_jacobian_q = _ext.quat_rotate_tangent_jacobian_q
quat_to_rotvec_tangent_jacobian = _ext.quat_to_rotvec_tangent_jacobian
quat_to_euler_xyz_tangent_jacobian = _ext.quat_to_euler_xyz_tangent_jacobian
quat_to_euler_xzy_tangent_jacobian = _ext.quat_to_euler_xzy_tangent_jacobian
quat_to_euler_yxz_tangent_jacobian = _ext.quat_to_euler_yxz_tangent_jacobian
quat_to_euler_yzx_tangent_jacobian = _ext.quat_to_euler_yzx_tangent_jacobian
quat_to_euler_zxy_tangent_jacobian = _ext.quat_to_euler_zxy_tangent_jacobian
quat_to_euler_zyx_tangent_jacobian = _ext.quat_to_euler_zyx_tangent_jacobian
quat_to_euler_xyx_tangent_jacobian = _ext.quat_to_euler_xyx_tangent_jacobian
quat_to_euler_xzx_tangent_jacobian = _ext.quat_to_euler_xzx_tangent_jacobian
quat_to_euler_yxy_tangent_jacobian = _ext.quat_to_euler_yxy_tangent_jacobian
quat_to_euler_yzy_tangent_jacobian = _ext.quat_to_euler_yzy_tangent_jacobian
quat_to_euler_zxz_tangent_jacobian = _ext.quat_to_euler_zxz_tangent_jacobian
quat_to_euler_zyz_tangent_jacobian = _ext.quat_to_euler_zyz_tangent_jacobian
quat_to_rpy_tangent_jacobian = _ext.quat_to_rpy_tangent_jacobian
quat_inverse_rotate_tangent_jacobian_q = _ext.quat_inverse_rotate_tangent_jacobian_q

__all__ = ["DomainError", "SIGNATURES",
           "skew",
           "rodrigues_rotate",
           "axis_angle_to_dcm",
           "axis_angle_to_quat",
           "quat_to_dcm",
           "quat_multiply",
           "quat_conjugate",
           "quat_normalize",
           "quat_rotate",
           "dcm_to_quat",
           "rotvec_to_quat",
           "rotvec_to_dcm",
           "rotvec_to_dcm_small",
           "quat_to_rotvec",
           "dcm_to_rotvec",
           "euler_xyz_to_dcm",
           "euler_xyz_to_quat",
           "quat_to_euler_xyz",
           "dcm_to_euler_xyz",
           "euler_xzy_to_dcm",
           "euler_xzy_to_quat",
           "quat_to_euler_xzy",
           "dcm_to_euler_xzy",
           "euler_yxz_to_dcm",
           "euler_yxz_to_quat",
           "quat_to_euler_yxz",
           "dcm_to_euler_yxz",
           "euler_yzx_to_dcm",
           "euler_yzx_to_quat",
           "quat_to_euler_yzx",
           "dcm_to_euler_yzx",
           "euler_zxy_to_dcm",
           "euler_zxy_to_quat",
           "quat_to_euler_zxy",
           "dcm_to_euler_zxy",
           "euler_zyx_to_dcm",
           "euler_zyx_to_quat",
           "quat_to_euler_zyx",
           "dcm_to_euler_zyx",
           "euler_xyx_to_dcm",
           "euler_xyx_to_quat",
           "quat_to_euler_xyx",
           "dcm_to_euler_xyx",
           "euler_xzx_to_dcm",
           "euler_xzx_to_quat",
           "quat_to_euler_xzx",
           "dcm_to_euler_xzx",
           "euler_yxy_to_dcm",
           "euler_yxy_to_quat",
           "quat_to_euler_yxy",
           "dcm_to_euler_yxy",
           "euler_yzy_to_dcm",
           "euler_yzy_to_quat",
           "quat_to_euler_yzy",
           "dcm_to_euler_yzy",
           "euler_zxz_to_dcm",
           "euler_zxz_to_quat",
           "quat_to_euler_zxz",
           "dcm_to_euler_zxz",
           "euler_zyz_to_dcm",
           "euler_zyz_to_quat",
           "quat_to_euler_zyz",
           "dcm_to_euler_zyz",
           "rpy_to_dcm",
           "rpy_to_quat",
           "quat_to_rpy",
           "dcm_to_rpy",
           "att_to_dcm",
           "dcm_to_att",
           "quat_derivative",
           "dcm_derivative",
           "quat_integrate",
           "dcm_integrate",
           "euler_xyz_rates_to_omega",
           "omega_to_euler_xyz_rates",
           "euler_xzy_rates_to_omega",
           "omega_to_euler_xzy_rates",
           "euler_yxz_rates_to_omega",
           "omega_to_euler_yxz_rates",
           "euler_yzx_rates_to_omega",
           "omega_to_euler_yzx_rates",
           "euler_zxy_rates_to_omega",
           "omega_to_euler_zxy_rates",
           "euler_zyx_rates_to_omega",
           "omega_to_euler_zyx_rates",
           "euler_xyx_rates_to_omega",
           "omega_to_euler_xyx_rates",
           "euler_xzx_rates_to_omega",
           "omega_to_euler_xzx_rates",
           "euler_yxy_rates_to_omega",
           "omega_to_euler_yxy_rates",
           "euler_yzy_rates_to_omega",
           "omega_to_euler_yzy_rates",
           "euler_zxz_rates_to_omega",
           "omega_to_euler_zxz_rates",
           "euler_zyz_rates_to_omega",
           "omega_to_euler_zyz_rates",
           "rpy_rates_to_omega",
           "omega_to_rpy_rates",
           "att_rates_to_omega",
           "omega_to_att_rates",
           "rotvec_derivative",
           "coning_rotvec_n1",
           "coning_rotvec_n2",
           "coning_rotvec_n3",
           "coning_rotvec_n4",
           "coning_rotvec_n5",
           "coning_rotvec_n6",
           "so3_right_jacobian",
           "so3_left_jacobian",
           "so3_right_jacobian_inv",
           "so3_left_jacobian_inv",
           "quat_boxplus",
           "quat_boxminus",
           "dcm_boxplus",
           "dcm_boxminus",
           "quat_boxminus_jacobian_q1",
           "quat_boxminus_jacobian_q0",
           "quat_inverse_rotate",
           "quat_angle",
           "dcm_angle",
           "quat_slerp",
           "quat_from_two_vectors",
           "dcm_orthonormalize",
           "skew_jacobian",
           "rodrigues_rotate_jacobian_k",
           "rodrigues_rotate_jacobian_theta",
           "rodrigues_rotate_jacobian_v",
           "axis_angle_to_dcm_jacobian_k",
           "axis_angle_to_dcm_jacobian_theta",
           "axis_angle_to_quat_jacobian_k",
           "axis_angle_to_quat_jacobian_theta",
           "quat_to_dcm_jacobian",
           "quat_multiply_jacobian_p",
           "quat_multiply_jacobian_q",
           "quat_conjugate_jacobian",
           "quat_normalize_jacobian",
           "quat_rotate_jacobian_q",
           "quat_rotate_jacobian_v",
           "dcm_to_quat_jacobian",
           "rotvec_to_quat_jacobian",
           "rotvec_to_dcm_jacobian",
           "rotvec_to_dcm_small_jacobian",
           "quat_to_rotvec_jacobian",
           "dcm_to_rotvec_jacobian",
           "euler_xyz_to_dcm_jacobian",
           "euler_xyz_to_quat_jacobian",
           "quat_to_euler_xyz_jacobian",
           "dcm_to_euler_xyz_jacobian",
           "euler_xzy_to_dcm_jacobian",
           "euler_xzy_to_quat_jacobian",
           "quat_to_euler_xzy_jacobian",
           "dcm_to_euler_xzy_jacobian",
           "euler_yxz_to_dcm_jacobian",
           "euler_yxz_to_quat_jacobian",
           "quat_to_euler_yxz_jacobian",
           "dcm_to_euler_yxz_jacobian",
           "euler_yzx_to_dcm_jacobian",
           "euler_yzx_to_quat_jacobian",
           "quat_to_euler_yzx_jacobian",
           "dcm_to_euler_yzx_jacobian",
           "euler_zxy_to_dcm_jacobian",
           "euler_zxy_to_quat_jacobian",
           "quat_to_euler_zxy_jacobian",
           "dcm_to_euler_zxy_jacobian",
           "euler_zyx_to_dcm_jacobian",
           "euler_zyx_to_quat_jacobian",
           "quat_to_euler_zyx_jacobian",
           "dcm_to_euler_zyx_jacobian",
           "euler_xyx_to_dcm_jacobian",
           "euler_xyx_to_quat_jacobian",
           "quat_to_euler_xyx_jacobian",
           "dcm_to_euler_xyx_jacobian",
           "euler_xzx_to_dcm_jacobian",
           "euler_xzx_to_quat_jacobian",
           "quat_to_euler_xzx_jacobian",
           "dcm_to_euler_xzx_jacobian",
           "euler_yxy_to_dcm_jacobian",
           "euler_yxy_to_quat_jacobian",
           "quat_to_euler_yxy_jacobian",
           "dcm_to_euler_yxy_jacobian",
           "euler_yzy_to_dcm_jacobian",
           "euler_yzy_to_quat_jacobian",
           "quat_to_euler_yzy_jacobian",
           "dcm_to_euler_yzy_jacobian",
           "euler_zxz_to_dcm_jacobian",
           "euler_zxz_to_quat_jacobian",
           "quat_to_euler_zxz_jacobian",
           "dcm_to_euler_zxz_jacobian",
           "euler_zyz_to_dcm_jacobian",
           "euler_zyz_to_quat_jacobian",
           "quat_to_euler_zyz_jacobian",
           "dcm_to_euler_zyz_jacobian",
           "rpy_to_dcm_jacobian",
           "rpy_to_quat_jacobian",
           "quat_to_rpy_jacobian",
           "dcm_to_rpy_jacobian",
           "att_to_dcm_jacobian",
           "dcm_to_att_jacobian",
           "quat_derivative_jacobian_q",
           "quat_derivative_jacobian_omega",
           "dcm_derivative_jacobian_R",
           "dcm_derivative_jacobian_omega",
           "quat_integrate_jacobian_q",
           "quat_integrate_jacobian_omega",
           "quat_integrate_jacobian_dt",
           "dcm_integrate_jacobian_R",
           "dcm_integrate_jacobian_omega",
           "dcm_integrate_jacobian_dt",
           "euler_xyz_rates_to_omega_jacobian_angles",
           "euler_xyz_rates_to_omega_jacobian_rates",
           "omega_to_euler_xyz_rates_jacobian_angles",
           "omega_to_euler_xyz_rates_jacobian_omega",
           "euler_xzy_rates_to_omega_jacobian_angles",
           "euler_xzy_rates_to_omega_jacobian_rates",
           "omega_to_euler_xzy_rates_jacobian_angles",
           "omega_to_euler_xzy_rates_jacobian_omega",
           "euler_yxz_rates_to_omega_jacobian_angles",
           "euler_yxz_rates_to_omega_jacobian_rates",
           "omega_to_euler_yxz_rates_jacobian_angles",
           "omega_to_euler_yxz_rates_jacobian_omega",
           "euler_yzx_rates_to_omega_jacobian_angles",
           "euler_yzx_rates_to_omega_jacobian_rates",
           "omega_to_euler_yzx_rates_jacobian_angles",
           "omega_to_euler_yzx_rates_jacobian_omega",
           "euler_zxy_rates_to_omega_jacobian_angles",
           "euler_zxy_rates_to_omega_jacobian_rates",
           "omega_to_euler_zxy_rates_jacobian_angles",
           "omega_to_euler_zxy_rates_jacobian_omega",
           "euler_zyx_rates_to_omega_jacobian_angles",
           "euler_zyx_rates_to_omega_jacobian_rates",
           "omega_to_euler_zyx_rates_jacobian_angles",
           "omega_to_euler_zyx_rates_jacobian_omega",
           "euler_xyx_rates_to_omega_jacobian_angles",
           "euler_xyx_rates_to_omega_jacobian_rates",
           "omega_to_euler_xyx_rates_jacobian_angles",
           "omega_to_euler_xyx_rates_jacobian_omega",
           "euler_xzx_rates_to_omega_jacobian_angles",
           "euler_xzx_rates_to_omega_jacobian_rates",
           "omega_to_euler_xzx_rates_jacobian_angles",
           "omega_to_euler_xzx_rates_jacobian_omega",
           "euler_yxy_rates_to_omega_jacobian_angles",
           "euler_yxy_rates_to_omega_jacobian_rates",
           "omega_to_euler_yxy_rates_jacobian_angles",
           "omega_to_euler_yxy_rates_jacobian_omega",
           "euler_yzy_rates_to_omega_jacobian_angles",
           "euler_yzy_rates_to_omega_jacobian_rates",
           "omega_to_euler_yzy_rates_jacobian_angles",
           "omega_to_euler_yzy_rates_jacobian_omega",
           "euler_zxz_rates_to_omega_jacobian_angles",
           "euler_zxz_rates_to_omega_jacobian_rates",
           "omega_to_euler_zxz_rates_jacobian_angles",
           "omega_to_euler_zxz_rates_jacobian_omega",
           "euler_zyz_rates_to_omega_jacobian_angles",
           "euler_zyz_rates_to_omega_jacobian_rates",
           "omega_to_euler_zyz_rates_jacobian_angles",
           "omega_to_euler_zyz_rates_jacobian_omega",
           "rpy_rates_to_omega_jacobian_rpy",
           "rpy_rates_to_omega_jacobian_rpy_rates",
           "omega_to_rpy_rates_jacobian_rpy",
           "omega_to_rpy_rates_jacobian_omega",
           "att_rates_to_omega_jacobian_att",
           "att_rates_to_omega_jacobian_att_rates",
           "omega_to_att_rates_jacobian_att",
           "omega_to_att_rates_jacobian_omega",
           "rotvec_derivative_jacobian_phi",
           "rotvec_derivative_jacobian_omega",
           "coning_rotvec_n1_jacobian",
           "coning_rotvec_n2_jacobian",
           "coning_rotvec_n3_jacobian",
           "coning_rotvec_n4_jacobian",
           "coning_rotvec_n5_jacobian",
           "coning_rotvec_n6_jacobian",
           "so3_right_jacobian_jacobian",
           "so3_left_jacobian_jacobian",
           "so3_right_jacobian_inv_jacobian",
           "so3_left_jacobian_inv_jacobian",
           "quat_boxplus_jacobian_q",
           "quat_boxplus_jacobian_dtheta",
           "dcm_boxplus_jacobian_R",
           "dcm_boxplus_jacobian_dtheta",
           "dcm_boxminus_jacobian_R1",
           "dcm_boxminus_jacobian_R0",
           "quat_inverse_rotate_jacobian_q",
           "quat_inverse_rotate_jacobian_v",
           "quat_angle_jacobian_q0",
           "quat_angle_jacobian_q1",
           "dcm_angle_jacobian_R0",
           "dcm_angle_jacobian_R1",
           "quat_slerp_jacobian_q0",
           "quat_slerp_jacobian_q1",
           "quat_slerp_jacobian_t",
           "quat_from_two_vectors_jacobian_a",
           "quat_from_two_vectors_jacobian_b",
           "dcm_orthonormalize_jacobian",
           "quat_to_dcm_tangent_jacobian",
           "quat_rotate_tangent_jacobian_q",
           "quat_to_rotvec_tangent_jacobian",
           "quat_to_euler_xyz_tangent_jacobian",
           "quat_to_euler_xzy_tangent_jacobian",
           "quat_to_euler_yxz_tangent_jacobian",
           "quat_to_euler_yzx_tangent_jacobian",
           "quat_to_euler_zxy_tangent_jacobian",
           "quat_to_euler_zyx_tangent_jacobian",
           "quat_to_euler_xyx_tangent_jacobian",
           "quat_to_euler_xzx_tangent_jacobian",
           "quat_to_euler_yxy_tangent_jacobian",
           "quat_to_euler_yzy_tangent_jacobian",
           "quat_to_euler_zxz_tangent_jacobian",
           "quat_to_euler_zyz_tangent_jacobian",
           "quat_to_rpy_tangent_jacobian",
           "quat_inverse_rotate_tangent_jacobian_q",
           ]
