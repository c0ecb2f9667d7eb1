/*
 * _attitude_ufunc.c - the attitude kernels as NumPy generalized ufuncs (float64 and
 * float32 loops) calling the generated att_*_f64 / att_*_f32, which are
 * #included below (one translation unit: the calls inline).
 *
 * GENERATED FILE: written by `python -m derive` from templates/ext/ufunc.c.j2
 * (SymPy 1.14.0, CasADi 3.8.2) and the SymPy derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Each row passes one fused check (finite, non-zero, unit norm -> x / |x|,
 * rotation: det > 0 and ||R^T R - I||_F^2 <= tol^2) with the criteria and
 * arithmetic of the NumPy package; a bad row raises DomainError (attitude.NAME
 * then names the row).  NumPy releases the GIL around the loops.
 * Source hash (checked by attitude/_compiled.py): 4a5ca253092f492f
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>
#ifndef NPY_NO_DEPRECATED_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#endif
#include <numpy/arrayobject.h>
#include <numpy/arrayscalars.h>
#include <numpy/ufuncobject.h>

#include <fenv.h>
#include <math.h>
#include <string.h>

/* hidden: the att_* functions are not exported, so the compiler may inline them
 * (a default-visibility function in a shared object could be interposed) */
#if defined(__GNUC__)
#pragma GCC visibility push(hidden)
#endif
#include "attitude_f64.c"
#include "attitude_f32.c"
#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#define ATT_SOURCE_HASH "4a5ca253092f492f"

#if defined(_MSC_VER)
#define ATT_TLS __declspec(thread)
#else
#define ATT_TLS __thread
#endif

enum { ATT_OK = 0, ATT_NONFINITE, ATT_ZERO, ATT_NOT_UNIT, ATT_NOT_ROTATION };

/* tol of the current attitude.NAME call (< 0: the defaults); thread-local
 * because NumPy runs the loop in the calling thread */
static ATT_TLS double att_tol_override = -1.0;

static PyObject *DomainError;

/* ------------------------------------------------------------ fused checks */
#define ATT_CHECKS(T, P, SQRT, FABS, ROUNDING)                                        \
static int att_finite_##P(const T *x, int n)                                          \
{                                                                                     \
    int i;                                                                            \
    for (i = 0; i < n; i++)                                                           \
        if (!isfinite(x[i])) return 0;                                                \
    return 1;                                                                         \
}                                                                                     \
static int att_zero_##P(const T *x, int n)                                            \
{                                                                                     \
    int i;                                                                            \
    for (i = 0; i < n; i++)                                                           \
        if (x[i] != 0) return 0;                                                      \
    return 1;                                                                         \
}                                                                                     \
/* 0 if (1 - tol)^2 <= |x|^2 <= (1 + tol)^2, then x / |x| unless |x|^2 is 1 to    */ \
/* rounding (the NumPy package's _check_unit and _unit_block)                     */ \
static int att_unit_##P(T *x, int n, double tol)                                      \
{                                                                                     \
    int i;                                                                            \
    T sq = x[0] * x[0];                                                               \
    for (i = 1; i < n; i++) sq = sq + x[i] * x[i];                                    \
    if (!(sq >= (T)((1.0 - tol) * (1.0 - tol)) && sq <= (T)((1.0 + tol) * (1.0 + tol)))) \
        return 1;                                                                     \
    if (FABS(sq - (T)1) > (T)ROUNDING) {                                              \
        const T nrm = SQRT(sq);                                                       \
        for (i = 0; i < n; i++) x[i] = x[i] / nrm;                                    \
    }                                                                                 \
    return 0;                                                                         \
}                                                                                     \
/* 0 if det R > 0 and ||R^T R - I||_F^2 <= tol^2 (_rotation_errors, same order)   */ \
static int att_rotation_##P(const T *r, double tol)                                   \
{                                                                                     \
    const T det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) \
                + r[2] * (r[3] * r[7] - r[4] * r[6]);                                 \
    const T g00 = r[0] * r[0] + r[3] * r[3] + r[6] * r[6] - (T)1;                     \
    const T g11 = r[1] * r[1] + r[4] * r[4] + r[7] * r[7] - (T)1;                     \
    const T g22 = r[2] * r[2] + r[5] * r[5] + r[8] * r[8] - (T)1;                     \
    const T g01 = r[0] * r[1] + r[3] * r[4] + r[6] * r[7];                            \
    const T g02 = r[0] * r[2] + r[3] * r[5] + r[6] * r[8];                            \
    const T g12 = r[1] * r[2] + r[4] * r[5] + r[7] * r[8];                            \
    const T sq = g00 * g00 + g11 * g11 + g22 * g22                                    \
               + (T)2 * (g01 * g01 + g02 * g02 + g12 * g12);                          \
    return !(det > 0 && sq <= (T)(tol * tol));                                        \
}

ATT_CHECKS(double, f64, sqrt, fabs, 0x1.0000000000000p-50)
ATT_CHECKS(float, f32, sqrtf, fabsf, 0x1.0000000000000p-21f)

typedef struct { double unit, rotation; } att_tols;

static att_tols att_tols_f64(void)
{
    att_tols t = { 0.001, 1e-06 };
    if (att_tol_override >= 0) t.unit = t.rotation = att_tol_override;
    return t;
}

static att_tols att_tols_f32(void)
{
    att_tols t = { 0.001, 0.0001 };
    if (att_tol_override >= 0) t.unit = t.rotation = att_tol_override;
    return t;
}

/* DomainError from inside a loop (the GIL may be released there) */
static void att_raise(const char *kernel, const char *arg, int code, double tol)
{
    PyGILState_STATE st = PyGILState_Ensure();
    switch (code) {
    case ATT_NONFINITE:
        PyErr_Format(DomainError, "%s: %s must be finite (a row holds nan or inf); "
                     "attitude.%s names the row", kernel, arg, kernel);
        break;
    case ATT_ZERO:
        PyErr_Format(DomainError, "%s: %s must be a non-zero quaternion (domain %s != 0), got %s = 0 "
                     "in a row; attitude.%s names the row", kernel, arg, arg, arg, kernel);
        break;
    case ATT_NOT_UNIT: {
        char t[32];
        PyOS_snprintf(t, sizeof t, "%g", tol);
        PyErr_Format(DomainError, "%s: %s must have unit norm (domain |%s| = 1): ||%s| - 1| > tol = %s "
                     "in a row; attitude.%s names the row", kernel, arg, arg, arg, t, kernel);
        break;
    }
    default: {
        char t[32];
        PyOS_snprintf(t, sizeof t, "%g", tol);
        PyErr_Format(DomainError, "%s: %s is not a rotation (det %s <= 0 or ||%s^T %s - I|| > tol = %s) "
                     "in a row; attitude.%s names the row, attitude.dcm_orthonormalize gives the "
                     "nearest rotation", kernel, arg, arg, arg, arg, t, kernel);
    }
    }
    PyGILState_Release(st);
}

/* over/underflow inside a kernel is handled by its rescaling (the NumPy package
 * ignores both too); invalid and divide-by-zero are left for NumPy to report */
static void att_clear_range_flags(void)
{
    feclearexcept(FE_OVERFLOW | FE_UNDERFLOW);
}

#define ATT_LD(T, p) (*(const T *)(p))
#define ATT_ST(T, p, v) (*(T *)(p) = (v))

/* ------------------------------------------------------------ kernels */
static void att_fail_skew(int code, int which, att_tols tol)
{
    static const char *const names[] = { "v", };
    att_raise("skew", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* skew (3)->(3,3), double */
static inline int chk_skew_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_skew_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_skew_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_skew(code, which, tol);
            return;
        }
        att_skew_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_skew_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_skew_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_skew_f64(x[0], y);
    return ATT_OK;
}

/* skew (3)->(3,3), float */
static inline int chk_skew_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_skew_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_skew_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_skew(code, which, tol);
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
static int one_skew_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_skew_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_skew_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rodrigues_rotate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", "v", };
    att_raise("rodrigues_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rodrigues_rotate (3),(),(3)->(3), double */
static inline int chk_rodrigues_rotate_f64(double *x0, double *x1, double *x2, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f64(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_rodrigues_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[1];
        double x2[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x1[0] = ATT_LD(double, p1);
        x2[0] = ATT_LD(double, p2);
        x2[1] = ATT_LD(double, p2 + s5);
        x2[2] = ATT_LD(double, p2 + 2*s5);
        code = chk_rodrigues_rotate_f64(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate(code, which, tol);
            return;
        }
        att_rodrigues_rotate_f64(x0, *x1, x2, y0);
        ATT_ST(double, p3, y0[0]);
        ATT_ST(double, p3 + s6, y0[1]);
        ATT_ST(double, p3 + 2*s6, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rodrigues_rotate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rodrigues_rotate_f64(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_f64(x[0], *x[1], x[2], y);
    return ATT_OK;
}

/* rodrigues_rotate (3),(),(3)->(3), float */
static inline int chk_rodrigues_rotate_f32(float *x0, float *x1, float *x2, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 3)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_rodrigues_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rodrigues_rotate_f32(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_rodrigues_rotate(code, which, tol);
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
static int one_rodrigues_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rodrigues_rotate_f32(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_rodrigues_rotate_f32(x[0], *x[1], x[2], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_dcm (3),()->(3,3), double */
static inline int chk_axis_angle_to_dcm_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_axis_angle_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[1];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        code = chk_axis_angle_to_dcm_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_dcm(code, which, tol);
            return;
        }
        att_axis_angle_to_dcm_f64(x0, *x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        ATT_ST(double, p2 + s4, y0[3]);
        ATT_ST(double, p2 + s4 + s5, y0[4]);
        ATT_ST(double, p2 + s4 + 2*s5, y0[5]);
        ATT_ST(double, p2 + 2*s4, y0[6]);
        ATT_ST(double, p2 + 2*s4 + s5, y0[7]);
        ATT_ST(double, p2 + 2*s4 + 2*s5, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_axis_angle_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_axis_angle_to_dcm_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_dcm_f64(x[0], *x[1], y);
    return ATT_OK;
}

/* axis_angle_to_dcm (3),()->(3,3), float */
static inline int chk_axis_angle_to_dcm_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_axis_angle_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_axis_angle_to_dcm_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_dcm(code, which, tol);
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
static int one_axis_angle_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_axis_angle_to_dcm_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_dcm_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_axis_angle_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "k", "theta", };
    att_raise("axis_angle_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* axis_angle_to_quat (3),()->(4), double */
static inline int chk_axis_angle_to_quat_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_axis_angle_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    char *p2 = args[2];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double x1[1];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        code = chk_axis_angle_to_quat_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_quat(code, which, tol);
            return;
        }
        att_axis_angle_to_quat_f64(x0, *x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s4, y0[1]);
        ATT_ST(double, p2 + 2*s4, y0[2]);
        ATT_ST(double, p2 + 3*s4, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_axis_angle_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_axis_angle_to_quat_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_quat_f64(x[0], *x[1], y);
    return ATT_OK;
}

/* axis_angle_to_quat (3),()->(4), float */
static inline int chk_axis_angle_to_quat_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 1)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 3, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_axis_angle_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_axis_angle_to_quat_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_axis_angle_to_quat(code, which, tol);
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
static int one_axis_angle_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_axis_angle_to_quat_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_axis_angle_to_quat_f32(x[0], *x[1], y);
    return ATT_OK;
}

static void att_fail_quat_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_dcm (4)->(3,3), double */
static inline int chk_quat_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_dcm(code, which, tol);
            return;
        }
        att_quat_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_dcm (4)->(3,3), float */
static inline int chk_quat_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_dcm(code, which, tol);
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
static int one_quat_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_multiply(int code, int which, att_tols tol)
{
    static const char *const names[] = { "p", "q", };
    att_raise("quat_multiply", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_multiply (4),(4)->(4), double */
static inline int chk_quat_multiply_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_multiply_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[4];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        x1[3] = ATT_LD(double, p1 + 3*s4);
        code = chk_quat_multiply_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_multiply(code, which, tol);
            return;
        }
        att_quat_multiply_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        ATT_ST(double, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_multiply_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_multiply_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_multiply_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_multiply (4),(4)->(4), float */
static inline int chk_quat_multiply_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_multiply_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_multiply_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_multiply(code, which, tol);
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
static int one_quat_multiply_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_multiply_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_multiply_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_conjugate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_conjugate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_conjugate (4)->(4), double */
static inline int chk_quat_conjugate_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_conjugate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_conjugate_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_conjugate(code, which, tol);
            return;
        }
        att_quat_conjugate_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_conjugate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_conjugate_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_conjugate_f64(x[0], y);
    return ATT_OK;
}

/* quat_conjugate (4)->(4), float */
static inline int chk_quat_conjugate_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_conjugate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_conjugate_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_conjugate(code, which, tol);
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
static int one_quat_conjugate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_conjugate_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_conjugate_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_normalize(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_normalize", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_normalize (4)->(4), double */
static inline int chk_quat_normalize_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_normalize_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_normalize_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_normalize(code, which, tol);
            return;
        }
        att_quat_normalize_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_normalize_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_normalize_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_normalize_f64(x[0], y);
    return ATT_OK;
}

/* quat_normalize (4)->(4), float */
static inline int chk_quat_normalize_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_normalize_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_normalize_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_normalize(code, which, tol);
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
static int one_quat_normalize_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_normalize_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_normalize_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_rotate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_rotate (4),(3)->(3), double */
static inline int chk_quat_rotate_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_quat_rotate_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate(code, which, tol);
            return;
        }
        att_quat_rotate_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_rotate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_rotate_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_rotate (4),(3)->(3), float */
static inline int chk_quat_rotate_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_rotate_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_rotate(code, which, tol);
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
static int one_quat_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_rotate_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_rotate_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_quat (3,3)->(4), double */
static inline int chk_dcm_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_quat(code, which, tol);
            return;
        }
        att_dcm_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + 3*s4, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_quat (3,3)->(4), float */
static inline int chk_dcm_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_quat(code, which, tol);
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
static int one_dcm_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_quat (3)->(4), double */
static inline int chk_rotvec_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_rotvec_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_quat(code, which, tol);
            return;
        }
        att_rotvec_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rotvec_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* rotvec_to_quat (3)->(4), float */
static inline int chk_rotvec_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rotvec_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_quat(code, which, tol);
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
static int one_rotvec_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm (3)->(3,3), double */
static inline int chk_rotvec_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_rotvec_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rotvec_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* rotvec_to_dcm (3)->(3,3), float */
static inline int chk_rotvec_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rotvec_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm(code, which, tol);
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
static int one_rotvec_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rotvec_to_dcm_small(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("rotvec_to_dcm_small", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_to_dcm_small (3)->(3,3), double */
static inline int chk_rotvec_to_dcm_small_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_dcm_small_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_rotvec_to_dcm_small_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_small(code, which, tol);
            return;
        }
        att_rotvec_to_dcm_small_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rotvec_to_dcm_small_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_dcm_small_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_small_f64(x[0], y);
    return ATT_OK;
}

/* rotvec_to_dcm_small (3)->(3,3), float */
static inline int chk_rotvec_to_dcm_small_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_to_dcm_small_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rotvec_to_dcm_small_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_to_dcm_small(code, which, tol);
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
static int one_rotvec_to_dcm_small_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_to_dcm_small_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_to_dcm_small_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rotvec(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rotvec", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rotvec (4)->(3), double */
static inline int chk_quat_to_rotvec_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_rotvec_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_rotvec_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rotvec(code, which, tol);
            return;
        }
        att_quat_to_rotvec_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_rotvec_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_rotvec_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rotvec_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_rotvec (4)->(3), float */
static inline int chk_quat_to_rotvec_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_rotvec_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rotvec(code, which, tol);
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
static int one_quat_to_rotvec_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_rotvec_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rotvec_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rotvec(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rotvec", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rotvec (3,3)->(3), double */
static inline int chk_dcm_to_rotvec_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_rotvec_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rotvec_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rotvec(code, which, tol);
            return;
        }
        att_dcm_to_rotvec_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_rotvec_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_rotvec_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rotvec_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_rotvec (3,3)->(3), float */
static inline int chk_dcm_to_rotvec_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_rotvec_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rotvec(code, which, tol);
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
static int one_dcm_to_rotvec_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_rotvec_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rotvec_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_dcm (3)->(3,3), double */
static inline int chk_euler_xyz_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xyz_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_dcm(code, which, tol);
            return;
        }
        att_euler_xyz_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyz_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_xyz_to_dcm (3)->(3,3), float */
static inline int chk_euler_xyz_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyz_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_dcm(code, which, tol);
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
static int one_euler_xyz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_to_quat (3)->(4), double */
static inline int chk_euler_xyz_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xyz_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_quat(code, which, tol);
            return;
        }
        att_euler_xyz_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyz_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_xyz_to_quat (3)->(4), float */
static inline int chk_euler_xyz_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyz_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_to_quat(code, which, tol);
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
static int one_euler_xyz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyz (4)->(3), double */
static inline int chk_quat_to_euler_xyz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_xyz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyz(code, which, tol);
            return;
        }
        att_quat_to_euler_xyz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_xyz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xyz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyz_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_xyz (4)->(3), float */
static inline int chk_quat_to_euler_xyz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_xyz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyz(code, which, tol);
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
static int one_quat_to_euler_xyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xyz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyz (3,3)->(3), double */
static inline int chk_dcm_to_euler_xyz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyz(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_xyz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xyz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyz_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_xyz (3,3)->(3), float */
static inline int chk_dcm_to_euler_xyz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_xyz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyz(code, which, tol);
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
static int one_dcm_to_euler_xyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xyz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_dcm (3)->(3,3), double */
static inline int chk_euler_xzy_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xzy_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_dcm(code, which, tol);
            return;
        }
        att_euler_xzy_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzy_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_xzy_to_dcm (3)->(3,3), float */
static inline int chk_euler_xzy_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzy_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_dcm(code, which, tol);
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
static int one_euler_xzy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_to_quat (3)->(4), double */
static inline int chk_euler_xzy_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xzy_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_quat(code, which, tol);
            return;
        }
        att_euler_xzy_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzy_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_xzy_to_quat (3)->(4), float */
static inline int chk_euler_xzy_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzy_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_to_quat(code, which, tol);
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
static int one_euler_xzy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzy (4)->(3), double */
static inline int chk_quat_to_euler_xzy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_xzy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzy(code, which, tol);
            return;
        }
        att_quat_to_euler_xzy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_xzy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xzy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzy_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_xzy (4)->(3), float */
static inline int chk_quat_to_euler_xzy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_xzy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzy(code, which, tol);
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
static int one_quat_to_euler_xzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xzy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzy (3,3)->(3), double */
static inline int chk_dcm_to_euler_xzy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzy(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_xzy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xzy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzy_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_xzy (3,3)->(3), float */
static inline int chk_dcm_to_euler_xzy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_xzy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzy(code, which, tol);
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
static int one_dcm_to_euler_xzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xzy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_dcm (3)->(3,3), double */
static inline int chk_euler_yxz_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yxz_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_dcm(code, which, tol);
            return;
        }
        att_euler_yxz_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxz_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_yxz_to_dcm (3)->(3,3), float */
static inline int chk_euler_yxz_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxz_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_dcm(code, which, tol);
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
static int one_euler_yxz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_to_quat (3)->(4), double */
static inline int chk_euler_yxz_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yxz_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_quat(code, which, tol);
            return;
        }
        att_euler_yxz_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxz_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_yxz_to_quat (3)->(4), float */
static inline int chk_euler_yxz_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxz_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_to_quat(code, which, tol);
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
static int one_euler_yxz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxz (4)->(3), double */
static inline int chk_quat_to_euler_yxz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_yxz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxz(code, which, tol);
            return;
        }
        att_quat_to_euler_yxz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_yxz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yxz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxz_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_yxz (4)->(3), float */
static inline int chk_quat_to_euler_yxz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_yxz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxz(code, which, tol);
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
static int one_quat_to_euler_yxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yxz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxz (3,3)->(3), double */
static inline int chk_dcm_to_euler_yxz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxz(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_yxz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yxz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxz_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_yxz (3,3)->(3), float */
static inline int chk_dcm_to_euler_yxz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_yxz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxz(code, which, tol);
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
static int one_dcm_to_euler_yxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yxz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_dcm (3)->(3,3), double */
static inline int chk_euler_yzx_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yzx_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_dcm(code, which, tol);
            return;
        }
        att_euler_yzx_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzx_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_yzx_to_dcm (3)->(3,3), float */
static inline int chk_euler_yzx_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzx_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_dcm(code, which, tol);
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
static int one_euler_yzx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_to_quat (3)->(4), double */
static inline int chk_euler_yzx_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yzx_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_quat(code, which, tol);
            return;
        }
        att_euler_yzx_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzx_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_yzx_to_quat (3)->(4), float */
static inline int chk_euler_yzx_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzx_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_to_quat(code, which, tol);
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
static int one_euler_yzx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzx (4)->(3), double */
static inline int chk_quat_to_euler_yzx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_yzx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzx(code, which, tol);
            return;
        }
        att_quat_to_euler_yzx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_yzx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yzx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzx_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_yzx (4)->(3), float */
static inline int chk_quat_to_euler_yzx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_yzx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzx(code, which, tol);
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
static int one_quat_to_euler_yzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yzx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzx (3,3)->(3), double */
static inline int chk_dcm_to_euler_yzx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzx(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_yzx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yzx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzx_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_yzx (3,3)->(3), float */
static inline int chk_dcm_to_euler_yzx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_yzx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzx(code, which, tol);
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
static int one_dcm_to_euler_yzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yzx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_dcm (3)->(3,3), double */
static inline int chk_euler_zxy_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zxy_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_dcm(code, which, tol);
            return;
        }
        att_euler_zxy_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxy_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_zxy_to_dcm (3)->(3,3), float */
static inline int chk_euler_zxy_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxy_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_dcm(code, which, tol);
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
static int one_euler_zxy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_to_quat (3)->(4), double */
static inline int chk_euler_zxy_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zxy_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_quat(code, which, tol);
            return;
        }
        att_euler_zxy_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxy_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_zxy_to_quat (3)->(4), float */
static inline int chk_euler_zxy_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxy_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_to_quat(code, which, tol);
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
static int one_euler_zxy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxy (4)->(3), double */
static inline int chk_quat_to_euler_zxy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_zxy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxy(code, which, tol);
            return;
        }
        att_quat_to_euler_zxy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_zxy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zxy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxy_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_zxy (4)->(3), float */
static inline int chk_quat_to_euler_zxy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_zxy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxy(code, which, tol);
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
static int one_quat_to_euler_zxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zxy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxy (3,3)->(3), double */
static inline int chk_dcm_to_euler_zxy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxy(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_zxy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zxy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxy_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_zxy (3,3)->(3), float */
static inline int chk_dcm_to_euler_zxy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_zxy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxy(code, which, tol);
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
static int one_dcm_to_euler_zxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zxy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_dcm (3)->(3,3), double */
static inline int chk_euler_zyx_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zyx_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_dcm(code, which, tol);
            return;
        }
        att_euler_zyx_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyx_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_zyx_to_dcm (3)->(3,3), float */
static inline int chk_euler_zyx_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyx_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_dcm(code, which, tol);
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
static int one_euler_zyx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_to_quat (3)->(4), double */
static inline int chk_euler_zyx_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zyx_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_quat(code, which, tol);
            return;
        }
        att_euler_zyx_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyx_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_zyx_to_quat (3)->(4), float */
static inline int chk_euler_zyx_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyx_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_to_quat(code, which, tol);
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
static int one_euler_zyx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyx (4)->(3), double */
static inline int chk_quat_to_euler_zyx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_zyx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyx(code, which, tol);
            return;
        }
        att_quat_to_euler_zyx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_zyx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zyx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyx_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_zyx (4)->(3), float */
static inline int chk_quat_to_euler_zyx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_zyx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyx(code, which, tol);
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
static int one_quat_to_euler_zyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zyx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyx (3,3)->(3), double */
static inline int chk_dcm_to_euler_zyx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyx(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_zyx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zyx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyx_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_zyx (3,3)->(3), float */
static inline int chk_dcm_to_euler_zyx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_zyx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyx(code, which, tol);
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
static int one_dcm_to_euler_zyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zyx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_dcm (3)->(3,3), double */
static inline int chk_euler_xyx_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xyx_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_dcm(code, which, tol);
            return;
        }
        att_euler_xyx_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyx_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_xyx_to_dcm (3)->(3,3), float */
static inline int chk_euler_xyx_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyx_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_dcm(code, which, tol);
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
static int one_euler_xyx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xyx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_to_quat (3)->(4), double */
static inline int chk_euler_xyx_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xyx_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_quat(code, which, tol);
            return;
        }
        att_euler_xyx_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyx_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_xyx_to_quat (3)->(4), float */
static inline int chk_euler_xyx_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyx_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_to_quat(code, which, tol);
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
static int one_euler_xyx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xyx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xyx (4)->(3), double */
static inline int chk_quat_to_euler_xyx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_xyx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyx(code, which, tol);
            return;
        }
        att_quat_to_euler_xyx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_xyx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xyx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyx_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_xyx (4)->(3), float */
static inline int chk_quat_to_euler_xyx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_xyx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xyx(code, which, tol);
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
static int one_quat_to_euler_xyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xyx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xyx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xyx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xyx (3,3)->(3), double */
static inline int chk_dcm_to_euler_xyx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xyx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyx(code, which, tol);
            return;
        }
        att_dcm_to_euler_xyx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_xyx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xyx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyx_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_xyx (3,3)->(3), float */
static inline int chk_dcm_to_euler_xyx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_xyx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xyx(code, which, tol);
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
static int one_dcm_to_euler_xyx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xyx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xyx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_dcm (3)->(3,3), double */
static inline int chk_euler_xzx_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xzx_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_dcm(code, which, tol);
            return;
        }
        att_euler_xzx_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzx_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_xzx_to_dcm (3)->(3,3), float */
static inline int chk_euler_xzx_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzx_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_dcm(code, which, tol);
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
static int one_euler_xzx_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_xzx_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_to_quat (3)->(4), double */
static inline int chk_euler_xzx_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_xzx_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_quat(code, which, tol);
            return;
        }
        att_euler_xzx_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzx_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_xzx_to_quat (3)->(4), float */
static inline int chk_euler_xzx_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzx_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_to_quat(code, which, tol);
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
static int one_euler_xzx_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_xzx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_xzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_xzx (4)->(3), double */
static inline int chk_quat_to_euler_xzx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_xzx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzx(code, which, tol);
            return;
        }
        att_quat_to_euler_xzx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_xzx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xzx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzx_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_xzx (4)->(3), float */
static inline int chk_quat_to_euler_xzx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_xzx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_xzx(code, which, tol);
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
static int one_quat_to_euler_xzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_xzx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_xzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_xzx(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_xzx", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_xzx (3,3)->(3), double */
static inline int chk_dcm_to_euler_xzx_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_xzx_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzx(code, which, tol);
            return;
        }
        att_dcm_to_euler_xzx_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_xzx_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xzx_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzx_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_xzx (3,3)->(3), float */
static inline int chk_dcm_to_euler_xzx_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_xzx_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_xzx(code, which, tol);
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
static int one_dcm_to_euler_xzx_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_xzx_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_xzx_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_dcm (3)->(3,3), double */
static inline int chk_euler_yxy_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yxy_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_dcm(code, which, tol);
            return;
        }
        att_euler_yxy_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxy_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_yxy_to_dcm (3)->(3,3), float */
static inline int chk_euler_yxy_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxy_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_dcm(code, which, tol);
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
static int one_euler_yxy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yxy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_to_quat (3)->(4), double */
static inline int chk_euler_yxy_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yxy_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_quat(code, which, tol);
            return;
        }
        att_euler_yxy_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxy_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_yxy_to_quat (3)->(4), float */
static inline int chk_euler_yxy_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxy_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_to_quat(code, which, tol);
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
static int one_euler_yxy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yxy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yxy (4)->(3), double */
static inline int chk_quat_to_euler_yxy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_yxy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxy(code, which, tol);
            return;
        }
        att_quat_to_euler_yxy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_yxy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yxy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxy_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_yxy (4)->(3), float */
static inline int chk_quat_to_euler_yxy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_yxy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yxy(code, which, tol);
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
static int one_quat_to_euler_yxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yxy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yxy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yxy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yxy (3,3)->(3), double */
static inline int chk_dcm_to_euler_yxy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yxy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxy(code, which, tol);
            return;
        }
        att_dcm_to_euler_yxy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_yxy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yxy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxy_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_yxy (3,3)->(3), float */
static inline int chk_dcm_to_euler_yxy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_yxy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yxy(code, which, tol);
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
static int one_dcm_to_euler_yxy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yxy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yxy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_dcm (3)->(3,3), double */
static inline int chk_euler_yzy_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yzy_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_dcm(code, which, tol);
            return;
        }
        att_euler_yzy_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzy_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_yzy_to_dcm (3)->(3,3), float */
static inline int chk_euler_yzy_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzy_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_dcm(code, which, tol);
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
static int one_euler_yzy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_yzy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_to_quat (3)->(4), double */
static inline int chk_euler_yzy_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_yzy_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_quat(code, which, tol);
            return;
        }
        att_euler_yzy_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzy_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_yzy_to_quat (3)->(4), float */
static inline int chk_euler_yzy_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzy_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_to_quat(code, which, tol);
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
static int one_euler_yzy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_yzy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_yzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_yzy (4)->(3), double */
static inline int chk_quat_to_euler_yzy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_yzy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzy(code, which, tol);
            return;
        }
        att_quat_to_euler_yzy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_yzy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yzy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzy_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_yzy (4)->(3), float */
static inline int chk_quat_to_euler_yzy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_yzy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_yzy(code, which, tol);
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
static int one_quat_to_euler_yzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_yzy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_yzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_yzy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_yzy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_yzy (3,3)->(3), double */
static inline int chk_dcm_to_euler_yzy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_yzy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzy(code, which, tol);
            return;
        }
        att_dcm_to_euler_yzy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_yzy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yzy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzy_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_yzy (3,3)->(3), float */
static inline int chk_dcm_to_euler_yzy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_yzy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_yzy(code, which, tol);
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
static int one_dcm_to_euler_yzy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_yzy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_yzy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_dcm (3)->(3,3), double */
static inline int chk_euler_zxz_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zxz_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_dcm(code, which, tol);
            return;
        }
        att_euler_zxz_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxz_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_zxz_to_dcm (3)->(3,3), float */
static inline int chk_euler_zxz_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxz_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_dcm(code, which, tol);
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
static int one_euler_zxz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zxz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_to_quat (3)->(4), double */
static inline int chk_euler_zxz_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zxz_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_quat(code, which, tol);
            return;
        }
        att_euler_zxz_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxz_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_zxz_to_quat (3)->(4), float */
static inline int chk_euler_zxz_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxz_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_to_quat(code, which, tol);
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
static int one_euler_zxz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zxz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zxz (4)->(3), double */
static inline int chk_quat_to_euler_zxz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_zxz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxz(code, which, tol);
            return;
        }
        att_quat_to_euler_zxz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_zxz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zxz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxz_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_zxz (4)->(3), float */
static inline int chk_quat_to_euler_zxz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_zxz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zxz(code, which, tol);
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
static int one_quat_to_euler_zxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zxz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zxz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zxz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zxz (3,3)->(3), double */
static inline int chk_dcm_to_euler_zxz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zxz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxz(code, which, tol);
            return;
        }
        att_dcm_to_euler_zxz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_zxz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zxz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxz_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_zxz (3,3)->(3), float */
static inline int chk_dcm_to_euler_zxz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_zxz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zxz(code, which, tol);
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
static int one_dcm_to_euler_zxz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zxz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zxz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_dcm (3)->(3,3), double */
static inline int chk_euler_zyz_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zyz_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_dcm(code, which, tol);
            return;
        }
        att_euler_zyz_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyz_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* euler_zyz_to_dcm (3)->(3,3), float */
static inline int chk_euler_zyz_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyz_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_dcm(code, which, tol);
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
static int one_euler_zyz_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", };
    att_raise("euler_zyz_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_to_quat (3)->(4), double */
static inline int chk_euler_zyz_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_euler_zyz_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_quat(code, which, tol);
            return;
        }
        att_euler_zyz_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyz_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* euler_zyz_to_quat (3)->(4), float */
static inline int chk_euler_zyz_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyz_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_to_quat(code, which, tol);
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
static int one_euler_zyz_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_euler_zyz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_euler_zyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_euler_zyz (4)->(3), double */
static inline int chk_quat_to_euler_zyz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_euler_zyz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyz(code, which, tol);
            return;
        }
        att_quat_to_euler_zyz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_euler_zyz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zyz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyz_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_euler_zyz (4)->(3), float */
static inline int chk_quat_to_euler_zyz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_euler_zyz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_euler_zyz(code, which, tol);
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
static int one_quat_to_euler_zyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_euler_zyz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_euler_zyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_euler_zyz(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_euler_zyz", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_euler_zyz (3,3)->(3), double */
static inline int chk_dcm_to_euler_zyz_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_euler_zyz_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyz(code, which, tol);
            return;
        }
        att_dcm_to_euler_zyz_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_euler_zyz_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zyz_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyz_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_euler_zyz (3,3)->(3), float */
static inline int chk_dcm_to_euler_zyz_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_euler_zyz_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_euler_zyz(code, which, tol);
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
static int one_dcm_to_euler_zyz_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_euler_zyz_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_euler_zyz_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_dcm (3)->(3,3), double */
static inline int chk_rpy_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_rpy_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_dcm(code, which, tol);
            return;
        }
        att_rpy_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rpy_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* rpy_to_dcm (3)->(3,3), float */
static inline int chk_rpy_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rpy_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_dcm(code, which, tol);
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
static int one_rpy_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_rpy_to_quat(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", };
    att_raise("rpy_to_quat", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_to_quat (3)->(4), double */
static inline int chk_rpy_to_quat_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_rpy_to_quat_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_quat(code, which, tol);
            return;
        }
        att_rpy_to_quat_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        ATT_ST(double, p1 + 3*s3, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rpy_to_quat_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_to_quat_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_quat_f64(x[0], y);
    return ATT_OK;
}

/* rpy_to_quat (3)->(4), float */
static inline int chk_rpy_to_quat_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rpy_to_quat_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_to_quat(code, which, tol);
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
static int one_rpy_to_quat_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_to_quat_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_to_quat_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_to_rpy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", };
    att_raise("quat_to_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_to_rpy (4)->(3), double */
static inline int chk_quat_to_rpy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        x0[3] = ATT_LD(double, p0 + 3*s2);
        code = chk_quat_to_rpy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rpy(code, which, tol);
            return;
        }
        att_quat_to_rpy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s3, y0[1]);
        ATT_ST(double, p1 + 2*s3, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_to_rpy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_rpy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rpy_f64(x[0], y);
    return ATT_OK;
}

/* quat_to_rpy (4)->(3), float */
static inline int chk_quat_to_rpy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 4)) { *which = 0; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_to_rpy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_to_rpy(code, which, tol);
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
static int one_quat_to_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_to_rpy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_to_rpy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_rpy(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_rpy", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_rpy (3,3)->(3), double */
static inline int chk_dcm_to_rpy_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_rpy_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rpy(code, which, tol);
            return;
        }
        att_dcm_to_rpy_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_rpy_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_rpy_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rpy_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_rpy (3,3)->(3), float */
static inline int chk_dcm_to_rpy_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_rpy_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_rpy(code, which, tol);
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
static int one_dcm_to_rpy_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_rpy_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_rpy_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_att_to_dcm(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", };
    att_raise("att_to_dcm", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_to_dcm (3)->(3,3), double */
static inline int chk_att_to_dcm_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_att_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_att_to_dcm_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_att_to_dcm(code, which, tol);
            return;
        }
        att_att_to_dcm_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_att_to_dcm_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_att_to_dcm_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_att_to_dcm_f64(x[0], y);
    return ATT_OK;
}

/* att_to_dcm (3)->(3,3), float */
static inline int chk_att_to_dcm_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_att_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_att_to_dcm_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_att_to_dcm(code, which, tol);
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
static int one_att_to_dcm_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_att_to_dcm_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_att_to_dcm_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_dcm_to_att(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", };
    att_raise("dcm_to_att", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_to_att (3,3)->(3), double */
static inline int chk_dcm_to_att_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_att_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_dcm_to_att_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_att(code, which, tol);
            return;
        }
        att_dcm_to_att_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_to_att_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_att_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_att_f64(x[0], y);
    return ATT_OK;
}

/* dcm_to_att (3,3)->(3), float */
static inline int chk_dcm_to_att_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_to_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_to_att_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_to_att(code, which, tol);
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
static int one_dcm_to_att_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_to_att_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_to_att_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_derivative(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", };
    att_raise("quat_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_derivative (4),(3)->(4), double */
static inline int chk_quat_derivative_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_quat_derivative_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_derivative(code, which, tol);
            return;
        }
        att_quat_derivative_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        ATT_ST(double, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_derivative_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_derivative_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_derivative_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_derivative (4),(3)->(4), float */
static inline int chk_quat_derivative_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_derivative_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_derivative(code, which, tol);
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
static int one_quat_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_derivative_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_derivative(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", };
    att_raise("dcm_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_derivative (3,3),(3)->(3,3), double */
static inline int chk_dcm_derivative_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[9];
        double x1[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + s3);
        x0[4] = ATT_LD(double, p0 + s3 + s4);
        x0[5] = ATT_LD(double, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(double, p0 + 2*s3);
        x0[7] = ATT_LD(double, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(double, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s5);
        x1[2] = ATT_LD(double, p1 + 2*s5);
        code = chk_dcm_derivative_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_derivative(code, which, tol);
            return;
        }
        att_dcm_derivative_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s7, y0[1]);
        ATT_ST(double, p2 + 2*s7, y0[2]);
        ATT_ST(double, p2 + s6, y0[3]);
        ATT_ST(double, p2 + s6 + s7, y0[4]);
        ATT_ST(double, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(double, p2 + 2*s6, y0[6]);
        ATT_ST(double, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(double, p2 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_derivative_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_derivative_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_derivative_f64(x[0], x[1], y);
    return ATT_OK;
}

/* dcm_derivative (3,3),(3)->(3,3), float */
static inline int chk_dcm_derivative_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_derivative_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_derivative(code, which, tol);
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
static int one_dcm_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_derivative_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_integrate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "omega", "dt", };
    att_raise("quat_integrate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_integrate (4),(3),()->(4), double */
static inline int chk_quat_integrate_f64(double *x0, double *x1, double *x2, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f64(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_integrate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[3];
        double x2[1];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + 3*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s5);
        x1[2] = ATT_LD(double, p1 + 2*s5);
        x2[0] = ATT_LD(double, p2);
        code = chk_quat_integrate_f64(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate(code, which, tol);
            return;
        }
        att_quat_integrate_f64(x0, x1, *x2, y0);
        ATT_ST(double, p3, y0[0]);
        ATT_ST(double, p3 + s6, y0[1]);
        ATT_ST(double, p3 + 2*s6, y0[2]);
        ATT_ST(double, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_integrate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_integrate_f64(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_f64(x[0], x[1], *x[2], y);
    return ATT_OK;
}

/* quat_integrate (4),(3),()->(4), float */
static inline int chk_quat_integrate_f32(float *x0, float *x1, float *x2, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_integrate_f32(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_integrate(code, which, tol);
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
static int one_quat_integrate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_integrate_f32(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_integrate_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_dcm_integrate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "omega", "dt", };
    att_raise("dcm_integrate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_integrate (3,3),(3),()->(3,3), double */
static inline int chk_dcm_integrate_f64(double *x0, double *x1, double *x2, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f64(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_integrate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[9];
        double x1[3];
        double x2[1];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s5);
        x0[2] = ATT_LD(double, p0 + 2*s5);
        x0[3] = ATT_LD(double, p0 + s4);
        x0[4] = ATT_LD(double, p0 + s4 + s5);
        x0[5] = ATT_LD(double, p0 + s4 + 2*s5);
        x0[6] = ATT_LD(double, p0 + 2*s4);
        x0[7] = ATT_LD(double, p0 + 2*s4 + s5);
        x0[8] = ATT_LD(double, p0 + 2*s4 + 2*s5);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s6);
        x1[2] = ATT_LD(double, p1 + 2*s6);
        x2[0] = ATT_LD(double, p2);
        code = chk_dcm_integrate_f64(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate(code, which, tol);
            return;
        }
        att_dcm_integrate_f64(x0, x1, *x2, y0);
        ATT_ST(double, p3, y0[0]);
        ATT_ST(double, p3 + s8, y0[1]);
        ATT_ST(double, p3 + 2*s8, y0[2]);
        ATT_ST(double, p3 + s7, y0[3]);
        ATT_ST(double, p3 + s7 + s8, y0[4]);
        ATT_ST(double, p3 + s7 + 2*s8, y0[5]);
        ATT_ST(double, p3 + 2*s7, y0[6]);
        ATT_ST(double, p3 + 2*s7 + s8, y0[7]);
        ATT_ST(double, p3 + 2*s7 + 2*s8, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_integrate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_integrate_f64(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_f64(x[0], x[1], *x[2], y);
    return ATT_OK;
}

/* dcm_integrate (3,3),(3),()->(3,3), float */
static inline int chk_dcm_integrate_f32(float *x0, float *x1, float *x2, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_integrate_f32(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_integrate(code, which, tol);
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
static int one_dcm_integrate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_integrate_f32(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_integrate_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_euler_xyz_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyz_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_xyz_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_xyz_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_xyz_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyz_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_xyz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xyz_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyz_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyz_rates_to_omega(code, which, tol);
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
static int one_euler_xyz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyz_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyz_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyz_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_xyz_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xyz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_xyz_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyz_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_xyz_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_xyz_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xyz_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyz_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_xyz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xyz_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_xyz_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyz_rates(code, which, tol);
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
static int one_omega_to_euler_xyz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xyz_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzy_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzy_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_xzy_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_xzy_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_xzy_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzy_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_xzy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xzy_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzy_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzy_rates_to_omega(code, which, tol);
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
static int one_euler_xzy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzy_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzy_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzy_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_xzy_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xzy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_xzy_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzy_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_xzy_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_xzy_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xzy_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzy_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_xzy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xzy_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_xzy_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzy_rates(code, which, tol);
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
static int one_omega_to_euler_xzy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xzy_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxz_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxz_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_yxz_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_yxz_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_yxz_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxz_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_yxz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yxz_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxz_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxz_rates_to_omega(code, which, tol);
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
static int one_euler_yxz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxz_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxz_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxz_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_yxz_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yxz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_yxz_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxz_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_yxz_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_yxz_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yxz_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxz_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_yxz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yxz_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_yxz_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxz_rates(code, which, tol);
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
static int one_omega_to_euler_yxz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yxz_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzx_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzx_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_yzx_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_yzx_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_yzx_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzx_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_yzx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yzx_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzx_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzx_rates_to_omega(code, which, tol);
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
static int one_euler_yzx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzx_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzx_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzx_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_yzx_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yzx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_yzx_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzx_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_yzx_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_yzx_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yzx_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzx_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_yzx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yzx_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_yzx_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzx_rates(code, which, tol);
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
static int one_omega_to_euler_yzx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yzx_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxy_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxy_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_zxy_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_zxy_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_zxy_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxy_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_zxy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zxy_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxy_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxy_rates_to_omega(code, which, tol);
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
static int one_euler_zxy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxy_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxy_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxy_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_zxy_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zxy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_zxy_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxy_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_zxy_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_zxy_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zxy_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxy_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_zxy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zxy_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_zxy_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxy_rates(code, which, tol);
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
static int one_omega_to_euler_zxy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zxy_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyx_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyx_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_zyx_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_zyx_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_zyx_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyx_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_zyx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zyx_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyx_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyx_rates_to_omega(code, which, tol);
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
static int one_euler_zyx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyx_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyx_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyx_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_zyx_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zyx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_zyx_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyx_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_zyx_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_zyx_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zyx_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyx_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_zyx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zyx_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_zyx_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyx_rates(code, which, tol);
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
static int one_omega_to_euler_zyx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zyx_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xyx_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xyx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xyx_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_xyx_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_xyx_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_xyx_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xyx_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_xyx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xyx_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xyx_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xyx_rates_to_omega(code, which, tol);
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
static int one_euler_xyx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xyx_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xyx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xyx_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xyx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xyx_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_xyx_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xyx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_xyx_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyx_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_xyx_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_xyx_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xyx_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyx_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_xyx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xyx_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_xyx_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xyx_rates(code, which, tol);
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
static int one_omega_to_euler_xyx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xyx_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xyx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_xzx_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_xzx_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_xzx_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_xzx_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_xzx_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_xzx_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_xzx_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_xzx_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_xzx_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_xzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_xzx_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_xzx_rates_to_omega(code, which, tol);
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
static int one_euler_xzx_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_xzx_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_xzx_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_xzx_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_xzx_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_xzx_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_xzx_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xzx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_xzx_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzx_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_xzx_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_xzx_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xzx_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzx_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_xzx_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_xzx_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_xzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_xzx_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_xzx_rates(code, which, tol);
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
static int one_omega_to_euler_xzx_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_xzx_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_xzx_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yxy_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yxy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yxy_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_yxy_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_yxy_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_yxy_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yxy_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_yxy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yxy_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yxy_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yxy_rates_to_omega(code, which, tol);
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
static int one_euler_yxy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yxy_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yxy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yxy_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yxy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yxy_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_yxy_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yxy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_yxy_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxy_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_yxy_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_yxy_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yxy_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxy_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_yxy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yxy_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_yxy_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yxy_rates(code, which, tol);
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
static int one_omega_to_euler_yxy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yxy_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yxy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_yzy_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_yzy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_yzy_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_yzy_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_yzy_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_yzy_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_yzy_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_yzy_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_yzy_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_yzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_yzy_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_yzy_rates_to_omega(code, which, tol);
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
static int one_euler_yzy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_yzy_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_yzy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_yzy_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_yzy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_yzy_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_yzy_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yzy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_yzy_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzy_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_yzy_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_yzy_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yzy_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzy_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_yzy_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_yzy_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_yzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_yzy_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_yzy_rates(code, which, tol);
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
static int one_omega_to_euler_yzy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_yzy_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_yzy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zxz_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zxz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zxz_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_zxz_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_zxz_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_zxz_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zxz_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_zxz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zxz_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zxz_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zxz_rates_to_omega(code, which, tol);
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
static int one_euler_zxz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zxz_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zxz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zxz_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zxz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zxz_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_zxz_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zxz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_zxz_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxz_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_zxz_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_zxz_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zxz_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxz_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_zxz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zxz_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_zxz_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zxz_rates(code, which, tol);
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
static int one_omega_to_euler_zxz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zxz_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zxz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_euler_zyz_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "rates", };
    att_raise("euler_zyz_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* euler_zyz_rates_to_omega (3),(3)->(3), double */
static inline int chk_euler_zyz_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_euler_zyz_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_rates_to_omega(code, which, tol);
            return;
        }
        att_euler_zyz_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_euler_zyz_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* euler_zyz_rates_to_omega (3),(3)->(3), float */
static inline int chk_euler_zyz_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_euler_zyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_euler_zyz_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_euler_zyz_rates_to_omega(code, which, tol);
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
static int one_euler_zyz_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_euler_zyz_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_euler_zyz_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_euler_zyz_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "angles", "omega", };
    att_raise("omega_to_euler_zyz_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_euler_zyz_rates (3),(3)->(3), double */
static inline int chk_omega_to_euler_zyz_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zyz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_euler_zyz_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyz_rates(code, which, tol);
            return;
        }
        att_omega_to_euler_zyz_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_euler_zyz_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zyz_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyz_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_euler_zyz_rates (3),(3)->(3), float */
static inline int chk_omega_to_euler_zyz_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_euler_zyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_euler_zyz_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_euler_zyz_rates(code, which, tol);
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
static int one_omega_to_euler_zyz_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_euler_zyz_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_euler_zyz_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rpy_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "rpy_rates", };
    att_raise("rpy_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rpy_rates_to_omega (3),(3)->(3), double */
static inline int chk_rpy_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_rpy_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_rates_to_omega(code, which, tol);
            return;
        }
        att_rpy_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rpy_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* rpy_rates_to_omega (3),(3)->(3), float */
static inline int chk_rpy_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rpy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rpy_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_rpy_rates_to_omega(code, which, tol);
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
static int one_rpy_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rpy_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_rpy_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_rpy_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "rpy", "omega", };
    att_raise("omega_to_rpy_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_rpy_rates (3),(3)->(3), double */
static inline int chk_omega_to_rpy_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_rpy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_rpy_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_rpy_rates(code, which, tol);
            return;
        }
        att_omega_to_rpy_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_rpy_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_rpy_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_rpy_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_rpy_rates (3),(3)->(3), float */
static inline int chk_omega_to_rpy_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_rpy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_rpy_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_rpy_rates(code, which, tol);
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
static int one_omega_to_rpy_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_rpy_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_rpy_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_att_rates_to_omega(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "att_rates", };
    att_raise("att_rates_to_omega", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* att_rates_to_omega (3),(3)->(3), double */
static inline int chk_att_rates_to_omega_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_att_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_att_rates_to_omega_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_att_rates_to_omega(code, which, tol);
            return;
        }
        att_att_rates_to_omega_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_att_rates_to_omega_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_att_rates_to_omega_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_att_rates_to_omega_f64(x[0], x[1], y);
    return ATT_OK;
}

/* att_rates_to_omega (3),(3)->(3), float */
static inline int chk_att_rates_to_omega_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_att_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_att_rates_to_omega_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_att_rates_to_omega(code, which, tol);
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
static int one_att_rates_to_omega_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_att_rates_to_omega_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_att_rates_to_omega_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_omega_to_att_rates(int code, int which, att_tols tol)
{
    static const char *const names[] = { "att", "omega", };
    att_raise("omega_to_att_rates", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* omega_to_att_rates (3),(3)->(3), double */
static inline int chk_omega_to_att_rates_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_att_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_omega_to_att_rates_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_att_rates(code, which, tol);
            return;
        }
        att_omega_to_att_rates_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_omega_to_att_rates_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_att_rates_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_att_rates_f64(x[0], x[1], y);
    return ATT_OK;
}

/* omega_to_att_rates (3),(3)->(3), float */
static inline int chk_omega_to_att_rates_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_omega_to_att_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_omega_to_att_rates_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_omega_to_att_rates(code, which, tol);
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
static int one_omega_to_att_rates_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_omega_to_att_rates_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_omega_to_att_rates_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_rotvec_derivative(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", "omega", };
    att_raise("rotvec_derivative", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* rotvec_derivative (3),(3)->(3), double */
static inline int chk_rotvec_derivative_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_rotvec_derivative_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_derivative(code, which, tol);
            return;
        }
        att_rotvec_derivative_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_rotvec_derivative_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_derivative_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_derivative_f64(x[0], x[1], y);
    return ATT_OK;
}

/* rotvec_derivative (3),(3)->(3), float */
static inline int chk_rotvec_derivative_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_rotvec_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_rotvec_derivative_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_rotvec_derivative(code, which, tol);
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
static int one_rotvec_derivative_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_rotvec_derivative_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_rotvec_derivative_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n1(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n1 (1,3)->(3), double */
static inline int chk_coning_rotvec_n1_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        code = chk_coning_rotvec_n1_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n1(code, which, tol);
            return;
        }
        att_coning_rotvec_n1_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n1_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n1_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n1_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n1 (1,3)->(3), float */
static inline int chk_coning_rotvec_n1_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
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
        code = chk_coning_rotvec_n1_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n1(code, which, tol);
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
static int one_coning_rotvec_n1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n1_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n1_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n2(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n2", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n2 (2,3)->(3), double */
static inline int chk_coning_rotvec_n2_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 6)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n2_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[6];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        code = chk_coning_rotvec_n2_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n2(code, which, tol);
            return;
        }
        att_coning_rotvec_n2_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n2_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n2_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n2_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n2 (2,3)->(3), float */
static inline int chk_coning_rotvec_n2_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 6)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n2_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_coning_rotvec_n2_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n2(code, which, tol);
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
static int one_coning_rotvec_n2_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n2_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n2_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n3(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n3", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n3 (3,3)->(3), double */
static inline int chk_coning_rotvec_n3_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n3_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        code = chk_coning_rotvec_n3_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n3(code, which, tol);
            return;
        }
        att_coning_rotvec_n3_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n3_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n3_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n3_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n3 (3,3)->(3), float */
static inline int chk_coning_rotvec_n3_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n3_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_coning_rotvec_n3_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n3(code, which, tol);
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
static int one_coning_rotvec_n3_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n3_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n3_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n4(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n4", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n4 (4,3)->(3), double */
static inline int chk_coning_rotvec_n4_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 12)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n4_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[12];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(double, p0 + 3*s2);
        x0[10] = ATT_LD(double, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(double, p0 + 3*s2 + 2*s3);
        code = chk_coning_rotvec_n4_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n4(code, which, tol);
            return;
        }
        att_coning_rotvec_n4_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n4_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n4_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n4_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n4 (4,3)->(3), float */
static inline int chk_coning_rotvec_n4_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 12)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n4_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_coning_rotvec_n4_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n4(code, which, tol);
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
static int one_coning_rotvec_n4_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n4_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n4_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n5(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n5", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n5 (5,3)->(3), double */
static inline int chk_coning_rotvec_n5_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 15)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n5_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[15];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(double, p0 + 3*s2);
        x0[10] = ATT_LD(double, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(double, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(double, p0 + 4*s2);
        x0[13] = ATT_LD(double, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(double, p0 + 4*s2 + 2*s3);
        code = chk_coning_rotvec_n5_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n5(code, which, tol);
            return;
        }
        att_coning_rotvec_n5_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n5_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n5_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n5_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n5 (5,3)->(3), float */
static inline int chk_coning_rotvec_n5_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 15)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n5_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_coning_rotvec_n5_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n5(code, which, tol);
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
static int one_coning_rotvec_n5_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n5_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n5_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_coning_rotvec_n6(int code, int which, att_tols tol)
{
    static const char *const names[] = { "dtheta", };
    att_raise("coning_rotvec_n6", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* coning_rotvec_n6 (6,3)->(3), double */
static inline int chk_coning_rotvec_n6_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 18)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n6_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[18];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + s2);
        x0[4] = ATT_LD(double, p0 + s2 + s3);
        x0[5] = ATT_LD(double, p0 + s2 + 2*s3);
        x0[6] = ATT_LD(double, p0 + 2*s2);
        x0[7] = ATT_LD(double, p0 + 2*s2 + s3);
        x0[8] = ATT_LD(double, p0 + 2*s2 + 2*s3);
        x0[9] = ATT_LD(double, p0 + 3*s2);
        x0[10] = ATT_LD(double, p0 + 3*s2 + s3);
        x0[11] = ATT_LD(double, p0 + 3*s2 + 2*s3);
        x0[12] = ATT_LD(double, p0 + 4*s2);
        x0[13] = ATT_LD(double, p0 + 4*s2 + s3);
        x0[14] = ATT_LD(double, p0 + 4*s2 + 2*s3);
        x0[15] = ATT_LD(double, p0 + 5*s2);
        x0[16] = ATT_LD(double, p0 + 5*s2 + s3);
        x0[17] = ATT_LD(double, p0 + 5*s2 + 2*s3);
        code = chk_coning_rotvec_n6_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n6(code, which, tol);
            return;
        }
        att_coning_rotvec_n6_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_coning_rotvec_n6_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n6_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n6_f64(x[0], y);
    return ATT_OK;
}

/* coning_rotvec_n6 (6,3)->(3), float */
static inline int chk_coning_rotvec_n6_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 18)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_coning_rotvec_n6_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_coning_rotvec_n6_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_coning_rotvec_n6(code, which, tol);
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
static int one_coning_rotvec_n6_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_coning_rotvec_n6_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_coning_rotvec_n6_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian (3)->(3,3), double */
static inline int chk_so3_right_jacobian_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_right_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_so3_right_jacobian_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian(code, which, tol);
            return;
        }
        att_so3_right_jacobian_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_so3_right_jacobian_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_right_jacobian_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_f64(x[0], y);
    return ATT_OK;
}

/* so3_right_jacobian (3)->(3,3), float */
static inline int chk_so3_right_jacobian_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_right_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_so3_right_jacobian_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian(code, which, tol);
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
static int one_so3_right_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_right_jacobian_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian (3)->(3,3), double */
static inline int chk_so3_left_jacobian_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_left_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_so3_left_jacobian_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian(code, which, tol);
            return;
        }
        att_so3_left_jacobian_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_so3_left_jacobian_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_left_jacobian_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_f64(x[0], y);
    return ATT_OK;
}

/* so3_left_jacobian (3)->(3,3), float */
static inline int chk_so3_left_jacobian_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_left_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_so3_left_jacobian_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian(code, which, tol);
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
static int one_so3_left_jacobian_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_left_jacobian_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_right_jacobian_inv(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_right_jacobian_inv", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_right_jacobian_inv (3)->(3,3), double */
static inline int chk_so3_right_jacobian_inv_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_right_jacobian_inv_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_so3_right_jacobian_inv_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_inv(code, which, tol);
            return;
        }
        att_so3_right_jacobian_inv_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_so3_right_jacobian_inv_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_right_jacobian_inv_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_inv_f64(x[0], y);
    return ATT_OK;
}

/* so3_right_jacobian_inv (3)->(3,3), float */
static inline int chk_so3_right_jacobian_inv_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_right_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_so3_right_jacobian_inv_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_right_jacobian_inv(code, which, tol);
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
static int one_so3_right_jacobian_inv_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_right_jacobian_inv_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_right_jacobian_inv_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_so3_left_jacobian_inv(int code, int which, att_tols tol)
{
    static const char *const names[] = { "phi", };
    att_raise("so3_left_jacobian_inv", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* so3_left_jacobian_inv (3)->(3,3), double */
static inline int chk_so3_left_jacobian_inv_f64(double *x0, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_left_jacobian_inv_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s2 = steps[2];
    char *p1 = args[1];
    const npy_intp s3 = steps[3];
    const npy_intp s4 = steps[4];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s2);
        x0[2] = ATT_LD(double, p0 + 2*s2);
        code = chk_so3_left_jacobian_inv_f64(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_inv(code, which, tol);
            return;
        }
        att_so3_left_jacobian_inv_f64(x0, y0);
        ATT_ST(double, p1, y0[0]);
        ATT_ST(double, p1 + s4, y0[1]);
        ATT_ST(double, p1 + 2*s4, y0[2]);
        ATT_ST(double, p1 + s3, y0[3]);
        ATT_ST(double, p1 + s3 + s4, y0[4]);
        ATT_ST(double, p1 + s3 + 2*s4, y0[5]);
        ATT_ST(double, p1 + 2*s3, y0[6]);
        ATT_ST(double, p1 + 2*s3 + s4, y0[7]);
        ATT_ST(double, p1 + 2*s3 + 2*s4, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_so3_left_jacobian_inv_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_left_jacobian_inv_f64(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_inv_f64(x[0], y);
    return ATT_OK;
}

/* so3_left_jacobian_inv (3)->(3,3), float */
static inline int chk_so3_left_jacobian_inv_f32(float *x0, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_so3_left_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_so3_left_jacobian_inv_f32(x0, tol, &which);
        if (code != ATT_OK) {
            att_fail_so3_left_jacobian_inv(code, which, tol);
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
static int one_so3_left_jacobian_inv_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_so3_left_jacobian_inv_f32(x[0], tol, &which);
    if (code != ATT_OK) return code;
    att_so3_left_jacobian_inv_f32(x[0], y);
    return ATT_OK;
}

static void att_fail_quat_boxplus(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "dtheta", };
    att_raise("quat_boxplus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxplus (4),(3)->(4), double */
static inline int chk_quat_boxplus_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxplus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_quat_boxplus_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxplus(code, which, tol);
            return;
        }
        att_quat_boxplus_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        ATT_ST(double, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_boxplus_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxplus_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxplus_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_boxplus (4),(3)->(4), float */
static inline int chk_quat_boxplus_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_boxplus_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxplus(code, which, tol);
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
static int one_quat_boxplus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxplus_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxplus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus (4),(4)->(3), double */
static inline int chk_quat_boxminus_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f64(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[4];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        x1[3] = ATT_LD(double, p1 + 3*s4);
        code = chk_quat_boxminus_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus(code, which, tol);
            return;
        }
        att_quat_boxminus_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_boxminus_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_boxminus (4),(4)->(3), float */
static inline int chk_quat_boxminus_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_boxminus_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus(code, which, tol);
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
static int one_quat_boxminus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxplus(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R", "dtheta", };
    att_raise("dcm_boxplus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxplus (3,3),(3)->(3,3), double */
static inline int chk_dcm_boxplus_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_boxplus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[9];
        double x1[3];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + s3);
        x0[4] = ATT_LD(double, p0 + s3 + s4);
        x0[5] = ATT_LD(double, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(double, p0 + 2*s3);
        x0[7] = ATT_LD(double, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(double, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s5);
        x1[2] = ATT_LD(double, p1 + 2*s5);
        code = chk_dcm_boxplus_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxplus(code, which, tol);
            return;
        }
        att_dcm_boxplus_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s7, y0[1]);
        ATT_ST(double, p2 + 2*s7, y0[2]);
        ATT_ST(double, p2 + s6, y0[3]);
        ATT_ST(double, p2 + s6 + s7, y0[4]);
        ATT_ST(double, p2 + s6 + 2*s7, y0[5]);
        ATT_ST(double, p2 + 2*s6, y0[6]);
        ATT_ST(double, p2 + 2*s6 + s7, y0[7]);
        ATT_ST(double, p2 + 2*s6 + 2*s7, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_boxplus_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_boxplus_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxplus_f64(x[0], x[1], y);
    return ATT_OK;
}

/* dcm_boxplus (3,3),(3)->(3,3), float */
static inline int chk_dcm_boxplus_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_boxplus_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxplus(code, which, tol);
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
static int one_dcm_boxplus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_boxplus_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxplus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_boxminus(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R1", "R0", };
    att_raise("dcm_boxminus", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_boxminus (3,3),(3,3)->(3), double */
static inline int chk_dcm_boxminus_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f64(x1, tol.rotation)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_boxminus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[9];
        double x1[9];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + s3);
        x0[4] = ATT_LD(double, p0 + s3 + s4);
        x0[5] = ATT_LD(double, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(double, p0 + 2*s3);
        x0[7] = ATT_LD(double, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(double, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s6);
        x1[2] = ATT_LD(double, p1 + 2*s6);
        x1[3] = ATT_LD(double, p1 + s5);
        x1[4] = ATT_LD(double, p1 + s5 + s6);
        x1[5] = ATT_LD(double, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(double, p1 + 2*s5);
        x1[7] = ATT_LD(double, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(double, p1 + 2*s5 + 2*s6);
        code = chk_dcm_boxminus_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxminus(code, which, tol);
            return;
        }
        att_dcm_boxminus_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s7, y0[1]);
        ATT_ST(double, p2 + 2*s7, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_boxminus_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_boxminus_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxminus_f64(x[0], x[1], y);
    return ATT_OK;
}

/* dcm_boxminus (3,3),(3,3)->(3), float */
static inline int chk_dcm_boxminus_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, tol.rotation)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_boxminus_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_boxminus(code, which, tol);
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
static int one_dcm_boxminus_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_boxminus_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_boxminus_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus_jacobian_q1(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus_jacobian_q1", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus_jacobian_q1 (4),(4)->(3,3), double */
static inline int chk_quat_boxminus_jacobian_q1_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f64(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_jacobian_q1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[4];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        x1[3] = ATT_LD(double, p1 + 3*s4);
        code = chk_quat_boxminus_jacobian_q1_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q1(code, which, tol);
            return;
        }
        att_quat_boxminus_jacobian_q1_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s6, y0[1]);
        ATT_ST(double, p2 + 2*s6, y0[2]);
        ATT_ST(double, p2 + s5, y0[3]);
        ATT_ST(double, p2 + s5 + s6, y0[4]);
        ATT_ST(double, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(double, p2 + 2*s5, y0[6]);
        ATT_ST(double, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(double, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_boxminus_jacobian_q1_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_jacobian_q1_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q1_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_boxminus_jacobian_q1 (4),(4)->(3,3), float */
static inline int chk_quat_boxminus_jacobian_q1_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_boxminus_jacobian_q1_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q1(code, which, tol);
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
static int one_quat_boxminus_jacobian_q1_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_jacobian_q1_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q1_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_boxminus_jacobian_q0(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q1", "q0", };
    att_raise("quat_boxminus_jacobian_q0", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_boxminus_jacobian_q0 (4),(4)->(3,3), double */
static inline int chk_quat_boxminus_jacobian_q0_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f64(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_jacobian_q0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[4];
        double y0[9];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        x1[3] = ATT_LD(double, p1 + 3*s4);
        code = chk_quat_boxminus_jacobian_q0_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q0(code, which, tol);
            return;
        }
        att_quat_boxminus_jacobian_q0_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s6, y0[1]);
        ATT_ST(double, p2 + 2*s6, y0[2]);
        ATT_ST(double, p2 + s5, y0[3]);
        ATT_ST(double, p2 + s5 + s6, y0[4]);
        ATT_ST(double, p2 + s5 + 2*s6, y0[5]);
        ATT_ST(double, p2 + 2*s5, y0[6]);
        ATT_ST(double, p2 + 2*s5 + s6, y0[7]);
        ATT_ST(double, p2 + 2*s5 + 2*s6, y0[8]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_boxminus_jacobian_q0_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_jacobian_q0_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q0_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_boxminus_jacobian_q0 (4),(4)->(3,3), float */
static inline int chk_quat_boxminus_jacobian_q0_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_boxminus_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_boxminus_jacobian_q0_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_boxminus_jacobian_q0(code, which, tol);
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
static int one_quat_boxminus_jacobian_q0_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_boxminus_jacobian_q0_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_boxminus_jacobian_q0_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_inverse_rotate(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q", "v", };
    att_raise("quat_inverse_rotate", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_inverse_rotate (4),(3)->(3), double */
static inline int chk_quat_inverse_rotate_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_inverse_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[3];
        double y0[3];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_quat_inverse_rotate_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate(code, which, tol);
            return;
        }
        att_quat_inverse_rotate_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_inverse_rotate_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_inverse_rotate_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_inverse_rotate (4),(3)->(3), float */
static inline int chk_quat_inverse_rotate_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_inverse_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_inverse_rotate_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_inverse_rotate(code, which, tol);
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
static int one_quat_inverse_rotate_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_inverse_rotate_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_inverse_rotate_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_angle(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", };
    att_raise("quat_angle", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_angle (4),(4)->(), double */
static inline int chk_quat_angle_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f64(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f64(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_angle_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
    char *p0 = args[0];
    const npy_intp s3 = steps[3];
    char *p1 = args[1];
    const npy_intp s4 = steps[4];
    char *p2 = args[2];
    npy_intp i;
    (void)data;
    for (i = 0; i < n; i++) {
        int which = 0, code;
        double x0[4];
        double x1[4];
        double y0[1];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x0[3] = ATT_LD(double, p0 + 3*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        x1[3] = ATT_LD(double, p1 + 3*s4);
        code = chk_quat_angle_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_angle(code, which, tol);
            return;
        }
        att_quat_angle_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_angle_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_angle_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_angle_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_angle (4),(4)->(), float */
static inline int chk_quat_angle_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (att_unit_f32(x0, 4, tol.unit)) { *which = 0; return ATT_NOT_UNIT; }
    if (att_unit_f32(x1, 4, tol.unit)) { *which = 1; return ATT_NOT_UNIT; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_angle_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_angle(code, which, tol);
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
static int one_quat_angle_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_angle_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_angle_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_dcm_angle(int code, int which, att_tols tol)
{
    static const char *const names[] = { "R0", "R1", };
    att_raise("dcm_angle", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* dcm_angle (3,3),(3,3)->(), double */
static inline int chk_dcm_angle_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f64(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f64(x1, tol.rotation)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_angle_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[9];
        double x1[9];
        double y0[1];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + s3);
        x0[4] = ATT_LD(double, p0 + s3 + s4);
        x0[5] = ATT_LD(double, p0 + s3 + 2*s4);
        x0[6] = ATT_LD(double, p0 + 2*s3);
        x0[7] = ATT_LD(double, p0 + 2*s3 + s4);
        x0[8] = ATT_LD(double, p0 + 2*s3 + 2*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s6);
        x1[2] = ATT_LD(double, p1 + 2*s6);
        x1[3] = ATT_LD(double, p1 + s5);
        x1[4] = ATT_LD(double, p1 + s5 + s6);
        x1[5] = ATT_LD(double, p1 + s5 + 2*s6);
        x1[6] = ATT_LD(double, p1 + 2*s5);
        x1[7] = ATT_LD(double, p1 + 2*s5 + s6);
        x1[8] = ATT_LD(double, p1 + 2*s5 + 2*s6);
        code = chk_dcm_angle_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_angle(code, which, tol);
            return;
        }
        att_dcm_angle_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_dcm_angle_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_angle_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_angle_f64(x[0], x[1], y);
    return ATT_OK;
}

/* dcm_angle (3,3),(3,3)->(), float */
static inline int chk_dcm_angle_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 9)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 9)) { *which = 1; return ATT_NONFINITE; }
    if (att_rotation_f32(x0, tol.rotation)) { *which = 0; return ATT_NOT_ROTATION; }
    if (att_rotation_f32(x1, tol.rotation)) { *which = 1; return ATT_NOT_ROTATION; }
    (void)tol;
    return ATT_OK;
}

static void loop_dcm_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_dcm_angle_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_dcm_angle(code, which, tol);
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
static int one_dcm_angle_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_dcm_angle_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_dcm_angle_f32(x[0], x[1], y);
    return ATT_OK;
}

static void att_fail_quat_slerp(int code, int which, att_tols tol)
{
    static const char *const names[] = { "q0", "q1", "t", };
    att_raise("quat_slerp", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_slerp (4),(4),()->(4), double */
static inline int chk_quat_slerp_f64(double *x0, double *x1, double *x2, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f64(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_slerp_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[4];
        double x1[4];
        double x2[1];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s4);
        x0[2] = ATT_LD(double, p0 + 2*s4);
        x0[3] = ATT_LD(double, p0 + 3*s4);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s5);
        x1[2] = ATT_LD(double, p1 + 2*s5);
        x1[3] = ATT_LD(double, p1 + 3*s5);
        x2[0] = ATT_LD(double, p2);
        code = chk_quat_slerp_f64(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp(code, which, tol);
            return;
        }
        att_quat_slerp_f64(x0, x1, *x2, y0);
        ATT_ST(double, p3, y0[0]);
        ATT_ST(double, p3 + s6, y0[1]);
        ATT_ST(double, p3 + 2*s6, y0[2]);
        ATT_ST(double, p3 + 3*s6, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
        p3 += steps[3];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_slerp_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_slerp_f64(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_f64(x[0], x[1], *x[2], y);
    return ATT_OK;
}

/* quat_slerp (4),(4),()->(4), float */
static inline int chk_quat_slerp_f32(float *x0, float *x1, float *x2, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 4)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 4)) { *which = 1; return ATT_NONFINITE; }
    if (!att_finite_f32(x2, 1)) { *which = 2; return ATT_NONFINITE; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_slerp_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_slerp_f32(x0, x1, x2, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_slerp(code, which, tol);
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
static int one_quat_slerp_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_slerp_f32(x[0], x[1], x[2], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_slerp_f32(x[0], x[1], *x[2], y);
    return ATT_OK;
}

static void att_fail_quat_from_two_vectors(int code, int which, att_tols tol)
{
    static const char *const names[] = { "a", "b", };
    att_raise("quat_from_two_vectors", names[which], code, code == ATT_NOT_UNIT ? tol.unit : tol.rotation);
}

/* quat_from_two_vectors (3),(3)->(4), double */
static inline int chk_quat_from_two_vectors_f64(double *x0, double *x1, att_tols tol, int *which)
{
    if (!att_finite_f64(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f64(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_zero_f64(x0, 3)) { *which = 0; return ATT_ZERO; }
    if (att_zero_f64(x1, 3)) { *which = 1; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_from_two_vectors_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f64();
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
        double x0[3];
        double x1[3];
        double y0[4];
        x0[0] = ATT_LD(double, p0);
        x0[1] = ATT_LD(double, p0 + s3);
        x0[2] = ATT_LD(double, p0 + 2*s3);
        x1[0] = ATT_LD(double, p1);
        x1[1] = ATT_LD(double, p1 + s4);
        x1[2] = ATT_LD(double, p1 + 2*s4);
        code = chk_quat_from_two_vectors_f64(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_from_two_vectors(code, which, tol);
            return;
        }
        att_quat_from_two_vectors_f64(x0, x1, y0);
        ATT_ST(double, p2, y0[0]);
        ATT_ST(double, p2 + s5, y0[1]);
        ATT_ST(double, p2 + 2*s5, y0[2]);
        ATT_ST(double, p2 + 3*s5, y0[3]);
        p0 += steps[0];
        p1 += steps[1];
        p2 += steps[2];
    }
    att_clear_range_flags();
}

/* one rotation, no ufunc machinery: check (in place), compute; 0 or the check's code */
static int one_quat_from_two_vectors_f64(double **x, double *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_from_two_vectors_f64(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_from_two_vectors_f64(x[0], x[1], y);
    return ATT_OK;
}

/* quat_from_two_vectors (3),(3)->(4), float */
static inline int chk_quat_from_two_vectors_f32(float *x0, float *x1, att_tols tol, int *which)
{
    if (!att_finite_f32(x0, 3)) { *which = 0; return ATT_NONFINITE; }
    if (!att_finite_f32(x1, 3)) { *which = 1; return ATT_NONFINITE; }
    if (att_zero_f32(x0, 3)) { *which = 0; return ATT_ZERO; }
    if (att_zero_f32(x1, 3)) { *which = 1; return ATT_ZERO; }
    (void)tol;
    return ATT_OK;
}

static void loop_quat_from_two_vectors_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data)
{
    const npy_intp n = dims[0];
    const att_tols tol = att_tols_f32();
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
        code = chk_quat_from_two_vectors_f32(x0, x1, tol, &which);
        if (code != ATT_OK) {
            att_fail_quat_from_two_vectors(code, which, tol);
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
static int one_quat_from_two_vectors_f32(float **x, float *y, att_tols tol)
{
    int which = 0;
    const int code = chk_quat_from_two_vectors_f32(x[0], x[1], tol, &which);
    if (code != ATT_OK) return code;
    att_quat_from_two_vectors_f32(x[0], x[1], y);
    return ATT_OK;
}

/* ------------------------------------------------------------ tables */
typedef int (*att_one_f64)(double **, double *, att_tols);
typedef int (*att_one_f32)(float **, float *, att_tols);

typedef struct {
    const char *name, *signature, *doc;
    int nin, in_ndim[3], in_shape[3][2], in_size[3];
    int out_ndim;
    npy_intp out_shape[2];
    PyUFuncGenericFunction loops[2];
    att_one_f64 one_f64;
    att_one_f32 one_f32;
} att_kernel;

static const att_kernel KERNELS[] = {
    {"skew", "(3)->(3,3)", "Skew-symmetric cross-product matrix, [v]x b = v x b.",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_skew_f64, loop_skew_f32}, one_skew_f64, one_skew_f32},
    {"rodrigues_rotate", "(3),(),(3)->(3)", "Rotate v by theta about the unit axis k (Rodrigues).",
     3, { 1, 0, 1, }, { { 3 }, { 1 }, { 3 }, },
     { 3, 1, 3, }, 1, { 3 },
     {loop_rodrigues_rotate_f64, loop_rodrigues_rotate_f32}, one_rodrigues_rotate_f64, one_rodrigues_rotate_f32},
    {"axis_angle_to_dcm", "(3),()->(3,3)", "DCM of the rotation by theta about the unit axis k.",
     2, { 1, 0, }, { { 3 }, { 1 }, },
     { 3, 1, }, 2, { 3, 3 },
     {loop_axis_angle_to_dcm_f64, loop_axis_angle_to_dcm_f32}, one_axis_angle_to_dcm_f64, one_axis_angle_to_dcm_f32},
    {"axis_angle_to_quat", "(3),()->(4)", "Quaternion cos(theta/2) + k sin(theta/2).",
     2, { 1, 0, }, { { 3 }, { 1 }, },
     { 3, 1, }, 1, { 4 },
     {loop_axis_angle_to_quat_f64, loop_axis_angle_to_quat_f32}, one_axis_angle_to_quat_f64, one_axis_angle_to_quat_f32},
    {"quat_to_dcm", "(4)->(3,3)", "DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).",
     1, { 1, }, { { 4 }, },
     { 4, }, 2, { 3, 3 },
     {loop_quat_to_dcm_f64, loop_quat_to_dcm_f32}, one_quat_to_dcm_f64, one_quat_to_dcm_f32},
    {"quat_multiply", "(4),(4)->(4)", "Hamilton product p (x) q.",
     2, { 1, 1, }, { { 4 }, { 4 }, },
     { 4, 4, }, 1, { 4 },
     {loop_quat_multiply_f64, loop_quat_multiply_f32}, one_quat_multiply_f64, one_quat_multiply_f32},
    {"quat_conjugate", "(4)->(4)", "Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 4 },
     {loop_quat_conjugate_f64, loop_quat_conjugate_f32}, one_quat_conjugate_f64, one_quat_conjugate_f32},
    {"quat_normalize", "(4)->(4)", "q / |q|.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 4 },
     {loop_quat_normalize_f64, loop_quat_normalize_f32}, one_quat_normalize_f64, one_quat_normalize_f32},
    {"quat_rotate", "(4),(3)->(3)", "Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x v) + u x (u x v) (one rounding, no intermediate overflow).",
     2, { 1, 1, }, { { 4 }, { 3 }, },
     { 4, 3, }, 1, { 3 },
     {loop_quat_rotate_f64, loop_quat_rotate_f32}, one_quat_rotate_f64, one_quat_rotate_f32},
    {"dcm_to_quat", "(3,3)->(4)", "Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2, 4y^2, 4z^2), w >= 0; exact at 180 degrees.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 4 },
     {loop_dcm_to_quat_f64, loop_dcm_to_quat_f32}, one_dcm_to_quat_f64, one_dcm_to_quat_f32},
    {"rotvec_to_quat", "(3)->(4)", "Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], Taylor form below the derived switch point.",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_rotvec_to_quat_f64, loop_rotvec_to_quat_f32}, one_rotvec_to_quat_f64, one_rotvec_to_quat_f32},
    {"rotvec_to_dcm", "(3)->(3,3)", "DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, evaluated as R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_rotvec_to_dcm_f64, loop_rotvec_to_dcm_f32}, one_rotvec_to_dcm_f64, one_rotvec_to_dcm_f32},
    {"rotvec_to_dcm_small", "(3)->(3,3)", "First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_rotvec_to_dcm_small_f64, loop_rotvec_to_dcm_small_f32}, one_rotvec_to_dcm_small_f64, one_rotvec_to_dcm_small_f32},
    {"quat_to_rotvec", "(4)->(3)", "Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0 and pi; Taylor form of atan(u)/u below the derived switch point).",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_rotvec_f64, loop_quat_to_rotvec_f32}, one_quat_to_rotvec_f64, one_quat_to_rotvec_f32},
    {"dcm_to_rotvec", "(3,3)->(3)", "Rotation vector of a DCM, via the branch-safe quaternion.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_rotvec_f64, loop_dcm_to_rotvec_f32}, one_dcm_to_rotvec_f64, one_dcm_to_rotvec_f32},
    {"euler_xyz_to_dcm", "(3)->(3,3)", "DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_xyz_to_dcm_f64, loop_euler_xyz_to_dcm_f32}, one_euler_xyz_to_dcm_f64, one_euler_xyz_to_dcm_f32},
    {"euler_xyz_to_quat", "(3)->(4)", "Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_xyz_to_quat_f64, loop_euler_xyz_to_quat_f32}, one_euler_xyz_to_quat_f64, one_euler_xyz_to_quat_f32},
    {"quat_to_euler_xyz", "(4)->(3)", "Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_xyz_f64, loop_quat_to_euler_xyz_f32}, one_quat_to_euler_xyz_f64, one_quat_to_euler_xyz_f32},
    {"dcm_to_euler_xyz", "(3,3)->(3)", "Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_xyz_f64, loop_dcm_to_euler_xyz_f32}, one_dcm_to_euler_xyz_f64, one_dcm_to_euler_xyz_f32},
    {"euler_xzy_to_dcm", "(3)->(3,3)", "DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_xzy_to_dcm_f64, loop_euler_xzy_to_dcm_f32}, one_euler_xzy_to_dcm_f64, one_euler_xzy_to_dcm_f32},
    {"euler_xzy_to_quat", "(3)->(4)", "Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_xzy_to_quat_f64, loop_euler_xzy_to_quat_f32}, one_euler_xzy_to_quat_f64, one_euler_xzy_to_quat_f32},
    {"quat_to_euler_xzy", "(4)->(3)", "Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_xzy_f64, loop_quat_to_euler_xzy_f32}, one_quat_to_euler_xzy_f64, one_quat_to_euler_xzy_f32},
    {"dcm_to_euler_xzy", "(3,3)->(3)", "Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_xzy_f64, loop_dcm_to_euler_xzy_f32}, one_dcm_to_euler_xzy_f64, one_dcm_to_euler_xzy_f32},
    {"euler_yxz_to_dcm", "(3)->(3,3)", "DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_yxz_to_dcm_f64, loop_euler_yxz_to_dcm_f32}, one_euler_yxz_to_dcm_f64, one_euler_yxz_to_dcm_f32},
    {"euler_yxz_to_quat", "(3)->(4)", "Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_yxz_to_quat_f64, loop_euler_yxz_to_quat_f32}, one_euler_yxz_to_quat_f64, one_euler_yxz_to_quat_f32},
    {"quat_to_euler_yxz", "(4)->(3)", "Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_yxz_f64, loop_quat_to_euler_yxz_f32}, one_quat_to_euler_yxz_f64, one_quat_to_euler_yxz_f32},
    {"dcm_to_euler_yxz", "(3,3)->(3)", "Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_yxz_f64, loop_dcm_to_euler_yxz_f32}, one_dcm_to_euler_yxz_f64, one_dcm_to_euler_yxz_f32},
    {"euler_yzx_to_dcm", "(3)->(3,3)", "DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_yzx_to_dcm_f64, loop_euler_yzx_to_dcm_f32}, one_euler_yzx_to_dcm_f64, one_euler_yzx_to_dcm_f32},
    {"euler_yzx_to_quat", "(3)->(4)", "Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_yzx_to_quat_f64, loop_euler_yzx_to_quat_f32}, one_euler_yzx_to_quat_f64, one_euler_yzx_to_quat_f32},
    {"quat_to_euler_yzx", "(4)->(3)", "Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_yzx_f64, loop_quat_to_euler_yzx_f32}, one_quat_to_euler_yzx_f64, one_quat_to_euler_yzx_f32},
    {"dcm_to_euler_yzx", "(3,3)->(3)", "Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_yzx_f64, loop_dcm_to_euler_yzx_f32}, one_dcm_to_euler_yzx_f64, one_dcm_to_euler_yzx_f32},
    {"euler_zxy_to_dcm", "(3)->(3,3)", "DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_zxy_to_dcm_f64, loop_euler_zxy_to_dcm_f32}, one_euler_zxy_to_dcm_f64, one_euler_zxy_to_dcm_f32},
    {"euler_zxy_to_quat", "(3)->(4)", "Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_zxy_to_quat_f64, loop_euler_zxy_to_quat_f32}, one_euler_zxy_to_quat_f64, one_euler_zxy_to_quat_f32},
    {"quat_to_euler_zxy", "(4)->(3)", "Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_zxy_f64, loop_quat_to_euler_zxy_f32}, one_quat_to_euler_zxy_f64, one_quat_to_euler_zxy_f32},
    {"dcm_to_euler_zxy", "(3,3)->(3)", "Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_zxy_f64, loop_dcm_to_euler_zxy_f32}, one_dcm_to_euler_zxy_f64, one_dcm_to_euler_zxy_f32},
    {"euler_zyx_to_dcm", "(3)->(3,3)", "DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_zyx_to_dcm_f64, loop_euler_zyx_to_dcm_f32}, one_euler_zyx_to_dcm_f64, one_euler_zyx_to_dcm_f32},
    {"euler_zyx_to_quat", "(3)->(4)", "Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_zyx_to_quat_f64, loop_euler_zyx_to_quat_f32}, one_euler_zyx_to_quat_f64, one_euler_zyx_to_quat_f32},
    {"quat_to_euler_zyx", "(4)->(3)", "Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_zyx_f64, loop_quat_to_euler_zyx_f32}, one_quat_to_euler_zyx_f64, one_quat_to_euler_zyx_f32},
    {"dcm_to_euler_zyx", "(3,3)->(3)", "Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_zyx_f64, loop_dcm_to_euler_zyx_f32}, one_dcm_to_euler_zyx_f64, one_dcm_to_euler_zyx_f32},
    {"euler_xyx_to_dcm", "(3)->(3,3)", "DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_xyx_to_dcm_f64, loop_euler_xyx_to_dcm_f32}, one_euler_xyx_to_dcm_f64, one_euler_xyx_to_dcm_f32},
    {"euler_xyx_to_quat", "(3)->(4)", "Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_xyx_to_quat_f64, loop_euler_xyx_to_quat_f32}, one_euler_xyx_to_quat_f64, one_euler_xyx_to_quat_f32},
    {"quat_to_euler_xyx", "(4)->(3)", "Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_xyx_f64, loop_quat_to_euler_xyx_f32}, one_quat_to_euler_xyx_f64, one_quat_to_euler_xyx_f32},
    {"dcm_to_euler_xyx", "(3,3)->(3)", "Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_xyx_f64, loop_dcm_to_euler_xyx_f32}, one_dcm_to_euler_xyx_f64, one_dcm_to_euler_xyx_f32},
    {"euler_xzx_to_dcm", "(3)->(3,3)", "DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_xzx_to_dcm_f64, loop_euler_xzx_to_dcm_f32}, one_euler_xzx_to_dcm_f64, one_euler_xzx_to_dcm_f32},
    {"euler_xzx_to_quat", "(3)->(4)", "Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_xzx_to_quat_f64, loop_euler_xzx_to_quat_f32}, one_euler_xzx_to_quat_f64, one_euler_xzx_to_quat_f32},
    {"quat_to_euler_xzx", "(4)->(3)", "Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_xzx_f64, loop_quat_to_euler_xzx_f32}, one_quat_to_euler_xzx_f64, one_quat_to_euler_xzx_f32},
    {"dcm_to_euler_xzx", "(3,3)->(3)", "Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_xzx_f64, loop_dcm_to_euler_xzx_f32}, one_dcm_to_euler_xzx_f64, one_dcm_to_euler_xzx_f32},
    {"euler_yxy_to_dcm", "(3)->(3,3)", "DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_yxy_to_dcm_f64, loop_euler_yxy_to_dcm_f32}, one_euler_yxy_to_dcm_f64, one_euler_yxy_to_dcm_f32},
    {"euler_yxy_to_quat", "(3)->(4)", "Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_yxy_to_quat_f64, loop_euler_yxy_to_quat_f32}, one_euler_yxy_to_quat_f64, one_euler_yxy_to_quat_f32},
    {"quat_to_euler_yxy", "(4)->(3)", "Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_yxy_f64, loop_quat_to_euler_yxy_f32}, one_quat_to_euler_yxy_f64, one_quat_to_euler_yxy_f32},
    {"dcm_to_euler_yxy", "(3,3)->(3)", "Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_yxy_f64, loop_dcm_to_euler_yxy_f32}, one_dcm_to_euler_yxy_f64, one_dcm_to_euler_yxy_f32},
    {"euler_yzy_to_dcm", "(3)->(3,3)", "DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_yzy_to_dcm_f64, loop_euler_yzy_to_dcm_f32}, one_euler_yzy_to_dcm_f64, one_euler_yzy_to_dcm_f32},
    {"euler_yzy_to_quat", "(3)->(4)", "Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_yzy_to_quat_f64, loop_euler_yzy_to_quat_f32}, one_euler_yzy_to_quat_f64, one_euler_yzy_to_quat_f32},
    {"quat_to_euler_yzy", "(4)->(3)", "Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_yzy_f64, loop_quat_to_euler_yzy_f32}, one_quat_to_euler_yzy_f64, one_quat_to_euler_yzy_f32},
    {"dcm_to_euler_yzy", "(3,3)->(3)", "Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_yzy_f64, loop_dcm_to_euler_yzy_f32}, one_dcm_to_euler_yzy_f64, one_dcm_to_euler_yzy_f32},
    {"euler_zxz_to_dcm", "(3)->(3,3)", "DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_zxz_to_dcm_f64, loop_euler_zxz_to_dcm_f32}, one_euler_zxz_to_dcm_f64, one_euler_zxz_to_dcm_f32},
    {"euler_zxz_to_quat", "(3)->(4)", "Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_zxz_to_quat_f64, loop_euler_zxz_to_quat_f32}, one_euler_zxz_to_quat_f64, one_euler_zxz_to_quat_f32},
    {"quat_to_euler_zxz", "(4)->(3)", "Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_zxz_f64, loop_quat_to_euler_zxz_f32}, one_quat_to_euler_zxz_f64, one_quat_to_euler_zxz_f32},
    {"dcm_to_euler_zxz", "(3,3)->(3)", "Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_zxz_f64, loop_dcm_to_euler_zxz_f32}, one_dcm_to_euler_zxz_f64, one_dcm_to_euler_zxz_f32},
    {"euler_zyz_to_dcm", "(3)->(3,3)", "DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_euler_zyz_to_dcm_f64, loop_euler_zyz_to_dcm_f32}, one_euler_zyz_to_dcm_f64, one_euler_zyz_to_dcm_f32},
    {"euler_zyz_to_quat", "(3)->(4)", "Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_euler_zyz_to_quat_f64, loop_euler_zyz_to_quat_f32}, one_euler_zyz_to_quat_f64, one_euler_zyz_to_quat_f32},
    {"quat_to_euler_zyz", "(4)->(3)", "Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi]; half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_euler_zyz_f64, loop_quat_to_euler_zyz_f32}, one_quat_to_euler_zyz_f64, one_quat_to_euler_zyz_f32},
    {"dcm_to_euler_zyz", "(3,3)->(3)", "Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the entries that carry the outer angles (full relative precision near gimbal lock), the first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_euler_zyz_f64, loop_dcm_to_euler_zyz_f32}, one_dcm_to_euler_zyz_f64, one_dcm_to_euler_zyz_f32},
    {"rpy_to_dcm", "(3)->(3,3)", "DCM of roll, pitch, yaw (intrinsic zyx).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_rpy_to_dcm_f64, loop_rpy_to_dcm_f32}, one_rpy_to_dcm_f64, one_rpy_to_dcm_f32},
    {"rpy_to_quat", "(3)->(4)", "Quaternion of roll, pitch, yaw.",
     1, { 1, }, { { 3 }, },
     { 3, }, 1, { 4 },
     {loop_rpy_to_quat_f64, loop_rpy_to_quat_f32}, one_rpy_to_quat_f64, one_rpy_to_quat_f32},
    {"quat_to_rpy", "(4)->(3)", "Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).",
     1, { 1, }, { { 4 }, },
     { 4, }, 1, { 3 },
     {loop_quat_to_rpy_f64, loop_quat_to_rpy_f32}, one_quat_to_rpy_f64, one_quat_to_rpy_f32},
    {"dcm_to_rpy", "(3,3)->(3)", "Roll, pitch, yaw of a DCM.",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_rpy_f64, loop_dcm_to_rpy_f32}, one_dcm_to_rpy_f64, one_dcm_to_rpy_f32},
    {"att_to_dcm", "(3)->(3,3)", "C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_att_to_dcm_f64, loop_att_to_dcm_f32}, one_att_to_dcm_f64, one_att_to_dcm_f32},
    {"dcm_to_att", "(3,3)->(3)", "Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_dcm_to_att_f64, loop_dcm_to_att_f32}, one_dcm_to_att_f64, one_dcm_to_att_f32},
    {"quat_derivative", "(4),(3)->(4)", "Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t + h) = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.",
     2, { 1, 1, }, { { 4 }, { 3 }, },
     { 4, 3, }, 1, { 4 },
     {loop_quat_derivative_f64, loop_quat_derivative_f32}, one_quat_derivative_f64, one_quat_derivative_f32},
    {"dcm_derivative", "(3,3),(3)->(3,3)", "DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t) exp([omega]x h) (an attitude R is a rotation; any R is accepted).",
     2, { 2, 1, }, { { 3, 3 }, { 3 }, },
     { 9, 3, }, 2, { 3, 3 },
     {loop_dcm_derivative_f64, loop_dcm_derivative_f32}, one_dcm_derivative_f64, one_dcm_derivative_f32},
    {"quat_integrate", "(4),(3),()->(4)", "Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), normalised (so a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor branch below its switch point, finite for every finite omega dt, also |omega dt| near 2 pi).",
     3, { 1, 1, 0, }, { { 4 }, { 3 }, { 1 }, },
     { 4, 3, 1, }, 1, { 4 },
     {loop_quat_integrate_f64, loop_quat_integrate_f32}, one_quat_integrate_f64, one_quat_integrate_f32},
    {"dcm_integrate", "(3,3),(3),()->(3,3)", "Exact attitude update for constant body rate omega over dt: R exp([omega dt]x) (rotvec_to_dcm of phi = omega dt, then the product; not re-orthonormalised, so an orthogonality error of R is carried, not corrected).",
     3, { 2, 1, 0, }, { { 3, 3 }, { 3 }, { 1 }, },
     { 9, 3, 1, }, 2, { 3, 3 },
     {loop_dcm_integrate_f64, loop_dcm_integrate_f32}, one_dcm_integrate_f64, one_dcm_integrate_f32},
    {"euler_xyz_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_xyz_rates_to_omega_f64, loop_euler_xyz_rates_to_omega_f32}, one_euler_xyz_rates_to_omega_f64, one_euler_xyz_rates_to_omega_f32},
    {"omega_to_euler_xyz_rates", "(3),(3)->(3)", "Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_xyz_rates_f64, loop_omega_to_euler_xyz_rates_f32}, one_omega_to_euler_xyz_rates_f64, one_omega_to_euler_xyz_rates_f32},
    {"euler_xzy_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_xzy_rates_to_omega_f64, loop_euler_xzy_rates_to_omega_f32}, one_euler_xzy_rates_to_omega_f64, one_euler_xzy_rates_to_omega_f32},
    {"omega_to_euler_xzy_rates", "(3),(3)->(3)", "Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_xzy_rates_f64, loop_omega_to_euler_xzy_rates_f32}, one_omega_to_euler_xzy_rates_f64, one_omega_to_euler_xzy_rates_f32},
    {"euler_yxz_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_yxz_rates_to_omega_f64, loop_euler_yxz_rates_to_omega_f32}, one_euler_yxz_rates_to_omega_f64, one_euler_yxz_rates_to_omega_f32},
    {"omega_to_euler_yxz_rates", "(3),(3)->(3)", "Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_yxz_rates_f64, loop_omega_to_euler_yxz_rates_f32}, one_omega_to_euler_yxz_rates_f64, one_omega_to_euler_yxz_rates_f32},
    {"euler_yzx_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_yzx_rates_to_omega_f64, loop_euler_yzx_rates_to_omega_f32}, one_euler_yzx_rates_to_omega_f64, one_euler_yzx_rates_to_omega_f32},
    {"omega_to_euler_yzx_rates", "(3),(3)->(3)", "Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_yzx_rates_f64, loop_omega_to_euler_yzx_rates_f32}, one_omega_to_euler_yzx_rates_f64, one_omega_to_euler_yzx_rates_f32},
    {"euler_zxy_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_zxy_rates_to_omega_f64, loop_euler_zxy_rates_to_omega_f32}, one_euler_zxy_rates_to_omega_f64, one_euler_zxy_rates_to_omega_f32},
    {"omega_to_euler_zxy_rates", "(3),(3)->(3)", "Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_zxy_rates_f64, loop_omega_to_euler_zxy_rates_f32}, one_omega_to_euler_zxy_rates_f64, one_omega_to_euler_zxy_rates_f32},
    {"euler_zyx_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_zyx_rates_to_omega_f64, loop_euler_zyx_rates_to_omega_f32}, one_euler_zyx_rates_to_omega_f64, one_euler_zyx_rates_to_omega_f32},
    {"omega_to_euler_zyx_rates", "(3),(3)->(3)", "Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_zyx_rates_f64, loop_omega_to_euler_zyx_rates_f32}, one_omega_to_euler_zyx_rates_f64, one_omega_to_euler_zyx_rates_f32},
    {"euler_xyx_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_xyx_rates_to_omega_f64, loop_euler_xyx_rates_to_omega_f32}, one_euler_xyx_rates_to_omega_f64, one_euler_xyx_rates_to_omega_f32},
    {"omega_to_euler_xyx_rates", "(3),(3)->(3)", "Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_xyx_rates_f64, loop_omega_to_euler_xyx_rates_f32}, one_omega_to_euler_xyx_rates_f64, one_omega_to_euler_xyx_rates_f32},
    {"euler_xzx_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_xzx_rates_to_omega_f64, loop_euler_xzx_rates_to_omega_f32}, one_euler_xzx_rates_to_omega_f64, one_euler_xzx_rates_to_omega_f32},
    {"omega_to_euler_xzx_rates", "(3),(3)->(3)", "Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_xzx_rates_f64, loop_omega_to_euler_xzx_rates_f32}, one_omega_to_euler_xzx_rates_f64, one_omega_to_euler_xzx_rates_f32},
    {"euler_yxy_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_yxy_rates_to_omega_f64, loop_euler_yxy_rates_to_omega_f32}, one_euler_yxy_rates_to_omega_f64, one_euler_yxy_rates_to_omega_f32},
    {"omega_to_euler_yxy_rates", "(3),(3)->(3)", "Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_yxy_rates_f64, loop_omega_to_euler_yxy_rates_f32}, one_omega_to_euler_yxy_rates_f64, one_omega_to_euler_yxy_rates_f32},
    {"euler_yzy_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_yzy_rates_to_omega_f64, loop_euler_yzy_rates_to_omega_f32}, one_euler_yzy_rates_to_omega_f64, one_euler_yzy_rates_to_omega_f32},
    {"omega_to_euler_yzy_rates", "(3),(3)->(3)", "Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_yzy_rates_f64, loop_omega_to_euler_yzy_rates_f32}, one_omega_to_euler_yzy_rates_f64, one_omega_to_euler_yzy_rates_f32},
    {"euler_zxz_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_zxz_rates_to_omega_f64, loop_euler_zxz_rates_to_omega_f32}, one_euler_zxz_rates_to_omega_f64, one_euler_zxz_rates_to_omega_f32},
    {"omega_to_euler_zxz_rates", "(3),(3)->(3)", "Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_zxz_rates_f64, loop_omega_to_euler_zxz_rates_f32}, one_omega_to_euler_zxz_rates_f64, one_omega_to_euler_zxz_rates_f32},
    {"euler_zyz_rates_to_omega", "(3),(3)->(3)", "Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2, alpha3) rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_euler_zyz_rates_to_omega_f64, loop_euler_zyz_rates_to_omega_f32}, one_euler_zyz_rates_to_omega_f64, one_euler_zyz_rates_to_omega_f32},
    {"omega_to_euler_zyz_rates", "(3),(3)->(3)", "Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J = -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN arm; CasADi derivatives there are 0, finite elsewhere).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_euler_zyz_rates_f64, loop_omega_to_euler_zyz_rates_f32}, one_omega_to_euler_zyz_rates_f64, one_omega_to_euler_zyz_rates_f32},
    {"rpy_rates_to_omega", "(3),(3)->(3)", "Body rate of roll, pitch, yaw changing at rpy_rates.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_rpy_rates_to_omega_f64, loop_rpy_rates_to_omega_f32}, one_rpy_rates_to_omega_f64, one_rpy_rates_to_omega_f32},
    {"omega_to_rpy_rates", "(3),(3)->(3)", "Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_rpy_rates_f64, loop_omega_to_rpy_rates_f32}, one_omega_to_rpy_rates_f64, one_omega_to_rpy_rates_f32},
    {"att_rates_to_omega", "(3),(3)->(3)", "Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_att_rates_to_omega_f64, loop_att_rates_to_omega_f32}, one_att_rates_to_omega_f64, one_att_rates_to_omega_f32},
    {"omega_to_att_rates", "(3),(3)->(3)", "Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch = +-pi/2.",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_omega_to_att_rates_f64, loop_omega_to_att_rates_f32}, one_omega_to_att_rates_f64, one_omega_to_att_rates_f32},
    {"rotvec_derivative", "(3),(3)->(3)", "Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2) cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian of SO(3) applied to the body rate (derived); Taylor form of the coefficient below the derived switch point. Singular at |phi| = 2 pi (the coefficient has a pole: about 1/(theta (2 pi - theta)) there).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 3 },
     {loop_rotvec_derivative_f64, loop_rotvec_derivative_f32}, one_rotvec_derivative_f64, one_rotvec_derivative_f32},
    {"coning_rotvec_n1", "(1,3)->(3)", "Coning-compensated rotation vector from N = 1 gyro angle increments over equal subintervals: the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3 1/12 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 1, 3 }, },
     { 3, }, 1, { 3 },
     {loop_coning_rotvec_n1_f64, loop_coning_rotvec_n1_f32}, one_coning_rotvec_n1_f64, one_coning_rotvec_n1_f32},
    {"coning_rotvec_n2", "(2,3)->(3)", "Coning-compensated rotation vector from N = 2 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived for classical coning; coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 2, 3 }, },
     { 6, }, 1, { 3 },
     {loop_coning_rotvec_n2_f64, loop_coning_rotvec_n2_f32}, one_coning_rotvec_n2_f64, one_coning_rotvec_n2_f32},
    {"coning_rotvec_n3", "(3,3)->(3)", "Coning-compensated rotation vector from N = 3 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20) derived for classical coning; coning drift per update a^2 (Omega T/3)^7 3/280 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 3, 3 }, },
     { 9, }, 1, { 3 },
     {loop_coning_rotvec_n3_f64, loop_coning_rotvec_n3_f32}, one_coning_rotvec_n3_f64, one_coning_rotvec_n3_f32},
    {"coning_rotvec_n4", "(4,3)->(3)", "Coning-compensated rotation vector from N = 4 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35, 92/105, 214/105) derived for classical coning; coning drift per update a^2 (Omega T/4)^9 1/315 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 4, 3 }, },
     { 12, }, 1, { 3 },
     {loop_coning_rotvec_n4_f64, loop_coning_rotvec_n4_f32}, one_coning_rotvec_n4_f64, one_coning_rotvec_n4_f32},
    {"coning_rotvec_n5", "(5,3)->(3)", "Coning-compensated rotation vector from N = 5 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252, 25/24, 325/252, 1375/504) derived for classical coning; coning drift per update a^2 (Omega T/5)^11 5/5544 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 5, 3 }, },
     { 15, }, 1, { 3 },
     {loop_coning_rotvec_n5_f64, loop_coning_rotvec_n5_f32}, one_coning_rotvec_n5_f64, one_coning_rotvec_n5_f32},
    {"coning_rotvec_n6", "(6,3)->(3)", "Coning-compensated rotation vector from N = 6 gyro angle increments over equal subintervals: sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924, 2279/2310, 608/385, 3917/2310, 15797/4620) derived for classical coning; coning drift per update a^2 (Omega T/6)^13 1/4004 (half-apex angle a, cone frequency Omega, update time T).",
     1, { 2, }, { { 6, 3 }, },
     { 18, }, 1, { 3 },
     {loop_coning_rotvec_n6_f64, loop_coning_rotvec_n6_f32}, one_coning_rotvec_n6_f64, one_coning_rotvec_n6_f32},
    {"so3_right_jacobian", "(3)->(3,3)", "Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x + (t-sin t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated as sin t/t I + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. Jr(dtheta) is the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is rotvec_to_dcm(-dtheta)).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_so3_right_jacobian_f64, loop_so3_right_jacobian_f32}, one_so3_right_jacobian_f64, one_so3_right_jacobian_f32},
    {"so3_left_jacobian", "(3)->(3,3)", "Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) = exp(Jl d) exp(phi) + O(d^2).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_so3_left_jacobian_f64, loop_so3_left_jacobian_f32}, one_so3_left_jacobian_f64, one_so3_left_jacobian_f32},
    {"so3_right_jacobian_inv", "(3)->(3,3)", "Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2 [phi]x^2, t = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as (t/2)cot(t/2) I + (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor branches. Meant for |phi| < 2 pi (boxminus results have |phi| <= pi): it grows like 1/(2 pi - |phi|) towards 2 pi and is inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_so3_right_jacobian_inv_f64, loop_so3_right_jacobian_inv_f32}, one_so3_right_jacobian_inv_f64, one_so3_right_jacobian_inv_f32},
    {"so3_left_jacobian_inv", "(3)->(3,3)", "Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 + (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.",
     1, { 1, }, { { 3 }, },
     { 3, }, 2, { 3, 3 },
     {loop_so3_left_jacobian_inv_f64, loop_so3_left_jacobian_inv_f32}, one_so3_left_jacobian_inv_f64, one_so3_left_jacobian_inv_f32},
    {"quat_boxplus", "(4),(3)->(4)", "q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the result is not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian), rotvec_to_dcm(-dtheta) w.r.t. q.",
     2, { 1, 1, }, { { 4 }, { 3 }, },
     { 4, 3, }, 1, { 4 },
     {loop_quat_boxplus_f64, loop_quat_boxplus_f32}, one_quat_boxplus_f64, one_quat_boxplus_f32},
    {"quat_boxminus", "(4),(4)->(3)", "q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with q0 boxplus dtheta = +-q1.",
     2, { 1, 1, }, { { 4 }, { 4 }, },
     { 4, 4, }, 1, { 3 },
     {loop_quat_boxminus_f64, loop_quat_boxminus_f32}, one_quat_boxminus_f64, one_quat_boxminus_f32},
    {"dcm_boxplus", "(3,3),(3)->(3,3)", "R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).",
     2, { 2, 1, }, { { 3, 3 }, { 3 }, },
     { 9, 3, }, 2, { 3, 3 },
     {loop_dcm_boxplus_f64, loop_dcm_boxplus_f32}, one_dcm_boxplus_f64, one_dcm_boxplus_f32},
    {"dcm_boxminus", "(3,3),(3,3)->(3)", "R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the branch-safe quaternion (dcm_to_rotvec).",
     2, { 2, 2, }, { { 3, 3 }, { 3, 3 }, },
     { 9, 9, }, 1, { 3 },
     {loop_dcm_boxminus_f64, loop_dcm_boxminus_f32}, one_dcm_boxminus_f64, one_dcm_boxminus_f32},
    {"quat_boxminus_jacobian_q1", "(4),(4)->(3,3)", "d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; the same for dcm_boxminus).",
     2, { 1, 1, }, { { 4 }, { 4 }, },
     { 4, 4, }, 2, { 3, 3 },
     {loop_quat_boxminus_jacobian_q1_f64, loop_quat_boxminus_jacobian_q1_f32}, one_quat_boxminus_jacobian_q1_f64, one_quat_boxminus_jacobian_q1_f32},
    {"quat_boxminus_jacobian_q0", "(4),(4)->(3,3)", "d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; the same for dcm_boxminus).",
     2, { 1, 1, }, { { 4 }, { 4 }, },
     { 4, 4, }, 2, { 3, 3 },
     {loop_quat_boxminus_jacobian_q0_f64, loop_quat_boxminus_jacobian_q0_f32}, one_quat_boxminus_jacobian_q0_f64, one_quat_boxminus_jacobian_q0_f32},
    {"quat_inverse_rotate", "(4),(3)->(3)", "Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform v_b = C_n^b v_n).",
     2, { 1, 1, }, { { 4 }, { 3 }, },
     { 4, 3, }, 1, { 3 },
     {loop_quat_inverse_rotate_f64, loop_quat_inverse_rotate_f32}, one_quat_inverse_rotate_f64, one_quat_inverse_rotate_f32},
    {"quat_angle", "(4),(4)->()", "Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a dot product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input.",
     2, { 1, 1, }, { { 4 }, { 4 }, },
     { 4, 4, }, 0, { 1 },
     {loop_quat_angle_f64, loop_quat_angle_f32}, one_quat_angle_f64, one_quat_angle_f32},
    {"dcm_angle", "(3,3),(3,3)->()", "Angle of the rotation R0^T R1: atan2(|vee(M - M^T)|, trace M - 1), M = R0^T R1 (2 sin and 2 cos of the angle; not acos of the trace: accurate near 0 and pi). NaN for non-finite input.",
     2, { 2, 2, }, { { 3, 3 }, { 3, 3 }, },
     { 9, 9, }, 0, { 1 },
     {loop_dcm_angle_f64, loop_dcm_angle_f32}, one_dcm_angle_f64, one_dcm_angle_f32},
    {"quat_slerp", "(4),(4),()->(4)", "Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the log taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180 degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates.",
     3, { 1, 1, 0, }, { { 4 }, { 4 }, { 1 }, },
     { 4, 4, 1, }, 1, { 4 },
     {loop_quat_slerp_f64, loop_quat_slerp_f32}, one_quat_slerp_f64, one_quat_slerp_f32},
    {"quat_from_two_vectors", "(3),(3)->(4)", "Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|, a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0 and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, c < 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by sum |x_i| / 4 first (any finite scale down to the smallest normal numbers).",
     2, { 1, 1, }, { { 3 }, { 3 }, },
     { 3, 3, }, 1, { 4 },
     {loop_quat_from_two_vectors_f64, loop_quat_from_two_vectors_f32}, one_quat_from_two_vectors_f64, one_quat_from_two_vectors_f32},
};

#define ATT_NKERNELS ((int)(sizeof KERNELS / sizeof KERNELS[0]))
#define ATT_MAX_IN_SIZE 18   /* largest input of any kernel (elements): _one gathers into it */

static char TYPES[ATT_NKERNELS][2 * 8];   /* loop l, argument j at [l * nargs + j] */

/* ------------------------------------------------------------ single-rotation entry */
static int att_real(PyObject *o, int *strong, int *wide)
{
    if (PyFloat_CheckExact(o)) return 1;
    if (PyArray_IsScalar(o, Double)) { *strong = 1; *wide = 1; return 1; }
    if (PyArray_IsScalar(o, Float)) { *strong = 1; return 1; }
    return 0;
}

static double att_real_value(PyObject *o)
{
    if (PyArray_IsScalar(o, Float)) return (double)PyArrayScalar_VAL(o, Float);
    if (PyArray_IsScalar(o, Double)) return PyArrayScalar_VAL(o, Double);
    return PyFloat_AS_DOUBLE(o);
}

/* an exact ndarray of the input's core shape, float64 or float32, native and aligned */
static int att_core_array(PyObject *o, const att_kernel *k, int j, int *strong, int *wide)
{
    PyArrayObject *a;
    int d;
    if (!PyArray_CheckExact(o)) return 0;
    a = (PyArrayObject *)o;
    if (PyArray_NDIM(a) != k->in_ndim[j] || !PyArray_ISALIGNED(a) || !PyArray_ISNOTSWAPPED(a)) return 0;
    for (d = 0; d < k->in_ndim[j]; d++)
        if (PyArray_DIM(a, d) != k->in_shape[j][d]) return 0;
    if (PyArray_TYPE(a) == NPY_DOUBLE) *wide = 1;
    else if (PyArray_TYPE(a) != NPY_FLOAT) return 0;
    *strong = 1;
    return 1;
}

#define ATT_GATHER(T, dst, a, k, j)                                                   \
    do {                                                                              \
        const char *base = PyArray_BYTES(a);                                          \
        const int is64 = PyArray_TYPE(a) == NPY_DOUBLE;                               \
        int e;                                                                        \
        for (e = 0; e < (k)->in_size[j]; e++) {                                       \
            const int cols = (k)->in_ndim[j] == 2 ? (k)->in_shape[j][1] : 1;          \
            npy_intp off = 0;                                                         \
            if ((k)->in_ndim[j] == 1) off = e * PyArray_STRIDE(a, 0);                 \
            else if ((k)->in_ndim[j] == 2)                                            \
                off = (e / cols) * PyArray_STRIDE(a, 0) + (e % cols) * PyArray_STRIDE(a, 1); \
            (dst)[e] = is64 ? (T)ATT_LD(double, base + off) : (T)ATT_LD(float, base + off); \
        }                                                                             \
    } while (0)

/* _one(index, tol, *inputs): attitude.NAME of a single rotation, or
 * NotImplemented when the inputs are not the plain case (then the caller takes
 * the general path, which also raises the errors, naming them exactly) */
static PyObject *att_one(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    const att_kernel *k;
    long idx;
    int j, strong = 0, wide = 0, code, f32;
    att_tols tol;
    double xd[3][ATT_MAX_IN_SIZE];
    float xf[3][ATT_MAX_IN_SIZE];
    PyObject *out;
    (void)self;
    if (nargs < 2 || !PyLong_CheckExact(args[0])) {
        PyErr_SetString(PyExc_TypeError, "_one(index, tol, *inputs)");
        return NULL;
    }
    idx = PyLong_AsLong(args[0]);
    if (idx < 0 || idx >= ATT_NKERNELS) {
        PyErr_SetString(PyExc_IndexError, "kernel index out of range");
        return NULL;
    }
    k = &KERNELS[idx];
    if (nargs != 2 + k->nin) {
        PyErr_Format(PyExc_TypeError, "%s takes %d inputs", k->name, k->nin);
        return NULL;
    }
    for (j = 0; j < k->nin; j++) {
        PyObject *o = args[2 + j];
        if (!(k->in_ndim[j] == 0 && att_real(o, &strong, &wide)) && !att_core_array(o, k, j, &strong, &wide))
            Py_RETURN_NOTIMPLEMENTED;
    }
    f32 = strong && !wide;
    tol = f32 ? att_tols_f32() : att_tols_f64();
    if (args[1] != Py_None) {
        double t;
        if (!PyFloat_CheckExact(args[1])) Py_RETURN_NOTIMPLEMENTED;
        t = PyFloat_AS_DOUBLE(args[1]);
        if (!(t >= 0 && t < 1)) Py_RETURN_NOTIMPLEMENTED;
        tol.unit = tol.rotation = t;
    }
    for (j = 0; j < k->nin; j++) {
        PyObject *o = args[2 + j];
        if (!PyArray_CheckExact(o)) {
            const double v = att_real_value(o);
            xd[j][0] = v;
            xf[j][0] = (float)v;
            if (f32 && isinf(xf[j][0]) && isfinite(v)) Py_RETURN_NOTIMPLEMENTED;
        } else if (f32) {
            ATT_GATHER(float, xf[j], (PyArrayObject *)o, k, j);
        } else {
            ATT_GATHER(double, xd[j], (PyArrayObject *)o, k, j);
        }
    }
    out = PyArray_SimpleNew(k->out_ndim, (npy_intp *)k->out_shape, f32 ? NPY_FLOAT : NPY_DOUBLE);
    if (out == NULL) return NULL;
    if (f32) {
        float *x[3] = {xf[0], xf[1], xf[2]};
        code = k->one_f32(x, (float *)PyArray_DATA((PyArrayObject *)out), tol);
    } else {
        double *x[3] = {xd[0], xd[1], xd[2]};
        code = k->one_f64(x, (double *)PyArray_DATA((PyArrayObject *)out), tol);
    }
    att_clear_range_flags();
    if (code != ATT_OK) {
        Py_DECREF(out);
        Py_RETURN_NOTIMPLEMENTED;
    }
    return out;
}

/* _call(gufunc, tol, *inputs): the gufunc with attitude.NAME's tol (None: defaults) */
static PyObject *att_call(PyObject *self, PyObject *const *args, Py_ssize_t nargs)
{
    PyObject *res;
    double t = -1.0;
    (void)self;
    if (nargs < 2) {
        PyErr_SetString(PyExc_TypeError, "_call(gufunc, tol, *inputs)");
        return NULL;
    }
    if (args[1] != Py_None) {
        t = PyFloat_AsDouble(args[1]);
        if (t == -1.0 && PyErr_Occurred()) return NULL;
        if (!(t >= 0 && t < 1)) {
            PyErr_SetString(PyExc_ValueError, "tol must be finite with 0 <= tol < 1");
            return NULL;
        }
    }
    att_tol_override = t;
    res = PyObject_Vectorcall(args[0], args + 2, (size_t)(nargs - 2), NULL);
    att_tol_override = -1.0;
    return res;
}

static PyMethodDef METHODS[] = {
    {"_one", (PyCFunction)(void (*)(void))att_one, METH_FASTCALL,
     "_one(index, tol, *inputs): one rotation, or NotImplemented (take the general path)"},
    {"_call", (PyCFunction)(void (*)(void))att_call, METH_FASTCALL,
     "_call(gufunc, tol, *inputs): the gufunc with tol (None: the defaults) for its checks"},
    {NULL, NULL, 0, NULL}
};

static struct PyModuleDef MODULE = {
    PyModuleDef_HEAD_INIT, "_attitude_ufunc",
    "The attitude kernels as NumPy generalized ufuncs (generated; see attitude.gufuncs).",
    -1, METHODS, NULL, NULL, NULL, NULL
};

PyMODINIT_FUNC PyInit__attitude_ufunc(void)
{
    PyObject *m, *names;
    int i;
    import_array();
    import_umath();
    m = PyModule_Create(&MODULE);
    if (m == NULL) return NULL;
    DomainError = PyErr_NewExceptionWithDoc("_attitude_ufunc.DomainError",
        "An input row outside the function's domain (non-finite, zero, not unit, not a rotation).",
        PyExc_ValueError, NULL);
    if (DomainError == NULL || PyModule_AddObjectRef(m, "DomainError", DomainError) < 0) goto fail;
    if (PyModule_AddStringConstant(m, "SOURCE_HASH", ATT_SOURCE_HASH) < 0) goto fail;
    names = PyList_New(0);
    if (names == NULL || PyModule_AddObject(m, "NAMES", names) < 0) { Py_XDECREF(names); goto fail; }
    for (i = 0; i < ATT_NKERNELS; i++) {
        const att_kernel *k = &KERNELS[i];
        const int nargs = k->nin + 1;
        int j;
        PyObject *uf, *name;
        for (j = 0; j < nargs; j++) {
            TYPES[i][j] = NPY_DOUBLE;
            TYPES[i][nargs + j] = NPY_FLOAT;
        }
        uf = PyUFunc_FromFuncAndDataAndSignature((PyUFuncGenericFunction *)k->loops, NULL, (char *)TYPES[i], 2,
                                                 k->nin, 1, PyUFunc_None, k->name, k->doc, 0, k->signature);
        if (uf == NULL || PyModule_AddObject(m, k->name, uf) < 0) { Py_XDECREF(uf); goto fail; }
        name = PyUnicode_FromString(k->name);
        if (name == NULL || PyList_Append(names, name) < 0) { Py_XDECREF(name); goto fail; }
        Py_DECREF(name);
    }
    return m;
fail:
    Py_DECREF(m);
    return NULL;
}
