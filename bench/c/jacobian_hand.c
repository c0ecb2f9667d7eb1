/*
 * Hand-written Jacobians in the style of Eigen-based estimation code (manif,
 * Sophus, Sola's "Quaternion kinematics for the error-state Kalman filter"),
 * double precision, for bench/jacobian_bench.py.  Row-major outputs, names
 * hand_<our kernel name>_f64 so the bench pairs them with ours.
 */
#include <math.h>

void hand_quat_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12]);
void hand_quat_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9]);
void hand_quat_inverse_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9]);
void hand_so3_right_jacobian_f64(const double phi[3], double J[9]);
void hand_so3_right_jacobian_inv_f64(const double phi[3], double J[9]);

static void rotation(const double q[4], double R[9])
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
}

static void skew(const double v[3], double S[9])
{
    S[0] = 0;     S[1] = -v[2]; S[2] = v[1];
    S[3] = v[2];  S[4] = 0;     S[5] = -v[0];
    S[6] = -v[1]; S[7] = v[0];  S[8] = 0;
}

/* d(q (x) v (x) q*)/dq = 2 [w v + u x v | (u.v) I + u v^T - v u^T - w [v]x], u = vec(q) (Sola eq. 174) */
void hand_quat_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12])
{
    const double w = q[0], u[3] = {q[1], q[2], q[3]};
    const double uv = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    const double c[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    double S[9];
    skew(v, S);
    for (int i = 0; i < 3; i++) {
        J[4 * i] = 2 * (w * v[i] + c[i]);
        for (int j = 0; j < 3; j++) {
            J[4 * i + 1 + j] = 2 * ((i == j ? uv : 0) + u[i] * v[j] - v[i] * u[j] - w * S[3 * i + j]);
        }
    }
}

/* d R(q exp(d/2)) v / dd = -R [v]x (manif: SO3::act, J_vout_R) */
void hand_quat_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9])
{
    double R[9], S[9];
    rotation(q, R);
    skew(v, S);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            J[3 * i + j] = -(R[3 * i] * S[j] + R[3 * i + 1] * S[3 + j] + R[3 * i + 2] * S[6 + j]);
        }
    }
}

/* d R(q exp(d/2))^T v / dd = [R^T v]x */
void hand_quat_inverse_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9])
{
    double R[9], h[3];
    rotation(q, R);
    for (int i = 0; i < 3; i++) {
        h[i] = R[i] * v[0] + R[3 + i] * v[1] + R[6 + i] * v[2];
    }
    skew(h, J);
}

/* I + a W + b W^2 with W = [phi]x */
static void quadratic(const double phi[3], double a, double b, double J[9])
{
    double W[9];
    skew(phi, W);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            const double W2 = W[3 * i] * W[j] + W[3 * i + 1] * W[3 + j] + W[3 * i + 2] * W[6 + j];
            J[3 * i + j] = (i == j ? 1.0 : 0.0) + a * W[3 * i + j] + b * W2;
        }
    }
}

/* manif SO3Tangent::rjac: I - (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2; I - W/2 below eps */
void hand_so3_right_jacobian_f64(const double phi[3], double J[9])
{
    const double t2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    if (t2 <= 2.220446049250313e-16) {
        quadratic(phi, -0.5, 0.0, J);
        return;
    }
    const double t = sqrt(t2);
    quadratic(phi, -(1 - cos(t)) / t2, (t - sin(t)) / (t2 * t), J);
}

/* manif SO3Tangent::rjacinv: I + W/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) W^2; I + W/2 below eps */
void hand_so3_right_jacobian_inv_f64(const double phi[3], double J[9])
{
    const double t2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    if (t2 <= 2.220446049250313e-16) {
        quadratic(phi, 0.5, 0.0, J);
        return;
    }
    const double t = sqrt(t2);
    quadratic(phi, 0.5, 1 / t2 - (1 + cos(t)) / (2 * t * sin(t)), J);
}
