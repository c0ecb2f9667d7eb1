/*
 * Attitude EKF measurement update with an accelerometer measuring gravity in the
 * body frame, on the generated library (double, or float with -DEKF_F32).
 *
 * Nominal state q (unit quaternion, body to navigation), error state dtheta
 * (rotation vector in the body frame, q_true = q (x) exp(dtheta/2)), 3x3
 * covariance P of dtheta.  Measurement model and its tangent Jacobian:
 *
 *   h(q) = R(q)^T g                          att_quat_inverse_rotate
 *   H    = d h(q (x) exp(dtheta/2)) / d dtheta at 0      (EKF_TANGENT_JACOBIAN)
 *
 * Update: S = H P H^T + r I, K = P H^T S^-1, q <- q boxplus K (a - h(q))
 * (att_quat_boxplus), P <- (I - K H) P (I - K H)^T + r K K^T (Joseph form).
 * Gravity observes roll and pitch only: the yaw variance stays at its prior.
 *
 * The simulated sensor is static at q_true with per-axis noise of sigma 0.05 m/s^2
 * (deterministic generator); prints H at the first state (for the test's central
 * differences), the tilt error every 25 updates, and the final state.
 *
 *   cc -std=c99 -O2 -I generated/c examples/c/ekf_gravity_update.c generated/c/attitude_f64.c -lm
 *   cc -std=c99 -O2 -DEKF_F32 -I generated/c examples/c/ekf_gravity_update.c generated/c/attitude_f32.c -lm
 */
#include <math.h>
#include <stdio.h>

#include "attitude.h"

#ifdef EKF_F32
typedef float real;
#define ATT(name) att_##name##_f32
#define LIT(x) x##F
#define SQRT sqrtf
#define ATAN2 atan2f
#else
typedef double real;
#define ATT(name) att_##name##_f64
#define LIT(x) x
#define SQRT sqrt
#define ATAN2 atan2
#endif
#define EKF_TANGENT_JACOBIAN ATT(quat_inverse_rotate_tangent_jacobian_q)

#define UPDATES 200
#define PRINT_EVERY 25

static const real G_NAV[3] = {LIT(0.0), LIT(0.0), LIT(9.81)};   /* specific force at rest, z up */
static const real SIGMA = LIT(0.05);                             /* accelerometer noise [m/s^2] */
static const real RAD_TO_DEG = LIT(57.2957795130823209);

struct ekf {
    real q[4];
    real P[9];      /* row-major covariance of dtheta [rad^2] */
};

/* ---------------------------------------------------------------- 3x3 helpers (row-major) */
static void mat_mul(const real A[9], const real B[9], real C[9], int transpose_b)
{
    int i, j, k;
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {
            real s = LIT(0.0);
            for (k = 0; k < 3; k++) {
                s += A[3 * i + k] * (transpose_b ? B[3 * j + k] : B[3 * k + j]);
            }
            C[3 * i + j] = s;
        }
    }
}

static void mat_inverse(const real A[9], real Ai[9])
{
    real c[9], det;
    int i;
    c[0] = A[4] * A[8] - A[5] * A[7];
    c[1] = A[2] * A[7] - A[1] * A[8];
    c[2] = A[1] * A[5] - A[2] * A[4];
    c[3] = A[5] * A[6] - A[3] * A[8];
    c[4] = A[0] * A[8] - A[2] * A[6];
    c[5] = A[2] * A[3] - A[0] * A[5];
    c[6] = A[3] * A[7] - A[4] * A[6];
    c[7] = A[1] * A[6] - A[0] * A[7];
    c[8] = A[0] * A[4] - A[1] * A[3];
    det = A[0] * c[0] + A[1] * c[3] + A[2] * c[6];
    for (i = 0; i < 9; i++) {
        Ai[i] = c[i] / det;
    }
}

/* ---------------------------------------------------------------- the filter */
static void gravity_model(const real q[4], real h[3], real H[9])
{
    ATT(quat_inverse_rotate)(q, G_NAV, h);
    EKF_TANGENT_JACOBIAN(q, G_NAV, H);
}

static void ekf_update(struct ekf *f, const real a[3], real r)
{
    real h[3], H[9], PHt[9], S[9], Si[9], K[9], IKH[9], T[9], KKt[9], Pn[9], dtheta[3], qn[4];
    int i, j;
    gravity_model(f->q, h, H);
    mat_mul(f->P, H, PHt, 1);                 /* P H^T */
    mat_mul(H, PHt, S, 0);                    /* H P H^T */
    for (i = 0; i < 3; i++) {
        S[4 * i] += r;
    }
    mat_inverse(S, Si);
    mat_mul(PHt, Si, K, 0);
    for (i = 0; i < 3; i++) {
        dtheta[i] = K[3 * i] * (a[0] - h[0]) + K[3 * i + 1] * (a[1] - h[1]) + K[3 * i + 2] * (a[2] - h[2]);
    }
    ATT(quat_boxplus)(f->q, dtheta, qn);
    for (i = 0; i < 4; i++) {
        f->q[i] = qn[i];
    }
    mat_mul(K, H, IKH, 0);
    for (i = 0; i < 9; i++) {
        IKH[i] = (i % 4 == 0 ? LIT(1.0) : LIT(0.0)) - IKH[i];
    }
    mat_mul(IKH, f->P, T, 0);
    mat_mul(T, IKH, Pn, 1);
    mat_mul(K, K, KKt, 1);
    for (i = 0; i < 3; i++) {
        for (j = 0; j < 3; j++) {         /* symmetric by construction, kept so in rounding */
            f->P[3 * i + j] = (Pn[3 * i + j] + Pn[3 * j + i]) / LIT(2.0) + r * KKt[3 * i + j];
        }
    }
}

/* ---------------------------------------------------------------- simulation */
static unsigned long noise_state = 12345UL;

static real noise(void)     /* approximately N(0, 1): sum of 12 uniforms minus 6 */
{
    real s = LIT(-6.0);
    int i;
    for (i = 0; i < 12; i++) {
        noise_state = (noise_state * 1103515245UL + 12345UL) & 0x7fffffffUL;
        s += (real)noise_state / (real)0x7fffffffUL;
    }
    return s;
}

/* Angle [deg] between the gravity directions in the body frame of q and of q_true. */
static real tilt_error_deg(const real q[4], const real q_true[4])
{
    real a[3], b[3], c[3];
    ATT(quat_inverse_rotate)(q, G_NAV, a);
    ATT(quat_inverse_rotate)(q_true, G_NAV, b);
    c[0] = a[1] * b[2] - a[2] * b[1];
    c[1] = a[2] * b[0] - a[0] * b[2];
    c[2] = a[0] * b[1] - a[1] * b[0];
    return RAD_TO_DEG * ATAN2(SQRT(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
                              a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

static void print_vec(const char *label, const real *x, int n)
{
    int i;
    printf("%s", label);
    for (i = 0; i < n; i++) {
        printf(" %.9e", (double)x[i]);
    }
    printf("\n");
}

int main(void)
{
    const real phi_true[3] = {LIT(0.35), LIT(-0.6), LIT(1.0)};
    const real phi_start[3] = {LIT(-0.2), LIT(0.3), LIT(0.0)};
    struct ekf f = {{LIT(1.0), LIT(0.0), LIT(0.0), LIT(0.0)}, {LIT(0.0)}};
    real q_true[4], g_body[3], a[3], h[3], H[9];
    int k, i;
    ATT(rotvec_to_quat)(phi_true, q_true);
    ATT(rotvec_to_quat)(phi_start, f.q);
    for (i = 0; i < 3; i++) {
        f.P[4 * i] = LIT(0.25);            /* (0.5 rad)^2 */
    }
    gravity_model(f.q, h, H);
    print_vec("q0", f.q, 4);
    print_vec("H0", H, 9);
    ATT(quat_inverse_rotate)(q_true, G_NAV, g_body);
    printf("tilt k=0 deg=%.6f\n", (double)tilt_error_deg(f.q, q_true));
    for (k = 1; k <= UPDATES; k++) {
        for (i = 0; i < 3; i++) {
            a[i] = g_body[i] + SIGMA * noise();
        }
        ekf_update(&f, a, SIGMA * SIGMA);
        if (k % PRINT_EVERY == 0) {
            printf("tilt k=%d deg=%.6f\n", k, (double)tilt_error_deg(f.q, q_true));
        }
    }
    print_vec("q", f.q, 4);
    print_vec("q_true", q_true, 4);
    print_vec("P", f.P, 9);
    return 0;
}
