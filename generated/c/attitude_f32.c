/*
 * attitude_f32.c - 3-D attitude transformations in C99, the float functions
 * att_*_f32 (declared in attitude.h).
 *
 * GENERATED FILE: written by `python -m derive` from
 * templates/c/attitude_prec.c.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
 * derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Self-contained: the functions here call only each other, <math.h> and
 * att__atan2_f32 (defined below), so a build that needs one precision
 * compiles this file alone (attitude_f64.c holds the other precision).
 */
#include "attitude.h"

#include <math.h>
#include <float.h>
#include <stdint.h>
#include <string.h>

/* The atan2 below is exact only with IEEE arithmetic in the declared type. */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(ATT_ALLOW_EXCESS_PRECISION)
#error "attitude: needs FLT_EVAL_METHOD == 0 (on x87 compile with -msse2 -mfpmath=sse)"
#endif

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

#ifndef ATT__ELEMENTARY_32
#define ATT__ELEMENTARY_32
/*
 * att__atan2_f32: atan2 for the functions below, instead of <math.h>'s, so
 * that the result does not depend on the C library and a loop over rows
 * vectorises (no branch, no call: every selection is a bit-mask blend, an
 * exact arithmetic blend or a 0/1 factor; GCC and clang if-convert nothing
 * else when floating-point traps are assumed).  Method:
 *   num = min(|x|,|y|), den = max (a NaN argument goes to den and propagates);
 *   den == inf -> num = (num == inf), den = 1; den == 0 -> den = 1 (C99 F.9.1.4);
 *   num, den scaled by exact powers of two so den is in [2^8, 2^112], and
 *   num by 2^40 more when the result is below 2^-80 (scaled back and rounded
 *   once onto the subnormal grid at the end);
 *   t = num/den > tan(pi/8): u = (num-den)/(num+den) and offset pi/4, else
 *   u = num/den, so |u| <= tan(pi/8); the rounding errors of num -+ den (Fast2Sum)
 *   and of the one division (exact residual: fmaf() where the FPU has it,
 *   else a Dekker product) give du, u + du = (num-+den)/(den+-num) to ~2^-45;
 *   atan(u + du) = u + u z P(z) + du (1 - z + z^2), z = u^2, P the minimax
 *   polynomial of degree 4 in z (tools/fit_atan2.py, relative error 2^-30.4);
 *   result = k pi/4 + s atan(u), k in 0..4, s = +-1 (k pi/4 a hi + lo pair,
 *   k hi exact), copysign(result, y).
 * Error (tests/test_elementary.py against mpmath): at most 0.67 ulp
 * (measured 0.656; glibc's atan2f 1.417); every special value of C99
 * F.9.1.4 exact, signed zeros included; NaN in, NaN out.  Not provided: errno,
 * libm's floating-point exception flags (inexact/underflow may be raised by
 * intermediates).  Needs IEEE binary32, round to nearest, FLT_EVAL_METHOD
 * 0, no -ffast-math (it breaks the error-free transforms and the inf/NaN blends).
 */
#if !defined(ATT_NO_FMA) && (defined(__FP_FAST_FMAF) || defined(__aarch64__) || \
    (defined(__FMA__) && (defined(__x86_64__) || defined(__i386__))) || (defined(__arm__) && defined(__ARM_FEATURE_FMA)))
#define ATT__FMA32 1
#endif

/* a, or +0 if c (bit mask: also for a = inf or NaN). */
static inline float att__zero_if32(float a, int c)
{
    uint32_t b;
    memcpy(&b, &a, sizeof b);
    b &= (uint32_t)(c != 0) - 1u;
    memcpy(&a, &b, sizeof b);
    return a;
}

#if defined(__arm__) && !defined(__aarch64__)
/* 32-bit ARM: a ternary becomes an IT block (conditional vmov), not a branch */
#define att__sel32(c, a, b) ((c) ? (a) : (b))
#else
/* c ? a : b as a bit-mask blend: never a branch, vectorises. */
static inline float att__sel32(int c, float a, float b)
{
    uint32_t ua, ub;
    const uint32_t m = (uint32_t)0 - (uint32_t)(c != 0);
    memcpy(&ua, &a, sizeof ua);
    memcpy(&ub, &b, sizeof ub);
    ua = (ua & m) | (ub & ~m);
    memcpy(&a, &ua, sizeof ua);
    return a;
}
#endif

/* One of two constants by a 0/1 factor (no conditional floating-point operation). */
static inline float att__pick32(int c, float a, float b)
{
    return (float)c * a + (float)!c * b;
}

/* n - u d, error-free (to a relative 2^-24 of itself). */
static inline float att__resid32(float n, float u, float d)
{
#if defined(ATT__FMA32)
    return fmaf(-u, d, n);
#else
    const float split = 4097.0f;   /* Veltkamp: 2^12 + 1 */
    const float cu = split*u, uh = cu - (cu - u), ul = u - uh;
    const float cd = split*d, dh = cd - (cd - d), dl = d - dh;
    const float p = u*d;
    const float pl = ((uh*dh - p) + uh*dl + ul*dh) + ul*dl;
    return (n - p) - pl;
#endif
}

static inline float att__atan2_f32(float y, float x)
{
    const float ax = fabsf(x), ay = fabsf(y);
    const int swap = (ay > ax) | (y != y);
    const float num0 = att__sel32(swap, ax, ay), den0 = att__sel32(swap, ay, ax);
    const int xneg = copysignf(1.0f, x) < 0.0f;
    /* every decision on the unscaled num0, den0 (short dependency chain) */
    const int dinf = den0 == (float)INFINITY;
    const int dfix = dinf | (den0 == 0.0f);
    const int kbs = dinf & (num0 == den0);                                /* both infinite: pi/4 */
    const int tn = (num0*0x1p80f < den0) & (!swap) & (!xneg);            /* result < 2^-80 */
    const int lob = den0 < 0x1p-100f;
    const int bigA = num0*0x1.3504f4p+1f > den0;             /* t > tan(pi/8) */
    const int bigB = (num0*0x1p50f)*0x1.3504f4p+1f > den0*0x1p50f;
    const int big = (lob & bigB) | ((!lob) & bigA) | kbs;
    const int lo1 = den0 < 0x1p8f, hi1 = den0 > 0x1p112f;
    const int lo2 = (den0 < 0x1p-92f) & (den0 != 0.0f);
    const float s1 = (float)lo1*0x1p100f + (float)hi1*0x1p-20f + (float)!(lo1 | hi1);
    const float s2 = att__pick32(lo2, 0x1p60f, 1.0f);
    const float s2n = s2*att__pick32(tn, 0x1p40f, 1.0f);
    const float num = (att__zero_if32(num0, dinf) + (float)kbs)*s1*s2n;
    const float den = (att__zero_if32(den0, dinf) + (float)dfix)*s1*s2;
    /* reduction, Fast2Sum errors (|den| >= |num|), one division, exact residual */
    const float fb = (float)big;
    const float n = num - fb*den, nl = fb*(num - (n + den));
    const float d = den + fb*num, dl = fb*(num - (d - den));
    const float q = 1.0f/d;
    const float u = n*q;
    /* the correction matters only where the result is ~u or |u| is not tiny (gated:
       no subnormal intermediates, slow on x86) */
    const float g = (float)(((!swap) & (!xneg)) | (fabsf(u) >= 0x1p-16f));
    const float du = (((att__resid32(n, u, d) + nl) - u*dl)*g)*q;
    /* atan(u + du); polynomial off where u^3/3 is below the last bit (z stays normal) */
    const float up = u*(float)((!tn) & (fabsf(u) >= 0x1p-16f));
    const float z = up*up;
    const float z2 = z*z;
    const float p = (-0x1.55554ap-2f + z*0x1.9991e2p-3f) + z2*((-0x1.23b9a2p-3f + z*0x1.b22456p-4f) + z2*-0x1.f2e5a8p-5f);
    const float tail = (u*z)*p + du*(1.0f - z*(1.0f - z));
    /* quadrant: k pi/4 + sg (u + tail), pi/4 = hi + lo, hi of 21 bits (k hi exact) */
    const int sgi = 1 - 2*(swap ^ xneg);
    const float sg = (float)sgi;
    const float k = (float)(2*swap + 4*((!swap) & xneg) + big*sgi);
    const float chi = k*0x1.921fap-1f, clo = k*0x1.54442ep-21f;
    const float v = sg*u;
    const float h = chi + v, hl = (chi - h) + v;                      /* Fast2Sum: chi = 0 or > |v| */
    const float l = hl + (clo + sg*tail);
    /* (h + l) sc, rounded once onto the subnormal grid when subnormal */
    const float sc = att__pick32(tn, 0x1p-40f, 1.0f), isc = att__pick32(tn, 0x1p40f, 1.0f);
    const float hs = h*sc, es = h - hs*isc;
    const float fs = (float)(fabsf(hs) < 0x1p-126f);
    const float rsub = hs + ((es + l)*fs)*sc, rnrm = (h + l)*sc;
    return copysignf(rnrm + fs*(rsub - rnrm), y);
}

/*
 * att__sin_f32, att__cos_f32: sin and cos for the functions below.  For
 * |x| <= 4096 (every attitude angle) they are the library's own, branch-free
 * and libm-independent; beyond, and for inf and NaN, they return <math.h>'s
 * sinf / cosf(x).  att__sincos_core_f32 is that branch-free part (NaN where
 * |x| > 4096 or x is not finite); the NumPy extension's vectorised block loops
 * call it directly and recompute a block row by row when a result is NaN.  Method:
 *   k = nearest integer to x 2/pi; r = x - k pi/2 as a float-float rh + rl by
 *   Cody-Waite (pi/2 = C0 + C1 + C2 + C3, C0..C2 of 12 bits so k Ci is exact,
 *   the rounding errors of the subtractions kept by TwoSum), |r| <= pi/4 + tiny;
 *   sin r = rh + (rh z P(z) + rl (1 - z/2)), cos r = 1 - z/2 + z^2 Q(z) - rh rl
 *   (the rounding errors of z = rh^2 and of 1 - z/2 recovered), P, Q minimax of degree
 *   2 (tools/fit_elementary.py, relative error 2^-27.9 and 2^-33.0);
 *   quadrant k mod 4 by bit-mask blends and an exact sign factor; sin x = x for
 *   |x| < 2^-12 (signed zeros kept, no subnormal arithmetic).
 * Error (tests/test_elementary.py against mpmath): at most 0.75 ulp (measured 0.674 sin, 0.694 cos),
 * the worst cases of the reduction (x nearest a multiple of pi/2) included.
 */
static inline void att__sincos_core_f32(float x, float *s, float *c)
{
    const float ax = fabsf(x);
    const int ok = ax <= 4096.0f;                   /* also false for NaN */
    const int tiny = ax < 0x1p-12f;
    const float xs = att__zero_if32(x, (!ok) | tiny);               /* no overflow, no subnormals */
    const float kshift = xs*0x1.45f306p-1f + 0x1.8p23f;   /* k in the low bits */
    const float kd = kshift - 0x1.8p23f;
    uint32_t kbits;
    int q;
    memcpy(&kbits, &kshift, sizeof kbits);
    q = (int)(kbits & 3u);                          /* k mod 4 (not (int)kd: that does not vectorise) */
    /* r = xs - kd pi/2: kd C0 .. kd C2 exact, xs - kd C0 exact (Sterbenz), TwoSum for the rest */
    const float u = xs - kd*0x1.922p+0f;
    const float t1 = kd*-0x1.2aep-18f, a1 = u - t1, b1 = a1 - u;
    const float e1 = (u - (a1 - b1)) - (t1 + b1);
    const float t2 = kd*-0x1.deap-31f, a2 = a1 - t2, b2 = a2 - a1;
    const float e2 = (a1 - (a2 - b2)) - (t2 + b2);
    const float e = (e1 + e2) - kd*0x1.184698p-44f;
    const float rh = a2 + e, rl = (a2 - rh) + e;
    const float z = rh*rh;
    const float ps = -0x1.555546p-3f + z*(0x1.110778p-7f + z*-0x1.9953fep-13f);
    const float pc = 0x1.55554ap-5f + z*(-0x1.6c0c28p-10f + z*0x1.99e80cp-16f);
    const float hz = 0.5f*z, w = 1.0f - hz;
    const float sr = rh + ((rh*z)*ps + rl*(1.0f - hz));
    const float hzl = 0.5f*att__resid32(z, rh, rh);            /* -(rh^2 - z)/2, exact */
    const float cr = w + ((((1.0f - w) - hz) + hzl) + ((z*z)*pc - rh*rl));
    /* quadrant q mod 4: sin x = (S, C, -S, -C)[q], cos x = (C, -S, -C, S)[q] */
    const int odd = q & 1;
    const float sx = att__sel32(odd, cr, sr)*(float)(1 - (q & 2));
    const float cx = att__sel32(odd, sr, cr)*(float)(1 - ((q + 1) & 2));
    *s = att__sel32(ok, att__sel32(tiny, x, sx), (float)NAN);
    *c = att__sel32(ok, cx, (float)NAN);
}

/* sin and cos of x together: the own core for |x| <= 4096, libm beyond (and for inf,
 * NaN); declared const for GCC and clang (a pure function of x) */
typedef struct { float s, c; } att__sc32;

#if defined(__GNUC__)
__attribute__((const))
#endif
static inline att__sc32 att__sincos_f32(float x)
{
    att__sc32 r;
    if (fabsf(x) <= 4096.0f) {
        att__sincos_core_f32(x, &r.s, &r.c);
    } else {
        r.s = sinf(x);
        r.c = cosf(x);
    }
    return r;
}

static inline float att__sin_f32(float x)
{
    return att__sincos_f32(x).s;
}

static inline float att__cos_f32(float x)
{
    return att__sincos_f32(x).c;
}
#endif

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
 * Operations: 22 mul, 11 add, 3 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_f32(const float k[3], float theta, const float v[3], float v_rot[3])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float c = att__cos_f32(theta);
    const float s = att__sin_f32(theta);
    const float h = att__sin_f32(0.5F*theta);
    const float oc = 2.0F*h*h;
    const float d = oc*(k0*v0 + k1*v1 + k2*v2);
    v_rot[0] = c*v0 + d*k0 + s*(k1*v2 - k2*v1);
    v_rot[1] = c*v1 + d*k1 + s*(k2*v0 - k0*v2);
    v_rot[2] = c*v2 + d*k2 + s*(k0*v1 - k1*v0);
}

/*
 * DCM of the rotation by theta about the unit axis k.
 * Operations: 17 mul, 10 add, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_f32(const float k[3], float theta, float R[9])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float s = att__sin_f32(theta);
    const float h = att__sin_f32(0.5F*theta);
    const float oc = 2.0F*h*h;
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
    const float c = att__cos_f32(zt0);
    const float s = att__sin_f32(zt0);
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
        const float zt7 = att__sin_f32(zt6)/zt5;
        w = att__cos_f32(zt6);
        x = phi0*zt7;
        y = phi1*zt7;
        z = phi2*zt7;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        const float zt8 = sqrtf(u0*u0 + u1*u1 + u2*u2);
        const float zt9 = mh*zt8;
        const float zt10 = att__sin_f32(zt9)/zt8;
        w = att__cos_f32(zt9);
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
        f = 2.0F*att__atan2_f32(zt3, b0)/zt3;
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
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__cos_f32(angles0);
    const float zt9 = zt1*zt4;
    const float zt5 = zt2*zt4;
    const float zt6 = att__sin_f32(angles0);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt0);
    const float zt8 = att__cos_f32(zt2);
    const float zt9 = att__cos_f32(zt4);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f32(zt6 - zt7, zt8 + zt9);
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
        e2 = att__atan2_f32(R02, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(R02, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R20*s3 + R21*c3, R10*s3 + R11*c3);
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
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles1);
    const float zt3 = att__sin_f32(angles2);
    const float zt4 = att__sin_f32(angles0);
    const float zt5 = zt3*zt4;
    const float zt6 = att__cos_f32(angles0);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt0);
    const float zt8 = att__cos_f32(zt2);
    const float zt9 = att__cos_f32(zt4);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f32(zt9 - zt6, zt7 + zt8);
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
        e2 = att__atan2_f32(-R01, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(-R01, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R10*s3 - R12*c3, R22*c3 - R20*s3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__sin_f32(angles0);
    const float zt5 = att__sin_f32(angles2);
    const float zt9 = zt0*zt5;
    const float zt6 = zt4*zt5;
    const float zt7 = zt1*zt4;
    const float zt8 = att__cos_f32(angles1);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt0);
    const float zt8 = att__cos_f32(zt2);
    const float zt9 = att__cos_f32(zt4);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f32(zt9 - zt6, zt7 + zt8);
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
        e2 = att__atan2_f32(-R12, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(-R12, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R21*s3 - R20*c3, R00*c3 - R01*s3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles1);
    const float zt2 = att__sin_f32(angles0);
    const float zt3 = att__sin_f32(angles2);
    const float zt4 = zt2*zt3;
    const float zt5 = att__sin_f32(angles1);
    const float zt6 = att__cos_f32(angles2);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt2);
    const float zt8 = att__cos_f32(zt4);
    const float zt9 = att__cos_f32(zt0);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f32(zt6 - zt7, zt8 + zt9);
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
        e2 = att__atan2_f32(R10, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(R10, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R01*s3 + R02*c3, R21*s3 + R22*c3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = att__sin_f32(angles1);
    const float zt3 = att__sin_f32(angles0);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = att__cos_f32(angles1);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt2);
    const float zt8 = att__cos_f32(zt0);
    const float zt9 = att__cos_f32(zt4);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt6 = M1*P2;
        const float zt7 = M2*P1;
        const float zt8 = M1*P1;
        const float zt9 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f32(zt6 - zt7, zt8 + zt9);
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
        e2 = att__atan2_f32(R21, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(R21, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R10*c3 + R12*s3, R00*c3 + R02*s3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles1);
    const float zt2 = att__sin_f32(angles0);
    const float zt3 = att__cos_f32(angles2);
    const float zt4 = zt2*zt3;
    const float zt5 = att__sin_f32(angles1);
    const float zt6 = att__sin_f32(angles2);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt0);
    const float zt8 = att__cos_f32(zt2);
    const float zt9 = att__cos_f32(zt4);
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
    const float e2 = 2.0F*att__atan2_f32(nP, nM) - 1.5707964F;
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt9 = M2*P1;
        const float zt6 = M1*P2;
        const float zt7 = M1*P1;
        const float zt8 = M2*P2;
        r1 = att__atan2_f32(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f32(zt9 - zt6, zt7 + zt8);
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
        e2 = att__atan2_f32(-R20, n1);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(-R20, n1);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R02*s3 - R01*c3, R11*c3 - R12*s3);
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
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__sin_f32(angles2);
    const float zt3 = att__cos_f32(angles2);
    const float zt4 = att__sin_f32(angles0);
    const float zt5 = att__cos_f32(angles0);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = att__cos_f32(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt4);
    const float zt8 = att__cos_f32(zt0);
    const float zt9 = att__sin_f32(zt2);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R00);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R21*c3 - R22*s3, R11*c3 - R12*s3);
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
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float zt4 = att__cos_f32(angles0);
    const float zt5 = att__sin_f32(angles0);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = att__cos_f32(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt4);
    const float zt8 = att__cos_f32(zt0);
    const float zt9 = att__sin_f32(zt2);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R00);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(-R11*s3 - R12*c3, R21*s3 + R22*c3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = att__cos_f32(angles1);
    const float zt3 = att__sin_f32(angles0);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = att__sin_f32(angles1);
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
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt2);
    const float zt8 = att__cos_f32(zt4);
    const float zt9 = att__sin_f32(zt0);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R11);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(-R20*c3 - R22*s3, R00*c3 + R02*s3);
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
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__sin_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles0);
    const float zt4 = att__cos_f32(angles1);
    const float zt5 = att__cos_f32(angles2);
    const float zt6 = att__sin_f32(angles1);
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
    const float zt1 = att__sin_f32(zt0);
    const float zt2 = 0.5F*angles1;
    const float zt3 = att__cos_f32(zt2);
    const float zt4 = 0.5F*angles0;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt4);
    const float zt8 = att__cos_f32(zt0);
    const float zt9 = att__sin_f32(zt2);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R11);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R02*c3 - R00*s3, R22*c3 - R20*s3);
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
    const float zt0 = att__cos_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt9 = zt0*zt1;
    const float zt2 = att__cos_f32(angles1);
    const float zt3 = att__sin_f32(angles0);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = zt3*zt4;
    const float zt6 = zt0*zt4;
    const float zt7 = zt1*zt3;
    const float zt8 = att__sin_f32(angles1);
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
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt2);
    const float zt8 = att__cos_f32(zt4);
    const float zt9 = att__sin_f32(zt0);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R22);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(R10*c3 - R11*s3, R00*c3 - R01*s3);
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
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__sin_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles0);
    const float zt4 = att__cos_f32(angles1);
    const float zt5 = att__cos_f32(angles2);
    const float zt6 = zt0*zt5;
    const float zt7 = zt1*zt3;
    const float zt8 = att__sin_f32(angles1);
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
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles2;
    const float zt5 = att__sin_f32(zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = att__cos_f32(zt2);
    const float zt8 = att__cos_f32(zt4);
    const float zt9 = att__sin_f32(zt0);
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
    const float e2 = 2.0F*att__atan2_f32(nM, nP);
    float r1;
    float r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f32(2.0F*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0F;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f32(2.0F*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0F;
    } else {  /* regular */
        const float zt2 = M1*P2;
        const float zt3 = M2*P1;
        const float zt4 = M1*P1;
        const float zt5 = M2*P2;
        r1 = att__atan2_f32(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f32(zt2 - zt3, zt4 + zt5);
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
        e2 = att__atan2_f32(n1, R22);
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        r3 = att__atan2_f32(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f32(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = NAN;
        c3 = NAN;
        s3 = NAN;
        e2 = NAN;
    }
    const float r1 = att__atan2_f32(-R00*s3 - R01*c3, R10*s3 + R11*c3);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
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
 * Operations: 33 mul, 23 add, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch (worst-case path, called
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
        const float zt0 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F) + 0.16666667F;
        s = 1.0F - t2*zt0;
        a = 2.0F*att__sin_f32(0.5F*tn)*att__sin_f32(0.5F*tn)/(tn*tn);
        b = zt0;
    } else {  /* closed form */
        const float zt1 = att__sin_f32(tn);
        s = zt1/tn;
        a = 2.0F*att__sin_f32(0.5F*tn)*att__sin_f32(0.5F*tn)/(tn*tn);
        b = (tn - zt1)/(tn*tn*tn);
    }
    const float zt6 = b*phi0;
    const float zt7 = b*phi1*phi2;
    const float zt2 = a*phi2;
    const float zt3 = zt6;
    const float zt4 = a*phi1;
    const float zt5 = a*phi0;
    Jr[0] = b*phi0*phi0 + s;
    Jr[1] = phi1*zt3 + zt2;
    Jr[2] = phi2*zt6 - zt4;
    Jr[3] = phi1*zt6 - zt2;
    Jr[4] = b*phi1*phi1 + s;
    Jr[5] = zt5 + zt7;
    Jr[6] = phi2*zt3 + zt4;
    Jr[7] = zt7 - zt5;
    Jr[8] = b*phi2*phi2 + s;
}

/*
 * Left Jacobian of SO(3), Jl(phi) = sum [phi]x^n/(n+1)! = Jr(-phi) (proven); exp(phi + d) =
 * exp(Jl d) exp(phi) + O(d^2).
 * Operations: 33 mul, 23 add, 3 neg, 3 div, 1 sqrt, 3 trans, 2 cmp, 2 branch, 1 call (worst-case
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
        const float zt0 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
        g = 1.0F - t2*zt0;
        c = zt0;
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
 * The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi (a
 * kink of |w|, q and -q being one attitude); its Jacobians are NaN exactly there and finite, the
 * derivative of the computed relative rotation, everywhere else.
 * Operations: 20 mul, 21 add, 4 neg, 1 sqrt, 1 trans, 7 cmp, 4 branch, 1 call, 5 abs (worst-case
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
    const float vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    float ang;
    if ((vv <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        ang = 0.0F;
    } else if ((fabsf(out_r[0]) <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), out_r[0]);
    } else if ((out_r[0] < 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), -out_r[0]);
    } else if (fabsf(sum8) <= ATT_FINITE_F32) {  /* finite input */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), out_r[0]);
    } else {  /* non-finite input: NaN */
        ang = NAN;
    }
    *angle = ang;
}

/*
 * Angle of the rotation M = R0^T R1: 2 atan2(|v|, w) of its quaternion (dcm_to_quat, Shepperd's
 * branches: not acos of the trace, and near pi the axis comes from the largest diagonal entry,
 * not from the vanishing skew part, so the Jacobian stays accurate there). NaN for non-finite
 * input. The angle has no derivative at 0 (a cone point: |v| of the relative rotation) and at pi
 * (a kink of the angle as a function of R); its Jacobians are NaN exactly there and finite, the
 * derivative of the computed relative rotation, everywhere else.
 * Operations: 35 mul, 55 add, 5 neg, 1 div, 2 sqrt, 1 trans, 16 cmp, 9 branch, 1 call, 7 abs
 * (worst-case path, called functions included).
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
    float out_q[4];
    att_dcm_to_quat_f32(in_R, out_q);
    const float vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    float ang;
    if ((vv <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        ang = 0.0F;
    } else if ((fabsf(out_q[0]) <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), out_q[0]);
    } else if ((out_q[0] < 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), -out_q[0]);
    } else if (fabsf(sum18) <= ATT_FINITE_F32) {  /* finite input */
        ang = 2.0F*att__atan2_f32(sqrtf(vv), out_q[0]);
    } else {  /* non-finite input: NaN */
        ang = NAN;
    }
    *angle = ang;
}

/*
 * Spherical linear interpolation on the shortest path: q0 (x) exp(t log(q0* (x) q1)), the log
 * taken with w >= 0 (quat_to_rotvec, atan2 and Taylor branches: accurate for tiny and near-180
 * degree separations); t = 1 gives q1 or -q1 (the same attitude), t outside [0, 1] extrapolates
 * (the error grows with |t|).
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

/*
 * Nearest rotation to R in the Frobenius norm: the orthogonal polar factor Q of R = Q H (U V^T
 * of the SVD). Method: X0 = sqrt(3) R / ||R||_F, then 8 Newton steps X <- (X + cof(X) / det X) /
 * 2 (= (X + X^-T) / 2), the count derived so that every R with sigma_max / sigma_min <= 10
 * converges to 2^-60 (quadratic: an error e of a singular value becomes e^2 / (2 (1 + e))); a
 * drifted or rounded DCM converges in 4. Scale-invariant; the nearest rotation of R^T is Q^T.
 * det R <= 0 (a reflection or singular matrix has no nearby rotation) and non-finite R are
 * rejected: NaN in C and CasADi, ValueError in NumPy (attitude.dcm_orthonormalize checks det R
 * in float64 first, computes in float64 and rounds once for float32 input). ||R||_F^2 must not
 * overflow or underflow.
 * Operations: 340 mul, 173 add, 9 div, 1 sqrt, 1 cmp, 1 branch (worst-case path, called
 * functions included).
 */
void att_dcm_orthonormalize_f32(const float R[9], float Q[9])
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
    const float nf2 = R00*R00 + R01*R01 + R02*R02 + R10*R10 + R11*R11 + R12*R12 + R20*R20 + R21*R21 + R22*R22;
    const float zt0 = 1.7320508F*sqrtf(1.0F/nf2);
    const float xr0 = R00*zt0;
    const float xr1 = R01*zt0;
    const float xr2 = R02*zt0;
    const float xr3 = R10*zt0;
    const float xr4 = R11*zt0;
    const float xr5 = R12*zt0;
    const float xr6 = R20*zt0;
    const float xr7 = R21*zt0;
    const float xr8 = R22*zt0;
    const float det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(xr5*xr6 - xr3*xr8) + xr2*(xr3*xr7 - xr4*xr6);
    float x0_0;
    float x0_1;
    float x0_2;
    float x0_3;
    float x0_4;
    float x0_5;
    float x0_6;
    float x0_7;
    float x0_8;
    if (det0 > 0.0F) {  /* det R > 0 */
        x0_0 = xr0;
        x0_1 = xr1;
        x0_2 = xr2;
        x0_3 = xr3;
        x0_4 = xr4;
        x0_5 = xr5;
        x0_6 = xr6;
        x0_7 = xr7;
        x0_8 = xr8;
    } else {  /* det R <= 0 (or non-finite): NaN */
        x0_0 = NAN;
        x0_1 = NAN;
        x0_2 = NAN;
        x0_3 = NAN;
        x0_4 = NAN;
        x0_5 = NAN;
        x0_6 = NAN;
        x0_7 = NAN;
        x0_8 = NAN;
    }
    const float c0_0 = x0_4*x0_8 - x0_5*x0_7;
    const float c0_1 = x0_5*x0_6 - x0_3*x0_8;
    const float c0_2 = x0_3*x0_7 - x0_4*x0_6;
    const float c0_3 = x0_2*x0_7 - x0_1*x0_8;
    const float c0_4 = x0_0*x0_8 - x0_2*x0_6;
    const float c0_5 = x0_1*x0_6 - x0_0*x0_7;
    const float c0_6 = x0_1*x0_5 - x0_2*x0_4;
    const float c0_7 = x0_2*x0_3 - x0_0*x0_5;
    const float c0_8 = x0_0*x0_4 - x0_1*x0_3;
    const float d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2;
    const float zt1 = 0.5F/d0;
    const float x1_0 = c0_0*zt1 + 0.5F*x0_0;
    const float x1_1 = c0_1*zt1 + 0.5F*x0_1;
    const float x1_2 = c0_2*zt1 + 0.5F*x0_2;
    const float x1_3 = c0_3*zt1 + 0.5F*x0_3;
    const float x1_4 = c0_4*zt1 + 0.5F*x0_4;
    const float x1_5 = c0_5*zt1 + 0.5F*x0_5;
    const float x1_6 = c0_6*zt1 + 0.5F*x0_6;
    const float x1_7 = c0_7*zt1 + 0.5F*x0_7;
    const float x1_8 = c0_8*zt1 + 0.5F*x0_8;
    const float c1_0 = x1_4*x1_8 - x1_5*x1_7;
    const float c1_1 = x1_5*x1_6 - x1_3*x1_8;
    const float c1_2 = x1_3*x1_7 - x1_4*x1_6;
    const float c1_3 = x1_2*x1_7 - x1_1*x1_8;
    const float c1_4 = x1_0*x1_8 - x1_2*x1_6;
    const float c1_5 = x1_1*x1_6 - x1_0*x1_7;
    const float c1_6 = x1_1*x1_5 - x1_2*x1_4;
    const float c1_7 = x1_2*x1_3 - x1_0*x1_5;
    const float c1_8 = x1_0*x1_4 - x1_1*x1_3;
    const float d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2;
    const float zt2 = 0.5F/d1;
    const float x2_0 = c1_0*zt2 + 0.5F*x1_0;
    const float x2_1 = c1_1*zt2 + 0.5F*x1_1;
    const float x2_2 = c1_2*zt2 + 0.5F*x1_2;
    const float x2_3 = c1_3*zt2 + 0.5F*x1_3;
    const float x2_4 = c1_4*zt2 + 0.5F*x1_4;
    const float x2_5 = c1_5*zt2 + 0.5F*x1_5;
    const float x2_6 = c1_6*zt2 + 0.5F*x1_6;
    const float x2_7 = c1_7*zt2 + 0.5F*x1_7;
    const float x2_8 = c1_8*zt2 + 0.5F*x1_8;
    const float c2_0 = x2_4*x2_8 - x2_5*x2_7;
    const float c2_1 = x2_5*x2_6 - x2_3*x2_8;
    const float c2_2 = x2_3*x2_7 - x2_4*x2_6;
    const float c2_3 = x2_2*x2_7 - x2_1*x2_8;
    const float c2_4 = x2_0*x2_8 - x2_2*x2_6;
    const float c2_5 = x2_1*x2_6 - x2_0*x2_7;
    const float c2_6 = x2_1*x2_5 - x2_2*x2_4;
    const float c2_7 = x2_2*x2_3 - x2_0*x2_5;
    const float c2_8 = x2_0*x2_4 - x2_1*x2_3;
    const float d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2;
    const float zt3 = 0.5F/d2;
    const float x3_0 = c2_0*zt3 + 0.5F*x2_0;
    const float x3_1 = c2_1*zt3 + 0.5F*x2_1;
    const float x3_2 = c2_2*zt3 + 0.5F*x2_2;
    const float x3_3 = c2_3*zt3 + 0.5F*x2_3;
    const float x3_4 = c2_4*zt3 + 0.5F*x2_4;
    const float x3_5 = c2_5*zt3 + 0.5F*x2_5;
    const float x3_6 = c2_6*zt3 + 0.5F*x2_6;
    const float x3_7 = c2_7*zt3 + 0.5F*x2_7;
    const float x3_8 = c2_8*zt3 + 0.5F*x2_8;
    const float c3_0 = x3_4*x3_8 - x3_5*x3_7;
    const float c3_1 = x3_5*x3_6 - x3_3*x3_8;
    const float c3_2 = x3_3*x3_7 - x3_4*x3_6;
    const float c3_3 = x3_2*x3_7 - x3_1*x3_8;
    const float c3_4 = x3_0*x3_8 - x3_2*x3_6;
    const float c3_5 = x3_1*x3_6 - x3_0*x3_7;
    const float c3_6 = x3_1*x3_5 - x3_2*x3_4;
    const float c3_7 = x3_2*x3_3 - x3_0*x3_5;
    const float c3_8 = x3_0*x3_4 - x3_1*x3_3;
    const float d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2;
    const float zt4 = 0.5F/d3;
    const float x4_0 = c3_0*zt4 + 0.5F*x3_0;
    const float x4_1 = c3_1*zt4 + 0.5F*x3_1;
    const float x4_2 = c3_2*zt4 + 0.5F*x3_2;
    const float x4_3 = c3_3*zt4 + 0.5F*x3_3;
    const float x4_4 = c3_4*zt4 + 0.5F*x3_4;
    const float x4_5 = c3_5*zt4 + 0.5F*x3_5;
    const float x4_6 = c3_6*zt4 + 0.5F*x3_6;
    const float x4_7 = c3_7*zt4 + 0.5F*x3_7;
    const float x4_8 = c3_8*zt4 + 0.5F*x3_8;
    const float c4_0 = x4_4*x4_8 - x4_5*x4_7;
    const float c4_1 = x4_5*x4_6 - x4_3*x4_8;
    const float c4_2 = x4_3*x4_7 - x4_4*x4_6;
    const float c4_3 = x4_2*x4_7 - x4_1*x4_8;
    const float c4_4 = x4_0*x4_8 - x4_2*x4_6;
    const float c4_5 = x4_1*x4_6 - x4_0*x4_7;
    const float c4_6 = x4_1*x4_5 - x4_2*x4_4;
    const float c4_7 = x4_2*x4_3 - x4_0*x4_5;
    const float c4_8 = x4_0*x4_4 - x4_1*x4_3;
    const float d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2;
    const float zt5 = 0.5F/d4;
    const float x5_0 = c4_0*zt5 + 0.5F*x4_0;
    const float x5_1 = c4_1*zt5 + 0.5F*x4_1;
    const float x5_2 = c4_2*zt5 + 0.5F*x4_2;
    const float x5_3 = c4_3*zt5 + 0.5F*x4_3;
    const float x5_4 = c4_4*zt5 + 0.5F*x4_4;
    const float x5_5 = c4_5*zt5 + 0.5F*x4_5;
    const float x5_6 = c4_6*zt5 + 0.5F*x4_6;
    const float x5_7 = c4_7*zt5 + 0.5F*x4_7;
    const float x5_8 = c4_8*zt5 + 0.5F*x4_8;
    const float c5_0 = x5_4*x5_8 - x5_5*x5_7;
    const float c5_1 = x5_5*x5_6 - x5_3*x5_8;
    const float c5_2 = x5_3*x5_7 - x5_4*x5_6;
    const float c5_3 = x5_2*x5_7 - x5_1*x5_8;
    const float c5_4 = x5_0*x5_8 - x5_2*x5_6;
    const float c5_5 = x5_1*x5_6 - x5_0*x5_7;
    const float c5_6 = x5_1*x5_5 - x5_2*x5_4;
    const float c5_7 = x5_2*x5_3 - x5_0*x5_5;
    const float c5_8 = x5_0*x5_4 - x5_1*x5_3;
    const float d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2;
    const float zt6 = 0.5F/d5;
    const float x6_0 = c5_0*zt6 + 0.5F*x5_0;
    const float x6_1 = c5_1*zt6 + 0.5F*x5_1;
    const float x6_2 = c5_2*zt6 + 0.5F*x5_2;
    const float x6_3 = c5_3*zt6 + 0.5F*x5_3;
    const float x6_4 = c5_4*zt6 + 0.5F*x5_4;
    const float x6_5 = c5_5*zt6 + 0.5F*x5_5;
    const float x6_6 = c5_6*zt6 + 0.5F*x5_6;
    const float x6_7 = c5_7*zt6 + 0.5F*x5_7;
    const float x6_8 = c5_8*zt6 + 0.5F*x5_8;
    const float c6_0 = x6_4*x6_8 - x6_5*x6_7;
    const float c6_1 = x6_5*x6_6 - x6_3*x6_8;
    const float c6_2 = x6_3*x6_7 - x6_4*x6_6;
    const float c6_3 = x6_2*x6_7 - x6_1*x6_8;
    const float c6_4 = x6_0*x6_8 - x6_2*x6_6;
    const float c6_5 = x6_1*x6_6 - x6_0*x6_7;
    const float c6_6 = x6_1*x6_5 - x6_2*x6_4;
    const float c6_7 = x6_2*x6_3 - x6_0*x6_5;
    const float c6_8 = x6_0*x6_4 - x6_1*x6_3;
    const float d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2;
    const float zt7 = 0.5F/d6;
    const float x7_0 = c6_0*zt7 + 0.5F*x6_0;
    const float x7_1 = c6_1*zt7 + 0.5F*x6_1;
    const float x7_2 = c6_2*zt7 + 0.5F*x6_2;
    const float x7_3 = c6_3*zt7 + 0.5F*x6_3;
    const float x7_4 = c6_4*zt7 + 0.5F*x6_4;
    const float x7_5 = c6_5*zt7 + 0.5F*x6_5;
    const float x7_6 = c6_6*zt7 + 0.5F*x6_6;
    const float x7_7 = c6_7*zt7 + 0.5F*x6_7;
    const float x7_8 = c6_8*zt7 + 0.5F*x6_8;
    const float c7_0 = x7_4*x7_8 - x7_5*x7_7;
    const float c7_1 = x7_5*x7_6 - x7_3*x7_8;
    const float c7_2 = x7_3*x7_7 - x7_4*x7_6;
    const float c7_3 = x7_2*x7_7 - x7_1*x7_8;
    const float c7_4 = x7_0*x7_8 - x7_2*x7_6;
    const float c7_5 = x7_1*x7_6 - x7_0*x7_7;
    const float c7_6 = x7_1*x7_5 - x7_2*x7_4;
    const float c7_7 = x7_2*x7_3 - x7_0*x7_5;
    const float c7_8 = x7_0*x7_4 - x7_1*x7_3;
    const float d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2;
    const float zt8 = 0.5F/d7;
    const float x8_0 = c7_0*zt8 + 0.5F*x7_0;
    const float x8_1 = c7_1*zt8 + 0.5F*x7_1;
    const float x8_2 = c7_2*zt8 + 0.5F*x7_2;
    const float x8_3 = c7_3*zt8 + 0.5F*x7_3;
    const float x8_4 = c7_4*zt8 + 0.5F*x7_4;
    const float x8_5 = c7_5*zt8 + 0.5F*x7_5;
    const float x8_6 = c7_6*zt8 + 0.5F*x7_6;
    const float x8_7 = c7_7*zt8 + 0.5F*x7_7;
    const float x8_8 = c7_8*zt8 + 0.5F*x7_8;
    Q[0] = x8_0;
    Q[1] = x8_1;
    Q[2] = x8_2;
    Q[3] = x8_3;
    Q[4] = x8_4;
    Q[5] = x8_5;
    Q[6] = x8_6;
    Q[7] = x8_7;
    Q[8] = x8_8;
}

/*
 * Jacobian of skew with respect to v: J[i, j] = d out_i / d v_j, rows = S (9) flattened
 * row-major, columns = v flattened row-major; d/dv in R^3. Derived from skew's steps (same
 * branches; Taylor arms with their own derived series).
 * Operations: none (worst-case path, called functions included).
 */
void att_skew_jacobian_f32(const float v[3], float J[27])
{
    (void)v;
    J[0] = 0.0F;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = -1.0F;
    J[6] = 0.0F;
    J[7] = 1.0F;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = 0.0F;
    J[11] = 1.0F;
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = -1.0F;
    J[16] = 0.0F;
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = -1.0F;
    J[20] = 0.0F;
    J[21] = 1.0F;
    J[22] = 0.0F;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 0.0F;
}

/*
 * Jacobian of rodrigues_rotate with respect to k: J[i, j] = d out_i / d k_j, rows = v_rot (3)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from rodrigues_rotate's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 22 mul, 11 add, 2 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_jacobian_k_f32(const float k[3], float theta, const float v[3], float J[9])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float s = att__sin_f32(theta);
    const float h = att__sin_f32(0.5F*theta);
    const float oc = 2.0F*h*h;
    const float d = oc*(k0*v0 + k1*v1 + k2*v2);
    const float D_d_0 = oc*v0;
    const float D_d_1 = oc*v1;
    const float D_d_2 = oc*v2;
    const float zt0 = s*v2;
    const float zt1 = s*v1;
    const float zt2 = s*v0;
    J[0] = D_d_0*k0 + d;
    J[1] = D_d_1*k0 + zt0;
    J[2] = D_d_2*k0 - zt1;
    J[3] = D_d_0*k1 - zt0;
    J[4] = D_d_1*k1 + d;
    J[5] = D_d_2*k1 + zt2;
    J[6] = D_d_0*k2 + zt1;
    J[7] = D_d_1*k2 - zt2;
    J[8] = D_d_2*k2 + d;
}

/*
 * Jacobian of rodrigues_rotate with respect to theta: J[i, j] = d out_i / d theta_j, rows =
 * v_rot (3) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 23 mul, 11 add, 1 neg, 4 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_jacobian_theta_f32(const float k[3], float theta, const float v[3], float J[3])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float zt0 = 0.5F*theta;
    const float h = att__sin_f32(zt0);
    const float D_c_0 = -att__sin_f32(theta);
    const float D_s_0 = att__cos_f32(theta);
    const float D_h_0 = 0.5F*att__cos_f32(zt0);
    const float D_oc_0 = 4.0F*D_h_0*h;
    const float D_d_0 = D_oc_0*(k0*v0 + k1*v1 + k2*v2);
    J[0] = D_c_0*v0 + D_d_0*k0 + D_s_0*(k1*v2 - k2*v1);
    J[1] = D_c_0*v1 + D_d_0*k1 + D_s_0*(k2*v0 - k0*v2);
    J[2] = D_c_0*v2 + D_d_0*k2 + D_s_0*(k0*v1 - k1*v0);
}

/*
 * Jacobian of rodrigues_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * rodrigues_rotate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 9 add, 3 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_jacobian_v_f32(const float k[3], float theta, const float v[3], float J[9])
{
    (void)v;
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float c = att__cos_f32(theta);
    const float s = att__sin_f32(theta);
    const float h = att__sin_f32(0.5F*theta);
    const float oc = 2.0F*h*h;
    const float D_d_0 = k0*oc;
    const float D_d_1 = k1*oc;
    const float D_d_2 = k2*oc;
    const float zt0 = k2*s;
    const float zt1 = k1*s;
    const float zt2 = k0*s;
    J[0] = D_d_0*k0 + c;
    J[1] = D_d_1*k0 - zt0;
    J[2] = D_d_2*k0 + zt1;
    J[3] = D_d_0*k1 + zt0;
    J[4] = D_d_1*k1 + c;
    J[5] = D_d_2*k1 - zt2;
    J[6] = D_d_0*k2 - zt1;
    J[7] = D_d_1*k2 + zt2;
    J[8] = D_d_2*k2 + c;
}

/*
 * Jacobian of axis_angle_to_dcm with respect to k: J[i, j] = d out_i / d k_j, rows = R (9)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_dcm's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 9 mul, 1 neg, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_jacobian_k_f32(const float k[3], float theta, float J[27])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float s = att__sin_f32(theta);
    const float h = att__sin_f32(0.5F*theta);
    const float oc = 2.0F*h*h;
    const float zt0 = k0*oc;
    const float zt1 = k1*oc;
    const float zt2 = -s;
    const float zt3 = k2*oc;
    J[0] = 2.0F*zt0;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = zt1;
    J[4] = zt0;
    J[5] = zt2;
    J[6] = zt3;
    J[7] = s;
    J[8] = zt0;
    J[9] = zt1;
    J[10] = zt0;
    J[11] = s;
    J[12] = 0.0F;
    J[13] = 2.0F*zt1;
    J[14] = 0.0F;
    J[15] = zt2;
    J[16] = zt3;
    J[17] = zt1;
    J[18] = zt3;
    J[19] = zt2;
    J[20] = zt0;
    J[21] = s;
    J[22] = zt3;
    J[23] = zt1;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 2.0F*zt3;
}

/*
 * Jacobian of axis_angle_to_dcm with respect to theta: J[i, j] = d out_i / d theta_j, rows = R
 * (9) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 9 add, 3 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_jacobian_theta_f32(const float k[3], float theta, float J[9])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float zt0 = 0.5F*theta;
    const float h = att__sin_f32(zt0);
    const float D_s_0 = att__cos_f32(theta);
    const float D_h_0 = 0.5F*att__cos_f32(zt0);
    const float D_oc_0 = 4.0F*D_h_0*h;
    const float zt1 = D_s_0*k2;
    const float zt2 = D_oc_0*k0;
    const float zt3 = k1*zt2;
    const float zt4 = D_s_0*k1;
    const float zt5 = k2*zt2;
    const float zt6 = D_s_0*k0;
    const float zt7 = D_oc_0*k1*k2;
    J[0] = D_oc_0*(k0*k0 - 1.0F);
    J[1] = zt3 - zt1;
    J[2] = zt4 + zt5;
    J[3] = zt1 + zt3;
    J[4] = D_oc_0*(k1*k1 - 1.0F);
    J[5] = zt7 - zt6;
    J[6] = zt5 - zt4;
    J[7] = zt6 + zt7;
    J[8] = D_oc_0*(k2*k2 - 1.0F);
}

/*
 * Jacobian of axis_angle_to_quat with respect to k: J[i, j] = d out_i / d k_j, rows = q (4)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_quat's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 1 mul, 1 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_quat_jacobian_k_f32(const float k[3], float theta, float J[12])
{
    (void)k;
    const float s = att__sin_f32(0.5F*theta);
    J[0] = 0.0F;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = s;
    J[4] = 0.0F;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = s;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = 0.0F;
    J[11] = s;
}

/*
 * Jacobian of axis_angle_to_quat with respect to theta: J[i, j] = d out_i / d theta_j, rows = q
 * (4) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 6 mul, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_quat_jacobian_theta_f32(const float k[3], float theta, float J[4])
{
    const float k0 = k[0];
    const float k1 = k[1];
    const float k2 = k[2];
    const float zt0 = 0.5F*theta;
    const float D_c_0 = -0.5F*att__sin_f32(zt0);
    const float D_s_0 = 0.5F*att__cos_f32(zt0);
    J[0] = D_c_0;
    J[1] = D_s_0*k0;
    J[2] = D_s_0*k1;
    J[3] = D_s_0*k2;
}

/*
 * Jacobian of quat_to_dcm with respect to q: J[i, j] = d out_i / d q_j, rows = R (9) flattened
 * row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form
 * extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_to_dcm_tangent_jacobian. Derived from quat_to_dcm's steps (same branches; Taylor arms
 * with their own derived series).
 * Operations: 7 mul, 3 add, 6 neg (worst-case path, called functions included).
 */
void att_quat_to_dcm_jacobian_f32(const float q[4], float J[36])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float t1 = 2.0F*q1;
    const float t2 = 2.0F*q2;
    const float t3 = 2.0F*q3;
    const float zt0 = 2.0F*q2;
    const float zt1 = -t2 - zt0;
    const float zt2 = -2.0F*q3 - t3;
    const float zt3 = 2.0F*q1;
    const float zt4 = 2.0F*q0;
    const float zt5 = -zt4;
    const float zt6 = -t1 - zt3;
    J[0] = 0.0F;
    J[1] = 0.0F;
    J[2] = zt1;
    J[3] = zt2;
    J[4] = -t3;
    J[5] = t2;
    J[6] = zt3;
    J[7] = zt5;
    J[8] = t2;
    J[9] = t3;
    J[10] = zt4;
    J[11] = zt3;
    J[12] = t3;
    J[13] = t2;
    J[14] = zt3;
    J[15] = zt4;
    J[16] = 0.0F;
    J[17] = zt6;
    J[18] = 0.0F;
    J[19] = zt2;
    J[20] = -t1;
    J[21] = zt5;
    J[22] = t3;
    J[23] = zt0;
    J[24] = -t2;
    J[25] = t3;
    J[26] = zt5;
    J[27] = zt3;
    J[28] = t1;
    J[29] = zt4;
    J[30] = t3;
    J[31] = zt0;
    J[32] = 0.0F;
    J[33] = zt6;
    J[34] = zt1;
    J[35] = 0.0F;
}

/*
 * Jacobian of quat_multiply with respect to p: J[i, j] = d out_i / d p_j, rows = r (4) flattened
 * row-major, columns = p flattened row-major; d/dp in R^4. Derived from quat_multiply's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_quat_multiply_jacobian_p_f32(const float p[4], const float q[4], float J[16])
{
    (void)p;
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float zt0 = -q1;
    const float zt1 = -q2;
    const float zt2 = -q3;
    J[0] = q0;
    J[1] = zt0;
    J[2] = zt1;
    J[3] = zt2;
    J[4] = q1;
    J[5] = q0;
    J[6] = q3;
    J[7] = zt1;
    J[8] = q2;
    J[9] = zt2;
    J[10] = q0;
    J[11] = q1;
    J[12] = q3;
    J[13] = q2;
    J[14] = zt0;
    J[15] = q0;
}

/*
 * Jacobian of quat_multiply with respect to q: J[i, j] = d out_i / d q_j, rows = r (4) flattened
 * row-major, columns = q flattened row-major; d/dq in R^4. Derived from quat_multiply's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_quat_multiply_jacobian_q_f32(const float p[4], const float q[4], float J[16])
{
    (void)q;
    const float p0 = p[0];
    const float p1 = p[1];
    const float p2 = p[2];
    const float p3 = p[3];
    const float zt0 = -p1;
    const float zt1 = -p2;
    const float zt2 = -p3;
    J[0] = p0;
    J[1] = zt0;
    J[2] = zt1;
    J[3] = zt2;
    J[4] = p1;
    J[5] = p0;
    J[6] = zt2;
    J[7] = p2;
    J[8] = p2;
    J[9] = p3;
    J[10] = p0;
    J[11] = zt0;
    J[12] = p3;
    J[13] = zt1;
    J[14] = p1;
    J[15] = p0;
}

/*
 * Jacobian of quat_conjugate with respect to q: J[i, j] = d out_i / d q_j, rows = qc (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from
 * quat_conjugate's steps (same branches; Taylor arms with their own derived series).
 * Operations: none (worst-case path, called functions included).
 */
void att_quat_conjugate_jacobian_f32(const float q[4], float J[16])
{
    (void)q;
    J[0] = 1.0F;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = -1.0F;
    J[6] = 0.0F;
    J[7] = 0.0F;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = -1.0F;
    J[11] = 0.0F;
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = -1.0F;
}

/*
 * Jacobian of quat_normalize with respect to q: J[i, j] = d out_i / d q_j, rows = qn (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_normalize's steps (same branches;
 * Taylor arms with their own derived series).
 * Operations: 57 mul, 16 add, 4 neg, 4 div, 1 sqrt, 10 cmp, 6 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_normalize_jacobian_f32(const float q[4], float J[16])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float n2r = q0*q0 + q1*q1 + q2*q2 + q3*q3;
    const float D_n2r_0 = 2.0F*q0;
    const float D_n2r_1 = 2.0F*q1;
    const float D_n2r_2 = 2.0F*q2;
    const float D_n2r_3 = 2.0F*q3;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_b0_0;
    float D_b1_1;
    float D_b2_2;
    float D_b3_3;
    float D_n2_0;
    float D_n2_1;
    float D_n2_2;
    float D_n2_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_b0_0 = 1.0F;
        D_b1_1 = 1.0F;
        D_b2_2 = 1.0F;
        D_b3_3 = 1.0F;
        D_n2_0 = D_n2r_0;
        D_n2_1 = D_n2r_1;
        D_n2_2 = D_n2r_2;
        D_n2_3 = D_n2r_3;
    } else {  /* from the rescaled x */
        D_b0_0 = D_u0_0;
        D_b1_1 = D_u1_1;
        D_b2_2 = D_u2_2;
        D_b3_3 = D_u3_3;
        D_n2_0 = 2.0F*D_u0_0*u0;
        D_n2_1 = 2.0F*D_u1_1*u1;
        D_n2_2 = 2.0F*D_u2_2*u2;
        D_n2_3 = 2.0F*D_u3_3*u3;
    }
    const float inv = 1.0F/sqrtf(n2);
    const float zt4 = 0.5F*inv/n2;
    const float D_inv_0 = -D_n2_0*zt4;
    const float D_inv_1 = -D_n2_1*zt4;
    const float D_inv_2 = -D_n2_2*zt4;
    const float D_inv_3 = -D_n2_3*zt4;
    J[0] = D_b0_0*inv + D_inv_0*b0;
    J[1] = D_inv_1*b0;
    J[2] = D_inv_2*b0;
    J[3] = D_inv_3*b0;
    J[4] = D_inv_0*b1;
    J[5] = D_b1_1*inv + D_inv_1*b1;
    J[6] = D_inv_2*b1;
    J[7] = D_inv_3*b1;
    J[8] = D_inv_0*b2;
    J[9] = D_inv_1*b2;
    J[10] = D_b2_2*inv + D_inv_2*b2;
    J[11] = D_inv_3*b2;
    J[12] = D_inv_0*b3;
    J[13] = D_inv_1*b3;
    J[14] = D_inv_2*b3;
    J[15] = D_b3_3*inv + D_inv_3*b3;
}

/*
 * Jacobian of quat_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_rotate_tangent_jacobian_q. Derived from quat_rotate's steps (same branches; Taylor arms
 * with their own derived series).
 * Operations: 33 mul, 18 add, 3 neg (worst-case path, called functions included).
 */
void att_quat_rotate_jacobian_q_f32(const float q[4], const float v[3], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    const float zt0 = q2*v2;
    const float zt1 = q3*v0;
    const float zt2 = q1*v1;
    const float tx = zt0 - q3*v1;
    const float ty = zt1 - q1*v2;
    const float tz = zt2 - q2*v0;
    const float D_tx_3 = -v1;
    const float D_ty_1 = -v2;
    const float D_tz_2 = -v0;
    const float D_sx_1 = q2*v1 - D_ty_1*q3;
    const float D_sx_2 = D_tz_2*q2 + q0*v2 + tz;
    const float D_sx_3 = D_tx_3*q0 - ty - zt1;
    const float D_sy_1 = D_ty_1*q0 - tz - zt2;
    const float D_sy_2 = q3*v2 - D_tz_2*q1;
    const float D_sy_3 = D_tx_3*q3 + q0*v0 + tx;
    const float D_sz_1 = D_ty_1*q1 + q0*v1 + ty;
    const float D_sz_2 = D_tz_2*q0 - tx - zt0;
    const float D_sz_3 = q1*v0 - D_tx_3*q2;
    J[0] = 2.0F*tx;
    J[1] = 2.0F*D_sx_1;
    J[2] = 2.0F*D_sx_2;
    J[3] = 2.0F*D_sx_3;
    J[4] = 2.0F*ty;
    J[5] = 2.0F*D_sy_1;
    J[6] = 2.0F*D_sy_2;
    J[7] = 2.0F*D_sy_3;
    J[8] = 2.0F*tz;
    J[9] = 2.0F*D_sz_1;
    J[10] = 2.0F*D_sz_2;
    J[11] = 2.0F*D_sz_3;
}

/*
 * Jacobian of quat_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_rotate's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 27 mul, 12 add, 3 neg (worst-case path, called functions included).
 */
void att_quat_rotate_jacobian_v_f32(const float q[4], const float v[3], float J[9])
{
    (void)v;
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float D_tx_1 = -q3;
    const float D_ty_2 = -q1;
    const float D_tz_0 = -q2;
    const float D_sx_0 = D_tz_0*q2 - q3*q3;
    const float D_sx_1 = D_tx_1*q0 + q1*q2;
    const float D_sx_2 = q0*q2 - D_ty_2*q3;
    const float D_sy_0 = q0*q3 - D_tz_0*q1;
    const float D_sy_1 = D_tx_1*q3 - q1*q1;
    const float D_sy_2 = D_ty_2*q0 + q2*q3;
    const float D_sz_0 = D_tz_0*q0 + q1*q3;
    const float D_sz_1 = q0*q1 - D_tx_1*q2;
    const float D_sz_2 = D_ty_2*q1 - q2*q2;
    const float D_gx_0 = D_sx_0 + 0.5F;
    const float D_gy_1 = D_sy_1 + 0.5F;
    const float D_gz_2 = D_sz_2 + 0.5F;
    J[0] = 2.0F*D_gx_0;
    J[1] = 2.0F*D_sx_1;
    J[2] = 2.0F*D_sx_2;
    J[3] = 2.0F*D_sy_0;
    J[4] = 2.0F*D_gy_1;
    J[5] = 2.0F*D_sy_2;
    J[6] = 2.0F*D_sz_0;
    J[7] = 2.0F*D_sz_1;
    J[8] = 2.0F*D_gz_2;
}

/*
 * Jacobian of dcm_to_quat with respect to R: J[i, j] = d out_i / d R_j, rows = q (4) flattened
 * row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as
 * written off the rotations (it depends on the branch taken there); only J applied to tangent
 * directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_quat's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 8 mul, 19 add, 41 neg, 3 div, 1 sqrt, 15 cmp, 8 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_quat_jacobian_f32(const float R[9], float J[36])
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
    float D_root0;
    float D_root1;
    float D_root2;
    float D_root3;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const float zt1 = sqrtf(t0);
        qw = 0.5F*zt1;
        D_root0 = zt1;
        D_root1 = 1.0F;
        D_root2 = 1.0F;
        D_root3 = 1.0F;
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const float zt2 = sqrtf(t1);
        qw = 0.5F*(R21 - R12)/zt2;
        D_root0 = 1.0F;
        D_root1 = zt2;
        D_root2 = 1.0F;
        D_root3 = 1.0F;
    } else if (t2 >= t3) {  /* q2 largest */
        const float zt3 = sqrtf(t2);
        qw = 0.5F*(R02 - R20)/zt3;
        D_root0 = 1.0F;
        D_root1 = 1.0F;
        D_root2 = zt3;
        D_root3 = 1.0F;
    } else {  /* q3 largest */
        const float zt4 = sqrtf(t3);
        qw = 0.5F*(R10 - R01)/zt4;
        D_root0 = 1.0F;
        D_root1 = 1.0F;
        D_root2 = 1.0F;
        D_root3 = zt4;
    }
    float D_qw_0;
    float D_qw_1;
    float D_qw_2;
    float D_qw_3;
    float D_qw_4;
    float D_qw_5;
    float D_qw_6;
    float D_qw_7;
    float D_qw_8;
    float D_qx_0;
    float D_qx_1;
    float D_qx_2;
    float D_qx_3;
    float D_qx_4;
    float D_qx_5;
    float D_qx_6;
    float D_qx_7;
    float D_qx_8;
    float D_qy_0;
    float D_qy_1;
    float D_qy_2;
    float D_qy_3;
    float D_qy_4;
    float D_qy_5;
    float D_qy_6;
    float D_qy_7;
    float D_qy_8;
    float D_qz_0;
    float D_qz_1;
    float D_qz_2;
    float D_qz_3;
    float D_qz_4;
    float D_qz_5;
    float D_qz_6;
    float D_qz_7;
    float D_qz_8;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const float zt5 = 1.0F/D_root0;
        const float zt6 = 0.25F*zt5;
        const float zt7 = 0.25F/(D_root0*D_root0*D_root0);
        const float zt8 = -zt7*(R21 - R12);
        const float zt9 = 0.5F*zt5;
        const float zt10 = -zt9;
        const float zt11 = -zt7*(R02 - R20);
        const float zt12 = -zt7*(R10 - R01);
        D_qw_0 = zt6;
        D_qw_1 = 0.0F;
        D_qw_2 = 0.0F;
        D_qw_3 = 0.0F;
        D_qw_4 = zt6;
        D_qw_5 = 0.0F;
        D_qw_6 = 0.0F;
        D_qw_7 = 0.0F;
        D_qw_8 = zt6;
        D_qx_0 = zt8;
        D_qx_1 = 0.0F;
        D_qx_2 = 0.0F;
        D_qx_3 = 0.0F;
        D_qx_4 = zt8;
        D_qx_5 = zt10;
        D_qx_6 = 0.0F;
        D_qx_7 = zt9;
        D_qx_8 = zt8;
        D_qy_0 = zt11;
        D_qy_1 = 0.0F;
        D_qy_2 = zt9;
        D_qy_3 = 0.0F;
        D_qy_4 = zt11;
        D_qy_5 = 0.0F;
        D_qy_6 = zt10;
        D_qy_7 = 0.0F;
        D_qy_8 = zt11;
        D_qz_0 = zt12;
        D_qz_1 = zt10;
        D_qz_2 = 0.0F;
        D_qz_3 = zt9;
        D_qz_4 = zt12;
        D_qz_5 = 0.0F;
        D_qz_6 = 0.0F;
        D_qz_7 = 0.0F;
        D_qz_8 = zt12;
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const float zt13 = 0.25F/(D_root1*D_root1*D_root1);
        const float zt14 = zt13*(R21 - R12);
        const float zt15 = 1.0F/D_root1;
        const float zt16 = 0.5F*zt15;
        const float zt17 = 0.25F*zt15;
        const float zt18 = -zt17;
        const float zt19 = zt13*(R01 + R10);
        const float zt20 = zt13*(R02 + R20);
        D_qw_0 = -zt14;
        D_qw_1 = 0.0F;
        D_qw_2 = 0.0F;
        D_qw_3 = 0.0F;
        D_qw_4 = zt14;
        D_qw_5 = -zt16;
        D_qw_6 = 0.0F;
        D_qw_7 = zt16;
        D_qw_8 = zt14;
        D_qx_0 = zt17;
        D_qx_1 = 0.0F;
        D_qx_2 = 0.0F;
        D_qx_3 = 0.0F;
        D_qx_4 = zt18;
        D_qx_5 = 0.0F;
        D_qx_6 = 0.0F;
        D_qx_7 = 0.0F;
        D_qx_8 = zt18;
        D_qy_0 = -zt19;
        D_qy_1 = zt16;
        D_qy_2 = 0.0F;
        D_qy_3 = zt16;
        D_qy_4 = zt19;
        D_qy_5 = 0.0F;
        D_qy_6 = 0.0F;
        D_qy_7 = 0.0F;
        D_qy_8 = zt19;
        D_qz_0 = -zt20;
        D_qz_1 = 0.0F;
        D_qz_2 = zt16;
        D_qz_3 = 0.0F;
        D_qz_4 = zt20;
        D_qz_5 = 0.0F;
        D_qz_6 = zt16;
        D_qz_7 = 0.0F;
        D_qz_8 = zt20;
    } else if (t2 >= t3) {  /* q2 largest */
        const float zt21 = 0.25F/(D_root2*D_root2*D_root2);
        const float zt22 = zt21*(R02 - R20);
        const float zt23 = 1.0F/D_root2;
        const float zt24 = 0.5F*zt23;
        const float zt25 = zt21*(R01 + R10);
        const float zt26 = 0.25F*zt23;
        const float zt27 = -zt26;
        const float zt28 = zt21*(R12 + R21);
        D_qw_0 = zt22;
        D_qw_1 = 0.0F;
        D_qw_2 = zt24;
        D_qw_3 = 0.0F;
        D_qw_4 = -zt22;
        D_qw_5 = 0.0F;
        D_qw_6 = -zt24;
        D_qw_7 = 0.0F;
        D_qw_8 = zt22;
        D_qx_0 = zt25;
        D_qx_1 = zt24;
        D_qx_2 = 0.0F;
        D_qx_3 = zt24;
        D_qx_4 = -zt25;
        D_qx_5 = 0.0F;
        D_qx_6 = 0.0F;
        D_qx_7 = 0.0F;
        D_qx_8 = zt25;
        D_qy_0 = zt27;
        D_qy_1 = 0.0F;
        D_qy_2 = 0.0F;
        D_qy_3 = 0.0F;
        D_qy_4 = zt26;
        D_qy_5 = 0.0F;
        D_qy_6 = 0.0F;
        D_qy_7 = 0.0F;
        D_qy_8 = zt27;
        D_qz_0 = zt28;
        D_qz_1 = 0.0F;
        D_qz_2 = 0.0F;
        D_qz_3 = 0.0F;
        D_qz_4 = -zt28;
        D_qz_5 = zt24;
        D_qz_6 = 0.0F;
        D_qz_7 = zt24;
        D_qz_8 = zt28;
    } else {  /* q3 largest */
        const float zt29 = 0.25F/(D_root3*D_root3*D_root3);
        const float zt30 = zt29*(R10 - R01);
        const float zt31 = 1.0F/D_root3;
        const float zt32 = 0.5F*zt31;
        const float zt33 = zt29*(R02 + R20);
        const float zt34 = zt29*(R12 + R21);
        const float zt35 = 0.25F*zt31;
        const float zt36 = -zt35;
        D_qw_0 = zt30;
        D_qw_1 = -zt32;
        D_qw_2 = 0.0F;
        D_qw_3 = zt32;
        D_qw_4 = zt30;
        D_qw_5 = 0.0F;
        D_qw_6 = 0.0F;
        D_qw_7 = 0.0F;
        D_qw_8 = -zt30;
        D_qx_0 = zt33;
        D_qx_1 = 0.0F;
        D_qx_2 = zt32;
        D_qx_3 = 0.0F;
        D_qx_4 = zt33;
        D_qx_5 = 0.0F;
        D_qx_6 = zt32;
        D_qx_7 = 0.0F;
        D_qx_8 = -zt33;
        D_qy_0 = zt34;
        D_qy_1 = 0.0F;
        D_qy_2 = 0.0F;
        D_qy_3 = 0.0F;
        D_qy_4 = zt34;
        D_qy_5 = zt32;
        D_qy_6 = 0.0F;
        D_qy_7 = zt32;
        D_qy_8 = -zt34;
        D_qz_0 = zt36;
        D_qz_1 = 0.0F;
        D_qz_2 = 0.0F;
        D_qz_3 = 0.0F;
        D_qz_4 = zt36;
        D_qz_5 = 0.0F;
        D_qz_6 = 0.0F;
        D_qz_7 = 0.0F;
        D_qz_8 = zt35;
    }
    float D_w_0;
    float D_w_1;
    float D_w_2;
    float D_w_3;
    float D_w_4;
    float D_w_5;
    float D_w_6;
    float D_w_7;
    float D_w_8;
    float D_x_0;
    float D_x_1;
    float D_x_2;
    float D_x_3;
    float D_x_4;
    float D_x_5;
    float D_x_6;
    float D_x_7;
    float D_x_8;
    float D_y_0;
    float D_y_1;
    float D_y_2;
    float D_y_3;
    float D_y_4;
    float D_y_5;
    float D_y_6;
    float D_y_7;
    float D_y_8;
    float D_z_0;
    float D_z_1;
    float D_z_2;
    float D_z_3;
    float D_z_4;
    float D_z_5;
    float D_z_6;
    float D_z_7;
    float D_z_8;
    if ((qw < 0.0F) && (fabsf(sum9) <= 9.0F)) {  /* w < 0 */
        D_w_0 = -D_qw_0;
        D_w_1 = -D_qw_1;
        D_w_2 = -D_qw_2;
        D_w_3 = -D_qw_3;
        D_w_4 = -D_qw_4;
        D_w_5 = -D_qw_5;
        D_w_6 = -D_qw_6;
        D_w_7 = -D_qw_7;
        D_w_8 = -D_qw_8;
        D_x_0 = -D_qx_0;
        D_x_1 = -D_qx_1;
        D_x_2 = -D_qx_2;
        D_x_3 = -D_qx_3;
        D_x_4 = -D_qx_4;
        D_x_5 = -D_qx_5;
        D_x_6 = -D_qx_6;
        D_x_7 = -D_qx_7;
        D_x_8 = -D_qx_8;
        D_y_0 = -D_qy_0;
        D_y_1 = -D_qy_1;
        D_y_2 = -D_qy_2;
        D_y_3 = -D_qy_3;
        D_y_4 = -D_qy_4;
        D_y_5 = -D_qy_5;
        D_y_6 = -D_qy_6;
        D_y_7 = -D_qy_7;
        D_y_8 = -D_qy_8;
        D_z_0 = -D_qz_0;
        D_z_1 = -D_qz_1;
        D_z_2 = -D_qz_2;
        D_z_3 = -D_qz_3;
        D_z_4 = -D_qz_4;
        D_z_5 = -D_qz_5;
        D_z_6 = -D_qz_6;
        D_z_7 = -D_qz_7;
        D_z_8 = -D_qz_8;
    } else if (fabsf(sum9) <= 9.0F) {  /* w >= 0 */
        D_w_0 = D_qw_0;
        D_w_1 = D_qw_1;
        D_w_2 = D_qw_2;
        D_w_3 = D_qw_3;
        D_w_4 = D_qw_4;
        D_w_5 = D_qw_5;
        D_w_6 = D_qw_6;
        D_w_7 = D_qw_7;
        D_w_8 = D_qw_8;
        D_x_0 = D_qx_0;
        D_x_1 = D_qx_1;
        D_x_2 = D_qx_2;
        D_x_3 = D_qx_3;
        D_x_4 = D_qx_4;
        D_x_5 = D_qx_5;
        D_x_6 = D_qx_6;
        D_x_7 = D_qx_7;
        D_x_8 = D_qx_8;
        D_y_0 = D_qy_0;
        D_y_1 = D_qy_1;
        D_y_2 = D_qy_2;
        D_y_3 = D_qy_3;
        D_y_4 = D_qy_4;
        D_y_5 = D_qy_5;
        D_y_6 = D_qy_6;
        D_y_7 = D_qy_7;
        D_y_8 = D_qy_8;
        D_z_0 = D_qz_0;
        D_z_1 = D_qz_1;
        D_z_2 = D_qz_2;
        D_z_3 = D_qz_3;
        D_z_4 = D_qz_4;
        D_z_5 = D_qz_5;
        D_z_6 = D_qz_6;
        D_z_7 = D_qz_7;
        D_z_8 = D_qz_8;
    } else {  /* non-finite entry: NaN */
        D_w_0 = NAN;
        D_w_1 = NAN;
        D_w_2 = NAN;
        D_w_3 = NAN;
        D_w_4 = NAN;
        D_w_5 = NAN;
        D_w_6 = NAN;
        D_w_7 = NAN;
        D_w_8 = NAN;
        D_x_0 = NAN;
        D_x_1 = NAN;
        D_x_2 = NAN;
        D_x_3 = NAN;
        D_x_4 = NAN;
        D_x_5 = NAN;
        D_x_6 = NAN;
        D_x_7 = NAN;
        D_x_8 = NAN;
        D_y_0 = NAN;
        D_y_1 = NAN;
        D_y_2 = NAN;
        D_y_3 = NAN;
        D_y_4 = NAN;
        D_y_5 = NAN;
        D_y_6 = NAN;
        D_y_7 = NAN;
        D_y_8 = NAN;
        D_z_0 = NAN;
        D_z_1 = NAN;
        D_z_2 = NAN;
        D_z_3 = NAN;
        D_z_4 = NAN;
        D_z_5 = NAN;
        D_z_6 = NAN;
        D_z_7 = NAN;
        D_z_8 = NAN;
    }
    J[0] = D_w_0;
    J[1] = D_w_1;
    J[2] = D_w_2;
    J[3] = D_w_3;
    J[4] = D_w_4;
    J[5] = D_w_5;
    J[6] = D_w_6;
    J[7] = D_w_7;
    J[8] = D_w_8;
    J[9] = D_x_0;
    J[10] = D_x_1;
    J[11] = D_x_2;
    J[12] = D_x_3;
    J[13] = D_x_4;
    J[14] = D_x_5;
    J[15] = D_x_6;
    J[16] = D_x_7;
    J[17] = D_x_8;
    J[18] = D_y_0;
    J[19] = D_y_1;
    J[20] = D_y_2;
    J[21] = D_y_3;
    J[22] = D_y_4;
    J[23] = D_y_5;
    J[24] = D_y_6;
    J[25] = D_y_7;
    J[26] = D_y_8;
    J[27] = D_z_0;
    J[28] = D_z_1;
    J[29] = D_z_2;
    J[30] = D_z_3;
    J[31] = D_z_4;
    J[32] = D_z_5;
    J[33] = D_z_6;
    J[34] = D_z_7;
    J[35] = D_z_8;
}

/*
 * Jacobian of rotvec_to_quat with respect to phi: J[i, j] = d out_i / d phi_j, rows = q (4)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 59 mul, 21 add, 3 neg, 5 div, 1 sqrt, 2 trans, 6 cmp, 6 branch, 6 abs (worst-case
 * path, called functions included).
 */
void att_rotvec_to_quat_jacobian_f32(const float phi[3], float J[12])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float D_t2_0 = 2.0F*phi0;
    const float D_t2_1 = 2.0F*phi1;
    const float D_t2_2 = 2.0F*phi2;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    if (t2 <= ATT_FINITE_F32) {  /* |phi|^2 finite: unused */
        D_u0_0 = 0.0F;
        D_u1_1 = 0.0F;
        D_u2_2 = 0.0F;
    } else {  /* |phi|^2 overflows */
        const float zt4 = 1.0F/(0.25F*fabsf(phi0) + 0.25F*fabsf(phi1) + 0.25F*fabsf(phi2));
        D_u0_0 = zt4;
        D_u1_1 = zt4;
        D_u2_2 = zt4;
    }
    float D_root0;
    float D_root1;
    if (t2 < ATT_ROTVEC_SMALL_F32) {  /* Taylor */
        D_root0 = 1.0F;
        D_root1 = 1.0F;
    } else if (t2 <= ATT_FINITE_F32) {  /* closed form */
        D_root0 = sqrtf(t2);
        D_root1 = 1.0F;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        D_root0 = 1.0F;
        D_root1 = sqrtf(u0*u0 + u1*u1 + u2*u2);
    }
    float D_w_0;
    float D_w_1;
    float D_w_2;
    float D_x_0;
    float D_x_1;
    float D_x_2;
    float D_y_0;
    float D_y_1;
    float D_y_2;
    float D_z_0;
    float D_z_1;
    float D_z_2;
    if (t2 < ATT_ROTVEC_SMALL_F32) {  /* Taylor */
        const float zt5 = t2*(0.0052083335F - 6.510417e-05F*t2) - 0.125F;
        const float zt6 = t2*(0.00052083336F - 4.650298e-06F*t2) - 0.020833334F;
        const float zt7 = phi0*zt6;
        const float zt8 = t2*(0.00026041668F*t2 - 0.020833334F) + 0.5F;
        const float zt9 = phi1*zt6;
        const float zt10 = phi2*zt6;
        D_w_0 = D_t2_0*zt5;
        D_w_1 = D_t2_1*zt5;
        D_w_2 = D_t2_2*zt5;
        D_x_0 = D_t2_0*zt7 + zt8;
        D_x_1 = D_t2_1*zt7;
        D_x_2 = D_t2_2*zt7;
        D_y_0 = D_t2_0*zt9;
        D_y_1 = D_t2_1*zt9 + zt8;
        D_y_2 = D_t2_2*zt9;
        D_z_0 = D_t2_0*zt10;
        D_z_1 = D_t2_1*zt10;
        D_z_2 = D_t2_2*zt10 + zt8;
    } else if (t2 <= ATT_FINITE_F32) {  /* closed form */
        const float zt11 = 0.5F*D_root0;
        const float zt12 = att__sin_f32(zt11);
        const float zt13 = zt12/D_root0;
        const float zt14 = 0.25F*zt13;
        const float zt15 = 0.5F*zt12/(D_root0*D_root0*D_root0);
        const float zt16 = 0.25F*att__cos_f32(zt11)/t2;
        const float zt17 = phi0*zt16 - phi0*zt15;
        const float zt18 = phi1*zt16 - phi1*zt15;
        const float zt19 = phi2*zt16 - phi2*zt15;
        D_w_0 = -D_t2_0*zt14;
        D_w_1 = -D_t2_1*zt14;
        D_w_2 = -D_t2_2*zt14;
        D_x_0 = D_t2_0*zt17 + zt13;
        D_x_1 = D_t2_1*zt17;
        D_x_2 = D_t2_2*zt17;
        D_y_0 = D_t2_0*zt18;
        D_y_1 = D_t2_1*zt18 + zt13;
        D_y_2 = D_t2_2*zt18;
        D_z_0 = D_t2_0*zt19;
        D_z_1 = D_t2_1*zt19;
        D_z_2 = D_t2_2*zt19 + zt13;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        const float zt20 = D_root1*mh;
        const float zt21 = att__sin_f32(zt20);
        const float zt22 = zt21/D_root1;
        const float zt23 = mh*zt22;
        const float zt24 = u0*u0;
        const float zt25 = zt21/(D_root1*D_root1*D_root1);
        const float zt26 = u1*u1;
        const float zt27 = u2*u2;
        const float zt28 = mh*att__cos_f32(zt20)/(zt24 + zt26 + zt27);
        const float zt29 = u0*zt25;
        const float zt30 = u0*zt28;
        const float zt31 = u1*zt30 - u1*zt29;
        const float zt32 = u2*zt30 - u2*zt29;
        const float zt33 = u1*u2;
        const float zt34 = zt28*zt33 - zt25*zt33;
        D_w_0 = -D_u0_0*u0*zt23;
        D_w_1 = -D_u1_1*u1*zt23;
        D_w_2 = -D_u2_2*u2*zt23;
        D_x_0 = D_u0_0*(zt22 + zt24*zt28 - zt24*zt25);
        D_x_1 = D_u1_1*zt31;
        D_x_2 = D_u2_2*zt32;
        D_y_0 = D_u0_0*zt31;
        D_y_1 = D_u1_1*(zt22 + zt26*zt28 - zt25*zt26);
        D_y_2 = D_u2_2*zt34;
        D_z_0 = D_u0_0*zt32;
        D_z_1 = D_u1_1*zt34;
        D_z_2 = D_u2_2*(zt22 + zt27*zt28 - zt25*zt27);
    }
    J[0] = D_w_0;
    J[1] = D_w_1;
    J[2] = D_w_2;
    J[3] = D_x_0;
    J[4] = D_x_1;
    J[5] = D_x_2;
    J[6] = D_y_0;
    J[7] = D_y_1;
    J[8] = D_y_2;
    J[9] = D_z_0;
    J[10] = D_z_1;
    J[11] = D_z_2;
}

/*
 * Jacobian of rotvec_to_dcm with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 193 mul, 115 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_rotvec_to_dcm_jacobian_f32(const float phi[3], float J[27])
{
    float out_q[4];
    att_rotvec_to_quat_f32(phi, out_q);
    float out_J[12];
    att_rotvec_to_quat_jacobian_f32(phi, out_J);
    float out_J2[36];
    att_quat_to_dcm_jacobian_f32(out_q, out_J2);
    const float D_r0_0 = out_J[0]*out_J2[0] + out_J[3]*out_J2[1] + out_J[6]*out_J2[2] + out_J[9]*out_J2[3];
    const float D_r0_1 = out_J[1]*out_J2[0] + out_J[4]*out_J2[1] + out_J[7]*out_J2[2] + out_J[10]*out_J2[3];
    const float D_r0_2 = out_J[2]*out_J2[0] + out_J[5]*out_J2[1] + out_J[8]*out_J2[2] + out_J[11]*out_J2[3];
    const float D_r1_0 = out_J[0]*out_J2[4] + out_J[3]*out_J2[5] + out_J[6]*out_J2[6] + out_J[9]*out_J2[7];
    const float D_r1_1 = out_J[1]*out_J2[4] + out_J[4]*out_J2[5] + out_J[7]*out_J2[6] + out_J[10]*out_J2[7];
    const float D_r1_2 = out_J[2]*out_J2[4] + out_J[5]*out_J2[5] + out_J[8]*out_J2[6] + out_J[11]*out_J2[7];
    const float D_r2_0 = out_J[0]*out_J2[8] + out_J[3]*out_J2[9] + out_J[6]*out_J2[10] + out_J[9]*out_J2[11];
    const float D_r2_1 = out_J[1]*out_J2[8] + out_J[4]*out_J2[9] + out_J[7]*out_J2[10] + out_J[10]*out_J2[11];
    const float D_r2_2 = out_J[2]*out_J2[8] + out_J[5]*out_J2[9] + out_J[8]*out_J2[10] + out_J[11]*out_J2[11];
    const float D_r3_0 = out_J[0]*out_J2[12] + out_J[3]*out_J2[13] + out_J[6]*out_J2[14] + out_J[9]*out_J2[15];
    const float D_r3_1 = out_J[1]*out_J2[12] + out_J[4]*out_J2[13] + out_J[7]*out_J2[14] + out_J[10]*out_J2[15];
    const float D_r3_2 = out_J[2]*out_J2[12] + out_J[5]*out_J2[13] + out_J[8]*out_J2[14] + out_J[11]*out_J2[15];
    const float D_r4_0 = out_J[0]*out_J2[16] + out_J[3]*out_J2[17] + out_J[6]*out_J2[18] + out_J[9]*out_J2[19];
    const float D_r4_1 = out_J[1]*out_J2[16] + out_J[4]*out_J2[17] + out_J[7]*out_J2[18] + out_J[10]*out_J2[19];
    const float D_r4_2 = out_J[2]*out_J2[16] + out_J[5]*out_J2[17] + out_J[8]*out_J2[18] + out_J[11]*out_J2[19];
    const float D_r5_0 = out_J[0]*out_J2[20] + out_J[3]*out_J2[21] + out_J[6]*out_J2[22] + out_J[9]*out_J2[23];
    const float D_r5_1 = out_J[1]*out_J2[20] + out_J[4]*out_J2[21] + out_J[7]*out_J2[22] + out_J[10]*out_J2[23];
    const float D_r5_2 = out_J[2]*out_J2[20] + out_J[5]*out_J2[21] + out_J[8]*out_J2[22] + out_J[11]*out_J2[23];
    const float D_r6_0 = out_J[0]*out_J2[24] + out_J[3]*out_J2[25] + out_J[6]*out_J2[26] + out_J[9]*out_J2[27];
    const float D_r6_1 = out_J[1]*out_J2[24] + out_J[4]*out_J2[25] + out_J[7]*out_J2[26] + out_J[10]*out_J2[27];
    const float D_r6_2 = out_J[2]*out_J2[24] + out_J[5]*out_J2[25] + out_J[8]*out_J2[26] + out_J[11]*out_J2[27];
    const float D_r7_0 = out_J[0]*out_J2[28] + out_J[3]*out_J2[29] + out_J[6]*out_J2[30] + out_J[9]*out_J2[31];
    const float D_r7_1 = out_J[1]*out_J2[28] + out_J[4]*out_J2[29] + out_J[7]*out_J2[30] + out_J[10]*out_J2[31];
    const float D_r7_2 = out_J[2]*out_J2[28] + out_J[5]*out_J2[29] + out_J[8]*out_J2[30] + out_J[11]*out_J2[31];
    const float D_r8_0 = out_J[0]*out_J2[32] + out_J[3]*out_J2[33] + out_J[6]*out_J2[34] + out_J[9]*out_J2[35];
    const float D_r8_1 = out_J[1]*out_J2[32] + out_J[4]*out_J2[33] + out_J[7]*out_J2[34] + out_J[10]*out_J2[35];
    const float D_r8_2 = out_J[2]*out_J2[32] + out_J[5]*out_J2[33] + out_J[8]*out_J2[34] + out_J[11]*out_J2[35];
    J[0] = D_r0_0;
    J[1] = D_r0_1;
    J[2] = D_r0_2;
    J[3] = D_r1_0;
    J[4] = D_r1_1;
    J[5] = D_r1_2;
    J[6] = D_r2_0;
    J[7] = D_r2_1;
    J[8] = D_r2_2;
    J[9] = D_r3_0;
    J[10] = D_r3_1;
    J[11] = D_r3_2;
    J[12] = D_r4_0;
    J[13] = D_r4_1;
    J[14] = D_r4_2;
    J[15] = D_r5_0;
    J[16] = D_r5_1;
    J[17] = D_r5_2;
    J[18] = D_r6_0;
    J[19] = D_r6_1;
    J[20] = D_r6_2;
    J[21] = D_r7_0;
    J[22] = D_r7_1;
    J[23] = D_r7_2;
    J[24] = D_r8_0;
    J[25] = D_r8_1;
    J[26] = D_r8_2;
}

/*
 * Jacobian of rotvec_to_dcm_small with respect to phi: J[i, j] = d out_i / d phi_j, rows = R (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_to_dcm_small's steps (same branches; Taylor arms with their own derived series).
 * Operations: none (worst-case path, called functions included).
 */
void att_rotvec_to_dcm_small_jacobian_f32(const float phi[3], float J[27])
{
    (void)phi;
    J[0] = 0.0F;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = -1.0F;
    J[6] = 0.0F;
    J[7] = 1.0F;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = 0.0F;
    J[11] = 1.0F;
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = -1.0F;
    J[16] = 0.0F;
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = -1.0F;
    J[20] = 0.0F;
    J[21] = 1.0F;
    J[22] = 0.0F;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 0.0F;
}

/*
 * Jacobian of quat_to_rotvec with respect to q: J[i, j] = d out_i / d q_j, rows = phi (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rotvec's steps (same branches;
 * Taylor arms with their own derived series).
 * Operations: 77 mul, 22 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 8 abs
 * (worst-case path, called functions included).
 */
void att_quat_to_rotvec_jacobian_f32(const float q[4], float J[12])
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
    float D_a0_0;
    float D_a1_1;
    float D_a2_2;
    float D_a3_3;
    if (q0 < 0.0F) {  /* w < 0 */
        D_a0_0 = -1.0F;
        D_a1_1 = -1.0F;
        D_a2_2 = -1.0F;
        D_a3_3 = -1.0F;
    } else {  /* w >= 0 */
        D_a0_0 = 1.0F;
        D_a1_1 = 1.0F;
        D_a2_2 = 1.0F;
        D_a3_3 = 1.0F;
    }
    const float ww = a0*a0;
    const float vv = a1*a1 + a2*a2 + a3*a3;
    const float D_ww_0 = 2.0F*D_a0_0*a0;
    const float D_vv_1 = 2.0F*D_a1_1*a1;
    const float D_vv_2 = 2.0F*D_a2_2*a2;
    const float D_vv_3 = 2.0F*D_a3_3*a3;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = D_a0_0;
        D_u1_1 = D_a1_1;
        D_u2_2 = D_a2_2;
        D_u3_3 = D_a3_3;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(a0) + 4194304.0F*fabsf(a1) + 4194304.0F*fabsf(a2) + 4194304.0F*fabsf(a3));
        D_u0_0 = D_a0_0*zt2;
        D_u1_1 = D_a1_1*zt2;
        D_u2_2 = D_a2_2*zt2;
        D_u3_3 = D_a3_3*zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(a0) + 0.25F*fabsf(a1) + 0.25F*fabsf(a2) + 0.25F*fabsf(a3));
        D_u0_0 = D_a0_0*zt3;
        D_u1_1 = D_a1_1*zt3;
        D_u2_2 = D_a2_2*zt3;
        D_u3_3 = D_a3_3*zt3;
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
    float D_b0_0;
    float D_b1_1;
    float D_b2_2;
    float D_b3_3;
    float D_w2_0;
    float D_s2_1;
    float D_s2_2;
    float D_s2_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_b0_0 = D_a0_0;
        D_b1_1 = D_a1_1;
        D_b2_2 = D_a2_2;
        D_b3_3 = D_a3_3;
        D_w2_0 = D_ww_0;
        D_s2_1 = D_vv_1;
        D_s2_2 = D_vv_2;
        D_s2_3 = D_vv_3;
    } else {  /* from the rescaled x */
        D_b0_0 = D_u0_0;
        D_b1_1 = D_u1_1;
        D_b2_2 = D_u2_2;
        D_b3_3 = D_u3_3;
        D_w2_0 = 2.0F*D_u0_0*u0;
        D_s2_1 = 2.0F*D_u1_1*u1;
        D_s2_2 = 2.0F*D_u2_2*u2;
        D_s2_3 = 2.0F*D_u3_3*u3;
    }
    float f;
    float D_root0;
    if (s2 < w2*ATT_ATAN_SMALL_F32) {  /* Taylor */
        const float zt4 = s2/w2;
        f = 2.0F*(zt4*(0.2F*zt4 - 0.33333334F) + 1.0F)/b0;
        D_root0 = 1.0F;
    } else {  /* closed form */
        const float zt5 = sqrtf(s2);
        f = 2.0F*att__atan2_f32(zt5, b0)/zt5;
        D_root0 = zt5;
    }
    float D_f_0;
    float D_f_1;
    float D_f_2;
    float D_f_3;
    if (s2 < w2*ATT_ATAN_SMALL_F32) {  /* Taylor */
        const float zt6 = 1.0F/w2;
        const float zt7 = s2*zt6;
        const float zt8 = 2.0F*(zt7*(zt7*(0.44444445F*zt7 - 0.42857143F) + 0.4F) - 0.33333334F)/b0;
        const float zt9 = zt6*zt8;
        D_f_0 = -2.0F*D_b0_0*(zt7*(0.2F*zt7 - 0.33333334F) + 1.0F)/(b0*b0) - D_w2_0*s2*zt8/(w2*w2);
        D_f_1 = D_s2_1*zt9;
        D_f_2 = D_s2_2*zt9;
        D_f_3 = D_s2_3*zt9;
    } else {  /* closed form */
        const float zt10 = 1.0F/(b0*b0 + s2);
        const float zt11 = b0*zt10/s2 - att__atan2_f32(D_root0, b0)/(D_root0*D_root0*D_root0);
        D_f_0 = -2.0F*D_b0_0*zt10;
        D_f_1 = D_s2_1*zt11;
        D_f_2 = D_s2_2*zt11;
        D_f_3 = D_s2_3*zt11;
    }
    J[0] = D_f_0*b1;
    J[1] = D_b1_1*f + D_f_1*b1;
    J[2] = D_f_2*b1;
    J[3] = D_f_3*b1;
    J[4] = D_f_0*b2;
    J[5] = D_f_1*b2;
    J[6] = D_b2_2*f + D_f_2*b2;
    J[7] = D_f_3*b2;
    J[8] = D_f_0*b3;
    J[9] = D_f_1*b3;
    J[10] = D_f_2*b3;
    J[11] = D_b3_3*f + D_f_3*b3;
}

/*
 * Jacobian of dcm_to_rotvec with respect to R: J[i, j] = d out_i / d R_j, rows = phi (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_rotvec's steps (same branches; Taylor arms with their own derived series).
 * Operations: 197 mul, 140 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 3 call, 12
 * abs (worst-case path, called functions included).
 */
void att_dcm_to_rotvec_jacobian_f32(const float R[9], float J[27])
{
    float out_q[4];
    att_dcm_to_quat_f32(R, out_q);
    float out_J[36];
    att_dcm_to_quat_jacobian_f32(R, out_J);
    float out_J2[12];
    att_quat_to_rotvec_jacobian_f32(out_q, out_J2);
    const float D_p0_0 = out_J[0]*out_J2[0] + out_J[9]*out_J2[1] + out_J[18]*out_J2[2] + out_J[27]*out_J2[3];
    const float D_p0_1 = out_J[1]*out_J2[0] + out_J[10]*out_J2[1] + out_J[19]*out_J2[2] + out_J[28]*out_J2[3];
    const float D_p0_2 = out_J[2]*out_J2[0] + out_J[11]*out_J2[1] + out_J[20]*out_J2[2] + out_J[29]*out_J2[3];
    const float D_p0_3 = out_J[3]*out_J2[0] + out_J[12]*out_J2[1] + out_J[21]*out_J2[2] + out_J[30]*out_J2[3];
    const float D_p0_4 = out_J[4]*out_J2[0] + out_J[13]*out_J2[1] + out_J[22]*out_J2[2] + out_J[31]*out_J2[3];
    const float D_p0_5 = out_J[5]*out_J2[0] + out_J[14]*out_J2[1] + out_J[23]*out_J2[2] + out_J[32]*out_J2[3];
    const float D_p0_6 = out_J[6]*out_J2[0] + out_J[15]*out_J2[1] + out_J[24]*out_J2[2] + out_J[33]*out_J2[3];
    const float D_p0_7 = out_J[7]*out_J2[0] + out_J[16]*out_J2[1] + out_J[25]*out_J2[2] + out_J[34]*out_J2[3];
    const float D_p0_8 = out_J[8]*out_J2[0] + out_J[17]*out_J2[1] + out_J[26]*out_J2[2] + out_J[35]*out_J2[3];
    const float D_p1_0 = out_J[0]*out_J2[4] + out_J[9]*out_J2[5] + out_J[18]*out_J2[6] + out_J[27]*out_J2[7];
    const float D_p1_1 = out_J[1]*out_J2[4] + out_J[10]*out_J2[5] + out_J[19]*out_J2[6] + out_J[28]*out_J2[7];
    const float D_p1_2 = out_J[2]*out_J2[4] + out_J[11]*out_J2[5] + out_J[20]*out_J2[6] + out_J[29]*out_J2[7];
    const float D_p1_3 = out_J[3]*out_J2[4] + out_J[12]*out_J2[5] + out_J[21]*out_J2[6] + out_J[30]*out_J2[7];
    const float D_p1_4 = out_J[4]*out_J2[4] + out_J[13]*out_J2[5] + out_J[22]*out_J2[6] + out_J[31]*out_J2[7];
    const float D_p1_5 = out_J[5]*out_J2[4] + out_J[14]*out_J2[5] + out_J[23]*out_J2[6] + out_J[32]*out_J2[7];
    const float D_p1_6 = out_J[6]*out_J2[4] + out_J[15]*out_J2[5] + out_J[24]*out_J2[6] + out_J[33]*out_J2[7];
    const float D_p1_7 = out_J[7]*out_J2[4] + out_J[16]*out_J2[5] + out_J[25]*out_J2[6] + out_J[34]*out_J2[7];
    const float D_p1_8 = out_J[8]*out_J2[4] + out_J[17]*out_J2[5] + out_J[26]*out_J2[6] + out_J[35]*out_J2[7];
    const float D_p2_0 = out_J[0]*out_J2[8] + out_J[9]*out_J2[9] + out_J[18]*out_J2[10] + out_J[27]*out_J2[11];
    const float D_p2_1 = out_J[1]*out_J2[8] + out_J[10]*out_J2[9] + out_J[19]*out_J2[10] + out_J[28]*out_J2[11];
    const float D_p2_2 = out_J[2]*out_J2[8] + out_J[11]*out_J2[9] + out_J[20]*out_J2[10] + out_J[29]*out_J2[11];
    const float D_p2_3 = out_J[3]*out_J2[8] + out_J[12]*out_J2[9] + out_J[21]*out_J2[10] + out_J[30]*out_J2[11];
    const float D_p2_4 = out_J[4]*out_J2[8] + out_J[13]*out_J2[9] + out_J[22]*out_J2[10] + out_J[31]*out_J2[11];
    const float D_p2_5 = out_J[5]*out_J2[8] + out_J[14]*out_J2[9] + out_J[23]*out_J2[10] + out_J[32]*out_J2[11];
    const float D_p2_6 = out_J[6]*out_J2[8] + out_J[15]*out_J2[9] + out_J[24]*out_J2[10] + out_J[33]*out_J2[11];
    const float D_p2_7 = out_J[7]*out_J2[8] + out_J[16]*out_J2[9] + out_J[25]*out_J2[10] + out_J[34]*out_J2[11];
    const float D_p2_8 = out_J[8]*out_J2[8] + out_J[17]*out_J2[9] + out_J[26]*out_J2[10] + out_J[35]*out_J2[11];
    J[0] = D_p0_0;
    J[1] = D_p0_1;
    J[2] = D_p0_2;
    J[3] = D_p0_3;
    J[4] = D_p0_4;
    J[5] = D_p0_5;
    J[6] = D_p0_6;
    J[7] = D_p0_7;
    J[8] = D_p0_8;
    J[9] = D_p1_0;
    J[10] = D_p1_1;
    J[11] = D_p1_2;
    J[12] = D_p1_3;
    J[13] = D_p1_4;
    J[14] = D_p1_5;
    J[15] = D_p1_6;
    J[16] = D_p1_7;
    J[17] = D_p1_8;
    J[18] = D_p2_0;
    J[19] = D_p2_1;
    J[20] = D_p2_2;
    J[21] = D_p2_3;
    J[22] = D_p2_4;
    J[23] = D_p2_5;
    J[24] = D_p2_6;
    J[25] = D_p2_7;
    J[26] = D_p2_8;
}

/*
 * Jacobian of euler_xyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt14 = zt0*zt1;
    const float zt2 = zt14;
    const float zt3 = att__sin_f32(angles2);
    const float zt4 = att__cos_f32(angles1);
    const float zt5 = zt3*zt4;
    const float zt6 = zt0*zt3;
    const float zt7 = zt1*zt4;
    const float zt8 = att__sin_f32(angles0);
    const float zt9 = att__cos_f32(angles0);
    const float zt10 = zt14*zt9 - zt3*zt8;
    const float zt11 = zt1*zt9 - zt6*zt8;
    const float zt12 = zt1*zt8 + zt6*zt9;
    const float zt13 = zt2*zt8 + zt3*zt9;
    J[0] = 0.0F;
    J[1] = -zt2;
    J[2] = -zt5;
    J[3] = 0.0F;
    J[4] = zt6;
    J[5] = -zt7;
    J[6] = 0.0F;
    J[7] = zt4;
    J[8] = 0.0F;
    J[9] = zt10;
    J[10] = zt7*zt8;
    J[11] = zt11;
    J[12] = -zt12;
    J[13] = -zt5*zt8;
    J[14] = -zt13;
    J[15] = -zt4*zt9;
    J[16] = zt0*zt8;
    J[17] = 0.0F;
    J[18] = zt13;
    J[19] = -zt7*zt9;
    J[20] = zt12;
    J[21] = zt11;
    J[22] = zt5*zt9;
    J[23] = zt10;
    J[24] = -zt4*zt8;
    J[25] = -zt0*zt9;
    J[26] = 0.0F;
}

/*
 * Jacobian of euler_xyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xyz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 3 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles1;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt5);
    const float zt26 = zt10*zt4;
    const float zt11 = att__sin_f32(zt3);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = -zt13 - zt8;
    const float zt15 = zt7*zt9;
    const float zt16 = zt12*zt2;
    const float zt17 = zt11*zt6;
    const float zt18 = zt17*zt2;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = -zt18 - zt20;
    const float zt22 = zt17*zt9;
    const float zt23 = zt25*zt26 - zt22;
    const float zt24 = zt16 - zt15;
    J[0] = zt14;
    J[1] = -zt15 - zt16;
    J[2] = zt21;
    J[3] = zt23;
    J[4] = zt20 - zt18;
    J[5] = zt24;
    J[6] = zt21;
    J[7] = zt19*zt2 + zt22;
    J[8] = zt14;
    J[9] = zt24;
    J[10] = zt8 - zt13;
    J[11] = zt23;
}

/*
 * Jacobian of quat_to_euler_xyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xyz_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q2;
    const float zt0 = 2.0F*p1;
    const float p2 = q1 + q3;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q2;
    const float zt2 = 2.0F*m1;
    const float m2 = q1 - q3;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = zt1;
    const float D_sPr_2 = zt0;
    const float D_sPr_3 = zt1;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = zt3;
    const float D_sMr_2 = -zt2;
    const float D_sMr_3 = -zt3;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u2;
        const float zt9 = u1 + u3;
        const float zt10 = u0 - u2;
        const float zt11 = u1 - u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_2;
    float D_P2_1;
    float D_P2_3;
    float D_M1_0;
    float D_M1_2;
    float D_M2_1;
    float D_M2_3;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_2 = 1.0F;
        D_P2_1 = 1.0F;
        D_P2_3 = 1.0F;
        D_M1_0 = 1.0F;
        D_M1_2 = -1.0F;
        D_M2_1 = 1.0F;
        D_M2_3 = -1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u2;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u1;
        const float zt16 = 2.0F*u3;
        const float zt17 = zt15 + zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 - zt16;
        D_P1_0 = D_u0_0;
        D_P1_2 = D_u2_2;
        D_P2_1 = D_u1_1;
        D_P2_3 = D_u3_3;
        D_M1_0 = D_u0_0;
        D_M1_2 = -D_u2_2;
        D_M2_1 = D_u1_1;
        D_M2_3 = -D_u3_3;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt17;
        D_sP_2 = D_u2_2*zt14;
        D_sP_3 = D_u3_3*zt17;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = D_u1_1*zt19;
        D_sM_2 = -D_u2_2*zt18;
        D_sM_3 = -D_u3_3*zt19;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = -zt38;
        const float zt42 = zt39*zt41;
        const float zt43 = P1*zt42 + P2*zt40;
        const float zt44 = M1*zt42 - M2*zt40;
        const float zt45 = M1*zt40 + M2*zt42;
        const float zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M1_2*zt33 + D_P1_2*zt34;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M2_1*zt46 + D_P2_1*zt45;
        D_r3_2 = D_M1_2*zt43 + D_P1_2*zt44;
        D_r3_3 = D_M2_3*zt46 + D_P2_3*zt45;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_xyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xyz_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R02*R02 + n1*n1);
        const float zt2 = R02*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = -y3*zt0;
        D_r3_1 = -x3*zt0;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 1.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = -1.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = 0.0F;
        D_e2_2 = zt1;
        D_e2_3 = 0.0F;
        D_e2_4 = 0.0F;
        D_e2_5 = y1_*zt2;
        D_e2_6 = 0.0F;
        D_e2_7 = 0.0F;
        D_e2_8 = -x1*zt2;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R10*s3 + R11*c3;
    const float zt4 = R20*s3 + R21*c3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = -zt4*zt5;
    const float zt8 = R11*zt7 + R21*zt6;
    const float zt9 = R10*zt7 + R20*zt6;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + s3*zt7;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt7;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 + s3*zt6;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt6;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_xzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzy_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles2);
    const float zt4 = att__cos_f32(angles1);
    const float zt5 = zt3*zt4;
    const float zt6 = zt0*zt3;
    const float zt7 = zt1*zt4;
    const float zt8 = att__cos_f32(angles0);
    const float zt9 = att__sin_f32(angles0);
    const float zt10 = zt2*zt9 - zt3*zt8;
    const float zt11 = zt1*zt9 - zt6*zt8;
    const float zt12 = -zt1*zt8 - zt6*zt9;
    const float zt13 = zt2*zt8 + zt3*zt9;
    J[0] = 0.0F;
    J[1] = -zt2;
    J[2] = -zt5;
    J[3] = 0.0F;
    J[4] = -zt4;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = -zt6;
    J[8] = zt7;
    J[9] = -zt10;
    J[10] = zt7*zt8;
    J[11] = zt11;
    J[12] = -zt4*zt9;
    J[13] = -zt0*zt8;
    J[14] = 0.0F;
    J[15] = zt12;
    J[16] = zt5*zt8;
    J[17] = zt13;
    J[18] = zt13;
    J[19] = zt7*zt9;
    J[20] = zt12;
    J[21] = zt4*zt8;
    J[22] = -zt0*zt9;
    J[23] = 0.0F;
    J[24] = -zt11;
    J[25] = zt5*zt9;
    J[26] = zt10;
}

/*
 * Jacobian of euler_xzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xzy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzy_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = zt1*zt3;
    const float zt5 = 0.5F*angles2;
    const float zt6 = att__cos_f32(zt5);
    const float zt25 = 0.5F*zt6;
    const float zt7 = zt25;
    const float zt8 = zt4*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt5);
    const float zt10 = att__cos_f32(zt2);
    const float zt26 = zt1*zt10;
    const float zt11 = att__sin_f32(zt0);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = zt8 - zt13;
    const float zt15 = zt4*zt9;
    const float zt16 = zt12*zt7;
    const float zt17 = zt11*zt3;
    const float zt18 = zt17*zt7;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = zt18 - zt20;
    const float zt22 = zt17*zt9;
    const float zt23 = zt19*zt7 + zt22;
    const float zt24 = -zt15 - zt16;
    J[0] = -zt14;
    J[1] = zt15 - zt16;
    J[2] = zt21;
    J[3] = zt23;
    J[4] = -zt18 - zt20;
    J[5] = zt24;
    J[6] = zt24;
    J[7] = -zt13 - zt8;
    J[8] = zt23;
    J[9] = -zt21;
    J[10] = zt25*zt26 - zt22;
    J[11] = zt14;
}

/*
 * Jacobian of quat_to_euler_xzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xzy_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q3;
    const float zt0 = 2.0F*p1;
    const float p2 = q1 - q2;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q3;
    const float zt2 = 2.0F*m1;
    const float m2 = q1 + q2;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = zt1;
    const float D_sPr_2 = -zt1;
    const float D_sPr_3 = zt0;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = zt3;
    const float D_sMr_2 = zt3;
    const float D_sMr_3 = -zt2;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u3;
        const float zt9 = u1 - u2;
        const float zt10 = u0 - u3;
        const float zt11 = u1 + u2;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_3;
    float D_P2_1;
    float D_P2_2;
    float D_M1_0;
    float D_M1_3;
    float D_M2_1;
    float D_M2_2;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_3 = 1.0F;
        D_P2_1 = 1.0F;
        D_P2_2 = -1.0F;
        D_M1_0 = 1.0F;
        D_M1_3 = -1.0F;
        D_M2_1 = 1.0F;
        D_M2_2 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u3;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u1;
        const float zt16 = 2.0F*u2;
        const float zt17 = zt15 - zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 + zt16;
        D_P1_0 = D_u0_0;
        D_P1_3 = D_u3_3;
        D_P2_1 = D_u1_1;
        D_P2_2 = -D_u2_2;
        D_M1_0 = D_u0_0;
        D_M1_3 = -D_u3_3;
        D_M2_1 = D_u1_1;
        D_M2_2 = D_u2_2;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt17;
        D_sP_2 = -D_u2_2*zt17;
        D_sP_3 = D_u3_3*zt14;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = D_u1_1*zt19;
        D_sM_2 = D_u2_2*zt19;
        D_sM_3 = -D_u3_3*zt18;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = zt38*zt39;
        const float zt42 = M1*zt41 + M2*zt40;
        const float zt43 = P1*zt41 - P2*zt40;
        const float zt44 = P1*zt40 + P2*zt41;
        const float zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M1_3*zt33 + D_P1_3*zt34;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M2_1*zt44 + D_P2_1*zt45;
        D_r3_2 = D_M2_2*zt44 + D_P2_2*zt45;
        D_r3_3 = D_M1_3*zt43 + D_P1_3*zt42;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_xzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 52 mul, 59 add, 3 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xzy_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R01*R01 + n1*n1);
        const float zt2 = R01*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = -y3*zt0;
        D_r3_1 = 0.0F;
        D_r3_2 = x3*zt0;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 1.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 1.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = -zt1;
        D_e2_2 = 0.0F;
        D_e2_3 = 0.0F;
        D_e2_4 = x1*zt2;
        D_e2_5 = 0.0F;
        D_e2_6 = 0.0F;
        D_e2_7 = y1_*zt2;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R10*s3 - R12*c3;
    const float zt4 = R22*c3 - R20*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = -zt3;
    const float zt8 = R22*zt5*zt7 - R12*zt6;
    const float zt9 = zt5*zt7;
    const float zt10 = R10*zt6 - R20*zt9;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt10;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt10;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt10;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt10 + s3*zt6;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt10;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt10 - c3*zt6;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt10 - s3*zt9;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt10;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt10 + c3*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_yxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxz_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = att__cos_f32(angles0);
    const float zt14 = zt4*zt5;
    const float zt6 = zt2 - zt14*zt3;
    const float zt7 = att__cos_f32(angles1);
    const float zt8 = zt0*zt4;
    const float zt9 = zt14;
    const float zt10 = zt2*zt3 - zt9;
    const float zt11 = zt1*zt5;
    const float zt12 = zt11*zt3 + zt8;
    const float zt13 = -zt11 - zt3*zt8;
    J[0] = -zt6;
    J[1] = zt7*zt8;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt7;
    J[5] = zt13;
    J[6] = zt5*zt7;
    J[7] = -zt0*zt3;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = -zt3*zt4;
    J[11] = zt1*zt7;
    J[12] = 0.0F;
    J[13] = -zt1*zt3;
    J[14] = -zt4*zt7;
    J[15] = 0.0F;
    J[16] = -zt7;
    J[17] = 0.0F;
    J[18] = zt13;
    J[19] = zt7*zt9;
    J[20] = zt12;
    J[21] = -zt10;
    J[22] = zt11*zt7;
    J[23] = zt6;
    J[24] = -zt0*zt7;
    J[25] = -zt3*zt5;
    J[26] = 0.0F;
}

/*
 * Jacobian of euler_yxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yxz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxz_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = zt1*zt3;
    const float zt5 = 0.5F*angles2;
    const float zt6 = att__cos_f32(zt5);
    const float zt25 = 0.5F*zt6;
    const float zt7 = zt25;
    const float zt8 = zt4*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt5);
    const float zt10 = att__cos_f32(zt2);
    const float zt26 = zt1*zt10;
    const float zt11 = att__sin_f32(zt0);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = zt8 - zt13;
    const float zt15 = zt4*zt9;
    const float zt16 = zt12*zt7;
    const float zt17 = zt11*zt3;
    const float zt18 = zt17*zt7;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = zt18 - zt20;
    const float zt22 = zt17*zt9;
    const float zt23 = zt19*zt7 + zt22;
    const float zt24 = -zt15 - zt16;
    J[0] = -zt14;
    J[1] = zt15 - zt16;
    J[2] = zt21;
    J[3] = -zt21;
    J[4] = zt25*zt26 - zt22;
    J[5] = zt14;
    J[6] = zt23;
    J[7] = -zt18 - zt20;
    J[8] = zt24;
    J[9] = zt24;
    J[10] = -zt13 - zt8;
    J[11] = zt23;
}

/*
 * Jacobian of quat_to_euler_yxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yxz_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q1;
    const float zt0 = 2.0F*p1;
    const float p2 = q2 - q3;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q1;
    const float zt2 = 2.0F*m1;
    const float m2 = q2 + q3;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = zt0;
    const float D_sPr_2 = zt1;
    const float D_sPr_3 = -zt1;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = -zt2;
    const float D_sMr_2 = zt3;
    const float D_sMr_3 = zt3;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u1;
        const float zt9 = u2 - u3;
        const float zt10 = u0 - u1;
        const float zt11 = u2 + u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_1;
    float D_P2_2;
    float D_P2_3;
    float D_M1_0;
    float D_M1_1;
    float D_M2_2;
    float D_M2_3;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_1 = 1.0F;
        D_P2_2 = 1.0F;
        D_P2_3 = -1.0F;
        D_M1_0 = 1.0F;
        D_M1_1 = -1.0F;
        D_M2_2 = 1.0F;
        D_M2_3 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u1;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u2;
        const float zt16 = 2.0F*u3;
        const float zt17 = zt15 - zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 + zt16;
        D_P1_0 = D_u0_0;
        D_P1_1 = D_u1_1;
        D_P2_2 = D_u2_2;
        D_P2_3 = -D_u3_3;
        D_M1_0 = D_u0_0;
        D_M1_1 = -D_u1_1;
        D_M2_2 = D_u2_2;
        D_M2_3 = D_u3_3;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt14;
        D_sP_2 = D_u2_2*zt17;
        D_sP_3 = -D_u3_3*zt17;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = -D_u1_1*zt18;
        D_sM_2 = D_u2_2*zt19;
        D_sM_3 = D_u3_3*zt19;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = zt38*zt39;
        const float zt42 = M1*zt41 + M2*zt40;
        const float zt43 = P1*zt41 - P2*zt40;
        const float zt44 = P1*zt40 + P2*zt41;
        const float zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M1_1*zt33 + D_P1_1*zt34;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M1_1*zt43 + D_P1_1*zt42;
        D_r3_2 = D_M2_2*zt44 + D_P2_2*zt45;
        D_r3_3 = D_M2_3*zt44 + D_P2_3*zt45;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_yxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yxz_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R12*R12 + n1*n1);
        const float zt2 = R12*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = x3*zt0;
        D_r3_4 = -y3*zt0;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 1.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 1.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = 0.0F;
        D_e2_2 = y1_*zt2;
        D_e2_3 = 0.0F;
        D_e2_4 = 0.0F;
        D_e2_5 = -zt1;
        D_e2_6 = 0.0F;
        D_e2_7 = 0.0F;
        D_e2_8 = x1*zt2;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R00*c3 - R01*s3;
    const float zt4 = R20*c3 - R21*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R00*zt6 - R20*zt7;
    const float zt9 = R21*zt3*zt5 - R01*zt6;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_yzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 22 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzx_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles1);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__cos_f32(angles0);
    const float zt5 = zt3*zt4;
    const float zt6 = att__sin_f32(angles2);
    const float zt7 = zt4*zt6;
    const float zt8 = att__cos_f32(angles2);
    const float zt9 = zt0*zt8;
    const float zt10 = zt3*zt9 + zt7;
    const float zt11 = zt5*zt6 + zt9;
    const float zt12 = zt0*zt6;
    const float zt13 = zt4*zt8 - zt12*zt3;
    const float zt14 = zt3*zt4*zt8 - zt12;
    J[0] = -zt2;
    J[1] = -zt5;
    J[2] = 0.0F;
    J[3] = zt10;
    J[4] = -zt1*zt4*zt8;
    J[5] = zt11;
    J[6] = zt13;
    J[7] = zt1*zt7;
    J[8] = zt14;
    J[9] = 0.0F;
    J[10] = zt1;
    J[11] = 0.0F;
    J[12] = 0.0F;
    J[13] = -zt3*zt8;
    J[14] = -zt1*zt6;
    J[15] = 0.0F;
    J[16] = zt3*zt6;
    J[17] = -zt1*zt8;
    J[18] = -zt1*zt4;
    J[19] = zt0*zt3;
    J[20] = 0.0F;
    J[21] = zt14;
    J[22] = zt2*zt8;
    J[23] = zt13;
    J[24] = -zt11;
    J[25] = -zt2*zt6;
    J[26] = -zt10;
}

/*
 * Jacobian of euler_yzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yzx_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 3 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzx_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles1;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt5);
    const float zt26 = zt10*zt4;
    const float zt11 = att__sin_f32(zt3);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = -zt13 - zt8;
    const float zt15 = zt7*zt9;
    const float zt16 = zt12*zt2;
    const float zt17 = zt11*zt6;
    const float zt18 = zt17*zt2;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = -zt18 - zt20;
    const float zt22 = zt16 - zt15;
    const float zt23 = zt17*zt9;
    const float zt24 = zt25*zt26 - zt23;
    J[0] = zt14;
    J[1] = -zt15 - zt16;
    J[2] = zt21;
    J[3] = zt22;
    J[4] = zt8 - zt13;
    J[5] = zt24;
    J[6] = zt24;
    J[7] = zt20 - zt18;
    J[8] = zt22;
    J[9] = zt21;
    J[10] = zt19*zt2 + zt23;
    J[11] = zt14;
}

/*
 * Jacobian of quat_to_euler_yzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yzx_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q3;
    const float zt0 = 2.0F*p1;
    const float p2 = q1 + q2;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q3;
    const float zt2 = 2.0F*m1;
    const float m2 = q2 - q1;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = zt1;
    const float D_sPr_2 = zt1;
    const float D_sPr_3 = zt0;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = -zt3;
    const float D_sMr_2 = zt3;
    const float D_sMr_3 = -zt2;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u3;
        const float zt9 = u1 + u2;
        const float zt10 = u0 - u3;
        const float zt11 = u2 - u1;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_3;
    float D_P2_1;
    float D_P2_2;
    float D_M1_0;
    float D_M1_3;
    float D_M2_1;
    float D_M2_2;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_3 = 1.0F;
        D_P2_1 = 1.0F;
        D_P2_2 = 1.0F;
        D_M1_0 = 1.0F;
        D_M1_3 = -1.0F;
        D_M2_1 = -1.0F;
        D_M2_2 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u3;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u1;
        const float zt16 = 2.0F*u2;
        const float zt17 = zt15 + zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 - zt16;
        D_P1_0 = D_u0_0;
        D_P1_3 = D_u3_3;
        D_P2_1 = D_u1_1;
        D_P2_2 = D_u2_2;
        D_M1_0 = D_u0_0;
        D_M1_3 = -D_u3_3;
        D_M2_1 = -D_u1_1;
        D_M2_2 = D_u2_2;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt17;
        D_sP_2 = D_u2_2*zt17;
        D_sP_3 = D_u3_3*zt14;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = D_u1_1*zt19;
        D_sM_2 = -D_u2_2*zt19;
        D_sM_3 = -D_u3_3*zt18;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = -zt38;
        const float zt42 = zt39*zt41;
        const float zt43 = P1*zt42 + P2*zt40;
        const float zt44 = M1*zt42 - M2*zt40;
        const float zt45 = M1*zt40 + M2*zt42;
        const float zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M1_3*zt33 + D_P1_3*zt34;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M2_1*zt46 + D_P2_1*zt45;
        D_r3_2 = D_M2_2*zt46 + D_P2_2*zt45;
        D_r3_3 = D_M1_3*zt43 + D_P1_3*zt44;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_yzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yzx_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R10*R10 + n1*n1);
        const float zt2 = R10*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = -y3*zt0;
        D_r3_5 = -x3*zt0;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 1.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = -1.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = -x1*zt2;
        D_e2_1 = 0.0F;
        D_e2_2 = 0.0F;
        D_e2_3 = zt1;
        D_e2_4 = 0.0F;
        D_e2_5 = 0.0F;
        D_e2_6 = y1_*zt2;
        D_e2_7 = 0.0F;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R01*s3 + R02*c3;
    const float zt4 = R21*s3 + R22*c3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = -zt3*zt5;
    const float zt8 = R02*zt6 + R22*zt7;
    const float zt9 = R01*zt6 + R21*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 + s3*zt6;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_zxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxy_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = att__cos_f32(angles0);
    const float zt15 = zt1*zt5;
    const float zt6 = zt4*zt5;
    const float zt7 = zt2 + zt3*zt6;
    const float zt8 = att__cos_f32(angles1);
    const float zt9 = zt0*zt4;
    const float zt10 = zt2*zt3 + zt6;
    const float zt11 = zt5*zt8;
    const float zt12 = zt0*zt3;
    const float zt13 = zt15*zt3 - zt9;
    const float zt14 = zt15 - zt12*zt4;
    J[0] = -zt7;
    J[1] = -zt8*zt9;
    J[2] = -zt10;
    J[3] = -zt11;
    J[4] = zt12;
    J[5] = 0.0F;
    J[6] = zt13;
    J[7] = zt2*zt8;
    J[8] = zt14;
    J[9] = zt14;
    J[10] = zt6*zt8;
    J[11] = zt13;
    J[12] = -zt0*zt8;
    J[13] = -zt3*zt5;
    J[14] = 0.0F;
    J[15] = zt10;
    J[16] = -zt1*zt11;
    J[17] = zt7;
    J[18] = 0.0F;
    J[19] = zt3*zt4;
    J[20] = -zt1*zt8;
    J[21] = 0.0F;
    J[22] = zt8;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = -zt1*zt3;
    J[26] = -zt4*zt8;
}

/*
 * Jacobian of euler_zxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 3 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxy_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles1;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt5);
    const float zt26 = zt10*zt4;
    const float zt11 = att__sin_f32(zt3);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = -zt13 - zt8;
    const float zt15 = zt7*zt9;
    const float zt16 = zt12*zt2;
    const float zt17 = zt11*zt6;
    const float zt18 = zt17*zt2;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = -zt18 - zt20;
    const float zt22 = zt17*zt9;
    const float zt23 = zt16 - zt15;
    const float zt24 = zt25*zt26 - zt22;
    J[0] = zt14;
    J[1] = -zt15 - zt16;
    J[2] = zt21;
    J[3] = zt21;
    J[4] = zt19*zt2 + zt22;
    J[5] = zt14;
    J[6] = zt23;
    J[7] = zt8 - zt13;
    J[8] = zt24;
    J[9] = zt24;
    J[10] = zt20 - zt18;
    J[11] = zt23;
}

/*
 * Jacobian of quat_to_euler_zxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zxy_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q1;
    const float zt0 = 2.0F*p1;
    const float p2 = q2 + q3;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q1;
    const float zt2 = 2.0F*m1;
    const float m2 = q3 - q2;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = zt0;
    const float D_sPr_2 = zt1;
    const float D_sPr_3 = zt1;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = -zt2;
    const float D_sMr_2 = -zt3;
    const float D_sMr_3 = zt3;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u1;
        const float zt9 = u2 + u3;
        const float zt10 = u0 - u1;
        const float zt11 = u3 - u2;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_1;
    float D_P2_2;
    float D_P2_3;
    float D_M1_0;
    float D_M1_1;
    float D_M2_2;
    float D_M2_3;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_1 = 1.0F;
        D_P2_2 = 1.0F;
        D_P2_3 = 1.0F;
        D_M1_0 = 1.0F;
        D_M1_1 = -1.0F;
        D_M2_2 = -1.0F;
        D_M2_3 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u1;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u2;
        const float zt16 = 2.0F*u3;
        const float zt17 = zt15 + zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 - zt16;
        D_P1_0 = D_u0_0;
        D_P1_1 = D_u1_1;
        D_P2_2 = D_u2_2;
        D_P2_3 = D_u3_3;
        D_M1_0 = D_u0_0;
        D_M1_1 = -D_u1_1;
        D_M2_2 = -D_u2_2;
        D_M2_3 = D_u3_3;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt14;
        D_sP_2 = D_u2_2*zt17;
        D_sP_3 = D_u3_3*zt17;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = -D_u1_1*zt18;
        D_sM_2 = D_u2_2*zt19;
        D_sM_3 = -D_u3_3*zt19;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = -zt38;
        const float zt42 = zt39*zt41;
        const float zt43 = P1*zt42 + P2*zt40;
        const float zt44 = M1*zt42 - M2*zt40;
        const float zt45 = M1*zt40 + M2*zt42;
        const float zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M1_1*zt33 + D_P1_1*zt34;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M1_1*zt43 + D_P1_1*zt44;
        D_r3_2 = D_M2_2*zt46 + D_P2_2*zt45;
        D_r3_3 = D_M2_3*zt46 + D_P2_3*zt45;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_zxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zxy_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R21*R21 + n1*n1);
        const float zt2 = R21*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = -x3*zt0;
        D_r3_7 = 0.0F;
        D_r3_8 = -y3*zt0;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 1.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = -1.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = y1_*zt2;
        D_e2_2 = 0.0F;
        D_e2_3 = 0.0F;
        D_e2_4 = -x1*zt2;
        D_e2_5 = 0.0F;
        D_e2_6 = 0.0F;
        D_e2_7 = zt1;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R00*c3 + R02*s3;
    const float zt4 = R10*c3 + R12*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = -zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R00*zt6 + R10*zt7;
    const float zt9 = R02*zt6 + R12*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 + s3*zt7;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_zyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyx_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles1);
    const float zt2 = zt0*zt1;
    const float zt3 = att__sin_f32(angles1);
    const float zt4 = att__cos_f32(angles0);
    const float zt5 = zt3*zt4;
    const float zt6 = att__cos_f32(angles2);
    const float zt7 = zt4*zt6;
    const float zt8 = att__sin_f32(angles2);
    const float zt15 = zt4*zt8;
    const float zt9 = zt0*zt8;
    const float zt10 = -zt3*zt9 - zt7;
    const float zt11 = zt5*zt6 + zt9;
    const float zt12 = zt0*zt6;
    const float zt13 = zt12*zt3 - zt15;
    const float zt14 = zt12 - zt5*zt8;
    J[0] = -zt2;
    J[1] = -zt5;
    J[2] = 0.0F;
    J[3] = zt10;
    J[4] = zt1*zt15;
    J[5] = zt11;
    J[6] = -zt13;
    J[7] = zt1*zt7;
    J[8] = zt14;
    J[9] = zt1*zt4;
    J[10] = -zt0*zt3;
    J[11] = 0.0F;
    J[12] = -zt14;
    J[13] = zt2*zt8;
    J[14] = zt13;
    J[15] = zt11;
    J[16] = zt2*zt6;
    J[17] = zt10;
    J[18] = 0.0F;
    J[19] = -zt1;
    J[20] = 0.0F;
    J[21] = 0.0F;
    J[22] = -zt3*zt8;
    J[23] = zt1*zt6;
    J[24] = 0.0F;
    J[25] = -zt3*zt6;
    J[26] = -zt1*zt8;
}

/*
 * Jacobian of euler_zyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyx_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyx_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = zt1*zt3;
    const float zt5 = 0.5F*angles2;
    const float zt6 = att__cos_f32(zt5);
    const float zt25 = 0.5F*zt6;
    const float zt7 = zt25;
    const float zt8 = zt4*zt7;
    const float zt9 = 0.5F*att__sin_f32(zt5);
    const float zt10 = att__cos_f32(zt2);
    const float zt26 = zt1*zt10;
    const float zt11 = att__sin_f32(zt0);
    const float zt12 = zt10*zt11;
    const float zt13 = zt12*zt9;
    const float zt14 = zt8 - zt13;
    const float zt15 = zt4*zt9;
    const float zt16 = zt12*zt7;
    const float zt17 = zt11*zt3;
    const float zt18 = zt17*zt7;
    const float zt19 = zt26;
    const float zt20 = zt19*zt9;
    const float zt21 = zt18 - zt20;
    const float zt22 = -zt15 - zt16;
    const float zt23 = zt17*zt9;
    const float zt24 = zt19*zt7 + zt23;
    J[0] = -zt14;
    J[1] = zt15 - zt16;
    J[2] = zt21;
    J[3] = zt22;
    J[4] = -zt13 - zt8;
    J[5] = zt24;
    J[6] = -zt21;
    J[7] = zt25*zt26 - zt23;
    J[8] = zt14;
    J[9] = zt24;
    J[10] = -zt18 - zt20;
    J[11] = zt22;
}

/*
 * Jacobian of quat_to_euler_zyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zyx_jacobian_f32(const float q[4], float J[12])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float p1 = q0 + q2;
    const float zt0 = 2.0F*p1;
    const float p2 = q3 - q1;
    const float zt1 = 2.0F*p2;
    const float m1 = q0 - q2;
    const float zt2 = 2.0F*m1;
    const float m2 = q1 + q3;
    const float zt3 = 2.0F*m2;
    const float sPr = p1*p1 + p2*p2;
    const float sMr = m1*m1 + m2*m2;
    const float D_sPr_0 = zt0;
    const float D_sPr_1 = -zt1;
    const float D_sPr_2 = zt0;
    const float D_sPr_3 = zt1;
    const float D_sMr_0 = zt2;
    const float D_sMr_1 = zt3;
    const float D_sMr_2 = -zt2;
    const float D_sMr_3 = zt3;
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
        const float zt4 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt5 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt6 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt7 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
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
        const float zt8 = u0 + u2;
        const float zt9 = u3 - u1;
        const float zt10 = u0 - u2;
        const float zt11 = u1 + u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    float D_P1_0;
    float D_P1_2;
    float D_P2_1;
    float D_P2_3;
    float D_M1_0;
    float D_M1_2;
    float D_M2_1;
    float D_M2_3;
    float D_sP_0;
    float D_sP_1;
    float D_sP_2;
    float D_sP_3;
    float D_sM_0;
    float D_sM_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P1_2 = 1.0F;
        D_P2_1 = -1.0F;
        D_P2_3 = 1.0F;
        D_M1_0 = 1.0F;
        D_M1_2 = -1.0F;
        D_M2_1 = 1.0F;
        D_M2_3 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const float zt12 = 2.0F*u0;
        const float zt13 = 2.0F*u2;
        const float zt14 = zt12 + zt13;
        const float zt15 = 2.0F*u1;
        const float zt16 = 2.0F*u3;
        const float zt17 = zt15 - zt16;
        const float zt18 = zt12 - zt13;
        const float zt19 = zt15 + zt16;
        D_P1_0 = D_u0_0;
        D_P1_2 = D_u2_2;
        D_P2_1 = -D_u1_1;
        D_P2_3 = D_u3_3;
        D_M1_0 = D_u0_0;
        D_M1_2 = -D_u2_2;
        D_M2_1 = D_u1_1;
        D_M2_3 = D_u3_3;
        D_sP_0 = D_u0_0*zt14;
        D_sP_1 = D_u1_1*zt17;
        D_sP_2 = D_u2_2*zt14;
        D_sP_3 = -D_u3_3*zt17;
        D_sM_0 = D_u0_0*zt18;
        D_sM_1 = D_u1_1*zt19;
        D_sM_2 = -D_u2_2*zt18;
        D_sM_3 = D_u3_3*zt19;
    }
    const float nP = sqrtf(sP);
    const float zt20 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt21 = 0.5F*nM/sM;
    const float zt22 = 1.0F/(nM*nM + nP*nP);
    const float zt23 = 2.0F*nP*zt22;
    const float D_nP_0 = D_sP_0*zt20;
    const float D_nP_1 = D_sP_1*zt20;
    const float D_nP_2 = D_sP_2*zt20;
    const float D_nP_3 = D_sP_3*zt20;
    const float D_nM_0 = D_sM_0*zt21;
    const float D_nM_1 = D_sM_1*zt21;
    const float D_nM_2 = D_sM_2*zt21;
    const float D_nM_3 = D_sM_3*zt21;
    const float D_e2_0 = 2.0F*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const float D_e2_1 = 2.0F*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const float D_e2_2 = 2.0F*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const float D_e2_3 = 2.0F*D_nP_3*nM*zt22 - D_nM_3*zt23;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt24 = M1*P2;
        const float zt25 = M2*P1;
        const float zt26 = zt24 + zt25;
        const float zt27 = M1*P1;
        const float zt28 = M2*P2;
        const float zt29 = zt27 - zt28;
        const float zt30 = 1.0F/(zt26*zt26 + zt29*zt29);
        const float zt31 = zt29*zt30;
        const float zt32 = -zt26*zt30;
        const float zt33 = P1*zt32 + P2*zt31;
        const float zt34 = M1*zt32 + M2*zt31;
        const float zt35 = P1*zt31 - P2*zt32;
        const float zt36 = M1*zt31 - M2*zt32;
        const float zt37 = zt27 + zt28;
        const float zt38 = zt24 - zt25;
        const float zt39 = 1.0F/(zt37*zt37 + zt38*zt38);
        const float zt40 = zt37*zt39;
        const float zt41 = zt38*zt39;
        const float zt42 = M1*zt41 + M2*zt40;
        const float zt43 = P1*zt41 - P2*zt40;
        const float zt44 = P1*zt40 + P2*zt41;
        const float zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M1_2*zt33 + D_P1_2*zt34;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M2_1*zt44 + D_P2_1*zt45;
        D_r3_2 = D_M1_2*zt43 + D_P1_2*zt42;
        D_r3_3 = D_M2_3*zt44 + D_P2_3*zt45;
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_zyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zyx_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R20*R20 + n1*n1);
        const float zt2 = R20*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = x3*zt0;
        D_r3_8 = -y3*zt0;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 1.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 1.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = x1*zt2;
        D_e2_1 = 0.0F;
        D_e2_2 = 0.0F;
        D_e2_3 = y1_*zt2;
        D_e2_4 = 0.0F;
        D_e2_5 = 0.0F;
        D_e2_6 = -zt1;
        D_e2_7 = 0.0F;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R01*c3 - R02*s3;
    const float zt4 = R11*c3 - R12*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = R11*zt3*zt5 - R01*zt6;
    const float zt8 = zt3*zt5;
    const float zt9 = R02*zt6 - R12*zt8;
    const float D_r1_0 = D_c3_0*zt7 + D_s3_0*zt9;
    const float D_r1_1 = D_c3_1*zt7 + D_s3_1*zt9 - c3*zt6;
    const float D_r1_2 = D_c3_2*zt7 + D_s3_2*zt9 + s3*zt6;
    const float D_r1_3 = D_c3_3*zt7 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt7 + D_s3_4*zt9 + c3*zt8;
    const float D_r1_5 = D_c3_5*zt7 + D_s3_5*zt9 - s3*zt8;
    const float D_r1_6 = D_c3_6*zt7 + D_s3_6*zt9;
    const float D_r1_7 = D_c3_7*zt7 + D_s3_7*zt9;
    const float D_r1_8 = D_c3_8*zt7 + D_s3_8*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_xyx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xyx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyx_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__sin_f32(angles2);
    const float zt2 = att__cos_f32(angles1);
    const float zt3 = zt1*zt2;
    const float zt4 = att__cos_f32(angles2);
    const float zt5 = zt0*zt4;
    const float zt6 = zt2*zt4;
    const float zt7 = zt0*zt1;
    const float zt8 = att__cos_f32(angles0);
    const float zt9 = att__sin_f32(angles0);
    const float zt10 = -zt3*zt8 - zt4*zt9;
    const float zt11 = -zt1*zt8 - zt6*zt9;
    const float zt12 = zt1*zt9 - zt6*zt8;
    const float zt13 = zt3*zt9 - zt4*zt8;
    J[0] = 0.0F;
    J[1] = -zt0;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = zt3;
    J[5] = zt5;
    J[6] = 0.0F;
    J[7] = zt6;
    J[8] = -zt7;
    J[9] = zt0*zt8;
    J[10] = zt2*zt9;
    J[11] = 0.0F;
    J[12] = zt10;
    J[13] = zt7*zt9;
    J[14] = zt11;
    J[15] = zt12;
    J[16] = zt5*zt9;
    J[17] = zt13;
    J[18] = zt0*zt9;
    J[19] = -zt2*zt8;
    J[20] = 0.0F;
    J[21] = -zt13;
    J[22] = -zt7*zt8;
    J[23] = -zt12;
    J[24] = zt11;
    J[25] = -zt5*zt8;
    J[26] = zt10;
}

/*
 * Jacobian of euler_xyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xyx_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 19 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyx_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = att__cos_f32(zt4);
    const float zt25 = 0.5F*zt5;
    const float zt6 = zt25;
    const float zt7 = zt3*zt6;
    const float zt8 = zt1*zt7;
    const float zt9 = att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt2);
    const float zt11 = zt10*zt6;
    const float zt12 = zt11*zt9;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt4);
    const float zt15 = zt14*zt9;
    const float zt16 = zt15*zt3;
    const float zt17 = zt1*zt14;
    const float zt18 = zt10*zt17;
    const float zt19 = zt7*zt9;
    const float zt20 = zt1*zt10*zt25 - zt19;
    const float zt21 = zt17*zt3;
    const float zt22 = zt10*zt15;
    const float zt23 = zt21 - zt22;
    const float zt24 = zt16 + zt18;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = zt20;
    J[4] = -zt21 - zt22;
    J[5] = zt20;
    J[6] = -zt23;
    J[7] = zt1*zt11 + zt19;
    J[8] = zt23;
    J[9] = zt24;
    J[10] = zt8 - zt12;
    J[11] = -zt24;
}

/*
 * Jacobian of quat_to_euler_xyx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xyx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 89 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xyx_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_1 = 2.0F*p2;
    const float D_sMr_2 = 2.0F*m1;
    const float D_sMr_3 = 2.0F*m2;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_1;
    float D_M1_2;
    float D_M2_3;
    float D_sP_0;
    float D_sP_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_1 = 1.0F;
        D_M1_2 = 1.0F;
        D_M2_3 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_1 = D_u1_1;
        D_M1_2 = D_u2_2;
        D_M2_3 = D_u3_3;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_1 = 2.0F*D_u1_1*u1;
        D_sM_2 = 2.0F*D_u2_2*u2;
        D_sM_3 = 2.0F*D_u3_3*u3;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_1 = D_sP_1*zt4;
    const float D_nM_2 = D_sM_2*zt5;
    const float D_nM_3 = D_sM_3*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = -D_nP_1*zt7;
    const float D_e2_2 = D_nM_2*zt8;
    const float D_e2_3 = D_nM_3*zt8;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P1;
        const float zt10 = M2*P2;
        const float zt11 = zt9 - zt10;
        const float zt12 = M1*P2;
        const float zt13 = M2*P1;
        const float zt14 = zt12 + zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = M2*zt15;
        const float zt17 = -zt14;
        const float zt18 = M1*zt15;
        const float zt19 = P2*zt15;
        const float zt20 = P1*zt15;
        const float zt21 = zt12 - zt13;
        const float zt22 = -zt21;
        const float zt23 = zt10 + zt9;
        const float zt24 = 1.0F/(zt21*zt21 + zt23*zt23);
        const float zt25 = M1*zt24;
        const float zt26 = M2*zt24;
        const float zt27 = zt23*zt24;
        D_r1_0 = D_P1_0*(zt11*zt16 + zt17*zt18);
        D_r1_1 = D_P2_1*(zt11*zt18 - zt16*zt17);
        D_r1_2 = D_M1_2*(zt11*zt19 + zt17*zt20);
        D_r1_3 = D_M2_3*(zt11*zt20 - zt17*zt19);
        D_r3_0 = D_P1_0*(zt22*zt25 - zt23*zt26);
        D_r3_1 = D_P2_1*(zt22*zt26 + zt23*zt25);
        D_r3_2 = D_M1_2*(P1*zt22*zt24 + P2*zt27);
        D_r3_3 = D_M2_3*(P2*zt22*zt24 - P1*zt27);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_xyx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xyx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xyx_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R00*R00 + n1*n1);
        const float zt2 = R00*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = x3*zt0;
        D_r3_2 = -y3*zt0;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 1.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 1.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = -zt1;
        D_e2_1 = 0.0F;
        D_e2_2 = 0.0F;
        D_e2_3 = y1_*zt2;
        D_e2_4 = 0.0F;
        D_e2_5 = 0.0F;
        D_e2_6 = -x1*zt2;
        D_e2_7 = 0.0F;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R11*c3 - R12*s3;
    const float zt4 = R21*c3 - R22*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = -zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R11*zt6 + R21*zt7;
    const float zt9 = -R12*zt6 - R22*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt6;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 - s3*zt6;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt7;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_xzx_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xzx_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzx_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = zt1*zt2;
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = zt0*zt4;
    const float zt6 = zt1*zt4;
    const float zt7 = zt0*zt2;
    const float zt8 = att__sin_f32(angles0);
    const float zt9 = att__cos_f32(angles0);
    const float zt10 = -zt3*zt8 - zt4*zt9;
    const float zt11 = -zt2*zt8 - zt6*zt9;
    const float zt12 = zt6*zt8 - zt2*zt9;
    const float zt13 = zt4*zt8 - zt3*zt9;
    J[0] = 0.0F;
    J[1] = -zt0;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = -zt3;
    J[5] = zt5;
    J[6] = 0.0F;
    J[7] = zt6;
    J[8] = zt7;
    J[9] = -zt0*zt8;
    J[10] = zt1*zt9;
    J[11] = 0.0F;
    J[12] = zt10;
    J[13] = -zt7*zt9;
    J[14] = zt11;
    J[15] = zt12;
    J[16] = zt5*zt9;
    J[17] = zt13;
    J[18] = zt0*zt9;
    J[19] = zt1*zt8;
    J[20] = 0.0F;
    J[21] = -zt13;
    J[22] = -zt7*zt8;
    J[23] = -zt12;
    J[24] = zt11;
    J[25] = zt5*zt8;
    J[26] = zt10;
}

/*
 * Jacobian of euler_xzx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xzx_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 19 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xzx_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = att__cos_f32(zt4);
    const float zt25 = 0.5F*zt5;
    const float zt6 = zt25;
    const float zt7 = zt3*zt6;
    const float zt8 = zt1*zt7;
    const float zt9 = att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt2);
    const float zt11 = zt10*zt6;
    const float zt12 = zt11*zt9;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt4);
    const float zt15 = zt14*zt9;
    const float zt16 = zt15*zt3;
    const float zt17 = zt1*zt14;
    const float zt18 = zt10*zt17;
    const float zt19 = zt7*zt9;
    const float zt20 = zt1*zt10*zt25 - zt19;
    const float zt21 = zt17*zt3;
    const float zt22 = zt10*zt15;
    const float zt23 = zt16 + zt18;
    const float zt24 = zt21 - zt22;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = zt20;
    J[4] = -zt21 - zt22;
    J[5] = zt20;
    J[6] = -zt23;
    J[7] = zt12 - zt8;
    J[8] = zt23;
    J[9] = -zt24;
    J[10] = zt1*zt11 + zt19;
    J[11] = zt24;
}

/*
 * Jacobian of quat_to_euler_xzx with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_xzx's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 89 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_xzx_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_1 = 2.0F*p2;
    const float D_sMr_2 = -2.0F*m2;
    const float D_sMr_3 = 2.0F*m1;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_1;
    float D_M1_3;
    float D_M2_2;
    float D_sP_0;
    float D_sP_1;
    float D_sM_2;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_1 = 1.0F;
        D_M1_3 = 1.0F;
        D_M2_2 = -1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_1 = D_u1_1;
        D_M1_3 = D_u3_3;
        D_M2_2 = -D_u2_2;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_1 = 2.0F*D_u1_1*u1;
        D_sM_2 = 2.0F*D_u2_2*u2;
        D_sM_3 = 2.0F*D_u3_3*u3;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_1 = D_sP_1*zt4;
    const float D_nM_2 = D_sM_2*zt5;
    const float D_nM_3 = D_sM_3*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = -D_nP_1*zt7;
    const float D_e2_2 = D_nM_2*zt8;
    const float D_e2_3 = D_nM_3*zt8;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P1;
        const float zt10 = M2*P2;
        const float zt11 = zt9 - zt10;
        const float zt12 = M1*P2;
        const float zt13 = M2*P1;
        const float zt14 = zt12 + zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = M2*zt15;
        const float zt17 = -zt14;
        const float zt18 = M1*zt15;
        const float zt19 = P1*zt15;
        const float zt20 = P2*zt15;
        const float zt21 = zt12 - zt13;
        const float zt22 = -zt21;
        const float zt23 = zt10 + zt9;
        const float zt24 = 1.0F/(zt21*zt21 + zt23*zt23);
        const float zt25 = M1*zt24;
        const float zt26 = M2*zt24;
        const float zt27 = zt23*zt24;
        D_r1_0 = D_P1_0*(zt11*zt16 + zt17*zt18);
        D_r1_1 = D_P2_1*(zt11*zt18 - zt16*zt17);
        D_r1_2 = D_M2_2*(zt11*zt19 - zt17*zt20);
        D_r1_3 = D_M1_3*(zt11*zt20 + zt17*zt19);
        D_r3_0 = D_P1_0*(zt22*zt25 - zt23*zt26);
        D_r3_1 = D_P2_1*(zt22*zt26 + zt23*zt25);
        D_r3_2 = D_M2_2*(P2*zt22*zt24 - P1*zt27);
        D_r3_3 = D_M1_3*(P1*zt22*zt24 + P2*zt27);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_xzx with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_xzx's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_xzx_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R00*R00 + n1*n1);
        const float zt2 = R00*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = y3*zt0;
        D_r3_2 = x3*zt0;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = -1.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 1.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = -zt1;
        D_e2_1 = 0.0F;
        D_e2_2 = 0.0F;
        D_e2_3 = x1*zt2;
        D_e2_4 = 0.0F;
        D_e2_5 = 0.0F;
        D_e2_6 = y1_*zt2;
        D_e2_7 = 0.0F;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R21*s3 + R22*c3;
    const float zt4 = R11*s3 + R12*c3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = R22*zt4*zt5 - R12*zt6;
    const float zt8 = R21*zt4*zt5 - R11*zt6;
    const float zt9 = zt4*zt5;
    const float D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8;
    const float D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8;
    const float D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8;
    const float D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8;
    const float D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 - s3*zt6;
    const float D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8 - c3*zt6;
    const float D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8;
    const float D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8 + s3*zt9;
    const float D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8 + c3*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_yxy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yxy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxy_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles1);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = att__cos_f32(angles0);
    const float zt15 = zt1*zt5;
    const float zt6 = zt4*zt5;
    const float zt7 = -zt2 - zt3*zt6;
    const float zt8 = att__sin_f32(angles1);
    const float zt9 = zt0*zt4;
    const float zt10 = -zt2*zt3 - zt6;
    const float zt11 = zt5*zt8;
    const float zt12 = zt0*zt3;
    const float zt13 = zt9 - zt15*zt3;
    const float zt14 = zt12*zt4 - zt15;
    J[0] = zt7;
    J[1] = zt8*zt9;
    J[2] = zt10;
    J[3] = zt11;
    J[4] = zt12;
    J[5] = 0.0F;
    J[6] = -zt13;
    J[7] = -zt2*zt8;
    J[8] = -zt14;
    J[9] = 0.0F;
    J[10] = zt3*zt4;
    J[11] = zt1*zt8;
    J[12] = 0.0F;
    J[13] = -zt8;
    J[14] = 0.0F;
    J[15] = 0.0F;
    J[16] = -zt1*zt3;
    J[17] = zt4*zt8;
    J[18] = zt14;
    J[19] = zt6*zt8;
    J[20] = zt13;
    J[21] = -zt0*zt8;
    J[22] = zt3*zt5;
    J[23] = 0.0F;
    J[24] = zt10;
    J[25] = -zt1*zt11;
    J[26] = zt7;
}

/*
 * Jacobian of euler_yxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yxy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxy_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles2;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = att__cos_f32(zt5);
    const float zt26 = zt4*zt9;
    const float zt10 = att__sin_f32(zt3);
    const float zt11 = zt10*zt9;
    const float zt12 = zt11*zt2;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt0);
    const float zt15 = zt10*zt6;
    const float zt16 = zt14*zt15;
    const float zt17 = zt26;
    const float zt18 = zt14*zt17;
    const float zt19 = zt14*zt7;
    const float zt20 = zt11*zt14;
    const float zt21 = zt19 - zt20;
    const float zt22 = zt15*zt2;
    const float zt23 = zt25*zt26 - zt22;
    const float zt24 = zt16 + zt18;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = -zt21;
    J[4] = zt17*zt2 + zt22;
    J[5] = zt21;
    J[6] = zt23;
    J[7] = -zt19 - zt20;
    J[8] = zt23;
    J[9] = -zt24;
    J[10] = zt12 - zt8;
    J[11] = zt24;
}

/*
 * Jacobian of quat_to_euler_yxy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yxy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yxy_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_2 = 2.0F*p2;
    const float D_sMr_1 = 2.0F*m1;
    const float D_sMr_3 = -2.0F*m2;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_2;
    float D_M1_1;
    float D_M2_3;
    float D_sP_0;
    float D_sP_2;
    float D_sM_1;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_2 = 1.0F;
        D_M1_1 = 1.0F;
        D_M2_3 = -1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_2 = D_sPr_2;
        D_sM_1 = D_sMr_1;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_2 = D_u2_2;
        D_M1_1 = D_u1_1;
        D_M2_3 = -D_u3_3;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_2 = 2.0F*D_u2_2*u2;
        D_sM_1 = 2.0F*D_u1_1*u1;
        D_sM_3 = 2.0F*D_u3_3*u3;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_2 = D_sP_2*zt4;
    const float D_nM_1 = D_sM_1*zt5;
    const float D_nM_3 = D_sM_3*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = D_nM_1*zt8;
    const float D_e2_2 = -D_nP_2*zt7;
    const float D_e2_3 = D_nM_3*zt8;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P2;
        const float zt10 = M2*P1;
        const float zt11 = zt10 + zt9;
        const float zt12 = M1*P1;
        const float zt13 = M2*P2;
        const float zt14 = zt12 - zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = zt14*zt15;
        const float zt17 = -zt11*zt15;
        const float zt18 = zt12 + zt13;
        const float zt19 = zt9 - zt10;
        const float zt20 = 1.0F/(zt18*zt18 + zt19*zt19);
        const float zt21 = -zt19;
        const float zt22 = zt20*zt21;
        const float zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M1_1*(P1*zt17 + P2*zt16);
        D_r1_2 = D_P2_2*(M1*zt16 - M2*zt17);
        D_r1_3 = D_M2_3*(P1*zt16 - P2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M1_1*(P1*zt22 + P2*zt23);
        D_r3_2 = D_P2_2*(M1*zt23 + M2*zt22);
        D_r3_3 = D_M2_3*(P2*zt20*zt21 - P1*zt23);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_yxy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yxy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yxy_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R11*R11 + n1*n1);
        const float zt2 = R11*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = x3*zt0;
        D_r3_4 = 0.0F;
        D_r3_5 = y3*zt0;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = -1.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 1.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = y1_*zt2;
        D_e2_2 = 0.0F;
        D_e2_3 = 0.0F;
        D_e2_4 = -zt1;
        D_e2_5 = 0.0F;
        D_e2_6 = 0.0F;
        D_e2_7 = x1*zt2;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R00*c3 + R02*s3;
    const float zt4 = R20*c3 + R22*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R00*zt6 - R20*zt7;
    const float zt9 = R02*zt6 - R22*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_yzy_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yzy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzy_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles2);
    const float zt1 = att__cos_f32(angles0);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles1);
    const float zt4 = att__sin_f32(angles0);
    const float zt5 = att__cos_f32(angles2);
    const float zt14 = zt1*zt5;
    const float zt6 = zt4*zt5;
    const float zt7 = -zt2 - zt3*zt6;
    const float zt8 = att__sin_f32(angles1);
    const float zt9 = -zt2*zt3 - zt6;
    const float zt10 = zt4*zt8;
    const float zt11 = zt0*zt4;
    const float zt12 = zt11*zt3 - zt14;
    const float zt13 = zt11 - zt14*zt3;
    J[0] = zt7;
    J[1] = -zt14*zt8;
    J[2] = zt9;
    J[3] = zt10;
    J[4] = -zt1*zt3;
    J[5] = 0.0F;
    J[6] = -zt12;
    J[7] = -zt2*zt8;
    J[8] = -zt13;
    J[9] = 0.0F;
    J[10] = zt3*zt5;
    J[11] = -zt0*zt8;
    J[12] = 0.0F;
    J[13] = -zt8;
    J[14] = 0.0F;
    J[15] = 0.0F;
    J[16] = zt0*zt3;
    J[17] = zt5*zt8;
    J[18] = zt13;
    J[19] = zt6*zt8;
    J[20] = zt12;
    J[21] = zt1*zt8;
    J[22] = zt3*zt4;
    J[23] = 0.0F;
    J[24] = zt9;
    J[25] = zt0*zt10;
    J[26] = zt7;
}

/*
 * Jacobian of euler_yzy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yzy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 19 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yzy_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles2;
    const float zt1 = att__cos_f32(zt0);
    const float zt2 = 0.5F*angles0;
    const float zt3 = att__sin_f32(zt2);
    const float zt4 = 0.5F*angles1;
    const float zt5 = att__cos_f32(zt4);
    const float zt25 = 0.5F*zt5;
    const float zt6 = zt25;
    const float zt7 = zt3*zt6;
    const float zt8 = zt1*zt7;
    const float zt9 = att__sin_f32(zt0);
    const float zt10 = att__cos_f32(zt2);
    const float zt11 = zt10*zt6;
    const float zt12 = zt11*zt9;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt4);
    const float zt15 = zt14*zt9;
    const float zt16 = zt15*zt3;
    const float zt17 = zt1*zt14;
    const float zt18 = zt10*zt17;
    const float zt19 = zt16 + zt18;
    const float zt20 = zt7*zt9;
    const float zt21 = zt1*zt10*zt25 - zt20;
    const float zt22 = zt17*zt3;
    const float zt23 = zt10*zt15;
    const float zt24 = zt22 - zt23;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = zt19;
    J[4] = zt8 - zt12;
    J[5] = -zt19;
    J[6] = zt21;
    J[7] = -zt22 - zt23;
    J[8] = zt21;
    J[9] = -zt24;
    J[10] = zt1*zt11 + zt20;
    J[11] = zt24;
}

/*
 * Jacobian of quat_to_euler_yzy with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_yzy's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_yzy_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_2 = 2.0F*p2;
    const float D_sMr_1 = 2.0F*m2;
    const float D_sMr_3 = 2.0F*m1;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_2;
    float D_M1_3;
    float D_M2_1;
    float D_sP_0;
    float D_sP_2;
    float D_sM_1;
    float D_sM_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_2 = 1.0F;
        D_M1_3 = 1.0F;
        D_M2_1 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_2 = D_sPr_2;
        D_sM_1 = D_sMr_1;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_2 = D_u2_2;
        D_M1_3 = D_u3_3;
        D_M2_1 = D_u1_1;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_2 = 2.0F*D_u2_2*u2;
        D_sM_1 = 2.0F*D_u1_1*u1;
        D_sM_3 = 2.0F*D_u3_3*u3;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_2 = D_sP_2*zt4;
    const float D_nM_1 = D_sM_1*zt5;
    const float D_nM_3 = D_sM_3*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = D_nM_1*zt8;
    const float D_e2_2 = -D_nP_2*zt7;
    const float D_e2_3 = D_nM_3*zt8;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P2;
        const float zt10 = M2*P1;
        const float zt11 = zt10 + zt9;
        const float zt12 = M1*P1;
        const float zt13 = M2*P2;
        const float zt14 = zt12 - zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = zt14*zt15;
        const float zt17 = -zt11*zt15;
        const float zt18 = zt12 + zt13;
        const float zt19 = zt9 - zt10;
        const float zt20 = 1.0F/(zt18*zt18 + zt19*zt19);
        const float zt21 = -zt19;
        const float zt22 = zt20*zt21;
        const float zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M2_1*(P1*zt16 - P2*zt17);
        D_r1_2 = D_P2_2*(M1*zt16 - M2*zt17);
        D_r1_3 = D_M1_3*(P1*zt17 + P2*zt16);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M2_1*(P2*zt20*zt21 - P1*zt23);
        D_r3_2 = D_P2_2*(M1*zt23 + M2*zt22);
        D_r3_3 = D_M1_3*(P1*zt22 + P2*zt23);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_yzy with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_yzy's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 5 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_yzy_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R11*R11 + n1*n1);
        const float zt2 = R11*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = -y3*zt0;
        D_r3_4 = 0.0F;
        D_r3_5 = x3*zt0;
        D_r3_6 = 0.0F;
        D_r3_7 = 0.0F;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 1.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 1.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = -x1*zt2;
        D_e2_2 = 0.0F;
        D_e2_3 = 0.0F;
        D_e2_4 = -zt1;
        D_e2_5 = 0.0F;
        D_e2_6 = 0.0F;
        D_e2_7 = y1_*zt2;
        D_e2_8 = 0.0F;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R00*s3 - R02*c3;
    const float zt4 = R22*c3 - R20*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R02*zt6 + R22*zt7;
    const float zt9 = -R00*zt6 - R20*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 - s3*zt6;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - s3*zt7;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_zxz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxz_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles0);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles1);
    const float zt4 = att__sin_f32(angles2);
    const float zt5 = att__cos_f32(angles0);
    const float zt6 = zt4*zt5;
    const float zt7 = -zt2 - zt3*zt6;
    const float zt8 = att__sin_f32(angles1);
    const float zt9 = zt0*zt4;
    const float zt10 = -zt2*zt3 - zt6;
    const float zt11 = zt1*zt5;
    const float zt12 = zt9 - zt11*zt3;
    const float zt13 = zt3*zt9 - zt11;
    J[0] = zt7;
    J[1] = zt8*zt9;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt8;
    J[5] = zt13;
    J[6] = zt5*zt8;
    J[7] = zt0*zt3;
    J[8] = 0.0F;
    J[9] = -zt13;
    J[10] = -zt6*zt8;
    J[11] = -zt12;
    J[12] = zt10;
    J[13] = -zt11*zt8;
    J[14] = zt7;
    J[15] = zt0*zt8;
    J[16] = -zt3*zt5;
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = zt3*zt4;
    J[20] = zt1*zt8;
    J[21] = 0.0F;
    J[22] = zt1*zt3;
    J[23] = -zt4*zt8;
    J[24] = 0.0F;
    J[25] = -zt8;
    J[26] = 0.0F;
}

/*
 * Jacobian of euler_zxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxz_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles2;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = att__cos_f32(zt5);
    const float zt26 = zt4*zt9;
    const float zt10 = att__sin_f32(zt3);
    const float zt11 = zt10*zt9;
    const float zt12 = zt11*zt2;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt0);
    const float zt15 = zt10*zt6;
    const float zt16 = zt14*zt15;
    const float zt17 = zt26;
    const float zt18 = zt14*zt17;
    const float zt19 = zt14*zt7;
    const float zt20 = zt11*zt14;
    const float zt21 = zt19 - zt20;
    const float zt22 = zt15*zt2;
    const float zt23 = zt16 + zt18;
    const float zt24 = zt25*zt26 - zt22;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = -zt21;
    J[4] = zt17*zt2 + zt22;
    J[5] = zt21;
    J[6] = zt23;
    J[7] = zt8 - zt12;
    J[8] = -zt23;
    J[9] = zt24;
    J[10] = -zt19 - zt20;
    J[11] = zt24;
}

/*
 * Jacobian of quat_to_euler_zxz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zxz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 85 mul, 38 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zxz_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_3 = 2.0F*p2;
    const float D_sMr_1 = 2.0F*m1;
    const float D_sMr_2 = 2.0F*m2;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_3;
    float D_M1_1;
    float D_M2_2;
    float D_sP_0;
    float D_sP_3;
    float D_sM_1;
    float D_sM_2;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_3 = 1.0F;
        D_M1_1 = 1.0F;
        D_M2_2 = 1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_3 = D_sPr_3;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_3 = D_u3_3;
        D_M1_1 = D_u1_1;
        D_M2_2 = D_u2_2;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_3 = 2.0F*D_u3_3*u3;
        D_sM_1 = 2.0F*D_u1_1*u1;
        D_sM_2 = 2.0F*D_u2_2*u2;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_3 = D_sP_3*zt4;
    const float D_nM_1 = D_sM_1*zt5;
    const float D_nM_2 = D_sM_2*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = D_nM_1*zt8;
    const float D_e2_2 = D_nM_2*zt8;
    const float D_e2_3 = -D_nP_3*zt7;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P2;
        const float zt10 = M2*P1;
        const float zt11 = zt10 + zt9;
        const float zt12 = M1*P1;
        const float zt13 = M2*P2;
        const float zt14 = zt12 - zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = zt14*zt15;
        const float zt17 = -zt11*zt15;
        const float zt18 = zt12 + zt13;
        const float zt19 = zt9 - zt10;
        const float zt20 = 1.0F/(zt18*zt18 + zt19*zt19);
        const float zt21 = -zt19;
        const float zt22 = zt20*zt21;
        const float zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M1_1*(P1*zt17 + P2*zt16);
        D_r1_2 = D_M2_2*(P1*zt16 - P2*zt17);
        D_r1_3 = D_P2_3*(M1*zt16 - M2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M1_1*(P1*zt22 + P2*zt23);
        D_r3_2 = D_M2_2*(P2*zt20*zt21 - P1*zt23);
        D_r3_3 = D_P2_3*(M1*zt23 + M2*zt22);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_zxz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zxz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zxz_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R22*R22 + n1*n1);
        const float zt2 = R22*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = x3*zt0;
        D_r3_7 = -y3*zt0;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = 0.0F;
        D_c3_7 = 1.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 1.0F;
        D_s3_7 = 0.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = 0.0F;
        D_e2_2 = y1_*zt2;
        D_e2_3 = 0.0F;
        D_e2_4 = 0.0F;
        D_e2_5 = -x1*zt2;
        D_e2_6 = 0.0F;
        D_e2_7 = 0.0F;
        D_e2_8 = -zt1;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R00*c3 - R01*s3;
    const float zt4 = R10*c3 - R11*s3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = -zt4*zt5;
    const float zt7 = zt3*zt5;
    const float zt8 = R00*zt6 + R10*zt7;
    const float zt9 = -R01*zt6 - R11*zt7;
    const float D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const float D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6;
    const float D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const float D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7;
    const float D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 - s3*zt7;
    const float D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const float D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const float D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const float D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of euler_zyz_to_dcm with respect to angles: J[i, j] = d out_i / d angles_j, rows = R
 * (9) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyz_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 9 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyz_to_dcm_jacobian_f32(const float angles[3], float J[27])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = att__sin_f32(angles2);
    const float zt1 = att__cos_f32(angles0);
    const float zt2 = zt0*zt1;
    const float zt3 = att__cos_f32(angles1);
    const float zt4 = att__sin_f32(angles0);
    const float zt5 = att__cos_f32(angles2);
    const float zt6 = zt4*zt5;
    const float zt7 = -zt2 - zt3*zt6;
    const float zt8 = att__sin_f32(angles1);
    const float zt9 = zt1*zt5;
    const float zt10 = -zt2*zt3 - zt6;
    const float zt11 = zt0*zt4;
    const float zt12 = zt11*zt3 - zt9;
    const float zt13 = zt11 - zt3*zt9;
    J[0] = zt7;
    J[1] = -zt8*zt9;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt8;
    J[5] = zt13;
    J[6] = -zt4*zt8;
    J[7] = zt1*zt3;
    J[8] = 0.0F;
    J[9] = -zt13;
    J[10] = -zt6*zt8;
    J[11] = -zt12;
    J[12] = zt10;
    J[13] = zt11*zt8;
    J[14] = zt7;
    J[15] = zt1*zt8;
    J[16] = zt3*zt4;
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = -zt3*zt5;
    J[20] = zt0*zt8;
    J[21] = 0.0F;
    J[22] = zt0*zt3;
    J[23] = zt5*zt8;
    J[24] = 0.0F;
    J[25] = -zt8;
    J[26] = 0.0F;
}

/*
 * Jacobian of euler_zyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyz_to_quat_jacobian_f32(const float angles[3], float J[12])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float zt0 = 0.5F*angles1;
    const float zt1 = att__cos_f32(zt0);
    const float zt25 = 0.5F*zt1;
    const float zt2 = zt25;
    const float zt3 = 0.5F*angles2;
    const float zt4 = att__cos_f32(zt3);
    const float zt5 = 0.5F*angles0;
    const float zt6 = att__sin_f32(zt5);
    const float zt7 = zt4*zt6;
    const float zt8 = zt2*zt7;
    const float zt9 = att__cos_f32(zt5);
    const float zt26 = zt4*zt9;
    const float zt10 = att__sin_f32(zt3);
    const float zt11 = zt10*zt9;
    const float zt12 = zt11*zt2;
    const float zt13 = -zt12 - zt8;
    const float zt14 = 0.5F*att__sin_f32(zt0);
    const float zt15 = zt10*zt6;
    const float zt16 = zt14*zt15;
    const float zt17 = zt26;
    const float zt18 = zt14*zt17;
    const float zt19 = zt16 + zt18;
    const float zt20 = zt14*zt7;
    const float zt21 = zt11*zt14;
    const float zt22 = zt20 - zt21;
    const float zt23 = zt15*zt2;
    const float zt24 = zt25*zt26 - zt23;
    J[0] = zt13;
    J[1] = zt16 - zt18;
    J[2] = zt13;
    J[3] = -zt19;
    J[4] = zt12 - zt8;
    J[5] = zt19;
    J[6] = -zt22;
    J[7] = zt17*zt2 + zt23;
    J[8] = zt22;
    J[9] = zt24;
    J[10] = -zt20 - zt21;
    J[11] = zt24;
}

/*
 * Jacobian of quat_to_euler_zyz with respect to q: J[i, j] = d out_i / d q_j, rows = angles (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_euler_zyz's steps (same branches;
 * Taylor arms with their own derived series). NaN at gimbal lock (within one ulp of it; the
 * derivative does not exist there).
 * Operations: 85 mul, 38 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_to_euler_zyz_jacobian_f32(const float q[4], float J[12])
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
    const float D_sPr_0 = 2.0F*p1;
    const float D_sPr_3 = 2.0F*p2;
    const float D_sMr_1 = -2.0F*m2;
    const float D_sMr_2 = 2.0F*m1;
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
    float D_u0_0;
    float D_u1_1;
    float D_u2_2;
    float D_u3_3;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_u0_0 = 1.0F;
        D_u1_1 = 1.0F;
        D_u2_2 = 1.0F;
        D_u3_3 = 1.0F;
    } else if (n2r < ATT_SQ_LO_F32) {  /* tiny (also 0): x / (2^p m) */
        const float zt2 = 1.0F/(4194304.0F*fabsf(q0) + 4194304.0F*fabsf(q1) + 4194304.0F*fabsf(q2) + 4194304.0F*fabsf(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const float zt3 = 1.0F/(0.25F*fabsf(q0) + 0.25F*fabsf(q1) + 0.25F*fabsf(q2) + 0.25F*fabsf(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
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
    float D_P1_0;
    float D_P2_3;
    float D_M1_2;
    float D_M2_1;
    float D_sP_0;
    float D_sP_3;
    float D_sM_1;
    float D_sM_2;
    if ((n2r >= ATT_SQ_LO_F32) && (n2r <= ATT_SQ_HI_F32)) {  /* |x|^2 in range */
        D_P1_0 = 1.0F;
        D_P2_3 = 1.0F;
        D_M1_2 = 1.0F;
        D_M2_1 = -1.0F;
        D_sP_0 = D_sPr_0;
        D_sP_3 = D_sPr_3;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_3 = D_u3_3;
        D_M1_2 = D_u2_2;
        D_M2_1 = -D_u1_1;
        D_sP_0 = 2.0F*D_u0_0*u0;
        D_sP_3 = 2.0F*D_u3_3*u3;
        D_sM_1 = 2.0F*D_u1_1*u1;
        D_sM_2 = 2.0F*D_u2_2*u2;
    }
    const float nP = sqrtf(sP);
    const float zt4 = 0.5F*nP/sP;
    const float nM = sqrtf(sM);
    const float zt5 = 0.5F*nM/sM;
    const float zt6 = 2.0F/(nM*nM + nP*nP);
    const float zt7 = nM*zt6;
    const float zt8 = nP*zt6;
    const float D_nP_0 = D_sP_0*zt4;
    const float D_nP_3 = D_sP_3*zt4;
    const float D_nM_1 = D_sM_1*zt5;
    const float D_nM_2 = D_sM_2*zt5;
    const float D_e2_0 = -D_nP_0*zt7;
    const float D_e2_1 = D_nM_1*zt8;
    const float D_e2_2 = D_nM_2*zt8;
    const float D_e2_3 = -D_nP_3*zt7;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r1_3;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F32) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F32) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r1_3 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_lock0 = NAN;
    } else {  /* regular */
        const float zt9 = M1*P2;
        const float zt10 = M2*P1;
        const float zt11 = zt10 + zt9;
        const float zt12 = M1*P1;
        const float zt13 = M2*P2;
        const float zt14 = zt12 - zt13;
        const float zt15 = 1.0F/(zt11*zt11 + zt14*zt14);
        const float zt16 = zt14*zt15;
        const float zt17 = -zt11*zt15;
        const float zt18 = zt12 + zt13;
        const float zt19 = zt9 - zt10;
        const float zt20 = 1.0F/(zt18*zt18 + zt19*zt19);
        const float zt21 = -zt19;
        const float zt22 = zt20*zt21;
        const float zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M2_1*(P1*zt16 - P2*zt17);
        D_r1_2 = D_M1_2*(P1*zt17 + P2*zt16);
        D_r1_3 = D_P2_3*(M1*zt16 - M2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M2_1*(P2*zt20*zt21 - P1*zt23);
        D_r3_2 = D_M1_2*(P1*zt22 + P2*zt23);
        D_r3_3 = D_P2_3*(M1*zt23 + M2*zt22);
        D_lock0 = 0.0F;
    }
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_e2_0 + D_lock0;
    J[5] = D_e2_1 + D_lock0;
    J[6] = D_e2_2 + D_lock0;
    J[7] = D_e2_3 + D_lock0;
    J[8] = D_lock0 + D_r3_0;
    J[9] = D_lock0 + D_r3_1;
    J[10] = D_lock0 + D_r3_2;
    J[11] = D_lock0 + D_r3_3;
}

/*
 * Jacobian of dcm_to_euler_zyz with respect to R: J[i, j] = d out_i / d R_j, rows = angles (3)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_to_euler_zyz's steps (same branches; Taylor arms with their own derived series). NaN at
 * gimbal lock (within one ulp of it; the derivative does not exist there).
 * Operations: 53 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 4 abs (worst-case path,
 * called functions included).
 */
void att_dcm_to_euler_zyz_jacobian_f32(const float R[9], float J[27])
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
    float c3;
    float s3;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0F;
        s3 = 0.0F;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = NAN;
        s3 = NAN;
    }
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    float D_r3_3;
    float D_r3_4;
    float D_r3_5;
    float D_r3_6;
    float D_r3_7;
    float D_r3_8;
    float D_c3_0;
    float D_c3_1;
    float D_c3_2;
    float D_c3_3;
    float D_c3_4;
    float D_c3_5;
    float D_c3_6;
    float D_c3_7;
    float D_c3_8;
    float D_s3_0;
    float D_s3_1;
    float D_s3_2;
    float D_s3_3;
    float D_s3_4;
    float D_s3_5;
    float D_s3_6;
    float D_s3_7;
    float D_s3_8;
    float D_e2_0;
    float D_e2_1;
    float D_e2_2;
    float D_e2_3;
    float D_e2_4;
    float D_e2_5;
    float D_e2_6;
    float D_e2_7;
    float D_e2_8;
    float D_lock0;
    if ((fabsf(sum9) <= 9.0F) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F32)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = NAN;
    } else if (fabsf(sum9) <= 9.0F) {  /* regular */
        const float zt0 = 1.0F/(x3*x3 + y3*y3);
        const float zt1 = n1/(R22*R22 + n1*n1);
        const float zt2 = R22*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0F;
        D_r3_1 = 0.0F;
        D_r3_2 = 0.0F;
        D_r3_3 = 0.0F;
        D_r3_4 = 0.0F;
        D_r3_5 = 0.0F;
        D_r3_6 = y3*zt0;
        D_r3_7 = x3*zt0;
        D_r3_8 = 0.0F;
        D_c3_0 = 0.0F;
        D_c3_1 = 0.0F;
        D_c3_2 = 0.0F;
        D_c3_3 = 0.0F;
        D_c3_4 = 0.0F;
        D_c3_5 = 0.0F;
        D_c3_6 = -1.0F;
        D_c3_7 = 0.0F;
        D_c3_8 = 0.0F;
        D_s3_0 = 0.0F;
        D_s3_1 = 0.0F;
        D_s3_2 = 0.0F;
        D_s3_3 = 0.0F;
        D_s3_4 = 0.0F;
        D_s3_5 = 0.0F;
        D_s3_6 = 0.0F;
        D_s3_7 = 1.0F;
        D_s3_8 = 0.0F;
        D_e2_0 = 0.0F;
        D_e2_1 = 0.0F;
        D_e2_2 = x1*zt2;
        D_e2_3 = 0.0F;
        D_e2_4 = 0.0F;
        D_e2_5 = y1_*zt2;
        D_e2_6 = 0.0F;
        D_e2_7 = 0.0F;
        D_e2_8 = -zt1;
        D_lock0 = 0.0F;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
        D_r3_3 = NAN;
        D_r3_4 = NAN;
        D_r3_5 = NAN;
        D_r3_6 = NAN;
        D_r3_7 = NAN;
        D_r3_8 = NAN;
        D_c3_0 = NAN;
        D_c3_1 = NAN;
        D_c3_2 = NAN;
        D_c3_3 = NAN;
        D_c3_4 = NAN;
        D_c3_5 = NAN;
        D_c3_6 = NAN;
        D_c3_7 = NAN;
        D_c3_8 = NAN;
        D_s3_0 = NAN;
        D_s3_1 = NAN;
        D_s3_2 = NAN;
        D_s3_3 = NAN;
        D_s3_4 = NAN;
        D_s3_5 = NAN;
        D_s3_6 = NAN;
        D_s3_7 = NAN;
        D_s3_8 = NAN;
        D_e2_0 = NAN;
        D_e2_1 = NAN;
        D_e2_2 = NAN;
        D_e2_3 = NAN;
        D_e2_4 = NAN;
        D_e2_5 = NAN;
        D_e2_6 = NAN;
        D_e2_7 = NAN;
        D_e2_8 = NAN;
        D_lock0 = 0.0F;
    }
    const float zt3 = R10*s3 + R11*c3;
    const float zt4 = R00*s3 + R01*c3;
    const float zt5 = 1.0F/(zt3*zt3 + zt4*zt4);
    const float zt6 = zt3*zt5;
    const float zt7 = R11*zt4*zt5 - R01*zt6;
    const float zt8 = R10*zt4*zt5 - R00*zt6;
    const float zt9 = zt4*zt5;
    const float D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8 - s3*zt6;
    const float D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8 - c3*zt6;
    const float D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8;
    const float D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8 + s3*zt9;
    const float D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 + c3*zt9;
    const float D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8;
    const float D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8;
    const float D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8;
    const float D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8;
    J[0] = D_lock0 + D_r1_0;
    J[1] = D_lock0 + D_r1_1;
    J[2] = D_lock0 + D_r1_2;
    J[3] = D_lock0 + D_r1_3;
    J[4] = D_lock0 + D_r1_4;
    J[5] = D_lock0 + D_r1_5;
    J[6] = D_lock0 + D_r1_6;
    J[7] = D_lock0 + D_r1_7;
    J[8] = D_lock0 + D_r1_8;
    J[9] = D_e2_0 + D_lock0;
    J[10] = D_e2_1 + D_lock0;
    J[11] = D_e2_2 + D_lock0;
    J[12] = D_e2_3 + D_lock0;
    J[13] = D_e2_4 + D_lock0;
    J[14] = D_e2_5 + D_lock0;
    J[15] = D_e2_6 + D_lock0;
    J[16] = D_e2_7 + D_lock0;
    J[17] = D_e2_8 + D_lock0;
    J[18] = D_lock0 + D_r3_0;
    J[19] = D_lock0 + D_r3_1;
    J[20] = D_lock0 + D_r3_2;
    J[21] = D_lock0 + D_r3_3;
    J[22] = D_lock0 + D_r3_4;
    J[23] = D_lock0 + D_r3_5;
    J[24] = D_lock0 + D_r3_6;
    J[25] = D_lock0 + D_r3_7;
    J[26] = D_lock0 + D_r3_8;
}

/*
 * Jacobian of rpy_to_dcm with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = R (9)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_rpy_to_dcm_jacobian_f32(const float rpy[3], float J[27])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_J[27];
    att_euler_zyx_to_dcm_jacobian_f32(in_angles, out_J);
    J[0] = out_J[2];
    J[1] = out_J[1];
    J[2] = out_J[0];
    J[3] = out_J[5];
    J[4] = out_J[4];
    J[5] = out_J[3];
    J[6] = out_J[8];
    J[7] = out_J[7];
    J[8] = out_J[6];
    J[9] = out_J[11];
    J[10] = out_J[10];
    J[11] = out_J[9];
    J[12] = out_J[14];
    J[13] = out_J[13];
    J[14] = out_J[12];
    J[15] = out_J[17];
    J[16] = out_J[16];
    J[17] = out_J[15];
    J[18] = out_J[20];
    J[19] = out_J[19];
    J[20] = out_J[18];
    J[21] = out_J[23];
    J[22] = out_J[22];
    J[23] = out_J[21];
    J[24] = out_J[26];
    J[25] = out_J[25];
    J[26] = out_J[24];
}

/*
 * Jacobian of rpy_to_quat with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = q (4)
 * flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_rpy_to_quat_jacobian_f32(const float rpy[3], float J[12])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_J[12];
    att_euler_zyx_to_quat_jacobian_f32(in_angles, out_J);
    J[0] = out_J[2];
    J[1] = out_J[1];
    J[2] = out_J[0];
    J[3] = out_J[5];
    J[4] = out_J[4];
    J[5] = out_J[3];
    J[6] = out_J[8];
    J[7] = out_J[7];
    J[8] = out_J[6];
    J[9] = out_J[11];
    J[10] = out_J[10];
    J[11] = out_J[9];
}

/*
 * Jacobian of quat_to_rpy with respect to q: J[i, j] = d out_i / d q_j, rows = rpy (3) flattened
 * row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is homogeneous of
 * degree 0, so J q = 0. Derived from quat_to_rpy's steps (same branches; Taylor arms with their
 * own derived series).
 * Operations: 113 mul, 62 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_rpy_jacobian_f32(const float q[4], float J[12])
{
    float out_J[12];
    att_quat_to_euler_zyx_jacobian_f32(q, out_J);
    J[0] = out_J[8];
    J[1] = out_J[9];
    J[2] = out_J[10];
    J[3] = out_J[11];
    J[4] = out_J[4];
    J[5] = out_J[5];
    J[6] = out_J[6];
    J[7] = out_J[7];
    J[8] = out_J[0];
    J[9] = out_J[1];
    J[10] = out_J[2];
    J[11] = out_J[3];
}

/*
 * Jacobian of dcm_to_rpy with respect to R: J[i, j] = d out_i / d R_j, rows = rpy (3) flattened
 * row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as
 * written off the rotations (it depends on the branch taken there); only J applied to tangent
 * directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_rpy's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 52 mul, 59 add, 2 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs (worst-case
 * path, called functions included).
 */
void att_dcm_to_rpy_jacobian_f32(const float R[9], float J[27])
{
    float out_J[27];
    att_dcm_to_euler_zyx_jacobian_f32(R, out_J);
    J[0] = out_J[18];
    J[1] = out_J[19];
    J[2] = out_J[20];
    J[3] = out_J[21];
    J[4] = out_J[22];
    J[5] = out_J[23];
    J[6] = out_J[24];
    J[7] = out_J[25];
    J[8] = out_J[26];
    J[9] = out_J[9];
    J[10] = out_J[10];
    J[11] = out_J[11];
    J[12] = out_J[12];
    J[13] = out_J[13];
    J[14] = out_J[14];
    J[15] = out_J[15];
    J[16] = out_J[16];
    J[17] = out_J[17];
    J[18] = out_J[0];
    J[19] = out_J[1];
    J[20] = out_J[2];
    J[21] = out_J[3];
    J[22] = out_J[4];
    J[23] = out_J[5];
    J[24] = out_J[6];
    J[25] = out_J[7];
    J[26] = out_J[8];
}

/*
 * Jacobian of att_to_dcm with respect to att: J[i, j] = d out_i / d att_j, rows = R (9)
 * flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from
 * att_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 20 mul, 4 add, 10 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_att_to_dcm_jacobian_f32(const float att[3], float J[27])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float in_angles[3] = {att2, att0, att1};
    float out_J[27];
    att_euler_zxy_to_dcm_jacobian_f32(in_angles, out_J);
    J[0] = out_J[1];
    J[1] = out_J[2];
    J[2] = out_J[0];
    J[3] = out_J[4];
    J[4] = out_J[5];
    J[5] = out_J[3];
    J[6] = out_J[7];
    J[7] = out_J[8];
    J[8] = out_J[6];
    J[9] = out_J[10];
    J[10] = out_J[11];
    J[11] = out_J[9];
    J[12] = out_J[13];
    J[13] = out_J[14];
    J[14] = out_J[12];
    J[15] = out_J[16];
    J[16] = out_J[17];
    J[17] = out_J[15];
    J[18] = out_J[19];
    J[19] = out_J[20];
    J[20] = out_J[18];
    J[21] = out_J[22];
    J[22] = out_J[23];
    J[23] = out_J[21];
    J[24] = out_J[25];
    J[25] = out_J[26];
    J[26] = out_J[24];
}

/*
 * Jacobian of dcm_to_att with respect to R: J[i, j] = d out_i / d R_j, rows = att (3) flattened
 * row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as
 * written off the rotations (it depends on the branch taken there); only J applied to tangent
 * directions vec(R [e_i]x) is independent of that extension. Derived from dcm_to_att's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 51 mul, 59 add, 6 neg, 4 div, 1 sqrt, 6 cmp, 4 branch, 1 call, 4 abs (worst-case
 * path, called functions included).
 */
void att_dcm_to_att_jacobian_f32(const float R[9], float J[27])
{
    float out_J[27];
    att_dcm_to_euler_zxy_jacobian_f32(R, out_J);
    J[0] = out_J[9];
    J[1] = out_J[10];
    J[2] = out_J[11];
    J[3] = out_J[12];
    J[4] = out_J[13];
    J[5] = out_J[14];
    J[6] = out_J[15];
    J[7] = out_J[16];
    J[8] = out_J[17];
    J[9] = out_J[18];
    J[10] = out_J[19];
    J[11] = out_J[20];
    J[12] = out_J[21];
    J[13] = out_J[22];
    J[14] = out_J[23];
    J[15] = out_J[24];
    J[16] = out_J[25];
    J[17] = out_J[26];
    J[18] = out_J[0];
    J[19] = out_J[1];
    J[20] = out_J[2];
    J[21] = out_J[3];
    J[22] = out_J[4];
    J[23] = out_J[5];
    J[24] = out_J[6];
    J[25] = out_J[7];
    J[26] = out_J[8];
}

/*
 * Jacobian of quat_derivative with respect to q: J[i, j] = d out_i / d q_j, rows = qdot (4)
 * flattened row-major, columns = q flattened row-major; d/dq in R^4. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 3 mul, 3 neg (worst-case path, called functions included).
 */
void att_quat_derivative_jacobian_q_f32(const float q[4], const float omega[3], float J[16])
{
    (void)q;
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float hx = 0.5F*omega0;
    const float hy = 0.5F*omega1;
    const float hz = 0.5F*omega2;
    const float zt0 = -hx;
    const float zt1 = -hy;
    const float zt2 = -hz;
    J[0] = 0.0F;
    J[1] = zt0;
    J[2] = zt1;
    J[3] = zt2;
    J[4] = hx;
    J[5] = 0.0F;
    J[6] = hz;
    J[7] = zt1;
    J[8] = hy;
    J[9] = zt2;
    J[10] = 0.0F;
    J[11] = hx;
    J[12] = hz;
    J[13] = hy;
    J[14] = zt0;
    J[15] = 0.0F;
}

/*
 * Jacobian of quat_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = qdot
 * (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 4 mul, 3 neg (worst-case path, called functions included).
 */
void att_quat_derivative_jacobian_omega_f32(const float q[4], const float omega[3], float J[12])
{
    (void)omega;
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    const float zt0 = 0.5F*q1;
    const float zt1 = -zt0;
    const float zt2 = 0.5F*q2;
    const float zt3 = -zt2;
    const float zt4 = 0.5F*q3;
    const float zt5 = -zt4;
    const float zt6 = 0.5F*q0;
    J[0] = zt1;
    J[1] = zt3;
    J[2] = zt5;
    J[3] = zt6;
    J[4] = zt5;
    J[5] = zt2;
    J[6] = zt4;
    J[7] = zt6;
    J[8] = zt1;
    J[9] = zt3;
    J[10] = zt0;
    J[11] = zt6;
}

/*
 * Jacobian of dcm_derivative with respect to R: J[i, j] = d out_i / d R_j, rows = Rdot (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from
 * dcm_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_dcm_derivative_jacobian_R_f32(const float R[9], const float omega[3], float J[81])
{
    (void)R;
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float zt0 = -omega1;
    const float zt1 = -omega2;
    const float zt2 = -omega0;
    J[0] = 0.0F;
    J[1] = omega2;
    J[2] = zt0;
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = 0.0F;
    J[8] = 0.0F;
    J[9] = zt1;
    J[10] = 0.0F;
    J[11] = omega0;
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = 0.0F;
    J[16] = 0.0F;
    J[17] = 0.0F;
    J[18] = omega1;
    J[19] = zt2;
    J[20] = 0.0F;
    J[21] = 0.0F;
    J[22] = 0.0F;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 0.0F;
    J[27] = 0.0F;
    J[28] = 0.0F;
    J[29] = 0.0F;
    J[30] = 0.0F;
    J[31] = omega2;
    J[32] = zt0;
    J[33] = 0.0F;
    J[34] = 0.0F;
    J[35] = 0.0F;
    J[36] = 0.0F;
    J[37] = 0.0F;
    J[38] = 0.0F;
    J[39] = zt1;
    J[40] = 0.0F;
    J[41] = omega0;
    J[42] = 0.0F;
    J[43] = 0.0F;
    J[44] = 0.0F;
    J[45] = 0.0F;
    J[46] = 0.0F;
    J[47] = 0.0F;
    J[48] = omega1;
    J[49] = zt2;
    J[50] = 0.0F;
    J[51] = 0.0F;
    J[52] = 0.0F;
    J[53] = 0.0F;
    J[54] = 0.0F;
    J[55] = 0.0F;
    J[56] = 0.0F;
    J[57] = 0.0F;
    J[58] = 0.0F;
    J[59] = 0.0F;
    J[60] = 0.0F;
    J[61] = omega2;
    J[62] = zt0;
    J[63] = 0.0F;
    J[64] = 0.0F;
    J[65] = 0.0F;
    J[66] = 0.0F;
    J[67] = 0.0F;
    J[68] = 0.0F;
    J[69] = zt1;
    J[70] = 0.0F;
    J[71] = omega0;
    J[72] = 0.0F;
    J[73] = 0.0F;
    J[74] = 0.0F;
    J[75] = 0.0F;
    J[76] = 0.0F;
    J[77] = 0.0F;
    J[78] = omega1;
    J[79] = zt2;
    J[80] = 0.0F;
}

/*
 * Jacobian of dcm_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = Rdot
 * (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * dcm_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 9 neg (worst-case path, called functions included).
 */
void att_dcm_derivative_jacobian_omega_f32(const float R[9], const float omega[3], float J[27])
{
    (void)omega;
    const float R00 = R[0];
    const float R01 = R[1];
    const float R02 = R[2];
    const float R10 = R[3];
    const float R11 = R[4];
    const float R12 = R[5];
    const float R20 = R[6];
    const float R21 = R[7];
    const float R22 = R[8];
    J[0] = 0.0F;
    J[1] = -R02;
    J[2] = R01;
    J[3] = R02;
    J[4] = 0.0F;
    J[5] = -R00;
    J[6] = -R01;
    J[7] = R00;
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = -R12;
    J[11] = R11;
    J[12] = R12;
    J[13] = 0.0F;
    J[14] = -R10;
    J[15] = -R11;
    J[16] = R10;
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = -R22;
    J[20] = R21;
    J[21] = R22;
    J[22] = 0.0F;
    J[23] = -R20;
    J[24] = -R21;
    J[25] = R20;
    J[26] = 0.0F;
}

/*
 * Jacobian of quat_integrate with respect to q: J[i, j] = d out_i / d q_j, rows = q_next (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 0 in q). Derived from
 * quat_integrate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 159 mul, 86 add, 7 neg, 6 div, 2 sqrt, 2 trans, 13 cmp, 9 branch, 4 call, 11 abs
 * (worst-case path, called functions included).
 */
void att_quat_integrate_jacobian_q_f32(const float q[4], const float omega[3], float dt, float J[16])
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
    float out_J[16];
    att_quat_multiply_jacobian_p_f32(q, out_q, out_J);
    float out_J2[16];
    att_quat_normalize_jacobian_f32(out_r, out_J2);
    const float D_qn0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const float D_qn0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const float D_qn0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const float D_qn0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const float D_qn1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const float D_qn1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const float D_qn1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const float D_qn1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const float D_qn2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const float D_qn2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const float D_qn2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const float D_qn2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
    const float D_qn3_0 = out_J[0]*out_J2[12] + out_J[4]*out_J2[13] + out_J[8]*out_J2[14] + out_J[12]*out_J2[15];
    const float D_qn3_1 = out_J[1]*out_J2[12] + out_J[5]*out_J2[13] + out_J[9]*out_J2[14] + out_J[13]*out_J2[15];
    const float D_qn3_2 = out_J[2]*out_J2[12] + out_J[6]*out_J2[13] + out_J[10]*out_J2[14] + out_J[14]*out_J2[15];
    const float D_qn3_3 = out_J[3]*out_J2[12] + out_J[7]*out_J2[13] + out_J[11]*out_J2[14] + out_J[15]*out_J2[15];
    J[0] = D_qn0_0;
    J[1] = D_qn0_1;
    J[2] = D_qn0_2;
    J[3] = D_qn0_3;
    J[4] = D_qn1_0;
    J[5] = D_qn1_1;
    J[6] = D_qn1_2;
    J[7] = D_qn1_3;
    J[8] = D_qn2_0;
    J[9] = D_qn2_1;
    J[10] = D_qn2_2;
    J[11] = D_qn2_3;
    J[12] = D_qn3_0;
    J[13] = D_qn3_1;
    J[14] = D_qn3_2;
    J[15] = D_qn3_3;
}

/*
 * Jacobian of quat_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows = q_next
 * (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * quat_integrate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 262 mul, 131 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call, 17
 * abs (worst-case path, called functions included).
 */
void att_quat_integrate_jacobian_omega_f32(const float q[4], const float omega[3], float dt, float J[12])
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
    const float in_phi2[3] = {phi0, phi1, phi2};
    float out_J[12];
    att_rotvec_to_quat_jacobian_f32(in_phi2, out_J);
    const float D_d0_0 = out_J[0]*dt;
    const float D_d0_1 = out_J[1]*dt;
    const float D_d0_2 = out_J[2]*dt;
    const float D_d1_0 = out_J[3]*dt;
    const float D_d1_1 = out_J[4]*dt;
    const float D_d1_2 = out_J[5]*dt;
    const float D_d2_0 = out_J[6]*dt;
    const float D_d2_1 = out_J[7]*dt;
    const float D_d2_2 = out_J[8]*dt;
    const float D_d3_0 = out_J[9]*dt;
    const float D_d3_1 = out_J[10]*dt;
    const float D_d3_2 = out_J[11]*dt;
    float out_r[4];
    att_quat_multiply_f32(q, out_q, out_r);
    float out_J2[16];
    att_quat_multiply_jacobian_q_f32(q, out_q, out_J2);
    const float D_r0_0 = D_d0_0*out_J2[0] + D_d1_0*out_J2[1] + D_d2_0*out_J2[2] + D_d3_0*out_J2[3];
    const float D_r0_1 = D_d0_1*out_J2[0] + D_d1_1*out_J2[1] + D_d2_1*out_J2[2] + D_d3_1*out_J2[3];
    const float D_r0_2 = D_d0_2*out_J2[0] + D_d1_2*out_J2[1] + D_d2_2*out_J2[2] + D_d3_2*out_J2[3];
    const float D_r1_0 = D_d0_0*out_J2[4] + D_d1_0*out_J2[5] + D_d2_0*out_J2[6] + D_d3_0*out_J2[7];
    const float D_r1_1 = D_d0_1*out_J2[4] + D_d1_1*out_J2[5] + D_d2_1*out_J2[6] + D_d3_1*out_J2[7];
    const float D_r1_2 = D_d0_2*out_J2[4] + D_d1_2*out_J2[5] + D_d2_2*out_J2[6] + D_d3_2*out_J2[7];
    const float D_r2_0 = D_d0_0*out_J2[8] + D_d1_0*out_J2[9] + D_d2_0*out_J2[10] + D_d3_0*out_J2[11];
    const float D_r2_1 = D_d0_1*out_J2[8] + D_d1_1*out_J2[9] + D_d2_1*out_J2[10] + D_d3_1*out_J2[11];
    const float D_r2_2 = D_d0_2*out_J2[8] + D_d1_2*out_J2[9] + D_d2_2*out_J2[10] + D_d3_2*out_J2[11];
    const float D_r3_0 = D_d0_0*out_J2[12] + D_d1_0*out_J2[13] + D_d2_0*out_J2[14] + D_d3_0*out_J2[15];
    const float D_r3_1 = D_d0_1*out_J2[12] + D_d1_1*out_J2[13] + D_d2_1*out_J2[14] + D_d3_1*out_J2[15];
    const float D_r3_2 = D_d0_2*out_J2[12] + D_d1_2*out_J2[13] + D_d2_2*out_J2[14] + D_d3_2*out_J2[15];
    float out_J3[16];
    att_quat_normalize_jacobian_f32(out_r, out_J3);
    const float D_qn0_0 = D_r0_0*out_J3[0] + D_r1_0*out_J3[1] + D_r2_0*out_J3[2] + D_r3_0*out_J3[3];
    const float D_qn0_1 = D_r0_1*out_J3[0] + D_r1_1*out_J3[1] + D_r2_1*out_J3[2] + D_r3_1*out_J3[3];
    const float D_qn0_2 = D_r0_2*out_J3[0] + D_r1_2*out_J3[1] + D_r2_2*out_J3[2] + D_r3_2*out_J3[3];
    const float D_qn1_0 = D_r0_0*out_J3[4] + D_r1_0*out_J3[5] + D_r2_0*out_J3[6] + D_r3_0*out_J3[7];
    const float D_qn1_1 = D_r0_1*out_J3[4] + D_r1_1*out_J3[5] + D_r2_1*out_J3[6] + D_r3_1*out_J3[7];
    const float D_qn1_2 = D_r0_2*out_J3[4] + D_r1_2*out_J3[5] + D_r2_2*out_J3[6] + D_r3_2*out_J3[7];
    const float D_qn2_0 = D_r0_0*out_J3[8] + D_r1_0*out_J3[9] + D_r2_0*out_J3[10] + D_r3_0*out_J3[11];
    const float D_qn2_1 = D_r0_1*out_J3[8] + D_r1_1*out_J3[9] + D_r2_1*out_J3[10] + D_r3_1*out_J3[11];
    const float D_qn2_2 = D_r0_2*out_J3[8] + D_r1_2*out_J3[9] + D_r2_2*out_J3[10] + D_r3_2*out_J3[11];
    const float D_qn3_0 = D_r0_0*out_J3[12] + D_r1_0*out_J3[13] + D_r2_0*out_J3[14] + D_r3_0*out_J3[15];
    const float D_qn3_1 = D_r0_1*out_J3[12] + D_r1_1*out_J3[13] + D_r2_1*out_J3[14] + D_r3_1*out_J3[15];
    const float D_qn3_2 = D_r0_2*out_J3[12] + D_r1_2*out_J3[13] + D_r2_2*out_J3[14] + D_r3_2*out_J3[15];
    J[0] = D_qn0_0;
    J[1] = D_qn0_1;
    J[2] = D_qn0_2;
    J[3] = D_qn1_0;
    J[4] = D_qn1_1;
    J[5] = D_qn1_2;
    J[6] = D_qn2_0;
    J[7] = D_qn2_1;
    J[8] = D_qn2_2;
    J[9] = D_qn3_0;
    J[10] = D_qn3_1;
    J[11] = D_qn3_2;
}

/*
 * Jacobian of quat_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = q_next (4)
 * flattened row-major, columns = dt flattened row-major; d/ddt. Derived from quat_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 198 mul, 91 add, 10 neg, 11 div, 3 sqrt, 4 trans, 19 cmp, 15 branch, 5 call, 17
 * abs (worst-case path, called functions included).
 */
void att_quat_integrate_jacobian_dt_f32(const float q[4], const float omega[3], float dt, float J[4])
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
    const float in_phi2[3] = {phi0, phi1, phi2};
    float out_J[12];
    att_rotvec_to_quat_jacobian_f32(in_phi2, out_J);
    const float D_d0_0 = out_J[0]*omega0 + out_J[1]*omega1 + out_J[2]*omega2;
    const float D_d1_0 = out_J[3]*omega0 + out_J[4]*omega1 + out_J[5]*omega2;
    const float D_d2_0 = out_J[6]*omega0 + out_J[7]*omega1 + out_J[8]*omega2;
    const float D_d3_0 = out_J[9]*omega0 + out_J[10]*omega1 + out_J[11]*omega2;
    float out_r[4];
    att_quat_multiply_f32(q, out_q, out_r);
    float out_J2[16];
    att_quat_multiply_jacobian_q_f32(q, out_q, out_J2);
    const float D_r0_0 = D_d0_0*out_J2[0] + D_d1_0*out_J2[1] + D_d2_0*out_J2[2] + D_d3_0*out_J2[3];
    const float D_r1_0 = D_d0_0*out_J2[4] + D_d1_0*out_J2[5] + D_d2_0*out_J2[6] + D_d3_0*out_J2[7];
    const float D_r2_0 = D_d0_0*out_J2[8] + D_d1_0*out_J2[9] + D_d2_0*out_J2[10] + D_d3_0*out_J2[11];
    const float D_r3_0 = D_d0_0*out_J2[12] + D_d1_0*out_J2[13] + D_d2_0*out_J2[14] + D_d3_0*out_J2[15];
    float out_J3[16];
    att_quat_normalize_jacobian_f32(out_r, out_J3);
    const float D_qn0_0 = D_r0_0*out_J3[0] + D_r1_0*out_J3[1] + D_r2_0*out_J3[2] + D_r3_0*out_J3[3];
    const float D_qn1_0 = D_r0_0*out_J3[4] + D_r1_0*out_J3[5] + D_r2_0*out_J3[6] + D_r3_0*out_J3[7];
    const float D_qn2_0 = D_r0_0*out_J3[8] + D_r1_0*out_J3[9] + D_r2_0*out_J3[10] + D_r3_0*out_J3[11];
    const float D_qn3_0 = D_r0_0*out_J3[12] + D_r1_0*out_J3[13] + D_r2_0*out_J3[14] + D_r3_0*out_J3[15];
    J[0] = D_qn0_0;
    J[1] = D_qn1_0;
    J[2] = D_qn2_0;
    J[3] = D_qn3_0;
}

/*
 * Jacobian of dcm_integrate with respect to R: J[i, j] = d out_i / d R_j, rows = R_next (9)
 * flattened row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R [e_i]x) is independent of that extension. Derived from
 * dcm_integrate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 34 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_dcm_integrate_jacobian_R_f32(const float R[9], const float omega[3], float dt, float J[81])
{
    (void)R;
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float phi0 = dt*omega0;
    const float phi1 = dt*omega1;
    const float phi2 = dt*omega2;
    const float in_phi[3] = {phi0, phi1, phi2};
    float out_R[9];
    att_rotvec_to_dcm_f32(in_phi, out_R);
    J[0] = out_R[0];
    J[1] = out_R[3];
    J[2] = out_R[6];
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = 0.0F;
    J[8] = 0.0F;
    J[9] = out_R[1];
    J[10] = out_R[4];
    J[11] = out_R[7];
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = 0.0F;
    J[16] = 0.0F;
    J[17] = 0.0F;
    J[18] = out_R[2];
    J[19] = out_R[5];
    J[20] = out_R[8];
    J[21] = 0.0F;
    J[22] = 0.0F;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 0.0F;
    J[27] = 0.0F;
    J[28] = 0.0F;
    J[29] = 0.0F;
    J[30] = out_R[0];
    J[31] = out_R[3];
    J[32] = out_R[6];
    J[33] = 0.0F;
    J[34] = 0.0F;
    J[35] = 0.0F;
    J[36] = 0.0F;
    J[37] = 0.0F;
    J[38] = 0.0F;
    J[39] = out_R[1];
    J[40] = out_R[4];
    J[41] = out_R[7];
    J[42] = 0.0F;
    J[43] = 0.0F;
    J[44] = 0.0F;
    J[45] = 0.0F;
    J[46] = 0.0F;
    J[47] = 0.0F;
    J[48] = out_R[2];
    J[49] = out_R[5];
    J[50] = out_R[8];
    J[51] = 0.0F;
    J[52] = 0.0F;
    J[53] = 0.0F;
    J[54] = 0.0F;
    J[55] = 0.0F;
    J[56] = 0.0F;
    J[57] = 0.0F;
    J[58] = 0.0F;
    J[59] = 0.0F;
    J[60] = out_R[0];
    J[61] = out_R[3];
    J[62] = out_R[6];
    J[63] = 0.0F;
    J[64] = 0.0F;
    J[65] = 0.0F;
    J[66] = 0.0F;
    J[67] = 0.0F;
    J[68] = 0.0F;
    J[69] = out_R[1];
    J[70] = out_R[4];
    J[71] = out_R[7];
    J[72] = 0.0F;
    J[73] = 0.0F;
    J[74] = 0.0F;
    J[75] = 0.0F;
    J[76] = 0.0F;
    J[77] = 0.0F;
    J[78] = out_R[2];
    J[79] = out_R[5];
    J[80] = out_R[8];
}

/*
 * Jacobian of dcm_integrate with respect to omega: J[i, j] = d out_i / d omega_j, rows = R_next
 * (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * dcm_integrate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 304 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_dcm_integrate_jacobian_omega_f32(const float R[9], const float omega[3], float dt, float J[27])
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
    float out_J[27];
    att_rotvec_to_dcm_jacobian_f32(in_phi, out_J);
    const float D_D0_0 = out_J[0]*dt;
    const float D_D0_1 = out_J[1]*dt;
    const float D_D0_2 = out_J[2]*dt;
    const float D_D1_0 = out_J[3]*dt;
    const float D_D1_1 = out_J[4]*dt;
    const float D_D1_2 = out_J[5]*dt;
    const float D_D2_0 = out_J[6]*dt;
    const float D_D2_1 = out_J[7]*dt;
    const float D_D2_2 = out_J[8]*dt;
    const float D_D3_0 = out_J[9]*dt;
    const float D_D3_1 = out_J[10]*dt;
    const float D_D3_2 = out_J[11]*dt;
    const float D_D4_0 = out_J[12]*dt;
    const float D_D4_1 = out_J[13]*dt;
    const float D_D4_2 = out_J[14]*dt;
    const float D_D5_0 = out_J[15]*dt;
    const float D_D5_1 = out_J[16]*dt;
    const float D_D5_2 = out_J[17]*dt;
    const float D_D6_0 = out_J[18]*dt;
    const float D_D6_1 = out_J[19]*dt;
    const float D_D6_2 = out_J[20]*dt;
    const float D_D7_0 = out_J[21]*dt;
    const float D_D7_1 = out_J[22]*dt;
    const float D_D7_2 = out_J[23]*dt;
    const float D_D8_0 = out_J[24]*dt;
    const float D_D8_1 = out_J[25]*dt;
    const float D_D8_2 = out_J[26]*dt;
    J[0] = D_D0_0*R00 + D_D3_0*R01 + D_D6_0*R02;
    J[1] = D_D0_1*R00 + D_D3_1*R01 + D_D6_1*R02;
    J[2] = D_D0_2*R00 + D_D3_2*R01 + D_D6_2*R02;
    J[3] = D_D1_0*R00 + D_D4_0*R01 + D_D7_0*R02;
    J[4] = D_D1_1*R00 + D_D4_1*R01 + D_D7_1*R02;
    J[5] = D_D1_2*R00 + D_D4_2*R01 + D_D7_2*R02;
    J[6] = D_D2_0*R00 + D_D5_0*R01 + D_D8_0*R02;
    J[7] = D_D2_1*R00 + D_D5_1*R01 + D_D8_1*R02;
    J[8] = D_D2_2*R00 + D_D5_2*R01 + D_D8_2*R02;
    J[9] = D_D0_0*R10 + D_D3_0*R11 + D_D6_0*R12;
    J[10] = D_D0_1*R10 + D_D3_1*R11 + D_D6_1*R12;
    J[11] = D_D0_2*R10 + D_D3_2*R11 + D_D6_2*R12;
    J[12] = D_D1_0*R10 + D_D4_0*R11 + D_D7_0*R12;
    J[13] = D_D1_1*R10 + D_D4_1*R11 + D_D7_1*R12;
    J[14] = D_D1_2*R10 + D_D4_2*R11 + D_D7_2*R12;
    J[15] = D_D2_0*R10 + D_D5_0*R11 + D_D8_0*R12;
    J[16] = D_D2_1*R10 + D_D5_1*R11 + D_D8_1*R12;
    J[17] = D_D2_2*R10 + D_D5_2*R11 + D_D8_2*R12;
    J[18] = D_D0_0*R20 + D_D3_0*R21 + D_D6_0*R22;
    J[19] = D_D0_1*R20 + D_D3_1*R21 + D_D6_1*R22;
    J[20] = D_D0_2*R20 + D_D3_2*R21 + D_D6_2*R22;
    J[21] = D_D1_0*R20 + D_D4_0*R21 + D_D7_0*R22;
    J[22] = D_D1_1*R20 + D_D4_1*R21 + D_D7_1*R22;
    J[23] = D_D1_2*R20 + D_D4_2*R21 + D_D7_2*R22;
    J[24] = D_D2_0*R20 + D_D5_0*R21 + D_D8_0*R22;
    J[25] = D_D2_1*R20 + D_D5_1*R21 + D_D8_1*R22;
    J[26] = D_D2_2*R20 + D_D5_2*R21 + D_D8_2*R22;
}

/*
 * Jacobian of dcm_integrate with respect to dt: J[i, j] = d out_i / d dt_j, rows = R_next (9)
 * flattened row-major, columns = dt flattened row-major; d/ddt. Derived from dcm_integrate's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 250 mul, 151 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_dcm_integrate_jacobian_dt_f32(const float R[9], const float omega[3], float dt, float J[9])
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
    float out_J[27];
    att_rotvec_to_dcm_jacobian_f32(in_phi, out_J);
    const float D_D0_0 = out_J[0]*omega0 + out_J[1]*omega1 + out_J[2]*omega2;
    const float D_D1_0 = out_J[3]*omega0 + out_J[4]*omega1 + out_J[5]*omega2;
    const float D_D2_0 = out_J[6]*omega0 + out_J[7]*omega1 + out_J[8]*omega2;
    const float D_D3_0 = out_J[9]*omega0 + out_J[10]*omega1 + out_J[11]*omega2;
    const float D_D4_0 = out_J[12]*omega0 + out_J[13]*omega1 + out_J[14]*omega2;
    const float D_D5_0 = out_J[15]*omega0 + out_J[16]*omega1 + out_J[17]*omega2;
    const float D_D6_0 = out_J[18]*omega0 + out_J[19]*omega1 + out_J[20]*omega2;
    const float D_D7_0 = out_J[21]*omega0 + out_J[22]*omega1 + out_J[23]*omega2;
    const float D_D8_0 = out_J[24]*omega0 + out_J[25]*omega1 + out_J[26]*omega2;
    J[0] = D_D0_0*R00 + D_D3_0*R01 + D_D6_0*R02;
    J[1] = D_D1_0*R00 + D_D4_0*R01 + D_D7_0*R02;
    J[2] = D_D2_0*R00 + D_D5_0*R01 + D_D8_0*R02;
    J[3] = D_D0_0*R10 + D_D3_0*R11 + D_D6_0*R12;
    J[4] = D_D1_0*R10 + D_D4_0*R11 + D_D7_0*R12;
    J[5] = D_D2_0*R10 + D_D5_0*R11 + D_D8_0*R12;
    J[6] = D_D0_0*R20 + D_D3_0*R21 + D_D6_0*R22;
    J[7] = D_D1_0*R20 + D_D4_0*R21 + D_D7_0*R22;
    J[8] = D_D2_0*R20 + D_D5_0*R21 + D_D8_0*R22;
}

/*
 * Jacobian of euler_xyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_xyz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 + D_s3_2*rates1;
        D_w1_0 = 0.0F;
        D_w1_1 = -s3*zt3;
        D_w1_2 = D_c3_2*rates1 - D_s3_2*zt4;
        D_w2_0 = 0.0F;
        D_w2_1 = D_s2_1*rates0;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_xyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_xyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xyz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c2*c3;
        D_w0_1 = s3;
        D_w0_2 = 0.0F;
        D_w1_0 = -c2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0F;
        D_w2_0 = s2;
        D_w2_1 = 0.0F;
        D_w2_2 = 1.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_xyz_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_xyz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt9 = omega1*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt10 = zt4*zt9;
        const float zt5 = c3*omega0;
        const float zt6 = zt4*zt5;
        const float zt7 = 1.0F/dj;
        const float zt11 = D_s3_2*omega1*zt7;
        const float zt8 = D_c3_2*omega0*zt7;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega1 + D_s3_2*omega0;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_xyz_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_xyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xyz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = -zt2;
        D_r1_2 = 0.0F;
        D_r2_0 = s3;
        D_r2_1 = c3;
        D_r2_2 = 0.0F;
        D_r3_0 = -s2*zt1;
        D_r3_1 = s2*zt2;
        D_r3_2 = 1.0F;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_xzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_xzy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w1_0 = 0.0F;
        D_w1_1 = -D_s2_1*rates0;
        D_w1_2 = 0.0F;
        D_w2_0 = 0.0F;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_xzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_xzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xzy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c2*c3;
        D_w0_1 = -s3;
        D_w0_2 = 0.0F;
        D_w1_0 = -s2;
        D_w1_1 = 0.0F;
        D_w1_2 = 1.0F;
        D_w2_0 = c2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_xzy_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_xzy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega0;
        const float zt6 = zt4*zt5;
        const float zt7 = omega2*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega0*zt9;
        const float zt11 = D_s3_2*omega2*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega2 - D_s3_2*omega0;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_xzy_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_xzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xzy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0F;
        D_r1_2 = zt2;
        D_r2_0 = -s3;
        D_r2_1 = 0.0F;
        D_r2_2 = c3;
        D_r3_0 = s2*zt1;
        D_r3_1 = 1.0F;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_yxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_yxz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0F;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w2_0 = 0.0F;
        D_w2_1 = -D_s2_1*rates0;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_yxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_yxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yxz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0F;
        D_w1_0 = c2*c3;
        D_w1_1 = -s3;
        D_w1_2 = 0.0F;
        D_w2_0 = -s2;
        D_w2_1 = 0.0F;
        D_w2_2 = 1.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_yxz_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_yxz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega1;
        const float zt6 = zt4*zt5;
        const float zt7 = omega0*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega1*zt9;
        const float zt11 = D_s3_2*omega0*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega0 - D_s3_2*omega1;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_yxz_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_yxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yxz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0F;
        D_r2_0 = c3;
        D_r2_1 = -s3;
        D_r2_2 = 0.0F;
        D_r3_0 = s2*zt1;
        D_r3_1 = s2*zt2;
        D_r3_2 = 1.0F;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_yzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_yzx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = D_s2_1*rates0;
        D_w0_2 = 0.0F;
        D_w1_0 = 0.0F;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 + D_s3_2*rates1;
        D_w2_0 = 0.0F;
        D_w2_1 = -s3*zt3;
        D_w2_2 = D_c3_2*rates1 - D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_yzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_yzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yzx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = s2;
        D_w0_1 = 0.0F;
        D_w0_2 = 1.0F;
        D_w1_0 = c2*c3;
        D_w1_1 = s3;
        D_w1_2 = 0.0F;
        D_w2_0 = -c2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_yzx_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_yzx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt9 = omega2*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt10 = zt4*zt9;
        const float zt5 = c3*omega1;
        const float zt6 = zt4*zt5;
        const float zt7 = 1.0F/dj;
        const float zt11 = D_s3_2*omega2*zt7;
        const float zt8 = D_c3_2*omega1*zt7;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega2 + D_s3_2*omega1;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_yzx_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_yzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yzx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = 0.0F;
        D_r1_1 = zt1;
        D_r1_2 = -zt2;
        D_r2_0 = 0.0F;
        D_r2_1 = s3;
        D_r2_2 = c3;
        D_r3_0 = 1.0F;
        D_r3_1 = -s2*zt1;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_zxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_zxy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = -s3*zt3;
        D_w0_2 = D_c3_2*rates1 - D_s3_2*zt4;
        D_w1_0 = 0.0F;
        D_w1_1 = D_s2_1*rates0;
        D_w1_2 = 0.0F;
        D_w2_0 = 0.0F;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 + D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_zxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_zxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zxy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = -c2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0F;
        D_w1_0 = s2;
        D_w1_1 = 0.0F;
        D_w1_2 = 1.0F;
        D_w2_0 = c2*c3;
        D_w2_1 = s3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_zxy_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_zxy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt9 = omega0*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt10 = zt4*zt9;
        const float zt5 = c3*omega2;
        const float zt6 = zt4*zt5;
        const float zt7 = 1.0F/dj;
        const float zt11 = D_s3_2*omega0*zt7;
        const float zt8 = D_c3_2*omega2*zt7;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega0 + D_s3_2*omega2;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_zxy_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_zxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zxy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = -zt1;
        D_r1_1 = 0.0F;
        D_r1_2 = zt2;
        D_r2_0 = c3;
        D_r2_1 = 0.0F;
        D_r2_2 = s3;
        D_r3_0 = s2*zt1;
        D_r3_1 = 1.0F;
        D_r3_2 = -s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_zyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_zyx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -att__sin_f32(angles1);
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_c2_1*rates0;
        const float zt4 = c2*rates0;
        D_w0_0 = 0.0F;
        D_w0_1 = -D_s2_1*rates0;
        D_w0_2 = 0.0F;
        D_w1_0 = 0.0F;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0F;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 - D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_zyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_zyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zyx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = -s2;
        D_w0_1 = 0.0F;
        D_w0_2 = 1.0F;
        D_w1_0 = c2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0F;
        D_w2_0 = c2*c3;
        D_w2_1 = -s3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_zyx_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_zyx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega2;
        const float zt6 = zt4*zt5;
        const float zt7 = omega1*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega2*zt9;
        const float zt11 = D_s3_2*omega1*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega1 - D_s3_2*omega2;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_zyx_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_zyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zyx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = c2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = 0.0F;
        D_r1_1 = zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0F;
        D_r2_1 = c3;
        D_r2_2 = -s3;
        D_r3_0 = 1.0F;
        D_r3_1 = s2*zt1;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_xyx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_xyx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = D_c2_1*rates0;
        D_w0_2 = 0.0F;
        D_w1_0 = 0.0F;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0F;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 - D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_xyx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_xyx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xyx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c2;
        D_w0_1 = 0.0F;
        D_w0_2 = 1.0F;
        D_w1_0 = s2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0F;
        D_w2_0 = c3*s2;
        D_w2_1 = -s3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_xyx_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_xyx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega2;
        const float zt6 = zt4*zt5;
        const float zt7 = omega1*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega2*zt9;
        const float zt11 = D_s3_2*omega1*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega1 - D_s3_2*omega2;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_xyx_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_xyx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xyx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = 0.0F;
        D_r1_1 = zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0F;
        D_r2_1 = c3;
        D_r2_2 = -s3;
        D_r3_0 = 1.0F;
        D_r3_1 = -c2*zt1;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_xzx_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_xzx_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = D_c2_1*rates0;
        D_w0_2 = 0.0F;
        D_w1_0 = 0.0F;
        D_w1_1 = -c3*zt3;
        D_w1_2 = D_s3_2*rates1 - D_c3_2*zt4;
        D_w2_0 = 0.0F;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_xzx_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_xzx_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_xzx_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c2;
        D_w0_1 = 0.0F;
        D_w0_2 = 1.0F;
        D_w1_0 = -c3*s2;
        D_w1_1 = s3;
        D_w1_2 = 0.0F;
        D_w2_0 = s2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_xzx_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_xzx_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega1 = omega[1];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt10 = omega2*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega1;
        const float zt6 = zt4*zt5;
        const float zt7 = zt10;
        const float zt8 = 1.0F/dj;
        const float zt11 = D_s3_2*omega2*zt8;
        const float zt9 = D_c3_2*omega1*zt8;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega2 + D_s3_2*omega1;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_xzx_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_xzx_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_xzx_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = 0.0F;
        D_r1_1 = -zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0F;
        D_r2_1 = s3;
        D_r2_2 = c3;
        D_r3_0 = 1.0F;
        D_r3_1 = c2*zt1;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_yxy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_yxy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0F;
        D_w1_1 = D_c2_1*rates0;
        D_w1_2 = 0.0F;
        D_w2_0 = 0.0F;
        D_w2_1 = -c3*zt3;
        D_w2_2 = D_s3_2*rates1 - D_c3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_yxy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_yxy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yxy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = s2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0F;
        D_w1_0 = c2;
        D_w1_1 = 0.0F;
        D_w1_2 = 1.0F;
        D_w2_0 = -c3*s2;
        D_w2_1 = s3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_yxy_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_yxy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt10 = omega0*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega2;
        const float zt6 = zt4*zt5;
        const float zt7 = zt10;
        const float zt8 = 1.0F/dj;
        const float zt11 = D_s3_2*omega0*zt8;
        const float zt9 = D_c3_2*omega2*zt8;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega0 + D_s3_2*omega2;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_yxy_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_yxy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yxy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0F;
        D_r1_2 = -zt2;
        D_r2_0 = c3;
        D_r2_1 = 0.0F;
        D_r2_2 = s3;
        D_r3_0 = -c2*zt1;
        D_r3_1 = 1.0F;
        D_r3_2 = c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_yzy_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_yzy_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w1_0 = 0.0F;
        D_w1_1 = D_c2_1*rates0;
        D_w1_2 = 0.0F;
        D_w2_0 = 0.0F;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_yzy_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_yzy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_yzy_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = c3*s2;
        D_w0_1 = -s3;
        D_w0_2 = 0.0F;
        D_w1_0 = c2;
        D_w1_1 = 0.0F;
        D_w1_2 = 1.0F;
        D_w2_0 = s2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_yzy_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_yzy_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega2 = omega[2];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega0;
        const float zt6 = zt4*zt5;
        const float zt7 = omega2*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega0*zt9;
        const float zt11 = D_s3_2*omega2*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega2 - D_s3_2*omega0;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_yzy_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_yzy_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_yzy_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0F;
        D_r1_2 = zt2;
        D_r2_0 = -s3;
        D_r2_1 = 0.0F;
        D_r2_2 = c3;
        D_r3_0 = -c2*zt1;
        D_r3_1 = 1.0F;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_zxz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 2 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_zxz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0F;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w2_0 = 0.0F;
        D_w2_1 = D_c2_1*rates0;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_zxz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_zxz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zxz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = s2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0F;
        D_w1_0 = c3*s2;
        D_w1_1 = -s3;
        D_w1_2 = 0.0F;
        D_w2_0 = c2;
        D_w2_1 = 0.0F;
        D_w2_2 = 1.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_zxz_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 5 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_zxz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega1;
        const float zt6 = zt4*zt5;
        const float zt7 = omega0*s3;
        const float zt8 = zt4*zt7;
        const float zt9 = 1.0F/dj;
        const float zt10 = D_c3_2*omega1*zt9;
        const float zt11 = D_s3_2*omega0*zt9;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega0 - D_s3_2*omega1;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_zxz_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_zxz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 3 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zxz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = s3*zt0;
        const float zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0F;
        D_r2_0 = c3;
        D_r2_1 = -s3;
        D_r2_2 = 0.0F;
        D_r3_0 = -c2*zt1;
        D_r3_1 = -c2*zt2;
        D_r3_2 = 1.0F;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of euler_zyz_rates_to_omega with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = omega (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called
 * functions included).
 */
void att_euler_zyz_rates_to_omega_jacobian_angles_f32(const float angles[3], const float rates[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float rates0 = rates[0];
    const float rates1 = rates[1];
    const float zt0 = att__sin_f32(angles1);
    const float zt1 = att__cos_f32(angles2);
    const float zt2 = att__sin_f32(angles2);
    const float s2 = zt0;
    const float c3 = zt1;
    const float s3 = zt2;
    const float D_c2_1 = -zt0;
    const float D_s2_1 = att__cos_f32(angles1);
    const float D_c3_2 = -zt2;
    const float D_s3_2 = zt1;
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        const float zt3 = D_s2_1*rates0;
        const float zt4 = rates0*s2;
        D_w0_0 = 0.0F;
        D_w0_1 = -c3*zt3;
        D_w0_2 = D_s3_2*rates1 - D_c3_2*zt4;
        D_w1_0 = 0.0F;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0F;
        D_w2_1 = D_c2_1*rates0;
        D_w2_2 = 0.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of euler_zyz_rates_to_omega with respect to rates: J[i, j] = d out_i / d rates_j,
 * rows = omega (3) flattened row-major, columns = rates flattened row-major; d/drates in R^3.
 * Derived from euler_zyz_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 abs (worst-case path, called functions
 * included).
 */
void att_euler_zyz_rates_to_omega_jacobian_rates_f32(const float angles[3], const float rates[3], float J[9])
{
    (void)rates;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    float D_w0_0;
    float D_w0_1;
    float D_w0_2;
    float D_w1_0;
    float D_w1_1;
    float D_w1_2;
    float D_w2_0;
    float D_w2_1;
    float D_w2_2;
    if (fabsf(angles0) <= ATT_FINITE_F32) {  /* first angle finite */
        D_w0_0 = -c3*s2;
        D_w0_1 = s3;
        D_w0_2 = 0.0F;
        D_w1_0 = s2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0F;
        D_w2_0 = c2;
        D_w2_1 = 0.0F;
        D_w2_2 = 1.0F;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = NAN;
        D_w0_1 = NAN;
        D_w0_2 = NAN;
        D_w1_0 = NAN;
        D_w1_1 = NAN;
        D_w1_2 = NAN;
        D_w2_0 = NAN;
        D_w2_1 = NAN;
        D_w2_2 = NAN;
    }
    J[0] = D_w0_0;
    J[1] = D_w0_1;
    J[2] = D_w0_2;
    J[3] = D_w1_0;
    J[4] = D_w1_1;
    J[5] = D_w1_2;
    J[6] = D_w2_0;
    J[7] = D_w2_1;
    J[8] = D_w2_2;
}

/*
 * Jacobian of omega_to_euler_zyz_rates with respect to angles: J[i, j] = d out_i / d angles_j,
 * rows = rates (3) flattened row-major, columns = angles flattened row-major; d/dangles in R^3.
 * Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 21 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_euler_zyz_rates_jacobian_angles_f32(const float angles[3], const float omega[3], float J[9])
{
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float omega0 = omega[0];
    const float omega1 = omega[1];
    const float zt0 = att__cos_f32(angles1);
    const float zt1 = att__sin_f32(angles1);
    const float zt2 = att__cos_f32(angles2);
    const float zt3 = att__sin_f32(angles2);
    const float c2 = zt0;
    const float s2 = zt1;
    const float c3 = zt2;
    const float s3 = zt3;
    const float D_c2_1 = -zt1;
    const float D_s2_1 = zt0;
    const float D_c3_2 = -zt3;
    const float D_s3_2 = zt2;
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt10 = omega1*s3;
        const float zt4 = 1.0F/(dj*dj);
        const float zt5 = c3*omega0;
        const float zt6 = zt4*zt5;
        const float zt7 = zt10;
        const float zt8 = 1.0F/dj;
        const float zt11 = D_s3_2*omega1*zt8;
        const float zt9 = D_c3_2*omega0*zt8;
        D_r1_0 = 0.0F;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0F;
        D_r2_1 = 0.0F;
        D_r2_2 = D_c3_2*omega1 + D_s3_2*omega0;
        D_r3_0 = 0.0F;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of omega_to_euler_zyz_rates with respect to omega: J[i, j] = d out_i / d omega_j,
 * rows = rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_euler_zyz_rates's steps (same branches; Taylor arms with their own
 * derived series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 2 abs (worst-case path, called
 * functions included).
 */
void att_omega_to_euler_zyz_rates_jacobian_omega_f32(const float angles[3], const float omega[3], float J[9])
{
    (void)omega;
    const float angles0 = angles[0];
    const float angles1 = angles[1];
    const float angles2 = angles[2];
    const float c2 = att__cos_f32(angles1);
    const float s2 = att__sin_f32(angles1);
    const float c3 = att__cos_f32(angles2);
    const float s3 = att__sin_f32(angles2);
    const float dj = s2;
    float D_r1_0;
    float D_r1_1;
    float D_r1_2;
    float D_r2_0;
    float D_r2_1;
    float D_r2_2;
    float D_r3_0;
    float D_r3_1;
    float D_r3_2;
    if ((fabsf(angles0) <= ATT_FINITE_F32) && (fabsf(dj) > ATT_RATE_LOCK_F32)) {  /* regular */
        const float zt0 = 1.0F/dj;
        const float zt1 = c3*zt0;
        const float zt2 = s3*zt0;
        D_r1_0 = -zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0F;
        D_r2_0 = s3;
        D_r2_1 = c3;
        D_r2_2 = 0.0F;
        D_r3_0 = c2*zt1;
        D_r3_1 = -c2*zt2;
        D_r3_2 = 1.0F;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = NAN;
        D_r1_1 = NAN;
        D_r1_2 = NAN;
        D_r2_0 = NAN;
        D_r2_1 = NAN;
        D_r2_2 = NAN;
        D_r3_0 = NAN;
        D_r3_1 = NAN;
        D_r3_2 = NAN;
    }
    J[0] = D_r1_0;
    J[1] = D_r1_1;
    J[2] = D_r1_2;
    J[3] = D_r2_0;
    J[4] = D_r2_1;
    J[5] = D_r2_2;
    J[6] = D_r3_0;
    J[7] = D_r3_1;
    J[8] = D_r3_2;
}

/*
 * Jacobian of rpy_rates_to_omega with respect to rpy: J[i, j] = d out_i / d rpy_j, rows = omega
 * (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived from
 * rpy_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path,
 * called functions included).
 */
void att_rpy_rates_to_omega_jacobian_rpy_f32(const float rpy[3], const float rpy_rates[3], float J[9])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float rpy_rates0 = rpy_rates[0];
    const float rpy_rates1 = rpy_rates[1];
    const float rpy_rates2 = rpy_rates[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    const float in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    float out_J[9];
    att_euler_zyx_rates_to_omega_jacobian_angles_f32(in_angles, in_rates, out_J);
    J[0] = out_J[2];
    J[1] = out_J[1];
    J[2] = out_J[0];
    J[3] = out_J[5];
    J[4] = out_J[4];
    J[5] = out_J[3];
    J[6] = out_J[8];
    J[7] = out_J[7];
    J[8] = out_J[6];
}

/*
 * Jacobian of rpy_rates_to_omega with respect to rpy_rates: J[i, j] = d out_i / d rpy_rates_j,
 * rows = omega (3) flattened row-major, columns = rpy_rates flattened row-major; d/drpy_rates in
 * R^3. Derived from rpy_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 2 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path, called
 * functions included).
 */
void att_rpy_rates_to_omega_jacobian_rpy_rates_f32(const float rpy[3], const float rpy_rates[3], float J[9])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float rpy_rates0 = rpy_rates[0];
    const float rpy_rates1 = rpy_rates[1];
    const float rpy_rates2 = rpy_rates[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    const float in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    float out_J[9];
    att_euler_zyx_rates_to_omega_jacobian_rates_f32(in_angles, in_rates, out_J);
    J[0] = out_J[2];
    J[1] = out_J[1];
    J[2] = out_J[0];
    J[3] = out_J[5];
    J[4] = out_J[4];
    J[5] = out_J[3];
    J[6] = out_J[8];
    J[7] = out_J[7];
    J[8] = out_J[6];
}

/*
 * Jacobian of omega_to_rpy_rates with respect to rpy: J[i, j] = d out_i / d rpy_j, rows =
 * rpy_rates (3) flattened row-major, columns = rpy flattened row-major; d/drpy in R^3. Derived
 * from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived series).
 * NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 4 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_omega_to_rpy_rates_jacobian_rpy_f32(const float rpy[3], const float omega[3], float J[9])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_J[9];
    att_omega_to_euler_zyx_rates_jacobian_angles_f32(in_angles, omega, out_J);
    J[0] = out_J[8];
    J[1] = out_J[7];
    J[2] = out_J[6];
    J[3] = out_J[5];
    J[4] = out_J[4];
    J[5] = out_J[3];
    J[6] = out_J[2];
    J[7] = out_J[1];
    J[8] = out_J[0];
}

/*
 * Jacobian of omega_to_rpy_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * rpy_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_rpy_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 1 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_rpy_rates_jacobian_omega_f32(const float rpy[3], const float omega[3], float J[9])
{
    const float rpy0 = rpy[0];
    const float rpy1 = rpy[1];
    const float rpy2 = rpy[2];
    const float in_angles[3] = {rpy2, rpy1, rpy0};
    float out_J[9];
    att_omega_to_euler_zyx_rates_jacobian_omega_f32(in_angles, omega, out_J);
    J[0] = out_J[6];
    J[1] = out_J[7];
    J[2] = out_J[8];
    J[3] = out_J[3];
    J[4] = out_J[4];
    J[5] = out_J[5];
    J[6] = out_J[0];
    J[7] = out_J[1];
    J[8] = out_J[2];
}

/*
 * Jacobian of att_rates_to_omega with respect to att: J[i, j] = d out_i / d att_j, rows = omega
 * (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived from
 * att_rates_to_omega's steps (same branches; Taylor arms with their own derived series).
 * Operations: 9 mul, 2 add, 3 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path,
 * called functions included).
 */
void att_att_rates_to_omega_jacobian_att_f32(const float att[3], const float att_rates[3], float J[9])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float att_rates0 = att_rates[0];
    const float att_rates1 = att_rates[1];
    const float att_rates2 = att_rates[2];
    const float in_angles[3] = {att2, att0, att1};
    const float in_rates[3] = {att_rates2, att_rates0, att_rates1};
    float out_J[9];
    att_euler_zxy_rates_to_omega_jacobian_angles_f32(in_angles, in_rates, out_J);
    J[0] = out_J[1];
    J[1] = out_J[2];
    J[2] = out_J[0];
    J[3] = out_J[4];
    J[4] = out_J[5];
    J[5] = out_J[3];
    J[6] = out_J[7];
    J[7] = out_J[8];
    J[8] = out_J[6];
}

/*
 * Jacobian of att_rates_to_omega with respect to att_rates: J[i, j] = d out_i / d att_rates_j,
 * rows = omega (3) flattened row-major, columns = att_rates flattened row-major; d/datt_rates in
 * R^3. Derived from att_rates_to_omega's steps (same branches; Taylor arms with their own
 * derived series).
 * Operations: 2 mul, 1 neg, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path, called
 * functions included).
 */
void att_att_rates_to_omega_jacobian_att_rates_f32(const float att[3], const float att_rates[3], float J[9])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float att_rates0 = att_rates[0];
    const float att_rates1 = att_rates[1];
    const float att_rates2 = att_rates[2];
    const float in_angles[3] = {att2, att0, att1};
    const float in_rates[3] = {att_rates2, att_rates0, att_rates1};
    float out_J[9];
    att_euler_zxy_rates_to_omega_jacobian_rates_f32(in_angles, in_rates, out_J);
    J[0] = out_J[1];
    J[1] = out_J[2];
    J[2] = out_J[0];
    J[3] = out_J[4];
    J[4] = out_J[5];
    J[5] = out_J[3];
    J[6] = out_J[7];
    J[7] = out_J[8];
    J[8] = out_J[6];
}

/*
 * Jacobian of omega_to_att_rates with respect to att: J[i, j] = d out_i / d att_j, rows =
 * att_rates (3) flattened row-major, columns = att flattened row-major; d/datt in R^3. Derived
 * from omega_to_att_rates's steps (same branches; Taylor arms with their own derived series).
 * NaN at gimbal lock (the derivative does not exist there).
 * Operations: 20 mul, 7 add, 2 neg, 2 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_omega_to_att_rates_jacobian_att_f32(const float att[3], const float omega[3], float J[9])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float in_angles[3] = {att2, att0, att1};
    float out_J[9];
    att_omega_to_euler_zxy_rates_jacobian_angles_f32(in_angles, omega, out_J);
    J[0] = out_J[4];
    J[1] = out_J[5];
    J[2] = out_J[3];
    J[3] = out_J[7];
    J[4] = out_J[8];
    J[5] = out_J[6];
    J[6] = out_J[1];
    J[7] = out_J[2];
    J[8] = out_J[0];
}

/*
 * Jacobian of omega_to_att_rates with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * att_rates (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3.
 * Derived from omega_to_att_rates's steps (same branches; Taylor arms with their own derived
 * series). NaN at gimbal lock (the derivative does not exist there).
 * Operations: 4 mul, 2 neg, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_att_rates_jacobian_omega_f32(const float att[3], const float omega[3], float J[9])
{
    const float att0 = att[0];
    const float att1 = att[1];
    const float att2 = att[2];
    const float in_angles[3] = {att2, att0, att1};
    float out_J[9];
    att_omega_to_euler_zxy_rates_jacobian_omega_f32(in_angles, omega, out_J);
    J[0] = out_J[3];
    J[1] = out_J[4];
    J[2] = out_J[5];
    J[3] = out_J[6];
    J[4] = out_J[7];
    J[5] = out_J[8];
    J[6] = out_J[0];
    J[7] = out_J[1];
    J[8] = out_J[2];
}

/*
 * Jacobian of rotvec_derivative with respect to phi: J[i, j] = d out_i / d phi_j, rows = phi_dot
 * (3) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 83 mul, 61 add, 3 neg, 7 div, 2 sqrt, 2 trans, 2 cmp, 2 branch (worst-case path,
 * called functions included).
 */
void att_rotvec_derivative_jacobian_phi_f32(const float phi[3], const float omega[3], float J[9])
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
    const float D_t2_0 = 2.0F*phi0;
    const float D_t2_1 = 2.0F*phi1;
    const float D_t2_2 = 2.0F*phi2;
    const float D_cx_2 = -omega1;
    const float D_cy_0 = -omega2;
    const float D_cz_1 = -omega0;
    float dc;
    if (t2 < ATT_BORTZ_SMALL_F32) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.9535176e-23F*t2 + 3.534707e-21F) + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else {  /* closed form */
        const float zt0 = 0.5F*sqrtf(t2);
        dc = (1.0F - zt0/tanf(zt0))/t2;
    }
    float D_dc_0;
    float D_dc_1;
    float D_dc_2;
    if (t2 < ATT_BORTZ_SMALL_F32) {  /* Taylor */
        const float zt1 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.266191e-28F*t2 + 2.328276e-26F) + 8.617186e-25F) + 3.1751336e-23F) + 1.1639572e-21F) + 4.2416484e-20F) + 1.5349911e-18F) + 5.5090027e-17F) + 1.9573818e-15F) + 6.86885e-14F) + 2.3727762e-12F) + 8.029522e-11F) + 2.642095e-09F) + 8.3507025e-08F) + 2.4801586e-06F) + 6.613757e-05F) + 0.0013888889F;
        D_dc_0 = D_t2_0*zt1;
        D_dc_1 = D_t2_1*zt1;
        D_dc_2 = D_t2_2*zt1;
    } else {  /* closed form */
        const float zt2 = sqrtf(t2);
        const float zt3 = 0.5F*zt2;
        const float zt4 = tanf(zt3);
        const float zt5 = 1.0F/zt4;
        const float zt6 = zt4*zt4;
        const float zt7 = (0.125F*(zt6 + 1.0F)/zt6 - 0.25F*zt5/zt2)/t2 - (1.0F - zt3*zt5)/(t2*t2);
        D_dc_0 = D_t2_0*zt7;
        D_dc_1 = D_t2_1*zt7;
        D_dc_2 = D_t2_2*zt7;
    }
    const float zt8 = dc*phi1;
    const float zt9 = dc*phi2;
    const float zt10 = cz*phi1 - cy*phi2;
    const float zt11 = cz*dc;
    const float zt12 = cy*dc;
    const float zt13 = dc*phi0;
    const float zt14 = cx*phi2 - cz*phi0;
    const float zt15 = cx*dc;
    const float zt16 = cy*phi0 - cx*phi1;
    J[0] = D_dc_0*zt10 + omega1*zt8 - D_cy_0*zt9;
    J[1] = D_cz_1*zt8 + D_dc_1*zt10 + 0.5F*omega2 + zt11;
    J[2] = 0.5F*D_cx_2 + D_dc_2*zt10 - omega0*zt9 - zt12;
    J[3] = 0.5F*D_cy_0 + D_dc_0*zt14 - omega1*zt13 - zt11;
    J[4] = D_dc_1*zt14 + omega2*zt9 - D_cz_1*zt13;
    J[5] = D_cx_2*zt9 + D_dc_2*zt14 + 0.5F*omega0 + zt15;
    J[6] = D_cy_0*zt13 + D_dc_0*zt16 + 0.5F*omega1 + zt12;
    J[7] = 0.5F*D_cz_1 + D_dc_1*zt16 - omega2*zt8 - zt15;
    J[8] = D_dc_2*zt16 + omega0*zt13 - D_cx_2*zt8;
}

/*
 * Jacobian of rotvec_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * phi_dot (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 40 mul, 27 add, 3 neg, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch (worst-case path,
 * called functions included).
 */
void att_rotvec_derivative_jacobian_omega_f32(const float phi[3], const float omega[3], float J[9])
{
    (void)omega;
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float D_cx_1 = -phi2;
    const float D_cy_2 = -phi0;
    const float D_cz_0 = -phi1;
    float dc;
    if (t2 < ATT_BORTZ_SMALL_F32) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.9535176e-23F*t2 + 3.534707e-21F) + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else {  /* closed form */
        const float zt0 = 0.5F*sqrtf(t2);
        dc = (1.0F - zt0/tanf(zt0))/t2;
    }
    const float zt1 = dc*phi1;
    const float zt2 = dc*phi2;
    const float zt3 = dc*phi0;
    J[0] = D_cz_0*zt1 + 1.0F - dc*phi2*phi2;
    J[1] = 0.5F*D_cx_1 + phi0*zt1;
    J[2] = 0.5F*phi1 - D_cy_2*zt2;
    J[3] = 0.5F*phi2 - D_cz_0*zt3;
    J[4] = D_cx_1*zt2 + 1.0F - dc*phi0*phi0;
    J[5] = 0.5F*D_cy_2 + phi2*zt1;
    J[6] = 0.5F*D_cz_0 + phi0*zt2;
    J[7] = 0.5F*phi0 - D_cx_1*zt1;
    J[8] = D_cy_2*zt3 + 1.0F - dc*phi1*phi1;
}

/*
 * Jacobian of coning_rotvec_n1 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived
 * from coning_rotvec_n1's steps (same branches; Taylor arms with their own derived series).
 * Operations: none (worst-case path, called functions included).
 */
void att_coning_rotvec_n1_jacobian_f32(const float dtheta[3], float J[9])
{
    (void)dtheta;
    J[0] = 1.0F;
    J[1] = 0.0F;
    J[2] = 0.0F;
    J[3] = 0.0F;
    J[4] = 1.0F;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = 0.0F;
    J[8] = 1.0F;
}

/*
 * Jacobian of coning_rotvec_n2 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^6. Derived
 * from coning_rotvec_n2's steps (same branches; Taylor arms with their own derived series).
 * Operations: 6 mul, 6 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n2_jacobian_f32(const float dtheta[6], float J[18])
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
    const float zt0 = 0.6666667F*dtheta12;
    const float zt1 = 0.6666667F*dtheta11;
    const float zt2 = 0.6666667F*dtheta10;
    J[0] = 1.0F;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0F;
    J[4] = -cz;
    J[5] = cy;
    J[6] = -zt0;
    J[7] = 1.0F;
    J[8] = zt2;
    J[9] = cz;
    J[10] = 1.0F;
    J[11] = -cx;
    J[12] = zt1;
    J[13] = -zt2;
    J[14] = 1.0F;
    J[15] = -cy;
    J[16] = cx;
    J[17] = 1.0F;
}

/*
 * Jacobian of coning_rotvec_n3 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^9. Derived
 * from coning_rotvec_n3's steps (same branches; Taylor arms with their own derived series).
 * Operations: 12 mul, 3 add, 9 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n3_jacobian_f32(const float dtheta[9], float J[27])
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
    const float zt0 = 0.45F*dtheta22;
    const float zt1 = 0.45F*dtheta21;
    const float zt2 = 1.35F*dtheta22;
    const float zt3 = 1.35F*dtheta21;
    const float zt4 = 0.45F*dtheta20;
    const float zt5 = 1.35F*dtheta20;
    J[0] = 1.0F;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0F;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0F;
    J[7] = -cz;
    J[8] = cy;
    J[9] = -zt0;
    J[10] = 1.0F;
    J[11] = zt4;
    J[12] = -zt2;
    J[13] = 1.0F;
    J[14] = zt5;
    J[15] = cz;
    J[16] = 1.0F;
    J[17] = -cx;
    J[18] = zt1;
    J[19] = -zt4;
    J[20] = 1.0F;
    J[21] = zt3;
    J[22] = -zt5;
    J[23] = 1.0F;
    J[24] = -cy;
    J[25] = cx;
    J[26] = 1.0F;
}

/*
 * Jacobian of coning_rotvec_n4 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^12. Derived
 * from coning_rotvec_n4's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 6 add, 12 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n4_jacobian_f32(const float dtheta[12], float J[36])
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
    const float zt0 = 0.51428574F*dtheta32;
    const float zt1 = 0.51428574F*dtheta31;
    const float zt2 = 0.8761905F*dtheta32;
    const float zt3 = 0.8761905F*dtheta31;
    const float zt4 = 2.0380952F*dtheta32;
    const float zt5 = 2.0380952F*dtheta31;
    const float zt6 = 0.51428574F*dtheta30;
    const float zt7 = 0.8761905F*dtheta30;
    const float zt8 = 2.0380952F*dtheta30;
    J[0] = 1.0F;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0F;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0F;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0F;
    J[10] = -cz;
    J[11] = cy;
    J[12] = -zt0;
    J[13] = 1.0F;
    J[14] = zt6;
    J[15] = -zt2;
    J[16] = 1.0F;
    J[17] = zt7;
    J[18] = -zt4;
    J[19] = 1.0F;
    J[20] = zt8;
    J[21] = cz;
    J[22] = 1.0F;
    J[23] = -cx;
    J[24] = zt1;
    J[25] = -zt6;
    J[26] = 1.0F;
    J[27] = zt3;
    J[28] = -zt7;
    J[29] = 1.0F;
    J[30] = zt5;
    J[31] = -zt8;
    J[32] = 1.0F;
    J[33] = -cy;
    J[34] = cx;
    J[35] = 1.0F;
}

/*
 * Jacobian of coning_rotvec_n5 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^15. Derived
 * from coning_rotvec_n5's steps (same branches; Taylor arms with their own derived series).
 * Operations: 24 mul, 9 add, 15 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n5_jacobian_f32(const float dtheta[15], float J[45])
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
    const float zt0 = 0.49603173F*dtheta42;
    const float zt1 = 0.49603173F*dtheta41;
    const float zt2 = 1.0416666F*dtheta42;
    const float zt3 = 1.0416666F*dtheta41;
    const float zt4 = 1.2896825F*dtheta42;
    const float zt5 = 1.2896825F*dtheta41;
    const float zt6 = 2.7281747F*dtheta42;
    const float zt7 = 2.7281747F*dtheta41;
    const float zt8 = 0.49603173F*dtheta40;
    const float zt9 = 1.0416666F*dtheta40;
    const float zt10 = 1.2896825F*dtheta40;
    const float zt11 = 2.7281747F*dtheta40;
    J[0] = 1.0F;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0F;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0F;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0F;
    J[10] = zt6;
    J[11] = -zt7;
    J[12] = 1.0F;
    J[13] = -cz;
    J[14] = cy;
    J[15] = -zt0;
    J[16] = 1.0F;
    J[17] = zt8;
    J[18] = -zt2;
    J[19] = 1.0F;
    J[20] = zt9;
    J[21] = -zt4;
    J[22] = 1.0F;
    J[23] = zt10;
    J[24] = -zt6;
    J[25] = 1.0F;
    J[26] = zt11;
    J[27] = cz;
    J[28] = 1.0F;
    J[29] = -cx;
    J[30] = zt1;
    J[31] = -zt8;
    J[32] = 1.0F;
    J[33] = zt3;
    J[34] = -zt9;
    J[35] = 1.0F;
    J[36] = zt5;
    J[37] = -zt10;
    J[38] = 1.0F;
    J[39] = zt7;
    J[40] = -zt11;
    J[41] = 1.0F;
    J[42] = -cy;
    J[43] = cx;
    J[44] = 1.0F;
}

/*
 * Jacobian of coning_rotvec_n6 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^18. Derived
 * from coning_rotvec_n6's steps (same branches; Taylor arms with their own derived series).
 * Operations: 30 mul, 12 add, 18 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n6_jacobian_f32(const float dtheta[18], float J[54])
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
    const float zt0 = 0.50108224F*dtheta52;
    const float zt1 = 0.50108224F*dtheta51;
    const float zt2 = 0.9865801F*dtheta52;
    const float zt3 = 0.9865801F*dtheta51;
    const float zt4 = 1.5792208F*dtheta52;
    const float zt5 = 1.5792208F*dtheta51;
    const float zt6 = 1.695671F*dtheta52;
    const float zt7 = 1.695671F*dtheta51;
    const float zt8 = 3.419264F*dtheta52;
    const float zt9 = 3.419264F*dtheta51;
    const float zt10 = 0.50108224F*dtheta50;
    const float zt11 = 0.9865801F*dtheta50;
    const float zt12 = 1.5792208F*dtheta50;
    const float zt13 = 1.695671F*dtheta50;
    const float zt14 = 3.419264F*dtheta50;
    J[0] = 1.0F;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0F;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0F;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0F;
    J[10] = zt6;
    J[11] = -zt7;
    J[12] = 1.0F;
    J[13] = zt8;
    J[14] = -zt9;
    J[15] = 1.0F;
    J[16] = -cz;
    J[17] = cy;
    J[18] = -zt0;
    J[19] = 1.0F;
    J[20] = zt10;
    J[21] = -zt2;
    J[22] = 1.0F;
    J[23] = zt11;
    J[24] = -zt4;
    J[25] = 1.0F;
    J[26] = zt12;
    J[27] = -zt6;
    J[28] = 1.0F;
    J[29] = zt13;
    J[30] = -zt8;
    J[31] = 1.0F;
    J[32] = zt14;
    J[33] = cz;
    J[34] = 1.0F;
    J[35] = -cx;
    J[36] = zt1;
    J[37] = -zt10;
    J[38] = 1.0F;
    J[39] = zt3;
    J[40] = -zt11;
    J[41] = 1.0F;
    J[42] = zt5;
    J[43] = -zt12;
    J[44] = 1.0F;
    J[45] = zt7;
    J[46] = -zt13;
    J[47] = 1.0F;
    J[48] = zt9;
    J[49] = -zt14;
    J[50] = 1.0F;
    J[51] = -cy;
    J[52] = cx;
    J[53] = 1.0F;
}

/*
 * Jacobian of so3_right_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jr (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian's steps (same branches; Taylor arms with their own derived series).
 * Operations: 96 mul, 69 add, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch (worst-case path, called
 * functions included).
 */
void att_so3_right_jacobian_jacobian_f32(const float phi[3], float J[27])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float D_t2_0 = 2.0F*phi0;
    const float D_t2_1 = 2.0F*phi1;
    const float D_t2_2 = 2.0F*phi2;
    const float tn = sqrtf(t2);
    float a;
    float b;
    if (t2 < ATT_JR_SMALL_F32) {  /* Taylor */
        a = t2*(0.0013888889F*t2 - 0.041666668F) + 0.5F;
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F) + 0.16666667F;
    } else if (t2 < ATT_JR_SERIES_F32) {  /* closed form, Taylor */
        a = 2.0F*att__sin_f32(0.5F*tn)*att__sin_f32(0.5F*tn)/(tn*tn);
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F) + 0.16666667F;
    } else {  /* closed form */
        a = 2.0F*att__sin_f32(0.5F*tn)*att__sin_f32(0.5F*tn)/(tn*tn);
        b = (tn - att__sin_f32(tn))/(tn*tn*tn);
    }
    float D_s_0;
    float D_s_1;
    float D_s_2;
    float D_a_0;
    float D_a_1;
    float D_a_2;
    float D_b_0;
    float D_b_1;
    float D_b_2;
    if (t2 < ATT_JR_SMALL_F32) {  /* Taylor */
        const float zt0 = t2*(0.016666668F - 0.0005952381F*t2) - 0.16666667F;
        const float zt1 = t2*(0.0027777778F - 7.4404765e-05F*t2) - 0.041666668F;
        const float zt2 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.576508e-17F - 1.7615647e-19F*t2) - 1.96802e-14F) + 4.588298e-12F) - 8.029522e-10F) + 1.0020843e-07F) - 8.267196e-06F) + 0.0003968254F) - 0.008333334F;
        D_s_0 = D_t2_0*zt0;
        D_s_1 = D_t2_1*zt0;
        D_s_2 = D_t2_2*zt0;
        D_a_0 = D_t2_0*zt1;
        D_a_1 = D_t2_1*zt1;
        D_a_2 = D_t2_2*zt1;
        D_b_0 = D_t2_0*zt2;
        D_b_1 = D_t2_1*zt2;
        D_b_2 = D_t2_2*zt2;
    } else if (t2 < ATT_JR_SERIES_F32) {  /* closed form, Taylor */
        const float zt3 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.576508e-17F - 1.7615647e-19F*t2) - 1.96802e-14F) + 4.588298e-12F) - 8.029522e-10F) + 1.0020843e-07F) - 8.267196e-06F) + 0.0003968254F) - 0.008333334F;
        const float zt4 = -0.16666667F - t2*zt3 - t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.220635e-18F*t2 - 2.8114574e-15F) + 7.6471636e-13F) - 1.6059044e-10F) + 2.5052108e-08F) - 2.7557319e-06F) + 0.0001984127F) - 0.008333334F);
        const float zt5 = 0.5F*tn;
        const float zt6 = att__sin_f32(zt5);
        const float zt7 = zt5*(2.0F*zt6*att__cos_f32(zt5)/(tn*tn) - 4.0F*zt6*zt6/(tn*tn*tn))/t2;
        D_s_0 = D_t2_0*zt4;
        D_s_1 = D_t2_1*zt4;
        D_s_2 = D_t2_2*zt4;
        D_a_0 = D_t2_0*zt7;
        D_a_1 = D_t2_1*zt7;
        D_a_2 = D_t2_2*zt7;
        D_b_0 = D_t2_0*zt3;
        D_b_1 = D_t2_1*zt3;
        D_b_2 = D_t2_2*zt3;
    } else {  /* closed form */
        const float zt8 = att__cos_f32(tn);
        const float zt9 = att__sin_f32(tn);
        const float zt10 = 1.0F/(tn*tn);
        const float zt11 = 0.5F*tn;
        const float zt12 = zt11/t2;
        const float zt13 = zt12*(zt8/tn - zt10*zt9);
        const float zt14 = 1.0F/(tn*tn*tn);
        const float zt15 = att__sin_f32(zt11);
        const float zt16 = zt12*(2.0F*zt10*zt15*att__cos_f32(zt11) - 4.0F*zt14*zt15*zt15);
        const float zt17 = zt12*(zt14*(1.0F - zt8) - 3.0F*(tn - zt9)/(tn*tn*tn*tn));
        D_s_0 = D_t2_0*zt13;
        D_s_1 = D_t2_1*zt13;
        D_s_2 = D_t2_2*zt13;
        D_a_0 = D_t2_0*zt16;
        D_a_1 = D_t2_1*zt16;
        D_a_2 = D_t2_2*zt16;
        D_b_0 = D_t2_0*zt17;
        D_b_1 = D_t2_1*zt17;
        D_b_2 = D_t2_2*zt17;
    }
    const float zt42 = phi0*phi1;
    const float zt43 = phi0*phi2;
    const float zt44 = phi1*phi2;
    const float zt18 = b*phi0;
    const float zt19 = phi0*phi0;
    const float zt20 = D_a_0*phi2;
    const float zt21 = b*phi1;
    const float zt22 = zt42;
    const float zt23 = D_b_0*zt22 + zt21;
    const float zt24 = D_a_1*phi2;
    const float zt25 = D_b_1*zt22 + zt18;
    const float zt26 = D_a_2*phi2 + a;
    const float zt27 = D_a_0*phi1;
    const float zt28 = b*phi2;
    const float zt29 = zt43;
    const float zt30 = D_b_0*zt29 + zt28;
    const float zt31 = D_a_1*phi1 + a;
    const float zt32 = D_a_2*phi1;
    const float zt33 = D_b_2*zt29 + zt18;
    const float zt34 = phi1*phi1;
    const float zt35 = zt44;
    const float zt36 = D_a_0*phi0 + a;
    const float zt37 = D_a_1*phi0;
    const float zt38 = D_b_1*zt35 + zt28;
    const float zt39 = D_a_2*phi0;
    const float zt40 = D_b_2*zt35 + zt21;
    const float zt41 = phi2*phi2;
    J[0] = D_b_0*zt19 + D_s_0 + 2.0F*zt18;
    J[1] = D_b_1*zt19 + D_s_1;
    J[2] = D_b_2*zt19 + D_s_2;
    J[3] = zt20 + zt23;
    J[4] = zt24 + zt25;
    J[5] = D_b_2*zt22 + zt26;
    J[6] = zt30 - zt27;
    J[7] = D_b_1*zt43 - zt31;
    J[8] = zt33 - zt32;
    J[9] = zt23 - zt20;
    J[10] = zt25 - zt24;
    J[11] = D_b_2*zt42 - zt26;
    J[12] = D_b_0*zt34 + D_s_0;
    J[13] = D_b_1*zt34 + D_s_1 + 2.0F*zt21;
    J[14] = D_b_2*zt34 + D_s_2;
    J[15] = D_b_0*zt35 + zt36;
    J[16] = zt37 + zt38;
    J[17] = zt39 + zt40;
    J[18] = zt27 + zt30;
    J[19] = D_b_1*zt29 + zt31;
    J[20] = zt32 + zt33;
    J[21] = D_b_0*zt44 - zt36;
    J[22] = zt38 - zt37;
    J[23] = zt40 - zt39;
    J[24] = D_b_0*zt41 + D_s_0;
    J[25] = D_b_1*zt41 + D_s_1;
    J[26] = D_b_2*zt41 + D_s_2 + 2.0F*zt28;
}

/*
 * Jacobian of so3_left_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian's steps (same branches; Taylor arms with their own derived series).
 * Operations: 96 mul, 69 add, 30 neg, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included).
 */
void att_so3_left_jacobian_jacobian_f32(const float phi[3], float J[27])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float in_phi[3] = {-phi0, -phi1, -phi2};
    float out_J[27];
    att_so3_right_jacobian_jacobian_f32(in_phi, out_J);
    const float D_j0_0 = -out_J[0];
    const float D_j0_1 = -out_J[1];
    const float D_j0_2 = -out_J[2];
    const float D_j1_0 = -out_J[3];
    const float D_j1_1 = -out_J[4];
    const float D_j1_2 = -out_J[5];
    const float D_j2_0 = -out_J[6];
    const float D_j2_1 = -out_J[7];
    const float D_j2_2 = -out_J[8];
    const float D_j3_0 = -out_J[9];
    const float D_j3_1 = -out_J[10];
    const float D_j3_2 = -out_J[11];
    const float D_j4_0 = -out_J[12];
    const float D_j4_1 = -out_J[13];
    const float D_j4_2 = -out_J[14];
    const float D_j5_0 = -out_J[15];
    const float D_j5_1 = -out_J[16];
    const float D_j5_2 = -out_J[17];
    const float D_j6_0 = -out_J[18];
    const float D_j6_1 = -out_J[19];
    const float D_j6_2 = -out_J[20];
    const float D_j7_0 = -out_J[21];
    const float D_j7_1 = -out_J[22];
    const float D_j7_2 = -out_J[23];
    const float D_j8_0 = -out_J[24];
    const float D_j8_1 = -out_J[25];
    const float D_j8_2 = -out_J[26];
    J[0] = D_j0_0;
    J[1] = D_j0_1;
    J[2] = D_j0_2;
    J[3] = D_j1_0;
    J[4] = D_j1_1;
    J[5] = D_j1_2;
    J[6] = D_j2_0;
    J[7] = D_j2_1;
    J[8] = D_j2_2;
    J[9] = D_j3_0;
    J[10] = D_j3_1;
    J[11] = D_j3_2;
    J[12] = D_j4_0;
    J[13] = D_j4_1;
    J[14] = D_j4_2;
    J[15] = D_j5_0;
    J[16] = D_j5_1;
    J[17] = D_j5_2;
    J[18] = D_j6_0;
    J[19] = D_j6_1;
    J[20] = D_j6_2;
    J[21] = D_j7_0;
    J[22] = D_j7_1;
    J[23] = D_j7_2;
    J[24] = D_j8_0;
    J[25] = D_j8_1;
    J[26] = D_j8_2;
}

/*
 * Jacobian of so3_right_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * Jr_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 * Operations: 78 mul, 62 add, 1 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch (worst-case path,
 * called functions included).
 */
void att_so3_right_jacobian_inv_jacobian_f32(const float phi[3], float J[27])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const float D_t2_0 = 2.0F*phi0;
    const float D_t2_1 = 2.0F*phi1;
    const float D_t2_2 = 2.0F*phi2;
    const float tn = sqrtf(t2);
    float c;
    if (t2 < ATT_JRINV_SMALL_F32) {  /* Taylor */
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else if (t2 < ATT_JRINV_SERIES_F32) {  /* closed form, Taylor */
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F) + 2.1748687e-16F) + 8.586062e-15F) + 3.3896803e-13F) + 1.3382536e-11F) + 5.2841903e-10F) + 2.0876756e-08F) + 8.267196e-07F) + 3.3068784e-05F) + 0.0013888889F) + 0.083333336F;
    } else {  /* closed form */
        const float zt0 = 0.5F*tn;
        c = (1.0F - zt0/tanf(zt0))/(tn*tn);
    }
    float D_g_0;
    float D_g_1;
    float D_g_2;
    float D_c_0;
    float D_c_1;
    float D_c_2;
    if (t2 < ATT_JRINV_SMALL_F32) {  /* Taylor */
        const float zt1 = t2*(-0.0027777778F - 9.920635e-05F*t2) - 0.083333336F;
        const float zt2 = t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F;
        const float zt3 = t2*zt2 + 2.1748687e-16F;
        const float zt4 = t2*zt3 + 8.586062e-15F;
        const float zt5 = t2*zt4 + 3.3896803e-13F;
        const float zt6 = t2*zt5 + 1.3382536e-11F;
        const float zt7 = t2*zt6 + 5.2841903e-10F;
        const float zt8 = t2*zt7 + 2.0876756e-08F;
        const float zt9 = t2*zt8 + 8.267196e-07F;
        const float zt10 = t2*zt9 + 3.3068784e-05F;
        const float zt11 = t2*zt10 + t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(7.069414e-21F*t2 + 1.3954465e-19F) + zt2) + zt3) + zt4) + zt5) + zt6) + zt7) + zt8) + zt9) + zt10) + 0.0013888889F;
        D_g_0 = D_t2_0*zt1;
        D_g_1 = D_t2_1*zt1;
        D_g_2 = D_t2_2*zt1;
        D_c_0 = D_t2_0*zt11;
        D_c_1 = D_t2_1*zt11;
        D_c_2 = D_t2_2*zt11;
    } else if (t2 < ATT_JRINV_SERIES_F32) {  /* closed form, Taylor */
        const float zt12 = t2*(3.534707e-21F*t2 + 1.3954465e-19F) + 5.509003e-18F;
        const float zt13 = t2*zt12 + 2.1748687e-16F;
        const float zt14 = t2*zt13 + 8.586062e-15F;
        const float zt15 = t2*zt14 + 3.3896803e-13F;
        const float zt16 = t2*zt15 + 1.3382536e-11F;
        const float zt17 = t2*zt16 + 5.2841903e-10F;
        const float zt18 = t2*zt17 + 2.0876756e-08F;
        const float zt19 = t2*zt18 + 8.267196e-07F;
        const float zt20 = t2*zt19 + 3.3068784e-05F;
        const float zt21 = t2*zt20 + 0.0013888889F;
        const float zt22 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(7.069414e-21F*t2 + 1.3954465e-19F) + zt12) + zt13) + zt14) + zt15) + zt16) + zt17) + zt18) + zt19) + zt20) + zt21;
        const float zt23 = -0.083333336F - t2*zt21 - t2*zt22;
        D_g_0 = D_t2_0*zt23;
        D_g_1 = D_t2_1*zt23;
        D_g_2 = D_t2_2*zt23;
        D_c_0 = D_t2_0*zt22;
        D_c_1 = D_t2_1*zt22;
        D_c_2 = D_t2_2*zt22;
    } else {  /* closed form */
        const float zt24 = 0.5F*tn;
        const float zt25 = tanf(zt24);
        const float zt26 = 1.0F/zt25;
        const float zt27 = zt25*zt25;
        const float zt28 = zt24*(-0.5F - 0.5F*zt27)/zt27 + 0.5F*zt26;
        const float zt29 = zt24/t2;
        const float zt30 = zt28*zt29;
        const float zt31 = zt29*(-zt28/(tn*tn) - 2.0F*(1.0F - zt24*zt26)/(tn*tn*tn));
        D_g_0 = D_t2_0*zt30;
        D_g_1 = D_t2_1*zt30;
        D_g_2 = D_t2_2*zt30;
        D_c_0 = D_t2_0*zt31;
        D_c_1 = D_t2_1*zt31;
        D_c_2 = D_t2_2*zt31;
    }
    const float zt32 = c*phi0;
    const float zt33 = phi0*phi0;
    const float zt34 = c*phi1;
    const float zt35 = phi0*phi1;
    const float zt36 = D_c_0*zt35 + zt34;
    const float zt37 = D_c_1*zt35 + zt32;
    const float zt38 = D_c_2*zt35;
    const float zt39 = c*phi2;
    const float zt40 = phi0*phi2;
    const float zt41 = D_c_0*zt40 + zt39;
    const float zt42 = D_c_1*zt40;
    const float zt43 = D_c_2*zt40 + zt32;
    const float zt44 = phi1*phi1;
    const float zt45 = phi1*phi2;
    const float zt46 = D_c_0*zt45;
    const float zt47 = D_c_1*zt45 + zt39;
    const float zt48 = D_c_2*zt45 + zt34;
    const float zt49 = phi2*phi2;
    J[0] = D_c_0*zt33 + D_g_0 + 2.0F*zt32;
    J[1] = D_c_1*zt33 + D_g_1;
    J[2] = D_c_2*zt33 + D_g_2;
    J[3] = zt36;
    J[4] = zt37;
    J[5] = zt38 - 0.5F;
    J[6] = zt41;
    J[7] = zt42 + 0.5F;
    J[8] = zt43;
    J[9] = zt36;
    J[10] = zt37;
    J[11] = zt38 + 0.5F;
    J[12] = D_c_0*zt44 + D_g_0;
    J[13] = D_c_1*zt44 + D_g_1 + 2.0F*zt34;
    J[14] = D_c_2*zt44 + D_g_2;
    J[15] = zt46 - 0.5F;
    J[16] = zt47;
    J[17] = zt48;
    J[18] = zt41;
    J[19] = zt42 - 0.5F;
    J[20] = zt43;
    J[21] = zt46 + 0.5F;
    J[22] = zt47;
    J[23] = zt48;
    J[24] = D_c_0*zt49 + D_g_0;
    J[25] = D_c_1*zt49 + D_g_1;
    J[26] = D_c_2*zt49 + D_g_2 + 2.0F*zt39;
}

/*
 * Jacobian of so3_left_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * Jl_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 * Operations: 78 mul, 62 add, 31 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included).
 */
void att_so3_left_jacobian_inv_jacobian_f32(const float phi[3], float J[27])
{
    const float phi0 = phi[0];
    const float phi1 = phi[1];
    const float phi2 = phi[2];
    const float in_phi[3] = {-phi0, -phi1, -phi2};
    float out_J[27];
    att_so3_right_jacobian_inv_jacobian_f32(in_phi, out_J);
    const float D_j0_0 = -out_J[0];
    const float D_j0_1 = -out_J[1];
    const float D_j0_2 = -out_J[2];
    const float D_j1_0 = -out_J[3];
    const float D_j1_1 = -out_J[4];
    const float D_j1_2 = -out_J[5];
    const float D_j2_0 = -out_J[6];
    const float D_j2_1 = -out_J[7];
    const float D_j2_2 = -out_J[8];
    const float D_j3_0 = -out_J[9];
    const float D_j3_1 = -out_J[10];
    const float D_j3_2 = -out_J[11];
    const float D_j4_0 = -out_J[12];
    const float D_j4_1 = -out_J[13];
    const float D_j4_2 = -out_J[14];
    const float D_j5_0 = -out_J[15];
    const float D_j5_1 = -out_J[16];
    const float D_j5_2 = -out_J[17];
    const float D_j6_0 = -out_J[18];
    const float D_j6_1 = -out_J[19];
    const float D_j6_2 = -out_J[20];
    const float D_j7_0 = -out_J[21];
    const float D_j7_1 = -out_J[22];
    const float D_j7_2 = -out_J[23];
    const float D_j8_0 = -out_J[24];
    const float D_j8_1 = -out_J[25];
    const float D_j8_2 = -out_J[26];
    J[0] = D_j0_0;
    J[1] = D_j0_1;
    J[2] = D_j0_2;
    J[3] = D_j1_0;
    J[4] = D_j1_1;
    J[5] = D_j1_2;
    J[6] = D_j2_0;
    J[7] = D_j2_1;
    J[8] = D_j2_2;
    J[9] = D_j3_0;
    J[10] = D_j3_1;
    J[11] = D_j3_2;
    J[12] = D_j4_0;
    J[13] = D_j4_1;
    J[14] = D_j4_2;
    J[15] = D_j5_0;
    J[16] = D_j5_1;
    J[17] = D_j5_2;
    J[18] = D_j6_0;
    J[19] = D_j6_1;
    J[20] = D_j6_2;
    J[21] = D_j7_0;
    J[22] = D_j7_1;
    J[23] = D_j7_2;
    J[24] = D_j8_0;
    J[25] = D_j8_1;
    J[26] = D_j8_2;
}

/*
 * Jacobian of quat_boxplus with respect to q: J[i, j] = d out_i / d q_j, rows = qp (4) flattened
 * row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation form
 * extended off |q| = 1 as written (homogeneous of degree 1 in q). Derived from quat_boxplus's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 19 mul, 10 add, 3 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 2 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_quat_boxplus_jacobian_q_f32(const float q[4], const float dtheta[3], float J[16])
{
    float out_q[4];
    att_rotvec_to_quat_f32(dtheta, out_q);
    float out_J[16];
    att_quat_multiply_jacobian_p_f32(q, out_q, out_J);
    J[0] = out_J[0];
    J[1] = out_J[1];
    J[2] = out_J[2];
    J[3] = out_J[3];
    J[4] = out_J[4];
    J[5] = out_J[5];
    J[6] = out_J[6];
    J[7] = out_J[7];
    J[8] = out_J[8];
    J[9] = out_J[9];
    J[10] = out_J[10];
    J[11] = out_J[11];
    J[12] = out_J[12];
    J[13] = out_J[13];
    J[14] = out_J[14];
    J[15] = out_J[15];
}

/*
 * Jacobian of quat_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = qp (4)
 * flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * quat_boxplus's steps (same branches; Taylor arms with their own derived series).
 * Operations: 126 mul, 67 add, 6 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 3 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_quat_boxplus_jacobian_dtheta_f32(const float q[4], const float dtheta[3], float J[12])
{
    float out_q[4];
    att_rotvec_to_quat_f32(dtheta, out_q);
    float out_J[12];
    att_rotvec_to_quat_jacobian_f32(dtheta, out_J);
    float out_J2[16];
    att_quat_multiply_jacobian_q_f32(q, out_q, out_J2);
    const float D_r0_0 = out_J[0]*out_J2[0] + out_J[3]*out_J2[1] + out_J[6]*out_J2[2] + out_J[9]*out_J2[3];
    const float D_r0_1 = out_J[1]*out_J2[0] + out_J[4]*out_J2[1] + out_J[7]*out_J2[2] + out_J[10]*out_J2[3];
    const float D_r0_2 = out_J[2]*out_J2[0] + out_J[5]*out_J2[1] + out_J[8]*out_J2[2] + out_J[11]*out_J2[3];
    const float D_r1_0 = out_J[0]*out_J2[4] + out_J[3]*out_J2[5] + out_J[6]*out_J2[6] + out_J[9]*out_J2[7];
    const float D_r1_1 = out_J[1]*out_J2[4] + out_J[4]*out_J2[5] + out_J[7]*out_J2[6] + out_J[10]*out_J2[7];
    const float D_r1_2 = out_J[2]*out_J2[4] + out_J[5]*out_J2[5] + out_J[8]*out_J2[6] + out_J[11]*out_J2[7];
    const float D_r2_0 = out_J[0]*out_J2[8] + out_J[3]*out_J2[9] + out_J[6]*out_J2[10] + out_J[9]*out_J2[11];
    const float D_r2_1 = out_J[1]*out_J2[8] + out_J[4]*out_J2[9] + out_J[7]*out_J2[10] + out_J[10]*out_J2[11];
    const float D_r2_2 = out_J[2]*out_J2[8] + out_J[5]*out_J2[9] + out_J[8]*out_J2[10] + out_J[11]*out_J2[11];
    const float D_r3_0 = out_J[0]*out_J2[12] + out_J[3]*out_J2[13] + out_J[6]*out_J2[14] + out_J[9]*out_J2[15];
    const float D_r3_1 = out_J[1]*out_J2[12] + out_J[4]*out_J2[13] + out_J[7]*out_J2[14] + out_J[10]*out_J2[15];
    const float D_r3_2 = out_J[2]*out_J2[12] + out_J[5]*out_J2[13] + out_J[8]*out_J2[14] + out_J[11]*out_J2[15];
    J[0] = D_r0_0;
    J[1] = D_r0_1;
    J[2] = D_r0_2;
    J[3] = D_r1_0;
    J[4] = D_r1_1;
    J[5] = D_r1_2;
    J[6] = D_r2_0;
    J[7] = D_r2_1;
    J[8] = D_r2_2;
    J[9] = D_r3_0;
    J[10] = D_r3_1;
    J[11] = D_r3_2;
}

/*
 * Jacobian of dcm_boxplus with respect to R: J[i, j] = d out_i / d R_j, rows = Rp (9) flattened
 * row-major, columns = R flattened row-major; ambient: d/dR in R^9 of the evaluation form as
 * written off the rotations (it depends on the branch taken there); only J applied to tangent
 * directions vec(R [e_i]x) is independent of that extension. Derived from dcm_boxplus's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 31 mul, 21 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_dcm_boxplus_jacobian_R_f32(const float R[9], const float dtheta[3], float J[81])
{
    (void)R;
    float out_R[9];
    att_rotvec_to_dcm_f32(dtheta, out_R);
    J[0] = out_R[0];
    J[1] = out_R[3];
    J[2] = out_R[6];
    J[3] = 0.0F;
    J[4] = 0.0F;
    J[5] = 0.0F;
    J[6] = 0.0F;
    J[7] = 0.0F;
    J[8] = 0.0F;
    J[9] = out_R[1];
    J[10] = out_R[4];
    J[11] = out_R[7];
    J[12] = 0.0F;
    J[13] = 0.0F;
    J[14] = 0.0F;
    J[15] = 0.0F;
    J[16] = 0.0F;
    J[17] = 0.0F;
    J[18] = out_R[2];
    J[19] = out_R[5];
    J[20] = out_R[8];
    J[21] = 0.0F;
    J[22] = 0.0F;
    J[23] = 0.0F;
    J[24] = 0.0F;
    J[25] = 0.0F;
    J[26] = 0.0F;
    J[27] = 0.0F;
    J[28] = 0.0F;
    J[29] = 0.0F;
    J[30] = out_R[0];
    J[31] = out_R[3];
    J[32] = out_R[6];
    J[33] = 0.0F;
    J[34] = 0.0F;
    J[35] = 0.0F;
    J[36] = 0.0F;
    J[37] = 0.0F;
    J[38] = 0.0F;
    J[39] = out_R[1];
    J[40] = out_R[4];
    J[41] = out_R[7];
    J[42] = 0.0F;
    J[43] = 0.0F;
    J[44] = 0.0F;
    J[45] = 0.0F;
    J[46] = 0.0F;
    J[47] = 0.0F;
    J[48] = out_R[2];
    J[49] = out_R[5];
    J[50] = out_R[8];
    J[51] = 0.0F;
    J[52] = 0.0F;
    J[53] = 0.0F;
    J[54] = 0.0F;
    J[55] = 0.0F;
    J[56] = 0.0F;
    J[57] = 0.0F;
    J[58] = 0.0F;
    J[59] = 0.0F;
    J[60] = out_R[0];
    J[61] = out_R[3];
    J[62] = out_R[6];
    J[63] = 0.0F;
    J[64] = 0.0F;
    J[65] = 0.0F;
    J[66] = 0.0F;
    J[67] = 0.0F;
    J[68] = 0.0F;
    J[69] = out_R[1];
    J[70] = out_R[4];
    J[71] = out_R[7];
    J[72] = 0.0F;
    J[73] = 0.0F;
    J[74] = 0.0F;
    J[75] = 0.0F;
    J[76] = 0.0F;
    J[77] = 0.0F;
    J[78] = out_R[2];
    J[79] = out_R[5];
    J[80] = out_R[8];
}

/*
 * Jacobian of dcm_boxplus with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows = Rp (9)
 * flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived from
 * dcm_boxplus's steps (same branches; Taylor arms with their own derived series).
 * Operations: 274 mul, 169 add, 9 neg, 7 div, 2 sqrt, 4 trans, 9 cmp, 9 branch, 4 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_dcm_boxplus_jacobian_dtheta_f32(const float R[9], const float dtheta[3], float J[27])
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
    float out_J[27];
    att_rotvec_to_dcm_jacobian_f32(dtheta, out_J);
    J[0] = out_J[0]*R00 + out_J[9]*R01 + out_J[18]*R02;
    J[1] = out_J[1]*R00 + out_J[10]*R01 + out_J[19]*R02;
    J[2] = out_J[2]*R00 + out_J[11]*R01 + out_J[20]*R02;
    J[3] = out_J[3]*R00 + out_J[12]*R01 + out_J[21]*R02;
    J[4] = out_J[4]*R00 + out_J[13]*R01 + out_J[22]*R02;
    J[5] = out_J[5]*R00 + out_J[14]*R01 + out_J[23]*R02;
    J[6] = out_J[6]*R00 + out_J[15]*R01 + out_J[24]*R02;
    J[7] = out_J[7]*R00 + out_J[16]*R01 + out_J[25]*R02;
    J[8] = out_J[8]*R00 + out_J[17]*R01 + out_J[26]*R02;
    J[9] = out_J[0]*R10 + out_J[9]*R11 + out_J[18]*R12;
    J[10] = out_J[1]*R10 + out_J[10]*R11 + out_J[19]*R12;
    J[11] = out_J[2]*R10 + out_J[11]*R11 + out_J[20]*R12;
    J[12] = out_J[3]*R10 + out_J[12]*R11 + out_J[21]*R12;
    J[13] = out_J[4]*R10 + out_J[13]*R11 + out_J[22]*R12;
    J[14] = out_J[5]*R10 + out_J[14]*R11 + out_J[23]*R12;
    J[15] = out_J[6]*R10 + out_J[15]*R11 + out_J[24]*R12;
    J[16] = out_J[7]*R10 + out_J[16]*R11 + out_J[25]*R12;
    J[17] = out_J[8]*R10 + out_J[17]*R11 + out_J[26]*R12;
    J[18] = out_J[0]*R20 + out_J[9]*R21 + out_J[18]*R22;
    J[19] = out_J[1]*R20 + out_J[10]*R21 + out_J[19]*R22;
    J[20] = out_J[2]*R20 + out_J[11]*R21 + out_J[20]*R22;
    J[21] = out_J[3]*R20 + out_J[12]*R21 + out_J[21]*R22;
    J[22] = out_J[4]*R20 + out_J[13]*R21 + out_J[22]*R22;
    J[23] = out_J[5]*R20 + out_J[14]*R21 + out_J[23]*R22;
    J[24] = out_J[6]*R20 + out_J[15]*R21 + out_J[24]*R22;
    J[25] = out_J[7]*R20 + out_J[16]*R21 + out_J[25]*R22;
    J[26] = out_J[8]*R20 + out_J[17]*R21 + out_J[26]*R22;
}

/*
 * Jacobian of dcm_boxminus with respect to R1: J[i, j] = d out_i / d R1_j, rows = dtheta (3)
 * flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 * Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call, 12
 * abs (worst-case path, called functions included).
 */
void att_dcm_boxminus_jacobian_R1_f32(const float R1[9], const float R0[9], float J[27])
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
    float out_J[27];
    att_dcm_to_rotvec_jacobian_f32(in_R, out_J);
    const float D_p0_0 = out_J[0]*R000 + out_J[3]*R001 + out_J[6]*R002;
    const float D_p0_1 = out_J[1]*R000 + out_J[4]*R001 + out_J[7]*R002;
    const float D_p0_2 = out_J[2]*R000 + out_J[5]*R001 + out_J[8]*R002;
    const float D_p0_3 = out_J[0]*R010 + out_J[3]*R011 + out_J[6]*R012;
    const float D_p0_4 = out_J[1]*R010 + out_J[4]*R011 + out_J[7]*R012;
    const float D_p0_5 = out_J[2]*R010 + out_J[5]*R011 + out_J[8]*R012;
    const float D_p0_6 = out_J[0]*R020 + out_J[3]*R021 + out_J[6]*R022;
    const float D_p0_7 = out_J[1]*R020 + out_J[4]*R021 + out_J[7]*R022;
    const float D_p0_8 = out_J[2]*R020 + out_J[5]*R021 + out_J[8]*R022;
    const float D_p1_0 = out_J[9]*R000 + out_J[12]*R001 + out_J[15]*R002;
    const float D_p1_1 = out_J[10]*R000 + out_J[13]*R001 + out_J[16]*R002;
    const float D_p1_2 = out_J[11]*R000 + out_J[14]*R001 + out_J[17]*R002;
    const float D_p1_3 = out_J[9]*R010 + out_J[12]*R011 + out_J[15]*R012;
    const float D_p1_4 = out_J[10]*R010 + out_J[13]*R011 + out_J[16]*R012;
    const float D_p1_5 = out_J[11]*R010 + out_J[14]*R011 + out_J[17]*R012;
    const float D_p1_6 = out_J[9]*R020 + out_J[12]*R021 + out_J[15]*R022;
    const float D_p1_7 = out_J[10]*R020 + out_J[13]*R021 + out_J[16]*R022;
    const float D_p1_8 = out_J[11]*R020 + out_J[14]*R021 + out_J[17]*R022;
    const float D_p2_0 = out_J[18]*R000 + out_J[21]*R001 + out_J[24]*R002;
    const float D_p2_1 = out_J[19]*R000 + out_J[22]*R001 + out_J[25]*R002;
    const float D_p2_2 = out_J[20]*R000 + out_J[23]*R001 + out_J[26]*R002;
    const float D_p2_3 = out_J[18]*R010 + out_J[21]*R011 + out_J[24]*R012;
    const float D_p2_4 = out_J[19]*R010 + out_J[22]*R011 + out_J[25]*R012;
    const float D_p2_5 = out_J[20]*R010 + out_J[23]*R011 + out_J[26]*R012;
    const float D_p2_6 = out_J[18]*R020 + out_J[21]*R021 + out_J[24]*R022;
    const float D_p2_7 = out_J[19]*R020 + out_J[22]*R021 + out_J[25]*R022;
    const float D_p2_8 = out_J[20]*R020 + out_J[23]*R021 + out_J[26]*R022;
    J[0] = D_p0_0;
    J[1] = D_p0_1;
    J[2] = D_p0_2;
    J[3] = D_p0_3;
    J[4] = D_p0_4;
    J[5] = D_p0_5;
    J[6] = D_p0_6;
    J[7] = D_p0_7;
    J[8] = D_p0_8;
    J[9] = D_p1_0;
    J[10] = D_p1_1;
    J[11] = D_p1_2;
    J[12] = D_p1_3;
    J[13] = D_p1_4;
    J[14] = D_p1_5;
    J[15] = D_p1_6;
    J[16] = D_p1_7;
    J[17] = D_p1_8;
    J[18] = D_p2_0;
    J[19] = D_p2_1;
    J[20] = D_p2_2;
    J[21] = D_p2_3;
    J[22] = D_p2_4;
    J[23] = D_p2_5;
    J[24] = D_p2_6;
    J[25] = D_p2_7;
    J[26] = D_p2_8;
}

/*
 * Jacobian of dcm_boxminus with respect to R0: J[i, j] = d out_i / d R0_j, rows = dtheta (3)
 * flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from
 * dcm_boxminus's steps (same branches; Taylor arms with their own derived series).
 * Operations: 305 mul, 212 add, 49 neg, 12 div, 3 sqrt, 2 trans, 38 cmp, 23 branch, 4 call, 12
 * abs (worst-case path, called functions included).
 */
void att_dcm_boxminus_jacobian_R0_f32(const float R1[9], const float R0[9], float J[27])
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
    float out_J[27];
    att_dcm_to_rotvec_jacobian_f32(in_R, out_J);
    const float D_p0_0 = out_J[0]*R100 + out_J[1]*R101 + out_J[2]*R102;
    const float D_p0_1 = out_J[3]*R100 + out_J[4]*R101 + out_J[5]*R102;
    const float D_p0_2 = out_J[6]*R100 + out_J[7]*R101 + out_J[8]*R102;
    const float D_p0_3 = out_J[0]*R110 + out_J[1]*R111 + out_J[2]*R112;
    const float D_p0_4 = out_J[3]*R110 + out_J[4]*R111 + out_J[5]*R112;
    const float D_p0_5 = out_J[6]*R110 + out_J[7]*R111 + out_J[8]*R112;
    const float D_p0_6 = out_J[0]*R120 + out_J[1]*R121 + out_J[2]*R122;
    const float D_p0_7 = out_J[3]*R120 + out_J[4]*R121 + out_J[5]*R122;
    const float D_p0_8 = out_J[6]*R120 + out_J[7]*R121 + out_J[8]*R122;
    const float D_p1_0 = out_J[9]*R100 + out_J[10]*R101 + out_J[11]*R102;
    const float D_p1_1 = out_J[12]*R100 + out_J[13]*R101 + out_J[14]*R102;
    const float D_p1_2 = out_J[15]*R100 + out_J[16]*R101 + out_J[17]*R102;
    const float D_p1_3 = out_J[9]*R110 + out_J[10]*R111 + out_J[11]*R112;
    const float D_p1_4 = out_J[12]*R110 + out_J[13]*R111 + out_J[14]*R112;
    const float D_p1_5 = out_J[15]*R110 + out_J[16]*R111 + out_J[17]*R112;
    const float D_p1_6 = out_J[9]*R120 + out_J[10]*R121 + out_J[11]*R122;
    const float D_p1_7 = out_J[12]*R120 + out_J[13]*R121 + out_J[14]*R122;
    const float D_p1_8 = out_J[15]*R120 + out_J[16]*R121 + out_J[17]*R122;
    const float D_p2_0 = out_J[18]*R100 + out_J[19]*R101 + out_J[20]*R102;
    const float D_p2_1 = out_J[21]*R100 + out_J[22]*R101 + out_J[23]*R102;
    const float D_p2_2 = out_J[24]*R100 + out_J[25]*R101 + out_J[26]*R102;
    const float D_p2_3 = out_J[18]*R110 + out_J[19]*R111 + out_J[20]*R112;
    const float D_p2_4 = out_J[21]*R110 + out_J[22]*R111 + out_J[23]*R112;
    const float D_p2_5 = out_J[24]*R110 + out_J[25]*R111 + out_J[26]*R112;
    const float D_p2_6 = out_J[18]*R120 + out_J[19]*R121 + out_J[20]*R122;
    const float D_p2_7 = out_J[21]*R120 + out_J[22]*R121 + out_J[23]*R122;
    const float D_p2_8 = out_J[24]*R120 + out_J[25]*R121 + out_J[26]*R122;
    J[0] = D_p0_0;
    J[1] = D_p0_1;
    J[2] = D_p0_2;
    J[3] = D_p0_3;
    J[4] = D_p0_4;
    J[5] = D_p0_5;
    J[6] = D_p0_6;
    J[7] = D_p0_7;
    J[8] = D_p0_8;
    J[9] = D_p1_0;
    J[10] = D_p1_1;
    J[11] = D_p1_2;
    J[12] = D_p1_3;
    J[13] = D_p1_4;
    J[14] = D_p1_5;
    J[15] = D_p1_6;
    J[16] = D_p1_7;
    J[17] = D_p1_8;
    J[18] = D_p2_0;
    J[19] = D_p2_1;
    J[20] = D_p2_2;
    J[21] = D_p2_3;
    J[22] = D_p2_4;
    J[23] = D_p2_5;
    J[24] = D_p2_6;
    J[25] = D_p2_7;
    J[26] = D_p2_8;
}

/*
 * Jacobian of quat_inverse_rotate with respect to q: J[i, j] = d out_i / d q_j, rows = v_rot (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (not homogeneous); the attitude-error form is
 * quat_inverse_rotate_tangent_jacobian_q. Derived from quat_inverse_rotate's steps (same
 * branches; Taylor arms with their own derived series).
 * Operations: 81 mul, 54 add, 6 neg, 3 call (worst-case path, called functions included).
 */
void att_quat_inverse_rotate_jacobian_q_f32(const float q[4], const float v[3], float J[12])
{
    float out_qc[4];
    att_quat_conjugate_f32(q, out_qc);
    float out_J[16];
    att_quat_conjugate_jacobian_f32(q, out_J);
    float out_J2[12];
    att_quat_rotate_jacobian_q_f32(out_qc, v, out_J2);
    const float D_o0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const float D_o0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const float D_o0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const float D_o0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const float D_o1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const float D_o1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const float D_o1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const float D_o1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const float D_o2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const float D_o2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const float D_o2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const float D_o2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
    J[0] = D_o0_0;
    J[1] = D_o0_1;
    J[2] = D_o0_2;
    J[3] = D_o0_3;
    J[4] = D_o1_0;
    J[5] = D_o1_1;
    J[6] = D_o1_2;
    J[7] = D_o1_3;
    J[8] = D_o2_0;
    J[9] = D_o2_1;
    J[10] = D_o2_2;
    J[11] = D_o2_3;
}

/*
 * Jacobian of quat_inverse_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from
 * quat_inverse_rotate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 27 mul, 12 add, 6 neg, 2 call (worst-case path, called functions included).
 */
void att_quat_inverse_rotate_jacobian_v_f32(const float q[4], const float v[3], float J[9])
{
    float out_qc[4];
    att_quat_conjugate_f32(q, out_qc);
    float out_J[9];
    att_quat_rotate_jacobian_v_f32(out_qc, v, out_J);
    J[0] = out_J[0];
    J[1] = out_J[1];
    J[2] = out_J[2];
    J[3] = out_J[3];
    J[4] = out_J[4];
    J[5] = out_J[5];
    J[6] = out_J[6];
    J[7] = out_J[7];
    J[8] = out_J[8];
}

/*
 * Jacobian of quat_angle with respect to q0: J[i, j] = d out_i / d q0_j, rows = angle (1)
 * flattened row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation
 * form extended off |q0| = 1 as written (homogeneous of degree 0 in q0). Derived from
 * quat_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0
 * and angle pi.
 * Operations: 53 mul, 38 add, 21 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs (worst-case
 * path, called functions included).
 */
void att_quat_angle_jacobian_q0_f32(const float q0[4], const float q1[4], float J[4])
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
    const float in_p2[4] = {q00, -q01, -q02, -q03};
    float out_J[16];
    att_quat_multiply_jacobian_p_f32(in_p2, q1, out_J);
    const float zt0 = 2.0F*out_r[1];
    const float zt1 = 2.0F*out_r[2];
    const float zt2 = 2.0F*out_r[3];
    const float D_d0_1 = -out_J[1];
    const float D_d0_2 = -out_J[2];
    const float D_d0_3 = -out_J[3];
    const float D_d1_1 = -out_J[5];
    const float D_d1_2 = -out_J[6];
    const float D_d1_3 = -out_J[7];
    const float D_d2_1 = -out_J[9];
    const float D_d2_2 = -out_J[10];
    const float D_d2_3 = -out_J[11];
    const float D_d3_1 = -out_J[13];
    const float D_d3_2 = -out_J[14];
    const float D_d3_3 = -out_J[15];
    const float vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    const float D_vv_0 = out_J[4]*zt0 + out_J[8]*zt1 + out_J[12]*zt2;
    const float D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const float D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const float D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    float D_ang_0;
    float D_ang_1;
    float D_ang_2;
    float D_ang_3;
    float D_lock0;
    if ((vv <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = NAN;
    } else if ((fabsf(out_r[0]) <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = NAN;
    } else if ((out_r[0] < 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        const float zt3 = sqrtf(vv);
        const float zt4 = 1.0F/(out_r[0]*out_r[0] + vv);
        const float zt5 = out_r[0]*zt4/zt3;
        const float zt6 = 2.0F*zt3*zt4;
        D_ang_0 = 2.0F*out_J[0]*zt3*zt4 - D_vv_0*zt5;
        D_ang_1 = D_d0_1*zt6 - D_vv_1*zt5;
        D_ang_2 = D_d0_2*zt6 - D_vv_2*zt5;
        D_ang_3 = D_d0_3*zt6 - D_vv_3*zt5;
        D_lock0 = 0.0F;
    } else if (fabsf(sum8) <= ATT_FINITE_F32) {  /* finite input */
        const float zt7 = sqrtf(vv);
        const float zt8 = 1.0F/(out_r[0]*out_r[0] + vv);
        const float zt9 = 2.0F*zt7*zt8;
        const float zt10 = 1.0F/zt7;
        D_ang_0 = D_vv_0*out_r[0]*zt10*zt8 - out_J[0]*zt9;
        D_ang_1 = D_vv_1*out_r[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_r[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_r[0]*zt10*zt8 - D_d0_3*zt9;
        D_lock0 = 0.0F;
    } else {  /* non-finite input: NaN */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = 0.0F;
    }
    J[0] = D_ang_0 + D_lock0;
    J[1] = D_ang_1 + D_lock0;
    J[2] = D_ang_2 + D_lock0;
    J[3] = D_ang_3 + D_lock0;
}

/*
 * Jacobian of quat_angle with respect to q1: J[i, j] = d out_i / d q1_j, rows = angle (1)
 * flattened row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation
 * form extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from
 * quat_angle's steps (same branches; Taylor arms with their own derived series). NaN at angle 0
 * and angle pi.
 * Operations: 52 mul, 38 add, 9 neg, 2 div, 1 sqrt, 7 cmp, 4 branch, 2 call, 5 abs (worst-case
 * path, called functions included).
 */
void att_quat_angle_jacobian_q1_f32(const float q0[4], const float q1[4], float J[4])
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
    const float in_p2[4] = {q00, -q01, -q02, -q03};
    float out_J[16];
    att_quat_multiply_jacobian_q_f32(in_p2, q1, out_J);
    const float zt0 = 2.0F*out_r[1];
    const float zt1 = 2.0F*out_r[2];
    const float zt2 = 2.0F*out_r[3];
    const float vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    const float D_vv_0 = out_J[4]*zt0 + out_J[8]*zt1 + out_J[12]*zt2;
    const float D_vv_1 = out_J[5]*zt0 + out_J[9]*zt1 + out_J[13]*zt2;
    const float D_vv_2 = out_J[6]*zt0 + out_J[10]*zt1 + out_J[14]*zt2;
    const float D_vv_3 = out_J[7]*zt0 + out_J[11]*zt1 + out_J[15]*zt2;
    float D_ang_0;
    float D_ang_1;
    float D_ang_2;
    float D_ang_3;
    float D_lock0;
    if ((vv <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = NAN;
    } else if ((fabsf(out_r[0]) <= 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = NAN;
    } else if ((out_r[0] < 0.0F) && (fabsf(sum8) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        const float zt3 = sqrtf(vv);
        const float zt4 = 1.0F/(out_r[0]*out_r[0] + vv);
        const float zt5 = out_r[0]*zt4/zt3;
        D_ang_0 = 2.0F*out_J[0]*zt3*zt4 - D_vv_0*zt5;
        D_ang_1 = 2.0F*out_J[1]*zt3*zt4 - D_vv_1*zt5;
        D_ang_2 = 2.0F*out_J[2]*zt3*zt4 - D_vv_2*zt5;
        D_ang_3 = 2.0F*out_J[3]*zt3*zt4 - D_vv_3*zt5;
        D_lock0 = 0.0F;
    } else if (fabsf(sum8) <= ATT_FINITE_F32) {  /* finite input */
        const float zt6 = sqrtf(vv);
        const float zt7 = 1.0F/(out_r[0]*out_r[0] + vv);
        const float zt8 = 2.0F*zt6*zt7;
        const float zt9 = out_r[0]*zt7/zt6;
        D_ang_0 = D_vv_0*zt9 - out_J[0]*zt8;
        D_ang_1 = D_vv_1*zt9 - out_J[1]*zt8;
        D_ang_2 = D_vv_2*zt9 - out_J[2]*zt8;
        D_ang_3 = D_vv_3*zt9 - out_J[3]*zt8;
        D_lock0 = 0.0F;
    } else {  /* non-finite input: NaN */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_lock0 = 0.0F;
    }
    J[0] = D_ang_0 + D_lock0;
    J[1] = D_ang_1 + D_lock0;
    J[2] = D_ang_2 + D_lock0;
    J[3] = D_ang_3 + D_lock0;
}

/*
 * Jacobian of dcm_angle with respect to R0: J[i, j] = d out_i / d R0_j, rows = angle (1)
 * flattened row-major, columns = R0 flattened row-major; ambient: d/dR0 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R0 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 * Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_dcm_angle_jacobian_R0_f32(const float R0[9], const float R1[9], float J[9])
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
    float out_q[4];
    att_dcm_to_quat_f32(in_R, out_q);
    const float in_R2[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    float out_J[36];
    att_dcm_to_quat_jacobian_f32(in_R2, out_J);
    const float zt0 = 2.0F*out_q[1];
    const float zt1 = 2.0F*out_q[2];
    const float zt2 = 2.0F*out_q[3];
    const float D_d0_0 = out_J[0]*R100 + out_J[1]*R101 + out_J[2]*R102;
    const float D_d0_1 = out_J[3]*R100 + out_J[4]*R101 + out_J[5]*R102;
    const float D_d0_2 = out_J[6]*R100 + out_J[7]*R101 + out_J[8]*R102;
    const float D_d0_3 = out_J[0]*R110 + out_J[1]*R111 + out_J[2]*R112;
    const float D_d0_4 = out_J[3]*R110 + out_J[4]*R111 + out_J[5]*R112;
    const float D_d0_5 = out_J[6]*R110 + out_J[7]*R111 + out_J[8]*R112;
    const float D_d0_6 = out_J[0]*R120 + out_J[1]*R121 + out_J[2]*R122;
    const float D_d0_7 = out_J[3]*R120 + out_J[4]*R121 + out_J[5]*R122;
    const float D_d0_8 = out_J[6]*R120 + out_J[7]*R121 + out_J[8]*R122;
    const float D_d1_0 = out_J[9]*R100 + out_J[10]*R101 + out_J[11]*R102;
    const float D_d1_1 = out_J[12]*R100 + out_J[13]*R101 + out_J[14]*R102;
    const float D_d1_2 = out_J[15]*R100 + out_J[16]*R101 + out_J[17]*R102;
    const float D_d1_3 = out_J[9]*R110 + out_J[10]*R111 + out_J[11]*R112;
    const float D_d1_4 = out_J[12]*R110 + out_J[13]*R111 + out_J[14]*R112;
    const float D_d1_5 = out_J[15]*R110 + out_J[16]*R111 + out_J[17]*R112;
    const float D_d1_6 = out_J[9]*R120 + out_J[10]*R121 + out_J[11]*R122;
    const float D_d1_7 = out_J[12]*R120 + out_J[13]*R121 + out_J[14]*R122;
    const float D_d1_8 = out_J[15]*R120 + out_J[16]*R121 + out_J[17]*R122;
    const float D_d2_0 = out_J[18]*R100 + out_J[19]*R101 + out_J[20]*R102;
    const float D_d2_1 = out_J[21]*R100 + out_J[22]*R101 + out_J[23]*R102;
    const float D_d2_2 = out_J[24]*R100 + out_J[25]*R101 + out_J[26]*R102;
    const float D_d2_3 = out_J[18]*R110 + out_J[19]*R111 + out_J[20]*R112;
    const float D_d2_4 = out_J[21]*R110 + out_J[22]*R111 + out_J[23]*R112;
    const float D_d2_5 = out_J[24]*R110 + out_J[25]*R111 + out_J[26]*R112;
    const float D_d2_6 = out_J[18]*R120 + out_J[19]*R121 + out_J[20]*R122;
    const float D_d2_7 = out_J[21]*R120 + out_J[22]*R121 + out_J[23]*R122;
    const float D_d2_8 = out_J[24]*R120 + out_J[25]*R121 + out_J[26]*R122;
    const float D_d3_0 = out_J[27]*R100 + out_J[28]*R101 + out_J[29]*R102;
    const float D_d3_1 = out_J[30]*R100 + out_J[31]*R101 + out_J[32]*R102;
    const float D_d3_2 = out_J[33]*R100 + out_J[34]*R101 + out_J[35]*R102;
    const float D_d3_3 = out_J[27]*R110 + out_J[28]*R111 + out_J[29]*R112;
    const float D_d3_4 = out_J[30]*R110 + out_J[31]*R111 + out_J[32]*R112;
    const float D_d3_5 = out_J[33]*R110 + out_J[34]*R111 + out_J[35]*R112;
    const float D_d3_6 = out_J[27]*R120 + out_J[28]*R121 + out_J[29]*R122;
    const float D_d3_7 = out_J[30]*R120 + out_J[31]*R121 + out_J[32]*R122;
    const float D_d3_8 = out_J[33]*R120 + out_J[34]*R121 + out_J[35]*R122;
    const float vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    const float D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2;
    const float D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const float D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const float D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    const float D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2;
    const float D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2;
    const float D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2;
    const float D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2;
    const float D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2;
    float D_ang_0;
    float D_ang_1;
    float D_ang_2;
    float D_ang_3;
    float D_ang_4;
    float D_ang_5;
    float D_ang_6;
    float D_ang_7;
    float D_ang_8;
    float D_lock0;
    if ((vv <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = NAN;
    } else if ((fabsf(out_q[0]) <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = NAN;
    } else if ((out_q[0] < 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        const float zt3 = sqrtf(vv);
        const float zt4 = 1.0F/(out_q[0]*out_q[0] + vv);
        const float zt5 = 2.0F*zt3*zt4;
        const float zt6 = out_q[0]*zt4/zt3;
        D_ang_0 = D_d0_0*zt5 - D_vv_0*zt6;
        D_ang_1 = D_d0_1*zt5 - D_vv_1*zt6;
        D_ang_2 = D_d0_2*zt5 - D_vv_2*zt6;
        D_ang_3 = D_d0_3*zt5 - D_vv_3*zt6;
        D_ang_4 = D_d0_4*zt5 - D_vv_4*zt6;
        D_ang_5 = D_d0_5*zt5 - D_vv_5*zt6;
        D_ang_6 = D_d0_6*zt5 - D_vv_6*zt6;
        D_ang_7 = D_d0_7*zt5 - D_vv_7*zt6;
        D_ang_8 = D_d0_8*zt5 - D_vv_8*zt6;
        D_lock0 = 0.0F;
    } else if (fabsf(sum18) <= ATT_FINITE_F32) {  /* finite input */
        const float zt7 = sqrtf(vv);
        const float zt8 = 1.0F/(out_q[0]*out_q[0] + vv);
        const float zt9 = 2.0F*zt7*zt8;
        const float zt10 = 1.0F/zt7;
        D_ang_0 = D_vv_0*out_q[0]*zt10*zt8 - D_d0_0*zt9;
        D_ang_1 = D_vv_1*out_q[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_q[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_q[0]*zt10*zt8 - D_d0_3*zt9;
        D_ang_4 = D_vv_4*out_q[0]*zt10*zt8 - D_d0_4*zt9;
        D_ang_5 = D_vv_5*out_q[0]*zt10*zt8 - D_d0_5*zt9;
        D_ang_6 = D_vv_6*out_q[0]*zt10*zt8 - D_d0_6*zt9;
        D_ang_7 = D_vv_7*out_q[0]*zt10*zt8 - D_d0_7*zt9;
        D_ang_8 = D_vv_8*out_q[0]*zt10*zt8 - D_d0_8*zt9;
        D_lock0 = 0.0F;
    } else {  /* non-finite input: NaN */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = 0.0F;
    }
    J[0] = D_ang_0 + D_lock0;
    J[1] = D_ang_1 + D_lock0;
    J[2] = D_ang_2 + D_lock0;
    J[3] = D_ang_3 + D_lock0;
    J[4] = D_ang_4 + D_lock0;
    J[5] = D_ang_5 + D_lock0;
    J[6] = D_ang_6 + D_lock0;
    J[7] = D_ang_7 + D_lock0;
    J[8] = D_ang_8 + D_lock0;
}

/*
 * Jacobian of dcm_angle with respect to R1: J[i, j] = d out_i / d R1_j, rows = angle (1)
 * flattened row-major, columns = R1 flattened row-major; ambient: d/dR1 in R^9 of the evaluation
 * form as written off the rotations (it depends on the branch taken there); only J applied to
 * tangent directions vec(R1 [e_i]x) is independent of that extension. Derived from dcm_angle's
 * steps (same branches; Taylor arms with their own derived series). NaN at angle 0 and angle pi.
 * Operations: 219 mul, 183 add, 45 neg, 6 div, 3 sqrt, 31 cmp, 17 branch, 2 call, 9 abs
 * (worst-case path, called functions included).
 */
void att_dcm_angle_jacobian_R1_f32(const float R0[9], const float R1[9], float J[9])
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
    float out_q[4];
    att_dcm_to_quat_f32(in_R, out_q);
    const float in_R2[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    float out_J[36];
    att_dcm_to_quat_jacobian_f32(in_R2, out_J);
    const float zt0 = 2.0F*out_q[1];
    const float zt1 = 2.0F*out_q[2];
    const float zt2 = 2.0F*out_q[3];
    const float D_d0_0 = out_J[0]*R000 + out_J[3]*R001 + out_J[6]*R002;
    const float D_d0_1 = out_J[1]*R000 + out_J[4]*R001 + out_J[7]*R002;
    const float D_d0_2 = out_J[2]*R000 + out_J[5]*R001 + out_J[8]*R002;
    const float D_d0_3 = out_J[0]*R010 + out_J[3]*R011 + out_J[6]*R012;
    const float D_d0_4 = out_J[1]*R010 + out_J[4]*R011 + out_J[7]*R012;
    const float D_d0_5 = out_J[2]*R010 + out_J[5]*R011 + out_J[8]*R012;
    const float D_d0_6 = out_J[0]*R020 + out_J[3]*R021 + out_J[6]*R022;
    const float D_d0_7 = out_J[1]*R020 + out_J[4]*R021 + out_J[7]*R022;
    const float D_d0_8 = out_J[2]*R020 + out_J[5]*R021 + out_J[8]*R022;
    const float D_d1_0 = out_J[9]*R000 + out_J[12]*R001 + out_J[15]*R002;
    const float D_d1_1 = out_J[10]*R000 + out_J[13]*R001 + out_J[16]*R002;
    const float D_d1_2 = out_J[11]*R000 + out_J[14]*R001 + out_J[17]*R002;
    const float D_d1_3 = out_J[9]*R010 + out_J[12]*R011 + out_J[15]*R012;
    const float D_d1_4 = out_J[10]*R010 + out_J[13]*R011 + out_J[16]*R012;
    const float D_d1_5 = out_J[11]*R010 + out_J[14]*R011 + out_J[17]*R012;
    const float D_d1_6 = out_J[9]*R020 + out_J[12]*R021 + out_J[15]*R022;
    const float D_d1_7 = out_J[10]*R020 + out_J[13]*R021 + out_J[16]*R022;
    const float D_d1_8 = out_J[11]*R020 + out_J[14]*R021 + out_J[17]*R022;
    const float D_d2_0 = out_J[18]*R000 + out_J[21]*R001 + out_J[24]*R002;
    const float D_d2_1 = out_J[19]*R000 + out_J[22]*R001 + out_J[25]*R002;
    const float D_d2_2 = out_J[20]*R000 + out_J[23]*R001 + out_J[26]*R002;
    const float D_d2_3 = out_J[18]*R010 + out_J[21]*R011 + out_J[24]*R012;
    const float D_d2_4 = out_J[19]*R010 + out_J[22]*R011 + out_J[25]*R012;
    const float D_d2_5 = out_J[20]*R010 + out_J[23]*R011 + out_J[26]*R012;
    const float D_d2_6 = out_J[18]*R020 + out_J[21]*R021 + out_J[24]*R022;
    const float D_d2_7 = out_J[19]*R020 + out_J[22]*R021 + out_J[25]*R022;
    const float D_d2_8 = out_J[20]*R020 + out_J[23]*R021 + out_J[26]*R022;
    const float D_d3_0 = out_J[27]*R000 + out_J[30]*R001 + out_J[33]*R002;
    const float D_d3_1 = out_J[28]*R000 + out_J[31]*R001 + out_J[34]*R002;
    const float D_d3_2 = out_J[29]*R000 + out_J[32]*R001 + out_J[35]*R002;
    const float D_d3_3 = out_J[27]*R010 + out_J[30]*R011 + out_J[33]*R012;
    const float D_d3_4 = out_J[28]*R010 + out_J[31]*R011 + out_J[34]*R012;
    const float D_d3_5 = out_J[29]*R010 + out_J[32]*R011 + out_J[35]*R012;
    const float D_d3_6 = out_J[27]*R020 + out_J[30]*R021 + out_J[33]*R022;
    const float D_d3_7 = out_J[28]*R020 + out_J[31]*R021 + out_J[34]*R022;
    const float D_d3_8 = out_J[29]*R020 + out_J[32]*R021 + out_J[35]*R022;
    const float vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    const float D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2;
    const float D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const float D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const float D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    const float D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2;
    const float D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2;
    const float D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2;
    const float D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2;
    const float D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2;
    float D_ang_0;
    float D_ang_1;
    float D_ang_2;
    float D_ang_3;
    float D_ang_4;
    float D_ang_5;
    float D_ang_6;
    float D_ang_7;
    float D_ang_8;
    float D_lock0;
    if ((vv <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle 0: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = NAN;
    } else if ((fabsf(out_q[0]) <= 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* angle pi: no derivative */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = NAN;
    } else if ((out_q[0] < 0.0F) && (fabsf(sum18) <= ATT_FINITE_F32)) {  /* finite input, w < 0 */
        const float zt3 = sqrtf(vv);
        const float zt4 = 1.0F/(out_q[0]*out_q[0] + vv);
        const float zt5 = 2.0F*zt3*zt4;
        const float zt6 = out_q[0]*zt4/zt3;
        D_ang_0 = D_d0_0*zt5 - D_vv_0*zt6;
        D_ang_1 = D_d0_1*zt5 - D_vv_1*zt6;
        D_ang_2 = D_d0_2*zt5 - D_vv_2*zt6;
        D_ang_3 = D_d0_3*zt5 - D_vv_3*zt6;
        D_ang_4 = D_d0_4*zt5 - D_vv_4*zt6;
        D_ang_5 = D_d0_5*zt5 - D_vv_5*zt6;
        D_ang_6 = D_d0_6*zt5 - D_vv_6*zt6;
        D_ang_7 = D_d0_7*zt5 - D_vv_7*zt6;
        D_ang_8 = D_d0_8*zt5 - D_vv_8*zt6;
        D_lock0 = 0.0F;
    } else if (fabsf(sum18) <= ATT_FINITE_F32) {  /* finite input */
        const float zt7 = sqrtf(vv);
        const float zt8 = 1.0F/(out_q[0]*out_q[0] + vv);
        const float zt9 = 2.0F*zt7*zt8;
        const float zt10 = 1.0F/zt7;
        D_ang_0 = D_vv_0*out_q[0]*zt10*zt8 - D_d0_0*zt9;
        D_ang_1 = D_vv_1*out_q[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_q[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_q[0]*zt10*zt8 - D_d0_3*zt9;
        D_ang_4 = D_vv_4*out_q[0]*zt10*zt8 - D_d0_4*zt9;
        D_ang_5 = D_vv_5*out_q[0]*zt10*zt8 - D_d0_5*zt9;
        D_ang_6 = D_vv_6*out_q[0]*zt10*zt8 - D_d0_6*zt9;
        D_ang_7 = D_vv_7*out_q[0]*zt10*zt8 - D_d0_7*zt9;
        D_ang_8 = D_vv_8*out_q[0]*zt10*zt8 - D_d0_8*zt9;
        D_lock0 = 0.0F;
    } else {  /* non-finite input: NaN */
        D_ang_0 = NAN;
        D_ang_1 = NAN;
        D_ang_2 = NAN;
        D_ang_3 = NAN;
        D_ang_4 = NAN;
        D_ang_5 = NAN;
        D_ang_6 = NAN;
        D_ang_7 = NAN;
        D_ang_8 = NAN;
        D_lock0 = 0.0F;
    }
    J[0] = D_ang_0 + D_lock0;
    J[1] = D_ang_1 + D_lock0;
    J[2] = D_ang_2 + D_lock0;
    J[3] = D_ang_3 + D_lock0;
    J[4] = D_ang_4 + D_lock0;
    J[5] = D_ang_5 + D_lock0;
    J[6] = D_ang_6 + D_lock0;
    J[7] = D_ang_7 + D_lock0;
    J[8] = D_ang_8 + D_lock0;
}

/*
 * Jacobian of quat_slerp with respect to q0: J[i, j] = d out_i / d q0_j, rows = q (4) flattened
 * row-major, columns = q0 flattened row-major; ambient: d/dq0 in R^4 of the evaluation form
 * extended off |q0| = 1 as written (homogeneous of degree 1 in q0). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 372 mul, 207 add, 38 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 8 call, 21
 * abs (worst-case path, called functions included).
 */
void att_quat_slerp_jacobian_q0_f32(const float q0[4], const float q1[4], float t, float J[16])
{
    const float q00 = q0[0];
    const float q01 = q0[1];
    const float q02 = q0[2];
    const float q03 = q0[3];
    const float in_p[4] = {q00, -q01, -q02, -q03};
    float out_r[4];
    att_quat_multiply_f32(in_p, q1, out_r);
    const float in_p2[4] = {q00, -q01, -q02, -q03};
    float out_J[16];
    att_quat_multiply_jacobian_p_f32(in_p2, q1, out_J);
    const float D_d0_1 = -out_J[1];
    const float D_d0_2 = -out_J[2];
    const float D_d0_3 = -out_J[3];
    const float D_d1_1 = -out_J[5];
    const float D_d1_2 = -out_J[6];
    const float D_d1_3 = -out_J[7];
    const float D_d2_1 = -out_J[9];
    const float D_d2_2 = -out_J[10];
    const float D_d2_3 = -out_J[11];
    const float D_d3_1 = -out_J[13];
    const float D_d3_2 = -out_J[14];
    const float D_d3_3 = -out_J[15];
    float out_phi[3];
    att_quat_to_rotvec_f32(out_r, out_phi);
    float out_J2[12];
    att_quat_to_rotvec_jacobian_f32(out_r, out_J2);
    const float D_p0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const float D_p0_1 = D_d0_1*out_J2[0] + D_d1_1*out_J2[1] + D_d2_1*out_J2[2] + D_d3_1*out_J2[3];
    const float D_p0_2 = D_d0_2*out_J2[0] + D_d1_2*out_J2[1] + D_d2_2*out_J2[2] + D_d3_2*out_J2[3];
    const float D_p0_3 = D_d0_3*out_J2[0] + D_d1_3*out_J2[1] + D_d2_3*out_J2[2] + D_d3_3*out_J2[3];
    const float D_p1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const float D_p1_1 = D_d0_1*out_J2[4] + D_d1_1*out_J2[5] + D_d2_1*out_J2[6] + D_d3_1*out_J2[7];
    const float D_p1_2 = D_d0_2*out_J2[4] + D_d1_2*out_J2[5] + D_d2_2*out_J2[6] + D_d3_2*out_J2[7];
    const float D_p1_3 = D_d0_3*out_J2[4] + D_d1_3*out_J2[5] + D_d2_3*out_J2[6] + D_d3_3*out_J2[7];
    const float D_p2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const float D_p2_1 = D_d0_1*out_J2[8] + D_d1_1*out_J2[9] + D_d2_1*out_J2[10] + D_d3_1*out_J2[11];
    const float D_p2_2 = D_d0_2*out_J2[8] + D_d1_2*out_J2[9] + D_d2_2*out_J2[10] + D_d3_2*out_J2[11];
    const float D_p2_3 = D_d0_3*out_J2[8] + D_d1_3*out_J2[9] + D_d2_3*out_J2[10] + D_d3_3*out_J2[11];
    const float in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_q[4];
    att_rotvec_to_quat_f32(in_phi, out_q);
    const float in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_J3[12];
    att_rotvec_to_quat_jacobian_f32(in_phi2, out_J3);
    const float zt0 = out_J3[0]*t;
    const float zt1 = out_J3[1]*t;
    const float zt2 = out_J3[2]*t;
    const float zt3 = out_J3[3]*t;
    const float zt4 = out_J3[4]*t;
    const float zt5 = out_J3[5]*t;
    const float zt6 = out_J3[6]*t;
    const float zt7 = out_J3[7]*t;
    const float zt8 = out_J3[8]*t;
    const float zt9 = out_J3[9]*t;
    const float zt10 = out_J3[10]*t;
    const float zt11 = out_J3[11]*t;
    const float D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2;
    const float D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2;
    const float D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2;
    const float D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2;
    const float D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5;
    const float D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5;
    const float D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5;
    const float D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5;
    const float D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8;
    const float D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8;
    const float D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8;
    const float D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8;
    const float D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11;
    const float D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11;
    const float D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11;
    const float D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11;
    float out_J4[16];
    att_quat_multiply_jacobian_p_f32(q0, out_q, out_J4);
    float out_J5[16];
    att_quat_multiply_jacobian_q_f32(q0, out_q, out_J5);
    const float D_r0_0 = D_e0_0*out_J5[0] + D_e1_0*out_J5[1] + D_e2_0*out_J5[2] + D_e3_0*out_J5[3] + out_J4[0];
    const float D_r0_1 = D_e0_1*out_J5[0] + D_e1_1*out_J5[1] + D_e2_1*out_J5[2] + D_e3_1*out_J5[3] + out_J4[1];
    const float D_r0_2 = D_e0_2*out_J5[0] + D_e1_2*out_J5[1] + D_e2_2*out_J5[2] + D_e3_2*out_J5[3] + out_J4[2];
    const float D_r0_3 = D_e0_3*out_J5[0] + D_e1_3*out_J5[1] + D_e2_3*out_J5[2] + D_e3_3*out_J5[3] + out_J4[3];
    const float D_r1_0 = D_e0_0*out_J5[4] + D_e1_0*out_J5[5] + D_e2_0*out_J5[6] + D_e3_0*out_J5[7] + out_J4[4];
    const float D_r1_1 = D_e0_1*out_J5[4] + D_e1_1*out_J5[5] + D_e2_1*out_J5[6] + D_e3_1*out_J5[7] + out_J4[5];
    const float D_r1_2 = D_e0_2*out_J5[4] + D_e1_2*out_J5[5] + D_e2_2*out_J5[6] + D_e3_2*out_J5[7] + out_J4[6];
    const float D_r1_3 = D_e0_3*out_J5[4] + D_e1_3*out_J5[5] + D_e2_3*out_J5[6] + D_e3_3*out_J5[7] + out_J4[7];
    const float D_r2_0 = D_e0_0*out_J5[8] + D_e1_0*out_J5[9] + D_e2_0*out_J5[10] + D_e3_0*out_J5[11] + out_J4[8];
    const float D_r2_1 = D_e0_1*out_J5[8] + D_e1_1*out_J5[9] + D_e2_1*out_J5[10] + D_e3_1*out_J5[11] + out_J4[9];
    const float D_r2_2 = D_e0_2*out_J5[8] + D_e1_2*out_J5[9] + D_e2_2*out_J5[10] + D_e3_2*out_J5[11] + out_J4[10];
    const float D_r2_3 = D_e0_3*out_J5[8] + D_e1_3*out_J5[9] + D_e2_3*out_J5[10] + D_e3_3*out_J5[11] + out_J4[11];
    const float D_r3_0 = D_e0_0*out_J5[12] + D_e1_0*out_J5[13] + D_e2_0*out_J5[14] + D_e3_0*out_J5[15] + out_J4[12];
    const float D_r3_1 = D_e0_1*out_J5[12] + D_e1_1*out_J5[13] + D_e2_1*out_J5[14] + D_e3_1*out_J5[15] + out_J4[13];
    const float D_r3_2 = D_e0_2*out_J5[12] + D_e1_2*out_J5[13] + D_e2_2*out_J5[14] + D_e3_2*out_J5[15] + out_J4[14];
    const float D_r3_3 = D_e0_3*out_J5[12] + D_e1_3*out_J5[13] + D_e2_3*out_J5[14] + D_e3_3*out_J5[15] + out_J4[15];
    J[0] = D_r0_0;
    J[1] = D_r0_1;
    J[2] = D_r0_2;
    J[3] = D_r0_3;
    J[4] = D_r1_0;
    J[5] = D_r1_1;
    J[6] = D_r1_2;
    J[7] = D_r1_3;
    J[8] = D_r2_0;
    J[9] = D_r2_1;
    J[10] = D_r2_2;
    J[11] = D_r2_3;
    J[12] = D_r3_0;
    J[13] = D_r3_1;
    J[14] = D_r3_2;
    J[15] = D_r3_3;
}

/*
 * Jacobian of quat_slerp with respect to q1: J[i, j] = d out_i / d q1_j, rows = q (4) flattened
 * row-major, columns = q1 flattened row-major; ambient: d/dq1 in R^4 of the evaluation form
 * extended off |q1| = 1 as written (homogeneous of degree 0 in q1). Derived from quat_slerp's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 372 mul, 191 add, 23 neg, 18 div, 4 sqrt, 7 trans, 30 cmp, 24 branch, 7 call, 21
 * abs (worst-case path, called functions included).
 */
void att_quat_slerp_jacobian_q1_f32(const float q0[4], const float q1[4], float t, float J[16])
{
    const float q00 = q0[0];
    const float q01 = q0[1];
    const float q02 = q0[2];
    const float q03 = q0[3];
    const float in_p[4] = {q00, -q01, -q02, -q03};
    float out_r[4];
    att_quat_multiply_f32(in_p, q1, out_r);
    const float in_p2[4] = {q00, -q01, -q02, -q03};
    float out_J[16];
    att_quat_multiply_jacobian_q_f32(in_p2, q1, out_J);
    float out_phi[3];
    att_quat_to_rotvec_f32(out_r, out_phi);
    float out_J2[12];
    att_quat_to_rotvec_jacobian_f32(out_r, out_J2);
    const float D_p0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const float D_p0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const float D_p0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const float D_p0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const float D_p1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const float D_p1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const float D_p1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const float D_p1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const float D_p2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const float D_p2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const float D_p2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const float D_p2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
    const float in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_q[4];
    att_rotvec_to_quat_f32(in_phi, out_q);
    const float in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_J3[12];
    att_rotvec_to_quat_jacobian_f32(in_phi2, out_J3);
    const float zt0 = out_J3[0]*t;
    const float zt1 = out_J3[1]*t;
    const float zt2 = out_J3[2]*t;
    const float zt3 = out_J3[3]*t;
    const float zt4 = out_J3[4]*t;
    const float zt5 = out_J3[5]*t;
    const float zt6 = out_J3[6]*t;
    const float zt7 = out_J3[7]*t;
    const float zt8 = out_J3[8]*t;
    const float zt9 = out_J3[9]*t;
    const float zt10 = out_J3[10]*t;
    const float zt11 = out_J3[11]*t;
    const float D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2;
    const float D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2;
    const float D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2;
    const float D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2;
    const float D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5;
    const float D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5;
    const float D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5;
    const float D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5;
    const float D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8;
    const float D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8;
    const float D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8;
    const float D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8;
    const float D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11;
    const float D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11;
    const float D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11;
    const float D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11;
    float out_J4[16];
    att_quat_multiply_jacobian_q_f32(q0, out_q, out_J4);
    const float D_r0_0 = D_e0_0*out_J4[0] + D_e1_0*out_J4[1] + D_e2_0*out_J4[2] + D_e3_0*out_J4[3];
    const float D_r0_1 = D_e0_1*out_J4[0] + D_e1_1*out_J4[1] + D_e2_1*out_J4[2] + D_e3_1*out_J4[3];
    const float D_r0_2 = D_e0_2*out_J4[0] + D_e1_2*out_J4[1] + D_e2_2*out_J4[2] + D_e3_2*out_J4[3];
    const float D_r0_3 = D_e0_3*out_J4[0] + D_e1_3*out_J4[1] + D_e2_3*out_J4[2] + D_e3_3*out_J4[3];
    const float D_r1_0 = D_e0_0*out_J4[4] + D_e1_0*out_J4[5] + D_e2_0*out_J4[6] + D_e3_0*out_J4[7];
    const float D_r1_1 = D_e0_1*out_J4[4] + D_e1_1*out_J4[5] + D_e2_1*out_J4[6] + D_e3_1*out_J4[7];
    const float D_r1_2 = D_e0_2*out_J4[4] + D_e1_2*out_J4[5] + D_e2_2*out_J4[6] + D_e3_2*out_J4[7];
    const float D_r1_3 = D_e0_3*out_J4[4] + D_e1_3*out_J4[5] + D_e2_3*out_J4[6] + D_e3_3*out_J4[7];
    const float D_r2_0 = D_e0_0*out_J4[8] + D_e1_0*out_J4[9] + D_e2_0*out_J4[10] + D_e3_0*out_J4[11];
    const float D_r2_1 = D_e0_1*out_J4[8] + D_e1_1*out_J4[9] + D_e2_1*out_J4[10] + D_e3_1*out_J4[11];
    const float D_r2_2 = D_e0_2*out_J4[8] + D_e1_2*out_J4[9] + D_e2_2*out_J4[10] + D_e3_2*out_J4[11];
    const float D_r2_3 = D_e0_3*out_J4[8] + D_e1_3*out_J4[9] + D_e2_3*out_J4[10] + D_e3_3*out_J4[11];
    const float D_r3_0 = D_e0_0*out_J4[12] + D_e1_0*out_J4[13] + D_e2_0*out_J4[14] + D_e3_0*out_J4[15];
    const float D_r3_1 = D_e0_1*out_J4[12] + D_e1_1*out_J4[13] + D_e2_1*out_J4[14] + D_e3_1*out_J4[15];
    const float D_r3_2 = D_e0_2*out_J4[12] + D_e1_2*out_J4[13] + D_e2_2*out_J4[14] + D_e3_2*out_J4[15];
    const float D_r3_3 = D_e0_3*out_J4[12] + D_e1_3*out_J4[13] + D_e2_3*out_J4[14] + D_e3_3*out_J4[15];
    J[0] = D_r0_0;
    J[1] = D_r0_1;
    J[2] = D_r0_2;
    J[3] = D_r0_3;
    J[4] = D_r1_0;
    J[5] = D_r1_1;
    J[6] = D_r1_2;
    J[7] = D_r1_3;
    J[8] = D_r2_0;
    J[9] = D_r2_1;
    J[10] = D_r2_2;
    J[11] = D_r2_3;
    J[12] = D_r3_0;
    J[13] = D_r3_1;
    J[14] = D_r3_2;
    J[15] = D_r3_3;
}

/*
 * Jacobian of quat_slerp with respect to t: J[i, j] = d out_i / d t_j, rows = q (4) flattened
 * row-major, columns = t flattened row-major; d/dt. Derived from quat_slerp's steps (same
 * branches; Taylor arms with their own derived series).
 * Operations: 151 mul, 73 add, 13 neg, 10 div, 3 sqrt, 5 trans, 16 cmp, 14 branch, 5 call, 13
 * abs (worst-case path, called functions included).
 */
void att_quat_slerp_jacobian_t_f32(const float q0[4], const float q1[4], float t, float J[4])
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
    const float in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    float out_J[12];
    att_rotvec_to_quat_jacobian_f32(in_phi2, out_J);
    const float D_e0_0 = out_J[0]*out_phi[0] + out_J[1]*out_phi[1] + out_J[2]*out_phi[2];
    const float D_e1_0 = out_J[3]*out_phi[0] + out_J[4]*out_phi[1] + out_J[5]*out_phi[2];
    const float D_e2_0 = out_J[6]*out_phi[0] + out_J[7]*out_phi[1] + out_J[8]*out_phi[2];
    const float D_e3_0 = out_J[9]*out_phi[0] + out_J[10]*out_phi[1] + out_J[11]*out_phi[2];
    float out_J2[16];
    att_quat_multiply_jacobian_q_f32(q0, out_q, out_J2);
    const float D_r0_0 = D_e0_0*out_J2[0] + D_e1_0*out_J2[1] + D_e2_0*out_J2[2] + D_e3_0*out_J2[3];
    const float D_r1_0 = D_e0_0*out_J2[4] + D_e1_0*out_J2[5] + D_e2_0*out_J2[6] + D_e3_0*out_J2[7];
    const float D_r2_0 = D_e0_0*out_J2[8] + D_e1_0*out_J2[9] + D_e2_0*out_J2[10] + D_e3_0*out_J2[11];
    const float D_r3_0 = D_e0_0*out_J2[12] + D_e1_0*out_J2[13] + D_e2_0*out_J2[14] + D_e3_0*out_J2[15];
    J[0] = D_r0_0;
    J[1] = D_r1_0;
    J[2] = D_r2_0;
    J[3] = D_r3_0;
}

/*
 * Jacobian of quat_from_two_vectors with respect to a: J[i, j] = d out_i / d a_j, rows = q (4)
 * flattened row-major, columns = a flattened row-major; ambient: d/da in R^3; the result is
 * homogeneous of degree 0, so J a = 0. Derived from quat_from_two_vectors's steps (same
 * branches; Taylor arms with their own derived series).
 * Operations: 143 mul, 62 add, 7 neg, 11 div, 6 sqrt, 10 cmp, 7 branch, 18 abs (worst-case path,
 * called functions included).
 */
void att_quat_from_two_vectors_jacobian_a_f32(const float a[3], const float b[3], float J[12])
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
    const float zt2 = sa0*sa0 + sa1*sa1 + sa2*sa2;
    const float zt3 = 1.0F/zt2;
    const float sb0 = b0*zt1;
    const float sb1 = b1*zt1;
    const float sb2 = b2*zt1;
    const float D_sa0_0 = zt0;
    const float D_sa1_1 = zt0;
    const float D_sa2_2 = zt0;
    const float ia = 1.0F/sqrtf(zt2);
    const float zt4 = ia*sa0;
    const float zt5 = ia*sa1;
    const float zt6 = ia*sa2;
    const float ib = 1.0F/sqrtf(sb0*sb0 + sb1*sb1 + sb2*sb2);
    const float D_ia_0 = -D_sa0_0*zt3*zt4;
    const float D_ia_1 = -D_sa1_1*zt3*zt5;
    const float D_ia_2 = -D_sa2_2*zt3*zt6;
    const float u0 = zt4;
    const float u1 = zt5;
    const float u2 = zt6;
    const float w0 = ib*sb0;
    const float w1 = ib*sb1;
    const float w2 = ib*sb2;
    const float D_u0_0 = D_ia_0*sa0 + D_sa0_0*ia;
    const float D_u0_1 = D_ia_1*sa0;
    const float D_u0_2 = D_ia_2*sa0;
    const float D_u1_0 = D_ia_0*sa1;
    const float D_u1_1 = D_ia_1*sa1 + D_sa1_1*ia;
    const float D_u1_2 = D_ia_2*sa1;
    const float D_u2_0 = D_ia_0*sa2;
    const float D_u2_1 = D_ia_1*sa2;
    const float D_u2_2 = D_ia_2*sa2 + D_sa2_2*ia;
    const float x0 = u1*w2 - u2*w1;
    const float zt7 = 2.0F*x0;
    const float x1 = u2*w0 - u0*w2;
    const float zt8 = 2.0F*x1;
    const float x2 = u0*w1 - u1*w0;
    const float zt9 = 2.0F*x2;
    const float c = u0*w0 + u1*w1 + u2*w2;
    const float D_x0_0 = D_u1_0*w2 - D_u2_0*w1;
    const float D_x0_1 = D_u1_1*w2 - D_u2_1*w1;
    const float D_x0_2 = D_u1_2*w2 - D_u2_2*w1;
    const float D_x1_0 = D_u2_0*w0 - D_u0_0*w2;
    const float D_x1_1 = D_u2_1*w0 - D_u0_1*w2;
    const float D_x1_2 = D_u2_2*w0 - D_u0_2*w2;
    const float D_x2_0 = D_u0_0*w1 - D_u1_0*w0;
    const float D_x2_1 = D_u0_1*w1 - D_u1_1*w0;
    const float D_x2_2 = D_u0_2*w1 - D_u1_2*w0;
    const float D_c_0 = D_u0_0*w0 + D_u1_0*w1 + D_u2_0*w2;
    const float D_c_1 = D_u0_1*w0 + D_u1_1*w1 + D_u2_1*w2;
    const float D_c_2 = D_u0_2*w0 + D_u1_2*w1 + D_u2_2*w2;
    const float s2 = x0*x0 + x1*x1 + x2*x2;
    const float D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9;
    const float D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9;
    const float D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9;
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
    float D_n0_0;
    float D_n0_1;
    float D_n0_2;
    float D_n1_0;
    float D_n1_1;
    float D_n1_2;
    float D_n2_0;
    float D_n2_1;
    float D_n2_2;
    if ((fabsf(u0) <= fabsf(u1)) && (fabsf(u0) <= fabsf(u2))) {  /* x smallest */
        D_n0_0 = 0.0F;
        D_n0_1 = 0.0F;
        D_n0_2 = 0.0F;
        D_n1_0 = D_u2_0;
        D_n1_1 = D_u2_1;
        D_n1_2 = D_u2_2;
        D_n2_0 = -D_u1_0;
        D_n2_1 = -D_u1_1;
        D_n2_2 = -D_u1_2;
    } else if (fabsf(u1) <= fabsf(u2)) {  /* y smallest */
        D_n0_0 = -D_u2_0;
        D_n0_1 = -D_u2_1;
        D_n0_2 = -D_u2_2;
        D_n1_0 = 0.0F;
        D_n1_1 = 0.0F;
        D_n1_2 = 0.0F;
        D_n2_0 = D_u0_0;
        D_n2_1 = D_u0_1;
        D_n2_2 = D_u0_2;
    } else {  /* z smallest */
        D_n0_0 = D_u1_0;
        D_n0_1 = D_u1_1;
        D_n0_2 = D_u1_2;
        D_n1_0 = -D_u0_0;
        D_n1_1 = -D_u0_1;
        D_n1_2 = -D_u0_2;
        D_n2_0 = 0.0F;
        D_n2_1 = 0.0F;
        D_n2_2 = 0.0F;
    }
    const float pn = 1.0F/sqrtf(n0*n0 + n1*n1 + n2*n2);
    float qw;
    float D_root0;
    if (c >= 0.0F) {  /* angle <= 90 degrees */
        qw = sqrtf(0.5F*c + 0.5F);
        D_root0 = 1.0F;
    } else {  /* angle > 90 degrees */
        const float zt10 = sqrtf(2.0F - 2.0F*c);
        qw = sqrtf(s2)/zt10;
        D_root0 = zt10;
    }
    float D_qw_0;
    float D_qw_1;
    float D_qw_2;
    if (c >= 0.0F) {  /* angle <= 90 degrees */
        const float zt11 = 0.25F*qw/(0.5F*c + 0.5F);
        D_qw_0 = D_c_0*zt11;
        D_qw_1 = D_c_1*zt11;
        D_qw_2 = D_c_2*zt11;
    } else {  /* angle > 90 degrees */
        const float zt12 = sqrtf(s2);
        const float zt13 = zt12/(D_root0*D_root0*D_root0);
        const float zt14 = 0.5F/(D_root0*zt12);
        D_qw_0 = D_c_0*zt13 + D_s2_0*zt14;
        D_qw_1 = D_c_1*zt13 + D_s2_1*zt14;
        D_qw_2 = D_c_2*zt13 + D_s2_2*zt14;
    }
    float D_qa0_0;
    float D_qa0_1;
    float D_qa0_2;
    float D_qa1_0;
    float D_qa1_1;
    float D_qa1_2;
    float D_qa2_0;
    float D_qa2_1;
    float D_qa2_2;
    float D_qa3_0;
    float D_qa3_1;
    float D_qa3_2;
    if ((c < 0.0F) && (s2 < ATT_ANTIPARALLEL_F32)) {  /* antiparallel */
        const float zt15 = 2.0F*n0;
        const float zt16 = 2.0F*n1;
        const float zt17 = 2.0F*n2;
        const float zt18 = D_n0_0*zt15 + D_n1_0*zt16 + D_n2_0*zt17;
        const float zt19 = 0.5F*pn/(n0*n0 + n1*n1 + n2*n2);
        const float zt20 = n0*zt19;
        const float zt21 = D_n0_1*zt15 + D_n1_1*zt16 + D_n2_1*zt17;
        const float zt22 = D_n0_2*zt15 + D_n1_2*zt16 + D_n2_2*zt17;
        const float zt23 = n1*zt19;
        const float zt24 = n2*zt19;
        D_qa0_0 = 0.0F;
        D_qa0_1 = 0.0F;
        D_qa0_2 = 0.0F;
        D_qa1_0 = D_n0_0*pn - zt18*zt20;
        D_qa1_1 = D_n0_1*pn - zt20*zt21;
        D_qa1_2 = D_n0_2*pn - zt20*zt22;
        D_qa2_0 = D_n1_0*pn - zt18*zt23;
        D_qa2_1 = D_n1_1*pn - zt21*zt23;
        D_qa2_2 = D_n1_2*pn - zt22*zt23;
        D_qa3_0 = D_n2_0*pn - zt18*zt24;
        D_qa3_1 = D_n2_1*pn - zt21*zt24;
        D_qa3_2 = D_n2_2*pn - zt22*zt24;
    } else {  /* general */
        const float zt25 = 1.0F/qw;
        const float zt26 = 0.5F/(qw*qw);
        const float zt27 = x0*zt26;
        const float zt28 = x1*zt26;
        const float zt29 = x2*zt26;
        D_qa0_0 = D_qw_0;
        D_qa0_1 = D_qw_1;
        D_qa0_2 = D_qw_2;
        D_qa1_0 = 0.5F*D_x0_0*zt25 - D_qw_0*zt27;
        D_qa1_1 = 0.5F*D_x0_1*zt25 - D_qw_1*zt27;
        D_qa1_2 = 0.5F*D_x0_2*zt25 - D_qw_2*zt27;
        D_qa2_0 = 0.5F*D_x1_0*zt25 - D_qw_0*zt28;
        D_qa2_1 = 0.5F*D_x1_1*zt25 - D_qw_1*zt28;
        D_qa2_2 = 0.5F*D_x1_2*zt25 - D_qw_2*zt28;
        D_qa3_0 = 0.5F*D_x2_0*zt25 - D_qw_0*zt29;
        D_qa3_1 = 0.5F*D_x2_1*zt25 - D_qw_1*zt29;
        D_qa3_2 = 0.5F*D_x2_2*zt25 - D_qw_2*zt29;
    }
    J[0] = D_qa0_0;
    J[1] = D_qa0_1;
    J[2] = D_qa0_2;
    J[3] = D_qa1_0;
    J[4] = D_qa1_1;
    J[5] = D_qa1_2;
    J[6] = D_qa2_0;
    J[7] = D_qa2_1;
    J[8] = D_qa2_2;
    J[9] = D_qa3_0;
    J[10] = D_qa3_1;
    J[11] = D_qa3_2;
}

/*
 * Jacobian of quat_from_two_vectors with respect to b: J[i, j] = d out_i / d b_j, rows = q (4)
 * flattened row-major, columns = b flattened row-major; ambient: d/db in R^3; the result is
 * homogeneous of degree 0, so J b = 0. Derived from quat_from_two_vectors's steps (same
 * branches; Taylor arms with their own derived series).
 * Operations: 134 mul, 52 add, 3 neg, 10 div, 5 sqrt, 4 cmp, 3 branch, 6 abs (worst-case path,
 * called functions included).
 */
void att_quat_from_two_vectors_jacobian_b_f32(const float a[3], const float b[3], float J[12])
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
    const float zt2 = sb0*sb0 + sb1*sb1 + sb2*sb2;
    const float zt3 = 1.0F/zt2;
    const float D_sb0_0 = zt1;
    const float D_sb1_1 = zt1;
    const float D_sb2_2 = zt1;
    const float ia = 1.0F/sqrtf(sa0*sa0 + sa1*sa1 + sa2*sa2);
    const float ib = 1.0F/sqrtf(zt2);
    const float zt4 = ib*sb0;
    const float zt5 = ib*sb1;
    const float zt6 = ib*sb2;
    const float D_ib_0 = -D_sb0_0*zt3*zt4;
    const float D_ib_1 = -D_sb1_1*zt3*zt5;
    const float D_ib_2 = -D_sb2_2*zt3*zt6;
    const float u0 = ia*sa0;
    const float u1 = ia*sa1;
    const float u2 = ia*sa2;
    const float w0 = zt4;
    const float w1 = zt5;
    const float w2 = zt6;
    const float D_w0_0 = D_ib_0*sb0 + D_sb0_0*ib;
    const float D_w0_1 = D_ib_1*sb0;
    const float D_w0_2 = D_ib_2*sb0;
    const float D_w1_0 = D_ib_0*sb1;
    const float D_w1_1 = D_ib_1*sb1 + D_sb1_1*ib;
    const float D_w1_2 = D_ib_2*sb1;
    const float D_w2_0 = D_ib_0*sb2;
    const float D_w2_1 = D_ib_1*sb2;
    const float D_w2_2 = D_ib_2*sb2 + D_sb2_2*ib;
    const float x0 = u1*w2 - u2*w1;
    const float zt7 = 2.0F*x0;
    const float x1 = u2*w0 - u0*w2;
    const float zt8 = 2.0F*x1;
    const float x2 = u0*w1 - u1*w0;
    const float zt9 = 2.0F*x2;
    const float c = u0*w0 + u1*w1 + u2*w2;
    const float D_x0_0 = D_w2_0*u1 - D_w1_0*u2;
    const float D_x0_1 = D_w2_1*u1 - D_w1_1*u2;
    const float D_x0_2 = D_w2_2*u1 - D_w1_2*u2;
    const float D_x1_0 = D_w0_0*u2 - D_w2_0*u0;
    const float D_x1_1 = D_w0_1*u2 - D_w2_1*u0;
    const float D_x1_2 = D_w0_2*u2 - D_w2_2*u0;
    const float D_x2_0 = D_w1_0*u0 - D_w0_0*u1;
    const float D_x2_1 = D_w1_1*u0 - D_w0_1*u1;
    const float D_x2_2 = D_w1_2*u0 - D_w0_2*u1;
    const float D_c_0 = D_w0_0*u0 + D_w1_0*u1 + D_w2_0*u2;
    const float D_c_1 = D_w0_1*u0 + D_w1_1*u1 + D_w2_1*u2;
    const float D_c_2 = D_w0_2*u0 + D_w1_2*u1 + D_w2_2*u2;
    const float s2 = x0*x0 + x1*x1 + x2*x2;
    const float D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9;
    const float D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9;
    const float D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9;
    float qw;
    float D_root0;
    if (c >= 0.0F) {  /* angle <= 90 degrees */
        qw = sqrtf(0.5F*c + 0.5F);
        D_root0 = 1.0F;
    } else {  /* angle > 90 degrees */
        const float zt10 = sqrtf(2.0F - 2.0F*c);
        qw = sqrtf(s2)/zt10;
        D_root0 = zt10;
    }
    float D_qw_0;
    float D_qw_1;
    float D_qw_2;
    if (c >= 0.0F) {  /* angle <= 90 degrees */
        const float zt11 = 0.25F*qw/(0.5F*c + 0.5F);
        D_qw_0 = D_c_0*zt11;
        D_qw_1 = D_c_1*zt11;
        D_qw_2 = D_c_2*zt11;
    } else {  /* angle > 90 degrees */
        const float zt12 = sqrtf(s2);
        const float zt13 = zt12/(D_root0*D_root0*D_root0);
        const float zt14 = 0.5F/(D_root0*zt12);
        D_qw_0 = D_c_0*zt13 + D_s2_0*zt14;
        D_qw_1 = D_c_1*zt13 + D_s2_1*zt14;
        D_qw_2 = D_c_2*zt13 + D_s2_2*zt14;
    }
    float D_qa0_0;
    float D_qa0_1;
    float D_qa0_2;
    float D_qa1_0;
    float D_qa1_1;
    float D_qa1_2;
    float D_qa2_0;
    float D_qa2_1;
    float D_qa2_2;
    float D_qa3_0;
    float D_qa3_1;
    float D_qa3_2;
    if ((c < 0.0F) && (s2 < ATT_ANTIPARALLEL_F32)) {  /* antiparallel */
        D_qa0_0 = 0.0F;
        D_qa0_1 = 0.0F;
        D_qa0_2 = 0.0F;
        D_qa1_0 = 0.0F;
        D_qa1_1 = 0.0F;
        D_qa1_2 = 0.0F;
        D_qa2_0 = 0.0F;
        D_qa2_1 = 0.0F;
        D_qa2_2 = 0.0F;
        D_qa3_0 = 0.0F;
        D_qa3_1 = 0.0F;
        D_qa3_2 = 0.0F;
    } else {  /* general */
        const float zt15 = 1.0F/qw;
        const float zt16 = 0.5F/(qw*qw);
        const float zt17 = x0*zt16;
        const float zt18 = x1*zt16;
        const float zt19 = x2*zt16;
        D_qa0_0 = D_qw_0;
        D_qa0_1 = D_qw_1;
        D_qa0_2 = D_qw_2;
        D_qa1_0 = 0.5F*D_x0_0*zt15 - D_qw_0*zt17;
        D_qa1_1 = 0.5F*D_x0_1*zt15 - D_qw_1*zt17;
        D_qa1_2 = 0.5F*D_x0_2*zt15 - D_qw_2*zt17;
        D_qa2_0 = 0.5F*D_x1_0*zt15 - D_qw_0*zt18;
        D_qa2_1 = 0.5F*D_x1_1*zt15 - D_qw_1*zt18;
        D_qa2_2 = 0.5F*D_x1_2*zt15 - D_qw_2*zt18;
        D_qa3_0 = 0.5F*D_x2_0*zt15 - D_qw_0*zt19;
        D_qa3_1 = 0.5F*D_x2_1*zt15 - D_qw_1*zt19;
        D_qa3_2 = 0.5F*D_x2_2*zt15 - D_qw_2*zt19;
    }
    J[0] = D_qa0_0;
    J[1] = D_qa0_1;
    J[2] = D_qa0_2;
    J[3] = D_qa1_0;
    J[4] = D_qa1_1;
    J[5] = D_qa1_2;
    J[6] = D_qa2_0;
    J[7] = D_qa2_1;
    J[8] = D_qa2_2;
    J[9] = D_qa3_0;
    J[10] = D_qa3_1;
    J[11] = D_qa3_2;
}

/*
 * Jacobian of dcm_orthonormalize with respect to R: J[i, j] = d out_i / d R_j, rows = Q (9)
 * flattened row-major, columns = R flattened row-major; d/dR in R^9. Derived from
 * dcm_orthonormalize's steps (same branches; Taylor arms with their own derived series).
 * Operations: 5472 mul, 3773 add, 82 neg, 18 div, 2 sqrt, 2 cmp, 2 branch (worst-case path,
 * called functions included).
 */
void att_dcm_orthonormalize_jacobian_f32(const float R[9], float J[81])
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
    const float nf2 = R00*R00 + R01*R01 + R02*R02 + R10*R10 + R11*R11 + R12*R12 + R20*R20 + R21*R21 + R22*R22;
    const float zt0 = 1.7320508F*sqrtf(1.0F/nf2);
    const float D_nf2_0 = 2.0F*R00;
    const float D_nf2_1 = 2.0F*R01;
    const float D_nf2_2 = 2.0F*R02;
    const float D_nf2_3 = 2.0F*R10;
    const float D_nf2_4 = 2.0F*R11;
    const float D_nf2_5 = 2.0F*R12;
    const float D_nf2_6 = 2.0F*R20;
    const float D_nf2_7 = 2.0F*R21;
    const float D_nf2_8 = 2.0F*R22;
    const float xr0 = R00*zt0;
    const float xr1 = R01*zt0;
    const float xr2 = R02*zt0;
    const float xr3 = R10*zt0;
    const float xr4 = R11*zt0;
    const float xr5 = R12*zt0;
    const float xr6 = R20*zt0;
    const float xr7 = R21*zt0;
    const float xr8 = R22*zt0;
    const float det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(xr5*xr6 - xr3*xr8) + xr2*(xr3*xr7 - xr4*xr6);
    float x0_0;
    float x0_1;
    float x0_2;
    float x0_3;
    float x0_4;
    float x0_5;
    float x0_6;
    float x0_7;
    float x0_8;
    if (det0 > 0.0F) {  /* det R > 0 */
        x0_0 = xr0;
        x0_1 = xr1;
        x0_2 = xr2;
        x0_3 = xr3;
        x0_4 = xr4;
        x0_5 = xr5;
        x0_6 = xr6;
        x0_7 = xr7;
        x0_8 = xr8;
    } else {  /* det R <= 0 (or non-finite): NaN */
        x0_0 = NAN;
        x0_1 = NAN;
        x0_2 = NAN;
        x0_3 = NAN;
        x0_4 = NAN;
        x0_5 = NAN;
        x0_6 = NAN;
        x0_7 = NAN;
        x0_8 = NAN;
    }
    float D_x0_0_0;
    float D_x0_0_1;
    float D_x0_0_2;
    float D_x0_0_3;
    float D_x0_0_4;
    float D_x0_0_5;
    float D_x0_0_6;
    float D_x0_0_7;
    float D_x0_0_8;
    float D_x0_1_0;
    float D_x0_1_1;
    float D_x0_1_2;
    float D_x0_1_3;
    float D_x0_1_4;
    float D_x0_1_5;
    float D_x0_1_6;
    float D_x0_1_7;
    float D_x0_1_8;
    float D_x0_2_0;
    float D_x0_2_1;
    float D_x0_2_2;
    float D_x0_2_3;
    float D_x0_2_4;
    float D_x0_2_5;
    float D_x0_2_6;
    float D_x0_2_7;
    float D_x0_2_8;
    float D_x0_3_0;
    float D_x0_3_1;
    float D_x0_3_2;
    float D_x0_3_3;
    float D_x0_3_4;
    float D_x0_3_5;
    float D_x0_3_6;
    float D_x0_3_7;
    float D_x0_3_8;
    float D_x0_4_0;
    float D_x0_4_1;
    float D_x0_4_2;
    float D_x0_4_3;
    float D_x0_4_4;
    float D_x0_4_5;
    float D_x0_4_6;
    float D_x0_4_7;
    float D_x0_4_8;
    float D_x0_5_0;
    float D_x0_5_1;
    float D_x0_5_2;
    float D_x0_5_3;
    float D_x0_5_4;
    float D_x0_5_5;
    float D_x0_5_6;
    float D_x0_5_7;
    float D_x0_5_8;
    float D_x0_6_0;
    float D_x0_6_1;
    float D_x0_6_2;
    float D_x0_6_3;
    float D_x0_6_4;
    float D_x0_6_5;
    float D_x0_6_6;
    float D_x0_6_7;
    float D_x0_6_8;
    float D_x0_7_0;
    float D_x0_7_1;
    float D_x0_7_2;
    float D_x0_7_3;
    float D_x0_7_4;
    float D_x0_7_5;
    float D_x0_7_6;
    float D_x0_7_7;
    float D_x0_7_8;
    float D_x0_8_0;
    float D_x0_8_1;
    float D_x0_8_2;
    float D_x0_8_3;
    float D_x0_8_4;
    float D_x0_8_5;
    float D_x0_8_6;
    float D_x0_8_7;
    float D_x0_8_8;
    if (det0 > 0.0F) {  /* det R > 0 */
        const float zt1 = 1.7320508F;
        const float zt2 = 1.0F/nf2;
        const float zt3 = sqrtf(zt2);
        const float zt15 = zt1*zt3;
        const float zt4 = -zt15;
        const float zt5 = 0.5F*zt15*zt2;
        const float zt6 = R00*zt5;
        const float zt7 = R01*zt5;
        const float zt8 = R02*zt5;
        const float zt9 = R10*zt5;
        const float zt10 = R11*zt5;
        const float zt11 = R12*zt5;
        const float zt12 = R20*zt5;
        const float zt13 = R21*zt5;
        const float zt14 = R22*zt5;
        D_x0_0_0 = -D_nf2_0*zt6 - zt4;
        D_x0_0_1 = -D_nf2_1*zt6;
        D_x0_0_2 = -D_nf2_2*zt6;
        D_x0_0_3 = -D_nf2_3*zt6;
        D_x0_0_4 = -D_nf2_4*zt6;
        D_x0_0_5 = -D_nf2_5*zt6;
        D_x0_0_6 = -D_nf2_6*zt6;
        D_x0_0_7 = -D_nf2_7*zt6;
        D_x0_0_8 = -D_nf2_8*zt6;
        D_x0_1_0 = -D_nf2_0*zt7;
        D_x0_1_1 = -D_nf2_1*zt7 - zt4;
        D_x0_1_2 = -D_nf2_2*zt7;
        D_x0_1_3 = -D_nf2_3*zt7;
        D_x0_1_4 = -D_nf2_4*zt7;
        D_x0_1_5 = -D_nf2_5*zt7;
        D_x0_1_6 = -D_nf2_6*zt7;
        D_x0_1_7 = -D_nf2_7*zt7;
        D_x0_1_8 = -D_nf2_8*zt7;
        D_x0_2_0 = -D_nf2_0*zt8;
        D_x0_2_1 = -D_nf2_1*zt8;
        D_x0_2_2 = -D_nf2_2*zt8 - zt4;
        D_x0_2_3 = -D_nf2_3*zt8;
        D_x0_2_4 = -D_nf2_4*zt8;
        D_x0_2_5 = -D_nf2_5*zt8;
        D_x0_2_6 = -D_nf2_6*zt8;
        D_x0_2_7 = -D_nf2_7*zt8;
        D_x0_2_8 = -D_nf2_8*zt8;
        D_x0_3_0 = -D_nf2_0*zt9;
        D_x0_3_1 = -D_nf2_1*zt9;
        D_x0_3_2 = -D_nf2_2*zt9;
        D_x0_3_3 = -D_nf2_3*zt9 - zt4;
        D_x0_3_4 = -D_nf2_4*zt9;
        D_x0_3_5 = -D_nf2_5*zt9;
        D_x0_3_6 = -D_nf2_6*zt9;
        D_x0_3_7 = -D_nf2_7*zt9;
        D_x0_3_8 = -D_nf2_8*zt9;
        D_x0_4_0 = -D_nf2_0*zt10;
        D_x0_4_1 = -D_nf2_1*zt10;
        D_x0_4_2 = -D_nf2_2*zt10;
        D_x0_4_3 = -D_nf2_3*zt10;
        D_x0_4_4 = -D_nf2_4*zt10 - zt4;
        D_x0_4_5 = -D_nf2_5*zt10;
        D_x0_4_6 = -D_nf2_6*zt10;
        D_x0_4_7 = -D_nf2_7*zt10;
        D_x0_4_8 = -D_nf2_8*zt10;
        D_x0_5_0 = -D_nf2_0*zt11;
        D_x0_5_1 = -D_nf2_1*zt11;
        D_x0_5_2 = -D_nf2_2*zt11;
        D_x0_5_3 = -D_nf2_3*zt11;
        D_x0_5_4 = -D_nf2_4*zt11;
        D_x0_5_5 = -D_nf2_5*zt11 - zt4;
        D_x0_5_6 = -D_nf2_6*zt11;
        D_x0_5_7 = -D_nf2_7*zt11;
        D_x0_5_8 = -D_nf2_8*zt11;
        D_x0_6_0 = -D_nf2_0*zt12;
        D_x0_6_1 = -D_nf2_1*zt12;
        D_x0_6_2 = -D_nf2_2*zt12;
        D_x0_6_3 = -D_nf2_3*zt12;
        D_x0_6_4 = -D_nf2_4*zt12;
        D_x0_6_5 = -D_nf2_5*zt12;
        D_x0_6_6 = -D_nf2_6*zt12 - zt4;
        D_x0_6_7 = -D_nf2_7*zt12;
        D_x0_6_8 = -D_nf2_8*zt12;
        D_x0_7_0 = -D_nf2_0*zt13;
        D_x0_7_1 = -D_nf2_1*zt13;
        D_x0_7_2 = -D_nf2_2*zt13;
        D_x0_7_3 = -D_nf2_3*zt13;
        D_x0_7_4 = -D_nf2_4*zt13;
        D_x0_7_5 = -D_nf2_5*zt13;
        D_x0_7_6 = -D_nf2_6*zt13;
        D_x0_7_7 = -D_nf2_7*zt13 - zt4;
        D_x0_7_8 = -D_nf2_8*zt13;
        D_x0_8_0 = -D_nf2_0*zt14;
        D_x0_8_1 = -D_nf2_1*zt14;
        D_x0_8_2 = -D_nf2_2*zt14;
        D_x0_8_3 = -D_nf2_3*zt14;
        D_x0_8_4 = -D_nf2_4*zt14;
        D_x0_8_5 = -D_nf2_5*zt14;
        D_x0_8_6 = -D_nf2_6*zt14;
        D_x0_8_7 = -D_nf2_7*zt14;
        D_x0_8_8 = -D_nf2_8*zt14 - zt4;
    } else {  /* det R <= 0 (or non-finite): NaN */
        D_x0_0_0 = NAN;
        D_x0_0_1 = NAN;
        D_x0_0_2 = NAN;
        D_x0_0_3 = NAN;
        D_x0_0_4 = NAN;
        D_x0_0_5 = NAN;
        D_x0_0_6 = NAN;
        D_x0_0_7 = NAN;
        D_x0_0_8 = NAN;
        D_x0_1_0 = NAN;
        D_x0_1_1 = NAN;
        D_x0_1_2 = NAN;
        D_x0_1_3 = NAN;
        D_x0_1_4 = NAN;
        D_x0_1_5 = NAN;
        D_x0_1_6 = NAN;
        D_x0_1_7 = NAN;
        D_x0_1_8 = NAN;
        D_x0_2_0 = NAN;
        D_x0_2_1 = NAN;
        D_x0_2_2 = NAN;
        D_x0_2_3 = NAN;
        D_x0_2_4 = NAN;
        D_x0_2_5 = NAN;
        D_x0_2_6 = NAN;
        D_x0_2_7 = NAN;
        D_x0_2_8 = NAN;
        D_x0_3_0 = NAN;
        D_x0_3_1 = NAN;
        D_x0_3_2 = NAN;
        D_x0_3_3 = NAN;
        D_x0_3_4 = NAN;
        D_x0_3_5 = NAN;
        D_x0_3_6 = NAN;
        D_x0_3_7 = NAN;
        D_x0_3_8 = NAN;
        D_x0_4_0 = NAN;
        D_x0_4_1 = NAN;
        D_x0_4_2 = NAN;
        D_x0_4_3 = NAN;
        D_x0_4_4 = NAN;
        D_x0_4_5 = NAN;
        D_x0_4_6 = NAN;
        D_x0_4_7 = NAN;
        D_x0_4_8 = NAN;
        D_x0_5_0 = NAN;
        D_x0_5_1 = NAN;
        D_x0_5_2 = NAN;
        D_x0_5_3 = NAN;
        D_x0_5_4 = NAN;
        D_x0_5_5 = NAN;
        D_x0_5_6 = NAN;
        D_x0_5_7 = NAN;
        D_x0_5_8 = NAN;
        D_x0_6_0 = NAN;
        D_x0_6_1 = NAN;
        D_x0_6_2 = NAN;
        D_x0_6_3 = NAN;
        D_x0_6_4 = NAN;
        D_x0_6_5 = NAN;
        D_x0_6_6 = NAN;
        D_x0_6_7 = NAN;
        D_x0_6_8 = NAN;
        D_x0_7_0 = NAN;
        D_x0_7_1 = NAN;
        D_x0_7_2 = NAN;
        D_x0_7_3 = NAN;
        D_x0_7_4 = NAN;
        D_x0_7_5 = NAN;
        D_x0_7_6 = NAN;
        D_x0_7_7 = NAN;
        D_x0_7_8 = NAN;
        D_x0_8_0 = NAN;
        D_x0_8_1 = NAN;
        D_x0_8_2 = NAN;
        D_x0_8_3 = NAN;
        D_x0_8_4 = NAN;
        D_x0_8_5 = NAN;
        D_x0_8_6 = NAN;
        D_x0_8_7 = NAN;
        D_x0_8_8 = NAN;
    }
    const float c0_0 = x0_4*x0_8 - x0_5*x0_7;
    const float c0_1 = x0_5*x0_6 - x0_3*x0_8;
    const float c0_2 = x0_3*x0_7 - x0_4*x0_6;
    const float c0_3 = x0_2*x0_7 - x0_1*x0_8;
    const float c0_4 = x0_0*x0_8 - x0_2*x0_6;
    const float c0_5 = x0_1*x0_6 - x0_0*x0_7;
    const float c0_6 = x0_1*x0_5 - x0_2*x0_4;
    const float c0_7 = x0_2*x0_3 - x0_0*x0_5;
    const float c0_8 = x0_0*x0_4 - x0_1*x0_3;
    const float D_c0_0_0 = D_x0_4_0*x0_8 + D_x0_8_0*x0_4 - D_x0_5_0*x0_7 - D_x0_7_0*x0_5;
    const float D_c0_0_1 = D_x0_4_1*x0_8 + D_x0_8_1*x0_4 - D_x0_5_1*x0_7 - D_x0_7_1*x0_5;
    const float D_c0_0_2 = D_x0_4_2*x0_8 + D_x0_8_2*x0_4 - D_x0_5_2*x0_7 - D_x0_7_2*x0_5;
    const float D_c0_0_3 = D_x0_4_3*x0_8 + D_x0_8_3*x0_4 - D_x0_5_3*x0_7 - D_x0_7_3*x0_5;
    const float D_c0_0_4 = D_x0_4_4*x0_8 + D_x0_8_4*x0_4 - D_x0_5_4*x0_7 - D_x0_7_4*x0_5;
    const float D_c0_0_5 = D_x0_4_5*x0_8 + D_x0_8_5*x0_4 - D_x0_5_5*x0_7 - D_x0_7_5*x0_5;
    const float D_c0_0_6 = D_x0_4_6*x0_8 + D_x0_8_6*x0_4 - D_x0_5_6*x0_7 - D_x0_7_6*x0_5;
    const float D_c0_0_7 = D_x0_4_7*x0_8 + D_x0_8_7*x0_4 - D_x0_5_7*x0_7 - D_x0_7_7*x0_5;
    const float D_c0_0_8 = D_x0_4_8*x0_8 + D_x0_8_8*x0_4 - D_x0_5_8*x0_7 - D_x0_7_8*x0_5;
    const float D_c0_1_0 = D_x0_5_0*x0_6 + D_x0_6_0*x0_5 - D_x0_3_0*x0_8 - D_x0_8_0*x0_3;
    const float D_c0_1_1 = D_x0_5_1*x0_6 + D_x0_6_1*x0_5 - D_x0_3_1*x0_8 - D_x0_8_1*x0_3;
    const float D_c0_1_2 = D_x0_5_2*x0_6 + D_x0_6_2*x0_5 - D_x0_3_2*x0_8 - D_x0_8_2*x0_3;
    const float D_c0_1_3 = D_x0_5_3*x0_6 + D_x0_6_3*x0_5 - D_x0_3_3*x0_8 - D_x0_8_3*x0_3;
    const float D_c0_1_4 = D_x0_5_4*x0_6 + D_x0_6_4*x0_5 - D_x0_3_4*x0_8 - D_x0_8_4*x0_3;
    const float D_c0_1_5 = D_x0_5_5*x0_6 + D_x0_6_5*x0_5 - D_x0_3_5*x0_8 - D_x0_8_5*x0_3;
    const float D_c0_1_6 = D_x0_5_6*x0_6 + D_x0_6_6*x0_5 - D_x0_3_6*x0_8 - D_x0_8_6*x0_3;
    const float D_c0_1_7 = D_x0_5_7*x0_6 + D_x0_6_7*x0_5 - D_x0_3_7*x0_8 - D_x0_8_7*x0_3;
    const float D_c0_1_8 = D_x0_5_8*x0_6 + D_x0_6_8*x0_5 - D_x0_3_8*x0_8 - D_x0_8_8*x0_3;
    const float D_c0_2_0 = D_x0_3_0*x0_7 + D_x0_7_0*x0_3 - D_x0_4_0*x0_6 - D_x0_6_0*x0_4;
    const float D_c0_2_1 = D_x0_3_1*x0_7 + D_x0_7_1*x0_3 - D_x0_4_1*x0_6 - D_x0_6_1*x0_4;
    const float D_c0_2_2 = D_x0_3_2*x0_7 + D_x0_7_2*x0_3 - D_x0_4_2*x0_6 - D_x0_6_2*x0_4;
    const float D_c0_2_3 = D_x0_3_3*x0_7 + D_x0_7_3*x0_3 - D_x0_4_3*x0_6 - D_x0_6_3*x0_4;
    const float D_c0_2_4 = D_x0_3_4*x0_7 + D_x0_7_4*x0_3 - D_x0_4_4*x0_6 - D_x0_6_4*x0_4;
    const float D_c0_2_5 = D_x0_3_5*x0_7 + D_x0_7_5*x0_3 - D_x0_4_5*x0_6 - D_x0_6_5*x0_4;
    const float D_c0_2_6 = D_x0_3_6*x0_7 + D_x0_7_6*x0_3 - D_x0_4_6*x0_6 - D_x0_6_6*x0_4;
    const float D_c0_2_7 = D_x0_3_7*x0_7 + D_x0_7_7*x0_3 - D_x0_4_7*x0_6 - D_x0_6_7*x0_4;
    const float D_c0_2_8 = D_x0_3_8*x0_7 + D_x0_7_8*x0_3 - D_x0_4_8*x0_6 - D_x0_6_8*x0_4;
    const float D_c0_3_0 = D_x0_2_0*x0_7 + D_x0_7_0*x0_2 - D_x0_1_0*x0_8 - D_x0_8_0*x0_1;
    const float D_c0_3_1 = D_x0_2_1*x0_7 + D_x0_7_1*x0_2 - D_x0_1_1*x0_8 - D_x0_8_1*x0_1;
    const float D_c0_3_2 = D_x0_2_2*x0_7 + D_x0_7_2*x0_2 - D_x0_1_2*x0_8 - D_x0_8_2*x0_1;
    const float D_c0_3_3 = D_x0_2_3*x0_7 + D_x0_7_3*x0_2 - D_x0_1_3*x0_8 - D_x0_8_3*x0_1;
    const float D_c0_3_4 = D_x0_2_4*x0_7 + D_x0_7_4*x0_2 - D_x0_1_4*x0_8 - D_x0_8_4*x0_1;
    const float D_c0_3_5 = D_x0_2_5*x0_7 + D_x0_7_5*x0_2 - D_x0_1_5*x0_8 - D_x0_8_5*x0_1;
    const float D_c0_3_6 = D_x0_2_6*x0_7 + D_x0_7_6*x0_2 - D_x0_1_6*x0_8 - D_x0_8_6*x0_1;
    const float D_c0_3_7 = D_x0_2_7*x0_7 + D_x0_7_7*x0_2 - D_x0_1_7*x0_8 - D_x0_8_7*x0_1;
    const float D_c0_3_8 = D_x0_2_8*x0_7 + D_x0_7_8*x0_2 - D_x0_1_8*x0_8 - D_x0_8_8*x0_1;
    const float D_c0_4_0 = D_x0_0_0*x0_8 + D_x0_8_0*x0_0 - D_x0_2_0*x0_6 - D_x0_6_0*x0_2;
    const float D_c0_4_1 = D_x0_0_1*x0_8 + D_x0_8_1*x0_0 - D_x0_2_1*x0_6 - D_x0_6_1*x0_2;
    const float D_c0_4_2 = D_x0_0_2*x0_8 + D_x0_8_2*x0_0 - D_x0_2_2*x0_6 - D_x0_6_2*x0_2;
    const float D_c0_4_3 = D_x0_0_3*x0_8 + D_x0_8_3*x0_0 - D_x0_2_3*x0_6 - D_x0_6_3*x0_2;
    const float D_c0_4_4 = D_x0_0_4*x0_8 + D_x0_8_4*x0_0 - D_x0_2_4*x0_6 - D_x0_6_4*x0_2;
    const float D_c0_4_5 = D_x0_0_5*x0_8 + D_x0_8_5*x0_0 - D_x0_2_5*x0_6 - D_x0_6_5*x0_2;
    const float D_c0_4_6 = D_x0_0_6*x0_8 + D_x0_8_6*x0_0 - D_x0_2_6*x0_6 - D_x0_6_6*x0_2;
    const float D_c0_4_7 = D_x0_0_7*x0_8 + D_x0_8_7*x0_0 - D_x0_2_7*x0_6 - D_x0_6_7*x0_2;
    const float D_c0_4_8 = D_x0_0_8*x0_8 + D_x0_8_8*x0_0 - D_x0_2_8*x0_6 - D_x0_6_8*x0_2;
    const float D_c0_5_0 = D_x0_1_0*x0_6 + D_x0_6_0*x0_1 - D_x0_0_0*x0_7 - D_x0_7_0*x0_0;
    const float D_c0_5_1 = D_x0_1_1*x0_6 + D_x0_6_1*x0_1 - D_x0_0_1*x0_7 - D_x0_7_1*x0_0;
    const float D_c0_5_2 = D_x0_1_2*x0_6 + D_x0_6_2*x0_1 - D_x0_0_2*x0_7 - D_x0_7_2*x0_0;
    const float D_c0_5_3 = D_x0_1_3*x0_6 + D_x0_6_3*x0_1 - D_x0_0_3*x0_7 - D_x0_7_3*x0_0;
    const float D_c0_5_4 = D_x0_1_4*x0_6 + D_x0_6_4*x0_1 - D_x0_0_4*x0_7 - D_x0_7_4*x0_0;
    const float D_c0_5_5 = D_x0_1_5*x0_6 + D_x0_6_5*x0_1 - D_x0_0_5*x0_7 - D_x0_7_5*x0_0;
    const float D_c0_5_6 = D_x0_1_6*x0_6 + D_x0_6_6*x0_1 - D_x0_0_6*x0_7 - D_x0_7_6*x0_0;
    const float D_c0_5_7 = D_x0_1_7*x0_6 + D_x0_6_7*x0_1 - D_x0_0_7*x0_7 - D_x0_7_7*x0_0;
    const float D_c0_5_8 = D_x0_1_8*x0_6 + D_x0_6_8*x0_1 - D_x0_0_8*x0_7 - D_x0_7_8*x0_0;
    const float D_c0_6_0 = D_x0_1_0*x0_5 + D_x0_5_0*x0_1 - D_x0_2_0*x0_4 - D_x0_4_0*x0_2;
    const float D_c0_6_1 = D_x0_1_1*x0_5 + D_x0_5_1*x0_1 - D_x0_2_1*x0_4 - D_x0_4_1*x0_2;
    const float D_c0_6_2 = D_x0_1_2*x0_5 + D_x0_5_2*x0_1 - D_x0_2_2*x0_4 - D_x0_4_2*x0_2;
    const float D_c0_6_3 = D_x0_1_3*x0_5 + D_x0_5_3*x0_1 - D_x0_2_3*x0_4 - D_x0_4_3*x0_2;
    const float D_c0_6_4 = D_x0_1_4*x0_5 + D_x0_5_4*x0_1 - D_x0_2_4*x0_4 - D_x0_4_4*x0_2;
    const float D_c0_6_5 = D_x0_1_5*x0_5 + D_x0_5_5*x0_1 - D_x0_2_5*x0_4 - D_x0_4_5*x0_2;
    const float D_c0_6_6 = D_x0_1_6*x0_5 + D_x0_5_6*x0_1 - D_x0_2_6*x0_4 - D_x0_4_6*x0_2;
    const float D_c0_6_7 = D_x0_1_7*x0_5 + D_x0_5_7*x0_1 - D_x0_2_7*x0_4 - D_x0_4_7*x0_2;
    const float D_c0_6_8 = D_x0_1_8*x0_5 + D_x0_5_8*x0_1 - D_x0_2_8*x0_4 - D_x0_4_8*x0_2;
    const float D_c0_7_0 = D_x0_2_0*x0_3 + D_x0_3_0*x0_2 - D_x0_0_0*x0_5 - D_x0_5_0*x0_0;
    const float D_c0_7_1 = D_x0_2_1*x0_3 + D_x0_3_1*x0_2 - D_x0_0_1*x0_5 - D_x0_5_1*x0_0;
    const float D_c0_7_2 = D_x0_2_2*x0_3 + D_x0_3_2*x0_2 - D_x0_0_2*x0_5 - D_x0_5_2*x0_0;
    const float D_c0_7_3 = D_x0_2_3*x0_3 + D_x0_3_3*x0_2 - D_x0_0_3*x0_5 - D_x0_5_3*x0_0;
    const float D_c0_7_4 = D_x0_2_4*x0_3 + D_x0_3_4*x0_2 - D_x0_0_4*x0_5 - D_x0_5_4*x0_0;
    const float D_c0_7_5 = D_x0_2_5*x0_3 + D_x0_3_5*x0_2 - D_x0_0_5*x0_5 - D_x0_5_5*x0_0;
    const float D_c0_7_6 = D_x0_2_6*x0_3 + D_x0_3_6*x0_2 - D_x0_0_6*x0_5 - D_x0_5_6*x0_0;
    const float D_c0_7_7 = D_x0_2_7*x0_3 + D_x0_3_7*x0_2 - D_x0_0_7*x0_5 - D_x0_5_7*x0_0;
    const float D_c0_7_8 = D_x0_2_8*x0_3 + D_x0_3_8*x0_2 - D_x0_0_8*x0_5 - D_x0_5_8*x0_0;
    const float D_c0_8_0 = D_x0_0_0*x0_4 + D_x0_4_0*x0_0 - D_x0_1_0*x0_3 - D_x0_3_0*x0_1;
    const float D_c0_8_1 = D_x0_0_1*x0_4 + D_x0_4_1*x0_0 - D_x0_1_1*x0_3 - D_x0_3_1*x0_1;
    const float D_c0_8_2 = D_x0_0_2*x0_4 + D_x0_4_2*x0_0 - D_x0_1_2*x0_3 - D_x0_3_2*x0_1;
    const float D_c0_8_3 = D_x0_0_3*x0_4 + D_x0_4_3*x0_0 - D_x0_1_3*x0_3 - D_x0_3_3*x0_1;
    const float D_c0_8_4 = D_x0_0_4*x0_4 + D_x0_4_4*x0_0 - D_x0_1_4*x0_3 - D_x0_3_4*x0_1;
    const float D_c0_8_5 = D_x0_0_5*x0_4 + D_x0_4_5*x0_0 - D_x0_1_5*x0_3 - D_x0_3_5*x0_1;
    const float D_c0_8_6 = D_x0_0_6*x0_4 + D_x0_4_6*x0_0 - D_x0_1_6*x0_3 - D_x0_3_6*x0_1;
    const float D_c0_8_7 = D_x0_0_7*x0_4 + D_x0_4_7*x0_0 - D_x0_1_7*x0_3 - D_x0_3_7*x0_1;
    const float D_c0_8_8 = D_x0_0_8*x0_4 + D_x0_4_8*x0_0 - D_x0_1_8*x0_3 - D_x0_3_8*x0_1;
    const float d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2;
    const float zt16 = 0.5F/d0;
    const float zt17 = 0.5F/(d0*d0);
    const float zt18 = c0_0*zt17;
    const float zt19 = c0_1*zt17;
    const float zt20 = c0_2*zt17;
    const float zt21 = c0_3*zt17;
    const float zt22 = c0_4*zt17;
    const float zt23 = c0_5*zt17;
    const float zt24 = c0_6*zt17;
    const float zt25 = c0_7*zt17;
    const float zt26 = c0_8*zt17;
    const float D_d0_0 = D_c0_0_0*x0_0 + D_c0_1_0*x0_1 + D_c0_2_0*x0_2 + D_x0_0_0*c0_0 + D_x0_1_0*c0_1 + D_x0_2_0*c0_2;
    const float D_d0_1 = D_c0_0_1*x0_0 + D_c0_1_1*x0_1 + D_c0_2_1*x0_2 + D_x0_0_1*c0_0 + D_x0_1_1*c0_1 + D_x0_2_1*c0_2;
    const float D_d0_2 = D_c0_0_2*x0_0 + D_c0_1_2*x0_1 + D_c0_2_2*x0_2 + D_x0_0_2*c0_0 + D_x0_1_2*c0_1 + D_x0_2_2*c0_2;
    const float D_d0_3 = D_c0_0_3*x0_0 + D_c0_1_3*x0_1 + D_c0_2_3*x0_2 + D_x0_0_3*c0_0 + D_x0_1_3*c0_1 + D_x0_2_3*c0_2;
    const float D_d0_4 = D_c0_0_4*x0_0 + D_c0_1_4*x0_1 + D_c0_2_4*x0_2 + D_x0_0_4*c0_0 + D_x0_1_4*c0_1 + D_x0_2_4*c0_2;
    const float D_d0_5 = D_c0_0_5*x0_0 + D_c0_1_5*x0_1 + D_c0_2_5*x0_2 + D_x0_0_5*c0_0 + D_x0_1_5*c0_1 + D_x0_2_5*c0_2;
    const float D_d0_6 = D_c0_0_6*x0_0 + D_c0_1_6*x0_1 + D_c0_2_6*x0_2 + D_x0_0_6*c0_0 + D_x0_1_6*c0_1 + D_x0_2_6*c0_2;
    const float D_d0_7 = D_c0_0_7*x0_0 + D_c0_1_7*x0_1 + D_c0_2_7*x0_2 + D_x0_0_7*c0_0 + D_x0_1_7*c0_1 + D_x0_2_7*c0_2;
    const float D_d0_8 = D_c0_0_8*x0_0 + D_c0_1_8*x0_1 + D_c0_2_8*x0_2 + D_x0_0_8*c0_0 + D_x0_1_8*c0_1 + D_x0_2_8*c0_2;
    const float x1_0 = c0_0*zt16 + 0.5F*x0_0;
    const float x1_1 = c0_1*zt16 + 0.5F*x0_1;
    const float x1_2 = c0_2*zt16 + 0.5F*x0_2;
    const float x1_3 = c0_3*zt16 + 0.5F*x0_3;
    const float x1_4 = c0_4*zt16 + 0.5F*x0_4;
    const float x1_5 = c0_5*zt16 + 0.5F*x0_5;
    const float x1_6 = c0_6*zt16 + 0.5F*x0_6;
    const float x1_7 = c0_7*zt16 + 0.5F*x0_7;
    const float x1_8 = c0_8*zt16 + 0.5F*x0_8;
    const float D_x1_0_0 = D_c0_0_0*zt16 + 0.5F*D_x0_0_0 - D_d0_0*zt18;
    const float D_x1_0_1 = D_c0_0_1*zt16 + 0.5F*D_x0_0_1 - D_d0_1*zt18;
    const float D_x1_0_2 = D_c0_0_2*zt16 + 0.5F*D_x0_0_2 - D_d0_2*zt18;
    const float D_x1_0_3 = D_c0_0_3*zt16 + 0.5F*D_x0_0_3 - D_d0_3*zt18;
    const float D_x1_0_4 = D_c0_0_4*zt16 + 0.5F*D_x0_0_4 - D_d0_4*zt18;
    const float D_x1_0_5 = D_c0_0_5*zt16 + 0.5F*D_x0_0_5 - D_d0_5*zt18;
    const float D_x1_0_6 = D_c0_0_6*zt16 + 0.5F*D_x0_0_6 - D_d0_6*zt18;
    const float D_x1_0_7 = D_c0_0_7*zt16 + 0.5F*D_x0_0_7 - D_d0_7*zt18;
    const float D_x1_0_8 = D_c0_0_8*zt16 + 0.5F*D_x0_0_8 - D_d0_8*zt18;
    const float D_x1_1_0 = D_c0_1_0*zt16 + 0.5F*D_x0_1_0 - D_d0_0*zt19;
    const float D_x1_1_1 = D_c0_1_1*zt16 + 0.5F*D_x0_1_1 - D_d0_1*zt19;
    const float D_x1_1_2 = D_c0_1_2*zt16 + 0.5F*D_x0_1_2 - D_d0_2*zt19;
    const float D_x1_1_3 = D_c0_1_3*zt16 + 0.5F*D_x0_1_3 - D_d0_3*zt19;
    const float D_x1_1_4 = D_c0_1_4*zt16 + 0.5F*D_x0_1_4 - D_d0_4*zt19;
    const float D_x1_1_5 = D_c0_1_5*zt16 + 0.5F*D_x0_1_5 - D_d0_5*zt19;
    const float D_x1_1_6 = D_c0_1_6*zt16 + 0.5F*D_x0_1_6 - D_d0_6*zt19;
    const float D_x1_1_7 = D_c0_1_7*zt16 + 0.5F*D_x0_1_7 - D_d0_7*zt19;
    const float D_x1_1_8 = D_c0_1_8*zt16 + 0.5F*D_x0_1_8 - D_d0_8*zt19;
    const float D_x1_2_0 = D_c0_2_0*zt16 + 0.5F*D_x0_2_0 - D_d0_0*zt20;
    const float D_x1_2_1 = D_c0_2_1*zt16 + 0.5F*D_x0_2_1 - D_d0_1*zt20;
    const float D_x1_2_2 = D_c0_2_2*zt16 + 0.5F*D_x0_2_2 - D_d0_2*zt20;
    const float D_x1_2_3 = D_c0_2_3*zt16 + 0.5F*D_x0_2_3 - D_d0_3*zt20;
    const float D_x1_2_4 = D_c0_2_4*zt16 + 0.5F*D_x0_2_4 - D_d0_4*zt20;
    const float D_x1_2_5 = D_c0_2_5*zt16 + 0.5F*D_x0_2_5 - D_d0_5*zt20;
    const float D_x1_2_6 = D_c0_2_6*zt16 + 0.5F*D_x0_2_6 - D_d0_6*zt20;
    const float D_x1_2_7 = D_c0_2_7*zt16 + 0.5F*D_x0_2_7 - D_d0_7*zt20;
    const float D_x1_2_8 = D_c0_2_8*zt16 + 0.5F*D_x0_2_8 - D_d0_8*zt20;
    const float D_x1_3_0 = D_c0_3_0*zt16 + 0.5F*D_x0_3_0 - D_d0_0*zt21;
    const float D_x1_3_1 = D_c0_3_1*zt16 + 0.5F*D_x0_3_1 - D_d0_1*zt21;
    const float D_x1_3_2 = D_c0_3_2*zt16 + 0.5F*D_x0_3_2 - D_d0_2*zt21;
    const float D_x1_3_3 = D_c0_3_3*zt16 + 0.5F*D_x0_3_3 - D_d0_3*zt21;
    const float D_x1_3_4 = D_c0_3_4*zt16 + 0.5F*D_x0_3_4 - D_d0_4*zt21;
    const float D_x1_3_5 = D_c0_3_5*zt16 + 0.5F*D_x0_3_5 - D_d0_5*zt21;
    const float D_x1_3_6 = D_c0_3_6*zt16 + 0.5F*D_x0_3_6 - D_d0_6*zt21;
    const float D_x1_3_7 = D_c0_3_7*zt16 + 0.5F*D_x0_3_7 - D_d0_7*zt21;
    const float D_x1_3_8 = D_c0_3_8*zt16 + 0.5F*D_x0_3_8 - D_d0_8*zt21;
    const float D_x1_4_0 = D_c0_4_0*zt16 + 0.5F*D_x0_4_0 - D_d0_0*zt22;
    const float D_x1_4_1 = D_c0_4_1*zt16 + 0.5F*D_x0_4_1 - D_d0_1*zt22;
    const float D_x1_4_2 = D_c0_4_2*zt16 + 0.5F*D_x0_4_2 - D_d0_2*zt22;
    const float D_x1_4_3 = D_c0_4_3*zt16 + 0.5F*D_x0_4_3 - D_d0_3*zt22;
    const float D_x1_4_4 = D_c0_4_4*zt16 + 0.5F*D_x0_4_4 - D_d0_4*zt22;
    const float D_x1_4_5 = D_c0_4_5*zt16 + 0.5F*D_x0_4_5 - D_d0_5*zt22;
    const float D_x1_4_6 = D_c0_4_6*zt16 + 0.5F*D_x0_4_6 - D_d0_6*zt22;
    const float D_x1_4_7 = D_c0_4_7*zt16 + 0.5F*D_x0_4_7 - D_d0_7*zt22;
    const float D_x1_4_8 = D_c0_4_8*zt16 + 0.5F*D_x0_4_8 - D_d0_8*zt22;
    const float D_x1_5_0 = D_c0_5_0*zt16 + 0.5F*D_x0_5_0 - D_d0_0*zt23;
    const float D_x1_5_1 = D_c0_5_1*zt16 + 0.5F*D_x0_5_1 - D_d0_1*zt23;
    const float D_x1_5_2 = D_c0_5_2*zt16 + 0.5F*D_x0_5_2 - D_d0_2*zt23;
    const float D_x1_5_3 = D_c0_5_3*zt16 + 0.5F*D_x0_5_3 - D_d0_3*zt23;
    const float D_x1_5_4 = D_c0_5_4*zt16 + 0.5F*D_x0_5_4 - D_d0_4*zt23;
    const float D_x1_5_5 = D_c0_5_5*zt16 + 0.5F*D_x0_5_5 - D_d0_5*zt23;
    const float D_x1_5_6 = D_c0_5_6*zt16 + 0.5F*D_x0_5_6 - D_d0_6*zt23;
    const float D_x1_5_7 = D_c0_5_7*zt16 + 0.5F*D_x0_5_7 - D_d0_7*zt23;
    const float D_x1_5_8 = D_c0_5_8*zt16 + 0.5F*D_x0_5_8 - D_d0_8*zt23;
    const float D_x1_6_0 = D_c0_6_0*zt16 + 0.5F*D_x0_6_0 - D_d0_0*zt24;
    const float D_x1_6_1 = D_c0_6_1*zt16 + 0.5F*D_x0_6_1 - D_d0_1*zt24;
    const float D_x1_6_2 = D_c0_6_2*zt16 + 0.5F*D_x0_6_2 - D_d0_2*zt24;
    const float D_x1_6_3 = D_c0_6_3*zt16 + 0.5F*D_x0_6_3 - D_d0_3*zt24;
    const float D_x1_6_4 = D_c0_6_4*zt16 + 0.5F*D_x0_6_4 - D_d0_4*zt24;
    const float D_x1_6_5 = D_c0_6_5*zt16 + 0.5F*D_x0_6_5 - D_d0_5*zt24;
    const float D_x1_6_6 = D_c0_6_6*zt16 + 0.5F*D_x0_6_6 - D_d0_6*zt24;
    const float D_x1_6_7 = D_c0_6_7*zt16 + 0.5F*D_x0_6_7 - D_d0_7*zt24;
    const float D_x1_6_8 = D_c0_6_8*zt16 + 0.5F*D_x0_6_8 - D_d0_8*zt24;
    const float D_x1_7_0 = D_c0_7_0*zt16 + 0.5F*D_x0_7_0 - D_d0_0*zt25;
    const float D_x1_7_1 = D_c0_7_1*zt16 + 0.5F*D_x0_7_1 - D_d0_1*zt25;
    const float D_x1_7_2 = D_c0_7_2*zt16 + 0.5F*D_x0_7_2 - D_d0_2*zt25;
    const float D_x1_7_3 = D_c0_7_3*zt16 + 0.5F*D_x0_7_3 - D_d0_3*zt25;
    const float D_x1_7_4 = D_c0_7_4*zt16 + 0.5F*D_x0_7_4 - D_d0_4*zt25;
    const float D_x1_7_5 = D_c0_7_5*zt16 + 0.5F*D_x0_7_5 - D_d0_5*zt25;
    const float D_x1_7_6 = D_c0_7_6*zt16 + 0.5F*D_x0_7_6 - D_d0_6*zt25;
    const float D_x1_7_7 = D_c0_7_7*zt16 + 0.5F*D_x0_7_7 - D_d0_7*zt25;
    const float D_x1_7_8 = D_c0_7_8*zt16 + 0.5F*D_x0_7_8 - D_d0_8*zt25;
    const float D_x1_8_0 = D_c0_8_0*zt16 + 0.5F*D_x0_8_0 - D_d0_0*zt26;
    const float D_x1_8_1 = D_c0_8_1*zt16 + 0.5F*D_x0_8_1 - D_d0_1*zt26;
    const float D_x1_8_2 = D_c0_8_2*zt16 + 0.5F*D_x0_8_2 - D_d0_2*zt26;
    const float D_x1_8_3 = D_c0_8_3*zt16 + 0.5F*D_x0_8_3 - D_d0_3*zt26;
    const float D_x1_8_4 = D_c0_8_4*zt16 + 0.5F*D_x0_8_4 - D_d0_4*zt26;
    const float D_x1_8_5 = D_c0_8_5*zt16 + 0.5F*D_x0_8_5 - D_d0_5*zt26;
    const float D_x1_8_6 = D_c0_8_6*zt16 + 0.5F*D_x0_8_6 - D_d0_6*zt26;
    const float D_x1_8_7 = D_c0_8_7*zt16 + 0.5F*D_x0_8_7 - D_d0_7*zt26;
    const float D_x1_8_8 = D_c0_8_8*zt16 + 0.5F*D_x0_8_8 - D_d0_8*zt26;
    const float c1_0 = x1_4*x1_8 - x1_5*x1_7;
    const float c1_1 = x1_5*x1_6 - x1_3*x1_8;
    const float c1_2 = x1_3*x1_7 - x1_4*x1_6;
    const float c1_3 = x1_2*x1_7 - x1_1*x1_8;
    const float c1_4 = x1_0*x1_8 - x1_2*x1_6;
    const float c1_5 = x1_1*x1_6 - x1_0*x1_7;
    const float c1_6 = x1_1*x1_5 - x1_2*x1_4;
    const float c1_7 = x1_2*x1_3 - x1_0*x1_5;
    const float c1_8 = x1_0*x1_4 - x1_1*x1_3;
    const float D_c1_0_0 = D_x1_4_0*x1_8 + D_x1_8_0*x1_4 - D_x1_5_0*x1_7 - D_x1_7_0*x1_5;
    const float D_c1_0_1 = D_x1_4_1*x1_8 + D_x1_8_1*x1_4 - D_x1_5_1*x1_7 - D_x1_7_1*x1_5;
    const float D_c1_0_2 = D_x1_4_2*x1_8 + D_x1_8_2*x1_4 - D_x1_5_2*x1_7 - D_x1_7_2*x1_5;
    const float D_c1_0_3 = D_x1_4_3*x1_8 + D_x1_8_3*x1_4 - D_x1_5_3*x1_7 - D_x1_7_3*x1_5;
    const float D_c1_0_4 = D_x1_4_4*x1_8 + D_x1_8_4*x1_4 - D_x1_5_4*x1_7 - D_x1_7_4*x1_5;
    const float D_c1_0_5 = D_x1_4_5*x1_8 + D_x1_8_5*x1_4 - D_x1_5_5*x1_7 - D_x1_7_5*x1_5;
    const float D_c1_0_6 = D_x1_4_6*x1_8 + D_x1_8_6*x1_4 - D_x1_5_6*x1_7 - D_x1_7_6*x1_5;
    const float D_c1_0_7 = D_x1_4_7*x1_8 + D_x1_8_7*x1_4 - D_x1_5_7*x1_7 - D_x1_7_7*x1_5;
    const float D_c1_0_8 = D_x1_4_8*x1_8 + D_x1_8_8*x1_4 - D_x1_5_8*x1_7 - D_x1_7_8*x1_5;
    const float D_c1_1_0 = D_x1_5_0*x1_6 + D_x1_6_0*x1_5 - D_x1_3_0*x1_8 - D_x1_8_0*x1_3;
    const float D_c1_1_1 = D_x1_5_1*x1_6 + D_x1_6_1*x1_5 - D_x1_3_1*x1_8 - D_x1_8_1*x1_3;
    const float D_c1_1_2 = D_x1_5_2*x1_6 + D_x1_6_2*x1_5 - D_x1_3_2*x1_8 - D_x1_8_2*x1_3;
    const float D_c1_1_3 = D_x1_5_3*x1_6 + D_x1_6_3*x1_5 - D_x1_3_3*x1_8 - D_x1_8_3*x1_3;
    const float D_c1_1_4 = D_x1_5_4*x1_6 + D_x1_6_4*x1_5 - D_x1_3_4*x1_8 - D_x1_8_4*x1_3;
    const float D_c1_1_5 = D_x1_5_5*x1_6 + D_x1_6_5*x1_5 - D_x1_3_5*x1_8 - D_x1_8_5*x1_3;
    const float D_c1_1_6 = D_x1_5_6*x1_6 + D_x1_6_6*x1_5 - D_x1_3_6*x1_8 - D_x1_8_6*x1_3;
    const float D_c1_1_7 = D_x1_5_7*x1_6 + D_x1_6_7*x1_5 - D_x1_3_7*x1_8 - D_x1_8_7*x1_3;
    const float D_c1_1_8 = D_x1_5_8*x1_6 + D_x1_6_8*x1_5 - D_x1_3_8*x1_8 - D_x1_8_8*x1_3;
    const float D_c1_2_0 = D_x1_3_0*x1_7 + D_x1_7_0*x1_3 - D_x1_4_0*x1_6 - D_x1_6_0*x1_4;
    const float D_c1_2_1 = D_x1_3_1*x1_7 + D_x1_7_1*x1_3 - D_x1_4_1*x1_6 - D_x1_6_1*x1_4;
    const float D_c1_2_2 = D_x1_3_2*x1_7 + D_x1_7_2*x1_3 - D_x1_4_2*x1_6 - D_x1_6_2*x1_4;
    const float D_c1_2_3 = D_x1_3_3*x1_7 + D_x1_7_3*x1_3 - D_x1_4_3*x1_6 - D_x1_6_3*x1_4;
    const float D_c1_2_4 = D_x1_3_4*x1_7 + D_x1_7_4*x1_3 - D_x1_4_4*x1_6 - D_x1_6_4*x1_4;
    const float D_c1_2_5 = D_x1_3_5*x1_7 + D_x1_7_5*x1_3 - D_x1_4_5*x1_6 - D_x1_6_5*x1_4;
    const float D_c1_2_6 = D_x1_3_6*x1_7 + D_x1_7_6*x1_3 - D_x1_4_6*x1_6 - D_x1_6_6*x1_4;
    const float D_c1_2_7 = D_x1_3_7*x1_7 + D_x1_7_7*x1_3 - D_x1_4_7*x1_6 - D_x1_6_7*x1_4;
    const float D_c1_2_8 = D_x1_3_8*x1_7 + D_x1_7_8*x1_3 - D_x1_4_8*x1_6 - D_x1_6_8*x1_4;
    const float D_c1_3_0 = D_x1_2_0*x1_7 + D_x1_7_0*x1_2 - D_x1_1_0*x1_8 - D_x1_8_0*x1_1;
    const float D_c1_3_1 = D_x1_2_1*x1_7 + D_x1_7_1*x1_2 - D_x1_1_1*x1_8 - D_x1_8_1*x1_1;
    const float D_c1_3_2 = D_x1_2_2*x1_7 + D_x1_7_2*x1_2 - D_x1_1_2*x1_8 - D_x1_8_2*x1_1;
    const float D_c1_3_3 = D_x1_2_3*x1_7 + D_x1_7_3*x1_2 - D_x1_1_3*x1_8 - D_x1_8_3*x1_1;
    const float D_c1_3_4 = D_x1_2_4*x1_7 + D_x1_7_4*x1_2 - D_x1_1_4*x1_8 - D_x1_8_4*x1_1;
    const float D_c1_3_5 = D_x1_2_5*x1_7 + D_x1_7_5*x1_2 - D_x1_1_5*x1_8 - D_x1_8_5*x1_1;
    const float D_c1_3_6 = D_x1_2_6*x1_7 + D_x1_7_6*x1_2 - D_x1_1_6*x1_8 - D_x1_8_6*x1_1;
    const float D_c1_3_7 = D_x1_2_7*x1_7 + D_x1_7_7*x1_2 - D_x1_1_7*x1_8 - D_x1_8_7*x1_1;
    const float D_c1_3_8 = D_x1_2_8*x1_7 + D_x1_7_8*x1_2 - D_x1_1_8*x1_8 - D_x1_8_8*x1_1;
    const float D_c1_4_0 = D_x1_0_0*x1_8 + D_x1_8_0*x1_0 - D_x1_2_0*x1_6 - D_x1_6_0*x1_2;
    const float D_c1_4_1 = D_x1_0_1*x1_8 + D_x1_8_1*x1_0 - D_x1_2_1*x1_6 - D_x1_6_1*x1_2;
    const float D_c1_4_2 = D_x1_0_2*x1_8 + D_x1_8_2*x1_0 - D_x1_2_2*x1_6 - D_x1_6_2*x1_2;
    const float D_c1_4_3 = D_x1_0_3*x1_8 + D_x1_8_3*x1_0 - D_x1_2_3*x1_6 - D_x1_6_3*x1_2;
    const float D_c1_4_4 = D_x1_0_4*x1_8 + D_x1_8_4*x1_0 - D_x1_2_4*x1_6 - D_x1_6_4*x1_2;
    const float D_c1_4_5 = D_x1_0_5*x1_8 + D_x1_8_5*x1_0 - D_x1_2_5*x1_6 - D_x1_6_5*x1_2;
    const float D_c1_4_6 = D_x1_0_6*x1_8 + D_x1_8_6*x1_0 - D_x1_2_6*x1_6 - D_x1_6_6*x1_2;
    const float D_c1_4_7 = D_x1_0_7*x1_8 + D_x1_8_7*x1_0 - D_x1_2_7*x1_6 - D_x1_6_7*x1_2;
    const float D_c1_4_8 = D_x1_0_8*x1_8 + D_x1_8_8*x1_0 - D_x1_2_8*x1_6 - D_x1_6_8*x1_2;
    const float D_c1_5_0 = D_x1_1_0*x1_6 + D_x1_6_0*x1_1 - D_x1_0_0*x1_7 - D_x1_7_0*x1_0;
    const float D_c1_5_1 = D_x1_1_1*x1_6 + D_x1_6_1*x1_1 - D_x1_0_1*x1_7 - D_x1_7_1*x1_0;
    const float D_c1_5_2 = D_x1_1_2*x1_6 + D_x1_6_2*x1_1 - D_x1_0_2*x1_7 - D_x1_7_2*x1_0;
    const float D_c1_5_3 = D_x1_1_3*x1_6 + D_x1_6_3*x1_1 - D_x1_0_3*x1_7 - D_x1_7_3*x1_0;
    const float D_c1_5_4 = D_x1_1_4*x1_6 + D_x1_6_4*x1_1 - D_x1_0_4*x1_7 - D_x1_7_4*x1_0;
    const float D_c1_5_5 = D_x1_1_5*x1_6 + D_x1_6_5*x1_1 - D_x1_0_5*x1_7 - D_x1_7_5*x1_0;
    const float D_c1_5_6 = D_x1_1_6*x1_6 + D_x1_6_6*x1_1 - D_x1_0_6*x1_7 - D_x1_7_6*x1_0;
    const float D_c1_5_7 = D_x1_1_7*x1_6 + D_x1_6_7*x1_1 - D_x1_0_7*x1_7 - D_x1_7_7*x1_0;
    const float D_c1_5_8 = D_x1_1_8*x1_6 + D_x1_6_8*x1_1 - D_x1_0_8*x1_7 - D_x1_7_8*x1_0;
    const float D_c1_6_0 = D_x1_1_0*x1_5 + D_x1_5_0*x1_1 - D_x1_2_0*x1_4 - D_x1_4_0*x1_2;
    const float D_c1_6_1 = D_x1_1_1*x1_5 + D_x1_5_1*x1_1 - D_x1_2_1*x1_4 - D_x1_4_1*x1_2;
    const float D_c1_6_2 = D_x1_1_2*x1_5 + D_x1_5_2*x1_1 - D_x1_2_2*x1_4 - D_x1_4_2*x1_2;
    const float D_c1_6_3 = D_x1_1_3*x1_5 + D_x1_5_3*x1_1 - D_x1_2_3*x1_4 - D_x1_4_3*x1_2;
    const float D_c1_6_4 = D_x1_1_4*x1_5 + D_x1_5_4*x1_1 - D_x1_2_4*x1_4 - D_x1_4_4*x1_2;
    const float D_c1_6_5 = D_x1_1_5*x1_5 + D_x1_5_5*x1_1 - D_x1_2_5*x1_4 - D_x1_4_5*x1_2;
    const float D_c1_6_6 = D_x1_1_6*x1_5 + D_x1_5_6*x1_1 - D_x1_2_6*x1_4 - D_x1_4_6*x1_2;
    const float D_c1_6_7 = D_x1_1_7*x1_5 + D_x1_5_7*x1_1 - D_x1_2_7*x1_4 - D_x1_4_7*x1_2;
    const float D_c1_6_8 = D_x1_1_8*x1_5 + D_x1_5_8*x1_1 - D_x1_2_8*x1_4 - D_x1_4_8*x1_2;
    const float D_c1_7_0 = D_x1_2_0*x1_3 + D_x1_3_0*x1_2 - D_x1_0_0*x1_5 - D_x1_5_0*x1_0;
    const float D_c1_7_1 = D_x1_2_1*x1_3 + D_x1_3_1*x1_2 - D_x1_0_1*x1_5 - D_x1_5_1*x1_0;
    const float D_c1_7_2 = D_x1_2_2*x1_3 + D_x1_3_2*x1_2 - D_x1_0_2*x1_5 - D_x1_5_2*x1_0;
    const float D_c1_7_3 = D_x1_2_3*x1_3 + D_x1_3_3*x1_2 - D_x1_0_3*x1_5 - D_x1_5_3*x1_0;
    const float D_c1_7_4 = D_x1_2_4*x1_3 + D_x1_3_4*x1_2 - D_x1_0_4*x1_5 - D_x1_5_4*x1_0;
    const float D_c1_7_5 = D_x1_2_5*x1_3 + D_x1_3_5*x1_2 - D_x1_0_5*x1_5 - D_x1_5_5*x1_0;
    const float D_c1_7_6 = D_x1_2_6*x1_3 + D_x1_3_6*x1_2 - D_x1_0_6*x1_5 - D_x1_5_6*x1_0;
    const float D_c1_7_7 = D_x1_2_7*x1_3 + D_x1_3_7*x1_2 - D_x1_0_7*x1_5 - D_x1_5_7*x1_0;
    const float D_c1_7_8 = D_x1_2_8*x1_3 + D_x1_3_8*x1_2 - D_x1_0_8*x1_5 - D_x1_5_8*x1_0;
    const float D_c1_8_0 = D_x1_0_0*x1_4 + D_x1_4_0*x1_0 - D_x1_1_0*x1_3 - D_x1_3_0*x1_1;
    const float D_c1_8_1 = D_x1_0_1*x1_4 + D_x1_4_1*x1_0 - D_x1_1_1*x1_3 - D_x1_3_1*x1_1;
    const float D_c1_8_2 = D_x1_0_2*x1_4 + D_x1_4_2*x1_0 - D_x1_1_2*x1_3 - D_x1_3_2*x1_1;
    const float D_c1_8_3 = D_x1_0_3*x1_4 + D_x1_4_3*x1_0 - D_x1_1_3*x1_3 - D_x1_3_3*x1_1;
    const float D_c1_8_4 = D_x1_0_4*x1_4 + D_x1_4_4*x1_0 - D_x1_1_4*x1_3 - D_x1_3_4*x1_1;
    const float D_c1_8_5 = D_x1_0_5*x1_4 + D_x1_4_5*x1_0 - D_x1_1_5*x1_3 - D_x1_3_5*x1_1;
    const float D_c1_8_6 = D_x1_0_6*x1_4 + D_x1_4_6*x1_0 - D_x1_1_6*x1_3 - D_x1_3_6*x1_1;
    const float D_c1_8_7 = D_x1_0_7*x1_4 + D_x1_4_7*x1_0 - D_x1_1_7*x1_3 - D_x1_3_7*x1_1;
    const float D_c1_8_8 = D_x1_0_8*x1_4 + D_x1_4_8*x1_0 - D_x1_1_8*x1_3 - D_x1_3_8*x1_1;
    const float d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2;
    const float zt27 = 0.5F/d1;
    const float zt28 = 0.5F/(d1*d1);
    const float zt29 = c1_0*zt28;
    const float zt30 = c1_1*zt28;
    const float zt31 = c1_2*zt28;
    const float zt32 = c1_3*zt28;
    const float zt33 = c1_4*zt28;
    const float zt34 = c1_5*zt28;
    const float zt35 = c1_6*zt28;
    const float zt36 = c1_7*zt28;
    const float zt37 = c1_8*zt28;
    const float D_d1_0 = D_c1_0_0*x1_0 + D_c1_1_0*x1_1 + D_c1_2_0*x1_2 + D_x1_0_0*c1_0 + D_x1_1_0*c1_1 + D_x1_2_0*c1_2;
    const float D_d1_1 = D_c1_0_1*x1_0 + D_c1_1_1*x1_1 + D_c1_2_1*x1_2 + D_x1_0_1*c1_0 + D_x1_1_1*c1_1 + D_x1_2_1*c1_2;
    const float D_d1_2 = D_c1_0_2*x1_0 + D_c1_1_2*x1_1 + D_c1_2_2*x1_2 + D_x1_0_2*c1_0 + D_x1_1_2*c1_1 + D_x1_2_2*c1_2;
    const float D_d1_3 = D_c1_0_3*x1_0 + D_c1_1_3*x1_1 + D_c1_2_3*x1_2 + D_x1_0_3*c1_0 + D_x1_1_3*c1_1 + D_x1_2_3*c1_2;
    const float D_d1_4 = D_c1_0_4*x1_0 + D_c1_1_4*x1_1 + D_c1_2_4*x1_2 + D_x1_0_4*c1_0 + D_x1_1_4*c1_1 + D_x1_2_4*c1_2;
    const float D_d1_5 = D_c1_0_5*x1_0 + D_c1_1_5*x1_1 + D_c1_2_5*x1_2 + D_x1_0_5*c1_0 + D_x1_1_5*c1_1 + D_x1_2_5*c1_2;
    const float D_d1_6 = D_c1_0_6*x1_0 + D_c1_1_6*x1_1 + D_c1_2_6*x1_2 + D_x1_0_6*c1_0 + D_x1_1_6*c1_1 + D_x1_2_6*c1_2;
    const float D_d1_7 = D_c1_0_7*x1_0 + D_c1_1_7*x1_1 + D_c1_2_7*x1_2 + D_x1_0_7*c1_0 + D_x1_1_7*c1_1 + D_x1_2_7*c1_2;
    const float D_d1_8 = D_c1_0_8*x1_0 + D_c1_1_8*x1_1 + D_c1_2_8*x1_2 + D_x1_0_8*c1_0 + D_x1_1_8*c1_1 + D_x1_2_8*c1_2;
    const float x2_0 = c1_0*zt27 + 0.5F*x1_0;
    const float x2_1 = c1_1*zt27 + 0.5F*x1_1;
    const float x2_2 = c1_2*zt27 + 0.5F*x1_2;
    const float x2_3 = c1_3*zt27 + 0.5F*x1_3;
    const float x2_4 = c1_4*zt27 + 0.5F*x1_4;
    const float x2_5 = c1_5*zt27 + 0.5F*x1_5;
    const float x2_6 = c1_6*zt27 + 0.5F*x1_6;
    const float x2_7 = c1_7*zt27 + 0.5F*x1_7;
    const float x2_8 = c1_8*zt27 + 0.5F*x1_8;
    const float D_x2_0_0 = D_c1_0_0*zt27 + 0.5F*D_x1_0_0 - D_d1_0*zt29;
    const float D_x2_0_1 = D_c1_0_1*zt27 + 0.5F*D_x1_0_1 - D_d1_1*zt29;
    const float D_x2_0_2 = D_c1_0_2*zt27 + 0.5F*D_x1_0_2 - D_d1_2*zt29;
    const float D_x2_0_3 = D_c1_0_3*zt27 + 0.5F*D_x1_0_3 - D_d1_3*zt29;
    const float D_x2_0_4 = D_c1_0_4*zt27 + 0.5F*D_x1_0_4 - D_d1_4*zt29;
    const float D_x2_0_5 = D_c1_0_5*zt27 + 0.5F*D_x1_0_5 - D_d1_5*zt29;
    const float D_x2_0_6 = D_c1_0_6*zt27 + 0.5F*D_x1_0_6 - D_d1_6*zt29;
    const float D_x2_0_7 = D_c1_0_7*zt27 + 0.5F*D_x1_0_7 - D_d1_7*zt29;
    const float D_x2_0_8 = D_c1_0_8*zt27 + 0.5F*D_x1_0_8 - D_d1_8*zt29;
    const float D_x2_1_0 = D_c1_1_0*zt27 + 0.5F*D_x1_1_0 - D_d1_0*zt30;
    const float D_x2_1_1 = D_c1_1_1*zt27 + 0.5F*D_x1_1_1 - D_d1_1*zt30;
    const float D_x2_1_2 = D_c1_1_2*zt27 + 0.5F*D_x1_1_2 - D_d1_2*zt30;
    const float D_x2_1_3 = D_c1_1_3*zt27 + 0.5F*D_x1_1_3 - D_d1_3*zt30;
    const float D_x2_1_4 = D_c1_1_4*zt27 + 0.5F*D_x1_1_4 - D_d1_4*zt30;
    const float D_x2_1_5 = D_c1_1_5*zt27 + 0.5F*D_x1_1_5 - D_d1_5*zt30;
    const float D_x2_1_6 = D_c1_1_6*zt27 + 0.5F*D_x1_1_6 - D_d1_6*zt30;
    const float D_x2_1_7 = D_c1_1_7*zt27 + 0.5F*D_x1_1_7 - D_d1_7*zt30;
    const float D_x2_1_8 = D_c1_1_8*zt27 + 0.5F*D_x1_1_8 - D_d1_8*zt30;
    const float D_x2_2_0 = D_c1_2_0*zt27 + 0.5F*D_x1_2_0 - D_d1_0*zt31;
    const float D_x2_2_1 = D_c1_2_1*zt27 + 0.5F*D_x1_2_1 - D_d1_1*zt31;
    const float D_x2_2_2 = D_c1_2_2*zt27 + 0.5F*D_x1_2_2 - D_d1_2*zt31;
    const float D_x2_2_3 = D_c1_2_3*zt27 + 0.5F*D_x1_2_3 - D_d1_3*zt31;
    const float D_x2_2_4 = D_c1_2_4*zt27 + 0.5F*D_x1_2_4 - D_d1_4*zt31;
    const float D_x2_2_5 = D_c1_2_5*zt27 + 0.5F*D_x1_2_5 - D_d1_5*zt31;
    const float D_x2_2_6 = D_c1_2_6*zt27 + 0.5F*D_x1_2_6 - D_d1_6*zt31;
    const float D_x2_2_7 = D_c1_2_7*zt27 + 0.5F*D_x1_2_7 - D_d1_7*zt31;
    const float D_x2_2_8 = D_c1_2_8*zt27 + 0.5F*D_x1_2_8 - D_d1_8*zt31;
    const float D_x2_3_0 = D_c1_3_0*zt27 + 0.5F*D_x1_3_0 - D_d1_0*zt32;
    const float D_x2_3_1 = D_c1_3_1*zt27 + 0.5F*D_x1_3_1 - D_d1_1*zt32;
    const float D_x2_3_2 = D_c1_3_2*zt27 + 0.5F*D_x1_3_2 - D_d1_2*zt32;
    const float D_x2_3_3 = D_c1_3_3*zt27 + 0.5F*D_x1_3_3 - D_d1_3*zt32;
    const float D_x2_3_4 = D_c1_3_4*zt27 + 0.5F*D_x1_3_4 - D_d1_4*zt32;
    const float D_x2_3_5 = D_c1_3_5*zt27 + 0.5F*D_x1_3_5 - D_d1_5*zt32;
    const float D_x2_3_6 = D_c1_3_6*zt27 + 0.5F*D_x1_3_6 - D_d1_6*zt32;
    const float D_x2_3_7 = D_c1_3_7*zt27 + 0.5F*D_x1_3_7 - D_d1_7*zt32;
    const float D_x2_3_8 = D_c1_3_8*zt27 + 0.5F*D_x1_3_8 - D_d1_8*zt32;
    const float D_x2_4_0 = D_c1_4_0*zt27 + 0.5F*D_x1_4_0 - D_d1_0*zt33;
    const float D_x2_4_1 = D_c1_4_1*zt27 + 0.5F*D_x1_4_1 - D_d1_1*zt33;
    const float D_x2_4_2 = D_c1_4_2*zt27 + 0.5F*D_x1_4_2 - D_d1_2*zt33;
    const float D_x2_4_3 = D_c1_4_3*zt27 + 0.5F*D_x1_4_3 - D_d1_3*zt33;
    const float D_x2_4_4 = D_c1_4_4*zt27 + 0.5F*D_x1_4_4 - D_d1_4*zt33;
    const float D_x2_4_5 = D_c1_4_5*zt27 + 0.5F*D_x1_4_5 - D_d1_5*zt33;
    const float D_x2_4_6 = D_c1_4_6*zt27 + 0.5F*D_x1_4_6 - D_d1_6*zt33;
    const float D_x2_4_7 = D_c1_4_7*zt27 + 0.5F*D_x1_4_7 - D_d1_7*zt33;
    const float D_x2_4_8 = D_c1_4_8*zt27 + 0.5F*D_x1_4_8 - D_d1_8*zt33;
    const float D_x2_5_0 = D_c1_5_0*zt27 + 0.5F*D_x1_5_0 - D_d1_0*zt34;
    const float D_x2_5_1 = D_c1_5_1*zt27 + 0.5F*D_x1_5_1 - D_d1_1*zt34;
    const float D_x2_5_2 = D_c1_5_2*zt27 + 0.5F*D_x1_5_2 - D_d1_2*zt34;
    const float D_x2_5_3 = D_c1_5_3*zt27 + 0.5F*D_x1_5_3 - D_d1_3*zt34;
    const float D_x2_5_4 = D_c1_5_4*zt27 + 0.5F*D_x1_5_4 - D_d1_4*zt34;
    const float D_x2_5_5 = D_c1_5_5*zt27 + 0.5F*D_x1_5_5 - D_d1_5*zt34;
    const float D_x2_5_6 = D_c1_5_6*zt27 + 0.5F*D_x1_5_6 - D_d1_6*zt34;
    const float D_x2_5_7 = D_c1_5_7*zt27 + 0.5F*D_x1_5_7 - D_d1_7*zt34;
    const float D_x2_5_8 = D_c1_5_8*zt27 + 0.5F*D_x1_5_8 - D_d1_8*zt34;
    const float D_x2_6_0 = D_c1_6_0*zt27 + 0.5F*D_x1_6_0 - D_d1_0*zt35;
    const float D_x2_6_1 = D_c1_6_1*zt27 + 0.5F*D_x1_6_1 - D_d1_1*zt35;
    const float D_x2_6_2 = D_c1_6_2*zt27 + 0.5F*D_x1_6_2 - D_d1_2*zt35;
    const float D_x2_6_3 = D_c1_6_3*zt27 + 0.5F*D_x1_6_3 - D_d1_3*zt35;
    const float D_x2_6_4 = D_c1_6_4*zt27 + 0.5F*D_x1_6_4 - D_d1_4*zt35;
    const float D_x2_6_5 = D_c1_6_5*zt27 + 0.5F*D_x1_6_5 - D_d1_5*zt35;
    const float D_x2_6_6 = D_c1_6_6*zt27 + 0.5F*D_x1_6_6 - D_d1_6*zt35;
    const float D_x2_6_7 = D_c1_6_7*zt27 + 0.5F*D_x1_6_7 - D_d1_7*zt35;
    const float D_x2_6_8 = D_c1_6_8*zt27 + 0.5F*D_x1_6_8 - D_d1_8*zt35;
    const float D_x2_7_0 = D_c1_7_0*zt27 + 0.5F*D_x1_7_0 - D_d1_0*zt36;
    const float D_x2_7_1 = D_c1_7_1*zt27 + 0.5F*D_x1_7_1 - D_d1_1*zt36;
    const float D_x2_7_2 = D_c1_7_2*zt27 + 0.5F*D_x1_7_2 - D_d1_2*zt36;
    const float D_x2_7_3 = D_c1_7_3*zt27 + 0.5F*D_x1_7_3 - D_d1_3*zt36;
    const float D_x2_7_4 = D_c1_7_4*zt27 + 0.5F*D_x1_7_4 - D_d1_4*zt36;
    const float D_x2_7_5 = D_c1_7_5*zt27 + 0.5F*D_x1_7_5 - D_d1_5*zt36;
    const float D_x2_7_6 = D_c1_7_6*zt27 + 0.5F*D_x1_7_6 - D_d1_6*zt36;
    const float D_x2_7_7 = D_c1_7_7*zt27 + 0.5F*D_x1_7_7 - D_d1_7*zt36;
    const float D_x2_7_8 = D_c1_7_8*zt27 + 0.5F*D_x1_7_8 - D_d1_8*zt36;
    const float D_x2_8_0 = D_c1_8_0*zt27 + 0.5F*D_x1_8_0 - D_d1_0*zt37;
    const float D_x2_8_1 = D_c1_8_1*zt27 + 0.5F*D_x1_8_1 - D_d1_1*zt37;
    const float D_x2_8_2 = D_c1_8_2*zt27 + 0.5F*D_x1_8_2 - D_d1_2*zt37;
    const float D_x2_8_3 = D_c1_8_3*zt27 + 0.5F*D_x1_8_3 - D_d1_3*zt37;
    const float D_x2_8_4 = D_c1_8_4*zt27 + 0.5F*D_x1_8_4 - D_d1_4*zt37;
    const float D_x2_8_5 = D_c1_8_5*zt27 + 0.5F*D_x1_8_5 - D_d1_5*zt37;
    const float D_x2_8_6 = D_c1_8_6*zt27 + 0.5F*D_x1_8_6 - D_d1_6*zt37;
    const float D_x2_8_7 = D_c1_8_7*zt27 + 0.5F*D_x1_8_7 - D_d1_7*zt37;
    const float D_x2_8_8 = D_c1_8_8*zt27 + 0.5F*D_x1_8_8 - D_d1_8*zt37;
    const float c2_0 = x2_4*x2_8 - x2_5*x2_7;
    const float c2_1 = x2_5*x2_6 - x2_3*x2_8;
    const float c2_2 = x2_3*x2_7 - x2_4*x2_6;
    const float c2_3 = x2_2*x2_7 - x2_1*x2_8;
    const float c2_4 = x2_0*x2_8 - x2_2*x2_6;
    const float c2_5 = x2_1*x2_6 - x2_0*x2_7;
    const float c2_6 = x2_1*x2_5 - x2_2*x2_4;
    const float c2_7 = x2_2*x2_3 - x2_0*x2_5;
    const float c2_8 = x2_0*x2_4 - x2_1*x2_3;
    const float D_c2_0_0 = D_x2_4_0*x2_8 + D_x2_8_0*x2_4 - D_x2_5_0*x2_7 - D_x2_7_0*x2_5;
    const float D_c2_0_1 = D_x2_4_1*x2_8 + D_x2_8_1*x2_4 - D_x2_5_1*x2_7 - D_x2_7_1*x2_5;
    const float D_c2_0_2 = D_x2_4_2*x2_8 + D_x2_8_2*x2_4 - D_x2_5_2*x2_7 - D_x2_7_2*x2_5;
    const float D_c2_0_3 = D_x2_4_3*x2_8 + D_x2_8_3*x2_4 - D_x2_5_3*x2_7 - D_x2_7_3*x2_5;
    const float D_c2_0_4 = D_x2_4_4*x2_8 + D_x2_8_4*x2_4 - D_x2_5_4*x2_7 - D_x2_7_4*x2_5;
    const float D_c2_0_5 = D_x2_4_5*x2_8 + D_x2_8_5*x2_4 - D_x2_5_5*x2_7 - D_x2_7_5*x2_5;
    const float D_c2_0_6 = D_x2_4_6*x2_8 + D_x2_8_6*x2_4 - D_x2_5_6*x2_7 - D_x2_7_6*x2_5;
    const float D_c2_0_7 = D_x2_4_7*x2_8 + D_x2_8_7*x2_4 - D_x2_5_7*x2_7 - D_x2_7_7*x2_5;
    const float D_c2_0_8 = D_x2_4_8*x2_8 + D_x2_8_8*x2_4 - D_x2_5_8*x2_7 - D_x2_7_8*x2_5;
    const float D_c2_1_0 = D_x2_5_0*x2_6 + D_x2_6_0*x2_5 - D_x2_3_0*x2_8 - D_x2_8_0*x2_3;
    const float D_c2_1_1 = D_x2_5_1*x2_6 + D_x2_6_1*x2_5 - D_x2_3_1*x2_8 - D_x2_8_1*x2_3;
    const float D_c2_1_2 = D_x2_5_2*x2_6 + D_x2_6_2*x2_5 - D_x2_3_2*x2_8 - D_x2_8_2*x2_3;
    const float D_c2_1_3 = D_x2_5_3*x2_6 + D_x2_6_3*x2_5 - D_x2_3_3*x2_8 - D_x2_8_3*x2_3;
    const float D_c2_1_4 = D_x2_5_4*x2_6 + D_x2_6_4*x2_5 - D_x2_3_4*x2_8 - D_x2_8_4*x2_3;
    const float D_c2_1_5 = D_x2_5_5*x2_6 + D_x2_6_5*x2_5 - D_x2_3_5*x2_8 - D_x2_8_5*x2_3;
    const float D_c2_1_6 = D_x2_5_6*x2_6 + D_x2_6_6*x2_5 - D_x2_3_6*x2_8 - D_x2_8_6*x2_3;
    const float D_c2_1_7 = D_x2_5_7*x2_6 + D_x2_6_7*x2_5 - D_x2_3_7*x2_8 - D_x2_8_7*x2_3;
    const float D_c2_1_8 = D_x2_5_8*x2_6 + D_x2_6_8*x2_5 - D_x2_3_8*x2_8 - D_x2_8_8*x2_3;
    const float D_c2_2_0 = D_x2_3_0*x2_7 + D_x2_7_0*x2_3 - D_x2_4_0*x2_6 - D_x2_6_0*x2_4;
    const float D_c2_2_1 = D_x2_3_1*x2_7 + D_x2_7_1*x2_3 - D_x2_4_1*x2_6 - D_x2_6_1*x2_4;
    const float D_c2_2_2 = D_x2_3_2*x2_7 + D_x2_7_2*x2_3 - D_x2_4_2*x2_6 - D_x2_6_2*x2_4;
    const float D_c2_2_3 = D_x2_3_3*x2_7 + D_x2_7_3*x2_3 - D_x2_4_3*x2_6 - D_x2_6_3*x2_4;
    const float D_c2_2_4 = D_x2_3_4*x2_7 + D_x2_7_4*x2_3 - D_x2_4_4*x2_6 - D_x2_6_4*x2_4;
    const float D_c2_2_5 = D_x2_3_5*x2_7 + D_x2_7_5*x2_3 - D_x2_4_5*x2_6 - D_x2_6_5*x2_4;
    const float D_c2_2_6 = D_x2_3_6*x2_7 + D_x2_7_6*x2_3 - D_x2_4_6*x2_6 - D_x2_6_6*x2_4;
    const float D_c2_2_7 = D_x2_3_7*x2_7 + D_x2_7_7*x2_3 - D_x2_4_7*x2_6 - D_x2_6_7*x2_4;
    const float D_c2_2_8 = D_x2_3_8*x2_7 + D_x2_7_8*x2_3 - D_x2_4_8*x2_6 - D_x2_6_8*x2_4;
    const float D_c2_3_0 = D_x2_2_0*x2_7 + D_x2_7_0*x2_2 - D_x2_1_0*x2_8 - D_x2_8_0*x2_1;
    const float D_c2_3_1 = D_x2_2_1*x2_7 + D_x2_7_1*x2_2 - D_x2_1_1*x2_8 - D_x2_8_1*x2_1;
    const float D_c2_3_2 = D_x2_2_2*x2_7 + D_x2_7_2*x2_2 - D_x2_1_2*x2_8 - D_x2_8_2*x2_1;
    const float D_c2_3_3 = D_x2_2_3*x2_7 + D_x2_7_3*x2_2 - D_x2_1_3*x2_8 - D_x2_8_3*x2_1;
    const float D_c2_3_4 = D_x2_2_4*x2_7 + D_x2_7_4*x2_2 - D_x2_1_4*x2_8 - D_x2_8_4*x2_1;
    const float D_c2_3_5 = D_x2_2_5*x2_7 + D_x2_7_5*x2_2 - D_x2_1_5*x2_8 - D_x2_8_5*x2_1;
    const float D_c2_3_6 = D_x2_2_6*x2_7 + D_x2_7_6*x2_2 - D_x2_1_6*x2_8 - D_x2_8_6*x2_1;
    const float D_c2_3_7 = D_x2_2_7*x2_7 + D_x2_7_7*x2_2 - D_x2_1_7*x2_8 - D_x2_8_7*x2_1;
    const float D_c2_3_8 = D_x2_2_8*x2_7 + D_x2_7_8*x2_2 - D_x2_1_8*x2_8 - D_x2_8_8*x2_1;
    const float D_c2_4_0 = D_x2_0_0*x2_8 + D_x2_8_0*x2_0 - D_x2_2_0*x2_6 - D_x2_6_0*x2_2;
    const float D_c2_4_1 = D_x2_0_1*x2_8 + D_x2_8_1*x2_0 - D_x2_2_1*x2_6 - D_x2_6_1*x2_2;
    const float D_c2_4_2 = D_x2_0_2*x2_8 + D_x2_8_2*x2_0 - D_x2_2_2*x2_6 - D_x2_6_2*x2_2;
    const float D_c2_4_3 = D_x2_0_3*x2_8 + D_x2_8_3*x2_0 - D_x2_2_3*x2_6 - D_x2_6_3*x2_2;
    const float D_c2_4_4 = D_x2_0_4*x2_8 + D_x2_8_4*x2_0 - D_x2_2_4*x2_6 - D_x2_6_4*x2_2;
    const float D_c2_4_5 = D_x2_0_5*x2_8 + D_x2_8_5*x2_0 - D_x2_2_5*x2_6 - D_x2_6_5*x2_2;
    const float D_c2_4_6 = D_x2_0_6*x2_8 + D_x2_8_6*x2_0 - D_x2_2_6*x2_6 - D_x2_6_6*x2_2;
    const float D_c2_4_7 = D_x2_0_7*x2_8 + D_x2_8_7*x2_0 - D_x2_2_7*x2_6 - D_x2_6_7*x2_2;
    const float D_c2_4_8 = D_x2_0_8*x2_8 + D_x2_8_8*x2_0 - D_x2_2_8*x2_6 - D_x2_6_8*x2_2;
    const float D_c2_5_0 = D_x2_1_0*x2_6 + D_x2_6_0*x2_1 - D_x2_0_0*x2_7 - D_x2_7_0*x2_0;
    const float D_c2_5_1 = D_x2_1_1*x2_6 + D_x2_6_1*x2_1 - D_x2_0_1*x2_7 - D_x2_7_1*x2_0;
    const float D_c2_5_2 = D_x2_1_2*x2_6 + D_x2_6_2*x2_1 - D_x2_0_2*x2_7 - D_x2_7_2*x2_0;
    const float D_c2_5_3 = D_x2_1_3*x2_6 + D_x2_6_3*x2_1 - D_x2_0_3*x2_7 - D_x2_7_3*x2_0;
    const float D_c2_5_4 = D_x2_1_4*x2_6 + D_x2_6_4*x2_1 - D_x2_0_4*x2_7 - D_x2_7_4*x2_0;
    const float D_c2_5_5 = D_x2_1_5*x2_6 + D_x2_6_5*x2_1 - D_x2_0_5*x2_7 - D_x2_7_5*x2_0;
    const float D_c2_5_6 = D_x2_1_6*x2_6 + D_x2_6_6*x2_1 - D_x2_0_6*x2_7 - D_x2_7_6*x2_0;
    const float D_c2_5_7 = D_x2_1_7*x2_6 + D_x2_6_7*x2_1 - D_x2_0_7*x2_7 - D_x2_7_7*x2_0;
    const float D_c2_5_8 = D_x2_1_8*x2_6 + D_x2_6_8*x2_1 - D_x2_0_8*x2_7 - D_x2_7_8*x2_0;
    const float D_c2_6_0 = D_x2_1_0*x2_5 + D_x2_5_0*x2_1 - D_x2_2_0*x2_4 - D_x2_4_0*x2_2;
    const float D_c2_6_1 = D_x2_1_1*x2_5 + D_x2_5_1*x2_1 - D_x2_2_1*x2_4 - D_x2_4_1*x2_2;
    const float D_c2_6_2 = D_x2_1_2*x2_5 + D_x2_5_2*x2_1 - D_x2_2_2*x2_4 - D_x2_4_2*x2_2;
    const float D_c2_6_3 = D_x2_1_3*x2_5 + D_x2_5_3*x2_1 - D_x2_2_3*x2_4 - D_x2_4_3*x2_2;
    const float D_c2_6_4 = D_x2_1_4*x2_5 + D_x2_5_4*x2_1 - D_x2_2_4*x2_4 - D_x2_4_4*x2_2;
    const float D_c2_6_5 = D_x2_1_5*x2_5 + D_x2_5_5*x2_1 - D_x2_2_5*x2_4 - D_x2_4_5*x2_2;
    const float D_c2_6_6 = D_x2_1_6*x2_5 + D_x2_5_6*x2_1 - D_x2_2_6*x2_4 - D_x2_4_6*x2_2;
    const float D_c2_6_7 = D_x2_1_7*x2_5 + D_x2_5_7*x2_1 - D_x2_2_7*x2_4 - D_x2_4_7*x2_2;
    const float D_c2_6_8 = D_x2_1_8*x2_5 + D_x2_5_8*x2_1 - D_x2_2_8*x2_4 - D_x2_4_8*x2_2;
    const float D_c2_7_0 = D_x2_2_0*x2_3 + D_x2_3_0*x2_2 - D_x2_0_0*x2_5 - D_x2_5_0*x2_0;
    const float D_c2_7_1 = D_x2_2_1*x2_3 + D_x2_3_1*x2_2 - D_x2_0_1*x2_5 - D_x2_5_1*x2_0;
    const float D_c2_7_2 = D_x2_2_2*x2_3 + D_x2_3_2*x2_2 - D_x2_0_2*x2_5 - D_x2_5_2*x2_0;
    const float D_c2_7_3 = D_x2_2_3*x2_3 + D_x2_3_3*x2_2 - D_x2_0_3*x2_5 - D_x2_5_3*x2_0;
    const float D_c2_7_4 = D_x2_2_4*x2_3 + D_x2_3_4*x2_2 - D_x2_0_4*x2_5 - D_x2_5_4*x2_0;
    const float D_c2_7_5 = D_x2_2_5*x2_3 + D_x2_3_5*x2_2 - D_x2_0_5*x2_5 - D_x2_5_5*x2_0;
    const float D_c2_7_6 = D_x2_2_6*x2_3 + D_x2_3_6*x2_2 - D_x2_0_6*x2_5 - D_x2_5_6*x2_0;
    const float D_c2_7_7 = D_x2_2_7*x2_3 + D_x2_3_7*x2_2 - D_x2_0_7*x2_5 - D_x2_5_7*x2_0;
    const float D_c2_7_8 = D_x2_2_8*x2_3 + D_x2_3_8*x2_2 - D_x2_0_8*x2_5 - D_x2_5_8*x2_0;
    const float D_c2_8_0 = D_x2_0_0*x2_4 + D_x2_4_0*x2_0 - D_x2_1_0*x2_3 - D_x2_3_0*x2_1;
    const float D_c2_8_1 = D_x2_0_1*x2_4 + D_x2_4_1*x2_0 - D_x2_1_1*x2_3 - D_x2_3_1*x2_1;
    const float D_c2_8_2 = D_x2_0_2*x2_4 + D_x2_4_2*x2_0 - D_x2_1_2*x2_3 - D_x2_3_2*x2_1;
    const float D_c2_8_3 = D_x2_0_3*x2_4 + D_x2_4_3*x2_0 - D_x2_1_3*x2_3 - D_x2_3_3*x2_1;
    const float D_c2_8_4 = D_x2_0_4*x2_4 + D_x2_4_4*x2_0 - D_x2_1_4*x2_3 - D_x2_3_4*x2_1;
    const float D_c2_8_5 = D_x2_0_5*x2_4 + D_x2_4_5*x2_0 - D_x2_1_5*x2_3 - D_x2_3_5*x2_1;
    const float D_c2_8_6 = D_x2_0_6*x2_4 + D_x2_4_6*x2_0 - D_x2_1_6*x2_3 - D_x2_3_6*x2_1;
    const float D_c2_8_7 = D_x2_0_7*x2_4 + D_x2_4_7*x2_0 - D_x2_1_7*x2_3 - D_x2_3_7*x2_1;
    const float D_c2_8_8 = D_x2_0_8*x2_4 + D_x2_4_8*x2_0 - D_x2_1_8*x2_3 - D_x2_3_8*x2_1;
    const float d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2;
    const float zt38 = 0.5F/d2;
    const float zt39 = 0.5F/(d2*d2);
    const float zt40 = c2_0*zt39;
    const float zt41 = c2_1*zt39;
    const float zt42 = c2_2*zt39;
    const float zt43 = c2_3*zt39;
    const float zt44 = c2_4*zt39;
    const float zt45 = c2_5*zt39;
    const float zt46 = c2_6*zt39;
    const float zt47 = c2_7*zt39;
    const float zt48 = c2_8*zt39;
    const float D_d2_0 = D_c2_0_0*x2_0 + D_c2_1_0*x2_1 + D_c2_2_0*x2_2 + D_x2_0_0*c2_0 + D_x2_1_0*c2_1 + D_x2_2_0*c2_2;
    const float D_d2_1 = D_c2_0_1*x2_0 + D_c2_1_1*x2_1 + D_c2_2_1*x2_2 + D_x2_0_1*c2_0 + D_x2_1_1*c2_1 + D_x2_2_1*c2_2;
    const float D_d2_2 = D_c2_0_2*x2_0 + D_c2_1_2*x2_1 + D_c2_2_2*x2_2 + D_x2_0_2*c2_0 + D_x2_1_2*c2_1 + D_x2_2_2*c2_2;
    const float D_d2_3 = D_c2_0_3*x2_0 + D_c2_1_3*x2_1 + D_c2_2_3*x2_2 + D_x2_0_3*c2_0 + D_x2_1_3*c2_1 + D_x2_2_3*c2_2;
    const float D_d2_4 = D_c2_0_4*x2_0 + D_c2_1_4*x2_1 + D_c2_2_4*x2_2 + D_x2_0_4*c2_0 + D_x2_1_4*c2_1 + D_x2_2_4*c2_2;
    const float D_d2_5 = D_c2_0_5*x2_0 + D_c2_1_5*x2_1 + D_c2_2_5*x2_2 + D_x2_0_5*c2_0 + D_x2_1_5*c2_1 + D_x2_2_5*c2_2;
    const float D_d2_6 = D_c2_0_6*x2_0 + D_c2_1_6*x2_1 + D_c2_2_6*x2_2 + D_x2_0_6*c2_0 + D_x2_1_6*c2_1 + D_x2_2_6*c2_2;
    const float D_d2_7 = D_c2_0_7*x2_0 + D_c2_1_7*x2_1 + D_c2_2_7*x2_2 + D_x2_0_7*c2_0 + D_x2_1_7*c2_1 + D_x2_2_7*c2_2;
    const float D_d2_8 = D_c2_0_8*x2_0 + D_c2_1_8*x2_1 + D_c2_2_8*x2_2 + D_x2_0_8*c2_0 + D_x2_1_8*c2_1 + D_x2_2_8*c2_2;
    const float x3_0 = c2_0*zt38 + 0.5F*x2_0;
    const float x3_1 = c2_1*zt38 + 0.5F*x2_1;
    const float x3_2 = c2_2*zt38 + 0.5F*x2_2;
    const float x3_3 = c2_3*zt38 + 0.5F*x2_3;
    const float x3_4 = c2_4*zt38 + 0.5F*x2_4;
    const float x3_5 = c2_5*zt38 + 0.5F*x2_5;
    const float x3_6 = c2_6*zt38 + 0.5F*x2_6;
    const float x3_7 = c2_7*zt38 + 0.5F*x2_7;
    const float x3_8 = c2_8*zt38 + 0.5F*x2_8;
    const float D_x3_0_0 = D_c2_0_0*zt38 + 0.5F*D_x2_0_0 - D_d2_0*zt40;
    const float D_x3_0_1 = D_c2_0_1*zt38 + 0.5F*D_x2_0_1 - D_d2_1*zt40;
    const float D_x3_0_2 = D_c2_0_2*zt38 + 0.5F*D_x2_0_2 - D_d2_2*zt40;
    const float D_x3_0_3 = D_c2_0_3*zt38 + 0.5F*D_x2_0_3 - D_d2_3*zt40;
    const float D_x3_0_4 = D_c2_0_4*zt38 + 0.5F*D_x2_0_4 - D_d2_4*zt40;
    const float D_x3_0_5 = D_c2_0_5*zt38 + 0.5F*D_x2_0_5 - D_d2_5*zt40;
    const float D_x3_0_6 = D_c2_0_6*zt38 + 0.5F*D_x2_0_6 - D_d2_6*zt40;
    const float D_x3_0_7 = D_c2_0_7*zt38 + 0.5F*D_x2_0_7 - D_d2_7*zt40;
    const float D_x3_0_8 = D_c2_0_8*zt38 + 0.5F*D_x2_0_8 - D_d2_8*zt40;
    const float D_x3_1_0 = D_c2_1_0*zt38 + 0.5F*D_x2_1_0 - D_d2_0*zt41;
    const float D_x3_1_1 = D_c2_1_1*zt38 + 0.5F*D_x2_1_1 - D_d2_1*zt41;
    const float D_x3_1_2 = D_c2_1_2*zt38 + 0.5F*D_x2_1_2 - D_d2_2*zt41;
    const float D_x3_1_3 = D_c2_1_3*zt38 + 0.5F*D_x2_1_3 - D_d2_3*zt41;
    const float D_x3_1_4 = D_c2_1_4*zt38 + 0.5F*D_x2_1_4 - D_d2_4*zt41;
    const float D_x3_1_5 = D_c2_1_5*zt38 + 0.5F*D_x2_1_5 - D_d2_5*zt41;
    const float D_x3_1_6 = D_c2_1_6*zt38 + 0.5F*D_x2_1_6 - D_d2_6*zt41;
    const float D_x3_1_7 = D_c2_1_7*zt38 + 0.5F*D_x2_1_7 - D_d2_7*zt41;
    const float D_x3_1_8 = D_c2_1_8*zt38 + 0.5F*D_x2_1_8 - D_d2_8*zt41;
    const float D_x3_2_0 = D_c2_2_0*zt38 + 0.5F*D_x2_2_0 - D_d2_0*zt42;
    const float D_x3_2_1 = D_c2_2_1*zt38 + 0.5F*D_x2_2_1 - D_d2_1*zt42;
    const float D_x3_2_2 = D_c2_2_2*zt38 + 0.5F*D_x2_2_2 - D_d2_2*zt42;
    const float D_x3_2_3 = D_c2_2_3*zt38 + 0.5F*D_x2_2_3 - D_d2_3*zt42;
    const float D_x3_2_4 = D_c2_2_4*zt38 + 0.5F*D_x2_2_4 - D_d2_4*zt42;
    const float D_x3_2_5 = D_c2_2_5*zt38 + 0.5F*D_x2_2_5 - D_d2_5*zt42;
    const float D_x3_2_6 = D_c2_2_6*zt38 + 0.5F*D_x2_2_6 - D_d2_6*zt42;
    const float D_x3_2_7 = D_c2_2_7*zt38 + 0.5F*D_x2_2_7 - D_d2_7*zt42;
    const float D_x3_2_8 = D_c2_2_8*zt38 + 0.5F*D_x2_2_8 - D_d2_8*zt42;
    const float D_x3_3_0 = D_c2_3_0*zt38 + 0.5F*D_x2_3_0 - D_d2_0*zt43;
    const float D_x3_3_1 = D_c2_3_1*zt38 + 0.5F*D_x2_3_1 - D_d2_1*zt43;
    const float D_x3_3_2 = D_c2_3_2*zt38 + 0.5F*D_x2_3_2 - D_d2_2*zt43;
    const float D_x3_3_3 = D_c2_3_3*zt38 + 0.5F*D_x2_3_3 - D_d2_3*zt43;
    const float D_x3_3_4 = D_c2_3_4*zt38 + 0.5F*D_x2_3_4 - D_d2_4*zt43;
    const float D_x3_3_5 = D_c2_3_5*zt38 + 0.5F*D_x2_3_5 - D_d2_5*zt43;
    const float D_x3_3_6 = D_c2_3_6*zt38 + 0.5F*D_x2_3_6 - D_d2_6*zt43;
    const float D_x3_3_7 = D_c2_3_7*zt38 + 0.5F*D_x2_3_7 - D_d2_7*zt43;
    const float D_x3_3_8 = D_c2_3_8*zt38 + 0.5F*D_x2_3_8 - D_d2_8*zt43;
    const float D_x3_4_0 = D_c2_4_0*zt38 + 0.5F*D_x2_4_0 - D_d2_0*zt44;
    const float D_x3_4_1 = D_c2_4_1*zt38 + 0.5F*D_x2_4_1 - D_d2_1*zt44;
    const float D_x3_4_2 = D_c2_4_2*zt38 + 0.5F*D_x2_4_2 - D_d2_2*zt44;
    const float D_x3_4_3 = D_c2_4_3*zt38 + 0.5F*D_x2_4_3 - D_d2_3*zt44;
    const float D_x3_4_4 = D_c2_4_4*zt38 + 0.5F*D_x2_4_4 - D_d2_4*zt44;
    const float D_x3_4_5 = D_c2_4_5*zt38 + 0.5F*D_x2_4_5 - D_d2_5*zt44;
    const float D_x3_4_6 = D_c2_4_6*zt38 + 0.5F*D_x2_4_6 - D_d2_6*zt44;
    const float D_x3_4_7 = D_c2_4_7*zt38 + 0.5F*D_x2_4_7 - D_d2_7*zt44;
    const float D_x3_4_8 = D_c2_4_8*zt38 + 0.5F*D_x2_4_8 - D_d2_8*zt44;
    const float D_x3_5_0 = D_c2_5_0*zt38 + 0.5F*D_x2_5_0 - D_d2_0*zt45;
    const float D_x3_5_1 = D_c2_5_1*zt38 + 0.5F*D_x2_5_1 - D_d2_1*zt45;
    const float D_x3_5_2 = D_c2_5_2*zt38 + 0.5F*D_x2_5_2 - D_d2_2*zt45;
    const float D_x3_5_3 = D_c2_5_3*zt38 + 0.5F*D_x2_5_3 - D_d2_3*zt45;
    const float D_x3_5_4 = D_c2_5_4*zt38 + 0.5F*D_x2_5_4 - D_d2_4*zt45;
    const float D_x3_5_5 = D_c2_5_5*zt38 + 0.5F*D_x2_5_5 - D_d2_5*zt45;
    const float D_x3_5_6 = D_c2_5_6*zt38 + 0.5F*D_x2_5_6 - D_d2_6*zt45;
    const float D_x3_5_7 = D_c2_5_7*zt38 + 0.5F*D_x2_5_7 - D_d2_7*zt45;
    const float D_x3_5_8 = D_c2_5_8*zt38 + 0.5F*D_x2_5_8 - D_d2_8*zt45;
    const float D_x3_6_0 = D_c2_6_0*zt38 + 0.5F*D_x2_6_0 - D_d2_0*zt46;
    const float D_x3_6_1 = D_c2_6_1*zt38 + 0.5F*D_x2_6_1 - D_d2_1*zt46;
    const float D_x3_6_2 = D_c2_6_2*zt38 + 0.5F*D_x2_6_2 - D_d2_2*zt46;
    const float D_x3_6_3 = D_c2_6_3*zt38 + 0.5F*D_x2_6_3 - D_d2_3*zt46;
    const float D_x3_6_4 = D_c2_6_4*zt38 + 0.5F*D_x2_6_4 - D_d2_4*zt46;
    const float D_x3_6_5 = D_c2_6_5*zt38 + 0.5F*D_x2_6_5 - D_d2_5*zt46;
    const float D_x3_6_6 = D_c2_6_6*zt38 + 0.5F*D_x2_6_6 - D_d2_6*zt46;
    const float D_x3_6_7 = D_c2_6_7*zt38 + 0.5F*D_x2_6_7 - D_d2_7*zt46;
    const float D_x3_6_8 = D_c2_6_8*zt38 + 0.5F*D_x2_6_8 - D_d2_8*zt46;
    const float D_x3_7_0 = D_c2_7_0*zt38 + 0.5F*D_x2_7_0 - D_d2_0*zt47;
    const float D_x3_7_1 = D_c2_7_1*zt38 + 0.5F*D_x2_7_1 - D_d2_1*zt47;
    const float D_x3_7_2 = D_c2_7_2*zt38 + 0.5F*D_x2_7_2 - D_d2_2*zt47;
    const float D_x3_7_3 = D_c2_7_3*zt38 + 0.5F*D_x2_7_3 - D_d2_3*zt47;
    const float D_x3_7_4 = D_c2_7_4*zt38 + 0.5F*D_x2_7_4 - D_d2_4*zt47;
    const float D_x3_7_5 = D_c2_7_5*zt38 + 0.5F*D_x2_7_5 - D_d2_5*zt47;
    const float D_x3_7_6 = D_c2_7_6*zt38 + 0.5F*D_x2_7_6 - D_d2_6*zt47;
    const float D_x3_7_7 = D_c2_7_7*zt38 + 0.5F*D_x2_7_7 - D_d2_7*zt47;
    const float D_x3_7_8 = D_c2_7_8*zt38 + 0.5F*D_x2_7_8 - D_d2_8*zt47;
    const float D_x3_8_0 = D_c2_8_0*zt38 + 0.5F*D_x2_8_0 - D_d2_0*zt48;
    const float D_x3_8_1 = D_c2_8_1*zt38 + 0.5F*D_x2_8_1 - D_d2_1*zt48;
    const float D_x3_8_2 = D_c2_8_2*zt38 + 0.5F*D_x2_8_2 - D_d2_2*zt48;
    const float D_x3_8_3 = D_c2_8_3*zt38 + 0.5F*D_x2_8_3 - D_d2_3*zt48;
    const float D_x3_8_4 = D_c2_8_4*zt38 + 0.5F*D_x2_8_4 - D_d2_4*zt48;
    const float D_x3_8_5 = D_c2_8_5*zt38 + 0.5F*D_x2_8_5 - D_d2_5*zt48;
    const float D_x3_8_6 = D_c2_8_6*zt38 + 0.5F*D_x2_8_6 - D_d2_6*zt48;
    const float D_x3_8_7 = D_c2_8_7*zt38 + 0.5F*D_x2_8_7 - D_d2_7*zt48;
    const float D_x3_8_8 = D_c2_8_8*zt38 + 0.5F*D_x2_8_8 - D_d2_8*zt48;
    const float c3_0 = x3_4*x3_8 - x3_5*x3_7;
    const float c3_1 = x3_5*x3_6 - x3_3*x3_8;
    const float c3_2 = x3_3*x3_7 - x3_4*x3_6;
    const float c3_3 = x3_2*x3_7 - x3_1*x3_8;
    const float c3_4 = x3_0*x3_8 - x3_2*x3_6;
    const float c3_5 = x3_1*x3_6 - x3_0*x3_7;
    const float c3_6 = x3_1*x3_5 - x3_2*x3_4;
    const float c3_7 = x3_2*x3_3 - x3_0*x3_5;
    const float c3_8 = x3_0*x3_4 - x3_1*x3_3;
    const float D_c3_0_0 = D_x3_4_0*x3_8 + D_x3_8_0*x3_4 - D_x3_5_0*x3_7 - D_x3_7_0*x3_5;
    const float D_c3_0_1 = D_x3_4_1*x3_8 + D_x3_8_1*x3_4 - D_x3_5_1*x3_7 - D_x3_7_1*x3_5;
    const float D_c3_0_2 = D_x3_4_2*x3_8 + D_x3_8_2*x3_4 - D_x3_5_2*x3_7 - D_x3_7_2*x3_5;
    const float D_c3_0_3 = D_x3_4_3*x3_8 + D_x3_8_3*x3_4 - D_x3_5_3*x3_7 - D_x3_7_3*x3_5;
    const float D_c3_0_4 = D_x3_4_4*x3_8 + D_x3_8_4*x3_4 - D_x3_5_4*x3_7 - D_x3_7_4*x3_5;
    const float D_c3_0_5 = D_x3_4_5*x3_8 + D_x3_8_5*x3_4 - D_x3_5_5*x3_7 - D_x3_7_5*x3_5;
    const float D_c3_0_6 = D_x3_4_6*x3_8 + D_x3_8_6*x3_4 - D_x3_5_6*x3_7 - D_x3_7_6*x3_5;
    const float D_c3_0_7 = D_x3_4_7*x3_8 + D_x3_8_7*x3_4 - D_x3_5_7*x3_7 - D_x3_7_7*x3_5;
    const float D_c3_0_8 = D_x3_4_8*x3_8 + D_x3_8_8*x3_4 - D_x3_5_8*x3_7 - D_x3_7_8*x3_5;
    const float D_c3_1_0 = D_x3_5_0*x3_6 + D_x3_6_0*x3_5 - D_x3_3_0*x3_8 - D_x3_8_0*x3_3;
    const float D_c3_1_1 = D_x3_5_1*x3_6 + D_x3_6_1*x3_5 - D_x3_3_1*x3_8 - D_x3_8_1*x3_3;
    const float D_c3_1_2 = D_x3_5_2*x3_6 + D_x3_6_2*x3_5 - D_x3_3_2*x3_8 - D_x3_8_2*x3_3;
    const float D_c3_1_3 = D_x3_5_3*x3_6 + D_x3_6_3*x3_5 - D_x3_3_3*x3_8 - D_x3_8_3*x3_3;
    const float D_c3_1_4 = D_x3_5_4*x3_6 + D_x3_6_4*x3_5 - D_x3_3_4*x3_8 - D_x3_8_4*x3_3;
    const float D_c3_1_5 = D_x3_5_5*x3_6 + D_x3_6_5*x3_5 - D_x3_3_5*x3_8 - D_x3_8_5*x3_3;
    const float D_c3_1_6 = D_x3_5_6*x3_6 + D_x3_6_6*x3_5 - D_x3_3_6*x3_8 - D_x3_8_6*x3_3;
    const float D_c3_1_7 = D_x3_5_7*x3_6 + D_x3_6_7*x3_5 - D_x3_3_7*x3_8 - D_x3_8_7*x3_3;
    const float D_c3_1_8 = D_x3_5_8*x3_6 + D_x3_6_8*x3_5 - D_x3_3_8*x3_8 - D_x3_8_8*x3_3;
    const float D_c3_2_0 = D_x3_3_0*x3_7 + D_x3_7_0*x3_3 - D_x3_4_0*x3_6 - D_x3_6_0*x3_4;
    const float D_c3_2_1 = D_x3_3_1*x3_7 + D_x3_7_1*x3_3 - D_x3_4_1*x3_6 - D_x3_6_1*x3_4;
    const float D_c3_2_2 = D_x3_3_2*x3_7 + D_x3_7_2*x3_3 - D_x3_4_2*x3_6 - D_x3_6_2*x3_4;
    const float D_c3_2_3 = D_x3_3_3*x3_7 + D_x3_7_3*x3_3 - D_x3_4_3*x3_6 - D_x3_6_3*x3_4;
    const float D_c3_2_4 = D_x3_3_4*x3_7 + D_x3_7_4*x3_3 - D_x3_4_4*x3_6 - D_x3_6_4*x3_4;
    const float D_c3_2_5 = D_x3_3_5*x3_7 + D_x3_7_5*x3_3 - D_x3_4_5*x3_6 - D_x3_6_5*x3_4;
    const float D_c3_2_6 = D_x3_3_6*x3_7 + D_x3_7_6*x3_3 - D_x3_4_6*x3_6 - D_x3_6_6*x3_4;
    const float D_c3_2_7 = D_x3_3_7*x3_7 + D_x3_7_7*x3_3 - D_x3_4_7*x3_6 - D_x3_6_7*x3_4;
    const float D_c3_2_8 = D_x3_3_8*x3_7 + D_x3_7_8*x3_3 - D_x3_4_8*x3_6 - D_x3_6_8*x3_4;
    const float D_c3_3_0 = D_x3_2_0*x3_7 + D_x3_7_0*x3_2 - D_x3_1_0*x3_8 - D_x3_8_0*x3_1;
    const float D_c3_3_1 = D_x3_2_1*x3_7 + D_x3_7_1*x3_2 - D_x3_1_1*x3_8 - D_x3_8_1*x3_1;
    const float D_c3_3_2 = D_x3_2_2*x3_7 + D_x3_7_2*x3_2 - D_x3_1_2*x3_8 - D_x3_8_2*x3_1;
    const float D_c3_3_3 = D_x3_2_3*x3_7 + D_x3_7_3*x3_2 - D_x3_1_3*x3_8 - D_x3_8_3*x3_1;
    const float D_c3_3_4 = D_x3_2_4*x3_7 + D_x3_7_4*x3_2 - D_x3_1_4*x3_8 - D_x3_8_4*x3_1;
    const float D_c3_3_5 = D_x3_2_5*x3_7 + D_x3_7_5*x3_2 - D_x3_1_5*x3_8 - D_x3_8_5*x3_1;
    const float D_c3_3_6 = D_x3_2_6*x3_7 + D_x3_7_6*x3_2 - D_x3_1_6*x3_8 - D_x3_8_6*x3_1;
    const float D_c3_3_7 = D_x3_2_7*x3_7 + D_x3_7_7*x3_2 - D_x3_1_7*x3_8 - D_x3_8_7*x3_1;
    const float D_c3_3_8 = D_x3_2_8*x3_7 + D_x3_7_8*x3_2 - D_x3_1_8*x3_8 - D_x3_8_8*x3_1;
    const float D_c3_4_0 = D_x3_0_0*x3_8 + D_x3_8_0*x3_0 - D_x3_2_0*x3_6 - D_x3_6_0*x3_2;
    const float D_c3_4_1 = D_x3_0_1*x3_8 + D_x3_8_1*x3_0 - D_x3_2_1*x3_6 - D_x3_6_1*x3_2;
    const float D_c3_4_2 = D_x3_0_2*x3_8 + D_x3_8_2*x3_0 - D_x3_2_2*x3_6 - D_x3_6_2*x3_2;
    const float D_c3_4_3 = D_x3_0_3*x3_8 + D_x3_8_3*x3_0 - D_x3_2_3*x3_6 - D_x3_6_3*x3_2;
    const float D_c3_4_4 = D_x3_0_4*x3_8 + D_x3_8_4*x3_0 - D_x3_2_4*x3_6 - D_x3_6_4*x3_2;
    const float D_c3_4_5 = D_x3_0_5*x3_8 + D_x3_8_5*x3_0 - D_x3_2_5*x3_6 - D_x3_6_5*x3_2;
    const float D_c3_4_6 = D_x3_0_6*x3_8 + D_x3_8_6*x3_0 - D_x3_2_6*x3_6 - D_x3_6_6*x3_2;
    const float D_c3_4_7 = D_x3_0_7*x3_8 + D_x3_8_7*x3_0 - D_x3_2_7*x3_6 - D_x3_6_7*x3_2;
    const float D_c3_4_8 = D_x3_0_8*x3_8 + D_x3_8_8*x3_0 - D_x3_2_8*x3_6 - D_x3_6_8*x3_2;
    const float D_c3_5_0 = D_x3_1_0*x3_6 + D_x3_6_0*x3_1 - D_x3_0_0*x3_7 - D_x3_7_0*x3_0;
    const float D_c3_5_1 = D_x3_1_1*x3_6 + D_x3_6_1*x3_1 - D_x3_0_1*x3_7 - D_x3_7_1*x3_0;
    const float D_c3_5_2 = D_x3_1_2*x3_6 + D_x3_6_2*x3_1 - D_x3_0_2*x3_7 - D_x3_7_2*x3_0;
    const float D_c3_5_3 = D_x3_1_3*x3_6 + D_x3_6_3*x3_1 - D_x3_0_3*x3_7 - D_x3_7_3*x3_0;
    const float D_c3_5_4 = D_x3_1_4*x3_6 + D_x3_6_4*x3_1 - D_x3_0_4*x3_7 - D_x3_7_4*x3_0;
    const float D_c3_5_5 = D_x3_1_5*x3_6 + D_x3_6_5*x3_1 - D_x3_0_5*x3_7 - D_x3_7_5*x3_0;
    const float D_c3_5_6 = D_x3_1_6*x3_6 + D_x3_6_6*x3_1 - D_x3_0_6*x3_7 - D_x3_7_6*x3_0;
    const float D_c3_5_7 = D_x3_1_7*x3_6 + D_x3_6_7*x3_1 - D_x3_0_7*x3_7 - D_x3_7_7*x3_0;
    const float D_c3_5_8 = D_x3_1_8*x3_6 + D_x3_6_8*x3_1 - D_x3_0_8*x3_7 - D_x3_7_8*x3_0;
    const float D_c3_6_0 = D_x3_1_0*x3_5 + D_x3_5_0*x3_1 - D_x3_2_0*x3_4 - D_x3_4_0*x3_2;
    const float D_c3_6_1 = D_x3_1_1*x3_5 + D_x3_5_1*x3_1 - D_x3_2_1*x3_4 - D_x3_4_1*x3_2;
    const float D_c3_6_2 = D_x3_1_2*x3_5 + D_x3_5_2*x3_1 - D_x3_2_2*x3_4 - D_x3_4_2*x3_2;
    const float D_c3_6_3 = D_x3_1_3*x3_5 + D_x3_5_3*x3_1 - D_x3_2_3*x3_4 - D_x3_4_3*x3_2;
    const float D_c3_6_4 = D_x3_1_4*x3_5 + D_x3_5_4*x3_1 - D_x3_2_4*x3_4 - D_x3_4_4*x3_2;
    const float D_c3_6_5 = D_x3_1_5*x3_5 + D_x3_5_5*x3_1 - D_x3_2_5*x3_4 - D_x3_4_5*x3_2;
    const float D_c3_6_6 = D_x3_1_6*x3_5 + D_x3_5_6*x3_1 - D_x3_2_6*x3_4 - D_x3_4_6*x3_2;
    const float D_c3_6_7 = D_x3_1_7*x3_5 + D_x3_5_7*x3_1 - D_x3_2_7*x3_4 - D_x3_4_7*x3_2;
    const float D_c3_6_8 = D_x3_1_8*x3_5 + D_x3_5_8*x3_1 - D_x3_2_8*x3_4 - D_x3_4_8*x3_2;
    const float D_c3_7_0 = D_x3_2_0*x3_3 + D_x3_3_0*x3_2 - D_x3_0_0*x3_5 - D_x3_5_0*x3_0;
    const float D_c3_7_1 = D_x3_2_1*x3_3 + D_x3_3_1*x3_2 - D_x3_0_1*x3_5 - D_x3_5_1*x3_0;
    const float D_c3_7_2 = D_x3_2_2*x3_3 + D_x3_3_2*x3_2 - D_x3_0_2*x3_5 - D_x3_5_2*x3_0;
    const float D_c3_7_3 = D_x3_2_3*x3_3 + D_x3_3_3*x3_2 - D_x3_0_3*x3_5 - D_x3_5_3*x3_0;
    const float D_c3_7_4 = D_x3_2_4*x3_3 + D_x3_3_4*x3_2 - D_x3_0_4*x3_5 - D_x3_5_4*x3_0;
    const float D_c3_7_5 = D_x3_2_5*x3_3 + D_x3_3_5*x3_2 - D_x3_0_5*x3_5 - D_x3_5_5*x3_0;
    const float D_c3_7_6 = D_x3_2_6*x3_3 + D_x3_3_6*x3_2 - D_x3_0_6*x3_5 - D_x3_5_6*x3_0;
    const float D_c3_7_7 = D_x3_2_7*x3_3 + D_x3_3_7*x3_2 - D_x3_0_7*x3_5 - D_x3_5_7*x3_0;
    const float D_c3_7_8 = D_x3_2_8*x3_3 + D_x3_3_8*x3_2 - D_x3_0_8*x3_5 - D_x3_5_8*x3_0;
    const float D_c3_8_0 = D_x3_0_0*x3_4 + D_x3_4_0*x3_0 - D_x3_1_0*x3_3 - D_x3_3_0*x3_1;
    const float D_c3_8_1 = D_x3_0_1*x3_4 + D_x3_4_1*x3_0 - D_x3_1_1*x3_3 - D_x3_3_1*x3_1;
    const float D_c3_8_2 = D_x3_0_2*x3_4 + D_x3_4_2*x3_0 - D_x3_1_2*x3_3 - D_x3_3_2*x3_1;
    const float D_c3_8_3 = D_x3_0_3*x3_4 + D_x3_4_3*x3_0 - D_x3_1_3*x3_3 - D_x3_3_3*x3_1;
    const float D_c3_8_4 = D_x3_0_4*x3_4 + D_x3_4_4*x3_0 - D_x3_1_4*x3_3 - D_x3_3_4*x3_1;
    const float D_c3_8_5 = D_x3_0_5*x3_4 + D_x3_4_5*x3_0 - D_x3_1_5*x3_3 - D_x3_3_5*x3_1;
    const float D_c3_8_6 = D_x3_0_6*x3_4 + D_x3_4_6*x3_0 - D_x3_1_6*x3_3 - D_x3_3_6*x3_1;
    const float D_c3_8_7 = D_x3_0_7*x3_4 + D_x3_4_7*x3_0 - D_x3_1_7*x3_3 - D_x3_3_7*x3_1;
    const float D_c3_8_8 = D_x3_0_8*x3_4 + D_x3_4_8*x3_0 - D_x3_1_8*x3_3 - D_x3_3_8*x3_1;
    const float d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2;
    const float zt49 = 0.5F/d3;
    const float zt50 = 0.5F/(d3*d3);
    const float zt51 = c3_0*zt50;
    const float zt52 = c3_1*zt50;
    const float zt53 = c3_2*zt50;
    const float zt54 = c3_3*zt50;
    const float zt55 = c3_4*zt50;
    const float zt56 = c3_5*zt50;
    const float zt57 = c3_6*zt50;
    const float zt58 = c3_7*zt50;
    const float zt59 = c3_8*zt50;
    const float D_d3_0 = D_c3_0_0*x3_0 + D_c3_1_0*x3_1 + D_c3_2_0*x3_2 + D_x3_0_0*c3_0 + D_x3_1_0*c3_1 + D_x3_2_0*c3_2;
    const float D_d3_1 = D_c3_0_1*x3_0 + D_c3_1_1*x3_1 + D_c3_2_1*x3_2 + D_x3_0_1*c3_0 + D_x3_1_1*c3_1 + D_x3_2_1*c3_2;
    const float D_d3_2 = D_c3_0_2*x3_0 + D_c3_1_2*x3_1 + D_c3_2_2*x3_2 + D_x3_0_2*c3_0 + D_x3_1_2*c3_1 + D_x3_2_2*c3_2;
    const float D_d3_3 = D_c3_0_3*x3_0 + D_c3_1_3*x3_1 + D_c3_2_3*x3_2 + D_x3_0_3*c3_0 + D_x3_1_3*c3_1 + D_x3_2_3*c3_2;
    const float D_d3_4 = D_c3_0_4*x3_0 + D_c3_1_4*x3_1 + D_c3_2_4*x3_2 + D_x3_0_4*c3_0 + D_x3_1_4*c3_1 + D_x3_2_4*c3_2;
    const float D_d3_5 = D_c3_0_5*x3_0 + D_c3_1_5*x3_1 + D_c3_2_5*x3_2 + D_x3_0_5*c3_0 + D_x3_1_5*c3_1 + D_x3_2_5*c3_2;
    const float D_d3_6 = D_c3_0_6*x3_0 + D_c3_1_6*x3_1 + D_c3_2_6*x3_2 + D_x3_0_6*c3_0 + D_x3_1_6*c3_1 + D_x3_2_6*c3_2;
    const float D_d3_7 = D_c3_0_7*x3_0 + D_c3_1_7*x3_1 + D_c3_2_7*x3_2 + D_x3_0_7*c3_0 + D_x3_1_7*c3_1 + D_x3_2_7*c3_2;
    const float D_d3_8 = D_c3_0_8*x3_0 + D_c3_1_8*x3_1 + D_c3_2_8*x3_2 + D_x3_0_8*c3_0 + D_x3_1_8*c3_1 + D_x3_2_8*c3_2;
    const float x4_0 = c3_0*zt49 + 0.5F*x3_0;
    const float x4_1 = c3_1*zt49 + 0.5F*x3_1;
    const float x4_2 = c3_2*zt49 + 0.5F*x3_2;
    const float x4_3 = c3_3*zt49 + 0.5F*x3_3;
    const float x4_4 = c3_4*zt49 + 0.5F*x3_4;
    const float x4_5 = c3_5*zt49 + 0.5F*x3_5;
    const float x4_6 = c3_6*zt49 + 0.5F*x3_6;
    const float x4_7 = c3_7*zt49 + 0.5F*x3_7;
    const float x4_8 = c3_8*zt49 + 0.5F*x3_8;
    const float D_x4_0_0 = D_c3_0_0*zt49 + 0.5F*D_x3_0_0 - D_d3_0*zt51;
    const float D_x4_0_1 = D_c3_0_1*zt49 + 0.5F*D_x3_0_1 - D_d3_1*zt51;
    const float D_x4_0_2 = D_c3_0_2*zt49 + 0.5F*D_x3_0_2 - D_d3_2*zt51;
    const float D_x4_0_3 = D_c3_0_3*zt49 + 0.5F*D_x3_0_3 - D_d3_3*zt51;
    const float D_x4_0_4 = D_c3_0_4*zt49 + 0.5F*D_x3_0_4 - D_d3_4*zt51;
    const float D_x4_0_5 = D_c3_0_5*zt49 + 0.5F*D_x3_0_5 - D_d3_5*zt51;
    const float D_x4_0_6 = D_c3_0_6*zt49 + 0.5F*D_x3_0_6 - D_d3_6*zt51;
    const float D_x4_0_7 = D_c3_0_7*zt49 + 0.5F*D_x3_0_7 - D_d3_7*zt51;
    const float D_x4_0_8 = D_c3_0_8*zt49 + 0.5F*D_x3_0_8 - D_d3_8*zt51;
    const float D_x4_1_0 = D_c3_1_0*zt49 + 0.5F*D_x3_1_0 - D_d3_0*zt52;
    const float D_x4_1_1 = D_c3_1_1*zt49 + 0.5F*D_x3_1_1 - D_d3_1*zt52;
    const float D_x4_1_2 = D_c3_1_2*zt49 + 0.5F*D_x3_1_2 - D_d3_2*zt52;
    const float D_x4_1_3 = D_c3_1_3*zt49 + 0.5F*D_x3_1_3 - D_d3_3*zt52;
    const float D_x4_1_4 = D_c3_1_4*zt49 + 0.5F*D_x3_1_4 - D_d3_4*zt52;
    const float D_x4_1_5 = D_c3_1_5*zt49 + 0.5F*D_x3_1_5 - D_d3_5*zt52;
    const float D_x4_1_6 = D_c3_1_6*zt49 + 0.5F*D_x3_1_6 - D_d3_6*zt52;
    const float D_x4_1_7 = D_c3_1_7*zt49 + 0.5F*D_x3_1_7 - D_d3_7*zt52;
    const float D_x4_1_8 = D_c3_1_8*zt49 + 0.5F*D_x3_1_8 - D_d3_8*zt52;
    const float D_x4_2_0 = D_c3_2_0*zt49 + 0.5F*D_x3_2_0 - D_d3_0*zt53;
    const float D_x4_2_1 = D_c3_2_1*zt49 + 0.5F*D_x3_2_1 - D_d3_1*zt53;
    const float D_x4_2_2 = D_c3_2_2*zt49 + 0.5F*D_x3_2_2 - D_d3_2*zt53;
    const float D_x4_2_3 = D_c3_2_3*zt49 + 0.5F*D_x3_2_3 - D_d3_3*zt53;
    const float D_x4_2_4 = D_c3_2_4*zt49 + 0.5F*D_x3_2_4 - D_d3_4*zt53;
    const float D_x4_2_5 = D_c3_2_5*zt49 + 0.5F*D_x3_2_5 - D_d3_5*zt53;
    const float D_x4_2_6 = D_c3_2_6*zt49 + 0.5F*D_x3_2_6 - D_d3_6*zt53;
    const float D_x4_2_7 = D_c3_2_7*zt49 + 0.5F*D_x3_2_7 - D_d3_7*zt53;
    const float D_x4_2_8 = D_c3_2_8*zt49 + 0.5F*D_x3_2_8 - D_d3_8*zt53;
    const float D_x4_3_0 = D_c3_3_0*zt49 + 0.5F*D_x3_3_0 - D_d3_0*zt54;
    const float D_x4_3_1 = D_c3_3_1*zt49 + 0.5F*D_x3_3_1 - D_d3_1*zt54;
    const float D_x4_3_2 = D_c3_3_2*zt49 + 0.5F*D_x3_3_2 - D_d3_2*zt54;
    const float D_x4_3_3 = D_c3_3_3*zt49 + 0.5F*D_x3_3_3 - D_d3_3*zt54;
    const float D_x4_3_4 = D_c3_3_4*zt49 + 0.5F*D_x3_3_4 - D_d3_4*zt54;
    const float D_x4_3_5 = D_c3_3_5*zt49 + 0.5F*D_x3_3_5 - D_d3_5*zt54;
    const float D_x4_3_6 = D_c3_3_6*zt49 + 0.5F*D_x3_3_6 - D_d3_6*zt54;
    const float D_x4_3_7 = D_c3_3_7*zt49 + 0.5F*D_x3_3_7 - D_d3_7*zt54;
    const float D_x4_3_8 = D_c3_3_8*zt49 + 0.5F*D_x3_3_8 - D_d3_8*zt54;
    const float D_x4_4_0 = D_c3_4_0*zt49 + 0.5F*D_x3_4_0 - D_d3_0*zt55;
    const float D_x4_4_1 = D_c3_4_1*zt49 + 0.5F*D_x3_4_1 - D_d3_1*zt55;
    const float D_x4_4_2 = D_c3_4_2*zt49 + 0.5F*D_x3_4_2 - D_d3_2*zt55;
    const float D_x4_4_3 = D_c3_4_3*zt49 + 0.5F*D_x3_4_3 - D_d3_3*zt55;
    const float D_x4_4_4 = D_c3_4_4*zt49 + 0.5F*D_x3_4_4 - D_d3_4*zt55;
    const float D_x4_4_5 = D_c3_4_5*zt49 + 0.5F*D_x3_4_5 - D_d3_5*zt55;
    const float D_x4_4_6 = D_c3_4_6*zt49 + 0.5F*D_x3_4_6 - D_d3_6*zt55;
    const float D_x4_4_7 = D_c3_4_7*zt49 + 0.5F*D_x3_4_7 - D_d3_7*zt55;
    const float D_x4_4_8 = D_c3_4_8*zt49 + 0.5F*D_x3_4_8 - D_d3_8*zt55;
    const float D_x4_5_0 = D_c3_5_0*zt49 + 0.5F*D_x3_5_0 - D_d3_0*zt56;
    const float D_x4_5_1 = D_c3_5_1*zt49 + 0.5F*D_x3_5_1 - D_d3_1*zt56;
    const float D_x4_5_2 = D_c3_5_2*zt49 + 0.5F*D_x3_5_2 - D_d3_2*zt56;
    const float D_x4_5_3 = D_c3_5_3*zt49 + 0.5F*D_x3_5_3 - D_d3_3*zt56;
    const float D_x4_5_4 = D_c3_5_4*zt49 + 0.5F*D_x3_5_4 - D_d3_4*zt56;
    const float D_x4_5_5 = D_c3_5_5*zt49 + 0.5F*D_x3_5_5 - D_d3_5*zt56;
    const float D_x4_5_6 = D_c3_5_6*zt49 + 0.5F*D_x3_5_6 - D_d3_6*zt56;
    const float D_x4_5_7 = D_c3_5_7*zt49 + 0.5F*D_x3_5_7 - D_d3_7*zt56;
    const float D_x4_5_8 = D_c3_5_8*zt49 + 0.5F*D_x3_5_8 - D_d3_8*zt56;
    const float D_x4_6_0 = D_c3_6_0*zt49 + 0.5F*D_x3_6_0 - D_d3_0*zt57;
    const float D_x4_6_1 = D_c3_6_1*zt49 + 0.5F*D_x3_6_1 - D_d3_1*zt57;
    const float D_x4_6_2 = D_c3_6_2*zt49 + 0.5F*D_x3_6_2 - D_d3_2*zt57;
    const float D_x4_6_3 = D_c3_6_3*zt49 + 0.5F*D_x3_6_3 - D_d3_3*zt57;
    const float D_x4_6_4 = D_c3_6_4*zt49 + 0.5F*D_x3_6_4 - D_d3_4*zt57;
    const float D_x4_6_5 = D_c3_6_5*zt49 + 0.5F*D_x3_6_5 - D_d3_5*zt57;
    const float D_x4_6_6 = D_c3_6_6*zt49 + 0.5F*D_x3_6_6 - D_d3_6*zt57;
    const float D_x4_6_7 = D_c3_6_7*zt49 + 0.5F*D_x3_6_7 - D_d3_7*zt57;
    const float D_x4_6_8 = D_c3_6_8*zt49 + 0.5F*D_x3_6_8 - D_d3_8*zt57;
    const float D_x4_7_0 = D_c3_7_0*zt49 + 0.5F*D_x3_7_0 - D_d3_0*zt58;
    const float D_x4_7_1 = D_c3_7_1*zt49 + 0.5F*D_x3_7_1 - D_d3_1*zt58;
    const float D_x4_7_2 = D_c3_7_2*zt49 + 0.5F*D_x3_7_2 - D_d3_2*zt58;
    const float D_x4_7_3 = D_c3_7_3*zt49 + 0.5F*D_x3_7_3 - D_d3_3*zt58;
    const float D_x4_7_4 = D_c3_7_4*zt49 + 0.5F*D_x3_7_4 - D_d3_4*zt58;
    const float D_x4_7_5 = D_c3_7_5*zt49 + 0.5F*D_x3_7_5 - D_d3_5*zt58;
    const float D_x4_7_6 = D_c3_7_6*zt49 + 0.5F*D_x3_7_6 - D_d3_6*zt58;
    const float D_x4_7_7 = D_c3_7_7*zt49 + 0.5F*D_x3_7_7 - D_d3_7*zt58;
    const float D_x4_7_8 = D_c3_7_8*zt49 + 0.5F*D_x3_7_8 - D_d3_8*zt58;
    const float D_x4_8_0 = D_c3_8_0*zt49 + 0.5F*D_x3_8_0 - D_d3_0*zt59;
    const float D_x4_8_1 = D_c3_8_1*zt49 + 0.5F*D_x3_8_1 - D_d3_1*zt59;
    const float D_x4_8_2 = D_c3_8_2*zt49 + 0.5F*D_x3_8_2 - D_d3_2*zt59;
    const float D_x4_8_3 = D_c3_8_3*zt49 + 0.5F*D_x3_8_3 - D_d3_3*zt59;
    const float D_x4_8_4 = D_c3_8_4*zt49 + 0.5F*D_x3_8_4 - D_d3_4*zt59;
    const float D_x4_8_5 = D_c3_8_5*zt49 + 0.5F*D_x3_8_5 - D_d3_5*zt59;
    const float D_x4_8_6 = D_c3_8_6*zt49 + 0.5F*D_x3_8_6 - D_d3_6*zt59;
    const float D_x4_8_7 = D_c3_8_7*zt49 + 0.5F*D_x3_8_7 - D_d3_7*zt59;
    const float D_x4_8_8 = D_c3_8_8*zt49 + 0.5F*D_x3_8_8 - D_d3_8*zt59;
    const float c4_0 = x4_4*x4_8 - x4_5*x4_7;
    const float c4_1 = x4_5*x4_6 - x4_3*x4_8;
    const float c4_2 = x4_3*x4_7 - x4_4*x4_6;
    const float c4_3 = x4_2*x4_7 - x4_1*x4_8;
    const float c4_4 = x4_0*x4_8 - x4_2*x4_6;
    const float c4_5 = x4_1*x4_6 - x4_0*x4_7;
    const float c4_6 = x4_1*x4_5 - x4_2*x4_4;
    const float c4_7 = x4_2*x4_3 - x4_0*x4_5;
    const float c4_8 = x4_0*x4_4 - x4_1*x4_3;
    const float D_c4_0_0 = D_x4_4_0*x4_8 + D_x4_8_0*x4_4 - D_x4_5_0*x4_7 - D_x4_7_0*x4_5;
    const float D_c4_0_1 = D_x4_4_1*x4_8 + D_x4_8_1*x4_4 - D_x4_5_1*x4_7 - D_x4_7_1*x4_5;
    const float D_c4_0_2 = D_x4_4_2*x4_8 + D_x4_8_2*x4_4 - D_x4_5_2*x4_7 - D_x4_7_2*x4_5;
    const float D_c4_0_3 = D_x4_4_3*x4_8 + D_x4_8_3*x4_4 - D_x4_5_3*x4_7 - D_x4_7_3*x4_5;
    const float D_c4_0_4 = D_x4_4_4*x4_8 + D_x4_8_4*x4_4 - D_x4_5_4*x4_7 - D_x4_7_4*x4_5;
    const float D_c4_0_5 = D_x4_4_5*x4_8 + D_x4_8_5*x4_4 - D_x4_5_5*x4_7 - D_x4_7_5*x4_5;
    const float D_c4_0_6 = D_x4_4_6*x4_8 + D_x4_8_6*x4_4 - D_x4_5_6*x4_7 - D_x4_7_6*x4_5;
    const float D_c4_0_7 = D_x4_4_7*x4_8 + D_x4_8_7*x4_4 - D_x4_5_7*x4_7 - D_x4_7_7*x4_5;
    const float D_c4_0_8 = D_x4_4_8*x4_8 + D_x4_8_8*x4_4 - D_x4_5_8*x4_7 - D_x4_7_8*x4_5;
    const float D_c4_1_0 = D_x4_5_0*x4_6 + D_x4_6_0*x4_5 - D_x4_3_0*x4_8 - D_x4_8_0*x4_3;
    const float D_c4_1_1 = D_x4_5_1*x4_6 + D_x4_6_1*x4_5 - D_x4_3_1*x4_8 - D_x4_8_1*x4_3;
    const float D_c4_1_2 = D_x4_5_2*x4_6 + D_x4_6_2*x4_5 - D_x4_3_2*x4_8 - D_x4_8_2*x4_3;
    const float D_c4_1_3 = D_x4_5_3*x4_6 + D_x4_6_3*x4_5 - D_x4_3_3*x4_8 - D_x4_8_3*x4_3;
    const float D_c4_1_4 = D_x4_5_4*x4_6 + D_x4_6_4*x4_5 - D_x4_3_4*x4_8 - D_x4_8_4*x4_3;
    const float D_c4_1_5 = D_x4_5_5*x4_6 + D_x4_6_5*x4_5 - D_x4_3_5*x4_8 - D_x4_8_5*x4_3;
    const float D_c4_1_6 = D_x4_5_6*x4_6 + D_x4_6_6*x4_5 - D_x4_3_6*x4_8 - D_x4_8_6*x4_3;
    const float D_c4_1_7 = D_x4_5_7*x4_6 + D_x4_6_7*x4_5 - D_x4_3_7*x4_8 - D_x4_8_7*x4_3;
    const float D_c4_1_8 = D_x4_5_8*x4_6 + D_x4_6_8*x4_5 - D_x4_3_8*x4_8 - D_x4_8_8*x4_3;
    const float D_c4_2_0 = D_x4_3_0*x4_7 + D_x4_7_0*x4_3 - D_x4_4_0*x4_6 - D_x4_6_0*x4_4;
    const float D_c4_2_1 = D_x4_3_1*x4_7 + D_x4_7_1*x4_3 - D_x4_4_1*x4_6 - D_x4_6_1*x4_4;
    const float D_c4_2_2 = D_x4_3_2*x4_7 + D_x4_7_2*x4_3 - D_x4_4_2*x4_6 - D_x4_6_2*x4_4;
    const float D_c4_2_3 = D_x4_3_3*x4_7 + D_x4_7_3*x4_3 - D_x4_4_3*x4_6 - D_x4_6_3*x4_4;
    const float D_c4_2_4 = D_x4_3_4*x4_7 + D_x4_7_4*x4_3 - D_x4_4_4*x4_6 - D_x4_6_4*x4_4;
    const float D_c4_2_5 = D_x4_3_5*x4_7 + D_x4_7_5*x4_3 - D_x4_4_5*x4_6 - D_x4_6_5*x4_4;
    const float D_c4_2_6 = D_x4_3_6*x4_7 + D_x4_7_6*x4_3 - D_x4_4_6*x4_6 - D_x4_6_6*x4_4;
    const float D_c4_2_7 = D_x4_3_7*x4_7 + D_x4_7_7*x4_3 - D_x4_4_7*x4_6 - D_x4_6_7*x4_4;
    const float D_c4_2_8 = D_x4_3_8*x4_7 + D_x4_7_8*x4_3 - D_x4_4_8*x4_6 - D_x4_6_8*x4_4;
    const float D_c4_3_0 = D_x4_2_0*x4_7 + D_x4_7_0*x4_2 - D_x4_1_0*x4_8 - D_x4_8_0*x4_1;
    const float D_c4_3_1 = D_x4_2_1*x4_7 + D_x4_7_1*x4_2 - D_x4_1_1*x4_8 - D_x4_8_1*x4_1;
    const float D_c4_3_2 = D_x4_2_2*x4_7 + D_x4_7_2*x4_2 - D_x4_1_2*x4_8 - D_x4_8_2*x4_1;
    const float D_c4_3_3 = D_x4_2_3*x4_7 + D_x4_7_3*x4_2 - D_x4_1_3*x4_8 - D_x4_8_3*x4_1;
    const float D_c4_3_4 = D_x4_2_4*x4_7 + D_x4_7_4*x4_2 - D_x4_1_4*x4_8 - D_x4_8_4*x4_1;
    const float D_c4_3_5 = D_x4_2_5*x4_7 + D_x4_7_5*x4_2 - D_x4_1_5*x4_8 - D_x4_8_5*x4_1;
    const float D_c4_3_6 = D_x4_2_6*x4_7 + D_x4_7_6*x4_2 - D_x4_1_6*x4_8 - D_x4_8_6*x4_1;
    const float D_c4_3_7 = D_x4_2_7*x4_7 + D_x4_7_7*x4_2 - D_x4_1_7*x4_8 - D_x4_8_7*x4_1;
    const float D_c4_3_8 = D_x4_2_8*x4_7 + D_x4_7_8*x4_2 - D_x4_1_8*x4_8 - D_x4_8_8*x4_1;
    const float D_c4_4_0 = D_x4_0_0*x4_8 + D_x4_8_0*x4_0 - D_x4_2_0*x4_6 - D_x4_6_0*x4_2;
    const float D_c4_4_1 = D_x4_0_1*x4_8 + D_x4_8_1*x4_0 - D_x4_2_1*x4_6 - D_x4_6_1*x4_2;
    const float D_c4_4_2 = D_x4_0_2*x4_8 + D_x4_8_2*x4_0 - D_x4_2_2*x4_6 - D_x4_6_2*x4_2;
    const float D_c4_4_3 = D_x4_0_3*x4_8 + D_x4_8_3*x4_0 - D_x4_2_3*x4_6 - D_x4_6_3*x4_2;
    const float D_c4_4_4 = D_x4_0_4*x4_8 + D_x4_8_4*x4_0 - D_x4_2_4*x4_6 - D_x4_6_4*x4_2;
    const float D_c4_4_5 = D_x4_0_5*x4_8 + D_x4_8_5*x4_0 - D_x4_2_5*x4_6 - D_x4_6_5*x4_2;
    const float D_c4_4_6 = D_x4_0_6*x4_8 + D_x4_8_6*x4_0 - D_x4_2_6*x4_6 - D_x4_6_6*x4_2;
    const float D_c4_4_7 = D_x4_0_7*x4_8 + D_x4_8_7*x4_0 - D_x4_2_7*x4_6 - D_x4_6_7*x4_2;
    const float D_c4_4_8 = D_x4_0_8*x4_8 + D_x4_8_8*x4_0 - D_x4_2_8*x4_6 - D_x4_6_8*x4_2;
    const float D_c4_5_0 = D_x4_1_0*x4_6 + D_x4_6_0*x4_1 - D_x4_0_0*x4_7 - D_x4_7_0*x4_0;
    const float D_c4_5_1 = D_x4_1_1*x4_6 + D_x4_6_1*x4_1 - D_x4_0_1*x4_7 - D_x4_7_1*x4_0;
    const float D_c4_5_2 = D_x4_1_2*x4_6 + D_x4_6_2*x4_1 - D_x4_0_2*x4_7 - D_x4_7_2*x4_0;
    const float D_c4_5_3 = D_x4_1_3*x4_6 + D_x4_6_3*x4_1 - D_x4_0_3*x4_7 - D_x4_7_3*x4_0;
    const float D_c4_5_4 = D_x4_1_4*x4_6 + D_x4_6_4*x4_1 - D_x4_0_4*x4_7 - D_x4_7_4*x4_0;
    const float D_c4_5_5 = D_x4_1_5*x4_6 + D_x4_6_5*x4_1 - D_x4_0_5*x4_7 - D_x4_7_5*x4_0;
    const float D_c4_5_6 = D_x4_1_6*x4_6 + D_x4_6_6*x4_1 - D_x4_0_6*x4_7 - D_x4_7_6*x4_0;
    const float D_c4_5_7 = D_x4_1_7*x4_6 + D_x4_6_7*x4_1 - D_x4_0_7*x4_7 - D_x4_7_7*x4_0;
    const float D_c4_5_8 = D_x4_1_8*x4_6 + D_x4_6_8*x4_1 - D_x4_0_8*x4_7 - D_x4_7_8*x4_0;
    const float D_c4_6_0 = D_x4_1_0*x4_5 + D_x4_5_0*x4_1 - D_x4_2_0*x4_4 - D_x4_4_0*x4_2;
    const float D_c4_6_1 = D_x4_1_1*x4_5 + D_x4_5_1*x4_1 - D_x4_2_1*x4_4 - D_x4_4_1*x4_2;
    const float D_c4_6_2 = D_x4_1_2*x4_5 + D_x4_5_2*x4_1 - D_x4_2_2*x4_4 - D_x4_4_2*x4_2;
    const float D_c4_6_3 = D_x4_1_3*x4_5 + D_x4_5_3*x4_1 - D_x4_2_3*x4_4 - D_x4_4_3*x4_2;
    const float D_c4_6_4 = D_x4_1_4*x4_5 + D_x4_5_4*x4_1 - D_x4_2_4*x4_4 - D_x4_4_4*x4_2;
    const float D_c4_6_5 = D_x4_1_5*x4_5 + D_x4_5_5*x4_1 - D_x4_2_5*x4_4 - D_x4_4_5*x4_2;
    const float D_c4_6_6 = D_x4_1_6*x4_5 + D_x4_5_6*x4_1 - D_x4_2_6*x4_4 - D_x4_4_6*x4_2;
    const float D_c4_6_7 = D_x4_1_7*x4_5 + D_x4_5_7*x4_1 - D_x4_2_7*x4_4 - D_x4_4_7*x4_2;
    const float D_c4_6_8 = D_x4_1_8*x4_5 + D_x4_5_8*x4_1 - D_x4_2_8*x4_4 - D_x4_4_8*x4_2;
    const float D_c4_7_0 = D_x4_2_0*x4_3 + D_x4_3_0*x4_2 - D_x4_0_0*x4_5 - D_x4_5_0*x4_0;
    const float D_c4_7_1 = D_x4_2_1*x4_3 + D_x4_3_1*x4_2 - D_x4_0_1*x4_5 - D_x4_5_1*x4_0;
    const float D_c4_7_2 = D_x4_2_2*x4_3 + D_x4_3_2*x4_2 - D_x4_0_2*x4_5 - D_x4_5_2*x4_0;
    const float D_c4_7_3 = D_x4_2_3*x4_3 + D_x4_3_3*x4_2 - D_x4_0_3*x4_5 - D_x4_5_3*x4_0;
    const float D_c4_7_4 = D_x4_2_4*x4_3 + D_x4_3_4*x4_2 - D_x4_0_4*x4_5 - D_x4_5_4*x4_0;
    const float D_c4_7_5 = D_x4_2_5*x4_3 + D_x4_3_5*x4_2 - D_x4_0_5*x4_5 - D_x4_5_5*x4_0;
    const float D_c4_7_6 = D_x4_2_6*x4_3 + D_x4_3_6*x4_2 - D_x4_0_6*x4_5 - D_x4_5_6*x4_0;
    const float D_c4_7_7 = D_x4_2_7*x4_3 + D_x4_3_7*x4_2 - D_x4_0_7*x4_5 - D_x4_5_7*x4_0;
    const float D_c4_7_8 = D_x4_2_8*x4_3 + D_x4_3_8*x4_2 - D_x4_0_8*x4_5 - D_x4_5_8*x4_0;
    const float D_c4_8_0 = D_x4_0_0*x4_4 + D_x4_4_0*x4_0 - D_x4_1_0*x4_3 - D_x4_3_0*x4_1;
    const float D_c4_8_1 = D_x4_0_1*x4_4 + D_x4_4_1*x4_0 - D_x4_1_1*x4_3 - D_x4_3_1*x4_1;
    const float D_c4_8_2 = D_x4_0_2*x4_4 + D_x4_4_2*x4_0 - D_x4_1_2*x4_3 - D_x4_3_2*x4_1;
    const float D_c4_8_3 = D_x4_0_3*x4_4 + D_x4_4_3*x4_0 - D_x4_1_3*x4_3 - D_x4_3_3*x4_1;
    const float D_c4_8_4 = D_x4_0_4*x4_4 + D_x4_4_4*x4_0 - D_x4_1_4*x4_3 - D_x4_3_4*x4_1;
    const float D_c4_8_5 = D_x4_0_5*x4_4 + D_x4_4_5*x4_0 - D_x4_1_5*x4_3 - D_x4_3_5*x4_1;
    const float D_c4_8_6 = D_x4_0_6*x4_4 + D_x4_4_6*x4_0 - D_x4_1_6*x4_3 - D_x4_3_6*x4_1;
    const float D_c4_8_7 = D_x4_0_7*x4_4 + D_x4_4_7*x4_0 - D_x4_1_7*x4_3 - D_x4_3_7*x4_1;
    const float D_c4_8_8 = D_x4_0_8*x4_4 + D_x4_4_8*x4_0 - D_x4_1_8*x4_3 - D_x4_3_8*x4_1;
    const float d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2;
    const float zt60 = 0.5F/d4;
    const float zt61 = 0.5F/(d4*d4);
    const float zt62 = c4_0*zt61;
    const float zt63 = c4_1*zt61;
    const float zt64 = c4_2*zt61;
    const float zt65 = c4_3*zt61;
    const float zt66 = c4_4*zt61;
    const float zt67 = c4_5*zt61;
    const float zt68 = c4_6*zt61;
    const float zt69 = c4_7*zt61;
    const float zt70 = c4_8*zt61;
    const float D_d4_0 = D_c4_0_0*x4_0 + D_c4_1_0*x4_1 + D_c4_2_0*x4_2 + D_x4_0_0*c4_0 + D_x4_1_0*c4_1 + D_x4_2_0*c4_2;
    const float D_d4_1 = D_c4_0_1*x4_0 + D_c4_1_1*x4_1 + D_c4_2_1*x4_2 + D_x4_0_1*c4_0 + D_x4_1_1*c4_1 + D_x4_2_1*c4_2;
    const float D_d4_2 = D_c4_0_2*x4_0 + D_c4_1_2*x4_1 + D_c4_2_2*x4_2 + D_x4_0_2*c4_0 + D_x4_1_2*c4_1 + D_x4_2_2*c4_2;
    const float D_d4_3 = D_c4_0_3*x4_0 + D_c4_1_3*x4_1 + D_c4_2_3*x4_2 + D_x4_0_3*c4_0 + D_x4_1_3*c4_1 + D_x4_2_3*c4_2;
    const float D_d4_4 = D_c4_0_4*x4_0 + D_c4_1_4*x4_1 + D_c4_2_4*x4_2 + D_x4_0_4*c4_0 + D_x4_1_4*c4_1 + D_x4_2_4*c4_2;
    const float D_d4_5 = D_c4_0_5*x4_0 + D_c4_1_5*x4_1 + D_c4_2_5*x4_2 + D_x4_0_5*c4_0 + D_x4_1_5*c4_1 + D_x4_2_5*c4_2;
    const float D_d4_6 = D_c4_0_6*x4_0 + D_c4_1_6*x4_1 + D_c4_2_6*x4_2 + D_x4_0_6*c4_0 + D_x4_1_6*c4_1 + D_x4_2_6*c4_2;
    const float D_d4_7 = D_c4_0_7*x4_0 + D_c4_1_7*x4_1 + D_c4_2_7*x4_2 + D_x4_0_7*c4_0 + D_x4_1_7*c4_1 + D_x4_2_7*c4_2;
    const float D_d4_8 = D_c4_0_8*x4_0 + D_c4_1_8*x4_1 + D_c4_2_8*x4_2 + D_x4_0_8*c4_0 + D_x4_1_8*c4_1 + D_x4_2_8*c4_2;
    const float x5_0 = c4_0*zt60 + 0.5F*x4_0;
    const float x5_1 = c4_1*zt60 + 0.5F*x4_1;
    const float x5_2 = c4_2*zt60 + 0.5F*x4_2;
    const float x5_3 = c4_3*zt60 + 0.5F*x4_3;
    const float x5_4 = c4_4*zt60 + 0.5F*x4_4;
    const float x5_5 = c4_5*zt60 + 0.5F*x4_5;
    const float x5_6 = c4_6*zt60 + 0.5F*x4_6;
    const float x5_7 = c4_7*zt60 + 0.5F*x4_7;
    const float x5_8 = c4_8*zt60 + 0.5F*x4_8;
    const float D_x5_0_0 = D_c4_0_0*zt60 + 0.5F*D_x4_0_0 - D_d4_0*zt62;
    const float D_x5_0_1 = D_c4_0_1*zt60 + 0.5F*D_x4_0_1 - D_d4_1*zt62;
    const float D_x5_0_2 = D_c4_0_2*zt60 + 0.5F*D_x4_0_2 - D_d4_2*zt62;
    const float D_x5_0_3 = D_c4_0_3*zt60 + 0.5F*D_x4_0_3 - D_d4_3*zt62;
    const float D_x5_0_4 = D_c4_0_4*zt60 + 0.5F*D_x4_0_4 - D_d4_4*zt62;
    const float D_x5_0_5 = D_c4_0_5*zt60 + 0.5F*D_x4_0_5 - D_d4_5*zt62;
    const float D_x5_0_6 = D_c4_0_6*zt60 + 0.5F*D_x4_0_6 - D_d4_6*zt62;
    const float D_x5_0_7 = D_c4_0_7*zt60 + 0.5F*D_x4_0_7 - D_d4_7*zt62;
    const float D_x5_0_8 = D_c4_0_8*zt60 + 0.5F*D_x4_0_8 - D_d4_8*zt62;
    const float D_x5_1_0 = D_c4_1_0*zt60 + 0.5F*D_x4_1_0 - D_d4_0*zt63;
    const float D_x5_1_1 = D_c4_1_1*zt60 + 0.5F*D_x4_1_1 - D_d4_1*zt63;
    const float D_x5_1_2 = D_c4_1_2*zt60 + 0.5F*D_x4_1_2 - D_d4_2*zt63;
    const float D_x5_1_3 = D_c4_1_3*zt60 + 0.5F*D_x4_1_3 - D_d4_3*zt63;
    const float D_x5_1_4 = D_c4_1_4*zt60 + 0.5F*D_x4_1_4 - D_d4_4*zt63;
    const float D_x5_1_5 = D_c4_1_5*zt60 + 0.5F*D_x4_1_5 - D_d4_5*zt63;
    const float D_x5_1_6 = D_c4_1_6*zt60 + 0.5F*D_x4_1_6 - D_d4_6*zt63;
    const float D_x5_1_7 = D_c4_1_7*zt60 + 0.5F*D_x4_1_7 - D_d4_7*zt63;
    const float D_x5_1_8 = D_c4_1_8*zt60 + 0.5F*D_x4_1_8 - D_d4_8*zt63;
    const float D_x5_2_0 = D_c4_2_0*zt60 + 0.5F*D_x4_2_0 - D_d4_0*zt64;
    const float D_x5_2_1 = D_c4_2_1*zt60 + 0.5F*D_x4_2_1 - D_d4_1*zt64;
    const float D_x5_2_2 = D_c4_2_2*zt60 + 0.5F*D_x4_2_2 - D_d4_2*zt64;
    const float D_x5_2_3 = D_c4_2_3*zt60 + 0.5F*D_x4_2_3 - D_d4_3*zt64;
    const float D_x5_2_4 = D_c4_2_4*zt60 + 0.5F*D_x4_2_4 - D_d4_4*zt64;
    const float D_x5_2_5 = D_c4_2_5*zt60 + 0.5F*D_x4_2_5 - D_d4_5*zt64;
    const float D_x5_2_6 = D_c4_2_6*zt60 + 0.5F*D_x4_2_6 - D_d4_6*zt64;
    const float D_x5_2_7 = D_c4_2_7*zt60 + 0.5F*D_x4_2_7 - D_d4_7*zt64;
    const float D_x5_2_8 = D_c4_2_8*zt60 + 0.5F*D_x4_2_8 - D_d4_8*zt64;
    const float D_x5_3_0 = D_c4_3_0*zt60 + 0.5F*D_x4_3_0 - D_d4_0*zt65;
    const float D_x5_3_1 = D_c4_3_1*zt60 + 0.5F*D_x4_3_1 - D_d4_1*zt65;
    const float D_x5_3_2 = D_c4_3_2*zt60 + 0.5F*D_x4_3_2 - D_d4_2*zt65;
    const float D_x5_3_3 = D_c4_3_3*zt60 + 0.5F*D_x4_3_3 - D_d4_3*zt65;
    const float D_x5_3_4 = D_c4_3_4*zt60 + 0.5F*D_x4_3_4 - D_d4_4*zt65;
    const float D_x5_3_5 = D_c4_3_5*zt60 + 0.5F*D_x4_3_5 - D_d4_5*zt65;
    const float D_x5_3_6 = D_c4_3_6*zt60 + 0.5F*D_x4_3_6 - D_d4_6*zt65;
    const float D_x5_3_7 = D_c4_3_7*zt60 + 0.5F*D_x4_3_7 - D_d4_7*zt65;
    const float D_x5_3_8 = D_c4_3_8*zt60 + 0.5F*D_x4_3_8 - D_d4_8*zt65;
    const float D_x5_4_0 = D_c4_4_0*zt60 + 0.5F*D_x4_4_0 - D_d4_0*zt66;
    const float D_x5_4_1 = D_c4_4_1*zt60 + 0.5F*D_x4_4_1 - D_d4_1*zt66;
    const float D_x5_4_2 = D_c4_4_2*zt60 + 0.5F*D_x4_4_2 - D_d4_2*zt66;
    const float D_x5_4_3 = D_c4_4_3*zt60 + 0.5F*D_x4_4_3 - D_d4_3*zt66;
    const float D_x5_4_4 = D_c4_4_4*zt60 + 0.5F*D_x4_4_4 - D_d4_4*zt66;
    const float D_x5_4_5 = D_c4_4_5*zt60 + 0.5F*D_x4_4_5 - D_d4_5*zt66;
    const float D_x5_4_6 = D_c4_4_6*zt60 + 0.5F*D_x4_4_6 - D_d4_6*zt66;
    const float D_x5_4_7 = D_c4_4_7*zt60 + 0.5F*D_x4_4_7 - D_d4_7*zt66;
    const float D_x5_4_8 = D_c4_4_8*zt60 + 0.5F*D_x4_4_8 - D_d4_8*zt66;
    const float D_x5_5_0 = D_c4_5_0*zt60 + 0.5F*D_x4_5_0 - D_d4_0*zt67;
    const float D_x5_5_1 = D_c4_5_1*zt60 + 0.5F*D_x4_5_1 - D_d4_1*zt67;
    const float D_x5_5_2 = D_c4_5_2*zt60 + 0.5F*D_x4_5_2 - D_d4_2*zt67;
    const float D_x5_5_3 = D_c4_5_3*zt60 + 0.5F*D_x4_5_3 - D_d4_3*zt67;
    const float D_x5_5_4 = D_c4_5_4*zt60 + 0.5F*D_x4_5_4 - D_d4_4*zt67;
    const float D_x5_5_5 = D_c4_5_5*zt60 + 0.5F*D_x4_5_5 - D_d4_5*zt67;
    const float D_x5_5_6 = D_c4_5_6*zt60 + 0.5F*D_x4_5_6 - D_d4_6*zt67;
    const float D_x5_5_7 = D_c4_5_7*zt60 + 0.5F*D_x4_5_7 - D_d4_7*zt67;
    const float D_x5_5_8 = D_c4_5_8*zt60 + 0.5F*D_x4_5_8 - D_d4_8*zt67;
    const float D_x5_6_0 = D_c4_6_0*zt60 + 0.5F*D_x4_6_0 - D_d4_0*zt68;
    const float D_x5_6_1 = D_c4_6_1*zt60 + 0.5F*D_x4_6_1 - D_d4_1*zt68;
    const float D_x5_6_2 = D_c4_6_2*zt60 + 0.5F*D_x4_6_2 - D_d4_2*zt68;
    const float D_x5_6_3 = D_c4_6_3*zt60 + 0.5F*D_x4_6_3 - D_d4_3*zt68;
    const float D_x5_6_4 = D_c4_6_4*zt60 + 0.5F*D_x4_6_4 - D_d4_4*zt68;
    const float D_x5_6_5 = D_c4_6_5*zt60 + 0.5F*D_x4_6_5 - D_d4_5*zt68;
    const float D_x5_6_6 = D_c4_6_6*zt60 + 0.5F*D_x4_6_6 - D_d4_6*zt68;
    const float D_x5_6_7 = D_c4_6_7*zt60 + 0.5F*D_x4_6_7 - D_d4_7*zt68;
    const float D_x5_6_8 = D_c4_6_8*zt60 + 0.5F*D_x4_6_8 - D_d4_8*zt68;
    const float D_x5_7_0 = D_c4_7_0*zt60 + 0.5F*D_x4_7_0 - D_d4_0*zt69;
    const float D_x5_7_1 = D_c4_7_1*zt60 + 0.5F*D_x4_7_1 - D_d4_1*zt69;
    const float D_x5_7_2 = D_c4_7_2*zt60 + 0.5F*D_x4_7_2 - D_d4_2*zt69;
    const float D_x5_7_3 = D_c4_7_3*zt60 + 0.5F*D_x4_7_3 - D_d4_3*zt69;
    const float D_x5_7_4 = D_c4_7_4*zt60 + 0.5F*D_x4_7_4 - D_d4_4*zt69;
    const float D_x5_7_5 = D_c4_7_5*zt60 + 0.5F*D_x4_7_5 - D_d4_5*zt69;
    const float D_x5_7_6 = D_c4_7_6*zt60 + 0.5F*D_x4_7_6 - D_d4_6*zt69;
    const float D_x5_7_7 = D_c4_7_7*zt60 + 0.5F*D_x4_7_7 - D_d4_7*zt69;
    const float D_x5_7_8 = D_c4_7_8*zt60 + 0.5F*D_x4_7_8 - D_d4_8*zt69;
    const float D_x5_8_0 = D_c4_8_0*zt60 + 0.5F*D_x4_8_0 - D_d4_0*zt70;
    const float D_x5_8_1 = D_c4_8_1*zt60 + 0.5F*D_x4_8_1 - D_d4_1*zt70;
    const float D_x5_8_2 = D_c4_8_2*zt60 + 0.5F*D_x4_8_2 - D_d4_2*zt70;
    const float D_x5_8_3 = D_c4_8_3*zt60 + 0.5F*D_x4_8_3 - D_d4_3*zt70;
    const float D_x5_8_4 = D_c4_8_4*zt60 + 0.5F*D_x4_8_4 - D_d4_4*zt70;
    const float D_x5_8_5 = D_c4_8_5*zt60 + 0.5F*D_x4_8_5 - D_d4_5*zt70;
    const float D_x5_8_6 = D_c4_8_6*zt60 + 0.5F*D_x4_8_6 - D_d4_6*zt70;
    const float D_x5_8_7 = D_c4_8_7*zt60 + 0.5F*D_x4_8_7 - D_d4_7*zt70;
    const float D_x5_8_8 = D_c4_8_8*zt60 + 0.5F*D_x4_8_8 - D_d4_8*zt70;
    const float c5_0 = x5_4*x5_8 - x5_5*x5_7;
    const float c5_1 = x5_5*x5_6 - x5_3*x5_8;
    const float c5_2 = x5_3*x5_7 - x5_4*x5_6;
    const float c5_3 = x5_2*x5_7 - x5_1*x5_8;
    const float c5_4 = x5_0*x5_8 - x5_2*x5_6;
    const float c5_5 = x5_1*x5_6 - x5_0*x5_7;
    const float c5_6 = x5_1*x5_5 - x5_2*x5_4;
    const float c5_7 = x5_2*x5_3 - x5_0*x5_5;
    const float c5_8 = x5_0*x5_4 - x5_1*x5_3;
    const float D_c5_0_0 = D_x5_4_0*x5_8 + D_x5_8_0*x5_4 - D_x5_5_0*x5_7 - D_x5_7_0*x5_5;
    const float D_c5_0_1 = D_x5_4_1*x5_8 + D_x5_8_1*x5_4 - D_x5_5_1*x5_7 - D_x5_7_1*x5_5;
    const float D_c5_0_2 = D_x5_4_2*x5_8 + D_x5_8_2*x5_4 - D_x5_5_2*x5_7 - D_x5_7_2*x5_5;
    const float D_c5_0_3 = D_x5_4_3*x5_8 + D_x5_8_3*x5_4 - D_x5_5_3*x5_7 - D_x5_7_3*x5_5;
    const float D_c5_0_4 = D_x5_4_4*x5_8 + D_x5_8_4*x5_4 - D_x5_5_4*x5_7 - D_x5_7_4*x5_5;
    const float D_c5_0_5 = D_x5_4_5*x5_8 + D_x5_8_5*x5_4 - D_x5_5_5*x5_7 - D_x5_7_5*x5_5;
    const float D_c5_0_6 = D_x5_4_6*x5_8 + D_x5_8_6*x5_4 - D_x5_5_6*x5_7 - D_x5_7_6*x5_5;
    const float D_c5_0_7 = D_x5_4_7*x5_8 + D_x5_8_7*x5_4 - D_x5_5_7*x5_7 - D_x5_7_7*x5_5;
    const float D_c5_0_8 = D_x5_4_8*x5_8 + D_x5_8_8*x5_4 - D_x5_5_8*x5_7 - D_x5_7_8*x5_5;
    const float D_c5_1_0 = D_x5_5_0*x5_6 + D_x5_6_0*x5_5 - D_x5_3_0*x5_8 - D_x5_8_0*x5_3;
    const float D_c5_1_1 = D_x5_5_1*x5_6 + D_x5_6_1*x5_5 - D_x5_3_1*x5_8 - D_x5_8_1*x5_3;
    const float D_c5_1_2 = D_x5_5_2*x5_6 + D_x5_6_2*x5_5 - D_x5_3_2*x5_8 - D_x5_8_2*x5_3;
    const float D_c5_1_3 = D_x5_5_3*x5_6 + D_x5_6_3*x5_5 - D_x5_3_3*x5_8 - D_x5_8_3*x5_3;
    const float D_c5_1_4 = D_x5_5_4*x5_6 + D_x5_6_4*x5_5 - D_x5_3_4*x5_8 - D_x5_8_4*x5_3;
    const float D_c5_1_5 = D_x5_5_5*x5_6 + D_x5_6_5*x5_5 - D_x5_3_5*x5_8 - D_x5_8_5*x5_3;
    const float D_c5_1_6 = D_x5_5_6*x5_6 + D_x5_6_6*x5_5 - D_x5_3_6*x5_8 - D_x5_8_6*x5_3;
    const float D_c5_1_7 = D_x5_5_7*x5_6 + D_x5_6_7*x5_5 - D_x5_3_7*x5_8 - D_x5_8_7*x5_3;
    const float D_c5_1_8 = D_x5_5_8*x5_6 + D_x5_6_8*x5_5 - D_x5_3_8*x5_8 - D_x5_8_8*x5_3;
    const float D_c5_2_0 = D_x5_3_0*x5_7 + D_x5_7_0*x5_3 - D_x5_4_0*x5_6 - D_x5_6_0*x5_4;
    const float D_c5_2_1 = D_x5_3_1*x5_7 + D_x5_7_1*x5_3 - D_x5_4_1*x5_6 - D_x5_6_1*x5_4;
    const float D_c5_2_2 = D_x5_3_2*x5_7 + D_x5_7_2*x5_3 - D_x5_4_2*x5_6 - D_x5_6_2*x5_4;
    const float D_c5_2_3 = D_x5_3_3*x5_7 + D_x5_7_3*x5_3 - D_x5_4_3*x5_6 - D_x5_6_3*x5_4;
    const float D_c5_2_4 = D_x5_3_4*x5_7 + D_x5_7_4*x5_3 - D_x5_4_4*x5_6 - D_x5_6_4*x5_4;
    const float D_c5_2_5 = D_x5_3_5*x5_7 + D_x5_7_5*x5_3 - D_x5_4_5*x5_6 - D_x5_6_5*x5_4;
    const float D_c5_2_6 = D_x5_3_6*x5_7 + D_x5_7_6*x5_3 - D_x5_4_6*x5_6 - D_x5_6_6*x5_4;
    const float D_c5_2_7 = D_x5_3_7*x5_7 + D_x5_7_7*x5_3 - D_x5_4_7*x5_6 - D_x5_6_7*x5_4;
    const float D_c5_2_8 = D_x5_3_8*x5_7 + D_x5_7_8*x5_3 - D_x5_4_8*x5_6 - D_x5_6_8*x5_4;
    const float D_c5_3_0 = D_x5_2_0*x5_7 + D_x5_7_0*x5_2 - D_x5_1_0*x5_8 - D_x5_8_0*x5_1;
    const float D_c5_3_1 = D_x5_2_1*x5_7 + D_x5_7_1*x5_2 - D_x5_1_1*x5_8 - D_x5_8_1*x5_1;
    const float D_c5_3_2 = D_x5_2_2*x5_7 + D_x5_7_2*x5_2 - D_x5_1_2*x5_8 - D_x5_8_2*x5_1;
    const float D_c5_3_3 = D_x5_2_3*x5_7 + D_x5_7_3*x5_2 - D_x5_1_3*x5_8 - D_x5_8_3*x5_1;
    const float D_c5_3_4 = D_x5_2_4*x5_7 + D_x5_7_4*x5_2 - D_x5_1_4*x5_8 - D_x5_8_4*x5_1;
    const float D_c5_3_5 = D_x5_2_5*x5_7 + D_x5_7_5*x5_2 - D_x5_1_5*x5_8 - D_x5_8_5*x5_1;
    const float D_c5_3_6 = D_x5_2_6*x5_7 + D_x5_7_6*x5_2 - D_x5_1_6*x5_8 - D_x5_8_6*x5_1;
    const float D_c5_3_7 = D_x5_2_7*x5_7 + D_x5_7_7*x5_2 - D_x5_1_7*x5_8 - D_x5_8_7*x5_1;
    const float D_c5_3_8 = D_x5_2_8*x5_7 + D_x5_7_8*x5_2 - D_x5_1_8*x5_8 - D_x5_8_8*x5_1;
    const float D_c5_4_0 = D_x5_0_0*x5_8 + D_x5_8_0*x5_0 - D_x5_2_0*x5_6 - D_x5_6_0*x5_2;
    const float D_c5_4_1 = D_x5_0_1*x5_8 + D_x5_8_1*x5_0 - D_x5_2_1*x5_6 - D_x5_6_1*x5_2;
    const float D_c5_4_2 = D_x5_0_2*x5_8 + D_x5_8_2*x5_0 - D_x5_2_2*x5_6 - D_x5_6_2*x5_2;
    const float D_c5_4_3 = D_x5_0_3*x5_8 + D_x5_8_3*x5_0 - D_x5_2_3*x5_6 - D_x5_6_3*x5_2;
    const float D_c5_4_4 = D_x5_0_4*x5_8 + D_x5_8_4*x5_0 - D_x5_2_4*x5_6 - D_x5_6_4*x5_2;
    const float D_c5_4_5 = D_x5_0_5*x5_8 + D_x5_8_5*x5_0 - D_x5_2_5*x5_6 - D_x5_6_5*x5_2;
    const float D_c5_4_6 = D_x5_0_6*x5_8 + D_x5_8_6*x5_0 - D_x5_2_6*x5_6 - D_x5_6_6*x5_2;
    const float D_c5_4_7 = D_x5_0_7*x5_8 + D_x5_8_7*x5_0 - D_x5_2_7*x5_6 - D_x5_6_7*x5_2;
    const float D_c5_4_8 = D_x5_0_8*x5_8 + D_x5_8_8*x5_0 - D_x5_2_8*x5_6 - D_x5_6_8*x5_2;
    const float D_c5_5_0 = D_x5_1_0*x5_6 + D_x5_6_0*x5_1 - D_x5_0_0*x5_7 - D_x5_7_0*x5_0;
    const float D_c5_5_1 = D_x5_1_1*x5_6 + D_x5_6_1*x5_1 - D_x5_0_1*x5_7 - D_x5_7_1*x5_0;
    const float D_c5_5_2 = D_x5_1_2*x5_6 + D_x5_6_2*x5_1 - D_x5_0_2*x5_7 - D_x5_7_2*x5_0;
    const float D_c5_5_3 = D_x5_1_3*x5_6 + D_x5_6_3*x5_1 - D_x5_0_3*x5_7 - D_x5_7_3*x5_0;
    const float D_c5_5_4 = D_x5_1_4*x5_6 + D_x5_6_4*x5_1 - D_x5_0_4*x5_7 - D_x5_7_4*x5_0;
    const float D_c5_5_5 = D_x5_1_5*x5_6 + D_x5_6_5*x5_1 - D_x5_0_5*x5_7 - D_x5_7_5*x5_0;
    const float D_c5_5_6 = D_x5_1_6*x5_6 + D_x5_6_6*x5_1 - D_x5_0_6*x5_7 - D_x5_7_6*x5_0;
    const float D_c5_5_7 = D_x5_1_7*x5_6 + D_x5_6_7*x5_1 - D_x5_0_7*x5_7 - D_x5_7_7*x5_0;
    const float D_c5_5_8 = D_x5_1_8*x5_6 + D_x5_6_8*x5_1 - D_x5_0_8*x5_7 - D_x5_7_8*x5_0;
    const float D_c5_6_0 = D_x5_1_0*x5_5 + D_x5_5_0*x5_1 - D_x5_2_0*x5_4 - D_x5_4_0*x5_2;
    const float D_c5_6_1 = D_x5_1_1*x5_5 + D_x5_5_1*x5_1 - D_x5_2_1*x5_4 - D_x5_4_1*x5_2;
    const float D_c5_6_2 = D_x5_1_2*x5_5 + D_x5_5_2*x5_1 - D_x5_2_2*x5_4 - D_x5_4_2*x5_2;
    const float D_c5_6_3 = D_x5_1_3*x5_5 + D_x5_5_3*x5_1 - D_x5_2_3*x5_4 - D_x5_4_3*x5_2;
    const float D_c5_6_4 = D_x5_1_4*x5_5 + D_x5_5_4*x5_1 - D_x5_2_4*x5_4 - D_x5_4_4*x5_2;
    const float D_c5_6_5 = D_x5_1_5*x5_5 + D_x5_5_5*x5_1 - D_x5_2_5*x5_4 - D_x5_4_5*x5_2;
    const float D_c5_6_6 = D_x5_1_6*x5_5 + D_x5_5_6*x5_1 - D_x5_2_6*x5_4 - D_x5_4_6*x5_2;
    const float D_c5_6_7 = D_x5_1_7*x5_5 + D_x5_5_7*x5_1 - D_x5_2_7*x5_4 - D_x5_4_7*x5_2;
    const float D_c5_6_8 = D_x5_1_8*x5_5 + D_x5_5_8*x5_1 - D_x5_2_8*x5_4 - D_x5_4_8*x5_2;
    const float D_c5_7_0 = D_x5_2_0*x5_3 + D_x5_3_0*x5_2 - D_x5_0_0*x5_5 - D_x5_5_0*x5_0;
    const float D_c5_7_1 = D_x5_2_1*x5_3 + D_x5_3_1*x5_2 - D_x5_0_1*x5_5 - D_x5_5_1*x5_0;
    const float D_c5_7_2 = D_x5_2_2*x5_3 + D_x5_3_2*x5_2 - D_x5_0_2*x5_5 - D_x5_5_2*x5_0;
    const float D_c5_7_3 = D_x5_2_3*x5_3 + D_x5_3_3*x5_2 - D_x5_0_3*x5_5 - D_x5_5_3*x5_0;
    const float D_c5_7_4 = D_x5_2_4*x5_3 + D_x5_3_4*x5_2 - D_x5_0_4*x5_5 - D_x5_5_4*x5_0;
    const float D_c5_7_5 = D_x5_2_5*x5_3 + D_x5_3_5*x5_2 - D_x5_0_5*x5_5 - D_x5_5_5*x5_0;
    const float D_c5_7_6 = D_x5_2_6*x5_3 + D_x5_3_6*x5_2 - D_x5_0_6*x5_5 - D_x5_5_6*x5_0;
    const float D_c5_7_7 = D_x5_2_7*x5_3 + D_x5_3_7*x5_2 - D_x5_0_7*x5_5 - D_x5_5_7*x5_0;
    const float D_c5_7_8 = D_x5_2_8*x5_3 + D_x5_3_8*x5_2 - D_x5_0_8*x5_5 - D_x5_5_8*x5_0;
    const float D_c5_8_0 = D_x5_0_0*x5_4 + D_x5_4_0*x5_0 - D_x5_1_0*x5_3 - D_x5_3_0*x5_1;
    const float D_c5_8_1 = D_x5_0_1*x5_4 + D_x5_4_1*x5_0 - D_x5_1_1*x5_3 - D_x5_3_1*x5_1;
    const float D_c5_8_2 = D_x5_0_2*x5_4 + D_x5_4_2*x5_0 - D_x5_1_2*x5_3 - D_x5_3_2*x5_1;
    const float D_c5_8_3 = D_x5_0_3*x5_4 + D_x5_4_3*x5_0 - D_x5_1_3*x5_3 - D_x5_3_3*x5_1;
    const float D_c5_8_4 = D_x5_0_4*x5_4 + D_x5_4_4*x5_0 - D_x5_1_4*x5_3 - D_x5_3_4*x5_1;
    const float D_c5_8_5 = D_x5_0_5*x5_4 + D_x5_4_5*x5_0 - D_x5_1_5*x5_3 - D_x5_3_5*x5_1;
    const float D_c5_8_6 = D_x5_0_6*x5_4 + D_x5_4_6*x5_0 - D_x5_1_6*x5_3 - D_x5_3_6*x5_1;
    const float D_c5_8_7 = D_x5_0_7*x5_4 + D_x5_4_7*x5_0 - D_x5_1_7*x5_3 - D_x5_3_7*x5_1;
    const float D_c5_8_8 = D_x5_0_8*x5_4 + D_x5_4_8*x5_0 - D_x5_1_8*x5_3 - D_x5_3_8*x5_1;
    const float d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2;
    const float zt71 = 0.5F/d5;
    const float zt72 = 0.5F/(d5*d5);
    const float zt73 = c5_0*zt72;
    const float zt74 = c5_1*zt72;
    const float zt75 = c5_2*zt72;
    const float zt76 = c5_3*zt72;
    const float zt77 = c5_4*zt72;
    const float zt78 = c5_5*zt72;
    const float zt79 = c5_6*zt72;
    const float zt80 = c5_7*zt72;
    const float zt81 = c5_8*zt72;
    const float D_d5_0 = D_c5_0_0*x5_0 + D_c5_1_0*x5_1 + D_c5_2_0*x5_2 + D_x5_0_0*c5_0 + D_x5_1_0*c5_1 + D_x5_2_0*c5_2;
    const float D_d5_1 = D_c5_0_1*x5_0 + D_c5_1_1*x5_1 + D_c5_2_1*x5_2 + D_x5_0_1*c5_0 + D_x5_1_1*c5_1 + D_x5_2_1*c5_2;
    const float D_d5_2 = D_c5_0_2*x5_0 + D_c5_1_2*x5_1 + D_c5_2_2*x5_2 + D_x5_0_2*c5_0 + D_x5_1_2*c5_1 + D_x5_2_2*c5_2;
    const float D_d5_3 = D_c5_0_3*x5_0 + D_c5_1_3*x5_1 + D_c5_2_3*x5_2 + D_x5_0_3*c5_0 + D_x5_1_3*c5_1 + D_x5_2_3*c5_2;
    const float D_d5_4 = D_c5_0_4*x5_0 + D_c5_1_4*x5_1 + D_c5_2_4*x5_2 + D_x5_0_4*c5_0 + D_x5_1_4*c5_1 + D_x5_2_4*c5_2;
    const float D_d5_5 = D_c5_0_5*x5_0 + D_c5_1_5*x5_1 + D_c5_2_5*x5_2 + D_x5_0_5*c5_0 + D_x5_1_5*c5_1 + D_x5_2_5*c5_2;
    const float D_d5_6 = D_c5_0_6*x5_0 + D_c5_1_6*x5_1 + D_c5_2_6*x5_2 + D_x5_0_6*c5_0 + D_x5_1_6*c5_1 + D_x5_2_6*c5_2;
    const float D_d5_7 = D_c5_0_7*x5_0 + D_c5_1_7*x5_1 + D_c5_2_7*x5_2 + D_x5_0_7*c5_0 + D_x5_1_7*c5_1 + D_x5_2_7*c5_2;
    const float D_d5_8 = D_c5_0_8*x5_0 + D_c5_1_8*x5_1 + D_c5_2_8*x5_2 + D_x5_0_8*c5_0 + D_x5_1_8*c5_1 + D_x5_2_8*c5_2;
    const float x6_0 = c5_0*zt71 + 0.5F*x5_0;
    const float x6_1 = c5_1*zt71 + 0.5F*x5_1;
    const float x6_2 = c5_2*zt71 + 0.5F*x5_2;
    const float x6_3 = c5_3*zt71 + 0.5F*x5_3;
    const float x6_4 = c5_4*zt71 + 0.5F*x5_4;
    const float x6_5 = c5_5*zt71 + 0.5F*x5_5;
    const float x6_6 = c5_6*zt71 + 0.5F*x5_6;
    const float x6_7 = c5_7*zt71 + 0.5F*x5_7;
    const float x6_8 = c5_8*zt71 + 0.5F*x5_8;
    const float D_x6_0_0 = D_c5_0_0*zt71 + 0.5F*D_x5_0_0 - D_d5_0*zt73;
    const float D_x6_0_1 = D_c5_0_1*zt71 + 0.5F*D_x5_0_1 - D_d5_1*zt73;
    const float D_x6_0_2 = D_c5_0_2*zt71 + 0.5F*D_x5_0_2 - D_d5_2*zt73;
    const float D_x6_0_3 = D_c5_0_3*zt71 + 0.5F*D_x5_0_3 - D_d5_3*zt73;
    const float D_x6_0_4 = D_c5_0_4*zt71 + 0.5F*D_x5_0_4 - D_d5_4*zt73;
    const float D_x6_0_5 = D_c5_0_5*zt71 + 0.5F*D_x5_0_5 - D_d5_5*zt73;
    const float D_x6_0_6 = D_c5_0_6*zt71 + 0.5F*D_x5_0_6 - D_d5_6*zt73;
    const float D_x6_0_7 = D_c5_0_7*zt71 + 0.5F*D_x5_0_7 - D_d5_7*zt73;
    const float D_x6_0_8 = D_c5_0_8*zt71 + 0.5F*D_x5_0_8 - D_d5_8*zt73;
    const float D_x6_1_0 = D_c5_1_0*zt71 + 0.5F*D_x5_1_0 - D_d5_0*zt74;
    const float D_x6_1_1 = D_c5_1_1*zt71 + 0.5F*D_x5_1_1 - D_d5_1*zt74;
    const float D_x6_1_2 = D_c5_1_2*zt71 + 0.5F*D_x5_1_2 - D_d5_2*zt74;
    const float D_x6_1_3 = D_c5_1_3*zt71 + 0.5F*D_x5_1_3 - D_d5_3*zt74;
    const float D_x6_1_4 = D_c5_1_4*zt71 + 0.5F*D_x5_1_4 - D_d5_4*zt74;
    const float D_x6_1_5 = D_c5_1_5*zt71 + 0.5F*D_x5_1_5 - D_d5_5*zt74;
    const float D_x6_1_6 = D_c5_1_6*zt71 + 0.5F*D_x5_1_6 - D_d5_6*zt74;
    const float D_x6_1_7 = D_c5_1_7*zt71 + 0.5F*D_x5_1_7 - D_d5_7*zt74;
    const float D_x6_1_8 = D_c5_1_8*zt71 + 0.5F*D_x5_1_8 - D_d5_8*zt74;
    const float D_x6_2_0 = D_c5_2_0*zt71 + 0.5F*D_x5_2_0 - D_d5_0*zt75;
    const float D_x6_2_1 = D_c5_2_1*zt71 + 0.5F*D_x5_2_1 - D_d5_1*zt75;
    const float D_x6_2_2 = D_c5_2_2*zt71 + 0.5F*D_x5_2_2 - D_d5_2*zt75;
    const float D_x6_2_3 = D_c5_2_3*zt71 + 0.5F*D_x5_2_3 - D_d5_3*zt75;
    const float D_x6_2_4 = D_c5_2_4*zt71 + 0.5F*D_x5_2_4 - D_d5_4*zt75;
    const float D_x6_2_5 = D_c5_2_5*zt71 + 0.5F*D_x5_2_5 - D_d5_5*zt75;
    const float D_x6_2_6 = D_c5_2_6*zt71 + 0.5F*D_x5_2_6 - D_d5_6*zt75;
    const float D_x6_2_7 = D_c5_2_7*zt71 + 0.5F*D_x5_2_7 - D_d5_7*zt75;
    const float D_x6_2_8 = D_c5_2_8*zt71 + 0.5F*D_x5_2_8 - D_d5_8*zt75;
    const float D_x6_3_0 = D_c5_3_0*zt71 + 0.5F*D_x5_3_0 - D_d5_0*zt76;
    const float D_x6_3_1 = D_c5_3_1*zt71 + 0.5F*D_x5_3_1 - D_d5_1*zt76;
    const float D_x6_3_2 = D_c5_3_2*zt71 + 0.5F*D_x5_3_2 - D_d5_2*zt76;
    const float D_x6_3_3 = D_c5_3_3*zt71 + 0.5F*D_x5_3_3 - D_d5_3*zt76;
    const float D_x6_3_4 = D_c5_3_4*zt71 + 0.5F*D_x5_3_4 - D_d5_4*zt76;
    const float D_x6_3_5 = D_c5_3_5*zt71 + 0.5F*D_x5_3_5 - D_d5_5*zt76;
    const float D_x6_3_6 = D_c5_3_6*zt71 + 0.5F*D_x5_3_6 - D_d5_6*zt76;
    const float D_x6_3_7 = D_c5_3_7*zt71 + 0.5F*D_x5_3_7 - D_d5_7*zt76;
    const float D_x6_3_8 = D_c5_3_8*zt71 + 0.5F*D_x5_3_8 - D_d5_8*zt76;
    const float D_x6_4_0 = D_c5_4_0*zt71 + 0.5F*D_x5_4_0 - D_d5_0*zt77;
    const float D_x6_4_1 = D_c5_4_1*zt71 + 0.5F*D_x5_4_1 - D_d5_1*zt77;
    const float D_x6_4_2 = D_c5_4_2*zt71 + 0.5F*D_x5_4_2 - D_d5_2*zt77;
    const float D_x6_4_3 = D_c5_4_3*zt71 + 0.5F*D_x5_4_3 - D_d5_3*zt77;
    const float D_x6_4_4 = D_c5_4_4*zt71 + 0.5F*D_x5_4_4 - D_d5_4*zt77;
    const float D_x6_4_5 = D_c5_4_5*zt71 + 0.5F*D_x5_4_5 - D_d5_5*zt77;
    const float D_x6_4_6 = D_c5_4_6*zt71 + 0.5F*D_x5_4_6 - D_d5_6*zt77;
    const float D_x6_4_7 = D_c5_4_7*zt71 + 0.5F*D_x5_4_7 - D_d5_7*zt77;
    const float D_x6_4_8 = D_c5_4_8*zt71 + 0.5F*D_x5_4_8 - D_d5_8*zt77;
    const float D_x6_5_0 = D_c5_5_0*zt71 + 0.5F*D_x5_5_0 - D_d5_0*zt78;
    const float D_x6_5_1 = D_c5_5_1*zt71 + 0.5F*D_x5_5_1 - D_d5_1*zt78;
    const float D_x6_5_2 = D_c5_5_2*zt71 + 0.5F*D_x5_5_2 - D_d5_2*zt78;
    const float D_x6_5_3 = D_c5_5_3*zt71 + 0.5F*D_x5_5_3 - D_d5_3*zt78;
    const float D_x6_5_4 = D_c5_5_4*zt71 + 0.5F*D_x5_5_4 - D_d5_4*zt78;
    const float D_x6_5_5 = D_c5_5_5*zt71 + 0.5F*D_x5_5_5 - D_d5_5*zt78;
    const float D_x6_5_6 = D_c5_5_6*zt71 + 0.5F*D_x5_5_6 - D_d5_6*zt78;
    const float D_x6_5_7 = D_c5_5_7*zt71 + 0.5F*D_x5_5_7 - D_d5_7*zt78;
    const float D_x6_5_8 = D_c5_5_8*zt71 + 0.5F*D_x5_5_8 - D_d5_8*zt78;
    const float D_x6_6_0 = D_c5_6_0*zt71 + 0.5F*D_x5_6_0 - D_d5_0*zt79;
    const float D_x6_6_1 = D_c5_6_1*zt71 + 0.5F*D_x5_6_1 - D_d5_1*zt79;
    const float D_x6_6_2 = D_c5_6_2*zt71 + 0.5F*D_x5_6_2 - D_d5_2*zt79;
    const float D_x6_6_3 = D_c5_6_3*zt71 + 0.5F*D_x5_6_3 - D_d5_3*zt79;
    const float D_x6_6_4 = D_c5_6_4*zt71 + 0.5F*D_x5_6_4 - D_d5_4*zt79;
    const float D_x6_6_5 = D_c5_6_5*zt71 + 0.5F*D_x5_6_5 - D_d5_5*zt79;
    const float D_x6_6_6 = D_c5_6_6*zt71 + 0.5F*D_x5_6_6 - D_d5_6*zt79;
    const float D_x6_6_7 = D_c5_6_7*zt71 + 0.5F*D_x5_6_7 - D_d5_7*zt79;
    const float D_x6_6_8 = D_c5_6_8*zt71 + 0.5F*D_x5_6_8 - D_d5_8*zt79;
    const float D_x6_7_0 = D_c5_7_0*zt71 + 0.5F*D_x5_7_0 - D_d5_0*zt80;
    const float D_x6_7_1 = D_c5_7_1*zt71 + 0.5F*D_x5_7_1 - D_d5_1*zt80;
    const float D_x6_7_2 = D_c5_7_2*zt71 + 0.5F*D_x5_7_2 - D_d5_2*zt80;
    const float D_x6_7_3 = D_c5_7_3*zt71 + 0.5F*D_x5_7_3 - D_d5_3*zt80;
    const float D_x6_7_4 = D_c5_7_4*zt71 + 0.5F*D_x5_7_4 - D_d5_4*zt80;
    const float D_x6_7_5 = D_c5_7_5*zt71 + 0.5F*D_x5_7_5 - D_d5_5*zt80;
    const float D_x6_7_6 = D_c5_7_6*zt71 + 0.5F*D_x5_7_6 - D_d5_6*zt80;
    const float D_x6_7_7 = D_c5_7_7*zt71 + 0.5F*D_x5_7_7 - D_d5_7*zt80;
    const float D_x6_7_8 = D_c5_7_8*zt71 + 0.5F*D_x5_7_8 - D_d5_8*zt80;
    const float D_x6_8_0 = D_c5_8_0*zt71 + 0.5F*D_x5_8_0 - D_d5_0*zt81;
    const float D_x6_8_1 = D_c5_8_1*zt71 + 0.5F*D_x5_8_1 - D_d5_1*zt81;
    const float D_x6_8_2 = D_c5_8_2*zt71 + 0.5F*D_x5_8_2 - D_d5_2*zt81;
    const float D_x6_8_3 = D_c5_8_3*zt71 + 0.5F*D_x5_8_3 - D_d5_3*zt81;
    const float D_x6_8_4 = D_c5_8_4*zt71 + 0.5F*D_x5_8_4 - D_d5_4*zt81;
    const float D_x6_8_5 = D_c5_8_5*zt71 + 0.5F*D_x5_8_5 - D_d5_5*zt81;
    const float D_x6_8_6 = D_c5_8_6*zt71 + 0.5F*D_x5_8_6 - D_d5_6*zt81;
    const float D_x6_8_7 = D_c5_8_7*zt71 + 0.5F*D_x5_8_7 - D_d5_7*zt81;
    const float D_x6_8_8 = D_c5_8_8*zt71 + 0.5F*D_x5_8_8 - D_d5_8*zt81;
    const float c6_0 = x6_4*x6_8 - x6_5*x6_7;
    const float c6_1 = x6_5*x6_6 - x6_3*x6_8;
    const float c6_2 = x6_3*x6_7 - x6_4*x6_6;
    const float c6_3 = x6_2*x6_7 - x6_1*x6_8;
    const float c6_4 = x6_0*x6_8 - x6_2*x6_6;
    const float c6_5 = x6_1*x6_6 - x6_0*x6_7;
    const float c6_6 = x6_1*x6_5 - x6_2*x6_4;
    const float c6_7 = x6_2*x6_3 - x6_0*x6_5;
    const float c6_8 = x6_0*x6_4 - x6_1*x6_3;
    const float D_c6_0_0 = D_x6_4_0*x6_8 + D_x6_8_0*x6_4 - D_x6_5_0*x6_7 - D_x6_7_0*x6_5;
    const float D_c6_0_1 = D_x6_4_1*x6_8 + D_x6_8_1*x6_4 - D_x6_5_1*x6_7 - D_x6_7_1*x6_5;
    const float D_c6_0_2 = D_x6_4_2*x6_8 + D_x6_8_2*x6_4 - D_x6_5_2*x6_7 - D_x6_7_2*x6_5;
    const float D_c6_0_3 = D_x6_4_3*x6_8 + D_x6_8_3*x6_4 - D_x6_5_3*x6_7 - D_x6_7_3*x6_5;
    const float D_c6_0_4 = D_x6_4_4*x6_8 + D_x6_8_4*x6_4 - D_x6_5_4*x6_7 - D_x6_7_4*x6_5;
    const float D_c6_0_5 = D_x6_4_5*x6_8 + D_x6_8_5*x6_4 - D_x6_5_5*x6_7 - D_x6_7_5*x6_5;
    const float D_c6_0_6 = D_x6_4_6*x6_8 + D_x6_8_6*x6_4 - D_x6_5_6*x6_7 - D_x6_7_6*x6_5;
    const float D_c6_0_7 = D_x6_4_7*x6_8 + D_x6_8_7*x6_4 - D_x6_5_7*x6_7 - D_x6_7_7*x6_5;
    const float D_c6_0_8 = D_x6_4_8*x6_8 + D_x6_8_8*x6_4 - D_x6_5_8*x6_7 - D_x6_7_8*x6_5;
    const float D_c6_1_0 = D_x6_5_0*x6_6 + D_x6_6_0*x6_5 - D_x6_3_0*x6_8 - D_x6_8_0*x6_3;
    const float D_c6_1_1 = D_x6_5_1*x6_6 + D_x6_6_1*x6_5 - D_x6_3_1*x6_8 - D_x6_8_1*x6_3;
    const float D_c6_1_2 = D_x6_5_2*x6_6 + D_x6_6_2*x6_5 - D_x6_3_2*x6_8 - D_x6_8_2*x6_3;
    const float D_c6_1_3 = D_x6_5_3*x6_6 + D_x6_6_3*x6_5 - D_x6_3_3*x6_8 - D_x6_8_3*x6_3;
    const float D_c6_1_4 = D_x6_5_4*x6_6 + D_x6_6_4*x6_5 - D_x6_3_4*x6_8 - D_x6_8_4*x6_3;
    const float D_c6_1_5 = D_x6_5_5*x6_6 + D_x6_6_5*x6_5 - D_x6_3_5*x6_8 - D_x6_8_5*x6_3;
    const float D_c6_1_6 = D_x6_5_6*x6_6 + D_x6_6_6*x6_5 - D_x6_3_6*x6_8 - D_x6_8_6*x6_3;
    const float D_c6_1_7 = D_x6_5_7*x6_6 + D_x6_6_7*x6_5 - D_x6_3_7*x6_8 - D_x6_8_7*x6_3;
    const float D_c6_1_8 = D_x6_5_8*x6_6 + D_x6_6_8*x6_5 - D_x6_3_8*x6_8 - D_x6_8_8*x6_3;
    const float D_c6_2_0 = D_x6_3_0*x6_7 + D_x6_7_0*x6_3 - D_x6_4_0*x6_6 - D_x6_6_0*x6_4;
    const float D_c6_2_1 = D_x6_3_1*x6_7 + D_x6_7_1*x6_3 - D_x6_4_1*x6_6 - D_x6_6_1*x6_4;
    const float D_c6_2_2 = D_x6_3_2*x6_7 + D_x6_7_2*x6_3 - D_x6_4_2*x6_6 - D_x6_6_2*x6_4;
    const float D_c6_2_3 = D_x6_3_3*x6_7 + D_x6_7_3*x6_3 - D_x6_4_3*x6_6 - D_x6_6_3*x6_4;
    const float D_c6_2_4 = D_x6_3_4*x6_7 + D_x6_7_4*x6_3 - D_x6_4_4*x6_6 - D_x6_6_4*x6_4;
    const float D_c6_2_5 = D_x6_3_5*x6_7 + D_x6_7_5*x6_3 - D_x6_4_5*x6_6 - D_x6_6_5*x6_4;
    const float D_c6_2_6 = D_x6_3_6*x6_7 + D_x6_7_6*x6_3 - D_x6_4_6*x6_6 - D_x6_6_6*x6_4;
    const float D_c6_2_7 = D_x6_3_7*x6_7 + D_x6_7_7*x6_3 - D_x6_4_7*x6_6 - D_x6_6_7*x6_4;
    const float D_c6_2_8 = D_x6_3_8*x6_7 + D_x6_7_8*x6_3 - D_x6_4_8*x6_6 - D_x6_6_8*x6_4;
    const float D_c6_3_0 = D_x6_2_0*x6_7 + D_x6_7_0*x6_2 - D_x6_1_0*x6_8 - D_x6_8_0*x6_1;
    const float D_c6_3_1 = D_x6_2_1*x6_7 + D_x6_7_1*x6_2 - D_x6_1_1*x6_8 - D_x6_8_1*x6_1;
    const float D_c6_3_2 = D_x6_2_2*x6_7 + D_x6_7_2*x6_2 - D_x6_1_2*x6_8 - D_x6_8_2*x6_1;
    const float D_c6_3_3 = D_x6_2_3*x6_7 + D_x6_7_3*x6_2 - D_x6_1_3*x6_8 - D_x6_8_3*x6_1;
    const float D_c6_3_4 = D_x6_2_4*x6_7 + D_x6_7_4*x6_2 - D_x6_1_4*x6_8 - D_x6_8_4*x6_1;
    const float D_c6_3_5 = D_x6_2_5*x6_7 + D_x6_7_5*x6_2 - D_x6_1_5*x6_8 - D_x6_8_5*x6_1;
    const float D_c6_3_6 = D_x6_2_6*x6_7 + D_x6_7_6*x6_2 - D_x6_1_6*x6_8 - D_x6_8_6*x6_1;
    const float D_c6_3_7 = D_x6_2_7*x6_7 + D_x6_7_7*x6_2 - D_x6_1_7*x6_8 - D_x6_8_7*x6_1;
    const float D_c6_3_8 = D_x6_2_8*x6_7 + D_x6_7_8*x6_2 - D_x6_1_8*x6_8 - D_x6_8_8*x6_1;
    const float D_c6_4_0 = D_x6_0_0*x6_8 + D_x6_8_0*x6_0 - D_x6_2_0*x6_6 - D_x6_6_0*x6_2;
    const float D_c6_4_1 = D_x6_0_1*x6_8 + D_x6_8_1*x6_0 - D_x6_2_1*x6_6 - D_x6_6_1*x6_2;
    const float D_c6_4_2 = D_x6_0_2*x6_8 + D_x6_8_2*x6_0 - D_x6_2_2*x6_6 - D_x6_6_2*x6_2;
    const float D_c6_4_3 = D_x6_0_3*x6_8 + D_x6_8_3*x6_0 - D_x6_2_3*x6_6 - D_x6_6_3*x6_2;
    const float D_c6_4_4 = D_x6_0_4*x6_8 + D_x6_8_4*x6_0 - D_x6_2_4*x6_6 - D_x6_6_4*x6_2;
    const float D_c6_4_5 = D_x6_0_5*x6_8 + D_x6_8_5*x6_0 - D_x6_2_5*x6_6 - D_x6_6_5*x6_2;
    const float D_c6_4_6 = D_x6_0_6*x6_8 + D_x6_8_6*x6_0 - D_x6_2_6*x6_6 - D_x6_6_6*x6_2;
    const float D_c6_4_7 = D_x6_0_7*x6_8 + D_x6_8_7*x6_0 - D_x6_2_7*x6_6 - D_x6_6_7*x6_2;
    const float D_c6_4_8 = D_x6_0_8*x6_8 + D_x6_8_8*x6_0 - D_x6_2_8*x6_6 - D_x6_6_8*x6_2;
    const float D_c6_5_0 = D_x6_1_0*x6_6 + D_x6_6_0*x6_1 - D_x6_0_0*x6_7 - D_x6_7_0*x6_0;
    const float D_c6_5_1 = D_x6_1_1*x6_6 + D_x6_6_1*x6_1 - D_x6_0_1*x6_7 - D_x6_7_1*x6_0;
    const float D_c6_5_2 = D_x6_1_2*x6_6 + D_x6_6_2*x6_1 - D_x6_0_2*x6_7 - D_x6_7_2*x6_0;
    const float D_c6_5_3 = D_x6_1_3*x6_6 + D_x6_6_3*x6_1 - D_x6_0_3*x6_7 - D_x6_7_3*x6_0;
    const float D_c6_5_4 = D_x6_1_4*x6_6 + D_x6_6_4*x6_1 - D_x6_0_4*x6_7 - D_x6_7_4*x6_0;
    const float D_c6_5_5 = D_x6_1_5*x6_6 + D_x6_6_5*x6_1 - D_x6_0_5*x6_7 - D_x6_7_5*x6_0;
    const float D_c6_5_6 = D_x6_1_6*x6_6 + D_x6_6_6*x6_1 - D_x6_0_6*x6_7 - D_x6_7_6*x6_0;
    const float D_c6_5_7 = D_x6_1_7*x6_6 + D_x6_6_7*x6_1 - D_x6_0_7*x6_7 - D_x6_7_7*x6_0;
    const float D_c6_5_8 = D_x6_1_8*x6_6 + D_x6_6_8*x6_1 - D_x6_0_8*x6_7 - D_x6_7_8*x6_0;
    const float D_c6_6_0 = D_x6_1_0*x6_5 + D_x6_5_0*x6_1 - D_x6_2_0*x6_4 - D_x6_4_0*x6_2;
    const float D_c6_6_1 = D_x6_1_1*x6_5 + D_x6_5_1*x6_1 - D_x6_2_1*x6_4 - D_x6_4_1*x6_2;
    const float D_c6_6_2 = D_x6_1_2*x6_5 + D_x6_5_2*x6_1 - D_x6_2_2*x6_4 - D_x6_4_2*x6_2;
    const float D_c6_6_3 = D_x6_1_3*x6_5 + D_x6_5_3*x6_1 - D_x6_2_3*x6_4 - D_x6_4_3*x6_2;
    const float D_c6_6_4 = D_x6_1_4*x6_5 + D_x6_5_4*x6_1 - D_x6_2_4*x6_4 - D_x6_4_4*x6_2;
    const float D_c6_6_5 = D_x6_1_5*x6_5 + D_x6_5_5*x6_1 - D_x6_2_5*x6_4 - D_x6_4_5*x6_2;
    const float D_c6_6_6 = D_x6_1_6*x6_5 + D_x6_5_6*x6_1 - D_x6_2_6*x6_4 - D_x6_4_6*x6_2;
    const float D_c6_6_7 = D_x6_1_7*x6_5 + D_x6_5_7*x6_1 - D_x6_2_7*x6_4 - D_x6_4_7*x6_2;
    const float D_c6_6_8 = D_x6_1_8*x6_5 + D_x6_5_8*x6_1 - D_x6_2_8*x6_4 - D_x6_4_8*x6_2;
    const float D_c6_7_0 = D_x6_2_0*x6_3 + D_x6_3_0*x6_2 - D_x6_0_0*x6_5 - D_x6_5_0*x6_0;
    const float D_c6_7_1 = D_x6_2_1*x6_3 + D_x6_3_1*x6_2 - D_x6_0_1*x6_5 - D_x6_5_1*x6_0;
    const float D_c6_7_2 = D_x6_2_2*x6_3 + D_x6_3_2*x6_2 - D_x6_0_2*x6_5 - D_x6_5_2*x6_0;
    const float D_c6_7_3 = D_x6_2_3*x6_3 + D_x6_3_3*x6_2 - D_x6_0_3*x6_5 - D_x6_5_3*x6_0;
    const float D_c6_7_4 = D_x6_2_4*x6_3 + D_x6_3_4*x6_2 - D_x6_0_4*x6_5 - D_x6_5_4*x6_0;
    const float D_c6_7_5 = D_x6_2_5*x6_3 + D_x6_3_5*x6_2 - D_x6_0_5*x6_5 - D_x6_5_5*x6_0;
    const float D_c6_7_6 = D_x6_2_6*x6_3 + D_x6_3_6*x6_2 - D_x6_0_6*x6_5 - D_x6_5_6*x6_0;
    const float D_c6_7_7 = D_x6_2_7*x6_3 + D_x6_3_7*x6_2 - D_x6_0_7*x6_5 - D_x6_5_7*x6_0;
    const float D_c6_7_8 = D_x6_2_8*x6_3 + D_x6_3_8*x6_2 - D_x6_0_8*x6_5 - D_x6_5_8*x6_0;
    const float D_c6_8_0 = D_x6_0_0*x6_4 + D_x6_4_0*x6_0 - D_x6_1_0*x6_3 - D_x6_3_0*x6_1;
    const float D_c6_8_1 = D_x6_0_1*x6_4 + D_x6_4_1*x6_0 - D_x6_1_1*x6_3 - D_x6_3_1*x6_1;
    const float D_c6_8_2 = D_x6_0_2*x6_4 + D_x6_4_2*x6_0 - D_x6_1_2*x6_3 - D_x6_3_2*x6_1;
    const float D_c6_8_3 = D_x6_0_3*x6_4 + D_x6_4_3*x6_0 - D_x6_1_3*x6_3 - D_x6_3_3*x6_1;
    const float D_c6_8_4 = D_x6_0_4*x6_4 + D_x6_4_4*x6_0 - D_x6_1_4*x6_3 - D_x6_3_4*x6_1;
    const float D_c6_8_5 = D_x6_0_5*x6_4 + D_x6_4_5*x6_0 - D_x6_1_5*x6_3 - D_x6_3_5*x6_1;
    const float D_c6_8_6 = D_x6_0_6*x6_4 + D_x6_4_6*x6_0 - D_x6_1_6*x6_3 - D_x6_3_6*x6_1;
    const float D_c6_8_7 = D_x6_0_7*x6_4 + D_x6_4_7*x6_0 - D_x6_1_7*x6_3 - D_x6_3_7*x6_1;
    const float D_c6_8_8 = D_x6_0_8*x6_4 + D_x6_4_8*x6_0 - D_x6_1_8*x6_3 - D_x6_3_8*x6_1;
    const float d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2;
    const float zt82 = 0.5F/d6;
    const float zt83 = 0.5F/(d6*d6);
    const float zt84 = c6_0*zt83;
    const float zt85 = c6_1*zt83;
    const float zt86 = c6_2*zt83;
    const float zt87 = c6_3*zt83;
    const float zt88 = c6_4*zt83;
    const float zt89 = c6_5*zt83;
    const float zt90 = c6_6*zt83;
    const float zt91 = c6_7*zt83;
    const float zt92 = c6_8*zt83;
    const float D_d6_0 = D_c6_0_0*x6_0 + D_c6_1_0*x6_1 + D_c6_2_0*x6_2 + D_x6_0_0*c6_0 + D_x6_1_0*c6_1 + D_x6_2_0*c6_2;
    const float D_d6_1 = D_c6_0_1*x6_0 + D_c6_1_1*x6_1 + D_c6_2_1*x6_2 + D_x6_0_1*c6_0 + D_x6_1_1*c6_1 + D_x6_2_1*c6_2;
    const float D_d6_2 = D_c6_0_2*x6_0 + D_c6_1_2*x6_1 + D_c6_2_2*x6_2 + D_x6_0_2*c6_0 + D_x6_1_2*c6_1 + D_x6_2_2*c6_2;
    const float D_d6_3 = D_c6_0_3*x6_0 + D_c6_1_3*x6_1 + D_c6_2_3*x6_2 + D_x6_0_3*c6_0 + D_x6_1_3*c6_1 + D_x6_2_3*c6_2;
    const float D_d6_4 = D_c6_0_4*x6_0 + D_c6_1_4*x6_1 + D_c6_2_4*x6_2 + D_x6_0_4*c6_0 + D_x6_1_4*c6_1 + D_x6_2_4*c6_2;
    const float D_d6_5 = D_c6_0_5*x6_0 + D_c6_1_5*x6_1 + D_c6_2_5*x6_2 + D_x6_0_5*c6_0 + D_x6_1_5*c6_1 + D_x6_2_5*c6_2;
    const float D_d6_6 = D_c6_0_6*x6_0 + D_c6_1_6*x6_1 + D_c6_2_6*x6_2 + D_x6_0_6*c6_0 + D_x6_1_6*c6_1 + D_x6_2_6*c6_2;
    const float D_d6_7 = D_c6_0_7*x6_0 + D_c6_1_7*x6_1 + D_c6_2_7*x6_2 + D_x6_0_7*c6_0 + D_x6_1_7*c6_1 + D_x6_2_7*c6_2;
    const float D_d6_8 = D_c6_0_8*x6_0 + D_c6_1_8*x6_1 + D_c6_2_8*x6_2 + D_x6_0_8*c6_0 + D_x6_1_8*c6_1 + D_x6_2_8*c6_2;
    const float x7_0 = c6_0*zt82 + 0.5F*x6_0;
    const float x7_1 = c6_1*zt82 + 0.5F*x6_1;
    const float x7_2 = c6_2*zt82 + 0.5F*x6_2;
    const float x7_3 = c6_3*zt82 + 0.5F*x6_3;
    const float x7_4 = c6_4*zt82 + 0.5F*x6_4;
    const float x7_5 = c6_5*zt82 + 0.5F*x6_5;
    const float x7_6 = c6_6*zt82 + 0.5F*x6_6;
    const float x7_7 = c6_7*zt82 + 0.5F*x6_7;
    const float x7_8 = c6_8*zt82 + 0.5F*x6_8;
    const float D_x7_0_0 = D_c6_0_0*zt82 + 0.5F*D_x6_0_0 - D_d6_0*zt84;
    const float D_x7_0_1 = D_c6_0_1*zt82 + 0.5F*D_x6_0_1 - D_d6_1*zt84;
    const float D_x7_0_2 = D_c6_0_2*zt82 + 0.5F*D_x6_0_2 - D_d6_2*zt84;
    const float D_x7_0_3 = D_c6_0_3*zt82 + 0.5F*D_x6_0_3 - D_d6_3*zt84;
    const float D_x7_0_4 = D_c6_0_4*zt82 + 0.5F*D_x6_0_4 - D_d6_4*zt84;
    const float D_x7_0_5 = D_c6_0_5*zt82 + 0.5F*D_x6_0_5 - D_d6_5*zt84;
    const float D_x7_0_6 = D_c6_0_6*zt82 + 0.5F*D_x6_0_6 - D_d6_6*zt84;
    const float D_x7_0_7 = D_c6_0_7*zt82 + 0.5F*D_x6_0_7 - D_d6_7*zt84;
    const float D_x7_0_8 = D_c6_0_8*zt82 + 0.5F*D_x6_0_8 - D_d6_8*zt84;
    const float D_x7_1_0 = D_c6_1_0*zt82 + 0.5F*D_x6_1_0 - D_d6_0*zt85;
    const float D_x7_1_1 = D_c6_1_1*zt82 + 0.5F*D_x6_1_1 - D_d6_1*zt85;
    const float D_x7_1_2 = D_c6_1_2*zt82 + 0.5F*D_x6_1_2 - D_d6_2*zt85;
    const float D_x7_1_3 = D_c6_1_3*zt82 + 0.5F*D_x6_1_3 - D_d6_3*zt85;
    const float D_x7_1_4 = D_c6_1_4*zt82 + 0.5F*D_x6_1_4 - D_d6_4*zt85;
    const float D_x7_1_5 = D_c6_1_5*zt82 + 0.5F*D_x6_1_5 - D_d6_5*zt85;
    const float D_x7_1_6 = D_c6_1_6*zt82 + 0.5F*D_x6_1_6 - D_d6_6*zt85;
    const float D_x7_1_7 = D_c6_1_7*zt82 + 0.5F*D_x6_1_7 - D_d6_7*zt85;
    const float D_x7_1_8 = D_c6_1_8*zt82 + 0.5F*D_x6_1_8 - D_d6_8*zt85;
    const float D_x7_2_0 = D_c6_2_0*zt82 + 0.5F*D_x6_2_0 - D_d6_0*zt86;
    const float D_x7_2_1 = D_c6_2_1*zt82 + 0.5F*D_x6_2_1 - D_d6_1*zt86;
    const float D_x7_2_2 = D_c6_2_2*zt82 + 0.5F*D_x6_2_2 - D_d6_2*zt86;
    const float D_x7_2_3 = D_c6_2_3*zt82 + 0.5F*D_x6_2_3 - D_d6_3*zt86;
    const float D_x7_2_4 = D_c6_2_4*zt82 + 0.5F*D_x6_2_4 - D_d6_4*zt86;
    const float D_x7_2_5 = D_c6_2_5*zt82 + 0.5F*D_x6_2_5 - D_d6_5*zt86;
    const float D_x7_2_6 = D_c6_2_6*zt82 + 0.5F*D_x6_2_6 - D_d6_6*zt86;
    const float D_x7_2_7 = D_c6_2_7*zt82 + 0.5F*D_x6_2_7 - D_d6_7*zt86;
    const float D_x7_2_8 = D_c6_2_8*zt82 + 0.5F*D_x6_2_8 - D_d6_8*zt86;
    const float D_x7_3_0 = D_c6_3_0*zt82 + 0.5F*D_x6_3_0 - D_d6_0*zt87;
    const float D_x7_3_1 = D_c6_3_1*zt82 + 0.5F*D_x6_3_1 - D_d6_1*zt87;
    const float D_x7_3_2 = D_c6_3_2*zt82 + 0.5F*D_x6_3_2 - D_d6_2*zt87;
    const float D_x7_3_3 = D_c6_3_3*zt82 + 0.5F*D_x6_3_3 - D_d6_3*zt87;
    const float D_x7_3_4 = D_c6_3_4*zt82 + 0.5F*D_x6_3_4 - D_d6_4*zt87;
    const float D_x7_3_5 = D_c6_3_5*zt82 + 0.5F*D_x6_3_5 - D_d6_5*zt87;
    const float D_x7_3_6 = D_c6_3_6*zt82 + 0.5F*D_x6_3_6 - D_d6_6*zt87;
    const float D_x7_3_7 = D_c6_3_7*zt82 + 0.5F*D_x6_3_7 - D_d6_7*zt87;
    const float D_x7_3_8 = D_c6_3_8*zt82 + 0.5F*D_x6_3_8 - D_d6_8*zt87;
    const float D_x7_4_0 = D_c6_4_0*zt82 + 0.5F*D_x6_4_0 - D_d6_0*zt88;
    const float D_x7_4_1 = D_c6_4_1*zt82 + 0.5F*D_x6_4_1 - D_d6_1*zt88;
    const float D_x7_4_2 = D_c6_4_2*zt82 + 0.5F*D_x6_4_2 - D_d6_2*zt88;
    const float D_x7_4_3 = D_c6_4_3*zt82 + 0.5F*D_x6_4_3 - D_d6_3*zt88;
    const float D_x7_4_4 = D_c6_4_4*zt82 + 0.5F*D_x6_4_4 - D_d6_4*zt88;
    const float D_x7_4_5 = D_c6_4_5*zt82 + 0.5F*D_x6_4_5 - D_d6_5*zt88;
    const float D_x7_4_6 = D_c6_4_6*zt82 + 0.5F*D_x6_4_6 - D_d6_6*zt88;
    const float D_x7_4_7 = D_c6_4_7*zt82 + 0.5F*D_x6_4_7 - D_d6_7*zt88;
    const float D_x7_4_8 = D_c6_4_8*zt82 + 0.5F*D_x6_4_8 - D_d6_8*zt88;
    const float D_x7_5_0 = D_c6_5_0*zt82 + 0.5F*D_x6_5_0 - D_d6_0*zt89;
    const float D_x7_5_1 = D_c6_5_1*zt82 + 0.5F*D_x6_5_1 - D_d6_1*zt89;
    const float D_x7_5_2 = D_c6_5_2*zt82 + 0.5F*D_x6_5_2 - D_d6_2*zt89;
    const float D_x7_5_3 = D_c6_5_3*zt82 + 0.5F*D_x6_5_3 - D_d6_3*zt89;
    const float D_x7_5_4 = D_c6_5_4*zt82 + 0.5F*D_x6_5_4 - D_d6_4*zt89;
    const float D_x7_5_5 = D_c6_5_5*zt82 + 0.5F*D_x6_5_5 - D_d6_5*zt89;
    const float D_x7_5_6 = D_c6_5_6*zt82 + 0.5F*D_x6_5_6 - D_d6_6*zt89;
    const float D_x7_5_7 = D_c6_5_7*zt82 + 0.5F*D_x6_5_7 - D_d6_7*zt89;
    const float D_x7_5_8 = D_c6_5_8*zt82 + 0.5F*D_x6_5_8 - D_d6_8*zt89;
    const float D_x7_6_0 = D_c6_6_0*zt82 + 0.5F*D_x6_6_0 - D_d6_0*zt90;
    const float D_x7_6_1 = D_c6_6_1*zt82 + 0.5F*D_x6_6_1 - D_d6_1*zt90;
    const float D_x7_6_2 = D_c6_6_2*zt82 + 0.5F*D_x6_6_2 - D_d6_2*zt90;
    const float D_x7_6_3 = D_c6_6_3*zt82 + 0.5F*D_x6_6_3 - D_d6_3*zt90;
    const float D_x7_6_4 = D_c6_6_4*zt82 + 0.5F*D_x6_6_4 - D_d6_4*zt90;
    const float D_x7_6_5 = D_c6_6_5*zt82 + 0.5F*D_x6_6_5 - D_d6_5*zt90;
    const float D_x7_6_6 = D_c6_6_6*zt82 + 0.5F*D_x6_6_6 - D_d6_6*zt90;
    const float D_x7_6_7 = D_c6_6_7*zt82 + 0.5F*D_x6_6_7 - D_d6_7*zt90;
    const float D_x7_6_8 = D_c6_6_8*zt82 + 0.5F*D_x6_6_8 - D_d6_8*zt90;
    const float D_x7_7_0 = D_c6_7_0*zt82 + 0.5F*D_x6_7_0 - D_d6_0*zt91;
    const float D_x7_7_1 = D_c6_7_1*zt82 + 0.5F*D_x6_7_1 - D_d6_1*zt91;
    const float D_x7_7_2 = D_c6_7_2*zt82 + 0.5F*D_x6_7_2 - D_d6_2*zt91;
    const float D_x7_7_3 = D_c6_7_3*zt82 + 0.5F*D_x6_7_3 - D_d6_3*zt91;
    const float D_x7_7_4 = D_c6_7_4*zt82 + 0.5F*D_x6_7_4 - D_d6_4*zt91;
    const float D_x7_7_5 = D_c6_7_5*zt82 + 0.5F*D_x6_7_5 - D_d6_5*zt91;
    const float D_x7_7_6 = D_c6_7_6*zt82 + 0.5F*D_x6_7_6 - D_d6_6*zt91;
    const float D_x7_7_7 = D_c6_7_7*zt82 + 0.5F*D_x6_7_7 - D_d6_7*zt91;
    const float D_x7_7_8 = D_c6_7_8*zt82 + 0.5F*D_x6_7_8 - D_d6_8*zt91;
    const float D_x7_8_0 = D_c6_8_0*zt82 + 0.5F*D_x6_8_0 - D_d6_0*zt92;
    const float D_x7_8_1 = D_c6_8_1*zt82 + 0.5F*D_x6_8_1 - D_d6_1*zt92;
    const float D_x7_8_2 = D_c6_8_2*zt82 + 0.5F*D_x6_8_2 - D_d6_2*zt92;
    const float D_x7_8_3 = D_c6_8_3*zt82 + 0.5F*D_x6_8_3 - D_d6_3*zt92;
    const float D_x7_8_4 = D_c6_8_4*zt82 + 0.5F*D_x6_8_4 - D_d6_4*zt92;
    const float D_x7_8_5 = D_c6_8_5*zt82 + 0.5F*D_x6_8_5 - D_d6_5*zt92;
    const float D_x7_8_6 = D_c6_8_6*zt82 + 0.5F*D_x6_8_6 - D_d6_6*zt92;
    const float D_x7_8_7 = D_c6_8_7*zt82 + 0.5F*D_x6_8_7 - D_d6_7*zt92;
    const float D_x7_8_8 = D_c6_8_8*zt82 + 0.5F*D_x6_8_8 - D_d6_8*zt92;
    const float c7_0 = x7_4*x7_8 - x7_5*x7_7;
    const float c7_1 = x7_5*x7_6 - x7_3*x7_8;
    const float c7_2 = x7_3*x7_7 - x7_4*x7_6;
    const float c7_3 = x7_2*x7_7 - x7_1*x7_8;
    const float c7_4 = x7_0*x7_8 - x7_2*x7_6;
    const float c7_5 = x7_1*x7_6 - x7_0*x7_7;
    const float c7_6 = x7_1*x7_5 - x7_2*x7_4;
    const float c7_7 = x7_2*x7_3 - x7_0*x7_5;
    const float c7_8 = x7_0*x7_4 - x7_1*x7_3;
    const float D_c7_0_0 = D_x7_4_0*x7_8 + D_x7_8_0*x7_4 - D_x7_5_0*x7_7 - D_x7_7_0*x7_5;
    const float D_c7_0_1 = D_x7_4_1*x7_8 + D_x7_8_1*x7_4 - D_x7_5_1*x7_7 - D_x7_7_1*x7_5;
    const float D_c7_0_2 = D_x7_4_2*x7_8 + D_x7_8_2*x7_4 - D_x7_5_2*x7_7 - D_x7_7_2*x7_5;
    const float D_c7_0_3 = D_x7_4_3*x7_8 + D_x7_8_3*x7_4 - D_x7_5_3*x7_7 - D_x7_7_3*x7_5;
    const float D_c7_0_4 = D_x7_4_4*x7_8 + D_x7_8_4*x7_4 - D_x7_5_4*x7_7 - D_x7_7_4*x7_5;
    const float D_c7_0_5 = D_x7_4_5*x7_8 + D_x7_8_5*x7_4 - D_x7_5_5*x7_7 - D_x7_7_5*x7_5;
    const float D_c7_0_6 = D_x7_4_6*x7_8 + D_x7_8_6*x7_4 - D_x7_5_6*x7_7 - D_x7_7_6*x7_5;
    const float D_c7_0_7 = D_x7_4_7*x7_8 + D_x7_8_7*x7_4 - D_x7_5_7*x7_7 - D_x7_7_7*x7_5;
    const float D_c7_0_8 = D_x7_4_8*x7_8 + D_x7_8_8*x7_4 - D_x7_5_8*x7_7 - D_x7_7_8*x7_5;
    const float D_c7_1_0 = D_x7_5_0*x7_6 + D_x7_6_0*x7_5 - D_x7_3_0*x7_8 - D_x7_8_0*x7_3;
    const float D_c7_1_1 = D_x7_5_1*x7_6 + D_x7_6_1*x7_5 - D_x7_3_1*x7_8 - D_x7_8_1*x7_3;
    const float D_c7_1_2 = D_x7_5_2*x7_6 + D_x7_6_2*x7_5 - D_x7_3_2*x7_8 - D_x7_8_2*x7_3;
    const float D_c7_1_3 = D_x7_5_3*x7_6 + D_x7_6_3*x7_5 - D_x7_3_3*x7_8 - D_x7_8_3*x7_3;
    const float D_c7_1_4 = D_x7_5_4*x7_6 + D_x7_6_4*x7_5 - D_x7_3_4*x7_8 - D_x7_8_4*x7_3;
    const float D_c7_1_5 = D_x7_5_5*x7_6 + D_x7_6_5*x7_5 - D_x7_3_5*x7_8 - D_x7_8_5*x7_3;
    const float D_c7_1_6 = D_x7_5_6*x7_6 + D_x7_6_6*x7_5 - D_x7_3_6*x7_8 - D_x7_8_6*x7_3;
    const float D_c7_1_7 = D_x7_5_7*x7_6 + D_x7_6_7*x7_5 - D_x7_3_7*x7_8 - D_x7_8_7*x7_3;
    const float D_c7_1_8 = D_x7_5_8*x7_6 + D_x7_6_8*x7_5 - D_x7_3_8*x7_8 - D_x7_8_8*x7_3;
    const float D_c7_2_0 = D_x7_3_0*x7_7 + D_x7_7_0*x7_3 - D_x7_4_0*x7_6 - D_x7_6_0*x7_4;
    const float D_c7_2_1 = D_x7_3_1*x7_7 + D_x7_7_1*x7_3 - D_x7_4_1*x7_6 - D_x7_6_1*x7_4;
    const float D_c7_2_2 = D_x7_3_2*x7_7 + D_x7_7_2*x7_3 - D_x7_4_2*x7_6 - D_x7_6_2*x7_4;
    const float D_c7_2_3 = D_x7_3_3*x7_7 + D_x7_7_3*x7_3 - D_x7_4_3*x7_6 - D_x7_6_3*x7_4;
    const float D_c7_2_4 = D_x7_3_4*x7_7 + D_x7_7_4*x7_3 - D_x7_4_4*x7_6 - D_x7_6_4*x7_4;
    const float D_c7_2_5 = D_x7_3_5*x7_7 + D_x7_7_5*x7_3 - D_x7_4_5*x7_6 - D_x7_6_5*x7_4;
    const float D_c7_2_6 = D_x7_3_6*x7_7 + D_x7_7_6*x7_3 - D_x7_4_6*x7_6 - D_x7_6_6*x7_4;
    const float D_c7_2_7 = D_x7_3_7*x7_7 + D_x7_7_7*x7_3 - D_x7_4_7*x7_6 - D_x7_6_7*x7_4;
    const float D_c7_2_8 = D_x7_3_8*x7_7 + D_x7_7_8*x7_3 - D_x7_4_8*x7_6 - D_x7_6_8*x7_4;
    const float D_c7_3_0 = D_x7_2_0*x7_7 + D_x7_7_0*x7_2 - D_x7_1_0*x7_8 - D_x7_8_0*x7_1;
    const float D_c7_3_1 = D_x7_2_1*x7_7 + D_x7_7_1*x7_2 - D_x7_1_1*x7_8 - D_x7_8_1*x7_1;
    const float D_c7_3_2 = D_x7_2_2*x7_7 + D_x7_7_2*x7_2 - D_x7_1_2*x7_8 - D_x7_8_2*x7_1;
    const float D_c7_3_3 = D_x7_2_3*x7_7 + D_x7_7_3*x7_2 - D_x7_1_3*x7_8 - D_x7_8_3*x7_1;
    const float D_c7_3_4 = D_x7_2_4*x7_7 + D_x7_7_4*x7_2 - D_x7_1_4*x7_8 - D_x7_8_4*x7_1;
    const float D_c7_3_5 = D_x7_2_5*x7_7 + D_x7_7_5*x7_2 - D_x7_1_5*x7_8 - D_x7_8_5*x7_1;
    const float D_c7_3_6 = D_x7_2_6*x7_7 + D_x7_7_6*x7_2 - D_x7_1_6*x7_8 - D_x7_8_6*x7_1;
    const float D_c7_3_7 = D_x7_2_7*x7_7 + D_x7_7_7*x7_2 - D_x7_1_7*x7_8 - D_x7_8_7*x7_1;
    const float D_c7_3_8 = D_x7_2_8*x7_7 + D_x7_7_8*x7_2 - D_x7_1_8*x7_8 - D_x7_8_8*x7_1;
    const float D_c7_4_0 = D_x7_0_0*x7_8 + D_x7_8_0*x7_0 - D_x7_2_0*x7_6 - D_x7_6_0*x7_2;
    const float D_c7_4_1 = D_x7_0_1*x7_8 + D_x7_8_1*x7_0 - D_x7_2_1*x7_6 - D_x7_6_1*x7_2;
    const float D_c7_4_2 = D_x7_0_2*x7_8 + D_x7_8_2*x7_0 - D_x7_2_2*x7_6 - D_x7_6_2*x7_2;
    const float D_c7_4_3 = D_x7_0_3*x7_8 + D_x7_8_3*x7_0 - D_x7_2_3*x7_6 - D_x7_6_3*x7_2;
    const float D_c7_4_4 = D_x7_0_4*x7_8 + D_x7_8_4*x7_0 - D_x7_2_4*x7_6 - D_x7_6_4*x7_2;
    const float D_c7_4_5 = D_x7_0_5*x7_8 + D_x7_8_5*x7_0 - D_x7_2_5*x7_6 - D_x7_6_5*x7_2;
    const float D_c7_4_6 = D_x7_0_6*x7_8 + D_x7_8_6*x7_0 - D_x7_2_6*x7_6 - D_x7_6_6*x7_2;
    const float D_c7_4_7 = D_x7_0_7*x7_8 + D_x7_8_7*x7_0 - D_x7_2_7*x7_6 - D_x7_6_7*x7_2;
    const float D_c7_4_8 = D_x7_0_8*x7_8 + D_x7_8_8*x7_0 - D_x7_2_8*x7_6 - D_x7_6_8*x7_2;
    const float D_c7_5_0 = D_x7_1_0*x7_6 + D_x7_6_0*x7_1 - D_x7_0_0*x7_7 - D_x7_7_0*x7_0;
    const float D_c7_5_1 = D_x7_1_1*x7_6 + D_x7_6_1*x7_1 - D_x7_0_1*x7_7 - D_x7_7_1*x7_0;
    const float D_c7_5_2 = D_x7_1_2*x7_6 + D_x7_6_2*x7_1 - D_x7_0_2*x7_7 - D_x7_7_2*x7_0;
    const float D_c7_5_3 = D_x7_1_3*x7_6 + D_x7_6_3*x7_1 - D_x7_0_3*x7_7 - D_x7_7_3*x7_0;
    const float D_c7_5_4 = D_x7_1_4*x7_6 + D_x7_6_4*x7_1 - D_x7_0_4*x7_7 - D_x7_7_4*x7_0;
    const float D_c7_5_5 = D_x7_1_5*x7_6 + D_x7_6_5*x7_1 - D_x7_0_5*x7_7 - D_x7_7_5*x7_0;
    const float D_c7_5_6 = D_x7_1_6*x7_6 + D_x7_6_6*x7_1 - D_x7_0_6*x7_7 - D_x7_7_6*x7_0;
    const float D_c7_5_7 = D_x7_1_7*x7_6 + D_x7_6_7*x7_1 - D_x7_0_7*x7_7 - D_x7_7_7*x7_0;
    const float D_c7_5_8 = D_x7_1_8*x7_6 + D_x7_6_8*x7_1 - D_x7_0_8*x7_7 - D_x7_7_8*x7_0;
    const float D_c7_6_0 = D_x7_1_0*x7_5 + D_x7_5_0*x7_1 - D_x7_2_0*x7_4 - D_x7_4_0*x7_2;
    const float D_c7_6_1 = D_x7_1_1*x7_5 + D_x7_5_1*x7_1 - D_x7_2_1*x7_4 - D_x7_4_1*x7_2;
    const float D_c7_6_2 = D_x7_1_2*x7_5 + D_x7_5_2*x7_1 - D_x7_2_2*x7_4 - D_x7_4_2*x7_2;
    const float D_c7_6_3 = D_x7_1_3*x7_5 + D_x7_5_3*x7_1 - D_x7_2_3*x7_4 - D_x7_4_3*x7_2;
    const float D_c7_6_4 = D_x7_1_4*x7_5 + D_x7_5_4*x7_1 - D_x7_2_4*x7_4 - D_x7_4_4*x7_2;
    const float D_c7_6_5 = D_x7_1_5*x7_5 + D_x7_5_5*x7_1 - D_x7_2_5*x7_4 - D_x7_4_5*x7_2;
    const float D_c7_6_6 = D_x7_1_6*x7_5 + D_x7_5_6*x7_1 - D_x7_2_6*x7_4 - D_x7_4_6*x7_2;
    const float D_c7_6_7 = D_x7_1_7*x7_5 + D_x7_5_7*x7_1 - D_x7_2_7*x7_4 - D_x7_4_7*x7_2;
    const float D_c7_6_8 = D_x7_1_8*x7_5 + D_x7_5_8*x7_1 - D_x7_2_8*x7_4 - D_x7_4_8*x7_2;
    const float D_c7_7_0 = D_x7_2_0*x7_3 + D_x7_3_0*x7_2 - D_x7_0_0*x7_5 - D_x7_5_0*x7_0;
    const float D_c7_7_1 = D_x7_2_1*x7_3 + D_x7_3_1*x7_2 - D_x7_0_1*x7_5 - D_x7_5_1*x7_0;
    const float D_c7_7_2 = D_x7_2_2*x7_3 + D_x7_3_2*x7_2 - D_x7_0_2*x7_5 - D_x7_5_2*x7_0;
    const float D_c7_7_3 = D_x7_2_3*x7_3 + D_x7_3_3*x7_2 - D_x7_0_3*x7_5 - D_x7_5_3*x7_0;
    const float D_c7_7_4 = D_x7_2_4*x7_3 + D_x7_3_4*x7_2 - D_x7_0_4*x7_5 - D_x7_5_4*x7_0;
    const float D_c7_7_5 = D_x7_2_5*x7_3 + D_x7_3_5*x7_2 - D_x7_0_5*x7_5 - D_x7_5_5*x7_0;
    const float D_c7_7_6 = D_x7_2_6*x7_3 + D_x7_3_6*x7_2 - D_x7_0_6*x7_5 - D_x7_5_6*x7_0;
    const float D_c7_7_7 = D_x7_2_7*x7_3 + D_x7_3_7*x7_2 - D_x7_0_7*x7_5 - D_x7_5_7*x7_0;
    const float D_c7_7_8 = D_x7_2_8*x7_3 + D_x7_3_8*x7_2 - D_x7_0_8*x7_5 - D_x7_5_8*x7_0;
    const float D_c7_8_0 = D_x7_0_0*x7_4 + D_x7_4_0*x7_0 - D_x7_1_0*x7_3 - D_x7_3_0*x7_1;
    const float D_c7_8_1 = D_x7_0_1*x7_4 + D_x7_4_1*x7_0 - D_x7_1_1*x7_3 - D_x7_3_1*x7_1;
    const float D_c7_8_2 = D_x7_0_2*x7_4 + D_x7_4_2*x7_0 - D_x7_1_2*x7_3 - D_x7_3_2*x7_1;
    const float D_c7_8_3 = D_x7_0_3*x7_4 + D_x7_4_3*x7_0 - D_x7_1_3*x7_3 - D_x7_3_3*x7_1;
    const float D_c7_8_4 = D_x7_0_4*x7_4 + D_x7_4_4*x7_0 - D_x7_1_4*x7_3 - D_x7_3_4*x7_1;
    const float D_c7_8_5 = D_x7_0_5*x7_4 + D_x7_4_5*x7_0 - D_x7_1_5*x7_3 - D_x7_3_5*x7_1;
    const float D_c7_8_6 = D_x7_0_6*x7_4 + D_x7_4_6*x7_0 - D_x7_1_6*x7_3 - D_x7_3_6*x7_1;
    const float D_c7_8_7 = D_x7_0_7*x7_4 + D_x7_4_7*x7_0 - D_x7_1_7*x7_3 - D_x7_3_7*x7_1;
    const float D_c7_8_8 = D_x7_0_8*x7_4 + D_x7_4_8*x7_0 - D_x7_1_8*x7_3 - D_x7_3_8*x7_1;
    const float d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2;
    const float zt93 = 0.5F/d7;
    const float zt94 = 0.5F/(d7*d7);
    const float zt95 = c7_0*zt94;
    const float zt96 = c7_1*zt94;
    const float zt97 = c7_2*zt94;
    const float zt98 = c7_3*zt94;
    const float zt99 = c7_4*zt94;
    const float zt100 = c7_5*zt94;
    const float zt101 = c7_6*zt94;
    const float zt102 = c7_7*zt94;
    const float zt103 = c7_8*zt94;
    const float D_d7_0 = D_c7_0_0*x7_0 + D_c7_1_0*x7_1 + D_c7_2_0*x7_2 + D_x7_0_0*c7_0 + D_x7_1_0*c7_1 + D_x7_2_0*c7_2;
    const float D_d7_1 = D_c7_0_1*x7_0 + D_c7_1_1*x7_1 + D_c7_2_1*x7_2 + D_x7_0_1*c7_0 + D_x7_1_1*c7_1 + D_x7_2_1*c7_2;
    const float D_d7_2 = D_c7_0_2*x7_0 + D_c7_1_2*x7_1 + D_c7_2_2*x7_2 + D_x7_0_2*c7_0 + D_x7_1_2*c7_1 + D_x7_2_2*c7_2;
    const float D_d7_3 = D_c7_0_3*x7_0 + D_c7_1_3*x7_1 + D_c7_2_3*x7_2 + D_x7_0_3*c7_0 + D_x7_1_3*c7_1 + D_x7_2_3*c7_2;
    const float D_d7_4 = D_c7_0_4*x7_0 + D_c7_1_4*x7_1 + D_c7_2_4*x7_2 + D_x7_0_4*c7_0 + D_x7_1_4*c7_1 + D_x7_2_4*c7_2;
    const float D_d7_5 = D_c7_0_5*x7_0 + D_c7_1_5*x7_1 + D_c7_2_5*x7_2 + D_x7_0_5*c7_0 + D_x7_1_5*c7_1 + D_x7_2_5*c7_2;
    const float D_d7_6 = D_c7_0_6*x7_0 + D_c7_1_6*x7_1 + D_c7_2_6*x7_2 + D_x7_0_6*c7_0 + D_x7_1_6*c7_1 + D_x7_2_6*c7_2;
    const float D_d7_7 = D_c7_0_7*x7_0 + D_c7_1_7*x7_1 + D_c7_2_7*x7_2 + D_x7_0_7*c7_0 + D_x7_1_7*c7_1 + D_x7_2_7*c7_2;
    const float D_d7_8 = D_c7_0_8*x7_0 + D_c7_1_8*x7_1 + D_c7_2_8*x7_2 + D_x7_0_8*c7_0 + D_x7_1_8*c7_1 + D_x7_2_8*c7_2;
    const float D_x8_0_0 = D_c7_0_0*zt93 + 0.5F*D_x7_0_0 - D_d7_0*zt95;
    const float D_x8_0_1 = D_c7_0_1*zt93 + 0.5F*D_x7_0_1 - D_d7_1*zt95;
    const float D_x8_0_2 = D_c7_0_2*zt93 + 0.5F*D_x7_0_2 - D_d7_2*zt95;
    const float D_x8_0_3 = D_c7_0_3*zt93 + 0.5F*D_x7_0_3 - D_d7_3*zt95;
    const float D_x8_0_4 = D_c7_0_4*zt93 + 0.5F*D_x7_0_4 - D_d7_4*zt95;
    const float D_x8_0_5 = D_c7_0_5*zt93 + 0.5F*D_x7_0_5 - D_d7_5*zt95;
    const float D_x8_0_6 = D_c7_0_6*zt93 + 0.5F*D_x7_0_6 - D_d7_6*zt95;
    const float D_x8_0_7 = D_c7_0_7*zt93 + 0.5F*D_x7_0_7 - D_d7_7*zt95;
    const float D_x8_0_8 = D_c7_0_8*zt93 + 0.5F*D_x7_0_8 - D_d7_8*zt95;
    const float D_x8_1_0 = D_c7_1_0*zt93 + 0.5F*D_x7_1_0 - D_d7_0*zt96;
    const float D_x8_1_1 = D_c7_1_1*zt93 + 0.5F*D_x7_1_1 - D_d7_1*zt96;
    const float D_x8_1_2 = D_c7_1_2*zt93 + 0.5F*D_x7_1_2 - D_d7_2*zt96;
    const float D_x8_1_3 = D_c7_1_3*zt93 + 0.5F*D_x7_1_3 - D_d7_3*zt96;
    const float D_x8_1_4 = D_c7_1_4*zt93 + 0.5F*D_x7_1_4 - D_d7_4*zt96;
    const float D_x8_1_5 = D_c7_1_5*zt93 + 0.5F*D_x7_1_5 - D_d7_5*zt96;
    const float D_x8_1_6 = D_c7_1_6*zt93 + 0.5F*D_x7_1_6 - D_d7_6*zt96;
    const float D_x8_1_7 = D_c7_1_7*zt93 + 0.5F*D_x7_1_7 - D_d7_7*zt96;
    const float D_x8_1_8 = D_c7_1_8*zt93 + 0.5F*D_x7_1_8 - D_d7_8*zt96;
    const float D_x8_2_0 = D_c7_2_0*zt93 + 0.5F*D_x7_2_0 - D_d7_0*zt97;
    const float D_x8_2_1 = D_c7_2_1*zt93 + 0.5F*D_x7_2_1 - D_d7_1*zt97;
    const float D_x8_2_2 = D_c7_2_2*zt93 + 0.5F*D_x7_2_2 - D_d7_2*zt97;
    const float D_x8_2_3 = D_c7_2_3*zt93 + 0.5F*D_x7_2_3 - D_d7_3*zt97;
    const float D_x8_2_4 = D_c7_2_4*zt93 + 0.5F*D_x7_2_4 - D_d7_4*zt97;
    const float D_x8_2_5 = D_c7_2_5*zt93 + 0.5F*D_x7_2_5 - D_d7_5*zt97;
    const float D_x8_2_6 = D_c7_2_6*zt93 + 0.5F*D_x7_2_6 - D_d7_6*zt97;
    const float D_x8_2_7 = D_c7_2_7*zt93 + 0.5F*D_x7_2_7 - D_d7_7*zt97;
    const float D_x8_2_8 = D_c7_2_8*zt93 + 0.5F*D_x7_2_8 - D_d7_8*zt97;
    const float D_x8_3_0 = D_c7_3_0*zt93 + 0.5F*D_x7_3_0 - D_d7_0*zt98;
    const float D_x8_3_1 = D_c7_3_1*zt93 + 0.5F*D_x7_3_1 - D_d7_1*zt98;
    const float D_x8_3_2 = D_c7_3_2*zt93 + 0.5F*D_x7_3_2 - D_d7_2*zt98;
    const float D_x8_3_3 = D_c7_3_3*zt93 + 0.5F*D_x7_3_3 - D_d7_3*zt98;
    const float D_x8_3_4 = D_c7_3_4*zt93 + 0.5F*D_x7_3_4 - D_d7_4*zt98;
    const float D_x8_3_5 = D_c7_3_5*zt93 + 0.5F*D_x7_3_5 - D_d7_5*zt98;
    const float D_x8_3_6 = D_c7_3_6*zt93 + 0.5F*D_x7_3_6 - D_d7_6*zt98;
    const float D_x8_3_7 = D_c7_3_7*zt93 + 0.5F*D_x7_3_7 - D_d7_7*zt98;
    const float D_x8_3_8 = D_c7_3_8*zt93 + 0.5F*D_x7_3_8 - D_d7_8*zt98;
    const float D_x8_4_0 = D_c7_4_0*zt93 + 0.5F*D_x7_4_0 - D_d7_0*zt99;
    const float D_x8_4_1 = D_c7_4_1*zt93 + 0.5F*D_x7_4_1 - D_d7_1*zt99;
    const float D_x8_4_2 = D_c7_4_2*zt93 + 0.5F*D_x7_4_2 - D_d7_2*zt99;
    const float D_x8_4_3 = D_c7_4_3*zt93 + 0.5F*D_x7_4_3 - D_d7_3*zt99;
    const float D_x8_4_4 = D_c7_4_4*zt93 + 0.5F*D_x7_4_4 - D_d7_4*zt99;
    const float D_x8_4_5 = D_c7_4_5*zt93 + 0.5F*D_x7_4_5 - D_d7_5*zt99;
    const float D_x8_4_6 = D_c7_4_6*zt93 + 0.5F*D_x7_4_6 - D_d7_6*zt99;
    const float D_x8_4_7 = D_c7_4_7*zt93 + 0.5F*D_x7_4_7 - D_d7_7*zt99;
    const float D_x8_4_8 = D_c7_4_8*zt93 + 0.5F*D_x7_4_8 - D_d7_8*zt99;
    const float D_x8_5_0 = D_c7_5_0*zt93 + 0.5F*D_x7_5_0 - D_d7_0*zt100;
    const float D_x8_5_1 = D_c7_5_1*zt93 + 0.5F*D_x7_5_1 - D_d7_1*zt100;
    const float D_x8_5_2 = D_c7_5_2*zt93 + 0.5F*D_x7_5_2 - D_d7_2*zt100;
    const float D_x8_5_3 = D_c7_5_3*zt93 + 0.5F*D_x7_5_3 - D_d7_3*zt100;
    const float D_x8_5_4 = D_c7_5_4*zt93 + 0.5F*D_x7_5_4 - D_d7_4*zt100;
    const float D_x8_5_5 = D_c7_5_5*zt93 + 0.5F*D_x7_5_5 - D_d7_5*zt100;
    const float D_x8_5_6 = D_c7_5_6*zt93 + 0.5F*D_x7_5_6 - D_d7_6*zt100;
    const float D_x8_5_7 = D_c7_5_7*zt93 + 0.5F*D_x7_5_7 - D_d7_7*zt100;
    const float D_x8_5_8 = D_c7_5_8*zt93 + 0.5F*D_x7_5_8 - D_d7_8*zt100;
    const float D_x8_6_0 = D_c7_6_0*zt93 + 0.5F*D_x7_6_0 - D_d7_0*zt101;
    const float D_x8_6_1 = D_c7_6_1*zt93 + 0.5F*D_x7_6_1 - D_d7_1*zt101;
    const float D_x8_6_2 = D_c7_6_2*zt93 + 0.5F*D_x7_6_2 - D_d7_2*zt101;
    const float D_x8_6_3 = D_c7_6_3*zt93 + 0.5F*D_x7_6_3 - D_d7_3*zt101;
    const float D_x8_6_4 = D_c7_6_4*zt93 + 0.5F*D_x7_6_4 - D_d7_4*zt101;
    const float D_x8_6_5 = D_c7_6_5*zt93 + 0.5F*D_x7_6_5 - D_d7_5*zt101;
    const float D_x8_6_6 = D_c7_6_6*zt93 + 0.5F*D_x7_6_6 - D_d7_6*zt101;
    const float D_x8_6_7 = D_c7_6_7*zt93 + 0.5F*D_x7_6_7 - D_d7_7*zt101;
    const float D_x8_6_8 = D_c7_6_8*zt93 + 0.5F*D_x7_6_8 - D_d7_8*zt101;
    const float D_x8_7_0 = D_c7_7_0*zt93 + 0.5F*D_x7_7_0 - D_d7_0*zt102;
    const float D_x8_7_1 = D_c7_7_1*zt93 + 0.5F*D_x7_7_1 - D_d7_1*zt102;
    const float D_x8_7_2 = D_c7_7_2*zt93 + 0.5F*D_x7_7_2 - D_d7_2*zt102;
    const float D_x8_7_3 = D_c7_7_3*zt93 + 0.5F*D_x7_7_3 - D_d7_3*zt102;
    const float D_x8_7_4 = D_c7_7_4*zt93 + 0.5F*D_x7_7_4 - D_d7_4*zt102;
    const float D_x8_7_5 = D_c7_7_5*zt93 + 0.5F*D_x7_7_5 - D_d7_5*zt102;
    const float D_x8_7_6 = D_c7_7_6*zt93 + 0.5F*D_x7_7_6 - D_d7_6*zt102;
    const float D_x8_7_7 = D_c7_7_7*zt93 + 0.5F*D_x7_7_7 - D_d7_7*zt102;
    const float D_x8_7_8 = D_c7_7_8*zt93 + 0.5F*D_x7_7_8 - D_d7_8*zt102;
    const float D_x8_8_0 = D_c7_8_0*zt93 + 0.5F*D_x7_8_0 - D_d7_0*zt103;
    const float D_x8_8_1 = D_c7_8_1*zt93 + 0.5F*D_x7_8_1 - D_d7_1*zt103;
    const float D_x8_8_2 = D_c7_8_2*zt93 + 0.5F*D_x7_8_2 - D_d7_2*zt103;
    const float D_x8_8_3 = D_c7_8_3*zt93 + 0.5F*D_x7_8_3 - D_d7_3*zt103;
    const float D_x8_8_4 = D_c7_8_4*zt93 + 0.5F*D_x7_8_4 - D_d7_4*zt103;
    const float D_x8_8_5 = D_c7_8_5*zt93 + 0.5F*D_x7_8_5 - D_d7_5*zt103;
    const float D_x8_8_6 = D_c7_8_6*zt93 + 0.5F*D_x7_8_6 - D_d7_6*zt103;
    const float D_x8_8_7 = D_c7_8_7*zt93 + 0.5F*D_x7_8_7 - D_d7_7*zt103;
    const float D_x8_8_8 = D_c7_8_8*zt93 + 0.5F*D_x7_8_8 - D_d7_8*zt103;
    J[0] = D_x8_0_0;
    J[1] = D_x8_0_1;
    J[2] = D_x8_0_2;
    J[3] = D_x8_0_3;
    J[4] = D_x8_0_4;
    J[5] = D_x8_0_5;
    J[6] = D_x8_0_6;
    J[7] = D_x8_0_7;
    J[8] = D_x8_0_8;
    J[9] = D_x8_1_0;
    J[10] = D_x8_1_1;
    J[11] = D_x8_1_2;
    J[12] = D_x8_1_3;
    J[13] = D_x8_1_4;
    J[14] = D_x8_1_5;
    J[15] = D_x8_1_6;
    J[16] = D_x8_1_7;
    J[17] = D_x8_1_8;
    J[18] = D_x8_2_0;
    J[19] = D_x8_2_1;
    J[20] = D_x8_2_2;
    J[21] = D_x8_2_3;
    J[22] = D_x8_2_4;
    J[23] = D_x8_2_5;
    J[24] = D_x8_2_6;
    J[25] = D_x8_2_7;
    J[26] = D_x8_2_8;
    J[27] = D_x8_3_0;
    J[28] = D_x8_3_1;
    J[29] = D_x8_3_2;
    J[30] = D_x8_3_3;
    J[31] = D_x8_3_4;
    J[32] = D_x8_3_5;
    J[33] = D_x8_3_6;
    J[34] = D_x8_3_7;
    J[35] = D_x8_3_8;
    J[36] = D_x8_4_0;
    J[37] = D_x8_4_1;
    J[38] = D_x8_4_2;
    J[39] = D_x8_4_3;
    J[40] = D_x8_4_4;
    J[41] = D_x8_4_5;
    J[42] = D_x8_4_6;
    J[43] = D_x8_4_7;
    J[44] = D_x8_4_8;
    J[45] = D_x8_5_0;
    J[46] = D_x8_5_1;
    J[47] = D_x8_5_2;
    J[48] = D_x8_5_3;
    J[49] = D_x8_5_4;
    J[50] = D_x8_5_5;
    J[51] = D_x8_5_6;
    J[52] = D_x8_5_7;
    J[53] = D_x8_5_8;
    J[54] = D_x8_6_0;
    J[55] = D_x8_6_1;
    J[56] = D_x8_6_2;
    J[57] = D_x8_6_3;
    J[58] = D_x8_6_4;
    J[59] = D_x8_6_5;
    J[60] = D_x8_6_6;
    J[61] = D_x8_6_7;
    J[62] = D_x8_6_8;
    J[63] = D_x8_7_0;
    J[64] = D_x8_7_1;
    J[65] = D_x8_7_2;
    J[66] = D_x8_7_3;
    J[67] = D_x8_7_4;
    J[68] = D_x8_7_5;
    J[69] = D_x8_7_6;
    J[70] = D_x8_7_7;
    J[71] = D_x8_7_8;
    J[72] = D_x8_8_0;
    J[73] = D_x8_8_1;
    J[74] = D_x8_8_2;
    J[75] = D_x8_8_3;
    J[76] = D_x8_8_4;
    J[77] = D_x8_8_5;
    J[78] = D_x8_8_6;
    J[79] = D_x8_8_7;
    J[80] = D_x8_8_8;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_dcm: J[i, j] = d out_i / d dtheta_j at dtheta = 0
 * of quat_to_dcm(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = R (9) flattened row-major. Evaluated from quat_to_dcm's outputs (a
 * linear combination found and proven equal to J_q E on |q| = 1).
 * Operations: 12 mul, 11 add, 11 neg, 1 call (worst-case path, called functions included).
 */
void att_quat_to_dcm_tangent_jacobian_f32(const float q[4], float J[27])
{
    float out_R[9];
    att_quat_to_dcm_f32(q, out_R);
    J[0] = 0.0F;
    J[1] = -out_R[2];
    J[2] = out_R[1];
    J[3] = out_R[2];
    J[4] = 0.0F;
    J[5] = -out_R[0];
    J[6] = -out_R[1];
    J[7] = out_R[0];
    J[8] = 0.0F;
    J[9] = 0.0F;
    J[10] = -out_R[5];
    J[11] = out_R[4];
    J[12] = out_R[5];
    J[13] = 0.0F;
    J[14] = -out_R[3];
    J[15] = -out_R[4];
    J[16] = out_R[3];
    J[17] = 0.0F;
    J[18] = 0.0F;
    J[19] = -out_R[8];
    J[20] = out_R[7];
    J[21] = out_R[8];
    J[22] = 0.0F;
    J[23] = -out_R[6];
    J[24] = -out_R[7];
    J[25] = out_R[6];
    J[26] = 0.0F;
}

/*
 * Tangent (attitude-error) Jacobian of quat_rotate: J[i, j] = d out_i / d dtheta_j at dtheta = 0
 * of quat_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_to_dcm's outputs (a
 * linear combination found and proven equal to J_q E on |q| = 1).
 * Operations: 30 mul, 20 add, 2 neg, 1 call (worst-case path, called functions included).
 */
void att_quat_rotate_tangent_jacobian_q_f32(const float q[4], const float v[3], float J[9])
{
    const float v0 = v[0];
    const float v1 = v[1];
    const float v2 = v[2];
    float out_R[9];
    att_quat_to_dcm_f32(q, out_R);
    J[0] = out_R[2]*v1 - out_R[1]*v2;
    J[1] = out_R[0]*v2 - out_R[2]*v0;
    J[2] = out_R[1]*v0 - out_R[0]*v1;
    J[3] = out_R[5]*v1 - out_R[4]*v2;
    J[4] = out_R[3]*v2 - out_R[5]*v0;
    J[5] = out_R[4]*v0 - out_R[3]*v1;
    J[6] = out_R[8]*v1 - out_R[7]*v2;
    J[7] = out_R[6]*v2 - out_R[8]*v0;
    J[8] = out_R[7]*v0 - out_R[6]*v1;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_rotvec: J[i, j] = d out_i / d dtheta_j at dtheta
 * = 0 of quat_to_rotvec(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = phi (3) flattened row-major. Evaluated as quat_to_rotvec_jacobian times
 * E = d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat).
 * Operations: 131 mul, 49 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 1 call, 8 abs
 * (worst-case path, called functions included).
 */
void att_quat_to_rotvec_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_rotvec_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_xyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_xyz_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_xyz_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_xzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_xzy_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_xzy_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_yxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_yxz_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_yxz_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_yzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_yzx_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_yzx_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_zxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 8 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_zxy_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_zxy_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_zyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_zyx_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_zyx_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_xyx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xyx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xyx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 143 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_xyx_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_xyx_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_xzx: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_xzx(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_xzx_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 143 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_xzx_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_xzx_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_yxy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yxy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yxy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_yxy_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_yxy_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_yzy: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_yzy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_yzy_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_yzy_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_yzy_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_zxz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zxz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zxz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 139 mul, 65 add, 4 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_zxz_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_zxz_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_euler_zyz: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_to_euler_zyz(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector
 * (right perturbation); rows = angles (3) flattened row-major. Evaluated as
 * quat_to_euler_zyz_jacobian times E = d(q (x) exp(dtheta/2))/d dtheta (derived from
 * quat_multiply and rotvec_to_quat). NaN at gimbal lock.
 * Operations: 139 mul, 65 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 1 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_euler_zyz_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_euler_zyz_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_to_rpy: J[i, j] = d out_i / d dtheta_j at dtheta = 0
 * of quat_to_rpy(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = rpy (3) flattened row-major. Evaluated as quat_to_rpy_jacobian times E =
 * d(q (x) exp(dtheta/2))/d dtheta (derived from quat_multiply and rotvec_to_quat). NaN at gimbal
 * lock.
 * Operations: 167 mul, 89 add, 7 neg, 7 div, 2 sqrt, 12 cmp, 8 branch, 2 call, 8 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_rpy_tangent_jacobian_f32(const float q[4], float J[9])
{
    const float q0 = q[0];
    const float q1 = q[1];
    const float q2 = q[2];
    const float q3 = q[3];
    float out_J[12];
    att_quat_to_rpy_jacobian_f32(q, out_J);
    const float zt0 = 0.5F*q1;
    const float zt1 = 0.5F*q2;
    const float zt2 = 0.5F*q3;
    const float zt3 = 0.5F*q0;
    J[0] = 0.5F*out_J[1]*q0 + 0.5F*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5F*out_J[2]*q0 + 0.5F*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5F*out_J[1]*q2 + 0.5F*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5F*out_J[5]*q0 + 0.5F*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5F*out_J[6]*q0 + 0.5F*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5F*out_J[5]*q2 + 0.5F*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5F*out_J[11]*q0 + 0.5F*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_inverse_rotate: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_inverse_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation
 * vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from
 * quat_inverse_rotate's outputs (a linear combination found and proven equal to J_q E on |q| =
 * 1).
 * Operations: 18 mul, 15 add, 6 neg, 3 call (worst-case path, called functions included).
 */
void att_quat_inverse_rotate_tangent_jacobian_q_f32(const float q[4], const float v[3], float J[9])
{
    float out_v_rot[3];
    att_quat_inverse_rotate_f32(q, v, out_v_rot);
    J[0] = 0.0F;
    J[1] = -out_v_rot[2];
    J[2] = out_v_rot[1];
    J[3] = out_v_rot[2];
    J[4] = 0.0F;
    J[5] = -out_v_rot[0];
    J[6] = -out_v_rot[1];
    J[7] = out_v_rot[0];
    J[8] = 0.0F;
}
