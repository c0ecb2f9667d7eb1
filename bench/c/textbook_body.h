/*
 * Textbook implementations of the seed's formulas, written the way they are
 * usually typed in: acos / asin / atan2 of the printed expressions, a guard
 * for the zero angle only, no series, no branch for 180 degrees.
 *
 * Included twice by textbook.c: T = double, F(name) = tb_name_f64, M(fn) = fn;
 * T = float, F(name) = tb_name_f32, M(fn) = fnf.  Same signatures as the
 * generated att_NAME_PREC functions (inputs first, outputs last, row-major R).
 */

static T F(clamp1)(T x) { return x > (T)1 ? (T)1 : (x < (T)-1 ? (T)-1 : x); }

/* [v]x, seed eq. (41) */
void F(skew)(const T v[3], T S[9])
{
    S[0] = 0;     S[1] = -v[2]; S[2] = v[1];
    S[3] = v[2];  S[4] = 0;     S[5] = -v[0];
    S[6] = -v[1]; S[7] = v[0];  S[8] = 0;
}

/* v cos(t) + (1 - cos(t)) (v.k) k + sin(t) k x v, seed eq. (10) */
void F(rodrigues_rotate)(const T k[3], T theta, const T v[3], T out[3])
{
    T c = M(cos)(theta), s = M(sin)(theta);
    T kv = k[0] * v[0] + k[1] * v[1] + k[2] * v[2];
    T cx = k[1] * v[2] - k[2] * v[1], cy = k[2] * v[0] - k[0] * v[2], cz = k[0] * v[1] - k[1] * v[0];
    out[0] = v[0] * c + (1 - c) * kv * k[0] + s * cx;
    out[1] = v[1] * c + (1 - c) * kv * k[1] + s * cy;
    out[2] = v[2] * c + (1 - c) * kv * k[2] + s * cz;
}

/* c I + (1 - c) k k^T + s [k]x, seed eq. (2) */
void F(axis_angle_to_dcm)(const T k[3], T theta, T R[9])
{
    T c = M(cos)(theta), s = M(sin)(theta), d = 1 - c;
    R[0] = c + d * k[0] * k[0];        R[1] = d * k[0] * k[1] - s * k[2]; R[2] = d * k[0] * k[2] + s * k[1];
    R[3] = d * k[1] * k[0] + s * k[2]; R[4] = c + d * k[1] * k[1];        R[5] = d * k[1] * k[2] - s * k[0];
    R[6] = d * k[2] * k[0] - s * k[1]; R[7] = d * k[2] * k[1] + s * k[0]; R[8] = c + d * k[2] * k[2];
}

/* [cos(t/2), k sin(t/2)], seed eqs. (29)-(30) */
void F(axis_angle_to_quat)(const T k[3], T theta, T q[4])
{
    T s = M(sin)(theta / 2);
    q[0] = M(cos)(theta / 2);
    q[1] = k[0] * s; q[2] = k[1] * s; q[3] = k[2] * s;
}

/* seed eq. (31) with the sign of entry (2,3) corrected */
void F(quat_to_dcm)(const T q[4], T R[9])
{
    T w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = w * w + x * x - y * y - z * z; R[1] = 2 * (x * y - w * z);         R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);         R[4] = w * w - x * x + y * y - z * z; R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);         R[7] = 2 * (y * z + w * x);         R[8] = w * w - x * x - y * y + z * z;
}

/* Hamilton product, seed eq. (32) */
void F(quat_multiply)(const T p[4], const T q[4], T r[4])
{
    r[0] = p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3];
    r[1] = p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2];
    r[2] = p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1];
    r[3] = p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0];
}

void F(quat_conjugate)(const T q[4], T qc[4])
{
    qc[0] = q[0]; qc[1] = -q[1]; qc[2] = -q[2]; qc[3] = -q[3];
}

void F(quat_normalize)(const T q[4], T qn[4])
{
    T n = M(sqrt)(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    qn[0] = q[0] / n; qn[1] = q[1] / n; qn[2] = q[2] / n; qn[3] = q[3] / n;
}

/* sandwich product q (x) [0, v] (x) q*, seed eq. (33) */
void F(quat_rotate)(const T q[4], const T v[3], T out[3])
{
    T pv[4] = {0, v[0], v[1], v[2]}, t[4], qc[4], r[4];
    F(quat_multiply)(q, pv, t);
    F(quat_conjugate)(q, qc);
    F(quat_multiply)(t, qc, r);
    out[0] = r[1]; out[1] = r[2]; out[2] = r[3];
}

/* trace formula only: w = sqrt(1 + tr) / 2, v = vee(R - R^T) / (4 w) */
void F(dcm_to_quat)(const T R[9], T q[4])
{
    T w = M(sqrt)(1 + R[0] + R[4] + R[8]) / 2;
    q[0] = w;
    q[1] = (R[7] - R[5]) / (4 * w);
    q[2] = (R[2] - R[6]) / (4 * w);
    q[3] = (R[3] - R[1]) / (4 * w);
}

/* [cos(t/2), sin(t/2) phi / t], t = |phi|, seed eqs. (29)-(30) */
void F(rotvec_to_quat)(const T phi[3], T q[4])
{
    T t = M(sqrt)(phi[0] * phi[0] + phi[1] * phi[1] + phi[2] * phi[2]);
    if (t == 0) { q[0] = 1; q[1] = q[2] = q[3] = 0; return; }
    T s = M(sin)(t / 2) / t;
    q[0] = M(cos)(t / 2);
    q[1] = s * phi[0]; q[2] = s * phi[1]; q[3] = s * phi[2];
}

/* I + sin(t)/t [phi]x + (1 - cos(t))/t^2 [phi]x^2, seed eq. (24) */
void F(rotvec_to_dcm)(const T phi[3], T R[9])
{
    T x = phi[0], y = phi[1], z = phi[2];
    T t2 = x * x + y * y + z * z, t = M(sqrt)(t2);
    T a = t == 0 ? 1 : M(sin)(t) / t, b = t == 0 ? (T)0.5 : (1 - M(cos)(t)) / t2;
    R[0] = 1 - b * (y * y + z * z); R[1] = -a * z + b * x * y;    R[2] = a * y + b * x * z;
    R[3] = a * z + b * x * y;       R[4] = 1 - b * (x * x + z * z); R[5] = -a * x + b * y * z;
    R[6] = -a * y + b * x * z;      R[7] = a * x + b * y * z;     R[8] = 1 - b * (x * x + y * y);
}

/* I + [phi]x, first order */
void F(rotvec_to_dcm_small)(const T phi[3], T R[9])
{
    R[0] = 1;       R[1] = -phi[2]; R[2] = phi[1];
    R[3] = phi[2];  R[4] = 1;       R[5] = -phi[0];
    R[6] = -phi[1]; R[7] = phi[0];  R[8] = 1;
}

/* 2 acos(w) v / |v| (w >= 0 taken) */
void F(quat_to_rotvec)(const T q[4], T phi[3])
{
    T sg = q[0] < 0 ? (T)-1 : (T)1;
    T n = M(sqrt)(q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (n == 0) { phi[0] = phi[1] = phi[2] = 0; return; }
    T f = sg * 2 * M(acos)(F(clamp1)(sg * q[0])) / n;
    phi[0] = f * q[1]; phi[1] = f * q[2]; phi[2] = f * q[3];
}

/* t = acos((tr - 1) / 2), phi = t / (2 sin t) vee(R - R^T) */
void F(dcm_to_rotvec)(const T R[9], T phi[3])
{
    T t = M(acos)(F(clamp1)((R[0] + R[4] + R[8] - 1) / 2));
    if (t == 0) { phi[0] = phi[1] = phi[2] = 0; return; }
    T f = t / (2 * M(sin)(t));
    phi[0] = f * (R[7] - R[5]); phi[1] = f * (R[2] - R[6]); phi[2] = f * (R[3] - R[1]);
}

/* R = Rz(yaw) Ry(pitch) Rx(roll), expanded (seed eq. 34's sequence) */
static void F(zyx_dcm)(T yaw, T pitch, T roll, T R[9])
{
    T cy = M(cos)(yaw), sy = M(sin)(yaw), cp = M(cos)(pitch), sp = M(sin)(pitch);
    T cr = M(cos)(roll), sr = M(sin)(roll);
    R[0] = cy * cp; R[1] = cy * sp * sr - sy * cr; R[2] = cy * sp * cr + sy * sr;
    R[3] = sy * cp; R[4] = sy * sp * sr + cy * cr; R[5] = sy * sp * cr - cy * sr;
    R[6] = -sp;     R[7] = cp * sr;                R[8] = cp * cr;
}

static void F(zyx_quat)(T yaw, T pitch, T roll, T q[4])
{
    T cy = M(cos)(yaw / 2), sy = M(sin)(yaw / 2), cp = M(cos)(pitch / 2), sp = M(sin)(pitch / 2);
    T cr = M(cos)(roll / 2), sr = M(sin)(roll / 2);
    q[0] = cr * cp * cy + sr * sp * sy;
    q[1] = sr * cp * cy - cr * sp * sy;
    q[2] = cr * sp * cy + sr * cp * sy;
    q[3] = cr * cp * sy - sr * sp * cy;
}

/* seed eq. (34): roll, pitch, yaw from q with atan2 / asin */
static void F(quat_zyx)(const T q[4], T *yaw, T *pitch, T *roll)
{
    T w = q[0], x = q[1], y = q[2], z = q[3];
    *roll = M(atan2)(2 * (w * x + y * z), w * w - x * x - y * y + z * z);
    *pitch = M(asin)(F(clamp1)(2 * (w * y - x * z)));
    *yaw = M(atan2)(2 * (w * z + x * y), w * w + x * x - y * y - z * z);
}

static void F(dcm_zyx)(const T R[9], T *yaw, T *pitch, T *roll)
{
    *yaw = M(atan2)(R[3], R[0]);
    *pitch = M(asin)(F(clamp1)(-R[6]));
    *roll = M(atan2)(R[7], R[8]);
}

void F(euler_zyx_to_dcm)(const T a[3], T R[9]) { F(zyx_dcm)(a[0], a[1], a[2], R); }
void F(euler_zyx_to_quat)(const T a[3], T q[4]) { F(zyx_quat)(a[0], a[1], a[2], q); }
void F(quat_to_euler_zyx)(const T q[4], T a[3]) { F(quat_zyx)(q, &a[0], &a[1], &a[2]); }
void F(dcm_to_euler_zyx)(const T R[9], T a[3]) { F(dcm_zyx)(R, &a[0], &a[1], &a[2]); }
void F(rpy_to_dcm)(const T rpy[3], T R[9]) { F(zyx_dcm)(rpy[2], rpy[1], rpy[0], R); }
void F(rpy_to_quat)(const T rpy[3], T q[4]) { F(zyx_quat)(rpy[2], rpy[1], rpy[0], q); }
void F(quat_to_rpy)(const T q[4], T rpy[3]) { F(quat_zyx)(q, &rpy[2], &rpy[1], &rpy[0]); }
void F(dcm_to_rpy)(const T R[9], T rpy[3]) { F(dcm_zyx)(R, &rpy[2], &rpy[1], &rpy[0]); }

/* seed eq. (35): C_b^n of att = [pitch theta, roll gamma, yaw psi] */
void F(att_to_dcm)(const T att[3], T R[9])
{
    T ct = M(cos)(att[0]), st = M(sin)(att[0]), cg = M(cos)(att[1]), sg = M(sin)(att[1]);
    T cp = M(cos)(att[2]), sp = M(sin)(att[2]);
    R[0] = cg * cp - st * sg * sp; R[1] = -ct * sp; R[2] = sg * cp + st * cg * sp;
    R[3] = cg * sp + st * sg * cp; R[4] = ct * cp;  R[5] = sg * sp - st * cg * cp;
    R[6] = -ct * sg;               R[7] = st;       R[8] = ct * cg;
}

/* inverse of eq. (35): theta = asin(C32), gamma = atan2(-C31, C33), psi = atan2(-C12, C22) */
void F(dcm_to_att)(const T R[9], T att[3])
{
    att[0] = M(asin)(F(clamp1)(R[7]));
    att[1] = M(atan2)(-R[6], R[8]);
    att[2] = M(atan2)(-R[1], R[4]);
}
