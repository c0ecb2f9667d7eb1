/*
 * _attitude_ufunc.h - declarations shared by the translation units of the extension
 * _attitude_ufunc: _attitude_ufunc.c (module, tables, single-rotation entry) and
 * _attitude_ufunc_f64.c / _attitude_ufunc_f32.c (the loops of one precision, each
 * #including the generated C of its precision, so the att_* calls inline there).
 * Three units, so a parallel build compiles the precisions at the same time.
 *
 * GENERATED FILE: written by `python -m derive` from templates/ext/ufunc.h.j2
 * (SymPy 1.14.0, CasADi 3.8.2) and the SymPy derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 */
#ifndef ATT_UFUNC_H
#define ATT_UFUNC_H

#define PY_SSIZE_T_CLEAN
#include <Python.h>
#ifndef NPY_NO_DEPRECATED_API
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#endif
/* one NumPy API table for the whole extension, imported by _attitude_ufunc.c */
#define PY_ARRAY_UNIQUE_SYMBOL att_ARRAY_API
#define PY_UFUNC_UNIQUE_SYMBOL att_UFUNC_API
#ifndef ATT_MAIN_UNIT
#define NO_IMPORT_ARRAY
#define NO_IMPORT_UFUNC
#endif
#include <numpy/arrayobject.h>
#include <numpy/arrayscalars.h>
#include <numpy/ufuncobject.h>

#include <fenv.h>
#include <math.h>
#include <string.h>

#if defined(_MSC_VER)
#define ATT_TLS __declspec(thread)
#else
#define ATT_TLS __thread
#endif

/* not exported from the shared object (only PyInit__attitude_ufunc is) */
#if defined(__GNUC__)
#pragma GCC visibility push(hidden)
#endif

enum { ATT_OK = 0, ATT_NONFINITE, ATT_ZERO, ATT_NOT_UNIT, ATT_NOT_ROTATION };

/* tol of the current attitude.NAME call (< 0: the defaults); thread-local
 * because NumPy runs the loop in the calling thread (_attitude_ufunc.c) */
extern ATT_TLS double att_tol_override;

/* DomainError from inside a loop (the GIL may be released there) */
void att_raise(const char *kernel, const char *arg, int code, double tol);
/* over/underflow inside a kernel is handled by its rescaling (the NumPy package
 * ignores both too); invalid and divide-by-zero are left for NumPy to report */
void att_clear_range_flags(void);

/* ------------------------------------------------------------ fused checks */
typedef struct { double unit, rotation; } att_tols;

#define ATT_CHECKS(T, P, SQRT, FABS, ROUNDING)                                            \
/* each criterion: 1 if x passes; no early exits, so the block loops vectorise */         \
static int att_finite_##P(const T *x, int n)                                              \
{                                                                                         \
    int i, ok = 1;                                                                        \
    for (i = 0; i < n; i++) ok &= isfinite(x[i]) != 0;                                    \
    return ok;                                                                            \
}                                                                                         \
static int att_nonzero_##P(const T *x, int n)                                             \
{                                                                                         \
    int i, nz = 0;                                                                        \
    for (i = 0; i < n; i++) nz |= x[i] != 0;                                              \
    return nz;                                                                            \
}                                                                                         \
/* the bounds below in T, rounded once per loop (not per row, where the FP                \
   operations could not be hoisted past the branches) */                                  \
typedef struct { T lo2, hi2, rot2; } att_lim_##P;                                         \
static att_lim_##P att_lim_of_##P(att_tols tol)                                           \
{                                                                                         \
    att_lim_##P lim;                                                                      \
    lim.lo2 = (T)((1.0 - tol.unit) * (1.0 - tol.unit));                                   \
    lim.hi2 = (T)((1.0 + tol.unit) * (1.0 + tol.unit));                                   \
    lim.rot2 = (T)(tol.rotation * tol.rotation);                                          \
    return lim;                                                                           \
}                                                                                         \
/* (1 - tol)^2 <= |x|^2 <= (1 + tol)^2, and x / |x| (a select) unless |x|^2 is 1 to       \
   rounding (the NumPy package's _check_unit and _unit_block); x is the caller's copy */  \
static int att_unit_##P(T *x, int n, const att_lim_##P *lim)                              \
{                                                                                         \
    int i;                                                                                \
    T sq = x[0] * x[0];                                                                   \
    for (i = 1; i < n; i++) sq = sq + x[i] * x[i];                                        \
    {                                                                                     \
        const int scale = FABS(sq - (T)1) > (T)ROUNDING;                                  \
        const T nrm = SQRT(sq);                                                           \
        for (i = 0; i < n; i++) x[i] = scale ? x[i] / nrm : x[i];                         \
    }                                                                                     \
    return (sq >= lim->lo2) & (sq <= lim->hi2);                                           \
}                                                                                         \
/* det R > 0 and ||R^T R - I||_F^2 <= tol^2 (_rotation_errors, same order) */             \
static int att_rotation_##P(const T *r, const att_lim_##P *lim)                           \
{                                                                                         \
    const T det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) \
                + r[2] * (r[3] * r[7] - r[4] * r[6]);                                     \
    const T g00 = r[0] * r[0] + r[3] * r[3] + r[6] * r[6] - (T)1;                         \
    const T g11 = r[1] * r[1] + r[4] * r[4] + r[7] * r[7] - (T)1;                         \
    const T g22 = r[2] * r[2] + r[5] * r[5] + r[8] * r[8] - (T)1;                         \
    const T g01 = r[0] * r[1] + r[3] * r[4] + r[6] * r[7];                                \
    const T g02 = r[0] * r[2] + r[3] * r[5] + r[6] * r[8];                                \
    const T g12 = r[1] * r[2] + r[4] * r[5] + r[7] * r[8];                                \
    const T sq = g00 * g00 + g11 * g11 + g22 * g22                                        \
               + (T)2 * (g01 * g01 + g02 * g02 + g12 * g12);                              \
    return (det > 0) & (sq <= lim->rot2);                                                 \
}


static inline att_tols att_tols_f64(void)
{
    att_tols t = { 0.001, 1e-06 };
    if (att_tol_override >= 0) t.unit = t.rotation = att_tol_override;
    return t;
}

static inline att_tols att_tols_f32(void)
{
    att_tols t = { 0.001, 0.0001 };
    if (att_tol_override >= 0) t.unit = t.rotation = att_tol_override;
    return t;
}

/* block loops (contiguous operands): rows per block; their functions are
 * flattened (every call inlined, so the compiler vectorises across the rows:
 * the same IEEE operations per row, so the same bits) and, where GCC and glibc
 * provide ifuncs on x86-64, cloned for AVX2 (FMA stays off: -ffp-contract=off) */
#define ATT_BLOCK 32
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__)
#define ATT_VEC __attribute__((flatten, target_clones("avx2", "default")))
#elif defined(__GNUC__)
#define ATT_VEC __attribute__((flatten))
#else
#define ATT_VEC
#endif

#if defined(__GNUC__) && !defined(__clang__)
#define ATT_ROWS __attribute__((noinline, optimize("no-tree-vectorize")))
#elif defined(__GNUC__)
#define ATT_ROWS __attribute__((noinline))
#else
#define ATT_ROWS
#endif
/* the flags NumPy reports after a loop (over/underflow are cleared: the kernels rescale) */
#define ATT_FE_REPORTED (FE_INVALID | FE_DIVBYZERO)

#define ATT_LD(T, p) (*(const T *)(p))
#define ATT_ST(T, p, v) (*(T *)(p) = (v))

/* ------------------------------------------------------------ per kernel (_attitude_ufunc_PREC.c) */
void loop_skew_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_skew_f64(double **x, double *y, att_tols tol);
void loop_skew_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_skew_f32(float **x, float *y, att_tols tol);
void loop_rodrigues_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_f64(double **x, double *y, att_tols tol);
void loop_rodrigues_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_quat_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_quat_multiply_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_f64(double **x, double *y, att_tols tol);
void loop_quat_multiply_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_f32(float **x, float *y, att_tols tol);
void loop_quat_conjugate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_conjugate_f64(double **x, double *y, att_tols tol);
void loop_quat_conjugate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_conjugate_f32(float **x, float *y, att_tols tol);
void loop_quat_normalize_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_normalize_f64(double **x, double *y, att_tols tol);
void loop_quat_normalize_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_normalize_f32(float **x, float *y, att_tols tol);
void loop_quat_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_f64(double **x, double *y, att_tols tol);
void loop_quat_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_quat_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_quat_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_quat_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_quat_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_dcm_small_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_small_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_dcm_small_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_small_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rotvec_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_rotvec_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rotvec_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_rotvec_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rotvec_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyz_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyz_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzy_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzy_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxz_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxz_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzx_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzx_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxy_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxy_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyx_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyx_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xyx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyx_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xyx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyx_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xzx_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzx_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xzx_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzx_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yxy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxy_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yxy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxy_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yzy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzy_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yzy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzy_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zxz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxz_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zxz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxz_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_quat_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zyz_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyz_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zyz_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyz_f32(float **x, float *y, att_tols tol);
void loop_rpy_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_rpy_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_rpy_to_quat_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_quat_f64(double **x, double *y, att_tols tol);
void loop_rpy_to_quat_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_quat_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rpy_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rpy_f32(float **x, float *y, att_tols tol);
void loop_att_to_dcm_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_to_dcm_f64(double **x, double *y, att_tols tol);
void loop_att_to_dcm_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_to_dcm_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_att_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_att_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_att_f32(float **x, float *y, att_tols tol);
void loop_quat_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_f64(double **x, double *y, att_tols tol);
void loop_quat_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_f32(float **x, float *y, att_tols tol);
void loop_dcm_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_f64(double **x, double *y, att_tols tol);
void loop_dcm_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_f32(float **x, float *y, att_tols tol);
void loop_quat_integrate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_f64(double **x, double *y, att_tols tol);
void loop_quat_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_f32(float **x, float *y, att_tols tol);
void loop_dcm_integrate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_f64(double **x, double *y, att_tols tol);
void loop_dcm_integrate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_f32(float **x, float *y, att_tols tol);
void loop_rpy_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_rpy_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_rpy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_rpy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_f32(float **x, float *y, att_tols tol);
void loop_att_rates_to_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_f64(double **x, double *y, att_tols tol);
void loop_att_rates_to_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_f32(float **x, float *y, att_tols tol);
void loop_omega_to_att_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_f64(double **x, double *y, att_tols tol);
void loop_omega_to_att_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_f32(float **x, float *y, att_tols tol);
void loop_rotvec_derivative_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_f64(double **x, double *y, att_tols tol);
void loop_rotvec_derivative_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n1_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n1_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n2_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n2_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n2_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n2_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n3_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n3_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n3_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n3_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n4_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n4_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n4_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n4_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n5_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n5_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n5_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n5_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n6_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n6_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n6_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n6_f32(float **x, float *y, att_tols tol);
void loop_so3_right_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_right_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_left_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_left_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_right_jacobian_inv_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_inv_f64(double **x, double *y, att_tols tol);
void loop_so3_right_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_inv_f32(float **x, float *y, att_tols tol);
void loop_so3_left_jacobian_inv_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_inv_f64(double **x, double *y, att_tols tol);
void loop_so3_left_jacobian_inv_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_inv_f32(float **x, float *y, att_tols tol);
void loop_quat_boxplus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_f64(double **x, double *y, att_tols tol);
void loop_quat_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_f32(float **x, float *y, att_tols tol);
void loop_quat_boxminus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_f64(double **x, double *y, att_tols tol);
void loop_quat_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxplus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxplus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxminus_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxminus_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_f32(float **x, float *y, att_tols tol);
void loop_quat_boxminus_jacobian_q1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_jacobian_q1_f64(double **x, double *y, att_tols tol);
void loop_quat_boxminus_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_jacobian_q1_f32(float **x, float *y, att_tols tol);
void loop_quat_boxminus_jacobian_q0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_jacobian_q0_f64(double **x, double *y, att_tols tol);
void loop_quat_boxminus_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxminus_jacobian_q0_f32(float **x, float *y, att_tols tol);
void loop_quat_inverse_rotate_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_f64(double **x, double *y, att_tols tol);
void loop_quat_inverse_rotate_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_f32(float **x, float *y, att_tols tol);
void loop_quat_angle_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_f64(double **x, double *y, att_tols tol);
void loop_quat_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_f32(float **x, float *y, att_tols tol);
void loop_dcm_angle_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_f64(double **x, double *y, att_tols tol);
void loop_dcm_angle_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_f32(float **x, float *y, att_tols tol);
void loop_quat_slerp_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_f64(double **x, double *y, att_tols tol);
void loop_quat_slerp_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_f32(float **x, float *y, att_tols tol);
void loop_quat_from_two_vectors_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_f64(double **x, double *y, att_tols tol);
void loop_quat_from_two_vectors_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_f32(float **x, float *y, att_tols tol);
void loop_dcm_orthonormalize_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_orthonormalize_f64(double **x, double *y, att_tols tol);
void loop_dcm_orthonormalize_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_orthonormalize_f32(float **x, float *y, att_tols tol);
void loop_skew_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_skew_jacobian_f64(double **x, double *y, att_tols tol);
void loop_skew_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_skew_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_k_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_k_f64(double **x, double *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_k_f32(float **x, float *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_theta_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_theta_f64(double **x, double *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_theta_f32(float **x, float *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_v_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_v_f64(double **x, double *y, att_tols tol);
void loop_rodrigues_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rodrigues_rotate_jacobian_v_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_dcm_jacobian_k_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_jacobian_k_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_dcm_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_jacobian_k_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_dcm_jacobian_theta_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_jacobian_theta_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_dcm_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_dcm_jacobian_theta_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_quat_jacobian_k_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_jacobian_k_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_quat_jacobian_k_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_jacobian_k_f32(float **x, float *y, att_tols tol);
void loop_axis_angle_to_quat_jacobian_theta_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_jacobian_theta_f64(double **x, double *y, att_tols tol);
void loop_axis_angle_to_quat_jacobian_theta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_axis_angle_to_quat_jacobian_theta_f32(float **x, float *y, att_tols tol);
void loop_quat_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_multiply_jacobian_p_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_jacobian_p_f64(double **x, double *y, att_tols tol);
void loop_quat_multiply_jacobian_p_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_jacobian_p_f32(float **x, float *y, att_tols tol);
void loop_quat_multiply_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_multiply_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_multiply_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_conjugate_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_conjugate_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_conjugate_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_conjugate_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_normalize_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_normalize_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_normalize_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_normalize_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_rotate_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_rotate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_rotate_jacobian_v_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_jacobian_v_f64(double **x, double *y, att_tols tol);
void loop_quat_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_jacobian_v_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rotvec_to_dcm_small_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_small_jacobian_f64(double **x, double *y, att_tols tol);
void loop_rotvec_to_dcm_small_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_to_dcm_small_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rotvec_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rotvec_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_rotvec_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rotvec_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_rotvec_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rotvec_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xyz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xzy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yxz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yzx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zxy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zyx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xyx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xyx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xyx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_xzx_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzx_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_xzx_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_xzx_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yxy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yxy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yxy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_yzy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_yzy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_yzy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zxz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zxz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zxz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_euler_zyz_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyz_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_euler_zyz_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_euler_zyz_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rpy_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_rpy_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_rpy_to_quat_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_quat_jacobian_f64(double **x, double *y, att_tols tol);
void loop_rpy_to_quat_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_to_quat_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rpy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rpy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_rpy_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rpy_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_rpy_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_rpy_jacobian_f32(float **x, float *y, att_tols tol);
void loop_att_to_dcm_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_to_dcm_jacobian_f64(double **x, double *y, att_tols tol);
void loop_att_to_dcm_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_to_dcm_jacobian_f32(float **x, float *y, att_tols tol);
void loop_dcm_to_att_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_att_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_to_att_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_to_att_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_derivative_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_derivative_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_derivative_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_quat_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_dcm_derivative_jacobian_R_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_jacobian_R_f64(double **x, double *y, att_tols tol);
void loop_dcm_derivative_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_jacobian_R_f32(float **x, float *y, att_tols tol);
void loop_dcm_derivative_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_dcm_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_quat_integrate_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_integrate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_integrate_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_quat_integrate_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_quat_integrate_jacobian_dt_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_dt_f64(double **x, double *y, att_tols tol);
void loop_quat_integrate_jacobian_dt_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_integrate_jacobian_dt_f32(float **x, float *y, att_tols tol);
void loop_dcm_integrate_jacobian_R_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_R_f64(double **x, double *y, att_tols tol);
void loop_dcm_integrate_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_R_f32(float **x, float *y, att_tols tol);
void loop_dcm_integrate_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_dcm_integrate_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_dcm_integrate_jacobian_dt_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_dt_f64(double **x, double *y, att_tols tol);
void loop_dcm_integrate_jacobian_dt_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_integrate_jacobian_dt_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_xyz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_xzy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_yxz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_yzx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_zxy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_zyx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_xyx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xyx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xyx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xyx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_xzx_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_xzx_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_xzx_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_xzx_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_yxy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yxy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yxy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yxy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_yzy_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_yzy_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_yzy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_yzy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_zxz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zxz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zxz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zxz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_jacobian_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_jacobian_rates_f64(double **x, double *y, att_tols tol);
void loop_euler_zyz_rates_to_omega_jacobian_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_euler_zyz_rates_to_omega_jacobian_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_jacobian_angles_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_jacobian_angles_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_jacobian_angles_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_jacobian_angles_f32(float **x, float *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_euler_zyz_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_euler_zyz_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_rpy_rates_to_omega_jacobian_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_jacobian_rpy_f64(double **x, double *y, att_tols tol);
void loop_rpy_rates_to_omega_jacobian_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_jacobian_rpy_f32(float **x, float *y, att_tols tol);
void loop_rpy_rates_to_omega_jacobian_rpy_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_jacobian_rpy_rates_f64(double **x, double *y, att_tols tol);
void loop_rpy_rates_to_omega_jacobian_rpy_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rpy_rates_to_omega_jacobian_rpy_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_rpy_rates_jacobian_rpy_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_jacobian_rpy_f64(double **x, double *y, att_tols tol);
void loop_omega_to_rpy_rates_jacobian_rpy_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_jacobian_rpy_f32(float **x, float *y, att_tols tol);
void loop_omega_to_rpy_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_rpy_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_rpy_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_att_rates_to_omega_jacobian_att_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_jacobian_att_f64(double **x, double *y, att_tols tol);
void loop_att_rates_to_omega_jacobian_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_jacobian_att_f32(float **x, float *y, att_tols tol);
void loop_att_rates_to_omega_jacobian_att_rates_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_jacobian_att_rates_f64(double **x, double *y, att_tols tol);
void loop_att_rates_to_omega_jacobian_att_rates_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_att_rates_to_omega_jacobian_att_rates_f32(float **x, float *y, att_tols tol);
void loop_omega_to_att_rates_jacobian_att_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_jacobian_att_f64(double **x, double *y, att_tols tol);
void loop_omega_to_att_rates_jacobian_att_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_jacobian_att_f32(float **x, float *y, att_tols tol);
void loop_omega_to_att_rates_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_omega_to_att_rates_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_omega_to_att_rates_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_rotvec_derivative_jacobian_phi_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_jacobian_phi_f64(double **x, double *y, att_tols tol);
void loop_rotvec_derivative_jacobian_phi_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_jacobian_phi_f32(float **x, float *y, att_tols tol);
void loop_rotvec_derivative_jacobian_omega_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_jacobian_omega_f64(double **x, double *y, att_tols tol);
void loop_rotvec_derivative_jacobian_omega_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_rotvec_derivative_jacobian_omega_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n1_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n1_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n1_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n1_jacobian_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n2_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n2_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n2_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n2_jacobian_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n3_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n3_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n3_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n3_jacobian_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n4_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n4_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n4_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n4_jacobian_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n5_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n5_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n5_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n5_jacobian_f32(float **x, float *y, att_tols tol);
void loop_coning_rotvec_n6_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n6_jacobian_f64(double **x, double *y, att_tols tol);
void loop_coning_rotvec_n6_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_coning_rotvec_n6_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_right_jacobian_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_right_jacobian_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_left_jacobian_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_left_jacobian_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_right_jacobian_inv_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_inv_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_right_jacobian_inv_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_right_jacobian_inv_jacobian_f32(float **x, float *y, att_tols tol);
void loop_so3_left_jacobian_inv_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_inv_jacobian_f64(double **x, double *y, att_tols tol);
void loop_so3_left_jacobian_inv_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_so3_left_jacobian_inv_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_boxplus_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_boxplus_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_boxplus_jacobian_dtheta_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_jacobian_dtheta_f64(double **x, double *y, att_tols tol);
void loop_quat_boxplus_jacobian_dtheta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_boxplus_jacobian_dtheta_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxplus_jacobian_R_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_jacobian_R_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxplus_jacobian_R_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_jacobian_R_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxplus_jacobian_dtheta_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_jacobian_dtheta_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxplus_jacobian_dtheta_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxplus_jacobian_dtheta_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxminus_jacobian_R1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_jacobian_R1_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxminus_jacobian_R1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_jacobian_R1_f32(float **x, float *y, att_tols tol);
void loop_dcm_boxminus_jacobian_R0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_jacobian_R0_f64(double **x, double *y, att_tols tol);
void loop_dcm_boxminus_jacobian_R0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_boxminus_jacobian_R0_f32(float **x, float *y, att_tols tol);
void loop_quat_inverse_rotate_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_inverse_rotate_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_inverse_rotate_jacobian_v_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_jacobian_v_f64(double **x, double *y, att_tols tol);
void loop_quat_inverse_rotate_jacobian_v_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_jacobian_v_f32(float **x, float *y, att_tols tol);
void loop_quat_angle_jacobian_q0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_jacobian_q0_f64(double **x, double *y, att_tols tol);
void loop_quat_angle_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_jacobian_q0_f32(float **x, float *y, att_tols tol);
void loop_quat_angle_jacobian_q1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_jacobian_q1_f64(double **x, double *y, att_tols tol);
void loop_quat_angle_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_angle_jacobian_q1_f32(float **x, float *y, att_tols tol);
void loop_dcm_angle_jacobian_R0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_jacobian_R0_f64(double **x, double *y, att_tols tol);
void loop_dcm_angle_jacobian_R0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_jacobian_R0_f32(float **x, float *y, att_tols tol);
void loop_dcm_angle_jacobian_R1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_jacobian_R1_f64(double **x, double *y, att_tols tol);
void loop_dcm_angle_jacobian_R1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_angle_jacobian_R1_f32(float **x, float *y, att_tols tol);
void loop_quat_slerp_jacobian_q0_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_q0_f64(double **x, double *y, att_tols tol);
void loop_quat_slerp_jacobian_q0_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_q0_f32(float **x, float *y, att_tols tol);
void loop_quat_slerp_jacobian_q1_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_q1_f64(double **x, double *y, att_tols tol);
void loop_quat_slerp_jacobian_q1_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_q1_f32(float **x, float *y, att_tols tol);
void loop_quat_slerp_jacobian_t_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_t_f64(double **x, double *y, att_tols tol);
void loop_quat_slerp_jacobian_t_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_slerp_jacobian_t_f32(float **x, float *y, att_tols tol);
void loop_quat_from_two_vectors_jacobian_a_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_jacobian_a_f64(double **x, double *y, att_tols tol);
void loop_quat_from_two_vectors_jacobian_a_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_jacobian_a_f32(float **x, float *y, att_tols tol);
void loop_quat_from_two_vectors_jacobian_b_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_jacobian_b_f64(double **x, double *y, att_tols tol);
void loop_quat_from_two_vectors_jacobian_b_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_from_two_vectors_jacobian_b_f32(float **x, float *y, att_tols tol);
void loop_dcm_orthonormalize_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_orthonormalize_jacobian_f64(double **x, double *y, att_tols tol);
void loop_dcm_orthonormalize_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_dcm_orthonormalize_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_dcm_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_dcm_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_dcm_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_rotate_tangent_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_tangent_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_rotate_tangent_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_rotate_tangent_jacobian_q_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rotvec_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rotvec_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rotvec_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyz_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyz_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzy_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzy_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxz_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxz_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzx_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzx_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxy_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxy_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyx_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyx_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xyx_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xyx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xyx_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_xzx_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_xzx_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_xzx_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yxy_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yxy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yxy_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_yzy_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_yzy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_yzy_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zxz_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zxz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zxz_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_euler_zyz_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_euler_zyz_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_euler_zyz_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_to_rpy_tangent_jacobian_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_tangent_jacobian_f64(double **x, double *y, att_tols tol);
void loop_quat_to_rpy_tangent_jacobian_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_to_rpy_tangent_jacobian_f32(float **x, float *y, att_tols tol);
void loop_quat_inverse_rotate_tangent_jacobian_q_f64(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_tangent_jacobian_q_f64(double **x, double *y, att_tols tol);
void loop_quat_inverse_rotate_tangent_jacobian_q_f32(char **args, const npy_intp *dims, const npy_intp *steps, void *data);
int one_quat_inverse_rotate_tangent_jacobian_q_f32(float **x, float *y, att_tols tol);

#if defined(__GNUC__)
#pragma GCC visibility pop
#endif

#endif
