/* Prototypes of the textbook competitors (textbook.c); same signatures as attitude.h. */
#ifndef BENCH_TEXTBOOK_H
#define BENCH_TEXTBOOK_H

#define TB_DECLARE(T, S) \
    void tb_skew_##S(const T v[3], T S_[9]); \
    void tb_rodrigues_rotate_##S(const T k[3], T theta, const T v[3], T out[3]); \
    void tb_axis_angle_to_dcm_##S(const T k[3], T theta, T R[9]); \
    void tb_axis_angle_to_quat_##S(const T k[3], T theta, T q[4]); \
    void tb_quat_to_dcm_##S(const T q[4], T R[9]); \
    void tb_quat_multiply_##S(const T p[4], const T q[4], T r[4]); \
    void tb_quat_conjugate_##S(const T q[4], T qc[4]); \
    void tb_quat_normalize_##S(const T q[4], T qn[4]); \
    void tb_quat_rotate_##S(const T q[4], const T v[3], T out[3]); \
    void tb_dcm_to_quat_##S(const T R[9], T q[4]); \
    void tb_rotvec_to_quat_##S(const T phi[3], T q[4]); \
    void tb_rotvec_to_dcm_##S(const T phi[3], T R[9]); \
    void tb_rotvec_to_dcm_small_##S(const T phi[3], T R[9]); \
    void tb_quat_to_rotvec_##S(const T q[4], T phi[3]); \
    void tb_dcm_to_rotvec_##S(const T R[9], T phi[3]); \
    void tb_euler_zyx_to_dcm_##S(const T a[3], T R[9]); \
    void tb_euler_zyx_to_quat_##S(const T a[3], T q[4]); \
    void tb_quat_to_euler_zyx_##S(const T q[4], T a[3]); \
    void tb_dcm_to_euler_zyx_##S(const T R[9], T a[3]); \
    void tb_rpy_to_dcm_##S(const T rpy[3], T R[9]); \
    void tb_rpy_to_quat_##S(const T rpy[3], T q[4]); \
    void tb_quat_to_rpy_##S(const T q[4], T rpy[3]); \
    void tb_dcm_to_rpy_##S(const T R[9], T rpy[3]); \
    void tb_att_to_dcm_##S(const T att[3], T R[9]); \
    void tb_dcm_to_att_##S(const T R[9], T att[3]);

TB_DECLARE(double, f64)
TB_DECLARE(float, f32)

#endif
