/*
 * manif / Sophus / Eigen-style hand code for the SO(3) toolkit (issue 12
 * benchmark competitors): the textbook formulas with the small-angle guards
 * those libraries use (theta^2 <= eps with eps = 1e-10 in double, 1e-5 in float,
 * as manif's Constants<T>::eps; Sophus' exp/log Taylor terms below it; Eigen's
 * Quaternion::slerp with its 1 - epsilon linear fallback).
 *
 * Included twice by textbook_so3.c (both_precisions.h): T = double / float,
 * F(name) = tb_name_f64 / tb_name_f32, M(fn) = fn / fnf.  Same signatures as
 * the generated att_NAME_PREC functions.
 */
#define EPS_SO3 ((T)(sizeof(T) == 8 ? 1e-10 : 1e-5))

static void F(hat2)(const T p[3], T W[9], T W2[9])
{
    T S[9] = {0, -p[2], p[1], p[2], 0, -p[0], -p[1], p[0], 0};
    for (int i = 0; i < 9; i++) W[i] = S[i];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
            W2[3 * i + j] = S[3 * i] * S[j] + S[3 * i + 1] * S[3 + j] + S[3 * i + 2] * S[6 + j];
}

/* manif SO3Tangent::rjac: I - (1 - cos t)/t^2 W + (t - sin t)/t^3 W^2 */
void F(so3_right_jacobian)(const T phi[3], T J[9])
{
    T W[9], W2[9], t2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    F(hat2)(phi, W, W2);
    if (t2 <= EPS_SO3) {
        for (int i = 0; i < 9; i++) J[i] = (i % 4 == 0) - (T)0.5 * W[i];
        return;
    }
    T t = M(sqrt)(t2), a = (1 - M(cos)(t)) / t2, b = (t - M(sin)(t)) / (t2 * t);
    for (int i = 0; i < 9; i++) J[i] = (i % 4 == 0) - a * W[i] + b * W2[i];
}

/* manif SO3Tangent::rjacinv: I + W/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) W^2 */
void F(so3_right_jacobian_inv)(const T phi[3], T J[9])
{
    T W[9], W2[9], t2 = phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2];
    F(hat2)(phi, W, W2);
    if (t2 <= EPS_SO3) {
        for (int i = 0; i < 9; i++) J[i] = (i % 4 == 0) + (T)0.5 * W[i];
        return;
    }
    T t = M(sqrt)(t2), c = 1 / t2 - (1 + M(cos)(t)) / (2 * t * M(sin)(t));
    for (int i = 0; i < 9; i++) J[i] = (i % 4 == 0) + (T)0.5 * W[i] + c * W2[i];
}

static void F(qmul)(const T p[4], const T q[4], T r[4])
{
    r[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    r[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
    r[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
    r[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
}

/* Sophus SO3::exp: Taylor terms below theta^2 < eps^2, else cos(t/2), sin(t/2)/t */
static void F(qexp)(const T p[3], T e[4])
{
    T t2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2], re, im;
    if (t2 < EPS_SO3 * EPS_SO3) {
        re = 1 - t2 / 8 + t2 * t2 / 384;
        im = (T)0.5 - t2 / 48 + t2 * t2 / 3840;
    } else {
        T t = M(sqrt)(t2);
        re = M(cos)(t / 2);
        im = M(sin)(t / 2) / t;
    }
    e[0] = re; e[1] = im * p[0]; e[2] = im * p[1]; e[3] = im * p[2];
}

void F(quat_boxplus)(const T q[4], const T dtheta[3], T qp[4])
{
    T e[4];
    F(qexp)(dtheta, e);
    F(qmul)(q, e, qp);
}

/* Sophus SO3::log: 2 atan(n / w) / n, its series below n^2 < eps^2, +-pi/n at w ~ 0 */
void F(quat_boxminus)(const T q1[4], const T q0[4], T dtheta[3])
{
    T c[4] = {q0[0], -q0[1], -q0[2], -q0[3]}, d[4], f;
    F(qmul)(c, q1, d);
    T n2 = d[1] * d[1] + d[2] * d[2] + d[3] * d[3], w = d[0];
    if (n2 < EPS_SO3 * EPS_SO3) {
        f = 2 / w - (T)2 / 3 * n2 / (w * w * w);
    } else {
        T n = M(sqrt)(n2);
        if (M(fabs)(w) < EPS_SO3)
            f = (w > 0 ? (T)3.14159265358979323846 : -(T)3.14159265358979323846) / n;
        else
            f = 2 * M(atan)(n / w) / n;
    }
    dtheta[0] = f * d[1]; dtheta[1] = f * d[2]; dtheta[2] = f * d[3];
}

/* Eigen Quaternion::slerp: acos of |q0 . q1|, linear blend above 1 - epsilon */
void F(quat_slerp)(const T q0[4], const T q1[4], T t, T q[4])
{
    const T one = (T)1 - (sizeof(T) == 8 ? (T)2.220446049250313e-16 : (T)1.1920929e-7);
    T d = q0[0] * q1[0] + q0[1] * q1[1] + q0[2] * q1[2] + q0[3] * q1[3], ad = M(fabs)(d), s0, s1;
    if (ad >= one) {
        s0 = 1 - t;
        s1 = t;
    } else {
        T th = M(acos)(ad), st = M(sin)(th);
        s0 = M(sin)((1 - t) * th) / st;
        s1 = M(sin)(t * th) / st;
    }
    if (d < 0) s1 = -s1;
    for (int i = 0; i < 4; i++) q[i] = s0 * q0[i] + s1 * q1[i];
}
#undef EPS_SO3
