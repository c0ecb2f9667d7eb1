/*
 * attitude_f32.c - 3-D attitude transformations in C99, the float functions
 * att_*_f32 (declared in attitude.h).
 *
 * GENERATED FILE: written by `python -m derive` from
 * templates/c/attitude_prec.c.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
 * derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Self-contained: the functions here call only each other and <math.h>, so a
 * build that needs one precision compiles this file alone (attitude_f64.c holds
 * the other precision).
 */
#include "attitude.h"

#include <math.h>

/* Switch points: the derived thresholds of the functions below, float values. */
/* smallest |x|^2 with every term >= eps^2 |x|^2 normal: 2^(emin + 2p) (derive/scaling.py) */
#define ATT_SQ_LO_F32 3.3087225e-24F
/* largest |x|^2 with every square, product and sum of up to 8 finite: 2^(emax - 3)
 * (derive/scaling.py) */
#define ATT_SQ_HI_F32 2.1267648e+37F
/* |phi|^2: first omitted term of cos(t/2) and sin(t/2)/t at most half an ulp of the value (f64
 * / f32), 3 digits rounded down (derive/series.py) */
#define ATT_ROTVEC_SMALL_F32 0.111F
/* largest finite number of the format: |phi|^2 above it has overflowed (derive/scaling.py) */
#define ATT_FINITE_F32 3.4028235e+38F
/* |v|^2 / w^2: first omitted term of atan(t)/t at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_ATAN_SMALL_F32 0.00593F
/* gimbal lock: |M| / |P| (or |P| / |M|) at most one ulp of |P|, 2^(1-p) (2^-52 f64, 2^-23 f32) */
#define ATT_GIMBAL_LOCK_F32 1.1920929e-07F
/* gimbal lock: n^2 (n = cos or sin of the middle angle) at most one ulp squared, 2^(2-2p) */
#define ATT_GIMBAL_LOCK_SQ_F32 1.4210855e-14F
/* Euler rates: |det J| (cos or sin of the middle angle) at most one ulp of 1, 2^(1-p) */
#define ATT_RATE_LOCK_F32 1.1920929e-07F
/* |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
 * f32), 3 digits rounded down (derive/series.py) */
#define ATT_BORTZ_SMALL_F32 11.9F
/* |phi|^2: first omitted term of sin(t)/t and (1-cos(t))/t^2 at most half an ulp of the value
 * (f64 / f32), 3 digits rounded down (derive/series.py) */
#define ATT_JR_SMALL_F32 0.0531F
/* |phi|^2: first omitted term of (t-sin(t))/t^3 at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_JR_SERIES_F32 17.9F
/* |phi|^2: first omitted term of (t/2)cot(t/2) at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_JRINV_SMALL_F32 0.0965F
/* |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
 * f32), 3 digits rounded down (derive/series.py) */
#define ATT_JRINV_SERIES_F32 10.7F
/* two vectors: |u x w|^2 at most one ulp of 1 squared, 2^(2-2p): no axis in the data */
#define ATT_ANTIPARALLEL_F32 1.4210855e-14F

/*
 * Skew-symmetric cross-product matrix, [v]x b = v x b.
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_skew_f32(const float v[3], float S[9])
{
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    S[0] = 0.0F;
    S[1] = -v2;
    S[2] = v1;
    S[3] = v2;
    S[4] = 0.0F;
    S[5] = -v0;
    S[6] = -v1;
    S[7] = v0;
    S[8] = 0.0F;
}

/*
 * Rotate v by theta about the unit axis k (Rodrigues).
 * Operations: 19 mul, 12 add, 2 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_f32(const float k[3], float theta, const float v[3], float v_rot[3])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float c = cosf(theta);
    const float s = sinf(theta);
    const float d = (1.0F - c)*(k0*v0 + k1*v1 + k2*v2);
    v_rot[0] = c*v0 + d*k0 + s*(k1*v2 - k2*v1);
    v_rot[1] = c*v1 + d*k1 + s*(k2*v0 - k0*v2);
    v_rot[2] = c*v2 + d*k2 + s*(k0*v1 - k1*v0);
}

/*
 * DCM of the rotation by theta about the unit axis k.
 * Operations: 14 mul, 11 add, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_f32(const float k[3], float theta, float R[9])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float c = cosf(theta);
    const float s = sinf(theta);
    const float oc = 1.0F - c;
    const float zt7 = k1*k2*oc;
    const float zt0 = 1.0F - oc;
    const float zt1 = k2*s;
    const float zt2 = k0*oc;
    const float zt3 = k1*zt2;
    const float zt4 = k1*s;
    const float zt5 = k2*zt2;
    const float zt6 = k0*s;
    R[0] = oc*k0*k0 + zt0;
    R[1] = zt3 - zt1;
    R[2] = zt4 + zt5;
    R[3] = zt1 + zt3;
    R[4] = oc*k1*k1 + zt0;
    R[5] = zt7 - zt6;
    R[6] = zt5 - zt4;
    R[7] = zt6 + zt7;
    R[8] = oc*k2*k2 + zt0;
}

/*
 * Quaternion cos(theta/2) + k sin(theta/2).
 * Operations: 4 mul, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_quat_f32(const float k[3], float theta, float q[4])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float zt0 = 0.5F*theta;
    const float c = cosf(zt0);
    const float s = sinf(zt0);
    q[0] = c;
    q[1] = k0*s;
    q[2] = k1*s;
    q[3] = k2*s;
}

/*
 * DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).
 * Operations: 12 mul, 11 add, 2 neg (worst-case path, called functions included).
 */
void att_quat_to_dcm_f32(const float q[4], float R[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float t1 = 2.0F*q1;
    const float t2 = 2.0F*q2;
    const float t3 = 2.0F*q3;
    const float zt6 = q1*t2;
    const float zt7 = q1*t3;
    const float zt8 = q2*t3;
    const float zt0 = q2*t2;
    const float zt1 = q3*t3 - 1.0F;
    const float zt2 = q0*t3;
    const float zt3 = q0*t2;
    const float zt4 = q1*t1;
    const float zt5 = q0*t1;
    R[0] = -zt0 - zt1;
    R[1] = zt6 - zt2;
    R[2] = zt3 + zt7;
    R[3] = zt2 + zt6;
    R[4] = -zt1 - zt4;
    R[5] = zt8 - zt5;
    R[6] = zt7 - zt3;
    R[7] = zt5 + zt8;
    R[8] = 1.0F - zt0 - zt4;
}

/*
 * Hamilton product p (x) q.
 * Operations: 16 mul, 12 add (worst-case path, called functions included).
 */
void att_quat_multiply_f32(const float p[4], const float q[4], float r[4])
{
    const float p0 = p[0];
    const float p1 = p[1];
    const float p2 = p[2];
    const float p3 = p[3];
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    r[0] = p0*q0 - p1*q1 - p2*q2 - p3*q3;
    r[1] = p0*q1 + p1*q0 + p2*q3 - p3*q2;
    r[2] = p0*q2 + p2*q0 + p3*q1 - p1*q3;
    r[3] = p0*q3 + p1*q2 + p3*q0 - p2*q1;
}

/*
 * Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_quat_conjugate_f32(const float q[4], float qc[4])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    qc[0] = q0;
    qc[1] = -q1;
    qc[2] = -q2;
    qc[3] = -q3;
}

/*
 * q / |q|.
 * Operations: 20 mul, 9 add, 2 div, 1 sqrt, 5 cmp, 3 branch, 4 abs (worst-case path, called
 * functions included).
 */
void att_quat_normalize_f32(const float q[4], float qn[4])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float n2r = q0*q0 + q1*q1 + q2*q2 + q3*q3;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float b0;
    float b1;
    float b2;
    float b3;
    float n2;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        b0 = q0;
        b1 = q1;
        b2 = q2;
        b3 = q3;
        n2 = n2r;
    } else {  /* from the rescaled x */
        b0 = u0;
        b1 = u1;
        b2 = u2;
        b3 = u3;
        n2 = u0*u0 + u1*u1 + u2*u2 + u3*u3;
    }
    const float inv = 1.0F/sqrtf(n2);
    qn[0] = b0*inv;
    qn[1] = b1*inv;
    qn[2] = b2*inv;
    qn[3] = b3*inv;
}

/*
 * Rotate v by the unit quaternion q: q (x) [0, v] (x) q*, as 2 (v/2 + s), s = w (u x v) + u x (u
 * x v) (one rounding, no intermediate overflow).
 * Operations: 18 mul, 15 add (worst-case path, called functions included).
 */
void att_quat_rotate_f32(const float q[4], const float v[3], float v_rot[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float tx = q2*v2 - q3*v1;
    const float ty = q3*v0 - q1*v2;
    const float tz = q1*v1 - q2*v0;
    const float sx = q0*tx + q2*tz - q3*ty;
    const float sy = q0*ty + q3*tx - q1*tz;
    const float sz = q0*tz + q1*ty - q2*tx;
    const float gx = sx + 0.5F*v0;
    const float gy = sy + 0.5F*v1;
    const float gz = sz + 0.5F*v2;
    v_rot[0] = gx + gx;
    v_rot[1] = gy + gy;
    v_rot[2] = gz + gz;
}

/*
 * Unit quaternion of a rotation matrix (Shepperd: branch on the largest of 4w^2, 4x^2, 4y^2,
 * 4z^2), w >= 0; exact at 180 degrees.
 * Operations: 4 mul, 18 add, 4 neg, 1 div, 1 sqrt, 9 cmp, 5 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_quat_f32(const float R[9], float q[4])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float zt0 = R11 + R22;
    const float sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0;
    const float hp = R00 + 1.0F;
    const float hs = zt0;
    const float hm = 1.0F - R00;
    const float hd = R11 - R22;
    const float t0 = hp + hs;
    const float t1 = hp - hs;
    const float t2 = hd + hm;
    const float t3 = hm - hd;
    float qw;
    float qx;
    float qy;
    float qz;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const float zt1 = sqrtf(t0);
        const float zt2 = 0.5F/zt1;
        qw = 0.5F*zt1;
        qx = zt2*(R21 - R12);
        qy = zt2*(R02 - R20);
        qz = zt2*(R10 - R01);
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const float zt3 = sqrtf(t1);
        const float zt4 = 0.5F/zt3;
        qw = zt4*(R21 - R12);
        qx = 0.5F*zt3;
        qy = zt4*(R01 + R10);
        qz = zt4*(R02 + R20);
    } else if (t2 >= t3) {  /* q2 largest */
        const float zt5 = sqrtf(t2);
        const float zt6 = 0.5F/zt5;
        qw = zt6*(R02 - R20);
        qx = zt6*(R01 + R10);
        qy = 0.5F*zt5;
        qz = zt6*(R12 + R21);
    } else {  /* q3 largest */
        const float zt7 = sqrtf(t3);
        const float zt8 = 0.5F/zt7;
        qw = zt8*(R10 - R01);
        qx = zt8*(R02 + R20);
        qy = zt8*(R12 + R21);
        qz = 0.5F*zt7;
    }
    float w;
    float x;
    float y;
    float z;
    if ((qw < 0.0F) && (fabsf(sum9) <= 9.0F)) {  /* w < 0 */
        w = -qw;
        x = -qx;
        y = -qy;
        z = -qz;
    } else if (fabsf(sum9) <= 9.0F) {  /* w >= 0 */
        w = qw;
        x = qx;
        y = qy;
        z = qz;
    } else {  /* non-finite entry: NaN */
        w = NAN;
        x = NAN;
        y = NAN;
        z = NAN;
    }
    q[0] = w;
    q[1] = x;
    q[2] = y;
    q[3] = z;
}

/*
 * Quaternion of the rotation vector phi: [cos(|phi|/2), phi sin(|phi|/2)/|phi|], Taylor form
 * below the derived switch point.
 * Operations: 19 mul, 10 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 abs (worst-case path,
 * called functions included).
 */
void att_rotvec_to_quat_f32(const float phi[3], float q[4])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    float u0;
    float u1;
    float u2;
    float mh;
    if (t2 <= ATT_FINITE_F32) {  /* |phi|^2 finite: unused */
        u0 = 0.0F;
        u1 = 0.0F;
        u2 = 0.0F;
        mh = 0.0F;
    } else {  /* |phi|^2 overflows */
        const float zt0 = fabsf(phi0);
        const float zt1 = fabsf(phi1);
        const float zt2 = fabsf(phi2);
        const float zt3 = 1.0F/(0.25F*zt0 + 0.25F*zt1 + 0.25F*zt2);
        u0 = phi0*zt3;
        u1 = phi1*zt3;
        u2 = phi2*zt3;
        mh = 0.125F*zt0 + 0.125F*zt1 + 0.125F*zt2;
    }
    float w;
    float x;
    float y;
    float z;
    if (t2 < ATT_ROTVEC_SMALL_F32) {  /* Taylor */
        const float zt4 = t2*(0.00026041668F*t2 - 0.020833334F) + 0.5F;
        w = t2*(0.0026041667F*t2 - 0.125F) + 1.0F;
        x = phi0*zt4;
        y = phi1*zt4;
        z = phi2*zt4;
    } else if (t2 <= ATT_FINITE_F32) {  /* closed form */
        const float zt5 = sqrtf(t2);
        const float zt6 = 0.5F*zt5;
        const float zt7 = sinf(zt6)/zt5;
        w = cosf(zt6);
        x = phi0*zt7;
        y = phi1*zt7;
        z = phi2*zt7;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        const float zt8 = sqrtf(u0*u0 + u1*u1 + u2*u2);
        const float zt9 = mh*zt8;
        const float zt10 = sinf(zt9)/zt8;
        w = cosf(zt9);
        x = u0*zt10;
        y = u1*zt10;
        z = u2*zt10;
    }
    q[0] = w;
    q[1] = x;
    q[2] = y;
    q[3] = z;
}

/*
 * DCM of the rotation vector phi: I + sin t/t [phi]x + (1-cos t)/t^2 [phi]x^2, evaluated as
 * R(q(phi)) with the half-angle coefficients (no 0/0, no cancellation).
 * Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_rotvec_to_dcm_f32(const float phi[3], float R[9])
{
    float out_q[4];
    att_rotvec_to_quat_f32(phi, out_q);
    float out_R[9];
    att_quat_to_dcm_f32(out_q, out_R);
    R[0] = out_R[0];
    R[1] = out_R[1];
    R[2] = out_R[2];
    R[3] = out_R[3];
    R[4] = out_R[4];
    R[5] = out_R[5];
    R[6] = out_R[6];
    R[7] = out_R[7];
    R[8] = out_R[8];
}

/*
 * First-order approximation I + [phi]x (not orthogonal; error 1/2 [phi]x^2).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_rotvec_to_dcm_small_f32(const float phi[3], float R[9])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    R[0] = 1.0F;
    R[1] = -phi2;
    R[2] = phi1;
    R[3] = phi2;
    R[4] = 1.0F;
    R[5] = -phi0;
    R[6] = -phi1;
    R[7] = phi0;
    R[8] = 1.0F;
}

/*
 * Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0 and
 * pi; Taylor form of atan(u)/u below the derived switch point).
 * Operations: 23 mul, 10 add, 4 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_rotvec_f32(const float q[4], float phi[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float a0;
    float a1;
    float a2;
    float a3;
    if (q0 < 0.0F) {  /* w < 0 */
        a0 = -q0;
        a1 = -q1;
        a2 = -q2;
        a3 = -q3;
    } else {  /* w >= 0 */
        a0 = q0;
        a1 = q1;
        a2 = q2;
        a3 = q3;
    }
    const float ww = a0*a0;
    const float vv = a1*a1 + a2*a2 + a3*a3;
    const float n2r = vv + ww;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = a0;
        u1 = a1;
        u2 = a2;
        u3 = a3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(a0) + 4194304.0F*fabsf(a1) + 4194304.0F*fabsf(a2) + 4194304.0F*fabsf(a3));
        u0 = a0*zt0;
        u1 = a1*zt0;
        u2 = a2*zt0;
        u3 = a3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(a0) + 0.25F*fabsf(a1) + 0.25F*fabsf(a2) + 0.25F*fabsf(a3));
        u0 = a0*zt1;
        u1 = a1*zt1;
        u2 = a2*zt1;
        u3 = a3*zt1;
    }
    float b0;
    float b1;
    float b2;
    float b3;
    float w2;
    float s2;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        b0 = a0;
        b1 = a1;
        b2 = a2;
        b3 = a3;
        w2 = ww;
        s2 = vv;
    } else {  /* from the rescaled x */
        b0 = u0;
        b1 = u1;
        b2 = u2;
        b3 = u3;
        w2 = u0*u0;
        s2 = u1*u1 + u2*u2 + u3*u3;
    }
    float f;
    if (s2 < w2*ATT_ATAN_SMALL_F32) {  /* Taylor */
        const float zt2 = s2/w2;
        f = 2.0F*(zt2*(0.2F*zt2 - 0.33333334F) + 1.0F)/b0;
    } else {  /* closed form */
        const float zt3 = sqrtf(s2);
        f = 2.0F*atan2f(zt3, b0)/zt3;
    }
    phi[0] = b1*f;
    phi[1] = b2*f;
    phi[2] = b3*f;
}

/*
 * Rotation vector of a DCM, via the branch-safe quaternion.
 * Operations: 27 mul, 28 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 2 call, 6 abs
 * (worst-case path, called functions included).
 */
void att_dcm_to_rotvec_f32(const float R[9], float phi[3])
{
    float out_q[4];
    att_dcm_to_quat_f32(R, out_q);
    float out_phi[3];
    att_quat_to_rotvec_f32(out_q, out_phi);
    phi[0] = out_phi[0];
    phi[1] = out_phi[1];
    phi[2] = out_phi[2];
}

/*
 * DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles1);
    const float zt1 = cosf(angles2);
    const float zt2 = sinf(angles2);
    const float zt3 = sinf(angles1);
    const float zt4 = cosf(angles0);
    const float zt9 = zt1*zt4;
    const float zt5 = zt2*zt4;
    const float zt6 = sinf(angles0);
    const float zt7 = zt1*zt6;
    const float zt8 = zt2*zt6;
    R[0] = zt0*zt1;
    R[1] = -zt0*zt2;
    R[2] = zt3;
    R[3] = zt3*zt7 + zt5;
    R[4] = zt9 - zt3*zt8;
    R[5] = -zt0*zt6;
    R[6] = zt8 - zt3*zt9;
    R[7] = zt3*zt5 + zt7;
    R[8] = zt0*zt4;
}

/*
 * Quaternion of intrinsic xyz: q_x(a1) (x) q_y(a2) (x) q_z(a3).
 * Operations: 17 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles0;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt0);
    const float zt8 = cosf(zt2);
    const float zt9 = cosf(zt4);
    const float zt10 = zt5*zt8;
    q[0] = zt7*zt8*zt9 - zt1*zt6;
    q[1] = zt1*zt8*zt9 + zt6*zt7;
    q[2] = zt3*zt7*zt9 - zt1*zt10;
    q[3] = zt1*zt3*zt9 + zt10*zt7;
}

/*
 * Intrinsic xyz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xyz_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q2;
    const float p2 = q1 + q3;
    const float m1 = q0 - q2;
    const float m2 = q1 - q3;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u2;
        const float zt3 = u1 + u3;
        const float zt4 = u0 - u2;
        const float zt5 = u1 - u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = atan2f(zt6 + zt7, zt8 - zt9);
        r3 = atan2f(zt6 - zt7, zt8 + zt9);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic xyz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xyz_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = -R01;
    const float x3 = R00;
    const float y1_ = -R12;
    const float x1 = R22;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(R02, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(R02, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R20*s3 + R21*c3, R10*s3 + R11*c3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic xzy: R_x(a1) R_z(a2) R_y(a3).
 * Operations: 12 mul, 4 add, 1 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzy_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles1);
    const float zt1 = cosf(angles2);
    const float zt2 = sinf(angles1);
    const float zt3 = sinf(angles2);
    const float zt4 = sinf(angles0);
    const float zt5 = zt3*zt4;
    const float zt6 = cosf(angles0);
    const float zt9 = zt3*zt6;
    const float zt7 = zt1*zt6;
    const float zt8 = zt1*zt4;
    R[0] = zt0*zt1;
    R[1] = -zt2;
    R[2] = zt0*zt3;
    R[3] = zt2*zt7 + zt5;
    R[4] = zt0*zt6;
    R[5] = zt2*zt9 - zt8;
    R[6] = zt2*zt8 - zt9;
    R[7] = zt0*zt4;
    R[8] = zt2*zt5 + zt7;
}

/*
 * Quaternion of intrinsic xzy: q_x(a1) (x) q_z(a2) (x) q_y(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzy_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles0;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt0);
    const float zt8 = cosf(zt2);
    const float zt9 = cosf(zt4);
    const float zt10 = zt8*zt9;
    const float zt11 = zt3*zt9;
    q[0] = zt1*zt6 + zt10*zt7;
    q[1] = zt1*zt10 - zt6*zt7;
    q[2] = zt5*zt7*zt8 - zt1*zt11;
    q[3] = zt1*zt5*zt8 + zt11*zt7;
}

/*
 * Intrinsic xzy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xzy_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q3;
    const float p2 = q1 - q2;
    const float m1 = q0 - q3;
    const float m2 = q1 + q2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u3;
        const float zt3 = u1 - u2;
        const float zt4 = u0 - u3;
        const float zt5 = u1 + u2;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = atan2f(zt6 + zt9, zt7 - zt8);
        r3 = atan2f(zt9 - zt6, zt7 + zt8);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic xzy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xzy_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R02;
    const float x3 = R00;
    const float y1_ = R21;
    const float x1 = R11;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(-R01, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(-R01, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R10*s3 - R12*c3, R22*c3 - R20*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic yxz: R_y(a1) R_x(a2) R_z(a3).
 * Operations: 12 mul, 4 add, 1 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxz_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = sinf(angles1);
    const float zt4 = sinf(angles0);
    const float zt5 = sinf(angles2);
    const float zt9 = zt0*zt5;
    const float zt6 = zt4*zt5;
    const float zt7 = zt1*zt4;
    const float zt8 = cosf(angles1);
    R[0] = zt2 + zt3*zt6;
    R[1] = zt3*zt7 - zt9;
    R[2] = zt4*zt8;
    R[3] = zt5*zt8;
    R[4] = zt1*zt8;
    R[5] = -zt3;
    R[6] = zt3*zt9 - zt7;
    R[7] = zt2*zt3 + zt6;
    R[8] = zt0*zt8;
}

/*
 * Quaternion of intrinsic yxz: q_y(a1) (x) q_x(a2) (x) q_z(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxz_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt0);
    const float zt8 = cosf(zt2);
    const float zt9 = cosf(zt4);
    const float zt10 = zt8*zt9;
    const float zt11 = zt3*zt9;
    q[0] = zt1*zt6 + zt10*zt7;
    q[1] = zt1*zt10 + zt6*zt7;
    q[2] = zt11*zt7 - zt1*zt5*zt8;
    q[3] = zt5*zt7*zt8 - zt1*zt11;
}

/*
 * Intrinsic yxz Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yxz_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q1;
    const float p2 = q2 - q3;
    const float m1 = q0 - q1;
    const float m2 = q2 + q3;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u1;
        const float zt3 = u2 - u3;
        const float zt4 = u0 - u1;
        const float zt5 = u2 + u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = atan2f(zt6 + zt9, zt7 - zt8);
        r3 = atan2f(zt9 - zt6, zt7 + zt8);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic yxz Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yxz_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R10;
    const float x3 = R11;
    const float y1_ = R02;
    const float x1 = R22;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(-R12, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(-R12, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R21*s3 - R20*c3, R00*c3 - R01*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic yzx: R_y(a1) R_z(a2) R_x(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzx_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles1);
    const float zt2 = sinf(angles0);
    const float zt3 = sinf(angles2);
    const float zt4 = zt2*zt3;
    const float zt5 = sinf(angles1);
    const float zt6 = cosf(angles2);
    const float zt9 = zt0*zt6;
    const float zt7 = zt2*zt6;
    const float zt8 = zt0*zt3;
    R[0] = zt0*zt1;
    R[1] = zt4 - zt5*zt9;
    R[2] = zt5*zt8 + zt7;
    R[3] = zt5;
    R[4] = zt1*zt6;
    R[5] = -zt1*zt3;
    R[6] = -zt1*zt2;
    R[7] = zt5*zt7 + zt8;
    R[8] = zt9 - zt4*zt5;
}

/*
 * Quaternion of intrinsic yzx: q_y(a1) (x) q_z(a2) (x) q_x(a3).
 * Operations: 17 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzx_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt2);
    const float zt8 = cosf(zt4);
    const float zt9 = cosf(zt0);
    const float zt10 = zt3*zt8;
    q[0] = zt7*zt8*zt9 - zt1*zt6;
    q[1] = zt1*zt7*zt8 + zt6*zt9;
    q[2] = zt1*zt5*zt7 + zt10*zt9;
    q[3] = zt5*zt7*zt9 - zt1*zt10;
}

/*
 * Intrinsic yzx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yzx_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q3;
    const float p2 = q1 + q2;
    const float m1 = q0 - q3;
    const float m2 = q2 - q1;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u3;
        const float zt3 = u1 + u2;
        const float zt4 = u0 - u3;
        const float zt5 = u2 - u1;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = atan2f(zt6 + zt7, zt8 - zt9);
        r3 = atan2f(zt6 - zt7, zt8 + zt9);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic yzx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yzx_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = -R12;
    const float x3 = R11;
    const float y1_ = -R20;
    const float x1 = R00;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(R10, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(R10, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R01*s3 + R02*c3, R21*s3 + R22*c3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic zxy: R_z(a1) R_x(a2) R_y(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxy_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = sinf(angles1);
    const float zt3 = sinf(angles0);
    const float zt4 = sinf(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = cosf(angles1);
    const float zt7 = zt0*zt4;
    const float zt8 = zt1*zt3;
    R[0] = zt9 - zt2*zt5;
    R[1] = -zt3*zt6;
    R[2] = zt2*zt8 + zt7;
    R[3] = zt2*zt7 + zt8;
    R[4] = zt0*zt6;
    R[5] = zt5 - zt2*zt9;
    R[6] = -zt4*zt6;
    R[7] = zt2;
    R[8] = zt1*zt6;
}

/*
 * Quaternion of intrinsic zxy: q_z(a1) (x) q_x(a2) (x) q_y(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxy_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt2);
    const float zt8 = cosf(zt0);
    const float zt9 = cosf(zt4);
    const float zt10 = zt3*zt9;
    const float zt11 = zt5*zt7;
    q[0] = zt7*zt8*zt9 - zt1*zt6;
    q[1] = zt1*zt7*zt9 - zt6*zt8;
    q[2] = zt1*zt10 + zt11*zt8;
    q[3] = zt1*zt11 + zt10*zt8;
}

/*
 * Intrinsic zxy Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zxy_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q1;
    const float p2 = q2 + q3;
    const float m1 = q0 - q1;
    const float m2 = q3 - q2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u1;
        const float zt3 = u2 + u3;
        const float zt4 = u0 - u1;
        const float zt5 = u3 - u2;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = atan2f(zt6 + zt7, zt8 - zt9);
        r3 = atan2f(zt6 - zt7, zt8 + zt9);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic zxy Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zxy_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = -R20;
    const float x3 = R22;
    const float y1_ = -R01;
    const float x1 = R11;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(R21, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(R21, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R10*c3 + R12*s3, R00*c3 + R02*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic zyx: R_z(a1) R_y(a2) R_x(a3).
 * Operations: 12 mul, 4 add, 1 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyx_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles1);
    const float zt2 = sinf(angles0);
    const float zt3 = cosf(angles2);
    const float zt4 = zt2*zt3;
    const float zt5 = sinf(angles1);
    const float zt6 = sinf(angles2);
    const float zt9 = zt0*zt6;
    const float zt7 = zt2*zt6;
    const float zt8 = zt0*zt3;
    R[0] = zt0*zt1;
    R[1] = zt5*zt9 - zt4;
    R[2] = zt5*zt8 + zt7;
    R[3] = zt1*zt2;
    R[4] = zt5*zt7 + zt8;
    R[5] = zt4*zt5 - zt9;
    R[6] = -zt5;
    R[7] = zt1*zt6;
    R[8] = zt1*zt3;
}

/*
 * Quaternion of intrinsic zyx: q_z(a1) (x) q_y(a2) (x) q_x(a3).
 * Operations: 15 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyx_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt0);
    const float zt8 = cosf(zt2);
    const float zt9 = cosf(zt4);
    const float zt12 = zt8*zt9;
    const float zt10 = zt3*zt9;
    const float zt11 = zt5*zt8;
    q[0] = zt1*zt6 + zt12*zt7;
    q[1] = zt1*zt12 - zt6*zt7;
    q[2] = zt1*zt10 + zt11*zt7;
    q[3] = zt10*zt7 - zt1*zt11;
}

/*
 * Intrinsic zyx Euler angles of q: first/third in (-pi, pi], middle in [-pi/2, pi/2];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zyx_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q2;
    const float p2 = q3 - q1;
    const float m1 = q0 - q2;
    const float m2 = q1 + q3;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const float zt2 = u0 + u2;
        const float zt3 = u3 - u1;
        const float zt4 = u0 - u2;
        const float zt5 = u1 + u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = atan2f(zt6 + zt9, zt7 - zt8);
        r3 = atan2f(zt9 - zt6, zt7 + zt8);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic zyx Euler angles of a DCM: first/third in (-pi, pi], middle in [-pi/2, pi/2]; atan2
 * of the entries that carry the outer angles (full relative precision near gimbal lock), the
 * first angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zyx_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R21;
    const float x3 = R22;
    const float y1_ = R10;
    const float x1 = R00;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(-R20, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(-R20, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R02*s3 - R01*c3, R11*c3 - R12*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic xyx: R_x(a1) R_y(a2) R_x(a3).
 * Operations: 13 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyx_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles1);
    const float zt1 = sinf(angles1);
    const float zt2 = sinf(angles2);
    const float zt3 = cosf(angles2);
    const float zt4 = sinf(angles0);
    const float zt5 = cosf(angles0);
    const float zt6 = zt2*zt4;
    const float zt7 = zt2*zt5;
    const float zt8 = zt3*zt4;
    R[0] = zt0;
    R[1] = zt1*zt2;
    R[2] = zt1*zt3;
    R[3] = zt1*zt4;
    R[4] = zt3*zt5 - zt0*zt6;
    R[5] = -zt0*zt8 - zt7;
    R[6] = -zt1*zt5;
    R[7] = zt0*zt7 + zt8;
    R[8] = zt0*zt3*zt5 - zt6;
}

/*
 * Quaternion of intrinsic xyx: q_x(a1) (x) q_y(a2) (x) q_x(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyx_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = cosf(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt4);
    const float zt8 = cosf(zt0);
    const float zt9 = sinf(zt2);
    const float zt10 = zt1*zt9;
    const float zt11 = zt8*zt9;
    q[0] = zt3*zt7*zt8 - zt1*zt6;
    q[1] = zt1*zt3*zt7 + zt6*zt8;
    q[2] = zt10*zt5 + zt11*zt7;
    q[3] = zt11*zt5 - zt10*zt7;
}

/*
 * Intrinsic xyx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xyx_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q1;
    const float m1 = q2;
    const float m2 = q3;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u1;
        M1 = u2;
        M2 = u3;
        sP = u0*u0 + u1*u1;
        sM = u2*u2 + u3*u3;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic xyx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xyx_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R01;
    const float x3 = R02;
    const float y1_ = R10;
    const float x1 = -R20;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R00);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R21*c3 - R22*s3, R11*c3 - R12*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic xzx: R_x(a1) R_z(a2) R_x(a3).
 * Operations: 13 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzx_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles1);
    const float zt1 = sinf(angles1);
    const float zt2 = cosf(angles2);
    const float zt3 = sinf(angles2);
    const float zt4 = cosf(angles0);
    const float zt5 = sinf(angles0);
    const float zt6 = zt3*zt5;
    const float zt7 = zt2*zt5;
    const float zt8 = zt3*zt4;
    R[0] = zt0;
    R[1] = -zt1*zt2;
    R[2] = zt1*zt3;
    R[3] = zt1*zt4;
    R[4] = zt0*zt2*zt4 - zt6;
    R[5] = -zt0*zt8 - zt7;
    R[6] = zt1*zt5;
    R[7] = zt0*zt7 + zt8;
    R[8] = zt2*zt4 - zt0*zt6;
}

/*
 * Quaternion of intrinsic xzx: q_x(a1) (x) q_z(a2) (x) q_x(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzx_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = cosf(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt4);
    const float zt8 = cosf(zt0);
    const float zt9 = sinf(zt2);
    const float zt11 = zt7*zt9;
    const float zt10 = zt5*zt9;
    q[0] = zt3*zt7*zt8 - zt1*zt6;
    q[1] = zt1*zt3*zt7 + zt6*zt8;
    q[2] = zt1*zt11 - zt10*zt8;
    q[3] = zt1*zt10 + zt11*zt8;
}

/*
 * Intrinsic xzx Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_xzx_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q1;
    const float m1 = q3;
    const float m2 = -q2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u1;
        M1 = u3;
        M2 = -u2;
        sP = u0*u0 + u1*u1;
        sM = u2*u2 + u3*u3;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic xzx Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xzx_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R02;
    const float x3 = -R01;
    const float y1_ = R20;
    const float x1 = R10;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R00);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(-R11*s3 - R12*c3, R21*s3 + R22*c3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic yxy: R_y(a1) R_x(a2) R_y(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxy_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = cosf(angles1);
    const float zt3 = sinf(angles0);
    const float zt4 = sinf(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = sinf(angles1);
    const float zt7 = zt0*zt4;
    const float zt8 = zt1*zt3;
    R[0] = zt9 - zt2*zt5;
    R[1] = zt3*zt6;
    R[2] = zt2*zt8 + zt7;
    R[3] = zt4*zt6;
    R[4] = zt2;
    R[5] = -zt1*zt6;
    R[6] = -zt2*zt7 - zt8;
    R[7] = zt0*zt6;
    R[8] = zt2*zt9 - zt5;
}

/*
 * Quaternion of intrinsic yxy: q_y(a1) (x) q_x(a2) (x) q_y(a3).
 * Operations: 17 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxy_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = cosf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt2);
    const float zt8 = cosf(zt4);
    const float zt9 = sinf(zt0);
    const float zt10 = zt3*zt8;
    q[0] = zt1*zt7*zt8 - zt1*zt6;
    q[1] = zt6*zt9 + zt7*zt8*zt9;
    q[2] = zt1*zt10 + zt1*zt5*zt7;
    q[3] = zt5*zt7*zt9 - zt10*zt9;
}

/*
 * Intrinsic yxy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_yxy_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q2;
    const float m1 = q1;
    const float m2 = -q3;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u2;
        M1 = u1;
        M2 = -u3;
        sP = u0*u0 + u2*u2;
        sM = u1*u1 + u3*u3;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic yxy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yxy_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R10;
    const float x3 = -R12;
    const float y1_ = R01;
    const float x1 = R21;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R11);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(-R20*c3 - R22*s3, R00*c3 + R02*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic yzy: R_y(a1) R_z(a2) R_y(a3).
 * Operations: 13 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzy_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = sinf(angles0);
    const float zt1 = sinf(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = cosf(angles0);
    const float zt4 = cosf(angles1);
    const float zt5 = cosf(angles2);
    const float zt6 = sinf(angles1);
    const float zt7 = zt0*zt5;
    const float zt8 = zt1*zt3;
    R[0] = zt3*zt4*zt5 - zt2;
    R[1] = -zt3*zt6;
    R[2] = zt4*zt8 + zt7;
    R[3] = zt5*zt6;
    R[4] = zt4;
    R[5] = zt1*zt6;
    R[6] = -zt4*zt7 - zt8;
    R[7] = zt0*zt6;
    R[8] = zt3*zt5 - zt2*zt4;
}

/*
 * Quaternion of intrinsic yzy: q_y(a1) (x) q_z(a2) (x) q_y(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzy_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = sinf(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = cosf(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt4);
    const float zt8 = cosf(zt0);
    const float zt9 = sinf(zt2);
    const float zt10 = zt8*zt9;
    const float zt11 = zt1*zt9;
    q[0] = zt3*zt7*zt8 - zt1*zt6;
    q[1] = zt10*zt5 - zt11*zt7;
    q[2] = zt1*zt3*zt7 + zt6*zt8;
    q[3] = zt10*zt7 + zt11*zt5;
}

/*
 * Intrinsic yzy Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yzy_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q2;
    const float m1 = q3;
    const float m2 = q1;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u2;
        M1 = u3;
        M2 = u1;
        sP = u0*u0 + u2*u2;
        sM = u1*u1 + u3*u3;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic yzy Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yzy_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R12;
    const float x3 = R10;
    const float y1_ = R21;
    const float x1 = -R01;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R11);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R02*c3 - R00*s3, R22*c3 - R20*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic zxz: R_z(a1) R_x(a2) R_z(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxz_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = cosf(angles0);
    const float zt1 = cosf(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = cosf(angles1);
    const float zt3 = sinf(angles0);
    const float zt4 = sinf(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = zt0*zt4;
    const float zt7 = zt1*zt3;
    const float zt8 = sinf(angles1);
    R[0] = zt9 - zt2*zt5;
    R[1] = -zt2*zt7 - zt6;
    R[2] = zt3*zt8;
    R[3] = zt2*zt6 + zt7;
    R[4] = zt2*zt9 - zt5;
    R[5] = -zt0*zt8;
    R[6] = zt4*zt8;
    R[7] = zt1*zt8;
    R[8] = zt2;
}

/*
 * Quaternion of intrinsic zxz: q_z(a1) (x) q_x(a2) (x) q_z(a3).
 * Operations: 16 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxz_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = cosf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt2);
    const float zt8 = cosf(zt4);
    const float zt9 = sinf(zt0);
    const float zt10 = zt3*zt8;
    const float zt11 = zt5*zt7;
    q[0] = zt1*zt7*zt8 - zt1*zt6;
    q[1] = zt6*zt9 + zt7*zt8*zt9;
    q[2] = zt10*zt9 - zt11*zt9;
    q[3] = zt1*zt10 + zt1*zt11;
}

/*
 * Intrinsic zxz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zxz_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q3;
    const float m1 = q1;
    const float m2 = q2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u3;
        M1 = u1;
        M2 = u2;
        sP = u0*u0 + u3*u3;
        sM = u1*u1 + u2*u2;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic zxz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zxz_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R20;
    const float x3 = R21;
    const float y1_ = R02;
    const float x1 = -R12;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R22);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(R10*c3 - R11*s3, R00*c3 - R01*s3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of intrinsic zyz: R_z(a1) R_y(a2) R_z(a3).
 * Operations: 13 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyz_to_dcm_f32(const float angles[3], float R[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = sinf(angles0);
    const float zt1 = sinf(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = cosf(angles0);
    const float zt4 = cosf(angles1);
    const float zt5 = cosf(angles2);
    const float zt6 = zt0*zt5;
    const float zt7 = zt1*zt3;
    const float zt8 = sinf(angles1);
    R[0] = zt3*zt4*zt5 - zt2;
    R[1] = -zt4*zt7 - zt6;
    R[2] = zt3*zt8;
    R[3] = zt4*zt6 + zt7;
    R[4] = zt3*zt5 - zt2*zt4;
    R[5] = zt0*zt8;
    R[6] = -zt5*zt8;
    R[7] = zt1*zt8;
    R[8] = zt4;
}

/*
 * Quaternion of intrinsic zyz: q_z(a1) (x) q_y(a2) (x) q_z(a3).
 * Operations: 17 mul, 4 add, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyz_to_quat_f32(const float angles[3], float q[4])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = cosf(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = sinf(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = sinf(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = cosf(zt2);
    const float zt8 = cosf(zt4);
    const float zt9 = sinf(zt0);
    const float zt10 = zt3*zt8;
    q[0] = zt1*zt7*zt8 - zt1*zt6;
    q[1] = zt5*zt7*zt9 - zt10*zt9;
    q[2] = zt6*zt9 + zt7*zt8*zt9;
    q[3] = zt1*zt10 + zt1*zt5*zt7;
}

/*
 * Intrinsic zyz Euler angles of q: first/third in (-pi, pi], middle in [0, pi];
 * half-sum/half-difference atan2 extraction (no asin), third angle 0 at gimbal lock.
 * Operations: 23 mul, 14 add, 2 neg, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_zyz_f32(const float q[4], float angles[3])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0;
    const float p2 = q3;
    const float m1 = q2;
    const float m2 = -q1;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float n2r = sMr + sPr;
    float u0;
    float u1;
    float u2;
    float u3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt0 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt1 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    float P1;
    float P2;
    float M1;
    float M2;
    float sP;
    float sM;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        P1 = u0;
        P2 = u3;
        M1 = u2;
        M2 = -u1;
        sP = u0*u0 + u3*u3;
        sM = u1*u1 + u2*u2;
    }
    const float nP = sqrtf(sP);
    const float nM = sqrtf(sM);
    const float e2 = 2.0F*atan2f(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = atan2f(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = atan2f(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = atan2f(zt2 + zt3, zt4 - zt5);
        r3 = atan2f(zt2 - zt3, zt4 + zt5);
    }
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * Intrinsic zyz Euler angles of a DCM: first/third in (-pi, pi], middle in [0, pi]; atan2 of the
 * entries that carry the outer angles (full relative precision near gimbal lock), the first
 * angle from R R_3(-third) (consistent with the third), third angle 0 at gimbal lock.
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zyz_f32(const float R[9], float angles[3])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const float y3 = R21;
    const float x3 = -R20;
    const float y1_ = R12;
    const float x1 = R02;
    const float n1 = sqrtf(x1*x1 + y1_*y1_);
    float r3;
    float c3;
    float s3;
    float e2;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0F;
        c3 = 1.0F;
        s3 = 0.0F;
        e2 = atan2f(n1, R22);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = atan2f(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = atan2f(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = atan2f(-R00*s3 - R01*c3, R10*s3 + R11*c3);
    float e1;
    if (r1 <= -3.1415927F) {  /* -pi -> pi */
        e1 = r1 + 6.2831855F;
    } else {  /* in range */
        e1 = r1;
    }
    float e3;
    if (r3 <= -3.1415927F) {  /* -pi -> pi */
        e3 = r3 + 6.2831855F;
    } else {  /* in range */
        e3 = r3;
    }
    angles[0] = e1;
    angles[1] = e2;
    angles[2] = e3;
}

/*
 * DCM of roll, pitch, yaw (intrinsic zyx).
 * Operations: 12 mul, 4 add, 1 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_rpy_to_dcm_f32(const float rpy[3], float R[9])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_R[9];
    att_euler_zyx_to_dcm_f32(in_angles, out_R);
    R[0] = out_R[0];
    R[1] = out_R[1];
    R[2] = out_R[2];
    R[3] = out_R[3];
    R[4] = out_R[4];
    R[5] = out_R[5];
    R[6] = out_R[6];
    R[7] = out_R[7];
    R[8] = out_R[8];
}

/*
 * Quaternion of roll, pitch, yaw.
 * Operations: 15 mul, 4 add, 6 trans, 1 call (worst-case path, called functions included).
 */
void att_rpy_to_quat_f32(const float rpy[3], float q[4])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_q[4];
    att_euler_zyx_to_quat_f32(in_angles, out_q);
    q[0] = out_q[0];
    q[1] = out_q[1];
    q[2] = out_q[2];
    q[3] = out_q[3];
}

/*
 * Roll, pitch, yaw of q (eq. 34 with atan2; pitch in [-pi/2, pi/2]).
 * Operations: 23 mul, 23 add, 1 div, 2 sqrt, 3 trans, 9 cmp, 7 branch, 1 call, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_rpy_f32(const float q[4], float rpy[3])
{
    float out_angles[3];
    att_quat_to_euler_zyx_f32(q, out_angles);
    rpy[0] = out_angles[2];
    rpy[1] = out_angles[1];
    rpy[2] = out_angles[0];
}

/*
 * Roll, pitch, yaw of a DCM.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_dcm_to_rpy_f32(const float R[9], float rpy[3])
{
    float out_angles[3];
    att_dcm_to_euler_zyx_f32(R, out_angles);
    rpy[0] = out_angles[2];
    rpy[1] = out_angles[1];
    rpy[2] = out_angles[0];
}

/*
 * C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_att_to_dcm_f32(const float att[3], float R[9])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float in_angles[3] = {att2, att0, att1};
    float out_R[9];
    att_euler_zxy_to_dcm_f32(in_angles, out_R);
    R[0] = out_R[0];
    R[1] = out_R[1];
    R[2] = out_R[2];
    R[3] = out_R[3];
    R[4] = out_R[4];
    R[5] = out_R[5];
    R[6] = out_R[6];
    R[7] = out_R[7];
    R[8] = out_R[8];
}

/*
 * Seed section IV attitude [pitch, roll, yaw] of a DCM; pitch in [-pi/2, pi/2].
 * Operations: 8 mul, 14 add, 2 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_dcm_to_att_f32(const float R[9], float att[3])
{
    float out_angles[3];
    att_dcm_to_euler_zxy_f32(R, out_angles);
    att[0] = out_angles[1];
    att[1] = out_angles[2];
    att[2] = out_angles[0];
}

/*
 * Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t + h)
 * = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.
 * Operations: 15 mul, 8 add, 1 neg (worst-case path, called functions included).
 */
void att_quat_derivative_f32(const float q[4], const float omega[3], float qdot[4])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float hx = 0.5F*omega0;
    const float hy = 0.5F*omega1;
    const float hz = 0.5F*omega2;
    qdot[0] = -hx*q1 - hy*q2 - hz*q3;
    qdot[1] = hx*q0 + hz*q2 - hy*q3;
    qdot[2] = hx*q3 + hy*q0 - hz*q1;
    qdot[3] = hy*q1 + hz*q0 - hx*q2;
}

/*
 * DCM kinematics Rdot = R [omega]x, omega the body rate; derived from R(t + h) = R(t)
 * exp([omega]x h) (an attitude R is a rotation; any R is accepted).
 * Operations: 18 mul, 9 add (worst-case path, called functions included).
 */
void att_dcm_derivative_f32(const float R[9], const float omega[3], float Rdot[9])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    Rdot[0] = R01*omega2 - R02*omega1;
    Rdot[1] = R02*omega0 - R00*omega2;
    Rdot[2] = R00*omega1 - R01*omega0;
    Rdot[3] = R11*omega2 - R12*omega1;
    Rdot[4] = R12*omega0 - R10*omega2;
    Rdot[5] = R10*omega1 - R11*omega0;
    Rdot[6] = R21*omega2 - R22*omega1;
    Rdot[7] = R22*omega0 - R20*omega2;
    Rdot[8] = R20*omega1 - R21*omega0;
}

/*
 * Exact attitude update for constant body rate omega over dt: q (x) q(omega dt), normalised (so
 * a q that drifted off |q| = 1 is brought back; q(phi) as rotvec_to_quat: derived Taylor branch
 * below its switch point, finite for every finite omega dt, also |omega dt| near 2 pi).
 * Operations: 58 mul, 31 add, 4 div, 2 sqrt, 2 trans, 8 cmp, 6 branch, 3 call, 7 abs (worst-case
 * path, called functions included).
 */
void att_quat_integrate_f32(const float q[4], const float omega[3], float dt, float q_next[4])
{
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float phi0 = dt*omega0;
    const float phi1 = dt*omega1;
    const float phi2 = dt*omega2;
    const float in_phi[3] = {phi0, phi1, phi2};
    float out_q[4];
    att_rotvec_to_quat_f32(in_phi, out_q);
    float out_r[4];
    att_quat_multiply_f32(q, out_q, out_r);
    float out_qn[4];
    att_quat_normalize_f32(out_r, out_qn);
    q_next[0] = out_qn[0];
    q_next[1] = out_qn[1];
    q_next[2] = out_qn[2];
    q_next[3] = out_qn[3];
}

/*
 * Exact attitude update for constant body rate omega over dt: R exp([omega dt]x) (rotvec_to_dcm
 * of phi = omega dt, then the product; not re-orthonormalised, so an orthogonality error of R is
 * carried, not corrected).
 * Operations: 61 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_dcm_integrate_f32(const float R[9], const float omega[3], float dt, float R_next[9])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float phi0 = dt*omega0;
    const float phi1 = dt*omega1;
    const float phi2 = dt*omega2;
    const float in_phi[3] = {phi0, phi1, phi2};
    float out_R[9];
    att_rotvec_to_dcm_f32(in_phi, out_R);
    R_next[0] = out_R[0]*R00 + out_R[3]*R01 + out_R[6]*R02;
    R_next[1] = out_R[1]*R00 + out_R[4]*R01 + out_R[7]*R02;
    R_next[2] = out_R[2]*R00 + out_R[5]*R01 + out_R[8]*R02;
    R_next[3] = out_R[0]*R10 + out_R[3]*R11 + out_R[6]*R12;
    R_next[4] = out_R[1]*R10 + out_R[4]*R11 + out_R[7]*R12;
    R_next[5] = out_R[2]*R10 + out_R[5]*R11 + out_R[8]*R12;
    R_next[6] = out_R[0]*R20 + out_R[3]*R21 + out_R[6]*R22;
    R_next[7] = out_R[1]*R20 + out_R[4]*R21 + out_R[7]*R22;
    R_next[8] = out_R[2]*R20 + out_R[5]*R21 + out_R[8]*R22;
}

/*
 * Body angular velocity of intrinsic xyz angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_x R_y R_z.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xyz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = c3*zt0 + rates1*s3;
        w1 = c3*rates1 - s3*zt0;
        w2 = rates0*s2 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic xyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xyz_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega0*zt0;
        const float zt2 = omega1*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega1 + omega0*s3;
        r3 = omega2 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic xzy angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_x R_z R_y.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xzy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = c3*zt0 - rates1*s3;
        w1 = rates2 - rates0*s2;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic xzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xzy_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega0*zt0;
        const float zt2 = omega2*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega2 - omega0*s3;
        r3 = omega1 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic yxz angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_y R_x R_z.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yxz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = c3*rates1 + s3*zt0;
        w1 = c3*zt0 - rates1*s3;
        w2 = rates2 - rates0*s2;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic yxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yxz_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega1*zt0;
        const float zt2 = omega0*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega0 - omega1*s3;
        r3 = omega2 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic yzx angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_y R_z R_x.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yzx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = rates0*s2 + rates2;
        w1 = c3*zt0 + rates1*s3;
        w2 = c3*rates1 - s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic yzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yzx_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega1*zt0;
        const float zt2 = omega2*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega2 + omega1*s3;
        r3 = omega0 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic zxy angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_z R_x R_y.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zxy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = c3*rates1 - s3*zt0;
        w1 = rates0*s2 + rates2;
        w2 = c3*zt0 + rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic zxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zxy_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega2*zt0;
        const float zt2 = omega0*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega0 + omega2*s3;
        r3 = omega1 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic zyx angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_z R_y R_x.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zyx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = c2*rates0;
        w0 = rates2 - rates0*s2;
        w1 = c3*rates1 + s3*zt0;
        w2 = c3*zt0 - rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic zyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -cos(alpha2). Singular at gimbal lock (alpha2 = +-pi/2 (cos alpha2 = 0)): NaN in all three
 * rates when |cos alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zyx_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = c2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega2*zt0;
        const float zt2 = omega1*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega1 - omega2*s3;
        r3 = omega0 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic xyx angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_x R_y R_x.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xyx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = c2*rates0 + rates2;
        w1 = c3*rates1 + s3*zt0;
        w2 = c3*zt0 - rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic xyx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xyx_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega2*zt0;
        const float zt2 = omega1*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega1 - omega2*s3;
        r3 = omega0 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic xzx angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_x R_z R_x.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xzx_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = c2*rates0 + rates2;
        w1 = rates1*s3 - c3*zt0;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic xzx Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xzx_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt2 = omega2*s3*zt0;
        const float zt1 = c3*omega1*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega2 + omega1*s3;
        r3 = c2*zt1 + omega0 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic yxy angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_y R_x R_y.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yxy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = c3*rates1 + s3*zt0;
        w1 = c2*rates0 + rates2;
        w2 = rates1*s3 - c3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic yxy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yxy_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt2 = omega0*s3*zt0;
        const float zt1 = c3*omega2*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega0 + omega2*s3;
        r3 = c2*zt1 + omega1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic yzy angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_y R_z R_y.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yzy_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = c3*zt0 - rates1*s3;
        w1 = c2*rates0 + rates2;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic yzy Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yzy_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega0*zt0;
        const float zt2 = omega2*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega2 - omega0*s3;
        r3 = omega1 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic zxz angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_z R_x R_z.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zxz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = c3*rates1 + s3*zt0;
        w1 = c3*zt0 - rates1*s3;
        w2 = c2*rates0 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic zxz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zxz_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*omega1*zt0;
        const float zt2 = omega0*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega0 - omega1*s3;
        r3 = omega2 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body angular velocity of intrinsic zyz angles changing at `rates`: omega = J(alpha2, alpha3)
 * rates, [omega]x = R^T dR/dt, R = R_z R_y R_z.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zyz_rates_to_omega_f32(const float angles[3], const float rates[3], float omega[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float rates2 = rates[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    float w0;
    float w1;
    float w2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt0 = rates0*s2;
        w0 = rates1*s3 - c3*zt0;
        w1 = c3*rates1 + s3*zt0;
        w2 = c2*rates0 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = NAN;
        w1 = NAN;
        w2 = NAN;
    }
    omega[0] = w0;
    omega[1] = w1;
    omega[2] = w2;
}

/*
 * Intrinsic zyz Euler angle rates of the body rate omega: rates = adj(J) omega / det J, det J =
 * -sin(alpha2). Singular at gimbal lock (alpha2 = 0 or pi (sin alpha2 = 0)): NaN in all three
 * rates when |sin alpha2| <= one ulp of 1 (C, NumPy and CasADi, whose if_else takes the same NaN
 * arm; CasADi derivatives there are 0, finite elsewhere).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zyz_rates_f32(const float angles[3], const float omega[3], float rates[3])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float c2 = cosf(angles1);
    const float s2 = sinf(angles1);
    const float c3 = cosf(angles2);
    const float s3 = sinf(angles2);
    const float dj = s2;
    float r1;
    float r2;
    float r3;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt2 = omega1*s3*zt0;
        const float zt1 = c3*omega0*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega1 + omega0*s3;
        r3 = c2*zt1 + omega2 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = NAN;
        r2 = NAN;
        r3 = NAN;
    }
    rates[0] = r1;
    rates[1] = r2;
    rates[2] = r3;
}

/*
 * Body rate of roll, pitch, yaw changing at rpy_rates.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path, called
 * functions included).
 */
void att_rpy_rates_to_omega_f32(const float rpy[3], const float rpy_rates[3], float omega[3])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float rpy_rates0 = rpy_rates[0];
    const float rpy_rates1 = rpy_rates[1];
    const float rpy_rates2 = rpy_rates[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    const float in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    float out_omega[3];
    att_euler_zyx_rates_to_omega_f32(in_angles, in_rates, out_omega);
    omega[0] = out_omega[0];
    omega[1] = out_omega[1];
    omega[2] = out_omega[2];
}

/*
 * Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_rpy_rates_f32(const float rpy[3], const float omega[3], float rpy_rates[3])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_rates[3];
    att_omega_to_euler_zyx_rates_f32(in_angles, omega, out_rates);
    rpy_rates[0] = out_rates[2];
    rpy_rates[1] = out_rates[1];
    rpy_rates[2] = out_rates[0];
}

/*
 * Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path, called
 * functions included).
 */
void att_att_rates_to_omega_f32(const float att[3], const float att_rates[3], float omega[3])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float att_rates0 = att_rates[0];
    const float att_rates1 = att_rates[1];
    const float att_rates2 = att_rates[2];
    const float in_angles[3] = {att2, att0, att1};
    const float in_rates[3] = {att_rates2, att_rates0, att_rates1};
    float out_omega[3];
    att_euler_zxy_rates_to_omega_f32(in_angles, in_rates, out_omega);
    omega[0] = out_omega[0];
    omega[1] = out_omega[1];
    omega[2] = out_omega[2];
}

/*
 * Seed section IV attitude rates [pitch, roll, yaw] of the body rate omega; NaN at pitch =
 * +-pi/2.
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_att_rates_f32(const float att[3], const float omega[3], float att_rates[3])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float in_angles[3] = {att2, att0, att1};
    float out_rates[3];
    att_omega_to_euler_zxy_rates_f32(in_angles, omega, out_rates);
    att_rates[0] = out_rates[1];
    att_rates[1] = out_rates[2];
    att_rates[2] = out_rates[0];
}

/*
 * Bortz rotation-vector equation phi_dot = omega + 1/2 phi x omega + (1 - (theta/2)
 * cot(theta/2))/theta^2 phi x (phi x omega), theta = |phi|: the inverse right Jacobian of SO(3)
 * applied to the body rate (derived); Taylor form of the coefficient below the derived switch
 * point. Singular at |phi| = 2 pi (the coefficient has a pole: about 1/(theta (2 pi - theta))
 * there).
 * Operations: 34 mul, 27 add, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch (worst-case path, called
 * functions included).
 */
void att_rotvec_derivative_f32(const float phi[3], const float omega[3], float phi_dot[3])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float cx = omega2*phi1 - omega1*phi2;
    const float cy = omega0*phi2 - omega2*phi0;
    const float cz = omega1*phi0 - omega0*phi1;
    float dc;
    if (t2 < ATT_BORTZ_SMALL_F32) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.9535176e-23F*t2 + 3.534707e-21F) + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else {  /* closed form */
        const float zt0 = 0.5F*sqrtf(t2);
        dc = (1.0F - zt0/tanf(zt0))/t2;
    }
    phi_dot[0] = 0.5F*cx + dc*(cz*phi1 - cy*phi2) + omega0;
    phi_dot[1] = 0.5F*cy + dc*(cx*phi2 - cz*phi0) + omega1;
    phi_dot[2] = 0.5F*cz + dc*(cy*phi0 - cx*phi1) + omega2;
}

/*
 * Coning-compensated rotation vector from N = 1 gyro angle increments over equal subintervals:
 * the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3 1/12
 * (half-apex angle a, cone frequency Omega, update time T).
 * Operations: none (worst-case path, called functions included).
 */
void att_coning_rotvec_n1_f32(const float dtheta[3], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    phi[0] = dtheta00;
    phi[1] = dtheta01;
    phi[2] = dtheta02;
}

/*
 * Coning-compensated rotation vector from N = 2 gyro angle increments over equal subintervals:
 * sum dtheta_i + (sum_(i<2) k_i dtheta_i) x dtheta_2, k = (2/3) derived for classical coning;
 * coning drift per update a^2 (Omega T/2)^5 1/30 (half-apex angle a, cone frequency Omega,
 * update time T).
 * Operations: 9 mul, 9 add (worst-case path, called functions included).
 */
void att_coning_rotvec_n2_f32(const float dtheta[6], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    const float dtheta10 = dtheta[3];
    const float dtheta11 = dtheta[4];
    const float dtheta12 = dtheta[5];
    const float cx = 0.6666667F*dtheta00;
    const float cy = 0.6666667F*dtheta01;
    const float cz = 0.6666667F*dtheta02;
    phi[0] = cy*dtheta12 + dtheta00 + dtheta10 - cz*dtheta11;
    phi[1] = cz*dtheta10 + dtheta01 + dtheta11 - cx*dtheta12;
    phi[2] = cx*dtheta11 + dtheta02 + dtheta12 - cy*dtheta10;
}

/*
 * Coning-compensated rotation vector from N = 3 gyro angle increments over equal subintervals:
 * sum dtheta_i + (sum_(i<3) k_i dtheta_i) x dtheta_3, k = (9/20, 27/20) derived for classical
 * coning; coning drift per update a^2 (Omega T/3)^7 3/280 (half-apex angle a, cone frequency
 * Omega, update time T).
 * Operations: 12 mul, 15 add (worst-case path, called functions included).
 */
void att_coning_rotvec_n3_f32(const float dtheta[9], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    const float dtheta10 = dtheta[3];
    const float dtheta11 = dtheta[4];
    const float dtheta12 = dtheta[5];
    const float dtheta20 = dtheta[6];
    const float dtheta21 = dtheta[7];
    const float dtheta22 = dtheta[8];
    const float cx = 0.45F*dtheta00 + 1.35F*dtheta10;
    const float cy = 0.45F*dtheta01 + 1.35F*dtheta11;
    const float cz = 0.45F*dtheta02 + 1.35F*dtheta12;
    phi[0] = cy*dtheta22 + dtheta00 + dtheta10 + dtheta20 - cz*dtheta21;
    phi[1] = cz*dtheta20 + dtheta01 + dtheta11 + dtheta21 - cx*dtheta22;
    phi[2] = cx*dtheta21 + dtheta02 + dtheta12 + dtheta22 - cy*dtheta20;
}

/*
 * Coning-compensated rotation vector from N = 4 gyro angle increments over equal subintervals:
 * sum dtheta_i + (sum_(i<4) k_i dtheta_i) x dtheta_4, k = (18/35, 92/105, 214/105) derived for
 * classical coning; coning drift per update a^2 (Omega T/4)^9 1/315 (half-apex angle a, cone
 * frequency Omega, update time T).
 * Operations: 15 mul, 21 add (worst-case path, called functions included).
 */
void att_coning_rotvec_n4_f32(const float dtheta[12], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    const float dtheta10 = dtheta[3];
    const float dtheta11 = dtheta[4];
    const float dtheta12 = dtheta[5];
    const float dtheta20 = dtheta[6];
    const float dtheta21 = dtheta[7];
    const float dtheta22 = dtheta[8];
    const float dtheta30 = dtheta[9];
    const float dtheta31 = dtheta[10];
    const float dtheta32 = dtheta[11];
    const float cx = 0.51428574F*dtheta00 + 0.8761905F*dtheta10 + 2.0380952F*dtheta20;
    const float cy = 0.51428574F*dtheta01 + 0.8761905F*dtheta11 + 2.0380952F*dtheta21;
    const float cz = 0.51428574F*dtheta02 + 0.8761905F*dtheta12 + 2.0380952F*dtheta22;
    phi[0] = cy*dtheta32 + dtheta00 + dtheta10 + dtheta20 + dtheta30 - cz*dtheta31;
    phi[1] = cz*dtheta30 + dtheta01 + dtheta11 + dtheta21 + dtheta31 - cx*dtheta32;
    phi[2] = cx*dtheta31 + dtheta02 + dtheta12 + dtheta22 + dtheta32 - cy*dtheta30;
}

/*
 * Coning-compensated rotation vector from N = 5 gyro angle increments over equal subintervals:
 * sum dtheta_i + (sum_(i<5) k_i dtheta_i) x dtheta_5, k = (125/252, 25/24, 325/252, 1375/504)
 * derived for classical coning; coning drift per update a^2 (Omega T/5)^11 5/5544 (half-apex
 * angle a, cone frequency Omega, update time T).
 * Operations: 18 mul, 27 add (worst-case path, called functions included).
 */
void att_coning_rotvec_n5_f32(const float dtheta[15], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    const float dtheta10 = dtheta[3];
    const float dtheta11 = dtheta[4];
    const float dtheta12 = dtheta[5];
    const float dtheta20 = dtheta[6];
    const float dtheta21 = dtheta[7];
    const float dtheta22 = dtheta[8];
    const float dtheta30 = dtheta[9];
    const float dtheta31 = dtheta[10];
    const float dtheta32 = dtheta[11];
    const float dtheta40 = dtheta[12];
    const float dtheta41 = dtheta[13];
    const float dtheta42 = dtheta[14];
    const float cx = 0.49603173F*dtheta00 + 1.0416666F*dtheta10 + 1.2896825F*dtheta20 + 2.7281747F*dtheta30;
    const float cy = 0.49603173F*dtheta01 + 1.0416666F*dtheta11 + 1.2896825F*dtheta21 + 2.7281747F*dtheta31;
    const float cz = 0.49603173F*dtheta02 + 1.0416666F*dtheta12 + 1.2896825F*dtheta22 + 2.7281747F*dtheta32;
    phi[0] = cy*dtheta42 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40 - cz*dtheta41;
    phi[1] = cz*dtheta40 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41 - cx*dtheta42;
    phi[2] = cx*dtheta41 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42 - cy*dtheta40;
}

/*
 * Coning-compensated rotation vector from N = 6 gyro angle increments over equal subintervals:
 * sum dtheta_i + (sum_(i<6) k_i dtheta_i) x dtheta_6, k = (463/924, 2279/2310, 608/385,
 * 3917/2310, 15797/4620) derived for classical coning; coning drift per update a^2 (Omega
 * T/6)^13 1/4004 (half-apex angle a, cone frequency Omega, update time T).
 * Operations: 21 mul, 33 add (worst-case path, called functions included).
 */
void att_coning_rotvec_n6_f32(const float dtheta[18], float phi[3])
{
    const float dtheta00 = dtheta[0];
    const float dtheta01 = dtheta[1];
    const float dtheta02 = dtheta[2];
    const float dtheta10 = dtheta[3];
    const float dtheta11 = dtheta[4];
    const float dtheta12 = dtheta[5];
    const float dtheta20 = dtheta[6];
    const float dtheta21 = dtheta[7];
    const float dtheta22 = dtheta[8];
    const float dtheta30 = dtheta[9];
    const float dtheta31 = dtheta[10];
    const float dtheta32 = dtheta[11];
    const float dtheta40 = dtheta[12];
    const float dtheta41 = dtheta[13];
    const float dtheta42 = dtheta[14];
    const float dtheta50 = dtheta[15];
    const float dtheta51 = dtheta[16];
    const float dtheta52 = dtheta[17];
    const float cx = 0.50108224F*dtheta00 + 0.9865801F*dtheta10 + 1.5792208F*dtheta20 + 1.695671F*dtheta30 + 3.419264F*dtheta40;
    const float cy = 0.50108224F*dtheta01 + 0.9865801F*dtheta11 + 1.5792208F*dtheta21 + 1.695671F*dtheta31 + 3.419264F*dtheta41;
    const float cz = 0.50108224F*dtheta02 + 0.9865801F*dtheta12 + 1.5792208F*dtheta22 + 1.695671F*dtheta32 + 3.419264F*dtheta42;
    phi[0] = cy*dtheta52 + dtheta00 + dtheta10 + dtheta20 + dtheta30 + dtheta40 + dtheta50 - cz*dtheta51;
    phi[1] = cz*dtheta50 + dtheta01 + dtheta11 + dtheta21 + dtheta31 + dtheta41 + dtheta51 - cx*dtheta52;
    phi[2] = cx*dtheta51 + dtheta02 + dtheta12 + dtheta22 + dtheta32 + dtheta42 + dtheta52 - cy*dtheta50;
}

/*
 * Right Jacobian of SO(3), Jr(phi) = sum (-[phi]x)^n/(n+1)! = I - (1-cos t)/t^2 [phi]x + (t-sin
 * t)/t^3 [phi]x^2, t = |phi|; exp(phi + d) = exp(phi) exp(Jr d) + O(d^2). Evaluated as sin t/t I
 * + (t-sin t)/t^3 phi phi^T - (1-cos t)/t^2 [phi]x with derived Taylor branches. Jr(dtheta) is
 * the tangent Jacobian of q boxplus dtheta w.r.t. dtheta (that w.r.t. q is
 * rotvec_to_dcm(-dtheta)).
 * Operations: 32 mul, 23 add, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch (worst-case path, called
 * functions included).
 */
void att_so3_right_jacobian_f32(const float phi[3], float Jr[9])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float tn = sqrtf(t2);
    float s;
    float a;
    float b;
    if (t2 < ATT_JR_SMALL_F32) {  /* Taylor */
        s = t2*(0.008333334F*t2 - 0.16666667F) + 1.0F;
        a = t2*(0.0013888889F*t2 - 0.041666668F) + 0.5F;
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F) + 0.16666667F;
    } else if (t2 < ATT_JR_SERIES_F32) {  /* closed form, Taylor */
        s = sinf(tn)/tn;
        a = 2.0F*sinf(0.5F*tn)*sinf(0.5F*tn)/(tn*tn);
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F) + 0.16666667F;
    } else {  /* closed form */
        const float zt0 = sinf(tn);
        s = zt0/tn;
        a = 2.0F*sinf(0.5F*tn)*sinf(0.5F*tn)/(tn*tn);
        b = (tn - zt0)/(tn*tn*tn);
    }
    const float zt5 = b*phi0;
    const float zt6 = b*phi1*phi2;
    const float zt1 = a*phi2;
    const float zt2 = zt5;
    const float zt3 = a*phi1;
    const float zt4 = a*phi0;
    Jr[0] = b*phi0*phi0 + s;
    Jr[1] = phi1*zt2 + zt1;
    Jr[2] = phi2*zt5 - zt3;
    Jr[3] = phi1*zt5 - zt1;
    Jr[4] = b*phi1*phi1 + s;
    Jr[5] = zt4 + zt6;
    Jr[6] = phi2*zt2 + zt3;
    Jr[7] = zt6 - zt4;
    Jr[8] = b*phi2*phi2 + s;
}

/*
 * Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) =
 * exp(Jl d) exp(phi) + O(d^2).
 * Operations: 32 mul, 23 add, 3 neg, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch, 1 call (worst-case
 * path, called functions included).
 */
void att_so3_left_jacobian_f32(const float phi[3], float Jl[9])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float in_phi[3] = {-phi0, -phi1, -phi2};
    float out_Jr[9];
    att_so3_right_jacobian_f32(in_phi, out_Jr);
    Jl[0] = out_Jr[0];
    Jl[1] = out_Jr[1];
    Jl[2] = out_Jr[2];
    Jl[3] = out_Jr[3];
    Jl[4] = out_Jr[4];
    Jl[5] = out_Jr[5];
    Jl[6] = out_Jr[6];
    Jl[7] = out_Jr[7];
    Jl[8] = out_Jr[8];
}

/*
 * Inverse right Jacobian of SO(3), Jr(phi)^-1 = I + [phi]x/2 + (1-(t/2)cot(t/2))/t^2 [phi]x^2, t
 * = |phi| (solved for symbolically; proven Jr Jr^-1 = I). Evaluated as (t/2)cot(t/2) I +
 * (1-(t/2)cot(t/2))/t^2 phi phi^T + [phi]x/2 with derived Taylor branches. Meant for |phi| < 2
 * pi (boxminus results have |phi| <= pi): it grows like 1/(2 pi - |phi|) towards 2 pi and is
 * inf/NaN at |phi| = 2 pi k, k >= 1 (det Jr = 0).
 * Operations: 31 mul, 25 add, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch (worst-case path, called
 * functions included).
 */
void att_so3_right_jacobian_inv_f32(const float phi[3], float Jr_inv[9])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float tn = sqrtf(t2);
    float g;
    float c;
    if (t2 < ATT_JRINV_SMALL_F32) {  /* Taylor */
        g = t2*(-0.083333336F - 0.0013888889F*t2) + 1.0F;
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else if (t2 < ATT_JRINV_SERIES_F32) {  /* closed form, Taylor */
        const float zt0 = 0.5F*tn;
        g = zt0/tanf(zt0);
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else {  /* closed form */
        const float zt1 = 0.5F*tn;
        const float zt2 = zt1/tanf(zt1);
        g = zt2;
        c = (1.0F - zt2)/(tn*tn);
    }
    const float zt3 = 0.5F*phi2;
    const float zt4 = c*phi0;
    const float zt5 = phi1*zt4;
    const float zt6 = 0.5F*phi1;
    const float zt7 = phi2*zt4;
    const float zt8 = 0.5F*phi0;
    const float zt9 = c*phi1*phi2;
    Jr_inv[0] = c*phi0*phi0 + g;
    Jr_inv[1] = zt5 - zt3;
    Jr_inv[2] = zt6 + zt7;
    Jr_inv[3] = zt3 + zt5;
    Jr_inv[4] = c*phi1*phi1 + g;
    Jr_inv[5] = zt9 - zt8;
    Jr_inv[6] = zt7 - zt6;
    Jr_inv[7] = zt8 + zt9;
    Jr_inv[8] = c*phi2*phi2 + g;
}

/*
 * Inverse left Jacobian of SO(3), Jl(phi)^-1 = Jr(-phi)^-1 (proven) = I - [phi]x/2 +
 * (1-(t/2)cot(t/2))/t^2 [phi]x^2; meant for |phi| < 2 pi, singular at |phi| = 2 pi k, k >= 1.
 * Operations: 31 mul, 25 add, 3 neg, 2 div, 1 sqrt, 1 trans, 2 cmp, 2 branch, 1 call (worst-case
 * path, called functions included).
 */
void att_so3_left_jacobian_inv_f32(const float phi[3], float Jl_inv[9])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float in_phi[3] = {-phi0, -phi1, -phi2};
    float out_Jr_inv[9];
    att_so3_right_jacobian_inv_f32(in_phi, out_Jr_inv);
    Jl_inv[0] = out_Jr_inv[0];
    Jl_inv[1] = out_Jr_inv[1];
    Jl_inv[2] = out_Jr_inv[2];
    Jl_inv[3] = out_Jr_inv[3];
    Jl_inv[4] = out_Jr_inv[4];
    Jl_inv[5] = out_Jr_inv[5];
    Jl_inv[6] = out_Jr_inv[6];
    Jl_inv[7] = out_Jr_inv[7];
    Jl_inv[8] = out_Jr_inv[8];
}

/*
 * q boxplus dtheta = q (x) exp(dtheta/2) (right, body-frame increment; the sign of the result is
 * not normalised). Its tangent Jacobians: Jr(dtheta) w.r.t. dtheta (so3_right_jacobian),
 * rotvec_to_dcm(-dtheta) w.r.t. q.
 * Operations: 35 mul, 22 add, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs (worst-case
 * path, called functions included).
 */
void att_quat_boxplus_f32(const float q[4], const float dtheta[3], float qp[4])
{
    float out_q[4];
    att_rotvec_to_quat_f32(dtheta, out_q);
    float out_r[4];
    att_quat_multiply_f32(q, out_q, out_r);
    qp[0] = out_r[0];
    qp[1] = out_r[1];
    qp[2] = out_r[2];
    qp[3] = out_r[3];
}

/*
 * q1 boxminus q0 = log(q0* (x) q1), the shortest rotation vector (|dtheta| <= pi) with q0
 * boxplus dtheta = +-q1.
 * Operations: 39 mul, 22 add, 7 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 2 call, 4 abs
 * (worst-case path, called functions included).
 */
void att_quat_boxminus_f32(const float q1[4], const float q0[4], float dtheta[3])
{
    const float q00 = q0[0];
    const float q01 = q0[1];
    const float q02 = q0[2];
    const float q03 = q0[3];
    const float in_p[4] = {q00, -q01, -q02, -q03};
    float out_r[4];
    att_quat_multiply_f32(in_p, q1, out_r);
    float out_phi[3];
    att_quat_to_rotvec_f32(out_r, out_phi);
    dtheta[0] = out_phi[0];
    dtheta[1] = out_phi[1];
    dtheta[2] = out_phi[2];
}

/*
 * R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).
 * Operations: 58 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_dcm_boxplus_f32(const float R[9], const float dtheta[3], float Rp[9])
{
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    float out_R[9];
    att_rotvec_to_dcm_f32(dtheta, out_R);
    Rp[0] = R00*out_R[0] + R01*out_R[3] + R02*out_R[6];
    Rp[1] = R00*out_R[1] + R01*out_R[4] + R02*out_R[7];
    Rp[2] = R00*out_R[2] + R01*out_R[5] + R02*out_R[8];
    Rp[3] = R10*out_R[0] + R11*out_R[3] + R12*out_R[6];
    Rp[4] = R10*out_R[1] + R11*out_R[4] + R12*out_R[7];
    Rp[5] = R10*out_R[2] + R11*out_R[5] + R12*out_R[8];
    Rp[6] = R20*out_R[0] + R21*out_R[3] + R22*out_R[6];
    Rp[7] = R20*out_R[1] + R21*out_R[4] + R22*out_R[7];
    Rp[8] = R20*out_R[2] + R21*out_R[5] + R22*out_R[8];
}

/*
 * R1 boxminus R0 = log(R0^T R1), the shortest rotation vector (|dtheta| <= pi), via the
 * branch-safe quaternion (dcm_to_rotvec).
 * Operations: 54 mul, 46 add, 8 neg, 4 div, 2 sqrt, 1 trans, 16 cmp, 10 branch, 3 call, 6 abs
 * (worst-case path, called functions included).
 */
void att_dcm_boxminus_f32(const float R1[9], const float R0[9], float dtheta[3])
{
    const float R100 = R1[0];
    const float R101 = R1[1];
    const float R102 = R1[2];
    const float R110 = R1[3];
    const float R111 = R1[4];
    const float R112 = R1[5];
    const float R120 = R1[6];
    const float R121 = R1[7];
    const float R122 = R1[8];
    const float R000 = R0[0];
    const float R001 = R0[1];
    const float R002 = R0[2];
    const float R010 = R0[3];
    const float R011 = R0[4];
    const float R012 = R0[5];
    const float R020 = R0[6];
    const float R021 = R0[7];
    const float R022 = R0[8];
    const float m0 = R000*R100 + R010*R110 + R020*R120;
    const float m1 = R000*R101 + R010*R111 + R020*R121;
    const float m2 = R000*R102 + R010*R112 + R020*R122;
    const float m3 = R001*R100 + R011*R110 + R021*R120;
    const float m4 = R001*R101 + R011*R111 + R021*R121;
    const float m5 = R001*R102 + R011*R112 + R021*R122;
    const float m6 = R002*R100 + R012*R110 + R022*R120;
    const float m7 = R002*R101 + R012*R111 + R022*R121;
    const float m8 = R002*R102 + R012*R112 + R022*R122;
    const float in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    float out_phi[3];
    att_dcm_to_rotvec_f32(in_R, out_phi);
    dtheta[0] = out_phi[0];
    dtheta[1] = out_phi[1];
    dtheta[2] = out_phi[2];
}

/*
 * d((q1 boxplus e) boxminus q0)/de at e = 0: Jr^-1(q1 boxminus q0) (tangent Jacobian; the same
 * for dcm_boxminus).
 * Operations: 70 mul, 47 add, 7 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 4 call, 4 abs
 * (worst-case path, called functions included).
 */
void att_quat_boxminus_jacobian_q1_f32(const float q1[4], const float q0[4], float J[9])
{
    float out_dtheta[3];
    att_quat_boxminus_f32(q1, q0, out_dtheta);
    float out_Jr_inv[9];
    att_so3_right_jacobian_inv_f32(out_dtheta, out_Jr_inv);
    J[0] = out_Jr_inv[0];
    J[1] = out_Jr_inv[1];
    J[2] = out_Jr_inv[2];
    J[3] = out_Jr_inv[3];
    J[4] = out_Jr_inv[4];
    J[5] = out_Jr_inv[5];
    J[6] = out_Jr_inv[6];
    J[7] = out_Jr_inv[7];
    J[8] = out_Jr_inv[8];
}

/*
 * d(q1 boxminus (q0 boxplus e))/de at e = 0: -Jl^-1(q1 boxminus q0) (tangent Jacobian; the same
 * for dcm_boxminus).
 * Operations: 70 mul, 47 add, 19 neg, 5 div, 2 sqrt, 2 trans, 9 cmp, 7 branch, 5 call, 4 abs
 * (worst-case path, called functions included).
 */
void att_quat_boxminus_jacobian_q0_f32(const float q1[4], const float q0[4], float J[9])
{
    float out_dtheta[3];
    att_quat_boxminus_f32(q1, q0, out_dtheta);
    float out_Jl_inv[9];
    att_so3_left_jacobian_inv_f32(out_dtheta, out_Jl_inv);
    J[0] = -out_Jl_inv[0];
    J[1] = -out_Jl_inv[1];
    J[2] = -out_Jl_inv[2];
    J[3] = -out_Jl_inv[3];
    J[4] = -out_Jl_inv[4];
    J[5] = -out_Jl_inv[5];
    J[6] = -out_Jl_inv[6];
    J[7] = -out_Jl_inv[7];
    J[8] = -out_Jl_inv[8];
}

/*
 * Rotate v by the inverse of q: R(q)^T v (= quat_rotate(q*, v); the passive transform v_b =
 * C_n^b v_n).
 * Operations: 18 mul, 15 add, 3 neg, 2 call (worst-case path, called functions included).
 */
void att_quat_inverse_rotate_f32(const float q[4], const float v[3], float v_rot[3])
{
    float out_qc[4];
    att_quat_conjugate_f32(q, out_qc);
    float out_v_rot[3];
    att_quat_rotate_f32(out_qc, v, out_v_rot);
    v_rot[0] = out_v_rot[0];
    v_rot[1] = out_v_rot[1];
    v_rot[2] = out_v_rot[2];
}

/*
 * Angle of the rotation between q0 and q1: 2 atan2(|v|, |w|) of q0* (x) q1 (not acos of a dot
 * product: accurate near 0 and pi; q and -q are the same attitude). NaN for non-finite input.
 * Operations: 20 mul, 21 add, 3 neg, 1 sqrt, 1 trans, 1 cmp, 1 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_quat_angle_f32(const float q0[4], const float q1[4], float *angle)
{
    const float q00 = q0[0];
    const float q01 = q0[1];
    const float q02 = q0[2];
    const float q03 = q0[3];
    const float q10 = q1[0];
    const float q11 = q1[1];
    const float q12 = q1[2];
    const float q13 = q1[3];
    const float sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13;
    const float in_p[4] = {q00, -q01, -q02, -q03};
    float out_r[4];
    att_quat_multiply_f32(in_p, q1, out_r);
    const float s = sqrtf(out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3]);
    float ang;
    if (fabsf(sum8) <= ATT_FINITE_F32) {  /* finite input */
        ang = 2.0F*atan2f(s, fabsf(out_r[0]));
    } else {  /* non-finite input: NaN */
        ang = NAN;
    }
    *angle = ang;
}

/*
 * Angle of the rotation R0^T R1: atan2(|vee(M - M^T)|, trace M - 1), M = R0^T R1 (2 sin and 2
 * cos of the angle; not acos of the trace: accurate near 0 and pi). NaN for non-finite input.
 * Operations: 30 mul, 43 add, 1 sqrt, 1 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_dcm_angle_f32(const float R0[9], const float R1[9], float *angle)
{
    const float R000 = R0[0];
    const float R001 = R0[1];
    const float R002 = R0[2];
    const float R010 = R0[3];
    const float R011 = R0[4];
    const float R012 = R0[5];
    const float R020 = R0[6];
    const float R021 = R0[7];
    const float R022 = R0[8];
    const float R100 = R1[0];
    const float R101 = R1[1];
    const float R102 = R1[2];
    const float R110 = R1[3];
    const float R111 = R1[4];
    const float R112 = R1[5];
    const float R120 = R1[6];
    const float R121 = R1[7];
    const float R122 = R1[8];
    const float sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122;
    const float y0_ = R002*R101 + R012*R111 + R022*R121 - R001*R102 - R011*R112 - R021*R122;
    const float y1_ = R000*R102 + R010*R112 + R020*R122 - R002*R100 - R012*R110 - R022*R120;
    const float y2 = R001*R100 + R011*R110 + R021*R120 - R000*R101 - R010*R111 - R020*R121;
    const float x = R000*R100 + R001*R101 + R002*R102 + R010*R110 + R011*R111 + R012*R112 + R020*R120 + R021*R121 + R022*R122 - 1.0F;
    const float y = sqrtf(y0_*y0_ + y1_*y1_ + y2*y2);
    float ang;
    if (fabsf(sum18) <= ATT_FINITE_F32) {  /* finite input */
        ang = atan2f(y, x);
    } else {  /* non-finite input: NaN */
        ang = NAN;
    }
    *angle = ang;
}

/*
 * Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the log
 * taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180
 * degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates.
 * Operations: 77 mul, 44 add, 7 neg, 5 div, 2 sqrt, 3 trans, 10 cmp, 8 branch, 4 call, 7 abs
 * (worst-case path, called functions included).
 */
void att_quat_slerp_f32(const float q0[4], const float q1[4], float t, float q[4])
{
    const float q00 = q0[0];
    const float q01 = q0[1];
    const float q02 = q0[2];
    const float q03 = q0[3];
    const float in_p[4] = {q00, -q01, -q02, -q03};
    float out_r[4];
    att_quat_multiply_f32(in_p, q1, out_r);
    float out_phi[3];
    att_quat_to_rotvec_f32(out_r, out_phi);
    const float in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_q[4];
    att_rotvec_to_quat_f32(in_phi, out_q);
    float out_r2[4];
    att_quat_multiply_f32(q0, out_q, out_r2);
    q[0] = out_r2[0];
    q[1] = out_r2[1];
    q[2] = out_r2[2];
    q[3] = out_r2[3];
}

/*
 * Minimal rotation taking the direction of a to that of b: axis a x b, angle atan2(|a x b|,
 * a.b), as [qw, u x w/(2 qw)] (u, w the unit vectors) with qw = sqrt((1 + c)/2) for c = u.w >= 0
 * and |u x w|/sqrt(2(1 - c)) otherwise (no cancellation); antiparallel (|u x w| below one ulp, c
 * < 0): the half-turn about u x e_i, e_i the axis of the smallest |u_i|. a and b are divided by
 * sum |x_i| / 4 first (any finite scale down to the smallest normal numbers).
 * Operations: 43 mul, 18 add, 1 neg, 7 div, 5 sqrt, 6 cmp, 4 branch, 12 abs (worst-case path,
 * called functions included).
 */
void att_quat_from_two_vectors_f32(const float a[3], const float b[3], float q[4])
{
    const float a0 = a[0];
    const float a1 = a[1];
    const float a2 = a[2];
    const float b0 = b[0];
    const float b1 = b[1];
    const float b2 = b[2];
    const float ma = 0.25F*fabsf(a0) + 0.25F*fabsf(a1) + 0.25F*fabsf(a2);
    const float zt0 = 1.0F/ma;
    const float mb = 0.25F*fabsf(b0) + 0.25F*fabsf(b1) + 0.25F*fabsf(b2);
    const float zt1 = 1.0F/mb;
    const float sa0 = a0*zt0;
    const float sa1 = a1*zt0;
    const float sa2 = a2*zt0;
    const float sb0 = b0*zt1;
    const float sb1 = b1*zt1;
    const float sb2 = b2*zt1;
    const float ia = 1.0F/sqrtf(sa0*sa0 + sa1*sa1 + sa2*sa2);
    const float ib = 1.0F/sqrtf(sb0*sb0 + sb1*sb1 + sb2*sb2);
    const float u0 = ia*sa0;
    const float u1 = ia*sa1;
    const float u2 = ia*sa2;
    const float w0 = ib*sb0;
    const float w1 = ib*sb1;
    const float w2 = ib*sb2;
    const float x0 = u1*w2 - u2*w1;
    const float x1 = u2*w0 - u0*w2;
    const float x2 = u0*w1 - u1*w0;
    const float c = u0*w0 + u1*w1 + u2*w2;
    const float s2 = x0*x0 + x1*x1 + x2*x2;
    float n0;
    float n1;
    float n2;
    if ((fabsf(u0) <= fabsf(u1)) && (fabsf(u0) <= fabsf(u2))) {  /* x smallest */
        n0 = 0.0F;
        n1 = u2;
        n2 = -u1;
    } else if (fabsf(u1) <= fabsf(u2)) {  /* y smallest */
        n0 = -u2;
        n1 = 0.0F;
        n2 = u0;
    } else {  /* z smallest */
        n0 = u1;
        n1 = -u0;
        n2 = 0.0F;
    }
    const float pn = 1.0F/sqrtf(n0*n0 + n1*n1 + n2*n2);
    float qw;
    if (c >= 0.0F) {  /* angle <= 90 degrees */
        qw = sqrtf(0.5F*c + 0.5F);
    } else {  /* angle > 90 degrees */
        qw = sqrtf(s2)/sqrtf(2.0F - 2.0F*c);
    }
    float qa0;
    float qa1;
    float qa2;
    float qa3;
    if ((c < 0.0F) && (s2 < ATT_ANTIPARALLEL_F32)) {  /* antiparallel */
        qa0 = 0.0F;
        qa1 = n0*pn;
        qa2 = n1*pn;
        qa3 = n2*pn;
    } else {  /* general */
        const float zt2 = 0.5F/qw;
        qa0 = qw;
        qa1 = x0*zt2;
        qa2 = x1*zt2;
        qa3 = x2*zt2;
    }
    q[0] = qa0;
    q[1] = qa1;
    q[2] = qa2;
    q[3] = qa3;
}
