/*
 * test_attitude.c - stand-alone C99 test of generated/c/attitude.{h,c}.
 *
 * No framework, no Python: known vectors and round trips in both precisions.
 * Every expected value is derived by hand in this file (exact rotations:
 * quarter and half turns, integer quaternion products, elementary rotation
 * matrices and quaternions multiplied out here in double), never taken from
 * the generator. The checks are written once in attitude_cases.inc and
 * instantiated for double (_f64) and float (_f32).
 *
 * Build: cc -std=c99 -I generated/c tests/c/test_attitude.c generated/c/attitude_f64.c generated/c/attitude_f32.c -lm
 * Run:   ./a.out [-v]     (-v prints every check with its error in eps)
 * Last line of output: "N passed, M failed"; exit status 1 if M > 0.
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "attitude.h"

#define PI 3.14159265358979323846
#define CAT(a, b) a##b
#define XCAT(a, b) CAT(a, b)

static int n_passed = 0;
static int n_failed = 0;
static int verbose = 0;

/* ------------------------------------------------------------ bookkeeping */

static void record(int ok, const char *prec, const char *what, double err, double eps)
{
    if (ok) {
        n_passed++;
    } else {
        n_failed++;
    }
    if (!ok || verbose) {
        printf("%s %s %s: error %.3g eps\n", ok ? "ok  " : "FAIL", prec, what, err / eps);
    }
}

static void print_pair(const double *got, const double *want, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        printf("    [%d] got % .17g  want % .17g\n", i, got[i], want[i]);
    }
}

static double max_abs_diff(const double *a, const double *b, int n)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; i++) {
        const double d = fabs(a[i] - b[i]);
        m = d > m ? d : m;
    }
    return m;
}

/* |got - want| <= tol element-wise (tol = 0: bit-exact up to the sign of zero). */
static void check_close(const char *prec, const char *what, const double *got,
                        const double *want, int n, double tol, double eps)
{
    const double err = max_abs_diff(got, want, n);
    const int ok = err <= tol;
    record(ok, prec, what, err, eps);
    if (!ok) {
        print_pair(got, want, n);
    }
}

/* Quaternions: q and -q are the same rotation. */
static void check_quat_sign(const char *prec, const char *what, const double *got,
                            const double *want, double tol, double eps)
{
    double neg[4];
    int i;
    for (i = 0; i < 4; i++) {
        neg[i] = -want[i];
    }
    if (max_abs_diff(got, neg, 4) < max_abs_diff(got, want, 4)) {
        check_close(prec, what, got, neg, 4, tol, eps);
    } else {
        check_close(prec, what, got, want, 4, tol, eps);
    }
}

static void check_true(const char *prec, const char *what, int cond)
{
    record(cond, prec, what, 0.0, 1.0);
}

/* ------------------------------------------- hand-derived references (double) */

/* Active right-handed rotation about axis a (0 = x, 1 = y, 2 = z), from its
 * cosine and sine, row-major: e.g. R_z = [c -s 0; s c 0; 0 0 1]. */
static void elementary_dcm(int axis, double c, double s, double M[9])
{
    const int i = (axis + 1) % 3;
    const int j = (axis + 2) % 3;
    memset(M, 0, 9 * sizeof M[0]);
    M[3 * axis + axis] = 1.0;
    M[3 * i + i] = c;
    M[3 * j + j] = c;
    M[3 * i + j] = -s;
    M[3 * j + i] = s;
}

/* q_a(t) = [cos(t/2), sin(t/2) e_a]. */
static void elementary_quat(int axis, double t, double q[4])
{
    memset(q, 0, 4 * sizeof q[0]);
    q[0] = cos(0.5 * t);
    q[1 + axis] = sin(0.5 * t);
}

static void matmul3(const double A[9], const double B[9], double C[9])
{
    double T[9];
    int i, j, k;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            double acc = 0.0;
            for (k = 0; k < 3; k++) {
                acc += A[3 * i + k] * B[3 * k + j];
            }
            T[3 * i + j] = acc;
        }
    }
    memcpy(C, T, sizeof T);
}

/* Hamilton product [p0 q0 - pv.qv, p0 qv + q0 pv + pv x qv]. */
static void hamilton(const double p[4], const double q[4], double r[4])
{
    double t[4];
    t[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    t[1] = p[0] * q[1] + q[0] * p[1] + p[2] * q[3] - p[3] * q[2];
    t[2] = p[0] * q[2] + q[0] * p[2] + p[3] * q[1] - p[1] * q[3];
    t[3] = p[0] * q[3] + q[0] * p[3] + p[1] * q[2] - p[2] * q[1];
    memcpy(r, t, sizeof t);
}

/* R = R_a1(t1) R_a2(t2) R_a3(t3) (intrinsic sequence a1 a2 a3). */
static void sequence_dcm(const int axes[3], const double t[3], double R[9])
{
    double M[9];
    int k;
    elementary_dcm(axes[0], cos(t[0]), sin(t[0]), R);
    for (k = 1; k < 3; k++) {
        elementary_dcm(axes[k], cos(t[k]), sin(t[k]), M);
        matmul3(R, M, R);
    }
}

static void sequence_quat(const int axes[3], const double t[3], double q[4])
{
    double e[4];
    int k;
    elementary_quat(axes[0], t[0], q);
    for (k = 1; k < 3; k++) {
        elementary_quat(axes[k], t[k], e);
        hamilton(q, e, q);
    }
}

/* Exact gimbal-lock DCM: R_a1(t1) M R_a3(t3), M the middle rotation given by
 * its exact cosine and sine (0/+-1). */
static void lock_dcm(const int axes[3], double t1, double c2, double s2, double t3, double R[9])
{
    double M[9];
    elementary_dcm(axes[0], cos(t1), sin(t1), R);
    elementary_dcm(axes[1], c2, s2, M);
    matmul3(R, M, R);
    elementary_dcm(axes[2], cos(t3), sin(t3), M);
    matmul3(R, M, R);
}

/* R(q) by the sandwich product, column j = q (x) [0, e_j] (x) q*. */
static void sandwich_dcm(const double q[4], double R[9])
{
    const double qc[4] = {q[0], -q[1], -q[2], -q[3]};
    int j;
    for (j = 0; j < 3; j++) {
        double e[4] = {0.0, 0.0, 0.0, 0.0};
        double t[4];
        e[1 + j] = 1.0;
        hamilton(q, e, t);
        hamilton(t, qc, t);
        R[0 + j] = t[1];
        R[3 + j] = t[2];
        R[6 + j] = t[3];
    }
}

static double norm3(const double v[3])
{
    return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/* Angles inside the documented output ranges, away from gimbal lock. */
static const double tait_bryan_angles[3][3] = {{0.3, -0.4, 0.5}, {-2.5, 1.2, 3.0}, {2.0, -1.3, -0.7}};
static const double proper_angles[3][3] = {{0.3, 0.4, 0.5}, {-2.5, 2.8, 3.0}, {2.0, 1.3, -0.7}};

static double wrap_pi(double a)
{
    while (a > PI) {
        a -= 2.0 * PI;
    }
    while (a <= -PI) {
        a += 2.0 * PI;
    }
    return a;
}

/* ------------------------------------------------ the cases, per precision */

#define REAL double
#define SFX _f64
#define PREC "f64"
#define EPS DBL_EPSILON
#define TINY 1e-300
#define TOL_ALG 4  /* tolerances in eps: algebra, single conversions */
#define TOL_DCM 8  /* composed DCMs / quaternions, recomposed rotations */
#define TOL_ANG 16 /* extracted angles and rotation vectors */
#include "attitude_cases.inc"
#undef REAL
#undef SFX
#undef PREC
#undef EPS
#undef TINY
#undef TOL_ALG
#undef TOL_DCM
#undef TOL_ANG

#define REAL float
#define SFX _f32
#define PREC "f32"
#define EPS ((double)FLT_EPSILON)
#define TINY 1e-30 /* 1e-300 underflows in float; 1e-30 is far below the Taylor switch */
#define TOL_ALG 4
#define TOL_DCM 8
#define TOL_ANG 16
#include "attitude_cases.inc"

int main(int argc, char **argv)
{
    verbose = argc > 1 && strcmp(argv[1], "-v") == 0;
    run_all_f64();
    run_all_f32();
    printf("%d passed, %d failed\n", n_passed, n_failed);
    return n_failed == 0 ? 0 : 1;
}
