/*
 * _attitude_ufunc_f32.c - the float loops of the extension _attitude_ufunc (NumPy
 * generalized ufuncs) calling the generated att_*_f32, which are #included
 * below (one translation unit with them: the calls inline).
 *
 * GENERATED FILE: written by `python -m derive` from
 * templates/ext/ufunc_prec.c.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
 * derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Each row passes one fused check (finite, non-zero, unit norm -> x / |x|,
 * rotation: det > 0 and ||R^T R - I||_F^2 <= tol^2) with the criteria and
 * arithmetic of the NumPy package; a bad row raises DomainError (attitude.NAME
 * then names the row).  NumPy releases the GIL around the loops.
 */
#include "_attitude_ufunc.h"

/* hidden: the att_* functions are not exported, so the compiler may inline them
 * (a default-visibility function in a shared object could be interposed) */
#if defined(__GNUC__)
#pragma GCC visibility push(hidden)
#endif
#include "attitude_f32.c"

ATT_CHECKS(float, f32, sqrtf, fabsf, 0x1.0000000000000p-21f)

/* ------------------------------------------------------------ kernels */
static void att_fail_skew_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "v", };
    att_raise("skew", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* skew (3)->(3,3), float */
static inline int chk_skew_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_skew_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_skew_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_skew_f32(code, which, tol);
            return;
        }
        att_skew_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_skew_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_skew_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_skew_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rodrigues_rotate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", "v", };
    att_raise("rodrigues_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rodrigues_rotate (3),(),(3)->(3), float */
static inline int chk_rodrigues_rotate_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_rodrigues_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float x2[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x2[0] = ATT_LD(float, p2);
        x2[1] = ATT_LD(float, p2 + s5);
        x2[2] = ATT_LD(float, p2 + 2*s5);
        code = chk_rodrigues_rotate_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate_f32(code, which, tol);
            return;
        }
        att_rodrigues_rotate_f32(x0, *x1, x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rodrigues_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rodrigues_rotate_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_f32(x[0], *x[1], x[2], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_dcm (3),()->(3,3), float */
static inline int chk_axis_angle_to_dcm_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_dcm_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_dcm_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_dcm_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + s4, y0[3]);
        ATT_ST(float, p2 + s4 + s5, y0[4]);
        ATT_ST(float, p2 + s4 + 2*s5, y0[5]);
        ATT_ST(float, p2 + 2*s4, y0[6]);
        ATT_ST(float, p2 + 2*s4 + s5, y0[7]);
        ATT_ST(float, p2 + 2*s4 + 2*s5, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_dcm_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_dcm_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_quat (3),()->(4), float */
static inline int chk_axis_angle_to_quat_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_quat_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_quat_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_quat_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s4, y0[1]);
        ATT_ST(float, p2 + 2*s4, y0[2]);
        ATT_ST(float, p2 + 3*s4, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_quat_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_quat_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_quat_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_dcm (4)->(3,3), float */
static inline int chk_quat_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_dcm_f32(code, which, tol);
            return;
        }
        att_quat_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_multiply_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "p", "q", };
    att_raise("quat_multiply", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_multiply (4),(4)->(4), float */
static inline int chk_quat_multiply_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_multiply_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_multiply_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_multiply_f32(code, which, tol);
            return;
        }
        att_quat_multiply_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_multiply_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_multiply_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_multiply_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_conjugate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_conjugate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_conjugate (4)->(4), float */
static inline int chk_quat_conjugate_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_conjugate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_conjugate_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_conjugate_f32(code, which, tol);
            return;
        }
        att_quat_conjugate_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_conjugate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_conjugate_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_conjugate_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_normalize_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_normalize", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_normalize (4)->(4), float */
static inline int chk_quat_normalize_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_normalize_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_normalize_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_normalize_f32(code, which, tol);
            return;
        }
        att_quat_normalize_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_normalize_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_normalize_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_normalize_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_rotate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_rotate (4),(3)->(3), float */
static inline int chk_quat_rotate_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_rotate_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate_f32(code, which, tol);
            return;
        }
        att_quat_rotate_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_rotate_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_quat (3,3)->(4), float */
static inline int chk_dcm_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_quat_f32(code, which, tol);
            return;
        }
        att_dcm_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_quat (3)->(4), float */
static inline int chk_rotvec_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_quat_f32(code, which, tol);
            return;
        }
        att_rotvec_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm (3)->(3,3), float */
static inline int chk_rotvec_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_f32(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm_small_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm_small", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm_small (3)->(3,3), float */
static inline int chk_rotvec_to_dcm_small_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_dcm_small_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_dcm_small_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_small_f32(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_small_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_dcm_small_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_dcm_small_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_small_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rotvec_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rotvec", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rotvec (4)->(3), float */
static inline int chk_quat_to_rotvec_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rotvec_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rotvec_f32(code, which, tol);
            return;
        }
        att_quat_to_rotvec_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rotvec_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rotvec_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rotvec_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rotvec_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rotvec", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rotvec (3,3)->(3), float */
static inline int chk_dcm_to_rotvec_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rotvec_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rotvec_f32(code, which, tol);
            return;
        }
        att_dcm_to_rotvec_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_rotvec_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_rotvec_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rotvec_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_dcm (3)->(3,3), float */
static inline int chk_euler_xyz_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyz_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_xyz_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_quat (3)->(4), float */
static inline int chk_euler_xyz_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyz_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_xyz_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyz (4)->(3), float */
static inline int chk_quat_to_euler_xyz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyz_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyz (3,3)->(3), float */
static inline int chk_dcm_to_euler_xyz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyz_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xyz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_dcm (3)->(3,3), float */
static inline int chk_euler_xzy_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzy_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_xzy_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_quat (3)->(4), float */
static inline int chk_euler_xzy_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzy_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_xzy_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzy (4)->(3), float */
static inline int chk_quat_to_euler_xzy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzy_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzy (3,3)->(3), float */
static inline int chk_dcm_to_euler_xzy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzy_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xzy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_dcm (3)->(3,3), float */
static inline int chk_euler_yxz_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxz_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_yxz_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_quat (3)->(4), float */
static inline int chk_euler_yxz_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxz_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_yxz_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxz (4)->(3), float */
static inline int chk_quat_to_euler_yxz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxz_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxz (3,3)->(3), float */
static inline int chk_dcm_to_euler_yxz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxz_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yxz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_dcm (3)->(3,3), float */
static inline int chk_euler_yzx_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzx_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_yzx_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_quat (3)->(4), float */
static inline int chk_euler_yzx_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzx_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_yzx_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzx (4)->(3), float */
static inline int chk_quat_to_euler_yzx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzx_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzx (3,3)->(3), float */
static inline int chk_dcm_to_euler_yzx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzx_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yzx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_dcm (3)->(3,3), float */
static inline int chk_euler_zxy_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxy_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_zxy_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_quat (3)->(4), float */
static inline int chk_euler_zxy_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxy_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_zxy_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxy (4)->(3), float */
static inline int chk_quat_to_euler_zxy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxy_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxy (3,3)->(3), float */
static inline int chk_dcm_to_euler_zxy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxy_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zxy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_dcm (3)->(3,3), float */
static inline int chk_euler_zyx_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyx_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_zyx_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_quat (3)->(4), float */
static inline int chk_euler_zyx_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyx_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_zyx_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyx (4)->(3), float */
static inline int chk_quat_to_euler_zyx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyx_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyx (3,3)->(3), float */
static inline int chk_dcm_to_euler_zyx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyx_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zyx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_dcm (3)->(3,3), float */
static inline int chk_euler_xyx_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyx_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_xyx_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_quat (3)->(4), float */
static inline int chk_euler_xyx_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyx_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_xyx_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyx (4)->(3), float */
static inline int chk_quat_to_euler_xyx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyx_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyx (3,3)->(3), float */
static inline int chk_dcm_to_euler_xyx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyx_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xyx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_dcm (3)->(3,3), float */
static inline int chk_euler_xzx_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzx_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_xzx_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_quat (3)->(4), float */
static inline int chk_euler_xzx_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzx_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_xzx_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzx (4)->(3), float */
static inline int chk_quat_to_euler_xzx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzx_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzx_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzx (3,3)->(3), float */
static inline int chk_dcm_to_euler_xzx_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzx_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzx_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzx_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xzx_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_dcm (3)->(3,3), float */
static inline int chk_euler_yxy_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxy_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_yxy_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_quat (3)->(4), float */
static inline int chk_euler_yxy_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxy_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_yxy_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxy (4)->(3), float */
static inline int chk_quat_to_euler_yxy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxy_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxy (3,3)->(3), float */
static inline int chk_dcm_to_euler_yxy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxy_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yxy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_dcm (3)->(3,3), float */
static inline int chk_euler_yzy_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzy_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_yzy_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_quat (3)->(4), float */
static inline int chk_euler_yzy_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzy_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_yzy_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzy (4)->(3), float */
static inline int chk_quat_to_euler_yzy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzy_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzy (3,3)->(3), float */
static inline int chk_dcm_to_euler_yzy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzy_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yzy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_dcm (3)->(3,3), float */
static inline int chk_euler_zxz_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxz_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_zxz_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_quat (3)->(4), float */
static inline int chk_euler_zxz_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxz_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_zxz_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxz (4)->(3), float */
static inline int chk_quat_to_euler_zxz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxz_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxz (3,3)->(3), float */
static inline int chk_dcm_to_euler_zxz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxz_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zxz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_dcm (3)->(3,3), float */
static inline int chk_euler_zyz_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyz_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_dcm_f32(code, which, tol);
            return;
        }
        att_euler_zyz_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_quat (3)->(4), float */
static inline int chk_euler_zyz_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyz_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_quat_f32(code, which, tol);
            return;
        }
        att_euler_zyz_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyz (4)->(3), float */
static inline int chk_quat_to_euler_zyz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyz_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyz_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyz (3,3)->(3), float */
static inline int chk_dcm_to_euler_zyz_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyz_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyz_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyz_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zyz_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_dcm (3)->(3,3), float */
static inline int chk_rpy_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rpy_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_dcm_f32(code, which, tol);
            return;
        }
        att_rpy_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_quat_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_quat (3)->(4), float */
static inline int chk_rpy_to_quat_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rpy_to_quat_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_quat_f32(code, which, tol);
            return;
        }
        att_rpy_to_quat_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        ATT_ST(float, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_to_quat_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rpy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rpy (4)->(3), float */
static inline int chk_quat_to_rpy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rpy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rpy_f32(code, which, tol);
            return;
        }
        att_quat_to_rpy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s3, y0[1]);
        ATT_ST(float, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rpy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rpy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rpy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rpy (3,3)->(3), float */
static inline int chk_dcm_to_rpy_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rpy_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rpy_f32(code, which, tol);
            return;
        }
        att_dcm_to_rpy_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_rpy_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rpy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_att_to_dcm_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", };
    att_raise("att_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_to_dcm (3)->(3,3), float */
static inline int chk_att_to_dcm_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_att_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_att_to_dcm_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_att_to_dcm_f32(code, which, tol);
            return;
        }
        att_att_to_dcm_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_att_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_att_to_dcm_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_att_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_att_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_att", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_att (3,3)->(3), float */
static inline int chk_dcm_to_att_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_att_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_att_f32(code, which, tol);
            return;
        }
        att_dcm_to_att_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_att_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_att_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_att_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_derivative_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", };
    att_raise("quat_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_derivative (4),(3)->(4), float */
static inline int chk_quat_derivative_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_derivative_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_derivative_f32(code, which, tol);
            return;
        }
        att_quat_derivative_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_derivative_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_derivative_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", };
    att_raise("dcm_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_derivative (3,3),(3)->(3,3), float */
static inline int chk_dcm_derivative_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_derivative_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_derivative_f32(code, which, tol);
            return;
        }
        att_dcm_derivative_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + s6, y0[3]);
        ATT_ST(float, p2 + s6 + s7, y0[4]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p2 + 2*s6, y0[6]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_derivative_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_integrate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", "dt", };
    att_raise("quat_integrate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_integrate (4),(3),()->(4), float */
static inline int chk_quat_integrate_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float x2[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_integrate_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate_f32(code, which, tol);
            return;
        }
        att_quat_integrate_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        ATT_ST(float, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_integrate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_integrate_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_dcm_integrate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", "dt", };
    att_raise("dcm_integrate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_integrate (3,3),(3),()->(3,3), float */
static inline int chk_dcm_integrate_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    char *p1 = args[1];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s7 = steps[7];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float x2[1];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s5);
        x0[2] = ATT_LD(float, p0 + 2*s5);
        x0[3] = ATT_LD(float, p0 + s4);
        x0[4] = ATT_LD(float, p0 + s4 + s5);
        x0[5] = ATT_LD(float, p0 + s4 + 2*s5);
        x0[6] = ATT_LD(float, p0 + 2*s4);
        x0[7] = ATT_LD(float, p0 + 2*s4 + s5);
        x0[8] = ATT_LD(float, p0 + 2*s4 + 2*s5);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x2[0] = ATT_LD(float, p2);
        code = chk_dcm_integrate_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate_f32(code, which, tol);
            return;
        }
        att_dcm_integrate_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s8, y0[1]);
        ATT_ST(float, p3 + 2*s8, y0[2]);
        ATT_ST(float, p3 + s7, y0[3]);
        ATT_ST(float, p3 + s7 + s8, y0[4]);
        ATT_ST(float, p3 + s7 + 2*s8, y0[5]);
        ATT_ST(float, p3 + 2*s7, y0[6]);
        ATT_ST(float, p3 + 2*s7 + s8, y0[7]);
        ATT_ST(float, p3 + 2*s7 + 2*s8, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_integrate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_integrate_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xyz_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyz_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_xyz_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyz_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xyz_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyz_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyz_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyz_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyz_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xzy_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzy_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_xzy_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xzy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzy_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yxz_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxz_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_yxz_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxz_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yxz_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxz_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxz_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxz_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxz_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yzx_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzx_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_yzx_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzx_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yzx_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzx_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzx_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzx_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzx_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zxy_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxy_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_zxy_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zxy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxy_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zyx_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyx_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_zyx_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyx_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zyx_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyx_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyx_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyx_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyx_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xyx_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyx_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_xyx_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyx_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xyx_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyx_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyx_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyx_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyx_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xzx_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzx_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_xzx_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzx_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xzx_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzx_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzx_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzx_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzx_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yxy_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxy_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_yxy_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yxy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxy_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yzy_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzy_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_yzy_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yzy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzy_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zxz_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxz_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_zxz_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxz_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zxz_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxz_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxz_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxz_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxz_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zyz_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyz_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_euler_zyz_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyz_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zyz_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyz_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyz_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyz_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyz_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rpy_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "rpy_rates", };
    att_raise("rpy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_rates_to_omega (3),(3)->(3), float */
static inline int chk_rpy_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rpy_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_rpy_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_rpy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "omega", };
    att_raise("omega_to_rpy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_rpy_rates (3),(3)->(3), float */
static inline int chk_omega_to_rpy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_rpy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_rpy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_rpy_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_rpy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_rpy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_rpy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_rpy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_att_rates_to_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "att_rates", };
    att_raise("att_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_rates_to_omega (3),(3)->(3), float */
static inline int chk_att_rates_to_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_att_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_att_rates_to_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_att_rates_to_omega_f32(code, which, tol);
            return;
        }
        att_att_rates_to_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_att_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_att_rates_to_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_att_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_att_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "omega", };
    att_raise("omega_to_att_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_att_rates (3),(3)->(3), float */
static inline int chk_omega_to_att_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_att_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_att_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_att_rates_f32(code, which, tol);
            return;
        }
        att_omega_to_att_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_att_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_att_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_att_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rotvec_derivative_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", "omega", };
    att_raise("rotvec_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_derivative (3),(3)->(3), float */
static inline int chk_rotvec_derivative_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rotvec_derivative_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_derivative_f32(code, which, tol);
            return;
        }
        att_rotvec_derivative_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_derivative_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n1 (1,3)->(3), float */
static inline int chk_coning_rotvec_n1_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        code = chk_coning_rotvec_n1_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n1_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n1_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n1_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n1_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n2_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n2", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n2 (2,3)->(3), float */
static inline int chk_coning_rotvec_n2_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 6)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n2_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[6];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        code = chk_coning_rotvec_n2_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n2_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n2_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n2_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n2_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n2_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n3_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n3", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n3 (3,3)->(3), float */
static inline int chk_coning_rotvec_n3_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n3_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_coning_rotvec_n3_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n3_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n3_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n3_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n3_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n3_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n4_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n4", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n4 (4,3)->(3), float */
static inline int chk_coning_rotvec_n4_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 12)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n4_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[12];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        code = chk_coning_rotvec_n4_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n4_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n4_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n4_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n4_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n4_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n5_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n5", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n5 (5,3)->(3), float */
static inline int chk_coning_rotvec_n5_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 15)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n5_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[15];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(float, p0 + 4*s2);
        x0[13] = ATT_LD(float, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(float, p0 + 4*s2 + 2*s3);
        code = chk_coning_rotvec_n5_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n5_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n5_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n5_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n5_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n5_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n6_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n6", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n6 (6,3)->(3), float */
static inline int chk_coning_rotvec_n6_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 18)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n6_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[18];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(float, p0 + 4*s2);
        x0[13] = ATT_LD(float, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(float, p0 + 4*s2 + 2*s3);
        x0[15] = ATT_LD(float, p0 + 5*s2);
        x0[16] = ATT_LD(float, p0 + 5*s2 + s3);
        x0[17] = ATT_LD(float, p0 + 5*s2 + 2*s3);
        code = chk_coning_rotvec_n6_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n6_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n6_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n6_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n6_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n6_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian (3)->(3,3), float */
static inline int chk_so3_right_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_right_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_right_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_right_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_right_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_right_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian (3)->(3,3), float */
static inline int chk_so3_left_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_left_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_left_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_left_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_left_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_left_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian_inv_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian_inv", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian_inv (3)->(3,3), float */
static inline int chk_so3_right_jacobian_inv_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_right_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_right_jacobian_inv_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_inv_f32(code, which, tol);
            return;
        }
        att_so3_right_jacobian_inv_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_right_jacobian_inv_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_right_jacobian_inv_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_inv_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian_inv_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian_inv", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian_inv (3)->(3,3), float */
static inline int chk_so3_left_jacobian_inv_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_left_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_left_jacobian_inv_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_inv_f32(code, which, tol);
            return;
        }
        att_so3_left_jacobian_inv_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_left_jacobian_inv_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_left_jacobian_inv_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_inv_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_boxplus_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "dtheta", };
    att_raise("quat_boxplus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxplus (4),(3)->(4), float */
static inline int chk_quat_boxplus_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_boxplus_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxplus_f32(code, which, tol);
            return;
        }
        att_quat_boxplus_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxplus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxplus_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxplus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus (4),(4)->(3), float */
static inline int chk_quat_boxminus_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_boxminus_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_f32(code, which, tol);
            return;
        }
        att_quat_boxminus_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxminus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxminus_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxplus_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "dtheta", };
    att_raise("dcm_boxplus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxplus (3,3),(3)->(3,3), float */
static inline int chk_dcm_boxplus_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_boxplus_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxplus_f32(code, which, tol);
            return;
        }
        att_dcm_boxplus_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + s6, y0[3]);
        ATT_ST(float, p2 + s6 + s7, y0[4]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p2 + 2*s6, y0[6]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxplus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxplus_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxplus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxminus_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R1", "R0", };
    att_raise("dcm_boxminus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxminus (3,3),(3,3)->(3), float */
static inline int chk_dcm_boxminus_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_boxminus_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxminus_f32(code, which, tol);
            return;
        }
        att_dcm_boxminus_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxminus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxminus_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxminus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus_jacobian_q1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus_jacobian_q1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus_jacobian_q1 (4),(4)->(3,3), float */
static inline int chk_quat_boxminus_jacobian_q1_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxminus_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_boxminus_jacobian_q1_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q1_f32(code, which, tol);
            return;
        }
        att_quat_boxminus_jacobian_q1_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxminus_jacobian_q1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxminus_jacobian_q1_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q1_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus_jacobian_q0_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus_jacobian_q0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus_jacobian_q0 (4),(4)->(3,3), float */
static inline int chk_quat_boxminus_jacobian_q0_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxminus_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_boxminus_jacobian_q0_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q0_f32(code, which, tol);
            return;
        }
        att_quat_boxminus_jacobian_q0_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxminus_jacobian_q0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxminus_jacobian_q0_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q0_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_inverse_rotate_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_inverse_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_inverse_rotate (4),(3)->(3), float */
static inline int chk_quat_inverse_rotate_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_inverse_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_inverse_rotate_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate_f32(code, which, tol);
            return;
        }
        att_quat_inverse_rotate_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_inverse_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_inverse_rotate_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_angle_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", };
    att_raise("quat_angle", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_angle (4),(4)->(), float */
static inline int chk_quat_angle_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[1];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_angle_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_angle_f32(code, which, tol);
            return;
        }
        att_quat_angle_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_angle_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_angle_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_angle_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_angle_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R0", "R1", };
    att_raise("dcm_angle", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_angle (3,3),(3,3)->(), float */
static inline int chk_dcm_angle_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[1];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_angle_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_angle_f32(code, which, tol);
            return;
        }
        att_dcm_angle_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_angle_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_angle_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_angle_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_slerp_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", "t", };
    att_raise("quat_slerp", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_slerp (4),(4),()->(4), float */
static inline int chk_quat_slerp_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_slerp_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float x2[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x1[3] = ATT_LD(float, p1 + 3*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_slerp_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp_f32(code, which, tol);
            return;
        }
        att_quat_slerp_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        ATT_ST(float, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_slerp_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_slerp_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_from_two_vectors_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "a", "b", };
    att_raise("quat_from_two_vectors", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_from_two_vectors (3),(3)->(4), float */
static inline int chk_quat_from_two_vectors_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 3)) { *which = 0; return ATT_ZERO; }
    if (att_zero_f32(x1, 3)) { *which = 1; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_from_two_vectors_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_from_two_vectors_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_from_two_vectors_f32(code, which, tol);
            return;
        }
        att_quat_from_two_vectors_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_from_two_vectors_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_from_two_vectors_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_from_two_vectors_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_orthonormalize_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_orthonormalize", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_orthonormalize (3,3)->(3,3), float */
static inline int chk_dcm_orthonormalize_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_orthonormalize_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_orthonormalize_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_orthonormalize_f32(code, which, tol);
            return;
        }
        att_dcm_orthonormalize_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + s4, y0[3]);
        ATT_ST(float, p1 + s4 + s5, y0[4]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[5]);
        ATT_ST(float, p1 + 2*s4, y0[6]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[7]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_orthonormalize_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_orthonormalize_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_orthonormalize_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_skew_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "v", };
    att_raise("skew_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* skew_jacobian (3)->(9,3), float */
static inline int chk_skew_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_skew_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_skew_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_skew_jacobian_f32(code, which, tol);
            return;
        }
        att_skew_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_skew_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_skew_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_skew_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rodrigues_rotate_jacobian_k_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", "v", };
    att_raise("rodrigues_rotate_jacobian_k", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rodrigues_rotate_jacobian_k (3),(),(3)->(3,3), float */
static inline int chk_rodrigues_rotate_jacobian_k_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_rodrigues_rotate_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float x2[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x2[0] = ATT_LD(float, p2);
        x2[1] = ATT_LD(float, p2 + s5);
        x2[2] = ATT_LD(float, p2 + 2*s5);
        code = chk_rodrigues_rotate_jacobian_k_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate_jacobian_k_f32(code, which, tol);
            return;
        }
        att_rodrigues_rotate_jacobian_k_f32(x0, *x1, x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + s6, y0[3]);
        ATT_ST(float, p3 + s6 + s7, y0[4]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p3 + 2*s6, y0[6]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rodrigues_rotate_jacobian_k_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rodrigues_rotate_jacobian_k_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_jacobian_k_f32(x[0], *x[1], x[2], y);
    return ATT_OK;
}

static void att_fail_rodrigues_rotate_jacobian_theta_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", "v", };
    att_raise("rodrigues_rotate_jacobian_theta", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rodrigues_rotate_jacobian_theta (3),(),(3)->(3,1), float */
static inline int chk_rodrigues_rotate_jacobian_theta_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_rodrigues_rotate_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float x2[3];
        float y0[3];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x2[0] = ATT_LD(float, p2);
        x2[1] = ATT_LD(float, p2 + s5);
        x2[2] = ATT_LD(float, p2 + 2*s5);
        code = chk_rodrigues_rotate_jacobian_theta_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate_jacobian_theta_f32(code, which, tol);
            return;
        }
        att_rodrigues_rotate_jacobian_theta_f32(x0, *x1, x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rodrigues_rotate_jacobian_theta_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rodrigues_rotate_jacobian_theta_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_jacobian_theta_f32(x[0], *x[1], x[2], y);
    return ATT_OK;
}

static void att_fail_rodrigues_rotate_jacobian_v_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", "v", };
    att_raise("rodrigues_rotate_jacobian_v", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rodrigues_rotate_jacobian_v (3),(),(3)->(3,3), float */
static inline int chk_rodrigues_rotate_jacobian_v_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_rodrigues_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float x2[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x2[0] = ATT_LD(float, p2);
        x2[1] = ATT_LD(float, p2 + s5);
        x2[2] = ATT_LD(float, p2 + 2*s5);
        code = chk_rodrigues_rotate_jacobian_v_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate_jacobian_v_f32(code, which, tol);
            return;
        }
        att_rodrigues_rotate_jacobian_v_f32(x0, *x1, x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + s6, y0[3]);
        ATT_ST(float, p3 + s6 + s7, y0[4]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p3 + 2*s6, y0[6]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rodrigues_rotate_jacobian_v_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rodrigues_rotate_jacobian_v_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_jacobian_v_f32(x[0], *x[1], x[2], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_dcm_jacobian_k_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_dcm_jacobian_k", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_dcm_jacobian_k (3),()->(9,3), float */
static inline int chk_axis_angle_to_dcm_jacobian_k_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_dcm_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_dcm_jacobian_k_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_dcm_jacobian_k_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_dcm_jacobian_k_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + s4, y0[3]);
        ATT_ST(float, p2 + s4 + s5, y0[4]);
        ATT_ST(float, p2 + s4 + 2*s5, y0[5]);
        ATT_ST(float, p2 + 2*s4, y0[6]);
        ATT_ST(float, p2 + 2*s4 + s5, y0[7]);
        ATT_ST(float, p2 + 2*s4 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 3*s4, y0[9]);
        ATT_ST(float, p2 + 3*s4 + s5, y0[10]);
        ATT_ST(float, p2 + 3*s4 + 2*s5, y0[11]);
        ATT_ST(float, p2 + 4*s4, y0[12]);
        ATT_ST(float, p2 + 4*s4 + s5, y0[13]);
        ATT_ST(float, p2 + 4*s4 + 2*s5, y0[14]);
        ATT_ST(float, p2 + 5*s4, y0[15]);
        ATT_ST(float, p2 + 5*s4 + s5, y0[16]);
        ATT_ST(float, p2 + 5*s4 + 2*s5, y0[17]);
        ATT_ST(float, p2 + 6*s4, y0[18]);
        ATT_ST(float, p2 + 6*s4 + s5, y0[19]);
        ATT_ST(float, p2 + 6*s4 + 2*s5, y0[20]);
        ATT_ST(float, p2 + 7*s4, y0[21]);
        ATT_ST(float, p2 + 7*s4 + s5, y0[22]);
        ATT_ST(float, p2 + 7*s4 + 2*s5, y0[23]);
        ATT_ST(float, p2 + 8*s4, y0[24]);
        ATT_ST(float, p2 + 8*s4 + s5, y0[25]);
        ATT_ST(float, p2 + 8*s4 + 2*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_dcm_jacobian_k_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_dcm_jacobian_k_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_dcm_jacobian_k_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_dcm_jacobian_theta_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_dcm_jacobian_theta", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_dcm_jacobian_theta (3),()->(9,1), float */
static inline int chk_axis_angle_to_dcm_jacobian_theta_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_dcm_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_dcm_jacobian_theta_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_dcm_jacobian_theta_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_dcm_jacobian_theta_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s4, y0[1]);
        ATT_ST(float, p2 + 2*s4, y0[2]);
        ATT_ST(float, p2 + 3*s4, y0[3]);
        ATT_ST(float, p2 + 4*s4, y0[4]);
        ATT_ST(float, p2 + 5*s4, y0[5]);
        ATT_ST(float, p2 + 6*s4, y0[6]);
        ATT_ST(float, p2 + 7*s4, y0[7]);
        ATT_ST(float, p2 + 8*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_dcm_jacobian_theta_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_dcm_jacobian_theta_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_dcm_jacobian_theta_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_quat_jacobian_k_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_quat_jacobian_k", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_quat_jacobian_k (3),()->(4,3), float */
static inline int chk_axis_angle_to_quat_jacobian_k_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_quat_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_quat_jacobian_k_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_quat_jacobian_k_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_quat_jacobian_k_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s5, y0[1]);
        ATT_ST(float, p2 + 2*s5, y0[2]);
        ATT_ST(float, p2 + s4, y0[3]);
        ATT_ST(float, p2 + s4 + s5, y0[4]);
        ATT_ST(float, p2 + s4 + 2*s5, y0[5]);
        ATT_ST(float, p2 + 2*s4, y0[6]);
        ATT_ST(float, p2 + 2*s4 + s5, y0[7]);
        ATT_ST(float, p2 + 2*s4 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 3*s4, y0[9]);
        ATT_ST(float, p2 + 3*s4 + s5, y0[10]);
        ATT_ST(float, p2 + 3*s4 + 2*s5, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_quat_jacobian_k_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_quat_jacobian_k_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_quat_jacobian_k_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_quat_jacobian_theta_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_quat_jacobian_theta", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_quat_jacobian_theta (3),()->(4,1), float */
static inline int chk_axis_angle_to_quat_jacobian_theta_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_axis_angle_to_quat_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        code = chk_axis_angle_to_quat_jacobian_theta_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_quat_jacobian_theta_f32(code, which, tol);
            return;
        }
        att_axis_angle_to_quat_jacobian_theta_f32(x0, *x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s4, y0[1]);
        ATT_ST(float, p2 + 2*s4, y0[2]);
        ATT_ST(float, p2 + 3*s4, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_axis_angle_to_quat_jacobian_theta_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_axis_angle_to_quat_jacobian_theta_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_quat_jacobian_theta_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_quat_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_dcm_jacobian (4)->(9,4), float */
static inline int chk_quat_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[36];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        ATT_ST(float, p1 + 3*s3, y0[12]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 3*s3 + 3*s4, y0[15]);
        ATT_ST(float, p1 + 4*s3, y0[16]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[17]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 4*s3 + 3*s4, y0[19]);
        ATT_ST(float, p1 + 5*s3, y0[20]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[21]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[22]);
        ATT_ST(float, p1 + 5*s3 + 3*s4, y0[23]);
        ATT_ST(float, p1 + 6*s3, y0[24]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[26]);
        ATT_ST(float, p1 + 6*s3 + 3*s4, y0[27]);
        ATT_ST(float, p1 + 7*s3, y0[28]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[29]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[30]);
        ATT_ST(float, p1 + 7*s3 + 3*s4, y0[31]);
        ATT_ST(float, p1 + 8*s3, y0[32]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[33]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[34]);
        ATT_ST(float, p1 + 8*s3 + 3*s4, y0[35]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_multiply_jacobian_p_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "p", "q", };
    att_raise("quat_multiply_jacobian_p", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_multiply_jacobian_p (4),(4)->(4,4), float */
static inline int chk_quat_multiply_jacobian_p_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_multiply_jacobian_p_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_multiply_jacobian_p_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_multiply_jacobian_p_f32(code, which, tol);
            return;
        }
        att_quat_multiply_jacobian_p_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        ATT_ST(float, p2 + 3*s5, y0[12]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[13]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[14]);
        ATT_ST(float, p2 + 3*s5 + 3*s6, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_multiply_jacobian_p_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_multiply_jacobian_p_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_multiply_jacobian_p_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_multiply_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "p", "q", };
    att_raise("quat_multiply_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_multiply_jacobian_q (4),(4)->(4,4), float */
static inline int chk_quat_multiply_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_multiply_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_multiply_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_multiply_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_multiply_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        ATT_ST(float, p2 + 3*s5, y0[12]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[13]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[14]);
        ATT_ST(float, p2 + 3*s5 + 3*s6, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_multiply_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_multiply_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_multiply_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_conjugate_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_conjugate_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_conjugate_jacobian (4)->(4,4), float */
static inline int chk_quat_conjugate_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_conjugate_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_conjugate_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_conjugate_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_conjugate_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        ATT_ST(float, p1 + 3*s3, y0[12]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 3*s3 + 3*s4, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_conjugate_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_conjugate_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_conjugate_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_normalize_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_normalize_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_normalize_jacobian (4)->(4,4), float */
static inline int chk_quat_normalize_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_normalize_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_normalize_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_normalize_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_normalize_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        ATT_ST(float, p1 + 3*s3, y0[12]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 3*s3 + 3*s4, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_normalize_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_normalize_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_normalize_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_rotate_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_rotate_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_rotate_jacobian_q (4),(3)->(3,4), float */
static inline int chk_quat_rotate_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_rotate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_rotate_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_rotate_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_rotate_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_rotate_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_rotate_jacobian_v_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_rotate_jacobian_v", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_rotate_jacobian_v (4),(3)->(3,3), float */
static inline int chk_quat_rotate_jacobian_v_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_rotate_jacobian_v_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate_jacobian_v_f32(code, which, tol);
            return;
        }
        att_quat_rotate_jacobian_v_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_rotate_jacobian_v_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_rotate_jacobian_v_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_jacobian_v_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_quat_jacobian (3,3)->(4,9), float */
static inline int chk_dcm_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[36];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        ATT_ST(float, p1 + 3*s4, y0[27]);
        ATT_ST(float, p1 + 3*s4 + s5, y0[28]);
        ATT_ST(float, p1 + 3*s4 + 2*s5, y0[29]);
        ATT_ST(float, p1 + 3*s4 + 3*s5, y0[30]);
        ATT_ST(float, p1 + 3*s4 + 4*s5, y0[31]);
        ATT_ST(float, p1 + 3*s4 + 5*s5, y0[32]);
        ATT_ST(float, p1 + 3*s4 + 6*s5, y0[33]);
        ATT_ST(float, p1 + 3*s4 + 7*s5, y0[34]);
        ATT_ST(float, p1 + 3*s4 + 8*s5, y0[35]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_quat_jacobian (3)->(4,3), float */
static inline int chk_rotvec_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_rotvec_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_rotvec_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm_small_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm_small_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm_small_jacobian (3)->(9,3), float */
static inline int chk_rotvec_to_dcm_small_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_to_dcm_small_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rotvec_to_dcm_small_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_small_jacobian_f32(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_small_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_to_dcm_small_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_to_dcm_small_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_small_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rotvec_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rotvec_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rotvec_jacobian (4)->(3,4), float */
static inline int chk_quat_to_rotvec_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rotvec_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rotvec_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rotvec_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_rotvec_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rotvec_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rotvec_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rotvec_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rotvec_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rotvec_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rotvec_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_rotvec_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_rotvec_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rotvec_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rotvec_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_rotvec_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_rotvec_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_rotvec_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rotvec_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_xyz_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyz_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xyz_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_xyz_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyz_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xyz_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyz_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_xyz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyz_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyz_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_xyz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyz_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xyz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xyz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_xzy_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzy_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xzy_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_xzy_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzy_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xzy_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzy_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_xzy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzy_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzy_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_xzy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzy_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xzy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xzy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_yxz_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxz_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yxz_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_yxz_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxz_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yxz_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxz_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_yxz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxz_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxz_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_yxz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxz_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yxz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yxz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_yzx_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzx_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yzx_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_yzx_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzx_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yzx_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzx_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_yzx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzx_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzx_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_yzx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzx_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yzx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yzx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_zxy_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxy_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zxy_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_zxy_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxy_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zxy_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxy_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_zxy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxy_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxy_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_zxy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxy_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zxy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zxy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_zyx_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyx_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zyx_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_zyx_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyx_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zyx_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyx_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_zyx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyx_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyx_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_zyx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyx_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zyx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zyx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_xyx_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyx_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xyx_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_xyx_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xyx_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xyx_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyx_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_xyx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyx_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyx_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_xyx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyx_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xyx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xyx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_xzx_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzx_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xzx_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_xzx_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_xzx_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_xzx_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzx_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_xzx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzx_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzx_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzx_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzx_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_xzx_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_xzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzx_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzx_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzx_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_xzx_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_xzx_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzx_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_yxy_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxy_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yxy_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_yxy_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yxy_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yxy_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxy_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_yxy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxy_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxy_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_yxy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxy_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yxy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yxy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_yzy_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzy_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yzy_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_yzy_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_yzy_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_yzy_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzy_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_yzy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzy_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzy_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_yzy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_yzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzy_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_yzy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_yzy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_zxz_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxz_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zxz_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_zxz_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zxz_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zxz_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxz_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_zxz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxz_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxz_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_zxz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxz_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zxz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zxz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_euler_zyz_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyz_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zyz_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_quat_jacobian (3)->(4,3), float */
static inline int chk_euler_zyz_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_euler_zyz_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_euler_zyz_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyz_jacobian (4)->(3,4), float */
static inline int chk_quat_to_euler_zyz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyz_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyz_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyz_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyz_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_euler_zyz_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_euler_zyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyz_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyz_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyz_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_euler_zyz_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_euler_zyz_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyz_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_rpy_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rpy_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_rpy_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_quat_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_quat_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_quat_jacobian (3)->(4,3), float */
static inline int chk_rpy_to_quat_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_rpy_to_quat_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_quat_jacobian_f32(code, which, tol);
            return;
        }
        att_rpy_to_quat_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_to_quat_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_to_quat_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_quat_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rpy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rpy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rpy_jacobian (4)->(3,4), float */
static inline int chk_quat_to_rpy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rpy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rpy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rpy_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_rpy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + 3*s4, y0[3]);
        ATT_ST(float, p1 + s3, y0[4]);
        ATT_ST(float, p1 + s3 + s4, y0[5]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[6]);
        ATT_ST(float, p1 + s3 + 3*s4, y0[7]);
        ATT_ST(float, p1 + 2*s3, y0[8]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[9]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[10]);
        ATT_ST(float, p1 + 2*s3 + 3*s4, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rpy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rpy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rpy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rpy_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rpy_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rpy_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_rpy_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_rpy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rpy_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rpy_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_rpy_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_rpy_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_rpy_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rpy_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_att_to_dcm_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", };
    att_raise("att_to_dcm_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_to_dcm_jacobian (3)->(9,3), float */
static inline int chk_att_to_dcm_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_att_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_att_to_dcm_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_att_to_dcm_jacobian_f32(code, which, tol);
            return;
        }
        att_att_to_dcm_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_att_to_dcm_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_att_to_dcm_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_att_to_dcm_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_att_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_att_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_att_jacobian (3,3)->(3,9), float */
static inline int chk_dcm_to_att_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_to_att_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_att_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_att_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_to_att_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_to_att_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_to_att_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_att_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_derivative_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", };
    att_raise("quat_derivative_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_derivative_jacobian_q (4),(3)->(4,4), float */
static inline int chk_quat_derivative_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_derivative_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_derivative_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_derivative_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_derivative_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        ATT_ST(float, p2 + 3*s5, y0[12]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[13]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[14]);
        ATT_ST(float, p2 + 3*s5 + 3*s6, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_derivative_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_derivative_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_derivative_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_derivative_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", };
    att_raise("quat_derivative_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_derivative_jacobian_omega (4),(3)->(4,3), float */
static inline int chk_quat_derivative_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_derivative_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_derivative_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_quat_derivative_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        ATT_ST(float, p2 + 3*s5, y0[9]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[10]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_derivative_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_derivative_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_derivative_jacobian_R_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", };
    att_raise("dcm_derivative_jacobian_R", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_derivative_jacobian_R (3,3),(3)->(9,9), float */
static inline int chk_dcm_derivative_jacobian_R_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_derivative_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[81];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_derivative_jacobian_R_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_derivative_jacobian_R_f32(code, which, tol);
            return;
        }
        att_dcm_derivative_jacobian_R_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + 3*s7, y0[3]);
        ATT_ST(float, p2 + 4*s7, y0[4]);
        ATT_ST(float, p2 + 5*s7, y0[5]);
        ATT_ST(float, p2 + 6*s7, y0[6]);
        ATT_ST(float, p2 + 7*s7, y0[7]);
        ATT_ST(float, p2 + 8*s7, y0[8]);
        ATT_ST(float, p2 + s6, y0[9]);
        ATT_ST(float, p2 + s6 + s7, y0[10]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[11]);
        ATT_ST(float, p2 + s6 + 3*s7, y0[12]);
        ATT_ST(float, p2 + s6 + 4*s7, y0[13]);
        ATT_ST(float, p2 + s6 + 5*s7, y0[14]);
        ATT_ST(float, p2 + s6 + 6*s7, y0[15]);
        ATT_ST(float, p2 + s6 + 7*s7, y0[16]);
        ATT_ST(float, p2 + s6 + 8*s7, y0[17]);
        ATT_ST(float, p2 + 2*s6, y0[18]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[19]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[20]);
        ATT_ST(float, p2 + 2*s6 + 3*s7, y0[21]);
        ATT_ST(float, p2 + 2*s6 + 4*s7, y0[22]);
        ATT_ST(float, p2 + 2*s6 + 5*s7, y0[23]);
        ATT_ST(float, p2 + 2*s6 + 6*s7, y0[24]);
        ATT_ST(float, p2 + 2*s6 + 7*s7, y0[25]);
        ATT_ST(float, p2 + 2*s6 + 8*s7, y0[26]);
        ATT_ST(float, p2 + 3*s6, y0[27]);
        ATT_ST(float, p2 + 3*s6 + s7, y0[28]);
        ATT_ST(float, p2 + 3*s6 + 2*s7, y0[29]);
        ATT_ST(float, p2 + 3*s6 + 3*s7, y0[30]);
        ATT_ST(float, p2 + 3*s6 + 4*s7, y0[31]);
        ATT_ST(float, p2 + 3*s6 + 5*s7, y0[32]);
        ATT_ST(float, p2 + 3*s6 + 6*s7, y0[33]);
        ATT_ST(float, p2 + 3*s6 + 7*s7, y0[34]);
        ATT_ST(float, p2 + 3*s6 + 8*s7, y0[35]);
        ATT_ST(float, p2 + 4*s6, y0[36]);
        ATT_ST(float, p2 + 4*s6 + s7, y0[37]);
        ATT_ST(float, p2 + 4*s6 + 2*s7, y0[38]);
        ATT_ST(float, p2 + 4*s6 + 3*s7, y0[39]);
        ATT_ST(float, p2 + 4*s6 + 4*s7, y0[40]);
        ATT_ST(float, p2 + 4*s6 + 5*s7, y0[41]);
        ATT_ST(float, p2 + 4*s6 + 6*s7, y0[42]);
        ATT_ST(float, p2 + 4*s6 + 7*s7, y0[43]);
        ATT_ST(float, p2 + 4*s6 + 8*s7, y0[44]);
        ATT_ST(float, p2 + 5*s6, y0[45]);
        ATT_ST(float, p2 + 5*s6 + s7, y0[46]);
        ATT_ST(float, p2 + 5*s6 + 2*s7, y0[47]);
        ATT_ST(float, p2 + 5*s6 + 3*s7, y0[48]);
        ATT_ST(float, p2 + 5*s6 + 4*s7, y0[49]);
        ATT_ST(float, p2 + 5*s6 + 5*s7, y0[50]);
        ATT_ST(float, p2 + 5*s6 + 6*s7, y0[51]);
        ATT_ST(float, p2 + 5*s6 + 7*s7, y0[52]);
        ATT_ST(float, p2 + 5*s6 + 8*s7, y0[53]);
        ATT_ST(float, p2 + 6*s6, y0[54]);
        ATT_ST(float, p2 + 6*s6 + s7, y0[55]);
        ATT_ST(float, p2 + 6*s6 + 2*s7, y0[56]);
        ATT_ST(float, p2 + 6*s6 + 3*s7, y0[57]);
        ATT_ST(float, p2 + 6*s6 + 4*s7, y0[58]);
        ATT_ST(float, p2 + 6*s6 + 5*s7, y0[59]);
        ATT_ST(float, p2 + 6*s6 + 6*s7, y0[60]);
        ATT_ST(float, p2 + 6*s6 + 7*s7, y0[61]);
        ATT_ST(float, p2 + 6*s6 + 8*s7, y0[62]);
        ATT_ST(float, p2 + 7*s6, y0[63]);
        ATT_ST(float, p2 + 7*s6 + s7, y0[64]);
        ATT_ST(float, p2 + 7*s6 + 2*s7, y0[65]);
        ATT_ST(float, p2 + 7*s6 + 3*s7, y0[66]);
        ATT_ST(float, p2 + 7*s6 + 4*s7, y0[67]);
        ATT_ST(float, p2 + 7*s6 + 5*s7, y0[68]);
        ATT_ST(float, p2 + 7*s6 + 6*s7, y0[69]);
        ATT_ST(float, p2 + 7*s6 + 7*s7, y0[70]);
        ATT_ST(float, p2 + 7*s6 + 8*s7, y0[71]);
        ATT_ST(float, p2 + 8*s6, y0[72]);
        ATT_ST(float, p2 + 8*s6 + s7, y0[73]);
        ATT_ST(float, p2 + 8*s6 + 2*s7, y0[74]);
        ATT_ST(float, p2 + 8*s6 + 3*s7, y0[75]);
        ATT_ST(float, p2 + 8*s6 + 4*s7, y0[76]);
        ATT_ST(float, p2 + 8*s6 + 5*s7, y0[77]);
        ATT_ST(float, p2 + 8*s6 + 6*s7, y0[78]);
        ATT_ST(float, p2 + 8*s6 + 7*s7, y0[79]);
        ATT_ST(float, p2 + 8*s6 + 8*s7, y0[80]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_derivative_jacobian_R_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_derivative_jacobian_R_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_derivative_jacobian_R_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_derivative_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", };
    att_raise("dcm_derivative_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_derivative_jacobian_omega (3,3),(3)->(9,3), float */
static inline int chk_dcm_derivative_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_derivative_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_derivative_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_dcm_derivative_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + s6, y0[3]);
        ATT_ST(float, p2 + s6 + s7, y0[4]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p2 + 2*s6, y0[6]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[8]);
        ATT_ST(float, p2 + 3*s6, y0[9]);
        ATT_ST(float, p2 + 3*s6 + s7, y0[10]);
        ATT_ST(float, p2 + 3*s6 + 2*s7, y0[11]);
        ATT_ST(float, p2 + 4*s6, y0[12]);
        ATT_ST(float, p2 + 4*s6 + s7, y0[13]);
        ATT_ST(float, p2 + 4*s6 + 2*s7, y0[14]);
        ATT_ST(float, p2 + 5*s6, y0[15]);
        ATT_ST(float, p2 + 5*s6 + s7, y0[16]);
        ATT_ST(float, p2 + 5*s6 + 2*s7, y0[17]);
        ATT_ST(float, p2 + 6*s6, y0[18]);
        ATT_ST(float, p2 + 6*s6 + s7, y0[19]);
        ATT_ST(float, p2 + 6*s6 + 2*s7, y0[20]);
        ATT_ST(float, p2 + 7*s6, y0[21]);
        ATT_ST(float, p2 + 7*s6 + s7, y0[22]);
        ATT_ST(float, p2 + 7*s6 + 2*s7, y0[23]);
        ATT_ST(float, p2 + 8*s6, y0[24]);
        ATT_ST(float, p2 + 8*s6 + s7, y0[25]);
        ATT_ST(float, p2 + 8*s6 + 2*s7, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_derivative_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_derivative_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_integrate_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", "dt", };
    att_raise("quat_integrate_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_integrate_jacobian_q (4),(3),()->(4,4), float */
static inline int chk_quat_integrate_jacobian_q_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_integrate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float x2[1];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_integrate_jacobian_q_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_integrate_jacobian_q_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + 3*s7, y0[3]);
        ATT_ST(float, p3 + s6, y0[4]);
        ATT_ST(float, p3 + s6 + s7, y0[5]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[6]);
        ATT_ST(float, p3 + s6 + 3*s7, y0[7]);
        ATT_ST(float, p3 + 2*s6, y0[8]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[9]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[10]);
        ATT_ST(float, p3 + 2*s6 + 3*s7, y0[11]);
        ATT_ST(float, p3 + 3*s6, y0[12]);
        ATT_ST(float, p3 + 3*s6 + s7, y0[13]);
        ATT_ST(float, p3 + 3*s6 + 2*s7, y0[14]);
        ATT_ST(float, p3 + 3*s6 + 3*s7, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_integrate_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_integrate_jacobian_q_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_jacobian_q_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_integrate_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", "dt", };
    att_raise("quat_integrate_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_integrate_jacobian_omega (4),(3),()->(4,3), float */
static inline int chk_quat_integrate_jacobian_omega_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_integrate_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float x2[1];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_integrate_jacobian_omega_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_quat_integrate_jacobian_omega_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + s6, y0[3]);
        ATT_ST(float, p3 + s6 + s7, y0[4]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p3 + 2*s6, y0[6]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[8]);
        ATT_ST(float, p3 + 3*s6, y0[9]);
        ATT_ST(float, p3 + 3*s6 + s7, y0[10]);
        ATT_ST(float, p3 + 3*s6 + 2*s7, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_integrate_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_integrate_jacobian_omega_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_jacobian_omega_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_integrate_jacobian_dt_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", "dt", };
    att_raise("quat_integrate_jacobian_dt", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_integrate_jacobian_dt (4),(3),()->(4,1), float */
static inline int chk_quat_integrate_jacobian_dt_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_integrate_jacobian_dt_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float x2[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_integrate_jacobian_dt_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate_jacobian_dt_f32(code, which, tol);
            return;
        }
        att_quat_integrate_jacobian_dt_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        ATT_ST(float, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_integrate_jacobian_dt_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_integrate_jacobian_dt_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_jacobian_dt_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_dcm_integrate_jacobian_R_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", "dt", };
    att_raise("dcm_integrate_jacobian_R", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_integrate_jacobian_R (3,3),(3),()->(9,9), float */
static inline int chk_dcm_integrate_jacobian_R_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_integrate_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    char *p1 = args[1];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s7 = steps[7];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float x2[1];
        float y0[81];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s5);
        x0[2] = ATT_LD(float, p0 + 2*s5);
        x0[3] = ATT_LD(float, p0 + s4);
        x0[4] = ATT_LD(float, p0 + s4 + s5);
        x0[5] = ATT_LD(float, p0 + s4 + 2*s5);
        x0[6] = ATT_LD(float, p0 + 2*s4);
        x0[7] = ATT_LD(float, p0 + 2*s4 + s5);
        x0[8] = ATT_LD(float, p0 + 2*s4 + 2*s5);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x2[0] = ATT_LD(float, p2);
        code = chk_dcm_integrate_jacobian_R_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate_jacobian_R_f32(code, which, tol);
            return;
        }
        att_dcm_integrate_jacobian_R_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s8, y0[1]);
        ATT_ST(float, p3 + 2*s8, y0[2]);
        ATT_ST(float, p3 + 3*s8, y0[3]);
        ATT_ST(float, p3 + 4*s8, y0[4]);
        ATT_ST(float, p3 + 5*s8, y0[5]);
        ATT_ST(float, p3 + 6*s8, y0[6]);
        ATT_ST(float, p3 + 7*s8, y0[7]);
        ATT_ST(float, p3 + 8*s8, y0[8]);
        ATT_ST(float, p3 + s7, y0[9]);
        ATT_ST(float, p3 + s7 + s8, y0[10]);
        ATT_ST(float, p3 + s7 + 2*s8, y0[11]);
        ATT_ST(float, p3 + s7 + 3*s8, y0[12]);
        ATT_ST(float, p3 + s7 + 4*s8, y0[13]);
        ATT_ST(float, p3 + s7 + 5*s8, y0[14]);
        ATT_ST(float, p3 + s7 + 6*s8, y0[15]);
        ATT_ST(float, p3 + s7 + 7*s8, y0[16]);
        ATT_ST(float, p3 + s7 + 8*s8, y0[17]);
        ATT_ST(float, p3 + 2*s7, y0[18]);
        ATT_ST(float, p3 + 2*s7 + s8, y0[19]);
        ATT_ST(float, p3 + 2*s7 + 2*s8, y0[20]);
        ATT_ST(float, p3 + 2*s7 + 3*s8, y0[21]);
        ATT_ST(float, p3 + 2*s7 + 4*s8, y0[22]);
        ATT_ST(float, p3 + 2*s7 + 5*s8, y0[23]);
        ATT_ST(float, p3 + 2*s7 + 6*s8, y0[24]);
        ATT_ST(float, p3 + 2*s7 + 7*s8, y0[25]);
        ATT_ST(float, p3 + 2*s7 + 8*s8, y0[26]);
        ATT_ST(float, p3 + 3*s7, y0[27]);
        ATT_ST(float, p3 + 3*s7 + s8, y0[28]);
        ATT_ST(float, p3 + 3*s7 + 2*s8, y0[29]);
        ATT_ST(float, p3 + 3*s7 + 3*s8, y0[30]);
        ATT_ST(float, p3 + 3*s7 + 4*s8, y0[31]);
        ATT_ST(float, p3 + 3*s7 + 5*s8, y0[32]);
        ATT_ST(float, p3 + 3*s7 + 6*s8, y0[33]);
        ATT_ST(float, p3 + 3*s7 + 7*s8, y0[34]);
        ATT_ST(float, p3 + 3*s7 + 8*s8, y0[35]);
        ATT_ST(float, p3 + 4*s7, y0[36]);
        ATT_ST(float, p3 + 4*s7 + s8, y0[37]);
        ATT_ST(float, p3 + 4*s7 + 2*s8, y0[38]);
        ATT_ST(float, p3 + 4*s7 + 3*s8, y0[39]);
        ATT_ST(float, p3 + 4*s7 + 4*s8, y0[40]);
        ATT_ST(float, p3 + 4*s7 + 5*s8, y0[41]);
        ATT_ST(float, p3 + 4*s7 + 6*s8, y0[42]);
        ATT_ST(float, p3 + 4*s7 + 7*s8, y0[43]);
        ATT_ST(float, p3 + 4*s7 + 8*s8, y0[44]);
        ATT_ST(float, p3 + 5*s7, y0[45]);
        ATT_ST(float, p3 + 5*s7 + s8, y0[46]);
        ATT_ST(float, p3 + 5*s7 + 2*s8, y0[47]);
        ATT_ST(float, p3 + 5*s7 + 3*s8, y0[48]);
        ATT_ST(float, p3 + 5*s7 + 4*s8, y0[49]);
        ATT_ST(float, p3 + 5*s7 + 5*s8, y0[50]);
        ATT_ST(float, p3 + 5*s7 + 6*s8, y0[51]);
        ATT_ST(float, p3 + 5*s7 + 7*s8, y0[52]);
        ATT_ST(float, p3 + 5*s7 + 8*s8, y0[53]);
        ATT_ST(float, p3 + 6*s7, y0[54]);
        ATT_ST(float, p3 + 6*s7 + s8, y0[55]);
        ATT_ST(float, p3 + 6*s7 + 2*s8, y0[56]);
        ATT_ST(float, p3 + 6*s7 + 3*s8, y0[57]);
        ATT_ST(float, p3 + 6*s7 + 4*s8, y0[58]);
        ATT_ST(float, p3 + 6*s7 + 5*s8, y0[59]);
        ATT_ST(float, p3 + 6*s7 + 6*s8, y0[60]);
        ATT_ST(float, p3 + 6*s7 + 7*s8, y0[61]);
        ATT_ST(float, p3 + 6*s7 + 8*s8, y0[62]);
        ATT_ST(float, p3 + 7*s7, y0[63]);
        ATT_ST(float, p3 + 7*s7 + s8, y0[64]);
        ATT_ST(float, p3 + 7*s7 + 2*s8, y0[65]);
        ATT_ST(float, p3 + 7*s7 + 3*s8, y0[66]);
        ATT_ST(float, p3 + 7*s7 + 4*s8, y0[67]);
        ATT_ST(float, p3 + 7*s7 + 5*s8, y0[68]);
        ATT_ST(float, p3 + 7*s7 + 6*s8, y0[69]);
        ATT_ST(float, p3 + 7*s7 + 7*s8, y0[70]);
        ATT_ST(float, p3 + 7*s7 + 8*s8, y0[71]);
        ATT_ST(float, p3 + 8*s7, y0[72]);
        ATT_ST(float, p3 + 8*s7 + s8, y0[73]);
        ATT_ST(float, p3 + 8*s7 + 2*s8, y0[74]);
        ATT_ST(float, p3 + 8*s7 + 3*s8, y0[75]);
        ATT_ST(float, p3 + 8*s7 + 4*s8, y0[76]);
        ATT_ST(float, p3 + 8*s7 + 5*s8, y0[77]);
        ATT_ST(float, p3 + 8*s7 + 6*s8, y0[78]);
        ATT_ST(float, p3 + 8*s7 + 7*s8, y0[79]);
        ATT_ST(float, p3 + 8*s7 + 8*s8, y0[80]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_integrate_jacobian_R_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_integrate_jacobian_R_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_jacobian_R_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_dcm_integrate_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", "dt", };
    att_raise("dcm_integrate_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_integrate_jacobian_omega (3,3),(3),()->(9,3), float */
static inline int chk_dcm_integrate_jacobian_omega_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_integrate_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    char *p1 = args[1];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s7 = steps[7];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float x2[1];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s5);
        x0[2] = ATT_LD(float, p0 + 2*s5);
        x0[3] = ATT_LD(float, p0 + s4);
        x0[4] = ATT_LD(float, p0 + s4 + s5);
        x0[5] = ATT_LD(float, p0 + s4 + 2*s5);
        x0[6] = ATT_LD(float, p0 + 2*s4);
        x0[7] = ATT_LD(float, p0 + 2*s4 + s5);
        x0[8] = ATT_LD(float, p0 + 2*s4 + 2*s5);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x2[0] = ATT_LD(float, p2);
        code = chk_dcm_integrate_jacobian_omega_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_dcm_integrate_jacobian_omega_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s8, y0[1]);
        ATT_ST(float, p3 + 2*s8, y0[2]);
        ATT_ST(float, p3 + s7, y0[3]);
        ATT_ST(float, p3 + s7 + s8, y0[4]);
        ATT_ST(float, p3 + s7 + 2*s8, y0[5]);
        ATT_ST(float, p3 + 2*s7, y0[6]);
        ATT_ST(float, p3 + 2*s7 + s8, y0[7]);
        ATT_ST(float, p3 + 2*s7 + 2*s8, y0[8]);
        ATT_ST(float, p3 + 3*s7, y0[9]);
        ATT_ST(float, p3 + 3*s7 + s8, y0[10]);
        ATT_ST(float, p3 + 3*s7 + 2*s8, y0[11]);
        ATT_ST(float, p3 + 4*s7, y0[12]);
        ATT_ST(float, p3 + 4*s7 + s8, y0[13]);
        ATT_ST(float, p3 + 4*s7 + 2*s8, y0[14]);
        ATT_ST(float, p3 + 5*s7, y0[15]);
        ATT_ST(float, p3 + 5*s7 + s8, y0[16]);
        ATT_ST(float, p3 + 5*s7 + 2*s8, y0[17]);
        ATT_ST(float, p3 + 6*s7, y0[18]);
        ATT_ST(float, p3 + 6*s7 + s8, y0[19]);
        ATT_ST(float, p3 + 6*s7 + 2*s8, y0[20]);
        ATT_ST(float, p3 + 7*s7, y0[21]);
        ATT_ST(float, p3 + 7*s7 + s8, y0[22]);
        ATT_ST(float, p3 + 7*s7 + 2*s8, y0[23]);
        ATT_ST(float, p3 + 8*s7, y0[24]);
        ATT_ST(float, p3 + 8*s7 + s8, y0[25]);
        ATT_ST(float, p3 + 8*s7 + 2*s8, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_integrate_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_integrate_jacobian_omega_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_jacobian_omega_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_dcm_integrate_jacobian_dt_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", "dt", };
    att_raise("dcm_integrate_jacobian_dt", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_integrate_jacobian_dt (3,3),(3),()->(9,1), float */
static inline int chk_dcm_integrate_jacobian_dt_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_integrate_jacobian_dt_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    char *p1 = args[1];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float x2[1];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s5);
        x0[2] = ATT_LD(float, p0 + 2*s5);
        x0[3] = ATT_LD(float, p0 + s4);
        x0[4] = ATT_LD(float, p0 + s4 + s5);
        x0[5] = ATT_LD(float, p0 + s4 + 2*s5);
        x0[6] = ATT_LD(float, p0 + 2*s4);
        x0[7] = ATT_LD(float, p0 + 2*s4 + s5);
        x0[8] = ATT_LD(float, p0 + 2*s4 + 2*s5);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x2[0] = ATT_LD(float, p2);
        code = chk_dcm_integrate_jacobian_dt_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate_jacobian_dt_f32(code, which, tol);
            return;
        }
        att_dcm_integrate_jacobian_dt_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + 3*s7, y0[3]);
        ATT_ST(float, p3 + 4*s7, y0[4]);
        ATT_ST(float, p3 + 5*s7, y0[5]);
        ATT_ST(float, p3 + 6*s7, y0[6]);
        ATT_ST(float, p3 + 7*s7, y0[7]);
        ATT_ST(float, p3 + 8*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_integrate_jacobian_dt_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_integrate_jacobian_dt_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_jacobian_dt_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyz_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_xyz_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyz_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_xyz_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyz_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_xyz_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyz_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_xyz_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyz_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyz_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyz_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyz_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xyz_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyz_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyz_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyz_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyz_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyz_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyz_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyz_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyz_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xyz_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyz_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyz_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyz_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyz_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyz_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzy_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_xzy_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzy_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_xzy_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzy_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_xzy_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzy_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_xzy_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzy_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzy_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzy_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzy_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xzy_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzy_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzy_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzy_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzy_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzy_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzy_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzy_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzy_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xzy_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzy_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzy_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzy_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzy_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzy_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxz_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_yxz_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxz_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_yxz_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxz_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_yxz_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxz_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_yxz_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxz_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxz_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxz_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxz_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yxz_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxz_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxz_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxz_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxz_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxz_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxz_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxz_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxz_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yxz_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxz_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxz_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxz_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxz_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxz_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzx_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_yzx_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzx_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_yzx_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzx_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_yzx_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzx_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_yzx_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzx_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzx_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzx_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzx_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yzx_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzx_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzx_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzx_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzx_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzx_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzx_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzx_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzx_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yzx_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzx_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzx_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzx_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzx_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzx_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxy_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_zxy_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxy_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_zxy_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxy_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_zxy_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxy_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_zxy_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxy_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxy_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxy_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxy_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zxy_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxy_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxy_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxy_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxy_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxy_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxy_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxy_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxy_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zxy_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxy_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxy_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxy_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxy_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxy_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyx_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_zyx_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyx_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_zyx_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyx_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_zyx_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyx_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_zyx_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyx_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyx_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyx_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyx_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zyx_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyx_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyx_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyx_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyx_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyx_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyx_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyx_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyx_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zyx_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyx_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyx_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyx_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyx_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyx_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyx_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_xyx_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyx_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_xyx_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyx_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_xyx_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xyx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xyx_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_xyx_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xyx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xyx_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyx_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyx_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyx_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xyx_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyx_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyx_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyx_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyx_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyx_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyx_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyx_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyx_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xyx_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xyx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xyx_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyx_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xyx_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xyx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xyx_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyx_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzx_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_xzx_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzx_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_xzx_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzx_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_xzx_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_xzx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_xzx_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_xzx_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_xzx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_xzx_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzx_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzx_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzx_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xzx_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzx_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzx_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzx_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzx_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzx_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzx_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzx_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzx_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_xzx_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_xzx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_xzx_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzx_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_xzx_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_xzx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_xzx_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzx_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxy_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_yxy_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxy_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_yxy_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxy_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_yxy_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yxy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yxy_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_yxy_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yxy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yxy_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxy_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxy_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxy_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yxy_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxy_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxy_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxy_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxy_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxy_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxy_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxy_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxy_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yxy_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yxy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yxy_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxy_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yxy_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yxy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yxy_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxy_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzy_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_yzy_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzy_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_yzy_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzy_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_yzy_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_yzy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_yzy_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_yzy_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_yzy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_yzy_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzy_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzy_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzy_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yzy_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzy_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzy_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzy_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzy_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzy_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzy_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzy_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzy_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_yzy_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_yzy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_yzy_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzy_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_yzy_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_yzy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_yzy_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzy_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxz_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_zxz_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxz_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_zxz_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxz_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_zxz_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zxz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zxz_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_zxz_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zxz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zxz_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxz_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxz_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxz_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zxz_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxz_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxz_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxz_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxz_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxz_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxz_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxz_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxz_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zxz_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zxz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zxz_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxz_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zxz_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zxz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zxz_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxz_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_rates_to_omega_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyz_rates_to_omega_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_rates_to_omega_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_euler_zyz_rates_to_omega_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyz_rates_to_omega_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_rates_to_omega_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_euler_zyz_rates_to_omega_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_rates_to_omega_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_rates_to_omega_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_rates_to_omega_jacobian_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyz_rates_to_omega_jacobian_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_rates_to_omega_jacobian_rates (3),(3)->(3,3), float */
static inline int chk_euler_zyz_rates_to_omega_jacobian_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_euler_zyz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_euler_zyz_rates_to_omega_jacobian_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_rates_to_omega_jacobian_rates_f32(code, which, tol);
            return;
        }
        att_euler_zyz_rates_to_omega_jacobian_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_euler_zyz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_euler_zyz_rates_to_omega_jacobian_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_rates_to_omega_jacobian_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyz_rates_jacobian_angles_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyz_rates_jacobian_angles", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyz_rates_jacobian_angles (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zyz_rates_jacobian_angles_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyz_rates_jacobian_angles_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyz_rates_jacobian_angles_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyz_rates_jacobian_angles_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyz_rates_jacobian_angles_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyz_rates_jacobian_angles_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyz_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyz_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyz_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_euler_zyz_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_euler_zyz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_euler_zyz_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyz_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_euler_zyz_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_euler_zyz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_euler_zyz_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyz_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rpy_rates_to_omega_jacobian_rpy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "rpy_rates", };
    att_raise("rpy_rates_to_omega_jacobian_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_rates_to_omega_jacobian_rpy (3),(3)->(3,3), float */
static inline int chk_rpy_rates_to_omega_jacobian_rpy_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_rates_to_omega_jacobian_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rpy_rates_to_omega_jacobian_rpy_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_rates_to_omega_jacobian_rpy_f32(code, which, tol);
            return;
        }
        att_rpy_rates_to_omega_jacobian_rpy_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_rates_to_omega_jacobian_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_rates_to_omega_jacobian_rpy_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_rates_to_omega_jacobian_rpy_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rpy_rates_to_omega_jacobian_rpy_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "rpy_rates", };
    att_raise("rpy_rates_to_omega_jacobian_rpy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_rates_to_omega_jacobian_rpy_rates (3),(3)->(3,3), float */
static inline int chk_rpy_rates_to_omega_jacobian_rpy_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rpy_rates_to_omega_jacobian_rpy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rpy_rates_to_omega_jacobian_rpy_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rpy_rates_to_omega_jacobian_rpy_rates_f32(code, which, tol);
            return;
        }
        att_rpy_rates_to_omega_jacobian_rpy_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rpy_rates_to_omega_jacobian_rpy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rpy_rates_to_omega_jacobian_rpy_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rpy_rates_to_omega_jacobian_rpy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_rpy_rates_jacobian_rpy_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "omega", };
    att_raise("omega_to_rpy_rates_jacobian_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_rpy_rates_jacobian_rpy (3),(3)->(3,3), float */
static inline int chk_omega_to_rpy_rates_jacobian_rpy_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_rpy_rates_jacobian_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_rpy_rates_jacobian_rpy_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_rpy_rates_jacobian_rpy_f32(code, which, tol);
            return;
        }
        att_omega_to_rpy_rates_jacobian_rpy_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_rpy_rates_jacobian_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_rpy_rates_jacobian_rpy_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_rpy_rates_jacobian_rpy_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_rpy_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "omega", };
    att_raise("omega_to_rpy_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_rpy_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_rpy_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_rpy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_rpy_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_rpy_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_rpy_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_rpy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_rpy_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_rpy_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_att_rates_to_omega_jacobian_att_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "att_rates", };
    att_raise("att_rates_to_omega_jacobian_att", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_rates_to_omega_jacobian_att (3),(3)->(3,3), float */
static inline int chk_att_rates_to_omega_jacobian_att_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_att_rates_to_omega_jacobian_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_att_rates_to_omega_jacobian_att_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_att_rates_to_omega_jacobian_att_f32(code, which, tol);
            return;
        }
        att_att_rates_to_omega_jacobian_att_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_att_rates_to_omega_jacobian_att_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_att_rates_to_omega_jacobian_att_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_att_rates_to_omega_jacobian_att_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_att_rates_to_omega_jacobian_att_rates_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "att_rates", };
    att_raise("att_rates_to_omega_jacobian_att_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_rates_to_omega_jacobian_att_rates (3),(3)->(3,3), float */
static inline int chk_att_rates_to_omega_jacobian_att_rates_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_att_rates_to_omega_jacobian_att_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_att_rates_to_omega_jacobian_att_rates_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_att_rates_to_omega_jacobian_att_rates_f32(code, which, tol);
            return;
        }
        att_att_rates_to_omega_jacobian_att_rates_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_att_rates_to_omega_jacobian_att_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_att_rates_to_omega_jacobian_att_rates_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_att_rates_to_omega_jacobian_att_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_att_rates_jacobian_att_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "omega", };
    att_raise("omega_to_att_rates_jacobian_att", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_att_rates_jacobian_att (3),(3)->(3,3), float */
static inline int chk_omega_to_att_rates_jacobian_att_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_att_rates_jacobian_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_att_rates_jacobian_att_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_att_rates_jacobian_att_f32(code, which, tol);
            return;
        }
        att_omega_to_att_rates_jacobian_att_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_att_rates_jacobian_att_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_att_rates_jacobian_att_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_att_rates_jacobian_att_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_att_rates_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "omega", };
    att_raise("omega_to_att_rates_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_att_rates_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_omega_to_att_rates_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_omega_to_att_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_omega_to_att_rates_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_att_rates_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_omega_to_att_rates_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_omega_to_att_rates_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_omega_to_att_rates_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_omega_to_att_rates_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rotvec_derivative_jacobian_phi_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", "omega", };
    att_raise("rotvec_derivative_jacobian_phi", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_derivative_jacobian_phi (3),(3)->(3,3), float */
static inline int chk_rotvec_derivative_jacobian_phi_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_derivative_jacobian_phi_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rotvec_derivative_jacobian_phi_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_derivative_jacobian_phi_f32(code, which, tol);
            return;
        }
        att_rotvec_derivative_jacobian_phi_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_derivative_jacobian_phi_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_derivative_jacobian_phi_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_derivative_jacobian_phi_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rotvec_derivative_jacobian_omega_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", "omega", };
    att_raise("rotvec_derivative_jacobian_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_derivative_jacobian_omega (3),(3)->(3,3), float */
static inline int chk_rotvec_derivative_jacobian_omega_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_rotvec_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_rotvec_derivative_jacobian_omega_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_derivative_jacobian_omega_f32(code, which, tol);
            return;
        }
        att_rotvec_derivative_jacobian_omega_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_rotvec_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_rotvec_derivative_jacobian_omega_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_rotvec_derivative_jacobian_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n1_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n1_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n1_jacobian (1,3)->(3,3), float */
static inline int chk_coning_rotvec_n1_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n1_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        code = chk_coning_rotvec_n1_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n1_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n1_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + s4, y0[3]);
        ATT_ST(float, p1 + s4 + s5, y0[4]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[5]);
        ATT_ST(float, p1 + 2*s4, y0[6]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[7]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n1_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n1_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n1_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n2_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n2_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n2_jacobian (2,3)->(3,6), float */
static inline int chk_coning_rotvec_n2_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 6)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n2_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[6];
        float y0[18];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        code = chk_coning_rotvec_n2_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n2_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n2_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + s4, y0[6]);
        ATT_ST(float, p1 + s4 + s5, y0[7]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[8]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[9]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[10]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[11]);
        ATT_ST(float, p1 + 2*s4, y0[12]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[13]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[14]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[15]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[16]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[17]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n2_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n2_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n2_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n3_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n3_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n3_jacobian (3,3)->(3,9), float */
static inline int chk_coning_rotvec_n3_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n3_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_coning_rotvec_n3_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n3_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n3_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n3_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n3_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n3_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n4_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n4_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n4_jacobian (4,3)->(3,12), float */
static inline int chk_coning_rotvec_n4_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 12)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n4_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[12];
        float y0[36];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        code = chk_coning_rotvec_n4_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n4_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n4_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + 9*s5, y0[9]);
        ATT_ST(float, p1 + 10*s5, y0[10]);
        ATT_ST(float, p1 + 11*s5, y0[11]);
        ATT_ST(float, p1 + s4, y0[12]);
        ATT_ST(float, p1 + s4 + s5, y0[13]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[17]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[18]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[19]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[20]);
        ATT_ST(float, p1 + s4 + 9*s5, y0[21]);
        ATT_ST(float, p1 + s4 + 10*s5, y0[22]);
        ATT_ST(float, p1 + s4 + 11*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4, y0[24]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[26]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[27]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[28]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[29]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[30]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[31]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[32]);
        ATT_ST(float, p1 + 2*s4 + 9*s5, y0[33]);
        ATT_ST(float, p1 + 2*s4 + 10*s5, y0[34]);
        ATT_ST(float, p1 + 2*s4 + 11*s5, y0[35]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n4_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n4_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n4_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n5_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n5_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n5_jacobian (5,3)->(3,15), float */
static inline int chk_coning_rotvec_n5_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 15)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n5_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[15];
        float y0[45];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(float, p0 + 4*s2);
        x0[13] = ATT_LD(float, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(float, p0 + 4*s2 + 2*s3);
        code = chk_coning_rotvec_n5_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n5_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n5_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + 9*s5, y0[9]);
        ATT_ST(float, p1 + 10*s5, y0[10]);
        ATT_ST(float, p1 + 11*s5, y0[11]);
        ATT_ST(float, p1 + 12*s5, y0[12]);
        ATT_ST(float, p1 + 13*s5, y0[13]);
        ATT_ST(float, p1 + 14*s5, y0[14]);
        ATT_ST(float, p1 + s4, y0[15]);
        ATT_ST(float, p1 + s4 + s5, y0[16]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[17]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[18]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[19]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[20]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[21]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[22]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[23]);
        ATT_ST(float, p1 + s4 + 9*s5, y0[24]);
        ATT_ST(float, p1 + s4 + 10*s5, y0[25]);
        ATT_ST(float, p1 + s4 + 11*s5, y0[26]);
        ATT_ST(float, p1 + s4 + 12*s5, y0[27]);
        ATT_ST(float, p1 + s4 + 13*s5, y0[28]);
        ATT_ST(float, p1 + s4 + 14*s5, y0[29]);
        ATT_ST(float, p1 + 2*s4, y0[30]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[31]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[32]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[33]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[34]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[35]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[36]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[37]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[38]);
        ATT_ST(float, p1 + 2*s4 + 9*s5, y0[39]);
        ATT_ST(float, p1 + 2*s4 + 10*s5, y0[40]);
        ATT_ST(float, p1 + 2*s4 + 11*s5, y0[41]);
        ATT_ST(float, p1 + 2*s4 + 12*s5, y0[42]);
        ATT_ST(float, p1 + 2*s4 + 13*s5, y0[43]);
        ATT_ST(float, p1 + 2*s4 + 14*s5, y0[44]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n5_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n5_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n5_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n6_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n6_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n6_jacobian (6,3)->(3,18), float */
static inline int chk_coning_rotvec_n6_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 18)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_coning_rotvec_n6_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[18];
        float y0[54];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(float, p0 + 3*s2);
        x0[10] = ATT_LD(float, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(float, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(float, p0 + 4*s2);
        x0[13] = ATT_LD(float, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(float, p0 + 4*s2 + 2*s3);
        x0[15] = ATT_LD(float, p0 + 5*s2);
        x0[16] = ATT_LD(float, p0 + 5*s2 + s3);
        x0[17] = ATT_LD(float, p0 + 5*s2 + 2*s3);
        code = chk_coning_rotvec_n6_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n6_jacobian_f32(code, which, tol);
            return;
        }
        att_coning_rotvec_n6_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + 9*s5, y0[9]);
        ATT_ST(float, p1 + 10*s5, y0[10]);
        ATT_ST(float, p1 + 11*s5, y0[11]);
        ATT_ST(float, p1 + 12*s5, y0[12]);
        ATT_ST(float, p1 + 13*s5, y0[13]);
        ATT_ST(float, p1 + 14*s5, y0[14]);
        ATT_ST(float, p1 + 15*s5, y0[15]);
        ATT_ST(float, p1 + 16*s5, y0[16]);
        ATT_ST(float, p1 + 17*s5, y0[17]);
        ATT_ST(float, p1 + s4, y0[18]);
        ATT_ST(float, p1 + s4 + s5, y0[19]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[26]);
        ATT_ST(float, p1 + s4 + 9*s5, y0[27]);
        ATT_ST(float, p1 + s4 + 10*s5, y0[28]);
        ATT_ST(float, p1 + s4 + 11*s5, y0[29]);
        ATT_ST(float, p1 + s4 + 12*s5, y0[30]);
        ATT_ST(float, p1 + s4 + 13*s5, y0[31]);
        ATT_ST(float, p1 + s4 + 14*s5, y0[32]);
        ATT_ST(float, p1 + s4 + 15*s5, y0[33]);
        ATT_ST(float, p1 + s4 + 16*s5, y0[34]);
        ATT_ST(float, p1 + s4 + 17*s5, y0[35]);
        ATT_ST(float, p1 + 2*s4, y0[36]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[37]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[38]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[39]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[40]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[41]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[42]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[43]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[44]);
        ATT_ST(float, p1 + 2*s4 + 9*s5, y0[45]);
        ATT_ST(float, p1 + 2*s4 + 10*s5, y0[46]);
        ATT_ST(float, p1 + 2*s4 + 11*s5, y0[47]);
        ATT_ST(float, p1 + 2*s4 + 12*s5, y0[48]);
        ATT_ST(float, p1 + 2*s4 + 13*s5, y0[49]);
        ATT_ST(float, p1 + 2*s4 + 14*s5, y0[50]);
        ATT_ST(float, p1 + 2*s4 + 15*s5, y0[51]);
        ATT_ST(float, p1 + 2*s4 + 16*s5, y0[52]);
        ATT_ST(float, p1 + 2*s4 + 17*s5, y0[53]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_coning_rotvec_n6_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_coning_rotvec_n6_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n6_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian_jacobian (3)->(9,3), float */
static inline int chk_so3_right_jacobian_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_right_jacobian_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_right_jacobian_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_right_jacobian_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_right_jacobian_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_right_jacobian_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian_jacobian (3)->(9,3), float */
static inline int chk_so3_left_jacobian_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_left_jacobian_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_left_jacobian_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_left_jacobian_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_left_jacobian_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_left_jacobian_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian_inv_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian_inv_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian_inv_jacobian (3)->(9,3), float */
static inline int chk_so3_right_jacobian_inv_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_right_jacobian_inv_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_right_jacobian_inv_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_inv_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_right_jacobian_inv_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_right_jacobian_inv_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_right_jacobian_inv_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_inv_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian_inv_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian_inv_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian_inv_jacobian (3)->(9,3), float */
static inline int chk_so3_left_jacobian_inv_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_so3_left_jacobian_inv_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        code = chk_so3_left_jacobian_inv_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_inv_jacobian_f32(code, which, tol);
            return;
        }
        att_so3_left_jacobian_inv_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_so3_left_jacobian_inv_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_so3_left_jacobian_inv_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_inv_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_boxplus_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "dtheta", };
    att_raise("quat_boxplus_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxplus_jacobian_q (4),(3)->(4,4), float */
static inline int chk_quat_boxplus_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxplus_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_boxplus_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxplus_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_boxplus_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        ATT_ST(float, p2 + 3*s5, y0[12]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[13]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[14]);
        ATT_ST(float, p2 + 3*s5 + 3*s6, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxplus_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxplus_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxplus_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxplus_jacobian_dtheta_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "dtheta", };
    att_raise("quat_boxplus_jacobian_dtheta", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxplus_jacobian_dtheta (4),(3)->(4,3), float */
static inline int chk_quat_boxplus_jacobian_dtheta_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_boxplus_jacobian_dtheta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_boxplus_jacobian_dtheta_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxplus_jacobian_dtheta_f32(code, which, tol);
            return;
        }
        att_quat_boxplus_jacobian_dtheta_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        ATT_ST(float, p2 + 3*s5, y0[9]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[10]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_boxplus_jacobian_dtheta_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_boxplus_jacobian_dtheta_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_boxplus_jacobian_dtheta_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxplus_jacobian_R_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "dtheta", };
    att_raise("dcm_boxplus_jacobian_R", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxplus_jacobian_R (3,3),(3)->(9,9), float */
static inline int chk_dcm_boxplus_jacobian_R_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxplus_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[81];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_boxplus_jacobian_R_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxplus_jacobian_R_f32(code, which, tol);
            return;
        }
        att_dcm_boxplus_jacobian_R_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + 3*s7, y0[3]);
        ATT_ST(float, p2 + 4*s7, y0[4]);
        ATT_ST(float, p2 + 5*s7, y0[5]);
        ATT_ST(float, p2 + 6*s7, y0[6]);
        ATT_ST(float, p2 + 7*s7, y0[7]);
        ATT_ST(float, p2 + 8*s7, y0[8]);
        ATT_ST(float, p2 + s6, y0[9]);
        ATT_ST(float, p2 + s6 + s7, y0[10]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[11]);
        ATT_ST(float, p2 + s6 + 3*s7, y0[12]);
        ATT_ST(float, p2 + s6 + 4*s7, y0[13]);
        ATT_ST(float, p2 + s6 + 5*s7, y0[14]);
        ATT_ST(float, p2 + s6 + 6*s7, y0[15]);
        ATT_ST(float, p2 + s6 + 7*s7, y0[16]);
        ATT_ST(float, p2 + s6 + 8*s7, y0[17]);
        ATT_ST(float, p2 + 2*s6, y0[18]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[19]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[20]);
        ATT_ST(float, p2 + 2*s6 + 3*s7, y0[21]);
        ATT_ST(float, p2 + 2*s6 + 4*s7, y0[22]);
        ATT_ST(float, p2 + 2*s6 + 5*s7, y0[23]);
        ATT_ST(float, p2 + 2*s6 + 6*s7, y0[24]);
        ATT_ST(float, p2 + 2*s6 + 7*s7, y0[25]);
        ATT_ST(float, p2 + 2*s6 + 8*s7, y0[26]);
        ATT_ST(float, p2 + 3*s6, y0[27]);
        ATT_ST(float, p2 + 3*s6 + s7, y0[28]);
        ATT_ST(float, p2 + 3*s6 + 2*s7, y0[29]);
        ATT_ST(float, p2 + 3*s6 + 3*s7, y0[30]);
        ATT_ST(float, p2 + 3*s6 + 4*s7, y0[31]);
        ATT_ST(float, p2 + 3*s6 + 5*s7, y0[32]);
        ATT_ST(float, p2 + 3*s6 + 6*s7, y0[33]);
        ATT_ST(float, p2 + 3*s6 + 7*s7, y0[34]);
        ATT_ST(float, p2 + 3*s6 + 8*s7, y0[35]);
        ATT_ST(float, p2 + 4*s6, y0[36]);
        ATT_ST(float, p2 + 4*s6 + s7, y0[37]);
        ATT_ST(float, p2 + 4*s6 + 2*s7, y0[38]);
        ATT_ST(float, p2 + 4*s6 + 3*s7, y0[39]);
        ATT_ST(float, p2 + 4*s6 + 4*s7, y0[40]);
        ATT_ST(float, p2 + 4*s6 + 5*s7, y0[41]);
        ATT_ST(float, p2 + 4*s6 + 6*s7, y0[42]);
        ATT_ST(float, p2 + 4*s6 + 7*s7, y0[43]);
        ATT_ST(float, p2 + 4*s6 + 8*s7, y0[44]);
        ATT_ST(float, p2 + 5*s6, y0[45]);
        ATT_ST(float, p2 + 5*s6 + s7, y0[46]);
        ATT_ST(float, p2 + 5*s6 + 2*s7, y0[47]);
        ATT_ST(float, p2 + 5*s6 + 3*s7, y0[48]);
        ATT_ST(float, p2 + 5*s6 + 4*s7, y0[49]);
        ATT_ST(float, p2 + 5*s6 + 5*s7, y0[50]);
        ATT_ST(float, p2 + 5*s6 + 6*s7, y0[51]);
        ATT_ST(float, p2 + 5*s6 + 7*s7, y0[52]);
        ATT_ST(float, p2 + 5*s6 + 8*s7, y0[53]);
        ATT_ST(float, p2 + 6*s6, y0[54]);
        ATT_ST(float, p2 + 6*s6 + s7, y0[55]);
        ATT_ST(float, p2 + 6*s6 + 2*s7, y0[56]);
        ATT_ST(float, p2 + 6*s6 + 3*s7, y0[57]);
        ATT_ST(float, p2 + 6*s6 + 4*s7, y0[58]);
        ATT_ST(float, p2 + 6*s6 + 5*s7, y0[59]);
        ATT_ST(float, p2 + 6*s6 + 6*s7, y0[60]);
        ATT_ST(float, p2 + 6*s6 + 7*s7, y0[61]);
        ATT_ST(float, p2 + 6*s6 + 8*s7, y0[62]);
        ATT_ST(float, p2 + 7*s6, y0[63]);
        ATT_ST(float, p2 + 7*s6 + s7, y0[64]);
        ATT_ST(float, p2 + 7*s6 + 2*s7, y0[65]);
        ATT_ST(float, p2 + 7*s6 + 3*s7, y0[66]);
        ATT_ST(float, p2 + 7*s6 + 4*s7, y0[67]);
        ATT_ST(float, p2 + 7*s6 + 5*s7, y0[68]);
        ATT_ST(float, p2 + 7*s6 + 6*s7, y0[69]);
        ATT_ST(float, p2 + 7*s6 + 7*s7, y0[70]);
        ATT_ST(float, p2 + 7*s6 + 8*s7, y0[71]);
        ATT_ST(float, p2 + 8*s6, y0[72]);
        ATT_ST(float, p2 + 8*s6 + s7, y0[73]);
        ATT_ST(float, p2 + 8*s6 + 2*s7, y0[74]);
        ATT_ST(float, p2 + 8*s6 + 3*s7, y0[75]);
        ATT_ST(float, p2 + 8*s6 + 4*s7, y0[76]);
        ATT_ST(float, p2 + 8*s6 + 5*s7, y0[77]);
        ATT_ST(float, p2 + 8*s6 + 6*s7, y0[78]);
        ATT_ST(float, p2 + 8*s6 + 7*s7, y0[79]);
        ATT_ST(float, p2 + 8*s6 + 8*s7, y0[80]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxplus_jacobian_R_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxplus_jacobian_R_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxplus_jacobian_R_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxplus_jacobian_dtheta_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "dtheta", };
    att_raise("dcm_boxplus_jacobian_dtheta", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxplus_jacobian_dtheta (3,3),(3)->(9,3), float */
static inline int chk_dcm_boxplus_jacobian_dtheta_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxplus_jacobian_dtheta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[3];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        code = chk_dcm_boxplus_jacobian_dtheta_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxplus_jacobian_dtheta_f32(code, which, tol);
            return;
        }
        att_dcm_boxplus_jacobian_dtheta_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s7, y0[1]);
        ATT_ST(float, p2 + 2*s7, y0[2]);
        ATT_ST(float, p2 + s6, y0[3]);
        ATT_ST(float, p2 + s6 + s7, y0[4]);
        ATT_ST(float, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(float, p2 + 2*s6, y0[6]);
        ATT_ST(float, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(float, p2 + 2*s6 + 2*s7, y0[8]);
        ATT_ST(float, p2 + 3*s6, y0[9]);
        ATT_ST(float, p2 + 3*s6 + s7, y0[10]);
        ATT_ST(float, p2 + 3*s6 + 2*s7, y0[11]);
        ATT_ST(float, p2 + 4*s6, y0[12]);
        ATT_ST(float, p2 + 4*s6 + s7, y0[13]);
        ATT_ST(float, p2 + 4*s6 + 2*s7, y0[14]);
        ATT_ST(float, p2 + 5*s6, y0[15]);
        ATT_ST(float, p2 + 5*s6 + s7, y0[16]);
        ATT_ST(float, p2 + 5*s6 + 2*s7, y0[17]);
        ATT_ST(float, p2 + 6*s6, y0[18]);
        ATT_ST(float, p2 + 6*s6 + s7, y0[19]);
        ATT_ST(float, p2 + 6*s6 + 2*s7, y0[20]);
        ATT_ST(float, p2 + 7*s6, y0[21]);
        ATT_ST(float, p2 + 7*s6 + s7, y0[22]);
        ATT_ST(float, p2 + 7*s6 + 2*s7, y0[23]);
        ATT_ST(float, p2 + 8*s6, y0[24]);
        ATT_ST(float, p2 + 8*s6 + s7, y0[25]);
        ATT_ST(float, p2 + 8*s6 + 2*s7, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxplus_jacobian_dtheta_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxplus_jacobian_dtheta_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxplus_jacobian_dtheta_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxminus_jacobian_R1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R1", "R0", };
    att_raise("dcm_boxminus_jacobian_R1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxminus_jacobian_R1 (3,3),(3,3)->(3,9), float */
static inline int chk_dcm_boxminus_jacobian_R1_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxminus_jacobian_R1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    const npy_intp s7 = steps[7];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_boxminus_jacobian_R1_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxminus_jacobian_R1_f32(code, which, tol);
            return;
        }
        att_dcm_boxminus_jacobian_R1_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s8, y0[1]);
        ATT_ST(float, p2 + 2*s8, y0[2]);
        ATT_ST(float, p2 + 3*s8, y0[3]);
        ATT_ST(float, p2 + 4*s8, y0[4]);
        ATT_ST(float, p2 + 5*s8, y0[5]);
        ATT_ST(float, p2 + 6*s8, y0[6]);
        ATT_ST(float, p2 + 7*s8, y0[7]);
        ATT_ST(float, p2 + 8*s8, y0[8]);
        ATT_ST(float, p2 + s7, y0[9]);
        ATT_ST(float, p2 + s7 + s8, y0[10]);
        ATT_ST(float, p2 + s7 + 2*s8, y0[11]);
        ATT_ST(float, p2 + s7 + 3*s8, y0[12]);
        ATT_ST(float, p2 + s7 + 4*s8, y0[13]);
        ATT_ST(float, p2 + s7 + 5*s8, y0[14]);
        ATT_ST(float, p2 + s7 + 6*s8, y0[15]);
        ATT_ST(float, p2 + s7 + 7*s8, y0[16]);
        ATT_ST(float, p2 + s7 + 8*s8, y0[17]);
        ATT_ST(float, p2 + 2*s7, y0[18]);
        ATT_ST(float, p2 + 2*s7 + s8, y0[19]);
        ATT_ST(float, p2 + 2*s7 + 2*s8, y0[20]);
        ATT_ST(float, p2 + 2*s7 + 3*s8, y0[21]);
        ATT_ST(float, p2 + 2*s7 + 4*s8, y0[22]);
        ATT_ST(float, p2 + 2*s7 + 5*s8, y0[23]);
        ATT_ST(float, p2 + 2*s7 + 6*s8, y0[24]);
        ATT_ST(float, p2 + 2*s7 + 7*s8, y0[25]);
        ATT_ST(float, p2 + 2*s7 + 8*s8, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxminus_jacobian_R1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxminus_jacobian_R1_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxminus_jacobian_R1_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxminus_jacobian_R0_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R1", "R0", };
    att_raise("dcm_boxminus_jacobian_R0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxminus_jacobian_R0 (3,3),(3,3)->(3,9), float */
static inline int chk_dcm_boxminus_jacobian_R0_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_boxminus_jacobian_R0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    const npy_intp s7 = steps[7];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_boxminus_jacobian_R0_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxminus_jacobian_R0_f32(code, which, tol);
            return;
        }
        att_dcm_boxminus_jacobian_R0_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s8, y0[1]);
        ATT_ST(float, p2 + 2*s8, y0[2]);
        ATT_ST(float, p2 + 3*s8, y0[3]);
        ATT_ST(float, p2 + 4*s8, y0[4]);
        ATT_ST(float, p2 + 5*s8, y0[5]);
        ATT_ST(float, p2 + 6*s8, y0[6]);
        ATT_ST(float, p2 + 7*s8, y0[7]);
        ATT_ST(float, p2 + 8*s8, y0[8]);
        ATT_ST(float, p2 + s7, y0[9]);
        ATT_ST(float, p2 + s7 + s8, y0[10]);
        ATT_ST(float, p2 + s7 + 2*s8, y0[11]);
        ATT_ST(float, p2 + s7 + 3*s8, y0[12]);
        ATT_ST(float, p2 + s7 + 4*s8, y0[13]);
        ATT_ST(float, p2 + s7 + 5*s8, y0[14]);
        ATT_ST(float, p2 + s7 + 6*s8, y0[15]);
        ATT_ST(float, p2 + s7 + 7*s8, y0[16]);
        ATT_ST(float, p2 + s7 + 8*s8, y0[17]);
        ATT_ST(float, p2 + 2*s7, y0[18]);
        ATT_ST(float, p2 + 2*s7 + s8, y0[19]);
        ATT_ST(float, p2 + 2*s7 + 2*s8, y0[20]);
        ATT_ST(float, p2 + 2*s7 + 3*s8, y0[21]);
        ATT_ST(float, p2 + 2*s7 + 4*s8, y0[22]);
        ATT_ST(float, p2 + 2*s7 + 5*s8, y0[23]);
        ATT_ST(float, p2 + 2*s7 + 6*s8, y0[24]);
        ATT_ST(float, p2 + 2*s7 + 7*s8, y0[25]);
        ATT_ST(float, p2 + 2*s7 + 8*s8, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_boxminus_jacobian_R0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_boxminus_jacobian_R0_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxminus_jacobian_R0_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_inverse_rotate_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_inverse_rotate_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_inverse_rotate_jacobian_q (4),(3)->(3,4), float */
static inline int chk_quat_inverse_rotate_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_inverse_rotate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_inverse_rotate_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_inverse_rotate_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        ATT_ST(float, p2 + s5, y0[4]);
        ATT_ST(float, p2 + s5 + s6, y0[5]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[6]);
        ATT_ST(float, p2 + s5 + 3*s6, y0[7]);
        ATT_ST(float, p2 + 2*s5, y0[8]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[9]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[10]);
        ATT_ST(float, p2 + 2*s5 + 3*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_inverse_rotate_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_inverse_rotate_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_inverse_rotate_jacobian_v_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_inverse_rotate_jacobian_v", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_inverse_rotate_jacobian_v (4),(3)->(3,3), float */
static inline int chk_quat_inverse_rotate_jacobian_v_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_inverse_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_inverse_rotate_jacobian_v_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate_jacobian_v_f32(code, which, tol);
            return;
        }
        att_quat_inverse_rotate_jacobian_v_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_inverse_rotate_jacobian_v_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_inverse_rotate_jacobian_v_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_jacobian_v_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_angle_jacobian_q0_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", };
    att_raise("quat_angle_jacobian_q0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_angle_jacobian_q0 (4),(4)->(1,4), float */
static inline int chk_quat_angle_jacobian_q0_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_angle_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_angle_jacobian_q0_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_angle_jacobian_q0_f32(code, which, tol);
            return;
        }
        att_quat_angle_jacobian_q0_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_angle_jacobian_q0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_angle_jacobian_q0_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_angle_jacobian_q0_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_angle_jacobian_q1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", };
    att_raise("quat_angle_jacobian_q1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_angle_jacobian_q1 (4),(4)->(1,4), float */
static inline int chk_quat_angle_jacobian_q1_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_angle_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        x1[3] = ATT_LD(float, p1 + 3*s4);
        code = chk_quat_angle_jacobian_q1_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_angle_jacobian_q1_f32(code, which, tol);
            return;
        }
        att_quat_angle_jacobian_q1_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_angle_jacobian_q1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_angle_jacobian_q1_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_angle_jacobian_q1_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_angle_jacobian_R0_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R0", "R1", };
    att_raise("dcm_angle_jacobian_R0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_angle_jacobian_R0 (3,3),(3,3)->(1,9), float */
static inline int chk_dcm_angle_jacobian_R0_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_angle_jacobian_R0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_angle_jacobian_R0_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_angle_jacobian_R0_f32(code, which, tol);
            return;
        }
        att_dcm_angle_jacobian_R0_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s8, y0[1]);
        ATT_ST(float, p2 + 2*s8, y0[2]);
        ATT_ST(float, p2 + 3*s8, y0[3]);
        ATT_ST(float, p2 + 4*s8, y0[4]);
        ATT_ST(float, p2 + 5*s8, y0[5]);
        ATT_ST(float, p2 + 6*s8, y0[6]);
        ATT_ST(float, p2 + 7*s8, y0[7]);
        ATT_ST(float, p2 + 8*s8, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_angle_jacobian_R0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_angle_jacobian_R0_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_angle_jacobian_R0_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_angle_jacobian_R1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R0", "R1", };
    att_raise("dcm_angle_jacobian_R1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_angle_jacobian_R1 (3,3),(3,3)->(1,9), float */
static inline int chk_dcm_angle_jacobian_R1_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, lim)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, lim)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_angle_jacobian_R1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    char *p2 = args[2];
    const npy_intp s8 = steps[8];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float x1[9];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + s3);
        x0[4] = ATT_LD(float, p0 + s3 + s4);
        x0[5] = ATT_LD(float, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(float, p0 + 2*s3);
        x0[7] = ATT_LD(float, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(float, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s6);
        x1[2] = ATT_LD(float, p1 + 2*s6);
        x1[3] = ATT_LD(float, p1 + s5);
        x1[4] = ATT_LD(float, p1 + s5 + s6);
        x1[5] = ATT_LD(float, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(float, p1 + 2*s5);
        x1[7] = ATT_LD(float, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(float, p1 + 2*s5 + 2*s6);
        code = chk_dcm_angle_jacobian_R1_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_angle_jacobian_R1_f32(code, which, tol);
            return;
        }
        att_dcm_angle_jacobian_R1_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s8, y0[1]);
        ATT_ST(float, p2 + 2*s8, y0[2]);
        ATT_ST(float, p2 + 3*s8, y0[3]);
        ATT_ST(float, p2 + 4*s8, y0[4]);
        ATT_ST(float, p2 + 5*s8, y0[5]);
        ATT_ST(float, p2 + 6*s8, y0[6]);
        ATT_ST(float, p2 + 7*s8, y0[7]);
        ATT_ST(float, p2 + 8*s8, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_angle_jacobian_R1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_angle_jacobian_R1_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_angle_jacobian_R1_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_slerp_jacobian_q0_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", "t", };
    att_raise("quat_slerp_jacobian_q0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_slerp_jacobian_q0 (4),(4),()->(4,4), float */
static inline int chk_quat_slerp_jacobian_q0_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_slerp_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float x2[1];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x1[3] = ATT_LD(float, p1 + 3*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_slerp_jacobian_q0_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp_jacobian_q0_f32(code, which, tol);
            return;
        }
        att_quat_slerp_jacobian_q0_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + 3*s7, y0[3]);
        ATT_ST(float, p3 + s6, y0[4]);
        ATT_ST(float, p3 + s6 + s7, y0[5]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[6]);
        ATT_ST(float, p3 + s6 + 3*s7, y0[7]);
        ATT_ST(float, p3 + 2*s6, y0[8]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[9]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[10]);
        ATT_ST(float, p3 + 2*s6 + 3*s7, y0[11]);
        ATT_ST(float, p3 + 3*s6, y0[12]);
        ATT_ST(float, p3 + 3*s6 + s7, y0[13]);
        ATT_ST(float, p3 + 3*s6 + 2*s7, y0[14]);
        ATT_ST(float, p3 + 3*s6 + 3*s7, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_slerp_jacobian_q0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_slerp_jacobian_q0_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_jacobian_q0_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_slerp_jacobian_q1_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", "t", };
    att_raise("quat_slerp_jacobian_q1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_slerp_jacobian_q1 (4),(4),()->(4,4), float */
static inline int chk_quat_slerp_jacobian_q1_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_slerp_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    const npy_intp s7 = steps[7];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float x2[1];
        float y0[16];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x1[3] = ATT_LD(float, p1 + 3*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_slerp_jacobian_q1_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp_jacobian_q1_f32(code, which, tol);
            return;
        }
        att_quat_slerp_jacobian_q1_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s7, y0[1]);
        ATT_ST(float, p3 + 2*s7, y0[2]);
        ATT_ST(float, p3 + 3*s7, y0[3]);
        ATT_ST(float, p3 + s6, y0[4]);
        ATT_ST(float, p3 + s6 + s7, y0[5]);
        ATT_ST(float, p3 + s6 + 2*s7, y0[6]);
        ATT_ST(float, p3 + s6 + 3*s7, y0[7]);
        ATT_ST(float, p3 + 2*s6, y0[8]);
        ATT_ST(float, p3 + 2*s6 + s7, y0[9]);
        ATT_ST(float, p3 + 2*s6 + 2*s7, y0[10]);
        ATT_ST(float, p3 + 2*s6 + 3*s7, y0[11]);
        ATT_ST(float, p3 + 3*s6, y0[12]);
        ATT_ST(float, p3 + 3*s6 + s7, y0[13]);
        ATT_ST(float, p3 + 3*s6 + 2*s7, y0[14]);
        ATT_ST(float, p3 + 3*s6 + 3*s7, y0[15]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_slerp_jacobian_q1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_slerp_jacobian_q1_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_jacobian_q1_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_slerp_jacobian_t_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", "t", };
    att_raise("quat_slerp_jacobian_t", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_slerp_jacobian_t (4),(4),()->(4,1), float */
static inline int chk_quat_slerp_jacobian_t_f32(float *x0, float *x1, float *x2, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, lim)) { *which = 1; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_slerp_jacobian_t_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s4 = steps[4];
    char *p1 = args[1];
    const npy_intp s5 = steps[5];
    char *p2 = args[2];
    char *p3 = args[3];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[4];
        float x2[1];
        float y0[4];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s4);
        x0[2] = ATT_LD(float, p0 + 2*s4);
        x0[3] = ATT_LD(float, p0 + 3*s4);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s5);
        x1[2] = ATT_LD(float, p1 + 2*s5);
        x1[3] = ATT_LD(float, p1 + 3*s5);
        x2[0] = ATT_LD(float, p2);
        code = chk_quat_slerp_jacobian_t_f32(x0, x1, x2, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp_jacobian_t_f32(code, which, tol);
            return;
        }
        att_quat_slerp_jacobian_t_f32(x0, x1, *x2, y0);
        ATT_ST(float, p3, y0[0]);
        ATT_ST(float, p3 + s6, y0[1]);
        ATT_ST(float, p3 + 2*s6, y0[2]);
        ATT_ST(float, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_slerp_jacobian_t_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_slerp_jacobian_t_f32(x[0], x[1], x[2], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_jacobian_t_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_from_two_vectors_jacobian_a_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "a", "b", };
    att_raise("quat_from_two_vectors_jacobian_a", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_from_two_vectors_jacobian_a (3),(3)->(4,3), float */
static inline int chk_quat_from_two_vectors_jacobian_a_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 3)) { *which = 0; return ATT_ZERO; }
    if (att_zero_f32(x1, 3)) { *which = 1; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_from_two_vectors_jacobian_a_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_from_two_vectors_jacobian_a_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_from_two_vectors_jacobian_a_f32(code, which, tol);
            return;
        }
        att_quat_from_two_vectors_jacobian_a_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        ATT_ST(float, p2 + 3*s5, y0[9]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[10]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_from_two_vectors_jacobian_a_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_from_two_vectors_jacobian_a_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_from_two_vectors_jacobian_a_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_from_two_vectors_jacobian_b_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "a", "b", };
    att_raise("quat_from_two_vectors_jacobian_b", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_from_two_vectors_jacobian_b (3),(3)->(4,3), float */
static inline int chk_quat_from_two_vectors_jacobian_b_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 3)) { *which = 0; return ATT_ZERO; }
    if (att_zero_f32(x1, 3)) { *which = 1; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_from_two_vectors_jacobian_b_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[3];
        float x1[3];
        float y0[12];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_from_two_vectors_jacobian_b_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_from_two_vectors_jacobian_b_f32(code, which, tol);
            return;
        }
        att_quat_from_two_vectors_jacobian_b_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        ATT_ST(float, p2 + 3*s5, y0[9]);
        ATT_ST(float, p2 + 3*s5 + s6, y0[10]);
        ATT_ST(float, p2 + 3*s5 + 2*s6, y0[11]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_from_two_vectors_jacobian_b_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_from_two_vectors_jacobian_b_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_from_two_vectors_jacobian_b_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_orthonormalize_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_orthonormalize_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_orthonormalize_jacobian (3,3)->(9,9), float */
static inline int chk_dcm_orthonormalize_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)lim;
    return ATT_OK;
}

void loop_dcm_orthonormalize_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    const npy_intp s5 = steps[5];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[9];
        float y0[81];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + s2);
        x0[4] = ATT_LD(float, p0 + s2 + s3);
        x0[5] = ATT_LD(float, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(float, p0 + 2*s2);
        x0[7] = ATT_LD(float, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(float, p0 + 2*s2 + 2*s3);
        code = chk_dcm_orthonormalize_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_dcm_orthonormalize_jacobian_f32(code, which, tol);
            return;
        }
        att_dcm_orthonormalize_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s5, y0[1]);
        ATT_ST(float, p1 + 2*s5, y0[2]);
        ATT_ST(float, p1 + 3*s5, y0[3]);
        ATT_ST(float, p1 + 4*s5, y0[4]);
        ATT_ST(float, p1 + 5*s5, y0[5]);
        ATT_ST(float, p1 + 6*s5, y0[6]);
        ATT_ST(float, p1 + 7*s5, y0[7]);
        ATT_ST(float, p1 + 8*s5, y0[8]);
        ATT_ST(float, p1 + s4, y0[9]);
        ATT_ST(float, p1 + s4 + s5, y0[10]);
        ATT_ST(float, p1 + s4 + 2*s5, y0[11]);
        ATT_ST(float, p1 + s4 + 3*s5, y0[12]);
        ATT_ST(float, p1 + s4 + 4*s5, y0[13]);
        ATT_ST(float, p1 + s4 + 5*s5, y0[14]);
        ATT_ST(float, p1 + s4 + 6*s5, y0[15]);
        ATT_ST(float, p1 + s4 + 7*s5, y0[16]);
        ATT_ST(float, p1 + s4 + 8*s5, y0[17]);
        ATT_ST(float, p1 + 2*s4, y0[18]);
        ATT_ST(float, p1 + 2*s4 + s5, y0[19]);
        ATT_ST(float, p1 + 2*s4 + 2*s5, y0[20]);
        ATT_ST(float, p1 + 2*s4 + 3*s5, y0[21]);
        ATT_ST(float, p1 + 2*s4 + 4*s5, y0[22]);
        ATT_ST(float, p1 + 2*s4 + 5*s5, y0[23]);
        ATT_ST(float, p1 + 2*s4 + 6*s5, y0[24]);
        ATT_ST(float, p1 + 2*s4 + 7*s5, y0[25]);
        ATT_ST(float, p1 + 2*s4 + 8*s5, y0[26]);
        ATT_ST(float, p1 + 3*s4, y0[27]);
        ATT_ST(float, p1 + 3*s4 + s5, y0[28]);
        ATT_ST(float, p1 + 3*s4 + 2*s5, y0[29]);
        ATT_ST(float, p1 + 3*s4 + 3*s5, y0[30]);
        ATT_ST(float, p1 + 3*s4 + 4*s5, y0[31]);
        ATT_ST(float, p1 + 3*s4 + 5*s5, y0[32]);
        ATT_ST(float, p1 + 3*s4 + 6*s5, y0[33]);
        ATT_ST(float, p1 + 3*s4 + 7*s5, y0[34]);
        ATT_ST(float, p1 + 3*s4 + 8*s5, y0[35]);
        ATT_ST(float, p1 + 4*s4, y0[36]);
        ATT_ST(float, p1 + 4*s4 + s5, y0[37]);
        ATT_ST(float, p1 + 4*s4 + 2*s5, y0[38]);
        ATT_ST(float, p1 + 4*s4 + 3*s5, y0[39]);
        ATT_ST(float, p1 + 4*s4 + 4*s5, y0[40]);
        ATT_ST(float, p1 + 4*s4 + 5*s5, y0[41]);
        ATT_ST(float, p1 + 4*s4 + 6*s5, y0[42]);
        ATT_ST(float, p1 + 4*s4 + 7*s5, y0[43]);
        ATT_ST(float, p1 + 4*s4 + 8*s5, y0[44]);
        ATT_ST(float, p1 + 5*s4, y0[45]);
        ATT_ST(float, p1 + 5*s4 + s5, y0[46]);
        ATT_ST(float, p1 + 5*s4 + 2*s5, y0[47]);
        ATT_ST(float, p1 + 5*s4 + 3*s5, y0[48]);
        ATT_ST(float, p1 + 5*s4 + 4*s5, y0[49]);
        ATT_ST(float, p1 + 5*s4 + 5*s5, y0[50]);
        ATT_ST(float, p1 + 5*s4 + 6*s5, y0[51]);
        ATT_ST(float, p1 + 5*s4 + 7*s5, y0[52]);
        ATT_ST(float, p1 + 5*s4 + 8*s5, y0[53]);
        ATT_ST(float, p1 + 6*s4, y0[54]);
        ATT_ST(float, p1 + 6*s4 + s5, y0[55]);
        ATT_ST(float, p1 + 6*s4 + 2*s5, y0[56]);
        ATT_ST(float, p1 + 6*s4 + 3*s5, y0[57]);
        ATT_ST(float, p1 + 6*s4 + 4*s5, y0[58]);
        ATT_ST(float, p1 + 6*s4 + 5*s5, y0[59]);
        ATT_ST(float, p1 + 6*s4 + 6*s5, y0[60]);
        ATT_ST(float, p1 + 6*s4 + 7*s5, y0[61]);
        ATT_ST(float, p1 + 6*s4 + 8*s5, y0[62]);
        ATT_ST(float, p1 + 7*s4, y0[63]);
        ATT_ST(float, p1 + 7*s4 + s5, y0[64]);
        ATT_ST(float, p1 + 7*s4 + 2*s5, y0[65]);
        ATT_ST(float, p1 + 7*s4 + 3*s5, y0[66]);
        ATT_ST(float, p1 + 7*s4 + 4*s5, y0[67]);
        ATT_ST(float, p1 + 7*s4 + 5*s5, y0[68]);
        ATT_ST(float, p1 + 7*s4 + 6*s5, y0[69]);
        ATT_ST(float, p1 + 7*s4 + 7*s5, y0[70]);
        ATT_ST(float, p1 + 7*s4 + 8*s5, y0[71]);
        ATT_ST(float, p1 + 8*s4, y0[72]);
        ATT_ST(float, p1 + 8*s4 + s5, y0[73]);
        ATT_ST(float, p1 + 8*s4 + 2*s5, y0[74]);
        ATT_ST(float, p1 + 8*s4 + 3*s5, y0[75]);
        ATT_ST(float, p1 + 8*s4 + 4*s5, y0[76]);
        ATT_ST(float, p1 + 8*s4 + 5*s5, y0[77]);
        ATT_ST(float, p1 + 8*s4 + 6*s5, y0[78]);
        ATT_ST(float, p1 + 8*s4 + 7*s5, y0[79]);
        ATT_ST(float, p1 + 8*s4 + 8*s5, y0[80]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_dcm_orthonormalize_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_dcm_orthonormalize_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_dcm_orthonormalize_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_dcm_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_dcm_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_dcm_tangent_jacobian (4)->(9,3), float */
static inline int chk_quat_to_dcm_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_dcm_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[27];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_dcm_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_dcm_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_dcm_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        ATT_ST(float, p1 + 3*s3, y0[9]);
        ATT_ST(float, p1 + 3*s3 + s4, y0[10]);
        ATT_ST(float, p1 + 3*s3 + 2*s4, y0[11]);
        ATT_ST(float, p1 + 4*s3, y0[12]);
        ATT_ST(float, p1 + 4*s3 + s4, y0[13]);
        ATT_ST(float, p1 + 4*s3 + 2*s4, y0[14]);
        ATT_ST(float, p1 + 5*s3, y0[15]);
        ATT_ST(float, p1 + 5*s3 + s4, y0[16]);
        ATT_ST(float, p1 + 5*s3 + 2*s4, y0[17]);
        ATT_ST(float, p1 + 6*s3, y0[18]);
        ATT_ST(float, p1 + 6*s3 + s4, y0[19]);
        ATT_ST(float, p1 + 6*s3 + 2*s4, y0[20]);
        ATT_ST(float, p1 + 7*s3, y0[21]);
        ATT_ST(float, p1 + 7*s3 + s4, y0[22]);
        ATT_ST(float, p1 + 7*s3 + 2*s4, y0[23]);
        ATT_ST(float, p1 + 8*s3, y0[24]);
        ATT_ST(float, p1 + 8*s3 + s4, y0[25]);
        ATT_ST(float, p1 + 8*s3 + 2*s4, y0[26]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_dcm_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_dcm_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_dcm_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_rotate_tangent_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_rotate_tangent_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_rotate_tangent_jacobian_q (4),(3)->(3,3), float */
static inline int chk_quat_rotate_tangent_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_rotate_tangent_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_rotate_tangent_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate_tangent_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_rotate_tangent_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_rotate_tangent_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_rotate_tangent_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_tangent_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_to_rotvec_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rotvec_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rotvec_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_rotvec_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rotvec_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rotvec_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rotvec_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_rotvec_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rotvec_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rotvec_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rotvec_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyz_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyz_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyz_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_xyz_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyz_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyz_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyz_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyz_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyz_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyz_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzy_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzy_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzy_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_xzy_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzy_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzy_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzy_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzy_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzy_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzy_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxz_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxz_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxz_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_yxz_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxz_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxz_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxz_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxz_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxz_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxz_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzx_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzx_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzx_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_yzx_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzx_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzx_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzx_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzx_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzx_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzx_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxy_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxy_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxy_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_zxy_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxy_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxy_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxy_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxy_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxy_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxy_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyx_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyx_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyx_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_zyx_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyx_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyx_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyx_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyx_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyx_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyx_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyx_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyx_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyx_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_xyx_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xyx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xyx_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyx_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xyx_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xyx_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xyx_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyx_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzx_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzx_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzx_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_xzx_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_xzx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_xzx_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzx_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_xzx_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_xzx_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_xzx_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzx_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxy_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxy_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxy_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_yxy_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yxy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yxy_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxy_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yxy_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yxy_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yxy_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxy_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzy_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzy_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzy_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_yzy_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_yzy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_yzy_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzy_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_yzy_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_yzy_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_yzy_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzy_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxz_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxz_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxz_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_zxz_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zxz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zxz_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxz_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zxz_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zxz_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zxz_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxz_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyz_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyz_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyz_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_euler_zyz_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_euler_zyz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_euler_zyz_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyz_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_euler_zyz_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_euler_zyz_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_euler_zyz_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyz_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rpy_tangent_jacobian_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rpy_tangent_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rpy_tangent_jacobian (4)->(3,3), float */
static inline int chk_quat_to_rpy_tangent_jacobian_f32(float *x0, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_to_rpy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s2);
        x0[2] = ATT_LD(float, p0 + 2*s2);
        x0[3] = ATT_LD(float, p0 + 3*s2);
        code = chk_quat_to_rpy_tangent_jacobian_f32(x0, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rpy_tangent_jacobian_f32(code, which, tol);
            return;
        }
        att_quat_to_rpy_tangent_jacobian_f32(x0, y0);
        ATT_ST(float, p1, y0[0]);
        ATT_ST(float, p1 + s4, y0[1]);
        ATT_ST(float, p1 + 2*s4, y0[2]);
        ATT_ST(float, p1 + s3, y0[3]);
        ATT_ST(float, p1 + s3 + s4, y0[4]);
        ATT_ST(float, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(float, p1 + 2*s3, y0[6]);
        ATT_ST(float, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(float, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_to_rpy_tangent_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_to_rpy_tangent_jacobian_f32(x[0], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rpy_tangent_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_inverse_rotate_tangent_jacobian_q_f32(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_inverse_rotate_tangent_jacobian_q", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_inverse_rotate_tangent_jacobian_q (4),(3)->(3,3), float */
static inline int chk_quat_inverse_rotate_tangent_jacobian_q_f32(float *x0, float *x1, const att_lim_f32 *lim, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, lim)) { *which = 0; return ATT_NOT_UNIT; }
    (void)lim;
    return ATT_OK;
}

void loop_quat_inverse_rotate_tangent_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    const att_lim_f32 lim = att_lim_of_f32(tol);
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    const npy_intp s5 = steps[5];
    const npy_intp s6 = steps[6];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        float x0[4];
        float x1[3];
        float y0[9];
        x0[0] = ATT_LD(float, p0);
        x0[1] = ATT_LD(float, p0 + s3);
        x0[2] = ATT_LD(float, p0 + 2*s3);
        x0[3] = ATT_LD(float, p0 + 3*s3);
        x1[0] = ATT_LD(float, p1);
        x1[1] = ATT_LD(float, p1 + s4);
        x1[2] = ATT_LD(float, p1 + 2*s4);
        code = chk_quat_inverse_rotate_tangent_jacobian_q_f32(x0, x1, &lim, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate_tangent_jacobian_q_f32(code, which, tol);
            return;
        }
        att_quat_inverse_rotate_tangent_jacobian_q_f32(x0, x1, y0);
        ATT_ST(float, p2, y0[0]);
        ATT_ST(float, p2 + s6, y0[1]);
        ATT_ST(float, p2 + 2*s6, y0[2]);
        ATT_ST(float, p2 + s5, y0[3]);
        ATT_ST(float, p2 + s5 + s6, y0[4]);
        ATT_ST(float, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(float, p2 + 2*s5, y0[6]);
        ATT_ST(float, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(float, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
int one_quat_inverse_rotate_tangent_jacobian_q_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const att_lim_f32 lim = att_lim_of_f32(tol);
    const int code = chk_quat_inverse_rotate_tangent_jacobian_q_f32(x[0], x[1], &lim, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_tangent_jacobian_q_f32(x[0], x[1], y);
    return ATT_OK;
}


#if defined(__GNUC__)
#pragma GCC visibility pop
#endif
