"""The compiled backend of attitude.NAME: the gufuncs of the extension module
_attitude_ufunc (generated C, a unit per precision) behind the NumPy package's
input handling.

GENERATED FILE: written by `python -m derive` from
templates/ext/compiled.py.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
derivations in derive/.
Do not edit; change the derivation or the template and regenerate.

`load()` returns the extension module, or None with the reason (not built, or
built from other generated C than this package's: SOURCE_HASH differs).
Each wrapper takes a single rotation straight through the extension (`_one`)
and everything else through the NumPy package's `_load` (dtype policy, shape
and broadcasting errors) and the gufunc; a row outside the domain makes the
gufunc raise DomainError, and the NumPy function then raises the error that
names the row (it is the one that decides, also at the tolerance boundary).
"""
import importlib

from . import _numpy

SOURCE_HASH = "b3dc227e6e4d8955"
SIGNATURES = {
    "skew": "(3)->(3,3)",
    "rodrigues_rotate": "(3),(),(3)->(3)",
    "axis_angle_to_dcm": "(3),()->(3,3)",
    "axis_angle_to_quat": "(3),()->(4)",
    "quat_to_dcm": "(4)->(3,3)",
    "quat_multiply": "(4),(4)->(4)",
    "quat_conjugate": "(4)->(4)",
    "quat_normalize": "(4)->(4)",
    "quat_rotate": "(4),(3)->(3)",
    "dcm_to_quat": "(3,3)->(4)",
    "rotvec_to_quat": "(3)->(4)",
    "rotvec_to_dcm": "(3)->(3,3)",
    "rotvec_to_dcm_small": "(3)->(3,3)",
    "quat_to_rotvec": "(4)->(3)",
    "dcm_to_rotvec": "(3,3)->(3)",
    "euler_xyz_to_dcm": "(3)->(3,3)",
    "euler_xyz_to_quat": "(3)->(4)",
    "quat_to_euler_xyz": "(4)->(3)",
    "dcm_to_euler_xyz": "(3,3)->(3)",
    "euler_xzy_to_dcm": "(3)->(3,3)",
    "euler_xzy_to_quat": "(3)->(4)",
    "quat_to_euler_xzy": "(4)->(3)",
    "dcm_to_euler_xzy": "(3,3)->(3)",
    "euler_yxz_to_dcm": "(3)->(3,3)",
    "euler_yxz_to_quat": "(3)->(4)",
    "quat_to_euler_yxz": "(4)->(3)",
    "dcm_to_euler_yxz": "(3,3)->(3)",
    "euler_yzx_to_dcm": "(3)->(3,3)",
    "euler_yzx_to_quat": "(3)->(4)",
    "quat_to_euler_yzx": "(4)->(3)",
    "dcm_to_euler_yzx": "(3,3)->(3)",
    "euler_zxy_to_dcm": "(3)->(3,3)",
    "euler_zxy_to_quat": "(3)->(4)",
    "quat_to_euler_zxy": "(4)->(3)",
    "dcm_to_euler_zxy": "(3,3)->(3)",
    "euler_zyx_to_dcm": "(3)->(3,3)",
    "euler_zyx_to_quat": "(3)->(4)",
    "quat_to_euler_zyx": "(4)->(3)",
    "dcm_to_euler_zyx": "(3,3)->(3)",
    "euler_xyx_to_dcm": "(3)->(3,3)",
    "euler_xyx_to_quat": "(3)->(4)",
    "quat_to_euler_xyx": "(4)->(3)",
    "dcm_to_euler_xyx": "(3,3)->(3)",
    "euler_xzx_to_dcm": "(3)->(3,3)",
    "euler_xzx_to_quat": "(3)->(4)",
    "quat_to_euler_xzx": "(4)->(3)",
    "dcm_to_euler_xzx": "(3,3)->(3)",
    "euler_yxy_to_dcm": "(3)->(3,3)",
    "euler_yxy_to_quat": "(3)->(4)",
    "quat_to_euler_yxy": "(4)->(3)",
    "dcm_to_euler_yxy": "(3,3)->(3)",
    "euler_yzy_to_dcm": "(3)->(3,3)",
    "euler_yzy_to_quat": "(3)->(4)",
    "quat_to_euler_yzy": "(4)->(3)",
    "dcm_to_euler_yzy": "(3,3)->(3)",
    "euler_zxz_to_dcm": "(3)->(3,3)",
    "euler_zxz_to_quat": "(3)->(4)",
    "quat_to_euler_zxz": "(4)->(3)",
    "dcm_to_euler_zxz": "(3,3)->(3)",
    "euler_zyz_to_dcm": "(3)->(3,3)",
    "euler_zyz_to_quat": "(3)->(4)",
    "quat_to_euler_zyz": "(4)->(3)",
    "dcm_to_euler_zyz": "(3,3)->(3)",
    "rpy_to_dcm": "(3)->(3,3)",
    "rpy_to_quat": "(3)->(4)",
    "quat_to_rpy": "(4)->(3)",
    "dcm_to_rpy": "(3,3)->(3)",
    "att_to_dcm": "(3)->(3,3)",
    "dcm_to_att": "(3,3)->(3)",
    "quat_derivative": "(4),(3)->(4)",
    "dcm_derivative": "(3,3),(3)->(3,3)",
    "quat_integrate": "(4),(3),()->(4)",
    "dcm_integrate": "(3,3),(3),()->(3,3)",
    "euler_xyz_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_xyz_rates": "(3),(3)->(3)",
    "euler_xzy_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_xzy_rates": "(3),(3)->(3)",
    "euler_yxz_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_yxz_rates": "(3),(3)->(3)",
    "euler_yzx_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_yzx_rates": "(3),(3)->(3)",
    "euler_zxy_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_zxy_rates": "(3),(3)->(3)",
    "euler_zyx_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_zyx_rates": "(3),(3)->(3)",
    "euler_xyx_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_xyx_rates": "(3),(3)->(3)",
    "euler_xzx_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_xzx_rates": "(3),(3)->(3)",
    "euler_yxy_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_yxy_rates": "(3),(3)->(3)",
    "euler_yzy_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_yzy_rates": "(3),(3)->(3)",
    "euler_zxz_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_zxz_rates": "(3),(3)->(3)",
    "euler_zyz_rates_to_omega": "(3),(3)->(3)",
    "omega_to_euler_zyz_rates": "(3),(3)->(3)",
    "rpy_rates_to_omega": "(3),(3)->(3)",
    "omega_to_rpy_rates": "(3),(3)->(3)",
    "att_rates_to_omega": "(3),(3)->(3)",
    "omega_to_att_rates": "(3),(3)->(3)",
    "rotvec_derivative": "(3),(3)->(3)",
    "coning_rotvec_n1": "(1,3)->(3)",
    "coning_rotvec_n2": "(2,3)->(3)",
    "coning_rotvec_n3": "(3,3)->(3)",
    "coning_rotvec_n4": "(4,3)->(3)",
    "coning_rotvec_n5": "(5,3)->(3)",
    "coning_rotvec_n6": "(6,3)->(3)",
    "so3_right_jacobian": "(3)->(3,3)",
    "so3_left_jacobian": "(3)->(3,3)",
    "so3_right_jacobian_inv": "(3)->(3,3)",
    "so3_left_jacobian_inv": "(3)->(3,3)",
    "quat_boxplus": "(4),(3)->(4)",
    "quat_boxminus": "(4),(4)->(3)",
    "dcm_boxplus": "(3,3),(3)->(3,3)",
    "dcm_boxminus": "(3,3),(3,3)->(3)",
    "quat_boxminus_jacobian_q1": "(4),(4)->(3,3)",
    "quat_boxminus_jacobian_q0": "(4),(4)->(3,3)",
    "quat_inverse_rotate": "(4),(3)->(3)",
    "quat_angle": "(4),(4)->()",
    "dcm_angle": "(3,3),(3,3)->()",
    "quat_slerp": "(4),(4),()->(4)",
    "quat_from_two_vectors": "(3),(3)->(4)",
    "dcm_orthonormalize": "(3,3)->(3,3)",
    "skew_jacobian": "(3)->(9,3)",
    "rodrigues_rotate_jacobian_k": "(3),(),(3)->(3,3)",
    "rodrigues_rotate_jacobian_theta": "(3),(),(3)->(3,1)",
    "rodrigues_rotate_jacobian_v": "(3),(),(3)->(3,3)",
    "axis_angle_to_dcm_jacobian_k": "(3),()->(9,3)",
    "axis_angle_to_dcm_jacobian_theta": "(3),()->(9,1)",
    "axis_angle_to_quat_jacobian_k": "(3),()->(4,3)",
    "axis_angle_to_quat_jacobian_theta": "(3),()->(4,1)",
    "quat_to_dcm_jacobian": "(4)->(9,4)",
    "quat_multiply_jacobian_p": "(4),(4)->(4,4)",
    "quat_multiply_jacobian_q": "(4),(4)->(4,4)",
    "quat_conjugate_jacobian": "(4)->(4,4)",
    "quat_normalize_jacobian": "(4)->(4,4)",
    "quat_rotate_jacobian_q": "(4),(3)->(3,4)",
    "quat_rotate_jacobian_v": "(4),(3)->(3,3)",
    "dcm_to_quat_jacobian": "(3,3)->(4,9)",
    "rotvec_to_quat_jacobian": "(3)->(4,3)",
    "rotvec_to_dcm_jacobian": "(3)->(9,3)",
    "rotvec_to_dcm_small_jacobian": "(3)->(9,3)",
    "quat_to_rotvec_jacobian": "(4)->(3,4)",
    "dcm_to_rotvec_jacobian": "(3,3)->(3,9)",
    "euler_xyz_to_dcm_jacobian": "(3)->(9,3)",
    "euler_xyz_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_xyz_jacobian": "(4)->(3,4)",
    "dcm_to_euler_xyz_jacobian": "(3,3)->(3,9)",
    "euler_xzy_to_dcm_jacobian": "(3)->(9,3)",
    "euler_xzy_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_xzy_jacobian": "(4)->(3,4)",
    "dcm_to_euler_xzy_jacobian": "(3,3)->(3,9)",
    "euler_yxz_to_dcm_jacobian": "(3)->(9,3)",
    "euler_yxz_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_yxz_jacobian": "(4)->(3,4)",
    "dcm_to_euler_yxz_jacobian": "(3,3)->(3,9)",
    "euler_yzx_to_dcm_jacobian": "(3)->(9,3)",
    "euler_yzx_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_yzx_jacobian": "(4)->(3,4)",
    "dcm_to_euler_yzx_jacobian": "(3,3)->(3,9)",
    "euler_zxy_to_dcm_jacobian": "(3)->(9,3)",
    "euler_zxy_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_zxy_jacobian": "(4)->(3,4)",
    "dcm_to_euler_zxy_jacobian": "(3,3)->(3,9)",
    "euler_zyx_to_dcm_jacobian": "(3)->(9,3)",
    "euler_zyx_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_zyx_jacobian": "(4)->(3,4)",
    "dcm_to_euler_zyx_jacobian": "(3,3)->(3,9)",
    "euler_xyx_to_dcm_jacobian": "(3)->(9,3)",
    "euler_xyx_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_xyx_jacobian": "(4)->(3,4)",
    "dcm_to_euler_xyx_jacobian": "(3,3)->(3,9)",
    "euler_xzx_to_dcm_jacobian": "(3)->(9,3)",
    "euler_xzx_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_xzx_jacobian": "(4)->(3,4)",
    "dcm_to_euler_xzx_jacobian": "(3,3)->(3,9)",
    "euler_yxy_to_dcm_jacobian": "(3)->(9,3)",
    "euler_yxy_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_yxy_jacobian": "(4)->(3,4)",
    "dcm_to_euler_yxy_jacobian": "(3,3)->(3,9)",
    "euler_yzy_to_dcm_jacobian": "(3)->(9,3)",
    "euler_yzy_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_yzy_jacobian": "(4)->(3,4)",
    "dcm_to_euler_yzy_jacobian": "(3,3)->(3,9)",
    "euler_zxz_to_dcm_jacobian": "(3)->(9,3)",
    "euler_zxz_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_zxz_jacobian": "(4)->(3,4)",
    "dcm_to_euler_zxz_jacobian": "(3,3)->(3,9)",
    "euler_zyz_to_dcm_jacobian": "(3)->(9,3)",
    "euler_zyz_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_euler_zyz_jacobian": "(4)->(3,4)",
    "dcm_to_euler_zyz_jacobian": "(3,3)->(3,9)",
    "rpy_to_dcm_jacobian": "(3)->(9,3)",
    "rpy_to_quat_jacobian": "(3)->(4,3)",
    "quat_to_rpy_jacobian": "(4)->(3,4)",
    "dcm_to_rpy_jacobian": "(3,3)->(3,9)",
    "att_to_dcm_jacobian": "(3)->(9,3)",
    "dcm_to_att_jacobian": "(3,3)->(3,9)",
    "quat_derivative_jacobian_q": "(4),(3)->(4,4)",
    "quat_derivative_jacobian_omega": "(4),(3)->(4,3)",
    "dcm_derivative_jacobian_R": "(3,3),(3)->(9,9)",
    "dcm_derivative_jacobian_omega": "(3,3),(3)->(9,3)",
    "quat_integrate_jacobian_q": "(4),(3),()->(4,4)",
    "quat_integrate_jacobian_omega": "(4),(3),()->(4,3)",
    "quat_integrate_jacobian_dt": "(4),(3),()->(4,1)",
    "dcm_integrate_jacobian_R": "(3,3),(3),()->(9,9)",
    "dcm_integrate_jacobian_omega": "(3,3),(3),()->(9,3)",
    "dcm_integrate_jacobian_dt": "(3,3),(3),()->(9,1)",
    "euler_xyz_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_xyz_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_xyz_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_xyz_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_xzy_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_xzy_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_xzy_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_xzy_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_yxz_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_yxz_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_yxz_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_yxz_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_yzx_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_yzx_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_yzx_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_yzx_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_zxy_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_zxy_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_zxy_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_zxy_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_zyx_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_zyx_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_zyx_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_zyx_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_xyx_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_xyx_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_xyx_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_xyx_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_xzx_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_xzx_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_xzx_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_xzx_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_yxy_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_yxy_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_yxy_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_yxy_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_yzy_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_yzy_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_yzy_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_yzy_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_zxz_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_zxz_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_zxz_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_zxz_rates_jacobian_omega": "(3),(3)->(3,3)",
    "euler_zyz_rates_to_omega_jacobian_angles": "(3),(3)->(3,3)",
    "euler_zyz_rates_to_omega_jacobian_rates": "(3),(3)->(3,3)",
    "omega_to_euler_zyz_rates_jacobian_angles": "(3),(3)->(3,3)",
    "omega_to_euler_zyz_rates_jacobian_omega": "(3),(3)->(3,3)",
    "rpy_rates_to_omega_jacobian_rpy": "(3),(3)->(3,3)",
    "rpy_rates_to_omega_jacobian_rpy_rates": "(3),(3)->(3,3)",
    "omega_to_rpy_rates_jacobian_rpy": "(3),(3)->(3,3)",
    "omega_to_rpy_rates_jacobian_omega": "(3),(3)->(3,3)",
    "att_rates_to_omega_jacobian_att": "(3),(3)->(3,3)",
    "att_rates_to_omega_jacobian_att_rates": "(3),(3)->(3,3)",
    "omega_to_att_rates_jacobian_att": "(3),(3)->(3,3)",
    "omega_to_att_rates_jacobian_omega": "(3),(3)->(3,3)",
    "rotvec_derivative_jacobian_phi": "(3),(3)->(3,3)",
    "rotvec_derivative_jacobian_omega": "(3),(3)->(3,3)",
    "coning_rotvec_n1_jacobian": "(1,3)->(3,3)",
    "coning_rotvec_n2_jacobian": "(2,3)->(3,6)",
    "coning_rotvec_n3_jacobian": "(3,3)->(3,9)",
    "coning_rotvec_n4_jacobian": "(4,3)->(3,12)",
    "coning_rotvec_n5_jacobian": "(5,3)->(3,15)",
    "coning_rotvec_n6_jacobian": "(6,3)->(3,18)",
    "so3_right_jacobian_jacobian": "(3)->(9,3)",
    "so3_left_jacobian_jacobian": "(3)->(9,3)",
    "so3_right_jacobian_inv_jacobian": "(3)->(9,3)",
    "so3_left_jacobian_inv_jacobian": "(3)->(9,3)",
    "quat_boxplus_jacobian_q": "(4),(3)->(4,4)",
    "quat_boxplus_jacobian_dtheta": "(4),(3)->(4,3)",
    "dcm_boxplus_jacobian_R": "(3,3),(3)->(9,9)",
    "dcm_boxplus_jacobian_dtheta": "(3,3),(3)->(9,3)",
    "dcm_boxminus_jacobian_R1": "(3,3),(3,3)->(3,9)",
    "dcm_boxminus_jacobian_R0": "(3,3),(3,3)->(3,9)",
    "quat_inverse_rotate_jacobian_q": "(4),(3)->(3,4)",
    "quat_inverse_rotate_jacobian_v": "(4),(3)->(3,3)",
    "quat_angle_jacobian_q0": "(4),(4)->(1,4)",
    "quat_angle_jacobian_q1": "(4),(4)->(1,4)",
    "dcm_angle_jacobian_R0": "(3,3),(3,3)->(1,9)",
    "dcm_angle_jacobian_R1": "(3,3),(3,3)->(1,9)",
    "quat_slerp_jacobian_q0": "(4),(4),()->(4,4)",
    "quat_slerp_jacobian_q1": "(4),(4),()->(4,4)",
    "quat_slerp_jacobian_t": "(4),(4),()->(4,1)",
    "quat_from_two_vectors_jacobian_a": "(3),(3)->(4,3)",
    "quat_from_two_vectors_jacobian_b": "(3),(3)->(4,3)",
    "dcm_orthonormalize_jacobian": "(3,3)->(9,9)",
    "quat_to_dcm_tangent_jacobian": "(4)->(9,3)",
    "quat_rotate_tangent_jacobian_q": "(4),(3)->(3,3)",
    "quat_to_rotvec_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_xyz_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_xzy_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_yxz_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_yzx_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_zxy_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_zyx_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_xyx_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_xzx_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_yxy_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_yzy_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_zxz_tangent_jacobian": "(4)->(3,3)",
    "quat_to_euler_zyz_tangent_jacobian": "(4)->(3,3)",
    "quat_to_rpy_tangent_jacobian": "(4)->(3,3)",
    "quat_inverse_rotate_tangent_jacobian_q": "(4),(3)->(3,3)",
}


def load():
    """(extension module, None) or (None, why the compiled backend is unavailable)."""
    try:
        ext = importlib.import_module("_attitude_ufunc")
    except ImportError as e:
        return None, f"extension _attitude_ufunc not importable ({e})"
    if getattr(ext, "SOURCE_HASH", None) != SOURCE_HASH:
        return None, (f"extension {ext.__file__} was built from other generated C (hash "
                      f"{getattr(ext, 'SOURCE_HASH', None)}, package {SOURCE_HASH}); rebuild it: pip install -e .")
    return ext, None


def wrappers(ext):
    """{name: attitude.NAME on the compiled backend}."""
    one, call, domain_error = ext._one, ext._call, ext.DomainError

    def general(spec, gufunc, fallback, args, tol, has_tol):
        arrays, dt, _ = _numpy._load(spec, args)
        if has_tol and tol is not None:
            tol = _numpy._tols(tol, dt)[0]
        try:
            return call(gufunc, tol, *[a.astype(dt, copy=False) for a in arrays])
        except domain_error:
            return fallback(*args, tol=tol) if has_tol else fallback(*args)

    out = {}

    def skew(v):
        r = one(0, None, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_skew, ext.skew, _numpy.skew, (v,), None, False)
        return r
    out["skew"] = skew

    def rodrigues_rotate(k, theta, v, *, tol=None):
        r = one(1, tol, k, theta, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rodrigues_rotate, ext.rodrigues_rotate, _numpy.rodrigues_rotate, (k, theta, v,), tol, True)
        return r
    out["rodrigues_rotate"] = rodrigues_rotate

    def axis_angle_to_dcm(k, theta, *, tol=None):
        r = one(2, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_dcm, ext.axis_angle_to_dcm, _numpy.axis_angle_to_dcm, (k, theta,), tol, True)
        return r
    out["axis_angle_to_dcm"] = axis_angle_to_dcm

    def axis_angle_to_quat(k, theta, *, tol=None):
        r = one(3, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_quat, ext.axis_angle_to_quat, _numpy.axis_angle_to_quat, (k, theta,), tol, True)
        return r
    out["axis_angle_to_quat"] = axis_angle_to_quat

    def quat_to_dcm(q, *, tol=None):
        r = one(4, tol, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_dcm, ext.quat_to_dcm, _numpy.quat_to_dcm, (q,), tol, True)
        return r
    out["quat_to_dcm"] = quat_to_dcm

    def quat_multiply(p, q):
        r = one(5, None, p, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_multiply, ext.quat_multiply, _numpy.quat_multiply, (p, q,), None, False)
        return r
    out["quat_multiply"] = quat_multiply

    def quat_conjugate(q):
        r = one(6, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_conjugate, ext.quat_conjugate, _numpy.quat_conjugate, (q,), None, False)
        return r
    out["quat_conjugate"] = quat_conjugate

    def quat_normalize(q):
        r = one(7, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_normalize, ext.quat_normalize, _numpy.quat_normalize, (q,), None, False)
        return r
    out["quat_normalize"] = quat_normalize

    def quat_rotate(q, v, *, tol=None):
        r = one(8, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_rotate, ext.quat_rotate, _numpy.quat_rotate, (q, v,), tol, True)
        return r
    out["quat_rotate"] = quat_rotate

    def dcm_to_quat(R, *, tol=None):
        r = one(9, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_quat, ext.dcm_to_quat, _numpy.dcm_to_quat, (R,), tol, True)
        return r
    out["dcm_to_quat"] = dcm_to_quat

    def rotvec_to_quat(phi):
        r = one(10, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_quat, ext.rotvec_to_quat, _numpy.rotvec_to_quat, (phi,), None, False)
        return r
    out["rotvec_to_quat"] = rotvec_to_quat

    def rotvec_to_dcm(phi):
        r = one(11, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_dcm, ext.rotvec_to_dcm, _numpy.rotvec_to_dcm, (phi,), None, False)
        return r
    out["rotvec_to_dcm"] = rotvec_to_dcm

    def rotvec_to_dcm_small(phi):
        r = one(12, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_dcm_small, ext.rotvec_to_dcm_small, _numpy.rotvec_to_dcm_small, (phi,), None, False)
        return r
    out["rotvec_to_dcm_small"] = rotvec_to_dcm_small

    def quat_to_rotvec(q):
        r = one(13, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rotvec, ext.quat_to_rotvec, _numpy.quat_to_rotvec, (q,), None, False)
        return r
    out["quat_to_rotvec"] = quat_to_rotvec

    def dcm_to_rotvec(R, *, tol=None):
        r = one(14, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_rotvec, ext.dcm_to_rotvec, _numpy.dcm_to_rotvec, (R,), tol, True)
        return r
    out["dcm_to_rotvec"] = dcm_to_rotvec

    def euler_xyz_to_dcm(angles):
        r = one(15, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_to_dcm, ext.euler_xyz_to_dcm, _numpy.euler_xyz_to_dcm, (angles,), None, False)
        return r
    out["euler_xyz_to_dcm"] = euler_xyz_to_dcm

    def euler_xyz_to_quat(angles):
        r = one(16, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_to_quat, ext.euler_xyz_to_quat, _numpy.euler_xyz_to_quat, (angles,), None, False)
        return r
    out["euler_xyz_to_quat"] = euler_xyz_to_quat

    def quat_to_euler_xyz(q):
        r = one(17, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyz, ext.quat_to_euler_xyz, _numpy.quat_to_euler_xyz, (q,), None, False)
        return r
    out["quat_to_euler_xyz"] = quat_to_euler_xyz

    def dcm_to_euler_xyz(R, *, tol=None):
        r = one(18, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xyz, ext.dcm_to_euler_xyz, _numpy.dcm_to_euler_xyz, (R,), tol, True)
        return r
    out["dcm_to_euler_xyz"] = dcm_to_euler_xyz

    def euler_xzy_to_dcm(angles):
        r = one(19, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_to_dcm, ext.euler_xzy_to_dcm, _numpy.euler_xzy_to_dcm, (angles,), None, False)
        return r
    out["euler_xzy_to_dcm"] = euler_xzy_to_dcm

    def euler_xzy_to_quat(angles):
        r = one(20, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_to_quat, ext.euler_xzy_to_quat, _numpy.euler_xzy_to_quat, (angles,), None, False)
        return r
    out["euler_xzy_to_quat"] = euler_xzy_to_quat

    def quat_to_euler_xzy(q):
        r = one(21, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzy, ext.quat_to_euler_xzy, _numpy.quat_to_euler_xzy, (q,), None, False)
        return r
    out["quat_to_euler_xzy"] = quat_to_euler_xzy

    def dcm_to_euler_xzy(R, *, tol=None):
        r = one(22, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xzy, ext.dcm_to_euler_xzy, _numpy.dcm_to_euler_xzy, (R,), tol, True)
        return r
    out["dcm_to_euler_xzy"] = dcm_to_euler_xzy

    def euler_yxz_to_dcm(angles):
        r = one(23, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_to_dcm, ext.euler_yxz_to_dcm, _numpy.euler_yxz_to_dcm, (angles,), None, False)
        return r
    out["euler_yxz_to_dcm"] = euler_yxz_to_dcm

    def euler_yxz_to_quat(angles):
        r = one(24, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_to_quat, ext.euler_yxz_to_quat, _numpy.euler_yxz_to_quat, (angles,), None, False)
        return r
    out["euler_yxz_to_quat"] = euler_yxz_to_quat

    def quat_to_euler_yxz(q):
        r = one(25, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxz, ext.quat_to_euler_yxz, _numpy.quat_to_euler_yxz, (q,), None, False)
        return r
    out["quat_to_euler_yxz"] = quat_to_euler_yxz

    def dcm_to_euler_yxz(R, *, tol=None):
        r = one(26, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yxz, ext.dcm_to_euler_yxz, _numpy.dcm_to_euler_yxz, (R,), tol, True)
        return r
    out["dcm_to_euler_yxz"] = dcm_to_euler_yxz

    def euler_yzx_to_dcm(angles):
        r = one(27, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_to_dcm, ext.euler_yzx_to_dcm, _numpy.euler_yzx_to_dcm, (angles,), None, False)
        return r
    out["euler_yzx_to_dcm"] = euler_yzx_to_dcm

    def euler_yzx_to_quat(angles):
        r = one(28, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_to_quat, ext.euler_yzx_to_quat, _numpy.euler_yzx_to_quat, (angles,), None, False)
        return r
    out["euler_yzx_to_quat"] = euler_yzx_to_quat

    def quat_to_euler_yzx(q):
        r = one(29, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzx, ext.quat_to_euler_yzx, _numpy.quat_to_euler_yzx, (q,), None, False)
        return r
    out["quat_to_euler_yzx"] = quat_to_euler_yzx

    def dcm_to_euler_yzx(R, *, tol=None):
        r = one(30, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yzx, ext.dcm_to_euler_yzx, _numpy.dcm_to_euler_yzx, (R,), tol, True)
        return r
    out["dcm_to_euler_yzx"] = dcm_to_euler_yzx

    def euler_zxy_to_dcm(angles):
        r = one(31, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_to_dcm, ext.euler_zxy_to_dcm, _numpy.euler_zxy_to_dcm, (angles,), None, False)
        return r
    out["euler_zxy_to_dcm"] = euler_zxy_to_dcm

    def euler_zxy_to_quat(angles):
        r = one(32, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_to_quat, ext.euler_zxy_to_quat, _numpy.euler_zxy_to_quat, (angles,), None, False)
        return r
    out["euler_zxy_to_quat"] = euler_zxy_to_quat

    def quat_to_euler_zxy(q):
        r = one(33, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxy, ext.quat_to_euler_zxy, _numpy.quat_to_euler_zxy, (q,), None, False)
        return r
    out["quat_to_euler_zxy"] = quat_to_euler_zxy

    def dcm_to_euler_zxy(R, *, tol=None):
        r = one(34, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zxy, ext.dcm_to_euler_zxy, _numpy.dcm_to_euler_zxy, (R,), tol, True)
        return r
    out["dcm_to_euler_zxy"] = dcm_to_euler_zxy

    def euler_zyx_to_dcm(angles):
        r = one(35, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_to_dcm, ext.euler_zyx_to_dcm, _numpy.euler_zyx_to_dcm, (angles,), None, False)
        return r
    out["euler_zyx_to_dcm"] = euler_zyx_to_dcm

    def euler_zyx_to_quat(angles):
        r = one(36, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_to_quat, ext.euler_zyx_to_quat, _numpy.euler_zyx_to_quat, (angles,), None, False)
        return r
    out["euler_zyx_to_quat"] = euler_zyx_to_quat

    def quat_to_euler_zyx(q):
        r = one(37, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyx, ext.quat_to_euler_zyx, _numpy.quat_to_euler_zyx, (q,), None, False)
        return r
    out["quat_to_euler_zyx"] = quat_to_euler_zyx

    def dcm_to_euler_zyx(R, *, tol=None):
        r = one(38, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zyx, ext.dcm_to_euler_zyx, _numpy.dcm_to_euler_zyx, (R,), tol, True)
        return r
    out["dcm_to_euler_zyx"] = dcm_to_euler_zyx

    def euler_xyx_to_dcm(angles):
        r = one(39, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_to_dcm, ext.euler_xyx_to_dcm, _numpy.euler_xyx_to_dcm, (angles,), None, False)
        return r
    out["euler_xyx_to_dcm"] = euler_xyx_to_dcm

    def euler_xyx_to_quat(angles):
        r = one(40, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_to_quat, ext.euler_xyx_to_quat, _numpy.euler_xyx_to_quat, (angles,), None, False)
        return r
    out["euler_xyx_to_quat"] = euler_xyx_to_quat

    def quat_to_euler_xyx(q):
        r = one(41, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyx, ext.quat_to_euler_xyx, _numpy.quat_to_euler_xyx, (q,), None, False)
        return r
    out["quat_to_euler_xyx"] = quat_to_euler_xyx

    def dcm_to_euler_xyx(R, *, tol=None):
        r = one(42, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xyx, ext.dcm_to_euler_xyx, _numpy.dcm_to_euler_xyx, (R,), tol, True)
        return r
    out["dcm_to_euler_xyx"] = dcm_to_euler_xyx

    def euler_xzx_to_dcm(angles):
        r = one(43, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_to_dcm, ext.euler_xzx_to_dcm, _numpy.euler_xzx_to_dcm, (angles,), None, False)
        return r
    out["euler_xzx_to_dcm"] = euler_xzx_to_dcm

    def euler_xzx_to_quat(angles):
        r = one(44, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_to_quat, ext.euler_xzx_to_quat, _numpy.euler_xzx_to_quat, (angles,), None, False)
        return r
    out["euler_xzx_to_quat"] = euler_xzx_to_quat

    def quat_to_euler_xzx(q):
        r = one(45, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzx, ext.quat_to_euler_xzx, _numpy.quat_to_euler_xzx, (q,), None, False)
        return r
    out["quat_to_euler_xzx"] = quat_to_euler_xzx

    def dcm_to_euler_xzx(R, *, tol=None):
        r = one(46, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xzx, ext.dcm_to_euler_xzx, _numpy.dcm_to_euler_xzx, (R,), tol, True)
        return r
    out["dcm_to_euler_xzx"] = dcm_to_euler_xzx

    def euler_yxy_to_dcm(angles):
        r = one(47, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_to_dcm, ext.euler_yxy_to_dcm, _numpy.euler_yxy_to_dcm, (angles,), None, False)
        return r
    out["euler_yxy_to_dcm"] = euler_yxy_to_dcm

    def euler_yxy_to_quat(angles):
        r = one(48, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_to_quat, ext.euler_yxy_to_quat, _numpy.euler_yxy_to_quat, (angles,), None, False)
        return r
    out["euler_yxy_to_quat"] = euler_yxy_to_quat

    def quat_to_euler_yxy(q):
        r = one(49, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxy, ext.quat_to_euler_yxy, _numpy.quat_to_euler_yxy, (q,), None, False)
        return r
    out["quat_to_euler_yxy"] = quat_to_euler_yxy

    def dcm_to_euler_yxy(R, *, tol=None):
        r = one(50, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yxy, ext.dcm_to_euler_yxy, _numpy.dcm_to_euler_yxy, (R,), tol, True)
        return r
    out["dcm_to_euler_yxy"] = dcm_to_euler_yxy

    def euler_yzy_to_dcm(angles):
        r = one(51, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_to_dcm, ext.euler_yzy_to_dcm, _numpy.euler_yzy_to_dcm, (angles,), None, False)
        return r
    out["euler_yzy_to_dcm"] = euler_yzy_to_dcm

    def euler_yzy_to_quat(angles):
        r = one(52, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_to_quat, ext.euler_yzy_to_quat, _numpy.euler_yzy_to_quat, (angles,), None, False)
        return r
    out["euler_yzy_to_quat"] = euler_yzy_to_quat

    def quat_to_euler_yzy(q):
        r = one(53, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzy, ext.quat_to_euler_yzy, _numpy.quat_to_euler_yzy, (q,), None, False)
        return r
    out["quat_to_euler_yzy"] = quat_to_euler_yzy

    def dcm_to_euler_yzy(R, *, tol=None):
        r = one(54, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yzy, ext.dcm_to_euler_yzy, _numpy.dcm_to_euler_yzy, (R,), tol, True)
        return r
    out["dcm_to_euler_yzy"] = dcm_to_euler_yzy

    def euler_zxz_to_dcm(angles):
        r = one(55, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_to_dcm, ext.euler_zxz_to_dcm, _numpy.euler_zxz_to_dcm, (angles,), None, False)
        return r
    out["euler_zxz_to_dcm"] = euler_zxz_to_dcm

    def euler_zxz_to_quat(angles):
        r = one(56, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_to_quat, ext.euler_zxz_to_quat, _numpy.euler_zxz_to_quat, (angles,), None, False)
        return r
    out["euler_zxz_to_quat"] = euler_zxz_to_quat

    def quat_to_euler_zxz(q):
        r = one(57, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxz, ext.quat_to_euler_zxz, _numpy.quat_to_euler_zxz, (q,), None, False)
        return r
    out["quat_to_euler_zxz"] = quat_to_euler_zxz

    def dcm_to_euler_zxz(R, *, tol=None):
        r = one(58, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zxz, ext.dcm_to_euler_zxz, _numpy.dcm_to_euler_zxz, (R,), tol, True)
        return r
    out["dcm_to_euler_zxz"] = dcm_to_euler_zxz

    def euler_zyz_to_dcm(angles):
        r = one(59, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_to_dcm, ext.euler_zyz_to_dcm, _numpy.euler_zyz_to_dcm, (angles,), None, False)
        return r
    out["euler_zyz_to_dcm"] = euler_zyz_to_dcm

    def euler_zyz_to_quat(angles):
        r = one(60, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_to_quat, ext.euler_zyz_to_quat, _numpy.euler_zyz_to_quat, (angles,), None, False)
        return r
    out["euler_zyz_to_quat"] = euler_zyz_to_quat

    def quat_to_euler_zyz(q):
        r = one(61, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyz, ext.quat_to_euler_zyz, _numpy.quat_to_euler_zyz, (q,), None, False)
        return r
    out["quat_to_euler_zyz"] = quat_to_euler_zyz

    def dcm_to_euler_zyz(R, *, tol=None):
        r = one(62, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zyz, ext.dcm_to_euler_zyz, _numpy.dcm_to_euler_zyz, (R,), tol, True)
        return r
    out["dcm_to_euler_zyz"] = dcm_to_euler_zyz

    def rpy_to_dcm(rpy):
        r = one(63, None, rpy)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_to_dcm, ext.rpy_to_dcm, _numpy.rpy_to_dcm, (rpy,), None, False)
        return r
    out["rpy_to_dcm"] = rpy_to_dcm

    def rpy_to_quat(rpy):
        r = one(64, None, rpy)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_to_quat, ext.rpy_to_quat, _numpy.rpy_to_quat, (rpy,), None, False)
        return r
    out["rpy_to_quat"] = rpy_to_quat

    def quat_to_rpy(q):
        r = one(65, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rpy, ext.quat_to_rpy, _numpy.quat_to_rpy, (q,), None, False)
        return r
    out["quat_to_rpy"] = quat_to_rpy

    def dcm_to_rpy(R, *, tol=None):
        r = one(66, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_rpy, ext.dcm_to_rpy, _numpy.dcm_to_rpy, (R,), tol, True)
        return r
    out["dcm_to_rpy"] = dcm_to_rpy

    def att_to_dcm(att):
        r = one(67, None, att)
        if r is NotImplemented:
            r = general(_numpy._SPEC_att_to_dcm, ext.att_to_dcm, _numpy.att_to_dcm, (att,), None, False)
        return r
    out["att_to_dcm"] = att_to_dcm

    def dcm_to_att(R, *, tol=None):
        r = one(68, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_att, ext.dcm_to_att, _numpy.dcm_to_att, (R,), tol, True)
        return r
    out["dcm_to_att"] = dcm_to_att

    def quat_derivative(q, omega):
        r = one(69, None, q, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_derivative, ext.quat_derivative, _numpy.quat_derivative, (q, omega,), None, False)
        return r
    out["quat_derivative"] = quat_derivative

    def dcm_derivative(R, omega):
        r = one(70, None, R, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_derivative, ext.dcm_derivative, _numpy.dcm_derivative, (R, omega,), None, False)
        return r
    out["dcm_derivative"] = dcm_derivative

    def quat_integrate(q, omega, dt, *, tol=None):
        r = one(71, tol, q, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_integrate, ext.quat_integrate, _numpy.quat_integrate, (q, omega, dt,), tol, True)
        return r
    out["quat_integrate"] = quat_integrate

    def dcm_integrate(R, omega, dt, *, tol=None):
        r = one(72, tol, R, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_integrate, ext.dcm_integrate, _numpy.dcm_integrate, (R, omega, dt,), tol, True)
        return r
    out["dcm_integrate"] = dcm_integrate

    def euler_xyz_rates_to_omega(angles, rates):
        r = one(73, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_rates_to_omega, ext.euler_xyz_rates_to_omega, _numpy.euler_xyz_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_xyz_rates_to_omega"] = euler_xyz_rates_to_omega

    def omega_to_euler_xyz_rates(angles, omega):
        r = one(74, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyz_rates, ext.omega_to_euler_xyz_rates, _numpy.omega_to_euler_xyz_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyz_rates"] = omega_to_euler_xyz_rates

    def euler_xzy_rates_to_omega(angles, rates):
        r = one(75, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_rates_to_omega, ext.euler_xzy_rates_to_omega, _numpy.euler_xzy_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_xzy_rates_to_omega"] = euler_xzy_rates_to_omega

    def omega_to_euler_xzy_rates(angles, omega):
        r = one(76, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzy_rates, ext.omega_to_euler_xzy_rates, _numpy.omega_to_euler_xzy_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzy_rates"] = omega_to_euler_xzy_rates

    def euler_yxz_rates_to_omega(angles, rates):
        r = one(77, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_rates_to_omega, ext.euler_yxz_rates_to_omega, _numpy.euler_yxz_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_yxz_rates_to_omega"] = euler_yxz_rates_to_omega

    def omega_to_euler_yxz_rates(angles, omega):
        r = one(78, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxz_rates, ext.omega_to_euler_yxz_rates, _numpy.omega_to_euler_yxz_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxz_rates"] = omega_to_euler_yxz_rates

    def euler_yzx_rates_to_omega(angles, rates):
        r = one(79, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_rates_to_omega, ext.euler_yzx_rates_to_omega, _numpy.euler_yzx_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_yzx_rates_to_omega"] = euler_yzx_rates_to_omega

    def omega_to_euler_yzx_rates(angles, omega):
        r = one(80, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzx_rates, ext.omega_to_euler_yzx_rates, _numpy.omega_to_euler_yzx_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzx_rates"] = omega_to_euler_yzx_rates

    def euler_zxy_rates_to_omega(angles, rates):
        r = one(81, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_rates_to_omega, ext.euler_zxy_rates_to_omega, _numpy.euler_zxy_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_zxy_rates_to_omega"] = euler_zxy_rates_to_omega

    def omega_to_euler_zxy_rates(angles, omega):
        r = one(82, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxy_rates, ext.omega_to_euler_zxy_rates, _numpy.omega_to_euler_zxy_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxy_rates"] = omega_to_euler_zxy_rates

    def euler_zyx_rates_to_omega(angles, rates):
        r = one(83, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_rates_to_omega, ext.euler_zyx_rates_to_omega, _numpy.euler_zyx_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_zyx_rates_to_omega"] = euler_zyx_rates_to_omega

    def omega_to_euler_zyx_rates(angles, omega):
        r = one(84, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyx_rates, ext.omega_to_euler_zyx_rates, _numpy.omega_to_euler_zyx_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyx_rates"] = omega_to_euler_zyx_rates

    def euler_xyx_rates_to_omega(angles, rates):
        r = one(85, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_rates_to_omega, ext.euler_xyx_rates_to_omega, _numpy.euler_xyx_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_xyx_rates_to_omega"] = euler_xyx_rates_to_omega

    def omega_to_euler_xyx_rates(angles, omega):
        r = one(86, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyx_rates, ext.omega_to_euler_xyx_rates, _numpy.omega_to_euler_xyx_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyx_rates"] = omega_to_euler_xyx_rates

    def euler_xzx_rates_to_omega(angles, rates):
        r = one(87, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_rates_to_omega, ext.euler_xzx_rates_to_omega, _numpy.euler_xzx_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_xzx_rates_to_omega"] = euler_xzx_rates_to_omega

    def omega_to_euler_xzx_rates(angles, omega):
        r = one(88, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzx_rates, ext.omega_to_euler_xzx_rates, _numpy.omega_to_euler_xzx_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzx_rates"] = omega_to_euler_xzx_rates

    def euler_yxy_rates_to_omega(angles, rates):
        r = one(89, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_rates_to_omega, ext.euler_yxy_rates_to_omega, _numpy.euler_yxy_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_yxy_rates_to_omega"] = euler_yxy_rates_to_omega

    def omega_to_euler_yxy_rates(angles, omega):
        r = one(90, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxy_rates, ext.omega_to_euler_yxy_rates, _numpy.omega_to_euler_yxy_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxy_rates"] = omega_to_euler_yxy_rates

    def euler_yzy_rates_to_omega(angles, rates):
        r = one(91, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_rates_to_omega, ext.euler_yzy_rates_to_omega, _numpy.euler_yzy_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_yzy_rates_to_omega"] = euler_yzy_rates_to_omega

    def omega_to_euler_yzy_rates(angles, omega):
        r = one(92, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzy_rates, ext.omega_to_euler_yzy_rates, _numpy.omega_to_euler_yzy_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzy_rates"] = omega_to_euler_yzy_rates

    def euler_zxz_rates_to_omega(angles, rates):
        r = one(93, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_rates_to_omega, ext.euler_zxz_rates_to_omega, _numpy.euler_zxz_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_zxz_rates_to_omega"] = euler_zxz_rates_to_omega

    def omega_to_euler_zxz_rates(angles, omega):
        r = one(94, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxz_rates, ext.omega_to_euler_zxz_rates, _numpy.omega_to_euler_zxz_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxz_rates"] = omega_to_euler_zxz_rates

    def euler_zyz_rates_to_omega(angles, rates):
        r = one(95, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_rates_to_omega, ext.euler_zyz_rates_to_omega, _numpy.euler_zyz_rates_to_omega, (angles, rates,), None, False)
        return r
    out["euler_zyz_rates_to_omega"] = euler_zyz_rates_to_omega

    def omega_to_euler_zyz_rates(angles, omega):
        r = one(96, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyz_rates, ext.omega_to_euler_zyz_rates, _numpy.omega_to_euler_zyz_rates, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyz_rates"] = omega_to_euler_zyz_rates

    def rpy_rates_to_omega(rpy, rpy_rates):
        r = one(97, None, rpy, rpy_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_rates_to_omega, ext.rpy_rates_to_omega, _numpy.rpy_rates_to_omega, (rpy, rpy_rates,), None, False)
        return r
    out["rpy_rates_to_omega"] = rpy_rates_to_omega

    def omega_to_rpy_rates(rpy, omega):
        r = one(98, None, rpy, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_rpy_rates, ext.omega_to_rpy_rates, _numpy.omega_to_rpy_rates, (rpy, omega,), None, False)
        return r
    out["omega_to_rpy_rates"] = omega_to_rpy_rates

    def att_rates_to_omega(att, att_rates):
        r = one(99, None, att, att_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_att_rates_to_omega, ext.att_rates_to_omega, _numpy.att_rates_to_omega, (att, att_rates,), None, False)
        return r
    out["att_rates_to_omega"] = att_rates_to_omega

    def omega_to_att_rates(att, omega):
        r = one(100, None, att, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_att_rates, ext.omega_to_att_rates, _numpy.omega_to_att_rates, (att, omega,), None, False)
        return r
    out["omega_to_att_rates"] = omega_to_att_rates

    def rotvec_derivative(phi, omega):
        r = one(101, None, phi, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_derivative, ext.rotvec_derivative, _numpy.rotvec_derivative, (phi, omega,), None, False)
        return r
    out["rotvec_derivative"] = rotvec_derivative

    def coning_rotvec_n1(dtheta):
        r = one(102, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n1, ext.coning_rotvec_n1, _numpy.coning_rotvec_n1, (dtheta,), None, False)
        return r
    out["coning_rotvec_n1"] = coning_rotvec_n1

    def coning_rotvec_n2(dtheta):
        r = one(103, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n2, ext.coning_rotvec_n2, _numpy.coning_rotvec_n2, (dtheta,), None, False)
        return r
    out["coning_rotvec_n2"] = coning_rotvec_n2

    def coning_rotvec_n3(dtheta):
        r = one(104, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n3, ext.coning_rotvec_n3, _numpy.coning_rotvec_n3, (dtheta,), None, False)
        return r
    out["coning_rotvec_n3"] = coning_rotvec_n3

    def coning_rotvec_n4(dtheta):
        r = one(105, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n4, ext.coning_rotvec_n4, _numpy.coning_rotvec_n4, (dtheta,), None, False)
        return r
    out["coning_rotvec_n4"] = coning_rotvec_n4

    def coning_rotvec_n5(dtheta):
        r = one(106, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n5, ext.coning_rotvec_n5, _numpy.coning_rotvec_n5, (dtheta,), None, False)
        return r
    out["coning_rotvec_n5"] = coning_rotvec_n5

    def coning_rotvec_n6(dtheta):
        r = one(107, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n6, ext.coning_rotvec_n6, _numpy.coning_rotvec_n6, (dtheta,), None, False)
        return r
    out["coning_rotvec_n6"] = coning_rotvec_n6

    def so3_right_jacobian(phi):
        r = one(108, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_right_jacobian, ext.so3_right_jacobian, _numpy.so3_right_jacobian, (phi,), None, False)
        return r
    out["so3_right_jacobian"] = so3_right_jacobian

    def so3_left_jacobian(phi):
        r = one(109, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_left_jacobian, ext.so3_left_jacobian, _numpy.so3_left_jacobian, (phi,), None, False)
        return r
    out["so3_left_jacobian"] = so3_left_jacobian

    def so3_right_jacobian_inv(phi):
        r = one(110, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_right_jacobian_inv, ext.so3_right_jacobian_inv, _numpy.so3_right_jacobian_inv, (phi,), None, False)
        return r
    out["so3_right_jacobian_inv"] = so3_right_jacobian_inv

    def so3_left_jacobian_inv(phi):
        r = one(111, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_left_jacobian_inv, ext.so3_left_jacobian_inv, _numpy.so3_left_jacobian_inv, (phi,), None, False)
        return r
    out["so3_left_jacobian_inv"] = so3_left_jacobian_inv

    def quat_boxplus(q, dtheta, *, tol=None):
        r = one(112, tol, q, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxplus, ext.quat_boxplus, _numpy.quat_boxplus, (q, dtheta,), tol, True)
        return r
    out["quat_boxplus"] = quat_boxplus

    def quat_boxminus(q1, q0, *, tol=None):
        r = one(113, tol, q1, q0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxminus, ext.quat_boxminus, _numpy.quat_boxminus, (q1, q0,), tol, True)
        return r
    out["quat_boxminus"] = quat_boxminus

    def dcm_boxplus(R, dtheta, *, tol=None):
        r = one(114, tol, R, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxplus, ext.dcm_boxplus, _numpy.dcm_boxplus, (R, dtheta,), tol, True)
        return r
    out["dcm_boxplus"] = dcm_boxplus

    def dcm_boxminus(R1, R0, *, tol=None):
        r = one(115, tol, R1, R0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxminus, ext.dcm_boxminus, _numpy.dcm_boxminus, (R1, R0,), tol, True)
        return r
    out["dcm_boxminus"] = dcm_boxminus

    def quat_boxminus_jacobian_q1(q1, q0, *, tol=None):
        r = one(116, tol, q1, q0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxminus_jacobian_q1, ext.quat_boxminus_jacobian_q1, _numpy.quat_boxminus_jacobian_q1, (q1, q0,), tol, True)
        return r
    out["quat_boxminus_jacobian_q1"] = quat_boxminus_jacobian_q1

    def quat_boxminus_jacobian_q0(q1, q0, *, tol=None):
        r = one(117, tol, q1, q0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxminus_jacobian_q0, ext.quat_boxminus_jacobian_q0, _numpy.quat_boxminus_jacobian_q0, (q1, q0,), tol, True)
        return r
    out["quat_boxminus_jacobian_q0"] = quat_boxminus_jacobian_q0

    def quat_inverse_rotate(q, v, *, tol=None):
        r = one(118, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_inverse_rotate, ext.quat_inverse_rotate, _numpy.quat_inverse_rotate, (q, v,), tol, True)
        return r
    out["quat_inverse_rotate"] = quat_inverse_rotate

    def quat_angle(q0, q1, *, tol=None):
        r = one(119, tol, q0, q1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_angle, ext.quat_angle, _numpy.quat_angle, (q0, q1,), tol, True)
        return r
    out["quat_angle"] = quat_angle

    def dcm_angle(R0, R1, *, tol=None):
        r = one(120, tol, R0, R1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_angle, ext.dcm_angle, _numpy.dcm_angle, (R0, R1,), tol, True)
        return r
    out["dcm_angle"] = dcm_angle

    def quat_slerp(q0, q1, t, *, tol=None):
        r = one(121, tol, q0, q1, t)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_slerp, ext.quat_slerp, _numpy.quat_slerp, (q0, q1, t,), tol, True)
        return r
    out["quat_slerp"] = quat_slerp

    def quat_from_two_vectors(a, b):
        r = one(122, None, a, b)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_from_two_vectors, ext.quat_from_two_vectors, _numpy.quat_from_two_vectors, (a, b,), None, False)
        return r
    out["quat_from_two_vectors"] = quat_from_two_vectors

    def dcm_orthonormalize(R):
        r = one(123, None, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_orthonormalize, ext.dcm_orthonormalize, _numpy.dcm_orthonormalize, (R,), None, False)
        return r
    out["dcm_orthonormalize"] = dcm_orthonormalize

    def skew_jacobian(v):
        r = one(124, None, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_skew_jacobian, ext.skew_jacobian, _numpy.skew_jacobian, (v,), None, False)
        return r
    out["skew_jacobian"] = skew_jacobian

    def rodrigues_rotate_jacobian_k(k, theta, v, *, tol=None):
        r = one(125, tol, k, theta, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rodrigues_rotate_jacobian_k, ext.rodrigues_rotate_jacobian_k, _numpy.rodrigues_rotate_jacobian_k, (k, theta, v,), tol, True)
        return r
    out["rodrigues_rotate_jacobian_k"] = rodrigues_rotate_jacobian_k

    def rodrigues_rotate_jacobian_theta(k, theta, v, *, tol=None):
        r = one(126, tol, k, theta, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rodrigues_rotate_jacobian_theta, ext.rodrigues_rotate_jacobian_theta, _numpy.rodrigues_rotate_jacobian_theta, (k, theta, v,), tol, True)
        return r
    out["rodrigues_rotate_jacobian_theta"] = rodrigues_rotate_jacobian_theta

    def rodrigues_rotate_jacobian_v(k, theta, v, *, tol=None):
        r = one(127, tol, k, theta, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rodrigues_rotate_jacobian_v, ext.rodrigues_rotate_jacobian_v, _numpy.rodrigues_rotate_jacobian_v, (k, theta, v,), tol, True)
        return r
    out["rodrigues_rotate_jacobian_v"] = rodrigues_rotate_jacobian_v

    def axis_angle_to_dcm_jacobian_k(k, theta, *, tol=None):
        r = one(128, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_dcm_jacobian_k, ext.axis_angle_to_dcm_jacobian_k, _numpy.axis_angle_to_dcm_jacobian_k, (k, theta,), tol, True)
        return r
    out["axis_angle_to_dcm_jacobian_k"] = axis_angle_to_dcm_jacobian_k

    def axis_angle_to_dcm_jacobian_theta(k, theta, *, tol=None):
        r = one(129, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_dcm_jacobian_theta, ext.axis_angle_to_dcm_jacobian_theta, _numpy.axis_angle_to_dcm_jacobian_theta, (k, theta,), tol, True)
        return r
    out["axis_angle_to_dcm_jacobian_theta"] = axis_angle_to_dcm_jacobian_theta

    def axis_angle_to_quat_jacobian_k(k, theta, *, tol=None):
        r = one(130, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_quat_jacobian_k, ext.axis_angle_to_quat_jacobian_k, _numpy.axis_angle_to_quat_jacobian_k, (k, theta,), tol, True)
        return r
    out["axis_angle_to_quat_jacobian_k"] = axis_angle_to_quat_jacobian_k

    def axis_angle_to_quat_jacobian_theta(k, theta, *, tol=None):
        r = one(131, tol, k, theta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_axis_angle_to_quat_jacobian_theta, ext.axis_angle_to_quat_jacobian_theta, _numpy.axis_angle_to_quat_jacobian_theta, (k, theta,), tol, True)
        return r
    out["axis_angle_to_quat_jacobian_theta"] = axis_angle_to_quat_jacobian_theta

    def quat_to_dcm_jacobian(q, *, tol=None):
        r = one(132, tol, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_dcm_jacobian, ext.quat_to_dcm_jacobian, _numpy.quat_to_dcm_jacobian, (q,), tol, True)
        return r
    out["quat_to_dcm_jacobian"] = quat_to_dcm_jacobian

    def quat_multiply_jacobian_p(p, q):
        r = one(133, None, p, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_multiply_jacobian_p, ext.quat_multiply_jacobian_p, _numpy.quat_multiply_jacobian_p, (p, q,), None, False)
        return r
    out["quat_multiply_jacobian_p"] = quat_multiply_jacobian_p

    def quat_multiply_jacobian_q(p, q):
        r = one(134, None, p, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_multiply_jacobian_q, ext.quat_multiply_jacobian_q, _numpy.quat_multiply_jacobian_q, (p, q,), None, False)
        return r
    out["quat_multiply_jacobian_q"] = quat_multiply_jacobian_q

    def quat_conjugate_jacobian(q):
        r = one(135, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_conjugate_jacobian, ext.quat_conjugate_jacobian, _numpy.quat_conjugate_jacobian, (q,), None, False)
        return r
    out["quat_conjugate_jacobian"] = quat_conjugate_jacobian

    def quat_normalize_jacobian(q):
        r = one(136, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_normalize_jacobian, ext.quat_normalize_jacobian, _numpy.quat_normalize_jacobian, (q,), None, False)
        return r
    out["quat_normalize_jacobian"] = quat_normalize_jacobian

    def quat_rotate_jacobian_q(q, v, *, tol=None):
        r = one(137, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_rotate_jacobian_q, ext.quat_rotate_jacobian_q, _numpy.quat_rotate_jacobian_q, (q, v,), tol, True)
        return r
    out["quat_rotate_jacobian_q"] = quat_rotate_jacobian_q

    def quat_rotate_jacobian_v(q, v, *, tol=None):
        r = one(138, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_rotate_jacobian_v, ext.quat_rotate_jacobian_v, _numpy.quat_rotate_jacobian_v, (q, v,), tol, True)
        return r
    out["quat_rotate_jacobian_v"] = quat_rotate_jacobian_v

    def dcm_to_quat_jacobian(R, *, tol=None):
        r = one(139, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_quat_jacobian, ext.dcm_to_quat_jacobian, _numpy.dcm_to_quat_jacobian, (R,), tol, True)
        return r
    out["dcm_to_quat_jacobian"] = dcm_to_quat_jacobian

    def rotvec_to_quat_jacobian(phi):
        r = one(140, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_quat_jacobian, ext.rotvec_to_quat_jacobian, _numpy.rotvec_to_quat_jacobian, (phi,), None, False)
        return r
    out["rotvec_to_quat_jacobian"] = rotvec_to_quat_jacobian

    def rotvec_to_dcm_jacobian(phi):
        r = one(141, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_dcm_jacobian, ext.rotvec_to_dcm_jacobian, _numpy.rotvec_to_dcm_jacobian, (phi,), None, False)
        return r
    out["rotvec_to_dcm_jacobian"] = rotvec_to_dcm_jacobian

    def rotvec_to_dcm_small_jacobian(phi):
        r = one(142, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_to_dcm_small_jacobian, ext.rotvec_to_dcm_small_jacobian, _numpy.rotvec_to_dcm_small_jacobian, (phi,), None, False)
        return r
    out["rotvec_to_dcm_small_jacobian"] = rotvec_to_dcm_small_jacobian

    def quat_to_rotvec_jacobian(q):
        r = one(143, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rotvec_jacobian, ext.quat_to_rotvec_jacobian, _numpy.quat_to_rotvec_jacobian, (q,), None, False)
        return r
    out["quat_to_rotvec_jacobian"] = quat_to_rotvec_jacobian

    def dcm_to_rotvec_jacobian(R, *, tol=None):
        r = one(144, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_rotvec_jacobian, ext.dcm_to_rotvec_jacobian, _numpy.dcm_to_rotvec_jacobian, (R,), tol, True)
        return r
    out["dcm_to_rotvec_jacobian"] = dcm_to_rotvec_jacobian

    def euler_xyz_to_dcm_jacobian(angles):
        r = one(145, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_to_dcm_jacobian, ext.euler_xyz_to_dcm_jacobian, _numpy.euler_xyz_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_xyz_to_dcm_jacobian"] = euler_xyz_to_dcm_jacobian

    def euler_xyz_to_quat_jacobian(angles):
        r = one(146, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_to_quat_jacobian, ext.euler_xyz_to_quat_jacobian, _numpy.euler_xyz_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_xyz_to_quat_jacobian"] = euler_xyz_to_quat_jacobian

    def quat_to_euler_xyz_jacobian(q):
        r = one(147, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyz_jacobian, ext.quat_to_euler_xyz_jacobian, _numpy.quat_to_euler_xyz_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xyz_jacobian"] = quat_to_euler_xyz_jacobian

    def dcm_to_euler_xyz_jacobian(R, *, tol=None):
        r = one(148, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xyz_jacobian, ext.dcm_to_euler_xyz_jacobian, _numpy.dcm_to_euler_xyz_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_xyz_jacobian"] = dcm_to_euler_xyz_jacobian

    def euler_xzy_to_dcm_jacobian(angles):
        r = one(149, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_to_dcm_jacobian, ext.euler_xzy_to_dcm_jacobian, _numpy.euler_xzy_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_xzy_to_dcm_jacobian"] = euler_xzy_to_dcm_jacobian

    def euler_xzy_to_quat_jacobian(angles):
        r = one(150, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_to_quat_jacobian, ext.euler_xzy_to_quat_jacobian, _numpy.euler_xzy_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_xzy_to_quat_jacobian"] = euler_xzy_to_quat_jacobian

    def quat_to_euler_xzy_jacobian(q):
        r = one(151, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzy_jacobian, ext.quat_to_euler_xzy_jacobian, _numpy.quat_to_euler_xzy_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xzy_jacobian"] = quat_to_euler_xzy_jacobian

    def dcm_to_euler_xzy_jacobian(R, *, tol=None):
        r = one(152, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xzy_jacobian, ext.dcm_to_euler_xzy_jacobian, _numpy.dcm_to_euler_xzy_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_xzy_jacobian"] = dcm_to_euler_xzy_jacobian

    def euler_yxz_to_dcm_jacobian(angles):
        r = one(153, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_to_dcm_jacobian, ext.euler_yxz_to_dcm_jacobian, _numpy.euler_yxz_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_yxz_to_dcm_jacobian"] = euler_yxz_to_dcm_jacobian

    def euler_yxz_to_quat_jacobian(angles):
        r = one(154, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_to_quat_jacobian, ext.euler_yxz_to_quat_jacobian, _numpy.euler_yxz_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_yxz_to_quat_jacobian"] = euler_yxz_to_quat_jacobian

    def quat_to_euler_yxz_jacobian(q):
        r = one(155, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxz_jacobian, ext.quat_to_euler_yxz_jacobian, _numpy.quat_to_euler_yxz_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yxz_jacobian"] = quat_to_euler_yxz_jacobian

    def dcm_to_euler_yxz_jacobian(R, *, tol=None):
        r = one(156, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yxz_jacobian, ext.dcm_to_euler_yxz_jacobian, _numpy.dcm_to_euler_yxz_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_yxz_jacobian"] = dcm_to_euler_yxz_jacobian

    def euler_yzx_to_dcm_jacobian(angles):
        r = one(157, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_to_dcm_jacobian, ext.euler_yzx_to_dcm_jacobian, _numpy.euler_yzx_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_yzx_to_dcm_jacobian"] = euler_yzx_to_dcm_jacobian

    def euler_yzx_to_quat_jacobian(angles):
        r = one(158, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_to_quat_jacobian, ext.euler_yzx_to_quat_jacobian, _numpy.euler_yzx_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_yzx_to_quat_jacobian"] = euler_yzx_to_quat_jacobian

    def quat_to_euler_yzx_jacobian(q):
        r = one(159, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzx_jacobian, ext.quat_to_euler_yzx_jacobian, _numpy.quat_to_euler_yzx_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yzx_jacobian"] = quat_to_euler_yzx_jacobian

    def dcm_to_euler_yzx_jacobian(R, *, tol=None):
        r = one(160, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yzx_jacobian, ext.dcm_to_euler_yzx_jacobian, _numpy.dcm_to_euler_yzx_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_yzx_jacobian"] = dcm_to_euler_yzx_jacobian

    def euler_zxy_to_dcm_jacobian(angles):
        r = one(161, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_to_dcm_jacobian, ext.euler_zxy_to_dcm_jacobian, _numpy.euler_zxy_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_zxy_to_dcm_jacobian"] = euler_zxy_to_dcm_jacobian

    def euler_zxy_to_quat_jacobian(angles):
        r = one(162, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_to_quat_jacobian, ext.euler_zxy_to_quat_jacobian, _numpy.euler_zxy_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_zxy_to_quat_jacobian"] = euler_zxy_to_quat_jacobian

    def quat_to_euler_zxy_jacobian(q):
        r = one(163, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxy_jacobian, ext.quat_to_euler_zxy_jacobian, _numpy.quat_to_euler_zxy_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zxy_jacobian"] = quat_to_euler_zxy_jacobian

    def dcm_to_euler_zxy_jacobian(R, *, tol=None):
        r = one(164, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zxy_jacobian, ext.dcm_to_euler_zxy_jacobian, _numpy.dcm_to_euler_zxy_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_zxy_jacobian"] = dcm_to_euler_zxy_jacobian

    def euler_zyx_to_dcm_jacobian(angles):
        r = one(165, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_to_dcm_jacobian, ext.euler_zyx_to_dcm_jacobian, _numpy.euler_zyx_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_zyx_to_dcm_jacobian"] = euler_zyx_to_dcm_jacobian

    def euler_zyx_to_quat_jacobian(angles):
        r = one(166, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_to_quat_jacobian, ext.euler_zyx_to_quat_jacobian, _numpy.euler_zyx_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_zyx_to_quat_jacobian"] = euler_zyx_to_quat_jacobian

    def quat_to_euler_zyx_jacobian(q):
        r = one(167, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyx_jacobian, ext.quat_to_euler_zyx_jacobian, _numpy.quat_to_euler_zyx_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zyx_jacobian"] = quat_to_euler_zyx_jacobian

    def dcm_to_euler_zyx_jacobian(R, *, tol=None):
        r = one(168, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zyx_jacobian, ext.dcm_to_euler_zyx_jacobian, _numpy.dcm_to_euler_zyx_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_zyx_jacobian"] = dcm_to_euler_zyx_jacobian

    def euler_xyx_to_dcm_jacobian(angles):
        r = one(169, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_to_dcm_jacobian, ext.euler_xyx_to_dcm_jacobian, _numpy.euler_xyx_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_xyx_to_dcm_jacobian"] = euler_xyx_to_dcm_jacobian

    def euler_xyx_to_quat_jacobian(angles):
        r = one(170, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_to_quat_jacobian, ext.euler_xyx_to_quat_jacobian, _numpy.euler_xyx_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_xyx_to_quat_jacobian"] = euler_xyx_to_quat_jacobian

    def quat_to_euler_xyx_jacobian(q):
        r = one(171, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyx_jacobian, ext.quat_to_euler_xyx_jacobian, _numpy.quat_to_euler_xyx_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xyx_jacobian"] = quat_to_euler_xyx_jacobian

    def dcm_to_euler_xyx_jacobian(R, *, tol=None):
        r = one(172, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xyx_jacobian, ext.dcm_to_euler_xyx_jacobian, _numpy.dcm_to_euler_xyx_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_xyx_jacobian"] = dcm_to_euler_xyx_jacobian

    def euler_xzx_to_dcm_jacobian(angles):
        r = one(173, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_to_dcm_jacobian, ext.euler_xzx_to_dcm_jacobian, _numpy.euler_xzx_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_xzx_to_dcm_jacobian"] = euler_xzx_to_dcm_jacobian

    def euler_xzx_to_quat_jacobian(angles):
        r = one(174, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_to_quat_jacobian, ext.euler_xzx_to_quat_jacobian, _numpy.euler_xzx_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_xzx_to_quat_jacobian"] = euler_xzx_to_quat_jacobian

    def quat_to_euler_xzx_jacobian(q):
        r = one(175, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzx_jacobian, ext.quat_to_euler_xzx_jacobian, _numpy.quat_to_euler_xzx_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xzx_jacobian"] = quat_to_euler_xzx_jacobian

    def dcm_to_euler_xzx_jacobian(R, *, tol=None):
        r = one(176, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_xzx_jacobian, ext.dcm_to_euler_xzx_jacobian, _numpy.dcm_to_euler_xzx_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_xzx_jacobian"] = dcm_to_euler_xzx_jacobian

    def euler_yxy_to_dcm_jacobian(angles):
        r = one(177, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_to_dcm_jacobian, ext.euler_yxy_to_dcm_jacobian, _numpy.euler_yxy_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_yxy_to_dcm_jacobian"] = euler_yxy_to_dcm_jacobian

    def euler_yxy_to_quat_jacobian(angles):
        r = one(178, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_to_quat_jacobian, ext.euler_yxy_to_quat_jacobian, _numpy.euler_yxy_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_yxy_to_quat_jacobian"] = euler_yxy_to_quat_jacobian

    def quat_to_euler_yxy_jacobian(q):
        r = one(179, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxy_jacobian, ext.quat_to_euler_yxy_jacobian, _numpy.quat_to_euler_yxy_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yxy_jacobian"] = quat_to_euler_yxy_jacobian

    def dcm_to_euler_yxy_jacobian(R, *, tol=None):
        r = one(180, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yxy_jacobian, ext.dcm_to_euler_yxy_jacobian, _numpy.dcm_to_euler_yxy_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_yxy_jacobian"] = dcm_to_euler_yxy_jacobian

    def euler_yzy_to_dcm_jacobian(angles):
        r = one(181, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_to_dcm_jacobian, ext.euler_yzy_to_dcm_jacobian, _numpy.euler_yzy_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_yzy_to_dcm_jacobian"] = euler_yzy_to_dcm_jacobian

    def euler_yzy_to_quat_jacobian(angles):
        r = one(182, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_to_quat_jacobian, ext.euler_yzy_to_quat_jacobian, _numpy.euler_yzy_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_yzy_to_quat_jacobian"] = euler_yzy_to_quat_jacobian

    def quat_to_euler_yzy_jacobian(q):
        r = one(183, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzy_jacobian, ext.quat_to_euler_yzy_jacobian, _numpy.quat_to_euler_yzy_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yzy_jacobian"] = quat_to_euler_yzy_jacobian

    def dcm_to_euler_yzy_jacobian(R, *, tol=None):
        r = one(184, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_yzy_jacobian, ext.dcm_to_euler_yzy_jacobian, _numpy.dcm_to_euler_yzy_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_yzy_jacobian"] = dcm_to_euler_yzy_jacobian

    def euler_zxz_to_dcm_jacobian(angles):
        r = one(185, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_to_dcm_jacobian, ext.euler_zxz_to_dcm_jacobian, _numpy.euler_zxz_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_zxz_to_dcm_jacobian"] = euler_zxz_to_dcm_jacobian

    def euler_zxz_to_quat_jacobian(angles):
        r = one(186, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_to_quat_jacobian, ext.euler_zxz_to_quat_jacobian, _numpy.euler_zxz_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_zxz_to_quat_jacobian"] = euler_zxz_to_quat_jacobian

    def quat_to_euler_zxz_jacobian(q):
        r = one(187, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxz_jacobian, ext.quat_to_euler_zxz_jacobian, _numpy.quat_to_euler_zxz_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zxz_jacobian"] = quat_to_euler_zxz_jacobian

    def dcm_to_euler_zxz_jacobian(R, *, tol=None):
        r = one(188, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zxz_jacobian, ext.dcm_to_euler_zxz_jacobian, _numpy.dcm_to_euler_zxz_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_zxz_jacobian"] = dcm_to_euler_zxz_jacobian

    def euler_zyz_to_dcm_jacobian(angles):
        r = one(189, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_to_dcm_jacobian, ext.euler_zyz_to_dcm_jacobian, _numpy.euler_zyz_to_dcm_jacobian, (angles,), None, False)
        return r
    out["euler_zyz_to_dcm_jacobian"] = euler_zyz_to_dcm_jacobian

    def euler_zyz_to_quat_jacobian(angles):
        r = one(190, None, angles)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_to_quat_jacobian, ext.euler_zyz_to_quat_jacobian, _numpy.euler_zyz_to_quat_jacobian, (angles,), None, False)
        return r
    out["euler_zyz_to_quat_jacobian"] = euler_zyz_to_quat_jacobian

    def quat_to_euler_zyz_jacobian(q):
        r = one(191, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyz_jacobian, ext.quat_to_euler_zyz_jacobian, _numpy.quat_to_euler_zyz_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zyz_jacobian"] = quat_to_euler_zyz_jacobian

    def dcm_to_euler_zyz_jacobian(R, *, tol=None):
        r = one(192, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_euler_zyz_jacobian, ext.dcm_to_euler_zyz_jacobian, _numpy.dcm_to_euler_zyz_jacobian, (R,), tol, True)
        return r
    out["dcm_to_euler_zyz_jacobian"] = dcm_to_euler_zyz_jacobian

    def rpy_to_dcm_jacobian(rpy):
        r = one(193, None, rpy)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_to_dcm_jacobian, ext.rpy_to_dcm_jacobian, _numpy.rpy_to_dcm_jacobian, (rpy,), None, False)
        return r
    out["rpy_to_dcm_jacobian"] = rpy_to_dcm_jacobian

    def rpy_to_quat_jacobian(rpy):
        r = one(194, None, rpy)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_to_quat_jacobian, ext.rpy_to_quat_jacobian, _numpy.rpy_to_quat_jacobian, (rpy,), None, False)
        return r
    out["rpy_to_quat_jacobian"] = rpy_to_quat_jacobian

    def quat_to_rpy_jacobian(q):
        r = one(195, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rpy_jacobian, ext.quat_to_rpy_jacobian, _numpy.quat_to_rpy_jacobian, (q,), None, False)
        return r
    out["quat_to_rpy_jacobian"] = quat_to_rpy_jacobian

    def dcm_to_rpy_jacobian(R, *, tol=None):
        r = one(196, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_rpy_jacobian, ext.dcm_to_rpy_jacobian, _numpy.dcm_to_rpy_jacobian, (R,), tol, True)
        return r
    out["dcm_to_rpy_jacobian"] = dcm_to_rpy_jacobian

    def att_to_dcm_jacobian(att):
        r = one(197, None, att)
        if r is NotImplemented:
            r = general(_numpy._SPEC_att_to_dcm_jacobian, ext.att_to_dcm_jacobian, _numpy.att_to_dcm_jacobian, (att,), None, False)
        return r
    out["att_to_dcm_jacobian"] = att_to_dcm_jacobian

    def dcm_to_att_jacobian(R, *, tol=None):
        r = one(198, tol, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_to_att_jacobian, ext.dcm_to_att_jacobian, _numpy.dcm_to_att_jacobian, (R,), tol, True)
        return r
    out["dcm_to_att_jacobian"] = dcm_to_att_jacobian

    def quat_derivative_jacobian_q(q, omega):
        r = one(199, None, q, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_derivative_jacobian_q, ext.quat_derivative_jacobian_q, _numpy.quat_derivative_jacobian_q, (q, omega,), None, False)
        return r
    out["quat_derivative_jacobian_q"] = quat_derivative_jacobian_q

    def quat_derivative_jacobian_omega(q, omega):
        r = one(200, None, q, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_derivative_jacobian_omega, ext.quat_derivative_jacobian_omega, _numpy.quat_derivative_jacobian_omega, (q, omega,), None, False)
        return r
    out["quat_derivative_jacobian_omega"] = quat_derivative_jacobian_omega

    def dcm_derivative_jacobian_R(R, omega):
        r = one(201, None, R, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_derivative_jacobian_R, ext.dcm_derivative_jacobian_R, _numpy.dcm_derivative_jacobian_R, (R, omega,), None, False)
        return r
    out["dcm_derivative_jacobian_R"] = dcm_derivative_jacobian_R

    def dcm_derivative_jacobian_omega(R, omega):
        r = one(202, None, R, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_derivative_jacobian_omega, ext.dcm_derivative_jacobian_omega, _numpy.dcm_derivative_jacobian_omega, (R, omega,), None, False)
        return r
    out["dcm_derivative_jacobian_omega"] = dcm_derivative_jacobian_omega

    def quat_integrate_jacobian_q(q, omega, dt, *, tol=None):
        r = one(203, tol, q, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_integrate_jacobian_q, ext.quat_integrate_jacobian_q, _numpy.quat_integrate_jacobian_q, (q, omega, dt,), tol, True)
        return r
    out["quat_integrate_jacobian_q"] = quat_integrate_jacobian_q

    def quat_integrate_jacobian_omega(q, omega, dt, *, tol=None):
        r = one(204, tol, q, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_integrate_jacobian_omega, ext.quat_integrate_jacobian_omega, _numpy.quat_integrate_jacobian_omega, (q, omega, dt,), tol, True)
        return r
    out["quat_integrate_jacobian_omega"] = quat_integrate_jacobian_omega

    def quat_integrate_jacobian_dt(q, omega, dt, *, tol=None):
        r = one(205, tol, q, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_integrate_jacobian_dt, ext.quat_integrate_jacobian_dt, _numpy.quat_integrate_jacobian_dt, (q, omega, dt,), tol, True)
        return r
    out["quat_integrate_jacobian_dt"] = quat_integrate_jacobian_dt

    def dcm_integrate_jacobian_R(R, omega, dt, *, tol=None):
        r = one(206, tol, R, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_integrate_jacobian_R, ext.dcm_integrate_jacobian_R, _numpy.dcm_integrate_jacobian_R, (R, omega, dt,), tol, True)
        return r
    out["dcm_integrate_jacobian_R"] = dcm_integrate_jacobian_R

    def dcm_integrate_jacobian_omega(R, omega, dt, *, tol=None):
        r = one(207, tol, R, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_integrate_jacobian_omega, ext.dcm_integrate_jacobian_omega, _numpy.dcm_integrate_jacobian_omega, (R, omega, dt,), tol, True)
        return r
    out["dcm_integrate_jacobian_omega"] = dcm_integrate_jacobian_omega

    def dcm_integrate_jacobian_dt(R, omega, dt, *, tol=None):
        r = one(208, tol, R, omega, dt)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_integrate_jacobian_dt, ext.dcm_integrate_jacobian_dt, _numpy.dcm_integrate_jacobian_dt, (R, omega, dt,), tol, True)
        return r
    out["dcm_integrate_jacobian_dt"] = dcm_integrate_jacobian_dt

    def euler_xyz_rates_to_omega_jacobian_angles(angles, rates):
        r = one(209, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_rates_to_omega_jacobian_angles, ext.euler_xyz_rates_to_omega_jacobian_angles, _numpy.euler_xyz_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_xyz_rates_to_omega_jacobian_angles"] = euler_xyz_rates_to_omega_jacobian_angles

    def euler_xyz_rates_to_omega_jacobian_rates(angles, rates):
        r = one(210, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyz_rates_to_omega_jacobian_rates, ext.euler_xyz_rates_to_omega_jacobian_rates, _numpy.euler_xyz_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_xyz_rates_to_omega_jacobian_rates"] = euler_xyz_rates_to_omega_jacobian_rates

    def omega_to_euler_xyz_rates_jacobian_angles(angles, omega):
        r = one(211, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyz_rates_jacobian_angles, ext.omega_to_euler_xyz_rates_jacobian_angles, _numpy.omega_to_euler_xyz_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyz_rates_jacobian_angles"] = omega_to_euler_xyz_rates_jacobian_angles

    def omega_to_euler_xyz_rates_jacobian_omega(angles, omega):
        r = one(212, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyz_rates_jacobian_omega, ext.omega_to_euler_xyz_rates_jacobian_omega, _numpy.omega_to_euler_xyz_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyz_rates_jacobian_omega"] = omega_to_euler_xyz_rates_jacobian_omega

    def euler_xzy_rates_to_omega_jacobian_angles(angles, rates):
        r = one(213, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_rates_to_omega_jacobian_angles, ext.euler_xzy_rates_to_omega_jacobian_angles, _numpy.euler_xzy_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_xzy_rates_to_omega_jacobian_angles"] = euler_xzy_rates_to_omega_jacobian_angles

    def euler_xzy_rates_to_omega_jacobian_rates(angles, rates):
        r = one(214, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzy_rates_to_omega_jacobian_rates, ext.euler_xzy_rates_to_omega_jacobian_rates, _numpy.euler_xzy_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_xzy_rates_to_omega_jacobian_rates"] = euler_xzy_rates_to_omega_jacobian_rates

    def omega_to_euler_xzy_rates_jacobian_angles(angles, omega):
        r = one(215, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzy_rates_jacobian_angles, ext.omega_to_euler_xzy_rates_jacobian_angles, _numpy.omega_to_euler_xzy_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzy_rates_jacobian_angles"] = omega_to_euler_xzy_rates_jacobian_angles

    def omega_to_euler_xzy_rates_jacobian_omega(angles, omega):
        r = one(216, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzy_rates_jacobian_omega, ext.omega_to_euler_xzy_rates_jacobian_omega, _numpy.omega_to_euler_xzy_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzy_rates_jacobian_omega"] = omega_to_euler_xzy_rates_jacobian_omega

    def euler_yxz_rates_to_omega_jacobian_angles(angles, rates):
        r = one(217, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_rates_to_omega_jacobian_angles, ext.euler_yxz_rates_to_omega_jacobian_angles, _numpy.euler_yxz_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_yxz_rates_to_omega_jacobian_angles"] = euler_yxz_rates_to_omega_jacobian_angles

    def euler_yxz_rates_to_omega_jacobian_rates(angles, rates):
        r = one(218, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxz_rates_to_omega_jacobian_rates, ext.euler_yxz_rates_to_omega_jacobian_rates, _numpy.euler_yxz_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_yxz_rates_to_omega_jacobian_rates"] = euler_yxz_rates_to_omega_jacobian_rates

    def omega_to_euler_yxz_rates_jacobian_angles(angles, omega):
        r = one(219, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxz_rates_jacobian_angles, ext.omega_to_euler_yxz_rates_jacobian_angles, _numpy.omega_to_euler_yxz_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxz_rates_jacobian_angles"] = omega_to_euler_yxz_rates_jacobian_angles

    def omega_to_euler_yxz_rates_jacobian_omega(angles, omega):
        r = one(220, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxz_rates_jacobian_omega, ext.omega_to_euler_yxz_rates_jacobian_omega, _numpy.omega_to_euler_yxz_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxz_rates_jacobian_omega"] = omega_to_euler_yxz_rates_jacobian_omega

    def euler_yzx_rates_to_omega_jacobian_angles(angles, rates):
        r = one(221, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_rates_to_omega_jacobian_angles, ext.euler_yzx_rates_to_omega_jacobian_angles, _numpy.euler_yzx_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_yzx_rates_to_omega_jacobian_angles"] = euler_yzx_rates_to_omega_jacobian_angles

    def euler_yzx_rates_to_omega_jacobian_rates(angles, rates):
        r = one(222, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzx_rates_to_omega_jacobian_rates, ext.euler_yzx_rates_to_omega_jacobian_rates, _numpy.euler_yzx_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_yzx_rates_to_omega_jacobian_rates"] = euler_yzx_rates_to_omega_jacobian_rates

    def omega_to_euler_yzx_rates_jacobian_angles(angles, omega):
        r = one(223, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzx_rates_jacobian_angles, ext.omega_to_euler_yzx_rates_jacobian_angles, _numpy.omega_to_euler_yzx_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzx_rates_jacobian_angles"] = omega_to_euler_yzx_rates_jacobian_angles

    def omega_to_euler_yzx_rates_jacobian_omega(angles, omega):
        r = one(224, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzx_rates_jacobian_omega, ext.omega_to_euler_yzx_rates_jacobian_omega, _numpy.omega_to_euler_yzx_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzx_rates_jacobian_omega"] = omega_to_euler_yzx_rates_jacobian_omega

    def euler_zxy_rates_to_omega_jacobian_angles(angles, rates):
        r = one(225, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_rates_to_omega_jacobian_angles, ext.euler_zxy_rates_to_omega_jacobian_angles, _numpy.euler_zxy_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_zxy_rates_to_omega_jacobian_angles"] = euler_zxy_rates_to_omega_jacobian_angles

    def euler_zxy_rates_to_omega_jacobian_rates(angles, rates):
        r = one(226, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxy_rates_to_omega_jacobian_rates, ext.euler_zxy_rates_to_omega_jacobian_rates, _numpy.euler_zxy_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_zxy_rates_to_omega_jacobian_rates"] = euler_zxy_rates_to_omega_jacobian_rates

    def omega_to_euler_zxy_rates_jacobian_angles(angles, omega):
        r = one(227, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxy_rates_jacobian_angles, ext.omega_to_euler_zxy_rates_jacobian_angles, _numpy.omega_to_euler_zxy_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxy_rates_jacobian_angles"] = omega_to_euler_zxy_rates_jacobian_angles

    def omega_to_euler_zxy_rates_jacobian_omega(angles, omega):
        r = one(228, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxy_rates_jacobian_omega, ext.omega_to_euler_zxy_rates_jacobian_omega, _numpy.omega_to_euler_zxy_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxy_rates_jacobian_omega"] = omega_to_euler_zxy_rates_jacobian_omega

    def euler_zyx_rates_to_omega_jacobian_angles(angles, rates):
        r = one(229, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_rates_to_omega_jacobian_angles, ext.euler_zyx_rates_to_omega_jacobian_angles, _numpy.euler_zyx_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_zyx_rates_to_omega_jacobian_angles"] = euler_zyx_rates_to_omega_jacobian_angles

    def euler_zyx_rates_to_omega_jacobian_rates(angles, rates):
        r = one(230, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyx_rates_to_omega_jacobian_rates, ext.euler_zyx_rates_to_omega_jacobian_rates, _numpy.euler_zyx_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_zyx_rates_to_omega_jacobian_rates"] = euler_zyx_rates_to_omega_jacobian_rates

    def omega_to_euler_zyx_rates_jacobian_angles(angles, omega):
        r = one(231, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyx_rates_jacobian_angles, ext.omega_to_euler_zyx_rates_jacobian_angles, _numpy.omega_to_euler_zyx_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyx_rates_jacobian_angles"] = omega_to_euler_zyx_rates_jacobian_angles

    def omega_to_euler_zyx_rates_jacobian_omega(angles, omega):
        r = one(232, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyx_rates_jacobian_omega, ext.omega_to_euler_zyx_rates_jacobian_omega, _numpy.omega_to_euler_zyx_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyx_rates_jacobian_omega"] = omega_to_euler_zyx_rates_jacobian_omega

    def euler_xyx_rates_to_omega_jacobian_angles(angles, rates):
        r = one(233, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_rates_to_omega_jacobian_angles, ext.euler_xyx_rates_to_omega_jacobian_angles, _numpy.euler_xyx_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_xyx_rates_to_omega_jacobian_angles"] = euler_xyx_rates_to_omega_jacobian_angles

    def euler_xyx_rates_to_omega_jacobian_rates(angles, rates):
        r = one(234, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xyx_rates_to_omega_jacobian_rates, ext.euler_xyx_rates_to_omega_jacobian_rates, _numpy.euler_xyx_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_xyx_rates_to_omega_jacobian_rates"] = euler_xyx_rates_to_omega_jacobian_rates

    def omega_to_euler_xyx_rates_jacobian_angles(angles, omega):
        r = one(235, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyx_rates_jacobian_angles, ext.omega_to_euler_xyx_rates_jacobian_angles, _numpy.omega_to_euler_xyx_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyx_rates_jacobian_angles"] = omega_to_euler_xyx_rates_jacobian_angles

    def omega_to_euler_xyx_rates_jacobian_omega(angles, omega):
        r = one(236, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xyx_rates_jacobian_omega, ext.omega_to_euler_xyx_rates_jacobian_omega, _numpy.omega_to_euler_xyx_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xyx_rates_jacobian_omega"] = omega_to_euler_xyx_rates_jacobian_omega

    def euler_xzx_rates_to_omega_jacobian_angles(angles, rates):
        r = one(237, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_rates_to_omega_jacobian_angles, ext.euler_xzx_rates_to_omega_jacobian_angles, _numpy.euler_xzx_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_xzx_rates_to_omega_jacobian_angles"] = euler_xzx_rates_to_omega_jacobian_angles

    def euler_xzx_rates_to_omega_jacobian_rates(angles, rates):
        r = one(238, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_xzx_rates_to_omega_jacobian_rates, ext.euler_xzx_rates_to_omega_jacobian_rates, _numpy.euler_xzx_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_xzx_rates_to_omega_jacobian_rates"] = euler_xzx_rates_to_omega_jacobian_rates

    def omega_to_euler_xzx_rates_jacobian_angles(angles, omega):
        r = one(239, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzx_rates_jacobian_angles, ext.omega_to_euler_xzx_rates_jacobian_angles, _numpy.omega_to_euler_xzx_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzx_rates_jacobian_angles"] = omega_to_euler_xzx_rates_jacobian_angles

    def omega_to_euler_xzx_rates_jacobian_omega(angles, omega):
        r = one(240, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_xzx_rates_jacobian_omega, ext.omega_to_euler_xzx_rates_jacobian_omega, _numpy.omega_to_euler_xzx_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_xzx_rates_jacobian_omega"] = omega_to_euler_xzx_rates_jacobian_omega

    def euler_yxy_rates_to_omega_jacobian_angles(angles, rates):
        r = one(241, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_rates_to_omega_jacobian_angles, ext.euler_yxy_rates_to_omega_jacobian_angles, _numpy.euler_yxy_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_yxy_rates_to_omega_jacobian_angles"] = euler_yxy_rates_to_omega_jacobian_angles

    def euler_yxy_rates_to_omega_jacobian_rates(angles, rates):
        r = one(242, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yxy_rates_to_omega_jacobian_rates, ext.euler_yxy_rates_to_omega_jacobian_rates, _numpy.euler_yxy_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_yxy_rates_to_omega_jacobian_rates"] = euler_yxy_rates_to_omega_jacobian_rates

    def omega_to_euler_yxy_rates_jacobian_angles(angles, omega):
        r = one(243, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxy_rates_jacobian_angles, ext.omega_to_euler_yxy_rates_jacobian_angles, _numpy.omega_to_euler_yxy_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxy_rates_jacobian_angles"] = omega_to_euler_yxy_rates_jacobian_angles

    def omega_to_euler_yxy_rates_jacobian_omega(angles, omega):
        r = one(244, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yxy_rates_jacobian_omega, ext.omega_to_euler_yxy_rates_jacobian_omega, _numpy.omega_to_euler_yxy_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yxy_rates_jacobian_omega"] = omega_to_euler_yxy_rates_jacobian_omega

    def euler_yzy_rates_to_omega_jacobian_angles(angles, rates):
        r = one(245, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_rates_to_omega_jacobian_angles, ext.euler_yzy_rates_to_omega_jacobian_angles, _numpy.euler_yzy_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_yzy_rates_to_omega_jacobian_angles"] = euler_yzy_rates_to_omega_jacobian_angles

    def euler_yzy_rates_to_omega_jacobian_rates(angles, rates):
        r = one(246, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_yzy_rates_to_omega_jacobian_rates, ext.euler_yzy_rates_to_omega_jacobian_rates, _numpy.euler_yzy_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_yzy_rates_to_omega_jacobian_rates"] = euler_yzy_rates_to_omega_jacobian_rates

    def omega_to_euler_yzy_rates_jacobian_angles(angles, omega):
        r = one(247, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzy_rates_jacobian_angles, ext.omega_to_euler_yzy_rates_jacobian_angles, _numpy.omega_to_euler_yzy_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzy_rates_jacobian_angles"] = omega_to_euler_yzy_rates_jacobian_angles

    def omega_to_euler_yzy_rates_jacobian_omega(angles, omega):
        r = one(248, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_yzy_rates_jacobian_omega, ext.omega_to_euler_yzy_rates_jacobian_omega, _numpy.omega_to_euler_yzy_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_yzy_rates_jacobian_omega"] = omega_to_euler_yzy_rates_jacobian_omega

    def euler_zxz_rates_to_omega_jacobian_angles(angles, rates):
        r = one(249, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_rates_to_omega_jacobian_angles, ext.euler_zxz_rates_to_omega_jacobian_angles, _numpy.euler_zxz_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_zxz_rates_to_omega_jacobian_angles"] = euler_zxz_rates_to_omega_jacobian_angles

    def euler_zxz_rates_to_omega_jacobian_rates(angles, rates):
        r = one(250, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zxz_rates_to_omega_jacobian_rates, ext.euler_zxz_rates_to_omega_jacobian_rates, _numpy.euler_zxz_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_zxz_rates_to_omega_jacobian_rates"] = euler_zxz_rates_to_omega_jacobian_rates

    def omega_to_euler_zxz_rates_jacobian_angles(angles, omega):
        r = one(251, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxz_rates_jacobian_angles, ext.omega_to_euler_zxz_rates_jacobian_angles, _numpy.omega_to_euler_zxz_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxz_rates_jacobian_angles"] = omega_to_euler_zxz_rates_jacobian_angles

    def omega_to_euler_zxz_rates_jacobian_omega(angles, omega):
        r = one(252, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zxz_rates_jacobian_omega, ext.omega_to_euler_zxz_rates_jacobian_omega, _numpy.omega_to_euler_zxz_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zxz_rates_jacobian_omega"] = omega_to_euler_zxz_rates_jacobian_omega

    def euler_zyz_rates_to_omega_jacobian_angles(angles, rates):
        r = one(253, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_rates_to_omega_jacobian_angles, ext.euler_zyz_rates_to_omega_jacobian_angles, _numpy.euler_zyz_rates_to_omega_jacobian_angles, (angles, rates,), None, False)
        return r
    out["euler_zyz_rates_to_omega_jacobian_angles"] = euler_zyz_rates_to_omega_jacobian_angles

    def euler_zyz_rates_to_omega_jacobian_rates(angles, rates):
        r = one(254, None, angles, rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_euler_zyz_rates_to_omega_jacobian_rates, ext.euler_zyz_rates_to_omega_jacobian_rates, _numpy.euler_zyz_rates_to_omega_jacobian_rates, (angles, rates,), None, False)
        return r
    out["euler_zyz_rates_to_omega_jacobian_rates"] = euler_zyz_rates_to_omega_jacobian_rates

    def omega_to_euler_zyz_rates_jacobian_angles(angles, omega):
        r = one(255, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyz_rates_jacobian_angles, ext.omega_to_euler_zyz_rates_jacobian_angles, _numpy.omega_to_euler_zyz_rates_jacobian_angles, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyz_rates_jacobian_angles"] = omega_to_euler_zyz_rates_jacobian_angles

    def omega_to_euler_zyz_rates_jacobian_omega(angles, omega):
        r = one(256, None, angles, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_euler_zyz_rates_jacobian_omega, ext.omega_to_euler_zyz_rates_jacobian_omega, _numpy.omega_to_euler_zyz_rates_jacobian_omega, (angles, omega,), None, False)
        return r
    out["omega_to_euler_zyz_rates_jacobian_omega"] = omega_to_euler_zyz_rates_jacobian_omega

    def rpy_rates_to_omega_jacobian_rpy(rpy, rpy_rates):
        r = one(257, None, rpy, rpy_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_rates_to_omega_jacobian_rpy, ext.rpy_rates_to_omega_jacobian_rpy, _numpy.rpy_rates_to_omega_jacobian_rpy, (rpy, rpy_rates,), None, False)
        return r
    out["rpy_rates_to_omega_jacobian_rpy"] = rpy_rates_to_omega_jacobian_rpy

    def rpy_rates_to_omega_jacobian_rpy_rates(rpy, rpy_rates):
        r = one(258, None, rpy, rpy_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rpy_rates_to_omega_jacobian_rpy_rates, ext.rpy_rates_to_omega_jacobian_rpy_rates, _numpy.rpy_rates_to_omega_jacobian_rpy_rates, (rpy, rpy_rates,), None, False)
        return r
    out["rpy_rates_to_omega_jacobian_rpy_rates"] = rpy_rates_to_omega_jacobian_rpy_rates

    def omega_to_rpy_rates_jacobian_rpy(rpy, omega):
        r = one(259, None, rpy, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_rpy_rates_jacobian_rpy, ext.omega_to_rpy_rates_jacobian_rpy, _numpy.omega_to_rpy_rates_jacobian_rpy, (rpy, omega,), None, False)
        return r
    out["omega_to_rpy_rates_jacobian_rpy"] = omega_to_rpy_rates_jacobian_rpy

    def omega_to_rpy_rates_jacobian_omega(rpy, omega):
        r = one(260, None, rpy, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_rpy_rates_jacobian_omega, ext.omega_to_rpy_rates_jacobian_omega, _numpy.omega_to_rpy_rates_jacobian_omega, (rpy, omega,), None, False)
        return r
    out["omega_to_rpy_rates_jacobian_omega"] = omega_to_rpy_rates_jacobian_omega

    def att_rates_to_omega_jacobian_att(att, att_rates):
        r = one(261, None, att, att_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_att_rates_to_omega_jacobian_att, ext.att_rates_to_omega_jacobian_att, _numpy.att_rates_to_omega_jacobian_att, (att, att_rates,), None, False)
        return r
    out["att_rates_to_omega_jacobian_att"] = att_rates_to_omega_jacobian_att

    def att_rates_to_omega_jacobian_att_rates(att, att_rates):
        r = one(262, None, att, att_rates)
        if r is NotImplemented:
            r = general(_numpy._SPEC_att_rates_to_omega_jacobian_att_rates, ext.att_rates_to_omega_jacobian_att_rates, _numpy.att_rates_to_omega_jacobian_att_rates, (att, att_rates,), None, False)
        return r
    out["att_rates_to_omega_jacobian_att_rates"] = att_rates_to_omega_jacobian_att_rates

    def omega_to_att_rates_jacobian_att(att, omega):
        r = one(263, None, att, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_att_rates_jacobian_att, ext.omega_to_att_rates_jacobian_att, _numpy.omega_to_att_rates_jacobian_att, (att, omega,), None, False)
        return r
    out["omega_to_att_rates_jacobian_att"] = omega_to_att_rates_jacobian_att

    def omega_to_att_rates_jacobian_omega(att, omega):
        r = one(264, None, att, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_omega_to_att_rates_jacobian_omega, ext.omega_to_att_rates_jacobian_omega, _numpy.omega_to_att_rates_jacobian_omega, (att, omega,), None, False)
        return r
    out["omega_to_att_rates_jacobian_omega"] = omega_to_att_rates_jacobian_omega

    def rotvec_derivative_jacobian_phi(phi, omega):
        r = one(265, None, phi, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_derivative_jacobian_phi, ext.rotvec_derivative_jacobian_phi, _numpy.rotvec_derivative_jacobian_phi, (phi, omega,), None, False)
        return r
    out["rotvec_derivative_jacobian_phi"] = rotvec_derivative_jacobian_phi

    def rotvec_derivative_jacobian_omega(phi, omega):
        r = one(266, None, phi, omega)
        if r is NotImplemented:
            r = general(_numpy._SPEC_rotvec_derivative_jacobian_omega, ext.rotvec_derivative_jacobian_omega, _numpy.rotvec_derivative_jacobian_omega, (phi, omega,), None, False)
        return r
    out["rotvec_derivative_jacobian_omega"] = rotvec_derivative_jacobian_omega

    def coning_rotvec_n1_jacobian(dtheta):
        r = one(267, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n1_jacobian, ext.coning_rotvec_n1_jacobian, _numpy.coning_rotvec_n1_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n1_jacobian"] = coning_rotvec_n1_jacobian

    def coning_rotvec_n2_jacobian(dtheta):
        r = one(268, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n2_jacobian, ext.coning_rotvec_n2_jacobian, _numpy.coning_rotvec_n2_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n2_jacobian"] = coning_rotvec_n2_jacobian

    def coning_rotvec_n3_jacobian(dtheta):
        r = one(269, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n3_jacobian, ext.coning_rotvec_n3_jacobian, _numpy.coning_rotvec_n3_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n3_jacobian"] = coning_rotvec_n3_jacobian

    def coning_rotvec_n4_jacobian(dtheta):
        r = one(270, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n4_jacobian, ext.coning_rotvec_n4_jacobian, _numpy.coning_rotvec_n4_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n4_jacobian"] = coning_rotvec_n4_jacobian

    def coning_rotvec_n5_jacobian(dtheta):
        r = one(271, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n5_jacobian, ext.coning_rotvec_n5_jacobian, _numpy.coning_rotvec_n5_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n5_jacobian"] = coning_rotvec_n5_jacobian

    def coning_rotvec_n6_jacobian(dtheta):
        r = one(272, None, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_coning_rotvec_n6_jacobian, ext.coning_rotvec_n6_jacobian, _numpy.coning_rotvec_n6_jacobian, (dtheta,), None, False)
        return r
    out["coning_rotvec_n6_jacobian"] = coning_rotvec_n6_jacobian

    def so3_right_jacobian_jacobian(phi):
        r = one(273, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_right_jacobian_jacobian, ext.so3_right_jacobian_jacobian, _numpy.so3_right_jacobian_jacobian, (phi,), None, False)
        return r
    out["so3_right_jacobian_jacobian"] = so3_right_jacobian_jacobian

    def so3_left_jacobian_jacobian(phi):
        r = one(274, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_left_jacobian_jacobian, ext.so3_left_jacobian_jacobian, _numpy.so3_left_jacobian_jacobian, (phi,), None, False)
        return r
    out["so3_left_jacobian_jacobian"] = so3_left_jacobian_jacobian

    def so3_right_jacobian_inv_jacobian(phi):
        r = one(275, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_right_jacobian_inv_jacobian, ext.so3_right_jacobian_inv_jacobian, _numpy.so3_right_jacobian_inv_jacobian, (phi,), None, False)
        return r
    out["so3_right_jacobian_inv_jacobian"] = so3_right_jacobian_inv_jacobian

    def so3_left_jacobian_inv_jacobian(phi):
        r = one(276, None, phi)
        if r is NotImplemented:
            r = general(_numpy._SPEC_so3_left_jacobian_inv_jacobian, ext.so3_left_jacobian_inv_jacobian, _numpy.so3_left_jacobian_inv_jacobian, (phi,), None, False)
        return r
    out["so3_left_jacobian_inv_jacobian"] = so3_left_jacobian_inv_jacobian

    def quat_boxplus_jacobian_q(q, dtheta, *, tol=None):
        r = one(277, tol, q, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxplus_jacobian_q, ext.quat_boxplus_jacobian_q, _numpy.quat_boxplus_jacobian_q, (q, dtheta,), tol, True)
        return r
    out["quat_boxplus_jacobian_q"] = quat_boxplus_jacobian_q

    def quat_boxplus_jacobian_dtheta(q, dtheta, *, tol=None):
        r = one(278, tol, q, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_boxplus_jacobian_dtheta, ext.quat_boxplus_jacobian_dtheta, _numpy.quat_boxplus_jacobian_dtheta, (q, dtheta,), tol, True)
        return r
    out["quat_boxplus_jacobian_dtheta"] = quat_boxplus_jacobian_dtheta

    def dcm_boxplus_jacobian_R(R, dtheta, *, tol=None):
        r = one(279, tol, R, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxplus_jacobian_R, ext.dcm_boxplus_jacobian_R, _numpy.dcm_boxplus_jacobian_R, (R, dtheta,), tol, True)
        return r
    out["dcm_boxplus_jacobian_R"] = dcm_boxplus_jacobian_R

    def dcm_boxplus_jacobian_dtheta(R, dtheta, *, tol=None):
        r = one(280, tol, R, dtheta)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxplus_jacobian_dtheta, ext.dcm_boxplus_jacobian_dtheta, _numpy.dcm_boxplus_jacobian_dtheta, (R, dtheta,), tol, True)
        return r
    out["dcm_boxplus_jacobian_dtheta"] = dcm_boxplus_jacobian_dtheta

    def dcm_boxminus_jacobian_R1(R1, R0, *, tol=None):
        r = one(281, tol, R1, R0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxminus_jacobian_R1, ext.dcm_boxminus_jacobian_R1, _numpy.dcm_boxminus_jacobian_R1, (R1, R0,), tol, True)
        return r
    out["dcm_boxminus_jacobian_R1"] = dcm_boxminus_jacobian_R1

    def dcm_boxminus_jacobian_R0(R1, R0, *, tol=None):
        r = one(282, tol, R1, R0)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_boxminus_jacobian_R0, ext.dcm_boxminus_jacobian_R0, _numpy.dcm_boxminus_jacobian_R0, (R1, R0,), tol, True)
        return r
    out["dcm_boxminus_jacobian_R0"] = dcm_boxminus_jacobian_R0

    def quat_inverse_rotate_jacobian_q(q, v, *, tol=None):
        r = one(283, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_inverse_rotate_jacobian_q, ext.quat_inverse_rotate_jacobian_q, _numpy.quat_inverse_rotate_jacobian_q, (q, v,), tol, True)
        return r
    out["quat_inverse_rotate_jacobian_q"] = quat_inverse_rotate_jacobian_q

    def quat_inverse_rotate_jacobian_v(q, v, *, tol=None):
        r = one(284, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_inverse_rotate_jacobian_v, ext.quat_inverse_rotate_jacobian_v, _numpy.quat_inverse_rotate_jacobian_v, (q, v,), tol, True)
        return r
    out["quat_inverse_rotate_jacobian_v"] = quat_inverse_rotate_jacobian_v

    def quat_angle_jacobian_q0(q0, q1, *, tol=None):
        r = one(285, tol, q0, q1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_angle_jacobian_q0, ext.quat_angle_jacobian_q0, _numpy.quat_angle_jacobian_q0, (q0, q1,), tol, True)
        return r
    out["quat_angle_jacobian_q0"] = quat_angle_jacobian_q0

    def quat_angle_jacobian_q1(q0, q1, *, tol=None):
        r = one(286, tol, q0, q1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_angle_jacobian_q1, ext.quat_angle_jacobian_q1, _numpy.quat_angle_jacobian_q1, (q0, q1,), tol, True)
        return r
    out["quat_angle_jacobian_q1"] = quat_angle_jacobian_q1

    def dcm_angle_jacobian_R0(R0, R1, *, tol=None):
        r = one(287, tol, R0, R1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_angle_jacobian_R0, ext.dcm_angle_jacobian_R0, _numpy.dcm_angle_jacobian_R0, (R0, R1,), tol, True)
        return r
    out["dcm_angle_jacobian_R0"] = dcm_angle_jacobian_R0

    def dcm_angle_jacobian_R1(R0, R1, *, tol=None):
        r = one(288, tol, R0, R1)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_angle_jacobian_R1, ext.dcm_angle_jacobian_R1, _numpy.dcm_angle_jacobian_R1, (R0, R1,), tol, True)
        return r
    out["dcm_angle_jacobian_R1"] = dcm_angle_jacobian_R1

    def quat_slerp_jacobian_q0(q0, q1, t, *, tol=None):
        r = one(289, tol, q0, q1, t)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_slerp_jacobian_q0, ext.quat_slerp_jacobian_q0, _numpy.quat_slerp_jacobian_q0, (q0, q1, t,), tol, True)
        return r
    out["quat_slerp_jacobian_q0"] = quat_slerp_jacobian_q0

    def quat_slerp_jacobian_q1(q0, q1, t, *, tol=None):
        r = one(290, tol, q0, q1, t)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_slerp_jacobian_q1, ext.quat_slerp_jacobian_q1, _numpy.quat_slerp_jacobian_q1, (q0, q1, t,), tol, True)
        return r
    out["quat_slerp_jacobian_q1"] = quat_slerp_jacobian_q1

    def quat_slerp_jacobian_t(q0, q1, t, *, tol=None):
        r = one(291, tol, q0, q1, t)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_slerp_jacobian_t, ext.quat_slerp_jacobian_t, _numpy.quat_slerp_jacobian_t, (q0, q1, t,), tol, True)
        return r
    out["quat_slerp_jacobian_t"] = quat_slerp_jacobian_t

    def quat_from_two_vectors_jacobian_a(a, b):
        r = one(292, None, a, b)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_from_two_vectors_jacobian_a, ext.quat_from_two_vectors_jacobian_a, _numpy.quat_from_two_vectors_jacobian_a, (a, b,), None, False)
        return r
    out["quat_from_two_vectors_jacobian_a"] = quat_from_two_vectors_jacobian_a

    def quat_from_two_vectors_jacobian_b(a, b):
        r = one(293, None, a, b)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_from_two_vectors_jacobian_b, ext.quat_from_two_vectors_jacobian_b, _numpy.quat_from_two_vectors_jacobian_b, (a, b,), None, False)
        return r
    out["quat_from_two_vectors_jacobian_b"] = quat_from_two_vectors_jacobian_b

    def dcm_orthonormalize_jacobian(R):
        r = one(294, None, R)
        if r is NotImplemented:
            r = general(_numpy._SPEC_dcm_orthonormalize_jacobian, ext.dcm_orthonormalize_jacobian, _numpy.dcm_orthonormalize_jacobian, (R,), None, False)
        return r
    out["dcm_orthonormalize_jacobian"] = dcm_orthonormalize_jacobian

    def quat_to_dcm_tangent_jacobian(q, *, tol=None):
        r = one(295, tol, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_dcm_tangent_jacobian, ext.quat_to_dcm_tangent_jacobian, _numpy.quat_to_dcm_tangent_jacobian, (q,), tol, True)
        return r
    out["quat_to_dcm_tangent_jacobian"] = quat_to_dcm_tangent_jacobian

    def quat_rotate_tangent_jacobian_q(q, v, *, tol=None):
        r = one(296, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_rotate_tangent_jacobian_q, ext.quat_rotate_tangent_jacobian_q, _numpy.quat_rotate_tangent_jacobian_q, (q, v,), tol, True)
        return r
    out["quat_rotate_tangent_jacobian_q"] = quat_rotate_tangent_jacobian_q

    def quat_to_rotvec_tangent_jacobian(q):
        r = one(297, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rotvec_tangent_jacobian, ext.quat_to_rotvec_tangent_jacobian, _numpy.quat_to_rotvec_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_rotvec_tangent_jacobian"] = quat_to_rotvec_tangent_jacobian

    def quat_to_euler_xyz_tangent_jacobian(q):
        r = one(298, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyz_tangent_jacobian, ext.quat_to_euler_xyz_tangent_jacobian, _numpy.quat_to_euler_xyz_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xyz_tangent_jacobian"] = quat_to_euler_xyz_tangent_jacobian

    def quat_to_euler_xzy_tangent_jacobian(q):
        r = one(299, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzy_tangent_jacobian, ext.quat_to_euler_xzy_tangent_jacobian, _numpy.quat_to_euler_xzy_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xzy_tangent_jacobian"] = quat_to_euler_xzy_tangent_jacobian

    def quat_to_euler_yxz_tangent_jacobian(q):
        r = one(300, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxz_tangent_jacobian, ext.quat_to_euler_yxz_tangent_jacobian, _numpy.quat_to_euler_yxz_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yxz_tangent_jacobian"] = quat_to_euler_yxz_tangent_jacobian

    def quat_to_euler_yzx_tangent_jacobian(q):
        r = one(301, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzx_tangent_jacobian, ext.quat_to_euler_yzx_tangent_jacobian, _numpy.quat_to_euler_yzx_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yzx_tangent_jacobian"] = quat_to_euler_yzx_tangent_jacobian

    def quat_to_euler_zxy_tangent_jacobian(q):
        r = one(302, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxy_tangent_jacobian, ext.quat_to_euler_zxy_tangent_jacobian, _numpy.quat_to_euler_zxy_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zxy_tangent_jacobian"] = quat_to_euler_zxy_tangent_jacobian

    def quat_to_euler_zyx_tangent_jacobian(q):
        r = one(303, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyx_tangent_jacobian, ext.quat_to_euler_zyx_tangent_jacobian, _numpy.quat_to_euler_zyx_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zyx_tangent_jacobian"] = quat_to_euler_zyx_tangent_jacobian

    def quat_to_euler_xyx_tangent_jacobian(q):
        r = one(304, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xyx_tangent_jacobian, ext.quat_to_euler_xyx_tangent_jacobian, _numpy.quat_to_euler_xyx_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xyx_tangent_jacobian"] = quat_to_euler_xyx_tangent_jacobian

    def quat_to_euler_xzx_tangent_jacobian(q):
        r = one(305, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_xzx_tangent_jacobian, ext.quat_to_euler_xzx_tangent_jacobian, _numpy.quat_to_euler_xzx_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_xzx_tangent_jacobian"] = quat_to_euler_xzx_tangent_jacobian

    def quat_to_euler_yxy_tangent_jacobian(q):
        r = one(306, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yxy_tangent_jacobian, ext.quat_to_euler_yxy_tangent_jacobian, _numpy.quat_to_euler_yxy_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yxy_tangent_jacobian"] = quat_to_euler_yxy_tangent_jacobian

    def quat_to_euler_yzy_tangent_jacobian(q):
        r = one(307, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_yzy_tangent_jacobian, ext.quat_to_euler_yzy_tangent_jacobian, _numpy.quat_to_euler_yzy_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_yzy_tangent_jacobian"] = quat_to_euler_yzy_tangent_jacobian

    def quat_to_euler_zxz_tangent_jacobian(q):
        r = one(308, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zxz_tangent_jacobian, ext.quat_to_euler_zxz_tangent_jacobian, _numpy.quat_to_euler_zxz_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zxz_tangent_jacobian"] = quat_to_euler_zxz_tangent_jacobian

    def quat_to_euler_zyz_tangent_jacobian(q):
        r = one(309, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_euler_zyz_tangent_jacobian, ext.quat_to_euler_zyz_tangent_jacobian, _numpy.quat_to_euler_zyz_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_euler_zyz_tangent_jacobian"] = quat_to_euler_zyz_tangent_jacobian

    def quat_to_rpy_tangent_jacobian(q):
        r = one(310, None, q)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_to_rpy_tangent_jacobian, ext.quat_to_rpy_tangent_jacobian, _numpy.quat_to_rpy_tangent_jacobian, (q,), None, False)
        return r
    out["quat_to_rpy_tangent_jacobian"] = quat_to_rpy_tangent_jacobian

    def quat_inverse_rotate_tangent_jacobian_q(q, v, *, tol=None):
        r = one(311, tol, q, v)
        if r is NotImplemented:
            r = general(_numpy._SPEC_quat_inverse_rotate_tangent_jacobian_q, ext.quat_inverse_rotate_tangent_jacobian_q, _numpy.quat_inverse_rotate_tangent_jacobian_q, (q, v,), tol, True)
        return r
    out["quat_inverse_rotate_tangent_jacobian_q"] = quat_inverse_rotate_tangent_jacobian_q
    for name, f in out.items():
        f.__doc__ = getattr(_numpy, name).__doc__
        f.__module__ = "attitude"
    return out
