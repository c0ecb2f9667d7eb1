/*
 * attitude_f64.c - 3-D attitude transformations in C99, the double functions
 * att_*_f64 (declared in attitude.h).
 *
 * GENERATED FILE: written by `python -m derive` from
 * templates/c/attitude_prec.c.j2 (SymPy 1.14.0, CasADi 3.8.2) and the SymPy
 * derivations in derive/.
 * Do not edit; change the derivation or the template and regenerate.
 *
 * Self-contained: the functions here call only each other, <math.h> and
 * att__atan2_f64 (defined below), so a build that needs one precision
 * compiles this file alone (attitude_f32.c holds the other precision).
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

/* Switch points: the derived thresholds of the functions below, double values. */
/* smallest |x|^2 with every term >= eps^2 |x|^2 normal: 2^(emin + 2p) (derive/scaling.py) */
#define ATT_SQ_LO_F64 1.8051943758648296e-276
/* largest |x|^2 with every square, product and sum of up to 8 finite: 2^(emax - 3)
 * (derive/scaling.py) */
#define ATT_SQ_HI_F64 1.1235582092889474e+307
/* |phi|^2: first omitted term of cos(t/2) and sin(t/2)/t at most half an ulp of the value (f64
 * / f32), 3 digits rounded down (derive/series.py) */
#define ATT_ROTVEC_SMALL_F64 0.000136
/* largest finite number of the format: |phi|^2 above it has overflowed (derive/scaling.py) */
#define ATT_FINITE_F64 1.7976931348623157e+308
/* |v|^2 / w^2: first omitted term of atan(t)/t at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_ATAN_SMALL_F64 7.29e-06
/* gimbal lock: |M| / |P| (or |P| / |M|) at most one ulp of |P|, 2^(1-p) (2^-52 f64, 2^-23 f32) */
#define ATT_GIMBAL_LOCK_F64 2.220446049250313e-16
/* gimbal lock: n^2 (n = cos or sin of the middle angle) at most one ulp squared, 2^(2-2p) */
#define ATT_GIMBAL_LOCK_SQ_F64 4.930380657631324e-32
/* Euler rates: |det J| (cos or sin of the middle angle) at most one ulp of 1, 2^(1-p) */
#define ATT_RATE_LOCK_F64 2.220446049250313e-16
/* |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
 * f32), 3 digits rounded down (derive/series.py) */
#define ATT_BORTZ_SMALL_F64 2.89
/* |phi|^2: first omitted term of sin(t)/t and (1-cos(t))/t^2 at most half an ulp of the value
 * (f64 / f32), 3 digits rounded down (derive/series.py) */
#define ATT_JR_SMALL_F64 6.54e-05
/* |phi|^2: first omitted term of (t-sin(t))/t^3 at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_JR_SERIES_F64 2.07
/* |phi|^2: first omitted term of (t/2)cot(t/2) at most half an ulp of the value (f64 / f32), 3
 * digits rounded down (derive/series.py) */
#define ATT_JRINV_SMALL_F64 0.000118
/* |phi|^2: first omitted term of (1-(t/2)cot(t/2))/t^2 at most half an ulp of the value (f64 /
 * f32), 3 digits rounded down (derive/series.py) */
#define ATT_JRINV_SERIES_F64 2.34
/* two vectors: |u x w|^2 at most one ulp of 1 squared, 2^(2-2p): no axis in the data */
#define ATT_ANTIPARALLEL_F64 4.930380657631324e-32

#ifndef ATT__ELEMENTARY_64
#define ATT__ELEMENTARY_64
/*
 * att__atan2_f64: atan2 for the functions below, instead of <math.h>'s, so
 * that the result does not depend on the C library and a loop over rows
 * vectorises (no branch, no call: every selection is a bit-mask blend, an
 * exact arithmetic blend or a 0/1 factor; GCC and clang if-convert nothing
 * else when floating-point traps are assumed).  Method:
 *   num = min(|x|,|y|), den = max (a NaN argument goes to den and propagates);
 *   den == inf -> num = (num == inf), den = 1; den == 0 -> den = 1 (C99 F.9.1.4);
 *   num, den scaled by exact powers of two so den is in [2^100, 2^950], and
 *   num by 2^80 more when the result is below 2^-900 (scaled back and rounded
 *   once onto the subnormal grid at the end);
 *   t = num/den > tan(pi/8): u = (num-den)/(num+den) and offset pi/4, else
 *   u = num/den, so |u| <= tan(pi/8); the rounding errors of num -+ den (Fast2Sum)
 *   and of the one division (exact residual: fma() where the FPU has it,
 *   else a Dekker product) give du, u + du = (num-+den)/(den+-num) to ~2^-100;
 *   atan(u + du) = u + u z P(z) + du (1 - z + z^2), z = u^2, P the minimax
 *   polynomial of degree 10 (Estrin) in z (tools/fit_atan2.py, relative error 2^-59.4);
 *   result = k pi/4 + s atan(u), k in 0..4, s = +-1 (k pi/4 a hi + lo pair,
 *   k hi exact), copysign(result, y).
 * Error (tests/test_elementary.py against mpmath): at most 0.67 ulp
 * (measured 0.661; glibc's atan2 0.517); every special value of C99
 * F.9.1.4 exact, signed zeros included; NaN in, NaN out.  Not provided: errno,
 * libm's floating-point exception flags (inexact/underflow may be raised by
 * intermediates).  Needs IEEE binary64, round to nearest, FLT_EVAL_METHOD
 * 0, no -ffast-math (it breaks the error-free transforms and the inf/NaN blends).
 */
#if !defined(ATT_NO_FMA) && (defined(__FP_FAST_FMA) || defined(__aarch64__) || \
    (defined(__FMA__) && (defined(__x86_64__) || defined(__i386__))))
#define ATT__FMA64 1
#endif

/* a, or +0 if c (bit mask: also for a = inf or NaN). */
static inline double att__zero_if64(double a, int c)
{
    uint64_t b;
    memcpy(&b, &a, sizeof b);
    b &= (uint64_t)(c != 0) - 1u;
    memcpy(&a, &b, sizeof b);
    return a;
}

/* c ? a : b as a bit-mask blend: never a branch, vectorises. */
static inline double att__sel64(int c, double a, double b)
{
    uint64_t ua, ub;
    const uint64_t m = (uint64_t)0 - (uint64_t)(c != 0);
    memcpy(&ua, &a, sizeof ua);
    memcpy(&ub, &b, sizeof ub);
    ua = (ua & m) | (ub & ~m);
    memcpy(&a, &ua, sizeof ua);
    return a;
}

/* One of two constants by a 0/1 factor (no conditional floating-point operation). */
static inline double att__pick64(int c, double a, double b)
{
    return (double)c * a + (double)!c * b;
}

/* n - u d, error-free (to a relative 2^-53 of itself). */
static inline double att__resid64(double n, double u, double d)
{
#if defined(ATT__FMA64)
    return fma(-u, d, n);
#else
    const double split = 134217729.0;   /* Veltkamp: 2^27 + 1 */
    const double cu = split*u, uh = cu - (cu - u), ul = u - uh;
    const double cd = split*d, dh = cd - (cd - d), dl = d - dh;
    const double p = u*d;
    const double pl = ((uh*dh - p) + uh*dl + ul*dh) + ul*dl;
    return (n - p) - pl;
#endif
}

static inline double att__atan2_f64(double y, double x)
{
    const double ax = fabs(x), ay = fabs(y);
    const int swap = (ay > ax) | (y != y);
    const double num0 = att__sel64(swap, ax, ay), den0 = att__sel64(swap, ay, ax);
    const int xneg = copysign(1.0, x) < 0.0;
    /* every decision on the unscaled num0, den0 (short dependency chain) */
    const int dinf = den0 == (double)INFINITY;
    const int dfix = dinf | (den0 == 0.0);
    const int kbs = dinf & (num0 == den0);                                /* both infinite: pi/4 */
    const int tn = (num0*0x1p900 < den0) & (!swap) & (!xneg);            /* result < 2^-900 */
    const int lob = den0 < 0x1p-900;
    const int bigA = num0*0x1.3504f333f9de6p+1 > den0;             /* t > tan(pi/8) */
    const int bigB = (num0*0x1p200)*0x1.3504f333f9de6p+1 > den0*0x1p200;
    const int big = (lob & bigB) | ((!lob) & bigA) | kbs;
    const int lo1 = den0 < 0x1p100, hi1 = den0 > 0x1p950;
    const int lo2 = (den0 < 0x1p-700) & (den0 != 0.0);
    const double s1 = (double)lo1*0x1p800 + (double)hi1*0x1p-100 + (double)!(lo1 | hi1);
    const double s2 = att__pick64(lo2, 0x1p500, 1.0);
    const double s2n = s2*att__pick64(tn, 0x1p80, 1.0);
    const double num = (att__zero_if64(num0, dinf) + (double)kbs)*s1*s2n;
    const double den = (att__zero_if64(den0, dinf) + (double)dfix)*s1*s2;
    /* reduction, Fast2Sum errors (|den| >= |num|), one division, exact residual */
    const double fb = (double)big;
    const double n = num - fb*den, nl = fb*(num - (n + den));
    const double d = den + fb*num, dl = fb*(num - (d - den));
    const double q = 1.0/d;
    const double u = n*q;
    /* the correction matters only where the result is ~u or |u| is not tiny (gated:
       no subnormal intermediates, slow on x86) */
    const double g = (double)(((!swap) & (!xneg)) | (fabs(u) >= 0x1p-32));
    const double du = (((att__resid64(n, u, d) + nl) - u*dl)*g)*q;
    /* atan(u + du); polynomial off where u^3/3 is below the last bit (z stays normal) */
    const double up = u*(double)((!tn) & (fabs(u) >= 0x1p-32));
    const double z = up*up;
    const double z2 = z*z, z4 = z2*z2, z8 = z4*z4;
    const double a0 = -0x1.555555555553dp-2 + z*0x1.9999999995867p-3;
    const double a1 = -0x1.24924922ad3d9p-3 + z*0x1.c71c70e5fec44p-4;
    const double a2 = -0x1.745cf8da5e320p-4 + z*0x1.3b1118f73f78cp-4;
    const double a3 = -0x1.10ebb6aeb0f44p-4 + z*0x1.df0f355d08103p-5;
    const double a4 = -0x1.9cd261ea3f723p-5 + z*0x1.37d4d183b086bp-5;
    const double b0 = a0 + z2*a1, b1 = a2 + z2*a3, b2 = a4 + z2*-0x1.2568b78b7a85dp-6;
    const double p = (b0 + z4*b1) + z8*b2;
    const double tail = (u*z)*p + du*(1.0 - z*(1.0 - z));
    /* quadrant: k pi/4 + sg (u + tail), pi/4 = hi + lo, hi of 49 bits (k hi exact) */
    const int sgi = 1 - 2*(swap ^ xneg);
    const double sg = (double)sgi;
    const double k = (double)(2*swap + 4*((!swap) & xneg) + big*sgi);
    const double chi = k*0x1.921fb54442d10p-1, clo = k*0x1.08d313198a2e0p-50;
    const double v = sg*u;
    const double h = chi + v, hl = (chi - h) + v;                      /* Fast2Sum: chi = 0 or > |v| */
    const double l = hl + (clo + sg*tail);
    /* (h + l) sc, rounded once onto the subnormal grid when subnormal */
    const double sc = att__pick64(tn, 0x1p-80, 1.0), isc = att__pick64(tn, 0x1p80, 1.0);
    const double hs = h*sc, es = h - hs*isc;
    const double fs = (double)(fabs(hs) < 0x1p-1022);
    const double rsub = hs + ((es + l)*fs)*sc, rnrm = (h + l)*sc;
    return copysign(rnrm + fs*(rsub - rnrm), y);
}

/*
 * att__sin_f64, att__cos_f64: sin and cos for the functions below.  For
 * |x| <= 2^25 (every attitude angle) they are the library's own, branch-free
 * and libm-independent; beyond, and for inf and NaN, they return <math.h>'s
 * sin / cos(x).  att__sincos_core_f64 is that branch-free part (NaN where
 * |x| > 2^25 or x is not finite); the NumPy extension's vectorised block loops
 * call it directly and recompute a block row by row when a result is NaN.  Method:
 *   k = nearest integer to x 2/pi; r = x - k pi/2 as a double-double rh + rl by
 *   Cody-Waite (pi/2 = C0 + C1 + C2 + C3, C0..C2 of 28 bits so k Ci is exact,
 *   the rounding errors of the subtractions kept by TwoSum), |r| <= pi/4 + tiny;
 *   sin r = rh + (rh z P(z) + rl (1 - z/2)), cos r = 1 - z/2 + z^2 Q(z) - rh rl
 *   (the rounding errors of z = rh^2 and of 1 - z/2 recovered), P, Q minimax of degree
 *   5 (tools/fit_elementary.py, relative error 2^-57.9 and 2^-63.9);
 *   quadrant k mod 4 by bit-mask blends and an exact sign factor; sin x = x for
 *   |x| < 2^-27 (signed zeros kept, no subnormal arithmetic).
 * Error (tests/test_elementary.py against mpmath): at most 0.75 ulp (measured 0.681 sin, 0.667 cos),
 * the worst cases of the reduction (x nearest a multiple of pi/2) included.
 */
static inline void att__sincos_core_f64(double x, double *s, double *c)
{
    const double ax = fabs(x);
    const int ok = ax <= 0x1p25;                   /* also false for NaN */
    const int tiny = ax < 0x1p-27;
    const double xs = att__zero_if64(x, (!ok) | tiny);               /* no overflow, no subnormals */
    const double kshift = xs*0x1.45f306dc9c883p-1 + 0x1.8p52;   /* k in the low bits */
    const double kd = kshift - 0x1.8p52;
    uint64_t kbits;
    int q;
    memcpy(&kbits, &kshift, sizeof kbits);
    q = (int)(kbits & 3u);                          /* k mod 4 (not (int)kd: that does not vectorise) */
    /* r = xs - kd pi/2: kd C0 .. kd C2 exact, xs - kd C0 exact (Sterbenz), TwoSum for the rest */
    const double u = xs - kd*0x1.921fb54000000p+0;
    const double t1 = kd*0x1.10b4612000000p-30, a1 = u - t1, b1 = a1 - u;
    const double e1 = (u - (a1 - b1)) - (t1 + b1);
    const double t2 = kd*-0x1.676733a000000p-60, a2 = a1 - t2, b2 = a2 - a1;
    const double e2 = (a1 - (a2 - b2)) - (t2 + b2);
    const double e = (e1 + e2) - kd*-0x1.d1fc8f8cbb5bfp-89;
    const double rh = a2 + e, rl = (a2 - rh) + e;
    const double z = rh*rh;
    const double ps = -0x1.5555555555548p-3 + z*(0x1.111111110f730p-7 + z*(-0x1.a01a019be9218p-13
                      + z*(0x1.71de35552b710p-19 + z*(-0x1.ae5e4b8409716p-26 + z*0x1.5d8b55a358d93p-33))));
    const double pc = 0x1.555555555554bp-5 + z*(-0x1.6c16c16c15013p-10 + z*(0x1.a01a019c8ed07p-16
                      + z*(-0x1.27e4f7f1410cfp-22 + z*(0x1.1ee9db8e2d440p-29 + z*-0x1.8fa65e8f4c18bp-37))));
    const double hz = 0.5*z, w = 1.0 - hz;
    const double sr = rh + ((rh*z)*ps + rl*(1.0 - hz));
    const double hzl = 0.5*att__resid64(z, rh, rh);            /* -(rh^2 - z)/2, exact */
    const double cr = w + ((((1.0 - w) - hz) + hzl) + ((z*z)*pc - rh*rl));
    /* quadrant q mod 4: sin x = (S, C, -S, -C)[q], cos x = (C, -S, -C, S)[q] */
    const int odd = q & 1;
    const double sx = att__sel64(odd, cr, sr)*(double)(1 - (q & 2));
    const double cx = att__sel64(odd, sr, cr)*(double)(1 - ((q + 1) & 2));
    *s = att__sel64(ok, att__sel64(tiny, x, sx), (double)NAN);
    *c = att__sel64(ok, cx, (double)NAN);
}

/* sin and cos of x together: the own core for |x| <= 2^25, libm beyond (and for inf,
 * NaN); declared const for GCC and clang (a pure function of x) */
typedef struct { double s, c; } att__sc64;

#if defined(__GNUC__)
__attribute__((const))
#endif
static inline att__sc64 att__sincos_f64(double x)
{
    att__sc64 r;
    if (fabs(x) <= 0x1p25) {
        att__sincos_core_f64(x, &r.s, &r.c);
    } else {
        r.s = sin(x);
        r.c = cos(x);
    }
    return r;
}

static inline double att__sin_f64(double x)
{
    return att__sincos_f64(x).s;
}

static inline double att__cos_f64(double x)
{
    return att__sincos_f64(x).c;
}
#endif

/*
 * Skew-symmetric cross-product matrix, [v]x b = v x b.
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_skew_f64(const double v[3], double S[9])
{
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    S[0] = 0.0;
    S[1] = -v2;
    S[2] = v1;
    S[3] = v2;
    S[4] = 0.0;
    S[5] = -v0;
    S[6] = -v1;
    S[7] = v0;
    S[8] = 0.0;
}

/*
 * Rotate v by theta about the unit axis k (Rodrigues).
 * Operations: 22 mul, 11 add, 3 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_f64(const double k[3], double theta, const double v[3], double v_rot[3])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    const double c = att__cos_f64(theta);
    const double s = att__sin_f64(theta);
    const double h = att__sin_f64(0.5*theta);
    const double oc = 2.0*h*h;
    const double d = oc*(k0*v0 + k1*v1 + k2*v2);
    v_rot[0] = c*v0 + d*k0 + s*(k1*v2 - k2*v1);
    v_rot[1] = c*v1 + d*k1 + s*(k2*v0 - k0*v2);
    v_rot[2] = c*v2 + d*k2 + s*(k0*v1 - k1*v0);
}

/*
 * DCM of the rotation by theta about the unit axis k.
 * Operations: 17 mul, 10 add, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_f64(const double k[3], double theta, double R[9])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double s = att__sin_f64(theta);
    const double h = att__sin_f64(0.5*theta);
    const double oc = 2.0*h*h;
    const double zt7 = k1*k2*oc;
    const double zt0 = 1.0 - oc;
    const double zt1 = k2*s;
    const double zt2 = k0*oc;
    const double zt3 = k1*zt2;
    const double zt4 = k1*s;
    const double zt5 = k2*zt2;
    const double zt6 = k0*s;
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
void att_axis_angle_to_quat_f64(const double k[3], double theta, double q[4])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double zt0 = 0.5*theta;
    const double c = att__cos_f64(zt0);
    const double s = att__sin_f64(zt0);
    q[0] = c;
    q[1] = k0*s;
    q[2] = k1*s;
    q[3] = k2*s;
}

/*
 * DCM of a unit quaternion (form 1 - 2(y^2+z^2) on the diagonal).
 * Operations: 12 mul, 11 add, 2 neg (worst-case path, called functions included).
 */
void att_quat_to_dcm_f64(const double q[4], double R[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double t1 = 2.0*q1;
    const double t2 = 2.0*q2;
    const double t3 = 2.0*q3;
    const double zt6 = q1*t2;
    const double zt7 = q1*t3;
    const double zt8 = q2*t3;
    const double zt0 = q2*t2;
    const double zt1 = q3*t3 - 1.0;
    const double zt2 = q0*t3;
    const double zt3 = q0*t2;
    const double zt4 = q1*t1;
    const double zt5 = q0*t1;
    R[0] = -zt0 - zt1;
    R[1] = zt6 - zt2;
    R[2] = zt3 + zt7;
    R[3] = zt2 + zt6;
    R[4] = -zt1 - zt4;
    R[5] = zt8 - zt5;
    R[6] = zt7 - zt3;
    R[7] = zt5 + zt8;
    R[8] = 1.0 - zt0 - zt4;
}

/*
 * Hamilton product p (x) q.
 * Operations: 16 mul, 12 add (worst-case path, called functions included).
 */
void att_quat_multiply_f64(const double p[4], const double q[4], double r[4])
{
    const double p0 = p[0];
    const double p1 = p[1];
    const double p2 = p[2];
    const double p3 = p[3];
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    r[0] = p0*q0 - p1*q1 - p2*q2 - p3*q3;
    r[1] = p0*q1 + p1*q0 + p2*q3 - p3*q2;
    r[2] = p0*q2 + p2*q0 + p3*q1 - p1*q3;
    r[3] = p0*q3 + p1*q2 + p3*q0 - p2*q1;
}

/*
 * Conjugate q* = [w, -x, -y, -z] (the inverse for unit q).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_quat_conjugate_f64(const double q[4], double qc[4])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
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
void att_quat_normalize_f64(const double q[4], double qn[4])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double n2r = q0*q0 + q1*q1 + q2*q2 + q3*q3;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double b0;
    double b1;
    double b2;
    double b3;
    double n2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double inv = 1.0/sqrt(n2);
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
void att_quat_rotate_f64(const double q[4], const double v[3], double v_rot[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    const double tx = q2*v2 - q3*v1;
    const double ty = q3*v0 - q1*v2;
    const double tz = q1*v1 - q2*v0;
    const double sx = q0*tx + q2*tz - q3*ty;
    const double sy = q0*ty + q3*tx - q1*tz;
    const double sz = q0*tz + q1*ty - q2*tx;
    const double gx = sx + 0.5*v0;
    const double gy = sy + 0.5*v1;
    const double gz = sz + 0.5*v2;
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
void att_dcm_to_quat_f64(const double R[9], double q[4])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double zt0 = R11 + R22;
    const double sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0;
    const double hp = R00 + 1.0;
    const double hs = zt0;
    const double hm = 1.0 - R00;
    const double hd = R11 - R22;
    const double t0 = hp + hs;
    const double t1 = hp - hs;
    const double t2 = hd + hm;
    const double t3 = hm - hd;
    double qw;
    double qx;
    double qy;
    double qz;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const double zt1 = sqrt(t0);
        const double zt2 = 0.5/zt1;
        qw = 0.5*zt1;
        qx = zt2*(R21 - R12);
        qy = zt2*(R02 - R20);
        qz = zt2*(R10 - R01);
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const double zt3 = sqrt(t1);
        const double zt4 = 0.5/zt3;
        qw = zt4*(R21 - R12);
        qx = 0.5*zt3;
        qy = zt4*(R01 + R10);
        qz = zt4*(R02 + R20);
    } else if (t2 >= t3) {  /* q2 largest */
        const double zt5 = sqrt(t2);
        const double zt6 = 0.5/zt5;
        qw = zt6*(R02 - R20);
        qx = zt6*(R01 + R10);
        qy = 0.5*zt5;
        qz = zt6*(R12 + R21);
    } else {  /* q3 largest */
        const double zt7 = sqrt(t3);
        const double zt8 = 0.5/zt7;
        qw = zt8*(R10 - R01);
        qx = zt8*(R02 + R20);
        qy = zt8*(R12 + R21);
        qz = 0.5*zt7;
    }
    double w;
    double x;
    double y;
    double z;
    if ((qw < 0.0) && (fabs(sum9) <= 9.0)) {  /* w < 0 */
        w = -qw;
        x = -qx;
        y = -qy;
        z = -qz;
    } else if (fabs(sum9) <= 9.0) {  /* w >= 0 */
        w = qw;
        x = qx;
        y = qy;
        z = qz;
    } else {  /* non-finite entry: NaN */
        w = (double)NAN;
        x = (double)NAN;
        y = (double)NAN;
        z = (double)NAN;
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
void att_rotvec_to_quat_f64(const double phi[3], double q[4])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    double u0;
    double u1;
    double u2;
    double mh;
    if (t2 <= ATT_FINITE_F64) {  /* |phi|^2 finite: unused */
        u0 = 0.0;
        u1 = 0.0;
        u2 = 0.0;
        mh = 0.0;
    } else {  /* |phi|^2 overflows */
        const double zt0 = fabs(phi0);
        const double zt1 = fabs(phi1);
        const double zt2 = fabs(phi2);
        const double zt3 = 1.0/(0.25*zt0 + 0.25*zt1 + 0.25*zt2);
        u0 = phi0*zt3;
        u1 = phi1*zt3;
        u2 = phi2*zt3;
        mh = 0.125*zt0 + 0.125*zt1 + 0.125*zt2;
    }
    double w;
    double x;
    double y;
    double z;
    if (t2 < ATT_ROTVEC_SMALL_F64) {  /* Taylor */
        const double zt4 = t2*(0.00026041666666666666*t2 - 0.020833333333333332) + 0.5;
        w = t2*(0.0026041666666666665*t2 - 0.125) + 1.0;
        x = phi0*zt4;
        y = phi1*zt4;
        z = phi2*zt4;
    } else if (t2 <= ATT_FINITE_F64) {  /* closed form */
        const double zt5 = sqrt(t2);
        const double zt6 = 0.5*zt5;
        const double zt7 = att__sin_f64(zt6)/zt5;
        w = att__cos_f64(zt6);
        x = phi0*zt7;
        y = phi1*zt7;
        z = phi2*zt7;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        const double zt8 = sqrt(u0*u0 + u1*u1 + u2*u2);
        const double zt9 = mh*zt8;
        const double zt10 = att__sin_f64(zt9)/zt8;
        w = att__cos_f64(zt9);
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
void att_rotvec_to_dcm_f64(const double phi[3], double R[9])
{
    double out_q[4];
    att_rotvec_to_quat_f64(phi, out_q);
    double out_R[9];
    att_quat_to_dcm_f64(out_q, out_R);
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
void att_rotvec_to_dcm_small_f64(const double phi[3], double R[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    R[0] = 1.0;
    R[1] = -phi2;
    R[2] = phi1;
    R[3] = phi2;
    R[4] = 1.0;
    R[5] = -phi0;
    R[6] = -phi1;
    R[7] = phi0;
    R[8] = 1.0;
}

/*
 * Rotation vector of q: 2 atan2(|v|, w) v/|v| with w >= 0 (atan2, not acos: accurate near 0 and
 * pi; Taylor form of atan(u)/u below the derived switch point).
 * Operations: 23 mul, 10 add, 4 neg, 3 div, 1 sqrt, 1 trans, 7 cmp, 5 branch, 4 abs (worst-case
 * path, called functions included).
 */
void att_quat_to_rotvec_f64(const double q[4], double phi[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double a0;
    double a1;
    double a2;
    double a3;
    if (q0 < 0.0) {  /* w < 0 */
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
    const double ww = a0*a0;
    const double vv = a1*a1 + a2*a2 + a3*a3;
    const double n2r = vv + ww;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = a0;
        u1 = a1;
        u2 = a2;
        u3 = a3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(a0) + 2251799813685248.0*fabs(a1) + 2251799813685248.0*fabs(a2) + 2251799813685248.0*fabs(a3));
        u0 = a0*zt0;
        u1 = a1*zt0;
        u2 = a2*zt0;
        u3 = a3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2) + 0.25*fabs(a3));
        u0 = a0*zt1;
        u1 = a1*zt1;
        u2 = a2*zt1;
        u3 = a3*zt1;
    }
    double b0;
    double b1;
    double b2;
    double b3;
    double w2;
    double s2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double f;
    if (s2 < w2*ATT_ATAN_SMALL_F64) {  /* Taylor */
        const double zt2 = s2/w2;
        f = 2.0*(zt2*(0.2*zt2 - 0.3333333333333333) + 1.0)/b0;
    } else {  /* closed form */
        const double zt3 = sqrt(s2);
        f = 2.0*att__atan2_f64(zt3, b0)/zt3;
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
void att_dcm_to_rotvec_f64(const double R[9], double phi[3])
{
    double out_q[4];
    att_dcm_to_quat_f64(R, out_q);
    double out_phi[3];
    att_quat_to_rotvec_f64(out_q, out_phi);
    phi[0] = out_phi[0];
    phi[1] = out_phi[1];
    phi[2] = out_phi[2];
}

/*
 * DCM of intrinsic xyz: R_x(a1) R_y(a2) R_z(a3).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__cos_f64(angles0);
    const double zt9 = zt1*zt4;
    const double zt5 = zt2*zt4;
    const double zt6 = att__sin_f64(angles0);
    const double zt7 = zt1*zt6;
    const double zt8 = zt2*zt6;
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
void att_euler_xyz_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles0;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles1;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt0);
    const double zt8 = att__cos_f64(zt2);
    const double zt9 = att__cos_f64(zt4);
    const double zt10 = zt5*zt8;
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
void att_quat_to_euler_xyz_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q2;
    const double p2 = q1 + q3;
    const double m1 = q0 - q2;
    const double m2 = q1 - q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u2;
        const double zt3 = u1 + u3;
        const double zt4 = u0 - u2;
        const double zt5 = u1 - u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt6 = M1*P2;
        const double zt7 = M2*P1;
        const double zt8 = M1*P1;
        const double zt9 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f64(zt6 - zt7, zt8 + zt9);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_xyz_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R01;
    const double x3 = R00;
    const double y1_ = -R12;
    const double x1 = R22;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(R02, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(R02, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R20*s3 + R21*c3, R10*s3 + R11*c3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_xzy_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles1);
    const double zt3 = att__sin_f64(angles2);
    const double zt4 = att__sin_f64(angles0);
    const double zt5 = zt3*zt4;
    const double zt6 = att__cos_f64(angles0);
    const double zt9 = zt3*zt6;
    const double zt7 = zt1*zt6;
    const double zt8 = zt1*zt4;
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
void att_euler_xzy_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles0;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles1;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt0);
    const double zt8 = att__cos_f64(zt2);
    const double zt9 = att__cos_f64(zt4);
    const double zt10 = zt8*zt9;
    const double zt11 = zt3*zt9;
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
void att_quat_to_euler_xzy_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q3;
    const double p2 = q1 - q2;
    const double m1 = q0 - q3;
    const double m2 = q1 + q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u3;
        const double zt3 = u1 - u2;
        const double zt4 = u0 - u3;
        const double zt5 = u1 + u2;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt9 = M2*P1;
        const double zt6 = M1*P2;
        const double zt7 = M1*P1;
        const double zt8 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f64(zt9 - zt6, zt7 + zt8);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_xzy_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R02;
    const double x3 = R00;
    const double y1_ = R21;
    const double x1 = R11;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(-R01, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(-R01, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R10*s3 - R12*c3, R22*c3 - R20*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_yxz_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__sin_f64(angles0);
    const double zt5 = att__sin_f64(angles2);
    const double zt9 = zt0*zt5;
    const double zt6 = zt4*zt5;
    const double zt7 = zt1*zt4;
    const double zt8 = att__cos_f64(angles1);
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
void att_euler_yxz_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt0);
    const double zt8 = att__cos_f64(zt2);
    const double zt9 = att__cos_f64(zt4);
    const double zt10 = zt8*zt9;
    const double zt11 = zt3*zt9;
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
void att_quat_to_euler_yxz_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q1;
    const double p2 = q2 - q3;
    const double m1 = q0 - q1;
    const double m2 = q2 + q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u1;
        const double zt3 = u2 - u3;
        const double zt4 = u0 - u1;
        const double zt5 = u2 + u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt9 = M2*P1;
        const double zt6 = M1*P2;
        const double zt7 = M1*P1;
        const double zt8 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f64(zt9 - zt6, zt7 + zt8);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_yxz_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R10;
    const double x3 = R11;
    const double y1_ = R02;
    const double x1 = R22;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(-R12, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(-R12, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R21*s3 - R20*c3, R00*c3 - R01*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_yzx_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles1);
    const double zt2 = att__sin_f64(angles0);
    const double zt3 = att__sin_f64(angles2);
    const double zt4 = zt2*zt3;
    const double zt5 = att__sin_f64(angles1);
    const double zt6 = att__cos_f64(angles2);
    const double zt9 = zt0*zt6;
    const double zt7 = zt2*zt6;
    const double zt8 = zt0*zt3;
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
void att_euler_yzx_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles1;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt2);
    const double zt8 = att__cos_f64(zt4);
    const double zt9 = att__cos_f64(zt0);
    const double zt10 = zt3*zt8;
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
void att_quat_to_euler_yzx_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q3;
    const double p2 = q1 + q2;
    const double m1 = q0 - q3;
    const double m2 = q2 - q1;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u3;
        const double zt3 = u1 + u2;
        const double zt4 = u0 - u3;
        const double zt5 = u2 - u1;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt6 = M1*P2;
        const double zt7 = M2*P1;
        const double zt8 = M1*P1;
        const double zt9 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f64(zt6 - zt7, zt8 + zt9);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_yzx_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R12;
    const double x3 = R11;
    const double y1_ = -R20;
    const double x1 = R00;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(R10, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(R10, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R01*s3 + R02*c3, R21*s3 + R22*c3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_zxy_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt9 = zt0*zt1;
    const double zt2 = att__sin_f64(angles1);
    const double zt3 = att__sin_f64(angles0);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = zt3*zt4;
    const double zt6 = att__cos_f64(angles1);
    const double zt7 = zt0*zt4;
    const double zt8 = zt1*zt3;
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
void att_euler_zxy_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt2);
    const double zt8 = att__cos_f64(zt0);
    const double zt9 = att__cos_f64(zt4);
    const double zt10 = zt3*zt9;
    const double zt11 = zt5*zt7;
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
void att_quat_to_euler_zxy_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q1;
    const double p2 = q2 + q3;
    const double m1 = q0 - q1;
    const double m2 = q3 - q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u1;
        const double zt3 = u2 + u3;
        const double zt4 = u0 - u1;
        const double zt5 = u3 - u2;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt6 = M1*P2;
        const double zt7 = M2*P1;
        const double zt8 = M1*P1;
        const double zt9 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt7, zt8 - zt9);
        r3 = att__atan2_f64(zt6 - zt7, zt8 + zt9);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_zxy_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R20;
    const double x3 = R22;
    const double y1_ = -R01;
    const double x1 = R11;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(R21, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(R21, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R10*c3 + R12*s3, R00*c3 + R02*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_zyx_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles1);
    const double zt2 = att__sin_f64(angles0);
    const double zt3 = att__cos_f64(angles2);
    const double zt4 = zt2*zt3;
    const double zt5 = att__sin_f64(angles1);
    const double zt6 = att__sin_f64(angles2);
    const double zt9 = zt0*zt6;
    const double zt7 = zt2*zt6;
    const double zt8 = zt0*zt3;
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
void att_euler_zyx_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles1;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt0);
    const double zt8 = att__cos_f64(zt2);
    const double zt9 = att__cos_f64(zt4);
    const double zt12 = zt8*zt9;
    const double zt10 = zt3*zt9;
    const double zt11 = zt5*zt8;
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
void att_quat_to_euler_zyx_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q2;
    const double p2 = q3 - q1;
    const double m1 = q0 - q2;
    const double m2 = q1 + q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt2 = u0 + u2;
        const double zt3 = u3 - u1;
        const double zt4 = u0 - u2;
        const double zt5 = u1 + u3;
        P1 = zt2;
        P2 = zt3;
        M1 = zt4;
        M2 = zt5;
        sP = zt2*zt2 + zt3*zt3;
        sM = zt4*zt4 + zt5*zt5;
    }
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nP, nM) - 1.5707963267948966;
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt9 = M2*P1;
        const double zt6 = M1*P2;
        const double zt7 = M1*P1;
        const double zt8 = M2*P2;
        r1 = att__atan2_f64(zt6 + zt9, zt7 - zt8);
        r3 = att__atan2_f64(zt9 - zt6, zt7 + zt8);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_zyx_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R21;
    const double x3 = R22;
    const double y1_ = R10;
    const double x1 = R00;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(-R20, n1);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(-R20, n1);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R02*s3 - R01*c3, R11*c3 - R12*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_xyx_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__sin_f64(angles2);
    const double zt3 = att__cos_f64(angles2);
    const double zt4 = att__sin_f64(angles0);
    const double zt5 = att__cos_f64(angles0);
    const double zt6 = zt2*zt4;
    const double zt7 = zt2*zt5;
    const double zt8 = zt3*zt4;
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
void att_euler_xyx_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles1;
    const double zt3 = att__cos_f64(zt2);
    const double zt4 = 0.5*angles0;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt4);
    const double zt8 = att__cos_f64(zt0);
    const double zt9 = att__sin_f64(zt2);
    const double zt10 = zt1*zt9;
    const double zt11 = zt8*zt9;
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
void att_quat_to_euler_xyx_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q1;
    const double m1 = q2;
    const double m2 = q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_xyx_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R01;
    const double x3 = R02;
    const double y1_ = R10;
    const double x1 = -R20;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R00);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R21*c3 - R22*s3, R11*c3 - R12*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_xzx_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double zt4 = att__cos_f64(angles0);
    const double zt5 = att__sin_f64(angles0);
    const double zt6 = zt3*zt5;
    const double zt7 = zt2*zt5;
    const double zt8 = zt3*zt4;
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
void att_euler_xzx_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles1;
    const double zt3 = att__cos_f64(zt2);
    const double zt4 = 0.5*angles0;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt4);
    const double zt8 = att__cos_f64(zt0);
    const double zt9 = att__sin_f64(zt2);
    const double zt11 = zt7*zt9;
    const double zt10 = zt5*zt9;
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
void att_quat_to_euler_xzx_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q1;
    const double m1 = q3;
    const double m2 = -q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_xzx_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R02;
    const double x3 = -R01;
    const double y1_ = R20;
    const double x1 = R10;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R00);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R00);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(-R11*s3 - R12*c3, R21*s3 + R22*c3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_yxy_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt9 = zt0*zt1;
    const double zt2 = att__cos_f64(angles1);
    const double zt3 = att__sin_f64(angles0);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = zt3*zt4;
    const double zt6 = att__sin_f64(angles1);
    const double zt7 = zt0*zt4;
    const double zt8 = zt1*zt3;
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
void att_euler_yxy_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt2);
    const double zt8 = att__cos_f64(zt4);
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = zt3*zt8;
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
void att_quat_to_euler_yxy_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q2;
    const double m1 = q1;
    const double m2 = -q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_yxy_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R10;
    const double x3 = -R12;
    const double y1_ = R01;
    const double x1 = R21;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R11);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(-R20*c3 - R22*s3, R00*c3 + R02*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_yzy_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__sin_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles0);
    const double zt4 = att__cos_f64(angles1);
    const double zt5 = att__cos_f64(angles2);
    const double zt6 = att__sin_f64(angles1);
    const double zt7 = zt0*zt5;
    const double zt8 = zt1*zt3;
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
void att_euler_yzy_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__sin_f64(zt0);
    const double zt2 = 0.5*angles1;
    const double zt3 = att__cos_f64(zt2);
    const double zt4 = 0.5*angles0;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt4);
    const double zt8 = att__cos_f64(zt0);
    const double zt9 = att__sin_f64(zt2);
    const double zt10 = zt8*zt9;
    const double zt11 = zt1*zt9;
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
void att_quat_to_euler_yzy_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q2;
    const double m1 = q3;
    const double m2 = q1;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_yzy_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R12;
    const double x3 = R10;
    const double y1_ = R21;
    const double x1 = -R01;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R11);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R11);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R02*c3 - R00*s3, R22*c3 - R20*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_zxz_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__cos_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt9 = zt0*zt1;
    const double zt2 = att__cos_f64(angles1);
    const double zt3 = att__sin_f64(angles0);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = zt3*zt4;
    const double zt6 = zt0*zt4;
    const double zt7 = zt1*zt3;
    const double zt8 = att__sin_f64(angles1);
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
void att_euler_zxz_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt2);
    const double zt8 = att__cos_f64(zt4);
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = zt3*zt8;
    const double zt11 = zt5*zt7;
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
void att_quat_to_euler_zxz_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q3;
    const double m1 = q1;
    const double m2 = q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_zxz_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R20;
    const double x3 = R21;
    const double y1_ = R02;
    const double x1 = -R12;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R22);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(R10*c3 - R11*s3, R00*c3 - R01*s3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_euler_zyz_to_dcm_f64(const double angles[3], double R[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__sin_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles0);
    const double zt4 = att__cos_f64(angles1);
    const double zt5 = att__cos_f64(angles2);
    const double zt6 = zt0*zt5;
    const double zt7 = zt1*zt3;
    const double zt8 = att__sin_f64(angles1);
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
void att_euler_zyz_to_quat_f64(const double angles[3], double q[4])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles2;
    const double zt5 = att__sin_f64(zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = att__cos_f64(zt2);
    const double zt8 = att__cos_f64(zt4);
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = zt3*zt8;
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
void att_quat_to_euler_zyz_f64(const double q[4], double angles[3])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q3;
    const double m1 = q2;
    const double m2 = -q1;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    const double nP = sqrt(sP);
    const double nM = sqrt(sM);
    const double e2 = 2.0*att__atan2_f64(nM, nP);
    double r1;
    double r3;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        r1 = att__atan2_f64(2.0*P1*P2, P1*P1 - P2*P2);
        r3 = 0.0;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        r1 = att__atan2_f64(2.0*M1*M2, M1*M1 - M2*M2);
        r3 = 0.0;
    } else {  /* regular */
        const double zt2 = M1*P2;
        const double zt3 = M2*P1;
        const double zt4 = M1*P1;
        const double zt5 = M2*P2;
        r1 = att__atan2_f64(zt2 + zt3, zt4 - zt5);
        r3 = att__atan2_f64(zt2 - zt3, zt4 + zt5);
    }
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_dcm_to_euler_zyz_f64(const double R[9], double angles[3])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R21;
    const double x3 = -R20;
    const double y1_ = R12;
    const double x1 = R02;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double r3;
    double c3;
    double s3;
    double e2;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        r3 = 0.0;
        c3 = 1.0;
        s3 = 0.0;
        e2 = att__atan2_f64(n1, R22);
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        r3 = att__atan2_f64(y3, x3);
        c3 = x3;
        s3 = y3;
        e2 = att__atan2_f64(n1, R22);
    } else {  /* non-finite entry: NaN */
        r3 = (double)NAN;
        c3 = (double)NAN;
        s3 = (double)NAN;
        e2 = (double)NAN;
    }
    const double r1 = att__atan2_f64(-R00*s3 - R01*c3, R10*s3 + R11*c3);
    double e1;
    if (r1 <= -3.141592653589793) {  /* -pi -> pi */
        e1 = r1 + 6.283185307179586;
    } else {  /* in range */
        e1 = r1;
    }
    double e3;
    if (r3 <= -3.141592653589793) {  /* -pi -> pi */
        e3 = r3 + 6.283185307179586;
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
void att_rpy_to_dcm_f64(const double rpy[3], double R[9])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_R[9];
    att_euler_zyx_to_dcm_f64(in_angles, out_R);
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
void att_rpy_to_quat_f64(const double rpy[3], double q[4])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_q[4];
    att_euler_zyx_to_quat_f64(in_angles, out_q);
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
void att_quat_to_rpy_f64(const double q[4], double rpy[3])
{
    double out_angles[3];
    att_quat_to_euler_zyx_f64(q, out_angles);
    rpy[0] = out_angles[2];
    rpy[1] = out_angles[1];
    rpy[2] = out_angles[0];
}

/*
 * Roll, pitch, yaw of a DCM.
 * Operations: 8 mul, 14 add, 1 neg, 1 sqrt, 3 trans, 5 cmp, 4 branch, 1 call, 2 abs (worst-case
 * path, called functions included).
 */
void att_dcm_to_rpy_f64(const double R[9], double rpy[3])
{
    double out_angles[3];
    att_dcm_to_euler_zyx_f64(R, out_angles);
    rpy[0] = out_angles[2];
    rpy[1] = out_angles[1];
    rpy[2] = out_angles[0];
}

/*
 * C_b^n of the seed's section IV attitude [pitch, roll, yaw] (intrinsic zxy).
 * Operations: 12 mul, 4 add, 2 neg, 6 trans, 1 call (worst-case path, called functions
 * included).
 */
void att_att_to_dcm_f64(const double att[3], double R[9])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double in_angles[3] = {att2, att0, att1};
    double out_R[9];
    att_euler_zxy_to_dcm_f64(in_angles, out_R);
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
void att_dcm_to_att_f64(const double R[9], double att[3])
{
    double out_angles[3];
    att_dcm_to_euler_zxy_f64(R, out_angles);
    att[0] = out_angles[1];
    att[1] = out_angles[2];
    att[2] = out_angles[0];
}

/*
 * Quaternion kinematics qdot = 1/2 q (x) [0, omega], omega the body rate; derived from q(t + h)
 * = q(t) (x) q_exp(omega h). Keeps |q| (q . qdot = 0); an attitude q has |q| = 1.
 * Operations: 15 mul, 8 add, 1 neg (worst-case path, called functions included).
 */
void att_quat_derivative_f64(const double q[4], const double omega[3], double qdot[4])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double hx = 0.5*omega0;
    const double hy = 0.5*omega1;
    const double hz = 0.5*omega2;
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
void att_dcm_derivative_f64(const double R[9], const double omega[3], double Rdot[9])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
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
void att_quat_integrate_f64(const double q[4], const double omega[3], double dt, double q_next[4])
{
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    double out_r[4];
    att_quat_multiply_f64(q, out_q, out_r);
    double out_qn[4];
    att_quat_normalize_f64(out_r, out_qn);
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
void att_dcm_integrate_f64(const double R[9], const double omega[3], double dt, double R_next[9])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_R[9];
    att_rotvec_to_dcm_f64(in_phi, out_R);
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
void att_euler_xyz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = c3*zt0 + rates1*s3;
        w1 = c3*rates1 - s3*zt0;
        w2 = rates0*s2 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_xyz_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega0*zt0;
        const double zt2 = omega1*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega1 + omega0*s3;
        r3 = omega2 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_xzy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = c3*zt0 - rates1*s3;
        w1 = rates2 - rates0*s2;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_xzy_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega0*zt0;
        const double zt2 = omega2*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega2 - omega0*s3;
        r3 = omega1 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_yxz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = c3*rates1 + s3*zt0;
        w1 = c3*zt0 - rates1*s3;
        w2 = rates2 - rates0*s2;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_yxz_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega1*zt0;
        const double zt2 = omega0*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega0 - omega1*s3;
        r3 = omega2 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_yzx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = rates0*s2 + rates2;
        w1 = c3*zt0 + rates1*s3;
        w2 = c3*rates1 - s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_yzx_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega1*zt0;
        const double zt2 = omega2*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega2 + omega1*s3;
        r3 = omega0 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_zxy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = c3*rates1 - s3*zt0;
        w1 = rates0*s2 + rates2;
        w2 = c3*zt0 + rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_zxy_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega2*zt0;
        const double zt2 = omega0*s3*zt0;
        r1 = zt1 - zt2;
        r2 = c3*omega0 + omega2*s3;
        r3 = omega1 + s2*zt2 - s2*zt1;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_zyx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = c2*rates0;
        w0 = rates2 - rates0*s2;
        w1 = c3*rates1 + s3*zt0;
        w2 = c3*zt0 - rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_zyx_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega2*zt0;
        const double zt2 = omega1*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega1 - omega2*s3;
        r3 = omega0 + s2*zt1 + s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_xyx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = c2*rates0 + rates2;
        w1 = c3*rates1 + s3*zt0;
        w2 = c3*zt0 - rates1*s3;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_xyx_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega2*zt0;
        const double zt2 = omega1*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega1 - omega2*s3;
        r3 = omega0 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_xzx_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = c2*rates0 + rates2;
        w1 = rates1*s3 - c3*zt0;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_xzx_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt2 = omega2*s3*zt0;
        const double zt1 = c3*omega1*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega2 + omega1*s3;
        r3 = c2*zt1 + omega0 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_yxy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = c3*rates1 + s3*zt0;
        w1 = c2*rates0 + rates2;
        w2 = rates1*s3 - c3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_yxy_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt2 = omega0*s3*zt0;
        const double zt1 = c3*omega2*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega0 + omega2*s3;
        r3 = c2*zt1 + omega1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_yzy_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = c3*zt0 - rates1*s3;
        w1 = c2*rates0 + rates2;
        w2 = c3*rates1 + s3*zt0;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_yzy_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega0*zt0;
        const double zt2 = omega2*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega2 - omega0*s3;
        r3 = omega1 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_zxz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = c3*rates1 + s3*zt0;
        w1 = c3*zt0 - rates1*s3;
        w2 = c2*rates0 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_zxz_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*omega1*zt0;
        const double zt2 = omega0*s3*zt0;
        r1 = zt1 + zt2;
        r2 = c3*omega0 - omega1*s3;
        r3 = omega2 - c2*zt1 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_euler_zyz_rates_to_omega_f64(const double angles[3], const double rates[3], double omega[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double rates2 = rates[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double w0;
    double w1;
    double w2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt0 = rates0*s2;
        w0 = rates1*s3 - c3*zt0;
        w1 = c3*rates1 + s3*zt0;
        w2 = c2*rates0 + rates2;
    } else {  /* non-finite first angle: NaN */
        w0 = (double)NAN;
        w1 = (double)NAN;
        w2 = (double)NAN;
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
void att_omega_to_euler_zyz_rates_f64(const double angles[3], const double omega[3], double rates[3])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double r1;
    double r2;
    double r3;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt2 = omega1*s3*zt0;
        const double zt1 = c3*omega0*zt0;
        r1 = zt2 - zt1;
        r2 = c3*omega1 + omega0*s3;
        r3 = c2*zt1 + omega2 - c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        r1 = (double)NAN;
        r2 = (double)NAN;
        r3 = (double)NAN;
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
void att_rpy_rates_to_omega_f64(const double rpy[3], const double rpy_rates[3], double omega[3])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double rpy_rates0 = rpy_rates[0];
    const double rpy_rates1 = rpy_rates[1];
    const double rpy_rates2 = rpy_rates[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    const double in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    double out_omega[3];
    att_euler_zyx_rates_to_omega_f64(in_angles, in_rates, out_omega);
    omega[0] = out_omega[0];
    omega[1] = out_omega[1];
    omega[2] = out_omega[2];
}

/*
 * Roll, pitch, yaw rates of the body rate omega; NaN at pitch = +-pi/2 (gimbal lock).
 * Operations: 8 mul, 4 add, 1 div, 4 trans, 2 cmp, 1 branch, 1 call, 2 abs (worst-case path,
 * called functions included).
 */
void att_omega_to_rpy_rates_f64(const double rpy[3], const double omega[3], double rpy_rates[3])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_rates[3];
    att_omega_to_euler_zyx_rates_f64(in_angles, omega, out_rates);
    rpy_rates[0] = out_rates[2];
    rpy_rates[1] = out_rates[1];
    rpy_rates[2] = out_rates[0];
}

/*
 * Body rate of the seed's section IV attitude [pitch, roll, yaw] changing at att_rates.
 * Operations: 6 mul, 3 add, 4 trans, 1 cmp, 1 branch, 1 call, 1 abs (worst-case path, called
 * functions included).
 */
void att_att_rates_to_omega_f64(const double att[3], const double att_rates[3], double omega[3])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double att_rates0 = att_rates[0];
    const double att_rates1 = att_rates[1];
    const double att_rates2 = att_rates[2];
    const double in_angles[3] = {att2, att0, att1};
    const double in_rates[3] = {att_rates2, att_rates0, att_rates1};
    double out_omega[3];
    att_euler_zxy_rates_to_omega_f64(in_angles, in_rates, out_omega);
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
void att_omega_to_att_rates_f64(const double att[3], const double omega[3], double att_rates[3])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double in_angles[3] = {att2, att0, att1};
    double out_rates[3];
    att_omega_to_euler_zxy_rates_f64(in_angles, omega, out_rates);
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
void att_rotvec_derivative_f64(const double phi[3], const double omega[3], double phi_dot[3])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double cx = omega2*phi1 - omega1*phi2;
    const double cy = omega0*phi2 - omega2*phi0;
    const double cz = omega1*phi0 - omega0*phi1;
    double dc;
    if (t2 < ATT_BORTZ_SMALL_F64) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.953517427037546e-23*t2 + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else {  /* closed form */
        const double zt0 = 0.5*sqrt(t2);
        dc = (1.0 - zt0/tan(zt0))/t2;
    }
    phi_dot[0] = 0.5*cx + dc*(cz*phi1 - cy*phi2) + omega0;
    phi_dot[1] = 0.5*cy + dc*(cx*phi2 - cz*phi0) + omega1;
    phi_dot[2] = 0.5*cz + dc*(cy*phi0 - cx*phi1) + omega2;
}

/*
 * Coning-compensated rotation vector from N = 1 gyro angle increments over equal subintervals:
 * the plain sum (no coning correction); coning drift per update a^2 (Omega T/1)^3 1/12
 * (half-apex angle a, cone frequency Omega, update time T).
 * Operations: none (worst-case path, called functions included).
 */
void att_coning_rotvec_n1_f64(const double dtheta[3], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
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
void att_coning_rotvec_n2_f64(const double dtheta[6], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double cx = 0.6666666666666666*dtheta00;
    const double cy = 0.6666666666666666*dtheta01;
    const double cz = 0.6666666666666666*dtheta02;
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
void att_coning_rotvec_n3_f64(const double dtheta[9], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double cx = 0.45*dtheta00 + 1.35*dtheta10;
    const double cy = 0.45*dtheta01 + 1.35*dtheta11;
    const double cz = 0.45*dtheta02 + 1.35*dtheta12;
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
void att_coning_rotvec_n4_f64(const double dtheta[12], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double cx = 0.5142857142857142*dtheta00 + 0.8761904761904762*dtheta10 + 2.038095238095238*dtheta20;
    const double cy = 0.5142857142857142*dtheta01 + 0.8761904761904762*dtheta11 + 2.038095238095238*dtheta21;
    const double cz = 0.5142857142857142*dtheta02 + 0.8761904761904762*dtheta12 + 2.038095238095238*dtheta22;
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
void att_coning_rotvec_n5_f64(const double dtheta[15], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double dtheta40 = dtheta[12];
    const double dtheta41 = dtheta[13];
    const double dtheta42 = dtheta[14];
    const double cx = 0.49603174603174605*dtheta00 + 1.0416666666666667*dtheta10 + 1.2896825396825398*dtheta20 + 2.7281746031746033*dtheta30;
    const double cy = 0.49603174603174605*dtheta01 + 1.0416666666666667*dtheta11 + 1.2896825396825398*dtheta21 + 2.7281746031746033*dtheta31;
    const double cz = 0.49603174603174605*dtheta02 + 1.0416666666666667*dtheta12 + 1.2896825396825398*dtheta22 + 2.7281746031746033*dtheta32;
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
void att_coning_rotvec_n6_f64(const double dtheta[18], double phi[3])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double dtheta40 = dtheta[12];
    const double dtheta41 = dtheta[13];
    const double dtheta42 = dtheta[14];
    const double dtheta50 = dtheta[15];
    const double dtheta51 = dtheta[16];
    const double dtheta52 = dtheta[17];
    const double cx = 0.5010822510822511*dtheta00 + 0.9865800865800866*dtheta10 + 1.5792207792207793*dtheta20 + 1.6956709956709957*dtheta30 + 3.4192640692640692*dtheta40;
    const double cy = 0.5010822510822511*dtheta01 + 0.9865800865800866*dtheta11 + 1.5792207792207793*dtheta21 + 1.6956709956709957*dtheta31 + 3.4192640692640692*dtheta41;
    const double cz = 0.5010822510822511*dtheta02 + 0.9865800865800866*dtheta12 + 1.5792207792207793*dtheta22 + 1.6956709956709957*dtheta32 + 3.4192640692640692*dtheta42;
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
void att_so3_right_jacobian_f64(const double phi[3], double Jr[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double tn = sqrt(t2);
    double s;
    double a;
    double b;
    if (t2 < ATT_JR_SMALL_F64) {  /* Taylor */
        s = t2*(0.008333333333333333*t2 - 0.16666666666666666) + 1.0;
        a = t2*(0.001388888888888889*t2 - 0.041666666666666664) + 0.5;
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666;
    } else if (t2 < ATT_JR_SERIES_F64) {  /* closed form, Taylor */
        const double zt0 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666;
        s = 1.0 - t2*zt0;
        a = 2.0*att__sin_f64(0.5*tn)*att__sin_f64(0.5*tn)/(tn*tn);
        b = zt0;
    } else {  /* closed form */
        const double zt1 = att__sin_f64(tn);
        s = zt1/tn;
        a = 2.0*att__sin_f64(0.5*tn)*att__sin_f64(0.5*tn)/(tn*tn);
        b = (tn - zt1)/(tn*tn*tn);
    }
    const double zt6 = b*phi0;
    const double zt7 = b*phi1*phi2;
    const double zt2 = a*phi2;
    const double zt3 = zt6;
    const double zt4 = a*phi1;
    const double zt5 = a*phi0;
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
void att_so3_left_jacobian_f64(const double phi[3], double Jl[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double in_phi[3] = {-phi0, -phi1, -phi2};
    double out_Jr[9];
    att_so3_right_jacobian_f64(in_phi, out_Jr);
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
void att_so3_right_jacobian_inv_f64(const double phi[3], double Jr_inv[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double tn = sqrt(t2);
    double g;
    double c;
    if (t2 < ATT_JRINV_SMALL_F64) {  /* Taylor */
        g = t2*(-0.08333333333333333 - 0.001388888888888889*t2) + 1.0;
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else if (t2 < ATT_JRINV_SERIES_F64) {  /* closed form, Taylor */
        const double zt0 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
        g = 1.0 - t2*zt0;
        c = zt0;
    } else {  /* closed form */
        const double zt1 = 0.5*tn;
        const double zt2 = zt1/tan(zt1);
        g = zt2;
        c = (1.0 - zt2)/(tn*tn);
    }
    const double zt3 = 0.5*phi2;
    const double zt4 = c*phi0;
    const double zt5 = phi1*zt4;
    const double zt6 = 0.5*phi1;
    const double zt7 = phi2*zt4;
    const double zt8 = 0.5*phi0;
    const double zt9 = c*phi1*phi2;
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
void att_so3_left_jacobian_inv_f64(const double phi[3], double Jl_inv[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double in_phi[3] = {-phi0, -phi1, -phi2};
    double out_Jr_inv[9];
    att_so3_right_jacobian_inv_f64(in_phi, out_Jr_inv);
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
void att_quat_boxplus_f64(const double q[4], const double dtheta[3], double qp[4])
{
    double out_q[4];
    att_rotvec_to_quat_f64(dtheta, out_q);
    double out_r[4];
    att_quat_multiply_f64(q, out_q, out_r);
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
void att_quat_boxminus_f64(const double q1[4], const double q0[4], double dtheta[3])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    double out_phi[3];
    att_quat_to_rotvec_f64(out_r, out_phi);
    dtheta[0] = out_phi[0];
    dtheta[1] = out_phi[1];
    dtheta[2] = out_phi[2];
}

/*
 * R boxplus dtheta = R exp([dtheta]x) (right, body-frame increment).
 * Operations: 58 mul, 39 add, 2 neg, 2 div, 1 sqrt, 2 trans, 3 cmp, 3 branch, 3 call, 3 abs
 * (worst-case path, called functions included).
 */
void att_dcm_boxplus_f64(const double R[9], const double dtheta[3], double Rp[9])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    double out_R[9];
    att_rotvec_to_dcm_f64(dtheta, out_R);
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
void att_dcm_boxminus_f64(const double R1[9], const double R0[9], double dtheta[3])
{
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_phi[3];
    att_dcm_to_rotvec_f64(in_R, out_phi);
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
void att_quat_boxminus_jacobian_q1_f64(const double q1[4], const double q0[4], double J[9])
{
    double out_dtheta[3];
    att_quat_boxminus_f64(q1, q0, out_dtheta);
    double out_Jr_inv[9];
    att_so3_right_jacobian_inv_f64(out_dtheta, out_Jr_inv);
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
void att_quat_boxminus_jacobian_q0_f64(const double q1[4], const double q0[4], double J[9])
{
    double out_dtheta[3];
    att_quat_boxminus_f64(q1, q0, out_dtheta);
    double out_Jl_inv[9];
    att_so3_left_jacobian_inv_f64(out_dtheta, out_Jl_inv);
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
void att_quat_inverse_rotate_f64(const double q[4], const double v[3], double v_rot[3])
{
    double out_qc[4];
    att_quat_conjugate_f64(q, out_qc);
    double out_v_rot[3];
    att_quat_rotate_f64(out_qc, v, out_v_rot);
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
void att_quat_angle_f64(const double q0[4], const double q1[4], double *angle)
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double q10 = q1[0];
    const double q11 = q1[1];
    const double q12 = q1[2];
    const double q13 = q1[3];
    const double sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13;
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    const double vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    double ang;
    if ((vv <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        ang = 0.0;
    } else if ((fabs(out_r[0]) <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        ang = 2.0*att__atan2_f64(sqrt(vv), out_r[0]);
    } else if ((out_r[0] < 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        ang = 2.0*att__atan2_f64(sqrt(vv), -out_r[0]);
    } else if (fabs(sum8) <= ATT_FINITE_F64) {  /* finite input */
        ang = 2.0*att__atan2_f64(sqrt(vv), out_r[0]);
    } else {  /* non-finite input: NaN */
        ang = (double)NAN;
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
void att_dcm_angle_f64(const double R0[9], const double R1[9], double *angle)
{
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122;
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_q[4];
    att_dcm_to_quat_f64(in_R, out_q);
    const double vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    double ang;
    if ((vv <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        ang = 0.0;
    } else if ((fabs(out_q[0]) <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        ang = 2.0*att__atan2_f64(sqrt(vv), out_q[0]);
    } else if ((out_q[0] < 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        ang = 2.0*att__atan2_f64(sqrt(vv), -out_q[0]);
    } else if (fabs(sum18) <= ATT_FINITE_F64) {  /* finite input */
        ang = 2.0*att__atan2_f64(sqrt(vv), out_q[0]);
    } else {  /* non-finite input: NaN */
        ang = (double)NAN;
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
void att_quat_slerp_f64(const double q0[4], const double q1[4], double t, double q[4])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    double out_phi[3];
    att_quat_to_rotvec_f64(out_r, out_phi);
    const double in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    double out_r2[4];
    att_quat_multiply_f64(q0, out_q, out_r2);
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
void att_quat_from_two_vectors_f64(const double a[3], const double b[3], double q[4])
{
    const double a0 = a[0];
    const double a1 = a[1];
    const double a2 = a[2];
    const double b0 = b[0];
    const double b1 = b[1];
    const double b2 = b[2];
    const double ma = 0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2);
    const double zt0 = 1.0/ma;
    const double mb = 0.25*fabs(b0) + 0.25*fabs(b1) + 0.25*fabs(b2);
    const double zt1 = 1.0/mb;
    const double sa0 = a0*zt0;
    const double sa1 = a1*zt0;
    const double sa2 = a2*zt0;
    const double sb0 = b0*zt1;
    const double sb1 = b1*zt1;
    const double sb2 = b2*zt1;
    const double ia = 1.0/sqrt(sa0*sa0 + sa1*sa1 + sa2*sa2);
    const double ib = 1.0/sqrt(sb0*sb0 + sb1*sb1 + sb2*sb2);
    const double u0 = ia*sa0;
    const double u1 = ia*sa1;
    const double u2 = ia*sa2;
    const double w0 = ib*sb0;
    const double w1 = ib*sb1;
    const double w2 = ib*sb2;
    const double x0 = u1*w2 - u2*w1;
    const double x1 = u2*w0 - u0*w2;
    const double x2 = u0*w1 - u1*w0;
    const double c = u0*w0 + u1*w1 + u2*w2;
    const double s2 = x0*x0 + x1*x1 + x2*x2;
    double n0;
    double n1;
    double n2;
    if ((fabs(u0) <= fabs(u1)) && (fabs(u0) <= fabs(u2))) {  /* x smallest */
        n0 = 0.0;
        n1 = u2;
        n2 = -u1;
    } else if (fabs(u1) <= fabs(u2)) {  /* y smallest */
        n0 = -u2;
        n1 = 0.0;
        n2 = u0;
    } else {  /* z smallest */
        n0 = u1;
        n1 = -u0;
        n2 = 0.0;
    }
    const double pn = 1.0/sqrt(n0*n0 + n1*n1 + n2*n2);
    double qw;
    if (c >= 0.0) {  /* angle <= 90 degrees */
        qw = sqrt(0.5*c + 0.5);
    } else {  /* angle > 90 degrees */
        qw = sqrt(s2)/sqrt(2.0 - 2.0*c);
    }
    double qa0;
    double qa1;
    double qa2;
    double qa3;
    if ((c < 0.0) && (s2 < ATT_ANTIPARALLEL_F64)) {  /* antiparallel */
        qa0 = 0.0;
        qa1 = n0*pn;
        qa2 = n1*pn;
        qa3 = n2*pn;
    } else {  /* general */
        const double zt2 = 0.5/qw;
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
void att_dcm_orthonormalize_f64(const double R[9], double Q[9])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double nf2 = R00*R00 + R01*R01 + R02*R02 + R10*R10 + R11*R11 + R12*R12 + R20*R20 + R21*R21 + R22*R22;
    const double zt0 = 1.7320508075688772*sqrt(1.0/nf2);
    const double xr0 = R00*zt0;
    const double xr1 = R01*zt0;
    const double xr2 = R02*zt0;
    const double xr3 = R10*zt0;
    const double xr4 = R11*zt0;
    const double xr5 = R12*zt0;
    const double xr6 = R20*zt0;
    const double xr7 = R21*zt0;
    const double xr8 = R22*zt0;
    const double det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(xr5*xr6 - xr3*xr8) + xr2*(xr3*xr7 - xr4*xr6);
    double x0_0;
    double x0_1;
    double x0_2;
    double x0_3;
    double x0_4;
    double x0_5;
    double x0_6;
    double x0_7;
    double x0_8;
    if (det0 > 0.0) {  /* det R > 0 */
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
        x0_0 = (double)NAN;
        x0_1 = (double)NAN;
        x0_2 = (double)NAN;
        x0_3 = (double)NAN;
        x0_4 = (double)NAN;
        x0_5 = (double)NAN;
        x0_6 = (double)NAN;
        x0_7 = (double)NAN;
        x0_8 = (double)NAN;
    }
    const double c0_0 = x0_4*x0_8 - x0_5*x0_7;
    const double c0_1 = x0_5*x0_6 - x0_3*x0_8;
    const double c0_2 = x0_3*x0_7 - x0_4*x0_6;
    const double c0_3 = x0_2*x0_7 - x0_1*x0_8;
    const double c0_4 = x0_0*x0_8 - x0_2*x0_6;
    const double c0_5 = x0_1*x0_6 - x0_0*x0_7;
    const double c0_6 = x0_1*x0_5 - x0_2*x0_4;
    const double c0_7 = x0_2*x0_3 - x0_0*x0_5;
    const double c0_8 = x0_0*x0_4 - x0_1*x0_3;
    const double d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2;
    const double zt1 = 0.5/d0;
    const double x1_0 = c0_0*zt1 + 0.5*x0_0;
    const double x1_1 = c0_1*zt1 + 0.5*x0_1;
    const double x1_2 = c0_2*zt1 + 0.5*x0_2;
    const double x1_3 = c0_3*zt1 + 0.5*x0_3;
    const double x1_4 = c0_4*zt1 + 0.5*x0_4;
    const double x1_5 = c0_5*zt1 + 0.5*x0_5;
    const double x1_6 = c0_6*zt1 + 0.5*x0_6;
    const double x1_7 = c0_7*zt1 + 0.5*x0_7;
    const double x1_8 = c0_8*zt1 + 0.5*x0_8;
    const double c1_0 = x1_4*x1_8 - x1_5*x1_7;
    const double c1_1 = x1_5*x1_6 - x1_3*x1_8;
    const double c1_2 = x1_3*x1_7 - x1_4*x1_6;
    const double c1_3 = x1_2*x1_7 - x1_1*x1_8;
    const double c1_4 = x1_0*x1_8 - x1_2*x1_6;
    const double c1_5 = x1_1*x1_6 - x1_0*x1_7;
    const double c1_6 = x1_1*x1_5 - x1_2*x1_4;
    const double c1_7 = x1_2*x1_3 - x1_0*x1_5;
    const double c1_8 = x1_0*x1_4 - x1_1*x1_3;
    const double d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2;
    const double zt2 = 0.5/d1;
    const double x2_0 = c1_0*zt2 + 0.5*x1_0;
    const double x2_1 = c1_1*zt2 + 0.5*x1_1;
    const double x2_2 = c1_2*zt2 + 0.5*x1_2;
    const double x2_3 = c1_3*zt2 + 0.5*x1_3;
    const double x2_4 = c1_4*zt2 + 0.5*x1_4;
    const double x2_5 = c1_5*zt2 + 0.5*x1_5;
    const double x2_6 = c1_6*zt2 + 0.5*x1_6;
    const double x2_7 = c1_7*zt2 + 0.5*x1_7;
    const double x2_8 = c1_8*zt2 + 0.5*x1_8;
    const double c2_0 = x2_4*x2_8 - x2_5*x2_7;
    const double c2_1 = x2_5*x2_6 - x2_3*x2_8;
    const double c2_2 = x2_3*x2_7 - x2_4*x2_6;
    const double c2_3 = x2_2*x2_7 - x2_1*x2_8;
    const double c2_4 = x2_0*x2_8 - x2_2*x2_6;
    const double c2_5 = x2_1*x2_6 - x2_0*x2_7;
    const double c2_6 = x2_1*x2_5 - x2_2*x2_4;
    const double c2_7 = x2_2*x2_3 - x2_0*x2_5;
    const double c2_8 = x2_0*x2_4 - x2_1*x2_3;
    const double d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2;
    const double zt3 = 0.5/d2;
    const double x3_0 = c2_0*zt3 + 0.5*x2_0;
    const double x3_1 = c2_1*zt3 + 0.5*x2_1;
    const double x3_2 = c2_2*zt3 + 0.5*x2_2;
    const double x3_3 = c2_3*zt3 + 0.5*x2_3;
    const double x3_4 = c2_4*zt3 + 0.5*x2_4;
    const double x3_5 = c2_5*zt3 + 0.5*x2_5;
    const double x3_6 = c2_6*zt3 + 0.5*x2_6;
    const double x3_7 = c2_7*zt3 + 0.5*x2_7;
    const double x3_8 = c2_8*zt3 + 0.5*x2_8;
    const double c3_0 = x3_4*x3_8 - x3_5*x3_7;
    const double c3_1 = x3_5*x3_6 - x3_3*x3_8;
    const double c3_2 = x3_3*x3_7 - x3_4*x3_6;
    const double c3_3 = x3_2*x3_7 - x3_1*x3_8;
    const double c3_4 = x3_0*x3_8 - x3_2*x3_6;
    const double c3_5 = x3_1*x3_6 - x3_0*x3_7;
    const double c3_6 = x3_1*x3_5 - x3_2*x3_4;
    const double c3_7 = x3_2*x3_3 - x3_0*x3_5;
    const double c3_8 = x3_0*x3_4 - x3_1*x3_3;
    const double d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2;
    const double zt4 = 0.5/d3;
    const double x4_0 = c3_0*zt4 + 0.5*x3_0;
    const double x4_1 = c3_1*zt4 + 0.5*x3_1;
    const double x4_2 = c3_2*zt4 + 0.5*x3_2;
    const double x4_3 = c3_3*zt4 + 0.5*x3_3;
    const double x4_4 = c3_4*zt4 + 0.5*x3_4;
    const double x4_5 = c3_5*zt4 + 0.5*x3_5;
    const double x4_6 = c3_6*zt4 + 0.5*x3_6;
    const double x4_7 = c3_7*zt4 + 0.5*x3_7;
    const double x4_8 = c3_8*zt4 + 0.5*x3_8;
    const double c4_0 = x4_4*x4_8 - x4_5*x4_7;
    const double c4_1 = x4_5*x4_6 - x4_3*x4_8;
    const double c4_2 = x4_3*x4_7 - x4_4*x4_6;
    const double c4_3 = x4_2*x4_7 - x4_1*x4_8;
    const double c4_4 = x4_0*x4_8 - x4_2*x4_6;
    const double c4_5 = x4_1*x4_6 - x4_0*x4_7;
    const double c4_6 = x4_1*x4_5 - x4_2*x4_4;
    const double c4_7 = x4_2*x4_3 - x4_0*x4_5;
    const double c4_8 = x4_0*x4_4 - x4_1*x4_3;
    const double d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2;
    const double zt5 = 0.5/d4;
    const double x5_0 = c4_0*zt5 + 0.5*x4_0;
    const double x5_1 = c4_1*zt5 + 0.5*x4_1;
    const double x5_2 = c4_2*zt5 + 0.5*x4_2;
    const double x5_3 = c4_3*zt5 + 0.5*x4_3;
    const double x5_4 = c4_4*zt5 + 0.5*x4_4;
    const double x5_5 = c4_5*zt5 + 0.5*x4_5;
    const double x5_6 = c4_6*zt5 + 0.5*x4_6;
    const double x5_7 = c4_7*zt5 + 0.5*x4_7;
    const double x5_8 = c4_8*zt5 + 0.5*x4_8;
    const double c5_0 = x5_4*x5_8 - x5_5*x5_7;
    const double c5_1 = x5_5*x5_6 - x5_3*x5_8;
    const double c5_2 = x5_3*x5_7 - x5_4*x5_6;
    const double c5_3 = x5_2*x5_7 - x5_1*x5_8;
    const double c5_4 = x5_0*x5_8 - x5_2*x5_6;
    const double c5_5 = x5_1*x5_6 - x5_0*x5_7;
    const double c5_6 = x5_1*x5_5 - x5_2*x5_4;
    const double c5_7 = x5_2*x5_3 - x5_0*x5_5;
    const double c5_8 = x5_0*x5_4 - x5_1*x5_3;
    const double d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2;
    const double zt6 = 0.5/d5;
    const double x6_0 = c5_0*zt6 + 0.5*x5_0;
    const double x6_1 = c5_1*zt6 + 0.5*x5_1;
    const double x6_2 = c5_2*zt6 + 0.5*x5_2;
    const double x6_3 = c5_3*zt6 + 0.5*x5_3;
    const double x6_4 = c5_4*zt6 + 0.5*x5_4;
    const double x6_5 = c5_5*zt6 + 0.5*x5_5;
    const double x6_6 = c5_6*zt6 + 0.5*x5_6;
    const double x6_7 = c5_7*zt6 + 0.5*x5_7;
    const double x6_8 = c5_8*zt6 + 0.5*x5_8;
    const double c6_0 = x6_4*x6_8 - x6_5*x6_7;
    const double c6_1 = x6_5*x6_6 - x6_3*x6_8;
    const double c6_2 = x6_3*x6_7 - x6_4*x6_6;
    const double c6_3 = x6_2*x6_7 - x6_1*x6_8;
    const double c6_4 = x6_0*x6_8 - x6_2*x6_6;
    const double c6_5 = x6_1*x6_6 - x6_0*x6_7;
    const double c6_6 = x6_1*x6_5 - x6_2*x6_4;
    const double c6_7 = x6_2*x6_3 - x6_0*x6_5;
    const double c6_8 = x6_0*x6_4 - x6_1*x6_3;
    const double d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2;
    const double zt7 = 0.5/d6;
    const double x7_0 = c6_0*zt7 + 0.5*x6_0;
    const double x7_1 = c6_1*zt7 + 0.5*x6_1;
    const double x7_2 = c6_2*zt7 + 0.5*x6_2;
    const double x7_3 = c6_3*zt7 + 0.5*x6_3;
    const double x7_4 = c6_4*zt7 + 0.5*x6_4;
    const double x7_5 = c6_5*zt7 + 0.5*x6_5;
    const double x7_6 = c6_6*zt7 + 0.5*x6_6;
    const double x7_7 = c6_7*zt7 + 0.5*x6_7;
    const double x7_8 = c6_8*zt7 + 0.5*x6_8;
    const double c7_0 = x7_4*x7_8 - x7_5*x7_7;
    const double c7_1 = x7_5*x7_6 - x7_3*x7_8;
    const double c7_2 = x7_3*x7_7 - x7_4*x7_6;
    const double c7_3 = x7_2*x7_7 - x7_1*x7_8;
    const double c7_4 = x7_0*x7_8 - x7_2*x7_6;
    const double c7_5 = x7_1*x7_6 - x7_0*x7_7;
    const double c7_6 = x7_1*x7_5 - x7_2*x7_4;
    const double c7_7 = x7_2*x7_3 - x7_0*x7_5;
    const double c7_8 = x7_0*x7_4 - x7_1*x7_3;
    const double d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2;
    const double zt8 = 0.5/d7;
    const double x8_0 = c7_0*zt8 + 0.5*x7_0;
    const double x8_1 = c7_1*zt8 + 0.5*x7_1;
    const double x8_2 = c7_2*zt8 + 0.5*x7_2;
    const double x8_3 = c7_3*zt8 + 0.5*x7_3;
    const double x8_4 = c7_4*zt8 + 0.5*x7_4;
    const double x8_5 = c7_5*zt8 + 0.5*x7_5;
    const double x8_6 = c7_6*zt8 + 0.5*x7_6;
    const double x8_7 = c7_7*zt8 + 0.5*x7_7;
    const double x8_8 = c7_8*zt8 + 0.5*x7_8;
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
void att_skew_jacobian_f64(const double v[3], double J[27])
{
    (void)v;
    J[0] = 0.0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = -1.0;
    J[6] = 0.0;
    J[7] = 1.0;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = 0.0;
    J[11] = 1.0;
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = -1.0;
    J[16] = 0.0;
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = -1.0;
    J[20] = 0.0;
    J[21] = 1.0;
    J[22] = 0.0;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 0.0;
}

/*
 * Jacobian of rodrigues_rotate with respect to k: J[i, j] = d out_i / d k_j, rows = v_rot (3)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from rodrigues_rotate's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 22 mul, 11 add, 2 trans (worst-case path, called functions included).
 */
void att_rodrigues_rotate_jacobian_k_f64(const double k[3], double theta, const double v[3], double J[9])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    const double s = att__sin_f64(theta);
    const double h = att__sin_f64(0.5*theta);
    const double oc = 2.0*h*h;
    const double d = oc*(k0*v0 + k1*v1 + k2*v2);
    const double D_d_0 = oc*v0;
    const double D_d_1 = oc*v1;
    const double D_d_2 = oc*v2;
    const double zt0 = s*v2;
    const double zt1 = s*v1;
    const double zt2 = s*v0;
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
void att_rodrigues_rotate_jacobian_theta_f64(const double k[3], double theta, const double v[3], double J[3])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    const double zt0 = 0.5*theta;
    const double h = att__sin_f64(zt0);
    const double D_c_0 = -att__sin_f64(theta);
    const double D_s_0 = att__cos_f64(theta);
    const double D_h_0 = 0.5*att__cos_f64(zt0);
    const double D_oc_0 = 4.0*D_h_0*h;
    const double D_d_0 = D_oc_0*(k0*v0 + k1*v1 + k2*v2);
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
void att_rodrigues_rotate_jacobian_v_f64(const double k[3], double theta, const double v[3], double J[9])
{
    (void)v;
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double c = att__cos_f64(theta);
    const double s = att__sin_f64(theta);
    const double h = att__sin_f64(0.5*theta);
    const double oc = 2.0*h*h;
    const double D_d_0 = k0*oc;
    const double D_d_1 = k1*oc;
    const double D_d_2 = k2*oc;
    const double zt0 = k2*s;
    const double zt1 = k1*s;
    const double zt2 = k0*s;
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
void att_axis_angle_to_dcm_jacobian_k_f64(const double k[3], double theta, double J[27])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double s = att__sin_f64(theta);
    const double h = att__sin_f64(0.5*theta);
    const double oc = 2.0*h*h;
    const double zt0 = k0*oc;
    const double zt1 = k1*oc;
    const double zt2 = -s;
    const double zt3 = k2*oc;
    J[0] = 2.0*zt0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = zt1;
    J[4] = zt0;
    J[5] = zt2;
    J[6] = zt3;
    J[7] = s;
    J[8] = zt0;
    J[9] = zt1;
    J[10] = zt0;
    J[11] = s;
    J[12] = 0.0;
    J[13] = 2.0*zt1;
    J[14] = 0.0;
    J[15] = zt2;
    J[16] = zt3;
    J[17] = zt1;
    J[18] = zt3;
    J[19] = zt2;
    J[20] = zt0;
    J[21] = s;
    J[22] = zt3;
    J[23] = zt1;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 2.0*zt3;
}

/*
 * Jacobian of axis_angle_to_dcm with respect to theta: J[i, j] = d out_i / d theta_j, rows = R
 * (9) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_dcm's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 9 add, 3 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_dcm_jacobian_theta_f64(const double k[3], double theta, double J[9])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double zt0 = 0.5*theta;
    const double h = att__sin_f64(zt0);
    const double D_s_0 = att__cos_f64(theta);
    const double D_h_0 = 0.5*att__cos_f64(zt0);
    const double D_oc_0 = 4.0*D_h_0*h;
    const double zt1 = D_s_0*k2;
    const double zt2 = D_oc_0*k0;
    const double zt3 = k1*zt2;
    const double zt4 = D_s_0*k1;
    const double zt5 = k2*zt2;
    const double zt6 = D_s_0*k0;
    const double zt7 = D_oc_0*k1*k2;
    J[0] = D_oc_0*(k0*k0 - 1.0);
    J[1] = zt3 - zt1;
    J[2] = zt4 + zt5;
    J[3] = zt1 + zt3;
    J[4] = D_oc_0*(k1*k1 - 1.0);
    J[5] = zt7 - zt6;
    J[6] = zt5 - zt4;
    J[7] = zt6 + zt7;
    J[8] = D_oc_0*(k2*k2 - 1.0);
}

/*
 * Jacobian of axis_angle_to_quat with respect to k: J[i, j] = d out_i / d k_j, rows = q (4)
 * flattened row-major, columns = k flattened row-major; ambient: d/dk in R^3 of the evaluation
 * form extended off |k| = 1 as written (not homogeneous). Derived from axis_angle_to_quat's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 1 mul, 1 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_quat_jacobian_k_f64(const double k[3], double theta, double J[12])
{
    (void)k;
    const double s = att__sin_f64(0.5*theta);
    J[0] = 0.0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = s;
    J[4] = 0.0;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = s;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = 0.0;
    J[11] = s;
}

/*
 * Jacobian of axis_angle_to_quat with respect to theta: J[i, j] = d out_i / d theta_j, rows = q
 * (4) flattened row-major, columns = theta flattened row-major; d/dtheta. Derived from
 * axis_angle_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 6 mul, 2 trans (worst-case path, called functions included).
 */
void att_axis_angle_to_quat_jacobian_theta_f64(const double k[3], double theta, double J[4])
{
    const double k0 = k[0];
    const double k1 = k[1];
    const double k2 = k[2];
    const double zt0 = 0.5*theta;
    const double D_c_0 = -0.5*att__sin_f64(zt0);
    const double D_s_0 = 0.5*att__cos_f64(zt0);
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
void att_quat_to_dcm_jacobian_f64(const double q[4], double J[36])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double t1 = 2.0*q1;
    const double t2 = 2.0*q2;
    const double t3 = 2.0*q3;
    const double zt0 = 2.0*q2;
    const double zt1 = -t2 - zt0;
    const double zt2 = -2.0*q3 - t3;
    const double zt3 = 2.0*q1;
    const double zt4 = 2.0*q0;
    const double zt5 = -zt4;
    const double zt6 = -t1 - zt3;
    J[0] = 0.0;
    J[1] = 0.0;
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
    J[16] = 0.0;
    J[17] = zt6;
    J[18] = 0.0;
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
    J[32] = 0.0;
    J[33] = zt6;
    J[34] = zt1;
    J[35] = 0.0;
}

/*
 * Jacobian of quat_multiply with respect to p: J[i, j] = d out_i / d p_j, rows = r (4) flattened
 * row-major, columns = p flattened row-major; d/dp in R^4. Derived from quat_multiply's steps
 * (same branches; Taylor arms with their own derived series).
 * Operations: 3 neg (worst-case path, called functions included).
 */
void att_quat_multiply_jacobian_p_f64(const double p[4], const double q[4], double J[16])
{
    (void)p;
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double zt0 = -q1;
    const double zt1 = -q2;
    const double zt2 = -q3;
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
void att_quat_multiply_jacobian_q_f64(const double p[4], const double q[4], double J[16])
{
    (void)q;
    const double p0 = p[0];
    const double p1 = p[1];
    const double p2 = p[2];
    const double p3 = p[3];
    const double zt0 = -p1;
    const double zt1 = -p2;
    const double zt2 = -p3;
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
void att_quat_conjugate_jacobian_f64(const double q[4], double J[16])
{
    (void)q;
    J[0] = 1.0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = -1.0;
    J[6] = 0.0;
    J[7] = 0.0;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = -1.0;
    J[11] = 0.0;
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = -1.0;
}

/*
 * Jacobian of quat_normalize with respect to q: J[i, j] = d out_i / d q_j, rows = qn (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_normalize's steps (same branches;
 * Taylor arms with their own derived series).
 * Operations: 57 mul, 16 add, 4 neg, 4 div, 1 sqrt, 10 cmp, 6 branch, 8 abs (worst-case path,
 * called functions included).
 */
void att_quat_normalize_jacobian_f64(const double q[4], double J[16])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double n2r = q0*q0 + q1*q1 + q2*q2 + q3*q3;
    const double D_n2r_0 = 2.0*q0;
    const double D_n2r_1 = 2.0*q1;
    const double D_n2r_2 = 2.0*q2;
    const double D_n2r_3 = 2.0*q3;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double b0;
    double b1;
    double b2;
    double b3;
    double n2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_b0_0;
    double D_b1_1;
    double D_b2_2;
    double D_b3_3;
    double D_n2_0;
    double D_n2_1;
    double D_n2_2;
    double D_n2_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_b0_0 = 1.0;
        D_b1_1 = 1.0;
        D_b2_2 = 1.0;
        D_b3_3 = 1.0;
        D_n2_0 = D_n2r_0;
        D_n2_1 = D_n2r_1;
        D_n2_2 = D_n2r_2;
        D_n2_3 = D_n2r_3;
    } else {  /* from the rescaled x */
        D_b0_0 = D_u0_0;
        D_b1_1 = D_u1_1;
        D_b2_2 = D_u2_2;
        D_b3_3 = D_u3_3;
        D_n2_0 = 2.0*D_u0_0*u0;
        D_n2_1 = 2.0*D_u1_1*u1;
        D_n2_2 = 2.0*D_u2_2*u2;
        D_n2_3 = 2.0*D_u3_3*u3;
    }
    const double inv = 1.0/sqrt(n2);
    const double zt4 = 0.5*inv/n2;
    const double D_inv_0 = -D_n2_0*zt4;
    const double D_inv_1 = -D_n2_1*zt4;
    const double D_inv_2 = -D_n2_2*zt4;
    const double D_inv_3 = -D_n2_3*zt4;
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
void att_quat_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    const double zt0 = q2*v2;
    const double zt1 = q3*v0;
    const double zt2 = q1*v1;
    const double tx = zt0 - q3*v1;
    const double ty = zt1 - q1*v2;
    const double tz = zt2 - q2*v0;
    const double D_tx_3 = -v1;
    const double D_ty_1 = -v2;
    const double D_tz_2 = -v0;
    const double D_sx_1 = q2*v1 - D_ty_1*q3;
    const double D_sx_2 = D_tz_2*q2 + q0*v2 + tz;
    const double D_sx_3 = D_tx_3*q0 - ty - zt1;
    const double D_sy_1 = D_ty_1*q0 - tz - zt2;
    const double D_sy_2 = q3*v2 - D_tz_2*q1;
    const double D_sy_3 = D_tx_3*q3 + q0*v0 + tx;
    const double D_sz_1 = D_ty_1*q1 + q0*v1 + ty;
    const double D_sz_2 = D_tz_2*q0 - tx - zt0;
    const double D_sz_3 = q1*v0 - D_tx_3*q2;
    J[0] = 2.0*tx;
    J[1] = 2.0*D_sx_1;
    J[2] = 2.0*D_sx_2;
    J[3] = 2.0*D_sx_3;
    J[4] = 2.0*ty;
    J[5] = 2.0*D_sy_1;
    J[6] = 2.0*D_sy_2;
    J[7] = 2.0*D_sy_3;
    J[8] = 2.0*tz;
    J[9] = 2.0*D_sz_1;
    J[10] = 2.0*D_sz_2;
    J[11] = 2.0*D_sz_3;
}

/*
 * Jacobian of quat_rotate with respect to v: J[i, j] = d out_i / d v_j, rows = v_rot (3)
 * flattened row-major, columns = v flattened row-major; d/dv in R^3. Derived from quat_rotate's
 * steps (same branches; Taylor arms with their own derived series).
 * Operations: 27 mul, 12 add, 3 neg (worst-case path, called functions included).
 */
void att_quat_rotate_jacobian_v_f64(const double q[4], const double v[3], double J[9])
{
    (void)v;
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double D_tx_1 = -q3;
    const double D_ty_2 = -q1;
    const double D_tz_0 = -q2;
    const double D_sx_0 = D_tz_0*q2 - q3*q3;
    const double D_sx_1 = D_tx_1*q0 + q1*q2;
    const double D_sx_2 = q0*q2 - D_ty_2*q3;
    const double D_sy_0 = q0*q3 - D_tz_0*q1;
    const double D_sy_1 = D_tx_1*q3 - q1*q1;
    const double D_sy_2 = D_ty_2*q0 + q2*q3;
    const double D_sz_0 = D_tz_0*q0 + q1*q3;
    const double D_sz_1 = q0*q1 - D_tx_1*q2;
    const double D_sz_2 = D_ty_2*q1 - q2*q2;
    const double D_gx_0 = D_sx_0 + 0.5;
    const double D_gy_1 = D_sy_1 + 0.5;
    const double D_gz_2 = D_sz_2 + 0.5;
    J[0] = 2.0*D_gx_0;
    J[1] = 2.0*D_sx_1;
    J[2] = 2.0*D_sx_2;
    J[3] = 2.0*D_sy_0;
    J[4] = 2.0*D_gy_1;
    J[5] = 2.0*D_sy_2;
    J[6] = 2.0*D_sz_0;
    J[7] = 2.0*D_sz_1;
    J[8] = 2.0*D_gz_2;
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
void att_dcm_to_quat_jacobian_f64(const double R[9], double J[36])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double zt0 = R11 + R22;
    const double sum9 = R00 + R01 + R02 + R10 + R12 + R20 + R21 + zt0;
    const double hp = R00 + 1.0;
    const double hs = zt0;
    const double hm = 1.0 - R00;
    const double hd = R11 - R22;
    const double t0 = hp + hs;
    const double t1 = hp - hs;
    const double t2 = hd + hm;
    const double t3 = hm - hd;
    double qw;
    double D_root0;
    double D_root1;
    double D_root2;
    double D_root3;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const double zt1 = sqrt(t0);
        qw = 0.5*zt1;
        D_root0 = zt1;
        D_root1 = 1.0;
        D_root2 = 1.0;
        D_root3 = 1.0;
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const double zt2 = sqrt(t1);
        qw = 0.5*(R21 - R12)/zt2;
        D_root0 = 1.0;
        D_root1 = zt2;
        D_root2 = 1.0;
        D_root3 = 1.0;
    } else if (t2 >= t3) {  /* q2 largest */
        const double zt3 = sqrt(t2);
        qw = 0.5*(R02 - R20)/zt3;
        D_root0 = 1.0;
        D_root1 = 1.0;
        D_root2 = zt3;
        D_root3 = 1.0;
    } else {  /* q3 largest */
        const double zt4 = sqrt(t3);
        qw = 0.5*(R10 - R01)/zt4;
        D_root0 = 1.0;
        D_root1 = 1.0;
        D_root2 = 1.0;
        D_root3 = zt4;
    }
    double D_qw_0;
    double D_qw_1;
    double D_qw_2;
    double D_qw_3;
    double D_qw_4;
    double D_qw_5;
    double D_qw_6;
    double D_qw_7;
    double D_qw_8;
    double D_qx_0;
    double D_qx_1;
    double D_qx_2;
    double D_qx_3;
    double D_qx_4;
    double D_qx_5;
    double D_qx_6;
    double D_qx_7;
    double D_qx_8;
    double D_qy_0;
    double D_qy_1;
    double D_qy_2;
    double D_qy_3;
    double D_qy_4;
    double D_qy_5;
    double D_qy_6;
    double D_qy_7;
    double D_qy_8;
    double D_qz_0;
    double D_qz_1;
    double D_qz_2;
    double D_qz_3;
    double D_qz_4;
    double D_qz_5;
    double D_qz_6;
    double D_qz_7;
    double D_qz_8;
    if ((t0 >= t1) && (t0 >= t2) && (t0 >= t3)) {  /* q0 largest */
        const double zt5 = 1.0/D_root0;
        const double zt6 = 0.25*zt5;
        const double zt7 = 0.25/(D_root0*D_root0*D_root0);
        const double zt8 = -zt7*(R21 - R12);
        const double zt9 = 0.5*zt5;
        const double zt10 = -zt9;
        const double zt11 = -zt7*(R02 - R20);
        const double zt12 = -zt7*(R10 - R01);
        D_qw_0 = zt6;
        D_qw_1 = 0.0;
        D_qw_2 = 0.0;
        D_qw_3 = 0.0;
        D_qw_4 = zt6;
        D_qw_5 = 0.0;
        D_qw_6 = 0.0;
        D_qw_7 = 0.0;
        D_qw_8 = zt6;
        D_qx_0 = zt8;
        D_qx_1 = 0.0;
        D_qx_2 = 0.0;
        D_qx_3 = 0.0;
        D_qx_4 = zt8;
        D_qx_5 = zt10;
        D_qx_6 = 0.0;
        D_qx_7 = zt9;
        D_qx_8 = zt8;
        D_qy_0 = zt11;
        D_qy_1 = 0.0;
        D_qy_2 = zt9;
        D_qy_3 = 0.0;
        D_qy_4 = zt11;
        D_qy_5 = 0.0;
        D_qy_6 = zt10;
        D_qy_7 = 0.0;
        D_qy_8 = zt11;
        D_qz_0 = zt12;
        D_qz_1 = zt10;
        D_qz_2 = 0.0;
        D_qz_3 = zt9;
        D_qz_4 = zt12;
        D_qz_5 = 0.0;
        D_qz_6 = 0.0;
        D_qz_7 = 0.0;
        D_qz_8 = zt12;
    } else if ((t1 >= t2) && (t1 >= t3)) {  /* q1 largest */
        const double zt13 = 0.25/(D_root1*D_root1*D_root1);
        const double zt14 = zt13*(R21 - R12);
        const double zt15 = 1.0/D_root1;
        const double zt16 = 0.5*zt15;
        const double zt17 = 0.25*zt15;
        const double zt18 = -zt17;
        const double zt19 = zt13*(R01 + R10);
        const double zt20 = zt13*(R02 + R20);
        D_qw_0 = -zt14;
        D_qw_1 = 0.0;
        D_qw_2 = 0.0;
        D_qw_3 = 0.0;
        D_qw_4 = zt14;
        D_qw_5 = -zt16;
        D_qw_6 = 0.0;
        D_qw_7 = zt16;
        D_qw_8 = zt14;
        D_qx_0 = zt17;
        D_qx_1 = 0.0;
        D_qx_2 = 0.0;
        D_qx_3 = 0.0;
        D_qx_4 = zt18;
        D_qx_5 = 0.0;
        D_qx_6 = 0.0;
        D_qx_7 = 0.0;
        D_qx_8 = zt18;
        D_qy_0 = -zt19;
        D_qy_1 = zt16;
        D_qy_2 = 0.0;
        D_qy_3 = zt16;
        D_qy_4 = zt19;
        D_qy_5 = 0.0;
        D_qy_6 = 0.0;
        D_qy_7 = 0.0;
        D_qy_8 = zt19;
        D_qz_0 = -zt20;
        D_qz_1 = 0.0;
        D_qz_2 = zt16;
        D_qz_3 = 0.0;
        D_qz_4 = zt20;
        D_qz_5 = 0.0;
        D_qz_6 = zt16;
        D_qz_7 = 0.0;
        D_qz_8 = zt20;
    } else if (t2 >= t3) {  /* q2 largest */
        const double zt21 = 0.25/(D_root2*D_root2*D_root2);
        const double zt22 = zt21*(R02 - R20);
        const double zt23 = 1.0/D_root2;
        const double zt24 = 0.5*zt23;
        const double zt25 = zt21*(R01 + R10);
        const double zt26 = 0.25*zt23;
        const double zt27 = -zt26;
        const double zt28 = zt21*(R12 + R21);
        D_qw_0 = zt22;
        D_qw_1 = 0.0;
        D_qw_2 = zt24;
        D_qw_3 = 0.0;
        D_qw_4 = -zt22;
        D_qw_5 = 0.0;
        D_qw_6 = -zt24;
        D_qw_7 = 0.0;
        D_qw_8 = zt22;
        D_qx_0 = zt25;
        D_qx_1 = zt24;
        D_qx_2 = 0.0;
        D_qx_3 = zt24;
        D_qx_4 = -zt25;
        D_qx_5 = 0.0;
        D_qx_6 = 0.0;
        D_qx_7 = 0.0;
        D_qx_8 = zt25;
        D_qy_0 = zt27;
        D_qy_1 = 0.0;
        D_qy_2 = 0.0;
        D_qy_3 = 0.0;
        D_qy_4 = zt26;
        D_qy_5 = 0.0;
        D_qy_6 = 0.0;
        D_qy_7 = 0.0;
        D_qy_8 = zt27;
        D_qz_0 = zt28;
        D_qz_1 = 0.0;
        D_qz_2 = 0.0;
        D_qz_3 = 0.0;
        D_qz_4 = -zt28;
        D_qz_5 = zt24;
        D_qz_6 = 0.0;
        D_qz_7 = zt24;
        D_qz_8 = zt28;
    } else {  /* q3 largest */
        const double zt29 = 0.25/(D_root3*D_root3*D_root3);
        const double zt30 = zt29*(R10 - R01);
        const double zt31 = 1.0/D_root3;
        const double zt32 = 0.5*zt31;
        const double zt33 = zt29*(R02 + R20);
        const double zt34 = zt29*(R12 + R21);
        const double zt35 = 0.25*zt31;
        const double zt36 = -zt35;
        D_qw_0 = zt30;
        D_qw_1 = -zt32;
        D_qw_2 = 0.0;
        D_qw_3 = zt32;
        D_qw_4 = zt30;
        D_qw_5 = 0.0;
        D_qw_6 = 0.0;
        D_qw_7 = 0.0;
        D_qw_8 = -zt30;
        D_qx_0 = zt33;
        D_qx_1 = 0.0;
        D_qx_2 = zt32;
        D_qx_3 = 0.0;
        D_qx_4 = zt33;
        D_qx_5 = 0.0;
        D_qx_6 = zt32;
        D_qx_7 = 0.0;
        D_qx_8 = -zt33;
        D_qy_0 = zt34;
        D_qy_1 = 0.0;
        D_qy_2 = 0.0;
        D_qy_3 = 0.0;
        D_qy_4 = zt34;
        D_qy_5 = zt32;
        D_qy_6 = 0.0;
        D_qy_7 = zt32;
        D_qy_8 = -zt34;
        D_qz_0 = zt36;
        D_qz_1 = 0.0;
        D_qz_2 = 0.0;
        D_qz_3 = 0.0;
        D_qz_4 = zt36;
        D_qz_5 = 0.0;
        D_qz_6 = 0.0;
        D_qz_7 = 0.0;
        D_qz_8 = zt35;
    }
    double D_w_0;
    double D_w_1;
    double D_w_2;
    double D_w_3;
    double D_w_4;
    double D_w_5;
    double D_w_6;
    double D_w_7;
    double D_w_8;
    double D_x_0;
    double D_x_1;
    double D_x_2;
    double D_x_3;
    double D_x_4;
    double D_x_5;
    double D_x_6;
    double D_x_7;
    double D_x_8;
    double D_y_0;
    double D_y_1;
    double D_y_2;
    double D_y_3;
    double D_y_4;
    double D_y_5;
    double D_y_6;
    double D_y_7;
    double D_y_8;
    double D_z_0;
    double D_z_1;
    double D_z_2;
    double D_z_3;
    double D_z_4;
    double D_z_5;
    double D_z_6;
    double D_z_7;
    double D_z_8;
    if ((qw < 0.0) && (fabs(sum9) <= 9.0)) {  /* w < 0 */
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
    } else if (fabs(sum9) <= 9.0) {  /* w >= 0 */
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
        D_w_0 = (double)NAN;
        D_w_1 = (double)NAN;
        D_w_2 = (double)NAN;
        D_w_3 = (double)NAN;
        D_w_4 = (double)NAN;
        D_w_5 = (double)NAN;
        D_w_6 = (double)NAN;
        D_w_7 = (double)NAN;
        D_w_8 = (double)NAN;
        D_x_0 = (double)NAN;
        D_x_1 = (double)NAN;
        D_x_2 = (double)NAN;
        D_x_3 = (double)NAN;
        D_x_4 = (double)NAN;
        D_x_5 = (double)NAN;
        D_x_6 = (double)NAN;
        D_x_7 = (double)NAN;
        D_x_8 = (double)NAN;
        D_y_0 = (double)NAN;
        D_y_1 = (double)NAN;
        D_y_2 = (double)NAN;
        D_y_3 = (double)NAN;
        D_y_4 = (double)NAN;
        D_y_5 = (double)NAN;
        D_y_6 = (double)NAN;
        D_y_7 = (double)NAN;
        D_y_8 = (double)NAN;
        D_z_0 = (double)NAN;
        D_z_1 = (double)NAN;
        D_z_2 = (double)NAN;
        D_z_3 = (double)NAN;
        D_z_4 = (double)NAN;
        D_z_5 = (double)NAN;
        D_z_6 = (double)NAN;
        D_z_7 = (double)NAN;
        D_z_8 = (double)NAN;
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
void att_rotvec_to_quat_jacobian_f64(const double phi[3], double J[12])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double D_t2_0 = 2.0*phi0;
    const double D_t2_1 = 2.0*phi1;
    const double D_t2_2 = 2.0*phi2;
    double u0;
    double u1;
    double u2;
    double mh;
    if (t2 <= ATT_FINITE_F64) {  /* |phi|^2 finite: unused */
        u0 = 0.0;
        u1 = 0.0;
        u2 = 0.0;
        mh = 0.0;
    } else {  /* |phi|^2 overflows */
        const double zt0 = fabs(phi0);
        const double zt1 = fabs(phi1);
        const double zt2 = fabs(phi2);
        const double zt3 = 1.0/(0.25*zt0 + 0.25*zt1 + 0.25*zt2);
        u0 = phi0*zt3;
        u1 = phi1*zt3;
        u2 = phi2*zt3;
        mh = 0.125*zt0 + 0.125*zt1 + 0.125*zt2;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    if (t2 <= ATT_FINITE_F64) {  /* |phi|^2 finite: unused */
        D_u0_0 = 0.0;
        D_u1_1 = 0.0;
        D_u2_2 = 0.0;
    } else {  /* |phi|^2 overflows */
        const double zt4 = 1.0/(0.25*fabs(phi0) + 0.25*fabs(phi1) + 0.25*fabs(phi2));
        D_u0_0 = zt4;
        D_u1_1 = zt4;
        D_u2_2 = zt4;
    }
    double D_root0;
    double D_root1;
    if (t2 < ATT_ROTVEC_SMALL_F64) {  /* Taylor */
        D_root0 = 1.0;
        D_root1 = 1.0;
    } else if (t2 <= ATT_FINITE_F64) {  /* closed form */
        D_root0 = sqrt(t2);
        D_root1 = 1.0;
    } else {  /* |phi|^2 overflows (also NaN, inf) */
        D_root0 = 1.0;
        D_root1 = sqrt(u0*u0 + u1*u1 + u2*u2);
    }
    double D_w_0;
    double D_w_1;
    double D_w_2;
    double D_x_0;
    double D_x_1;
    double D_x_2;
    double D_y_0;
    double D_y_1;
    double D_y_2;
    double D_z_0;
    double D_z_1;
    double D_z_2;
    if (t2 < ATT_ROTVEC_SMALL_F64) {  /* Taylor */
        const double zt5 = t2*(0.005208333333333333 - 6.510416666666667e-05*t2) - 0.125;
        const double zt6 = t2*(0.0005208333333333333 - 4.6502976190476195e-06*t2) - 0.020833333333333332;
        const double zt7 = phi0*zt6;
        const double zt8 = t2*(0.00026041666666666666*t2 - 0.020833333333333332) + 0.5;
        const double zt9 = phi1*zt6;
        const double zt10 = phi2*zt6;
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
    } else if (t2 <= ATT_FINITE_F64) {  /* closed form */
        const double zt11 = 0.5*D_root0;
        const double zt12 = att__sin_f64(zt11);
        const double zt13 = zt12/D_root0;
        const double zt14 = 0.25*zt13;
        const double zt15 = 0.5*zt12/(D_root0*D_root0*D_root0);
        const double zt16 = 0.25*att__cos_f64(zt11)/t2;
        const double zt17 = phi0*zt16 - phi0*zt15;
        const double zt18 = phi1*zt16 - phi1*zt15;
        const double zt19 = phi2*zt16 - phi2*zt15;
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
        const double zt20 = D_root1*mh;
        const double zt21 = att__sin_f64(zt20);
        const double zt22 = zt21/D_root1;
        const double zt23 = mh*zt22;
        const double zt24 = u0*u0;
        const double zt25 = zt21/(D_root1*D_root1*D_root1);
        const double zt26 = u1*u1;
        const double zt27 = u2*u2;
        const double zt28 = mh*att__cos_f64(zt20)/(zt24 + zt26 + zt27);
        const double zt29 = u0*zt25;
        const double zt30 = u0*zt28;
        const double zt31 = u1*zt30 - u1*zt29;
        const double zt32 = u2*zt30 - u2*zt29;
        const double zt33 = u1*u2;
        const double zt34 = zt28*zt33 - zt25*zt33;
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
void att_rotvec_to_dcm_jacobian_f64(const double phi[3], double J[27])
{
    double out_q[4];
    att_rotvec_to_quat_f64(phi, out_q);
    double out_J[12];
    att_rotvec_to_quat_jacobian_f64(phi, out_J);
    double out_J2[36];
    att_quat_to_dcm_jacobian_f64(out_q, out_J2);
    const double D_r0_0 = out_J[0]*out_J2[0] + out_J[3]*out_J2[1] + out_J[6]*out_J2[2] + out_J[9]*out_J2[3];
    const double D_r0_1 = out_J[1]*out_J2[0] + out_J[4]*out_J2[1] + out_J[7]*out_J2[2] + out_J[10]*out_J2[3];
    const double D_r0_2 = out_J[2]*out_J2[0] + out_J[5]*out_J2[1] + out_J[8]*out_J2[2] + out_J[11]*out_J2[3];
    const double D_r1_0 = out_J[0]*out_J2[4] + out_J[3]*out_J2[5] + out_J[6]*out_J2[6] + out_J[9]*out_J2[7];
    const double D_r1_1 = out_J[1]*out_J2[4] + out_J[4]*out_J2[5] + out_J[7]*out_J2[6] + out_J[10]*out_J2[7];
    const double D_r1_2 = out_J[2]*out_J2[4] + out_J[5]*out_J2[5] + out_J[8]*out_J2[6] + out_J[11]*out_J2[7];
    const double D_r2_0 = out_J[0]*out_J2[8] + out_J[3]*out_J2[9] + out_J[6]*out_J2[10] + out_J[9]*out_J2[11];
    const double D_r2_1 = out_J[1]*out_J2[8] + out_J[4]*out_J2[9] + out_J[7]*out_J2[10] + out_J[10]*out_J2[11];
    const double D_r2_2 = out_J[2]*out_J2[8] + out_J[5]*out_J2[9] + out_J[8]*out_J2[10] + out_J[11]*out_J2[11];
    const double D_r3_0 = out_J[0]*out_J2[12] + out_J[3]*out_J2[13] + out_J[6]*out_J2[14] + out_J[9]*out_J2[15];
    const double D_r3_1 = out_J[1]*out_J2[12] + out_J[4]*out_J2[13] + out_J[7]*out_J2[14] + out_J[10]*out_J2[15];
    const double D_r3_2 = out_J[2]*out_J2[12] + out_J[5]*out_J2[13] + out_J[8]*out_J2[14] + out_J[11]*out_J2[15];
    const double D_r4_0 = out_J[0]*out_J2[16] + out_J[3]*out_J2[17] + out_J[6]*out_J2[18] + out_J[9]*out_J2[19];
    const double D_r4_1 = out_J[1]*out_J2[16] + out_J[4]*out_J2[17] + out_J[7]*out_J2[18] + out_J[10]*out_J2[19];
    const double D_r4_2 = out_J[2]*out_J2[16] + out_J[5]*out_J2[17] + out_J[8]*out_J2[18] + out_J[11]*out_J2[19];
    const double D_r5_0 = out_J[0]*out_J2[20] + out_J[3]*out_J2[21] + out_J[6]*out_J2[22] + out_J[9]*out_J2[23];
    const double D_r5_1 = out_J[1]*out_J2[20] + out_J[4]*out_J2[21] + out_J[7]*out_J2[22] + out_J[10]*out_J2[23];
    const double D_r5_2 = out_J[2]*out_J2[20] + out_J[5]*out_J2[21] + out_J[8]*out_J2[22] + out_J[11]*out_J2[23];
    const double D_r6_0 = out_J[0]*out_J2[24] + out_J[3]*out_J2[25] + out_J[6]*out_J2[26] + out_J[9]*out_J2[27];
    const double D_r6_1 = out_J[1]*out_J2[24] + out_J[4]*out_J2[25] + out_J[7]*out_J2[26] + out_J[10]*out_J2[27];
    const double D_r6_2 = out_J[2]*out_J2[24] + out_J[5]*out_J2[25] + out_J[8]*out_J2[26] + out_J[11]*out_J2[27];
    const double D_r7_0 = out_J[0]*out_J2[28] + out_J[3]*out_J2[29] + out_J[6]*out_J2[30] + out_J[9]*out_J2[31];
    const double D_r7_1 = out_J[1]*out_J2[28] + out_J[4]*out_J2[29] + out_J[7]*out_J2[30] + out_J[10]*out_J2[31];
    const double D_r7_2 = out_J[2]*out_J2[28] + out_J[5]*out_J2[29] + out_J[8]*out_J2[30] + out_J[11]*out_J2[31];
    const double D_r8_0 = out_J[0]*out_J2[32] + out_J[3]*out_J2[33] + out_J[6]*out_J2[34] + out_J[9]*out_J2[35];
    const double D_r8_1 = out_J[1]*out_J2[32] + out_J[4]*out_J2[33] + out_J[7]*out_J2[34] + out_J[10]*out_J2[35];
    const double D_r8_2 = out_J[2]*out_J2[32] + out_J[5]*out_J2[33] + out_J[8]*out_J2[34] + out_J[11]*out_J2[35];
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
void att_rotvec_to_dcm_small_jacobian_f64(const double phi[3], double J[27])
{
    (void)phi;
    J[0] = 0.0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = -1.0;
    J[6] = 0.0;
    J[7] = 1.0;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = 0.0;
    J[11] = 1.0;
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = -1.0;
    J[16] = 0.0;
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = -1.0;
    J[20] = 0.0;
    J[21] = 1.0;
    J[22] = 0.0;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 0.0;
}

/*
 * Jacobian of quat_to_rotvec with respect to q: J[i, j] = d out_i / d q_j, rows = phi (3)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4; the result is
 * homogeneous of degree 0, so J q = 0. Derived from quat_to_rotvec's steps (same branches;
 * Taylor arms with their own derived series).
 * Operations: 77 mul, 22 add, 4 neg, 8 div, 1 sqrt, 2 trans, 14 cmp, 10 branch, 8 abs
 * (worst-case path, called functions included).
 */
void att_quat_to_rotvec_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double a0;
    double a1;
    double a2;
    double a3;
    if (q0 < 0.0) {  /* w < 0 */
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
    double D_a0_0;
    double D_a1_1;
    double D_a2_2;
    double D_a3_3;
    if (q0 < 0.0) {  /* w < 0 */
        D_a0_0 = -1.0;
        D_a1_1 = -1.0;
        D_a2_2 = -1.0;
        D_a3_3 = -1.0;
    } else {  /* w >= 0 */
        D_a0_0 = 1.0;
        D_a1_1 = 1.0;
        D_a2_2 = 1.0;
        D_a3_3 = 1.0;
    }
    const double ww = a0*a0;
    const double vv = a1*a1 + a2*a2 + a3*a3;
    const double D_ww_0 = 2.0*D_a0_0*a0;
    const double D_vv_1 = 2.0*D_a1_1*a1;
    const double D_vv_2 = 2.0*D_a2_2*a2;
    const double D_vv_3 = 2.0*D_a3_3*a3;
    const double n2r = vv + ww;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = a0;
        u1 = a1;
        u2 = a2;
        u3 = a3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(a0) + 2251799813685248.0*fabs(a1) + 2251799813685248.0*fabs(a2) + 2251799813685248.0*fabs(a3));
        u0 = a0*zt0;
        u1 = a1*zt0;
        u2 = a2*zt0;
        u3 = a3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2) + 0.25*fabs(a3));
        u0 = a0*zt1;
        u1 = a1*zt1;
        u2 = a2*zt1;
        u3 = a3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = D_a0_0;
        D_u1_1 = D_a1_1;
        D_u2_2 = D_a2_2;
        D_u3_3 = D_a3_3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(a0) + 2251799813685248.0*fabs(a1) + 2251799813685248.0*fabs(a2) + 2251799813685248.0*fabs(a3));
        D_u0_0 = D_a0_0*zt2;
        D_u1_1 = D_a1_1*zt2;
        D_u2_2 = D_a2_2*zt2;
        D_u3_3 = D_a3_3*zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2) + 0.25*fabs(a3));
        D_u0_0 = D_a0_0*zt3;
        D_u1_1 = D_a1_1*zt3;
        D_u2_2 = D_a2_2*zt3;
        D_u3_3 = D_a3_3*zt3;
    }
    double b0;
    double b1;
    double b2;
    double b3;
    double w2;
    double s2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_b0_0;
    double D_b1_1;
    double D_b2_2;
    double D_b3_3;
    double D_w2_0;
    double D_s2_1;
    double D_s2_2;
    double D_s2_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
        D_w2_0 = 2.0*D_u0_0*u0;
        D_s2_1 = 2.0*D_u1_1*u1;
        D_s2_2 = 2.0*D_u2_2*u2;
        D_s2_3 = 2.0*D_u3_3*u3;
    }
    double f;
    double D_root0;
    if (s2 < w2*ATT_ATAN_SMALL_F64) {  /* Taylor */
        const double zt4 = s2/w2;
        f = 2.0*(zt4*(0.2*zt4 - 0.3333333333333333) + 1.0)/b0;
        D_root0 = 1.0;
    } else {  /* closed form */
        const double zt5 = sqrt(s2);
        f = 2.0*att__atan2_f64(zt5, b0)/zt5;
        D_root0 = zt5;
    }
    double D_f_0;
    double D_f_1;
    double D_f_2;
    double D_f_3;
    if (s2 < w2*ATT_ATAN_SMALL_F64) {  /* Taylor */
        const double zt6 = 1.0/w2;
        const double zt7 = s2*zt6;
        const double zt8 = 2.0*(zt7*(zt7*(0.4444444444444444*zt7 - 0.42857142857142855) + 0.4) - 0.3333333333333333)/b0;
        const double zt9 = zt6*zt8;
        D_f_0 = -2.0*D_b0_0*(zt7*(0.2*zt7 - 0.3333333333333333) + 1.0)/(b0*b0) - D_w2_0*s2*zt8/(w2*w2);
        D_f_1 = D_s2_1*zt9;
        D_f_2 = D_s2_2*zt9;
        D_f_3 = D_s2_3*zt9;
    } else {  /* closed form */
        const double zt10 = 1.0/(b0*b0 + s2);
        const double zt11 = b0*zt10/s2 - att__atan2_f64(D_root0, b0)/(D_root0*D_root0*D_root0);
        D_f_0 = -2.0*D_b0_0*zt10;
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
void att_dcm_to_rotvec_jacobian_f64(const double R[9], double J[27])
{
    double out_q[4];
    att_dcm_to_quat_f64(R, out_q);
    double out_J[36];
    att_dcm_to_quat_jacobian_f64(R, out_J);
    double out_J2[12];
    att_quat_to_rotvec_jacobian_f64(out_q, out_J2);
    const double D_p0_0 = out_J[0]*out_J2[0] + out_J[9]*out_J2[1] + out_J[18]*out_J2[2] + out_J[27]*out_J2[3];
    const double D_p0_1 = out_J[1]*out_J2[0] + out_J[10]*out_J2[1] + out_J[19]*out_J2[2] + out_J[28]*out_J2[3];
    const double D_p0_2 = out_J[2]*out_J2[0] + out_J[11]*out_J2[1] + out_J[20]*out_J2[2] + out_J[29]*out_J2[3];
    const double D_p0_3 = out_J[3]*out_J2[0] + out_J[12]*out_J2[1] + out_J[21]*out_J2[2] + out_J[30]*out_J2[3];
    const double D_p0_4 = out_J[4]*out_J2[0] + out_J[13]*out_J2[1] + out_J[22]*out_J2[2] + out_J[31]*out_J2[3];
    const double D_p0_5 = out_J[5]*out_J2[0] + out_J[14]*out_J2[1] + out_J[23]*out_J2[2] + out_J[32]*out_J2[3];
    const double D_p0_6 = out_J[6]*out_J2[0] + out_J[15]*out_J2[1] + out_J[24]*out_J2[2] + out_J[33]*out_J2[3];
    const double D_p0_7 = out_J[7]*out_J2[0] + out_J[16]*out_J2[1] + out_J[25]*out_J2[2] + out_J[34]*out_J2[3];
    const double D_p0_8 = out_J[8]*out_J2[0] + out_J[17]*out_J2[1] + out_J[26]*out_J2[2] + out_J[35]*out_J2[3];
    const double D_p1_0 = out_J[0]*out_J2[4] + out_J[9]*out_J2[5] + out_J[18]*out_J2[6] + out_J[27]*out_J2[7];
    const double D_p1_1 = out_J[1]*out_J2[4] + out_J[10]*out_J2[5] + out_J[19]*out_J2[6] + out_J[28]*out_J2[7];
    const double D_p1_2 = out_J[2]*out_J2[4] + out_J[11]*out_J2[5] + out_J[20]*out_J2[6] + out_J[29]*out_J2[7];
    const double D_p1_3 = out_J[3]*out_J2[4] + out_J[12]*out_J2[5] + out_J[21]*out_J2[6] + out_J[30]*out_J2[7];
    const double D_p1_4 = out_J[4]*out_J2[4] + out_J[13]*out_J2[5] + out_J[22]*out_J2[6] + out_J[31]*out_J2[7];
    const double D_p1_5 = out_J[5]*out_J2[4] + out_J[14]*out_J2[5] + out_J[23]*out_J2[6] + out_J[32]*out_J2[7];
    const double D_p1_6 = out_J[6]*out_J2[4] + out_J[15]*out_J2[5] + out_J[24]*out_J2[6] + out_J[33]*out_J2[7];
    const double D_p1_7 = out_J[7]*out_J2[4] + out_J[16]*out_J2[5] + out_J[25]*out_J2[6] + out_J[34]*out_J2[7];
    const double D_p1_8 = out_J[8]*out_J2[4] + out_J[17]*out_J2[5] + out_J[26]*out_J2[6] + out_J[35]*out_J2[7];
    const double D_p2_0 = out_J[0]*out_J2[8] + out_J[9]*out_J2[9] + out_J[18]*out_J2[10] + out_J[27]*out_J2[11];
    const double D_p2_1 = out_J[1]*out_J2[8] + out_J[10]*out_J2[9] + out_J[19]*out_J2[10] + out_J[28]*out_J2[11];
    const double D_p2_2 = out_J[2]*out_J2[8] + out_J[11]*out_J2[9] + out_J[20]*out_J2[10] + out_J[29]*out_J2[11];
    const double D_p2_3 = out_J[3]*out_J2[8] + out_J[12]*out_J2[9] + out_J[21]*out_J2[10] + out_J[30]*out_J2[11];
    const double D_p2_4 = out_J[4]*out_J2[8] + out_J[13]*out_J2[9] + out_J[22]*out_J2[10] + out_J[31]*out_J2[11];
    const double D_p2_5 = out_J[5]*out_J2[8] + out_J[14]*out_J2[9] + out_J[23]*out_J2[10] + out_J[32]*out_J2[11];
    const double D_p2_6 = out_J[6]*out_J2[8] + out_J[15]*out_J2[9] + out_J[24]*out_J2[10] + out_J[33]*out_J2[11];
    const double D_p2_7 = out_J[7]*out_J2[8] + out_J[16]*out_J2[9] + out_J[25]*out_J2[10] + out_J[34]*out_J2[11];
    const double D_p2_8 = out_J[8]*out_J2[8] + out_J[17]*out_J2[9] + out_J[26]*out_J2[10] + out_J[35]*out_J2[11];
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
void att_euler_xyz_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt14 = zt0*zt1;
    const double zt2 = zt14;
    const double zt3 = att__sin_f64(angles2);
    const double zt4 = att__cos_f64(angles1);
    const double zt5 = zt3*zt4;
    const double zt6 = zt0*zt3;
    const double zt7 = zt1*zt4;
    const double zt8 = att__sin_f64(angles0);
    const double zt9 = att__cos_f64(angles0);
    const double zt10 = zt14*zt9 - zt3*zt8;
    const double zt11 = zt1*zt9 - zt6*zt8;
    const double zt12 = zt1*zt8 + zt6*zt9;
    const double zt13 = zt2*zt8 + zt3*zt9;
    J[0] = 0.0;
    J[1] = -zt2;
    J[2] = -zt5;
    J[3] = 0.0;
    J[4] = zt6;
    J[5] = -zt7;
    J[6] = 0.0;
    J[7] = zt4;
    J[8] = 0.0;
    J[9] = zt10;
    J[10] = zt7*zt8;
    J[11] = zt11;
    J[12] = -zt12;
    J[13] = -zt5*zt8;
    J[14] = -zt13;
    J[15] = -zt4*zt9;
    J[16] = zt0*zt8;
    J[17] = 0.0;
    J[18] = zt13;
    J[19] = -zt7*zt9;
    J[20] = zt12;
    J[21] = zt11;
    J[22] = zt5*zt9;
    J[23] = zt10;
    J[24] = -zt4*zt8;
    J[25] = -zt0*zt9;
    J[26] = 0.0;
}

/*
 * Jacobian of euler_xyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_xyz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 3 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_xyz_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles1;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = 0.5*att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt5);
    const double zt26 = zt10*zt4;
    const double zt11 = att__sin_f64(zt3);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = -zt13 - zt8;
    const double zt15 = zt7*zt9;
    const double zt16 = zt12*zt2;
    const double zt17 = zt11*zt6;
    const double zt18 = zt17*zt2;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = -zt18 - zt20;
    const double zt22 = zt17*zt9;
    const double zt23 = zt25*zt26 - zt22;
    const double zt24 = zt16 - zt15;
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
void att_quat_to_euler_xyz_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q2;
    const double zt0 = 2.0*p1;
    const double p2 = q1 + q3;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q2;
    const double zt2 = 2.0*m1;
    const double m2 = q1 - q3;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = zt1;
    const double D_sPr_2 = zt0;
    const double D_sPr_3 = zt1;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = zt3;
    const double D_sMr_2 = -zt2;
    const double D_sMr_3 = -zt3;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u2;
        const double zt9 = u1 + u3;
        const double zt10 = u0 - u2;
        const double zt11 = u1 - u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_2;
    double D_P2_1;
    double D_P2_3;
    double D_M1_0;
    double D_M1_2;
    double D_M2_1;
    double D_M2_3;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_2 = 1.0;
        D_P2_1 = 1.0;
        D_P2_3 = 1.0;
        D_M1_0 = 1.0;
        D_M1_2 = -1.0;
        D_M2_1 = 1.0;
        D_M2_3 = -1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u2;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u1;
        const double zt16 = 2.0*u3;
        const double zt17 = zt15 + zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 - zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = -zt38;
        const double zt42 = zt39*zt41;
        const double zt43 = P1*zt42 + P2*zt40;
        const double zt44 = M1*zt42 - M2*zt40;
        const double zt45 = M1*zt40 + M2*zt42;
        const double zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M1_2*zt33 + D_P1_2*zt34;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M2_1*zt46 + D_P2_1*zt45;
        D_r3_2 = D_M1_2*zt43 + D_P1_2*zt44;
        D_r3_3 = D_M2_3*zt46 + D_P2_3*zt45;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_xyz_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R01;
    const double x3 = R00;
    const double y1_ = -R12;
    const double x1 = R22;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R02*R02 + n1*n1);
        const double zt2 = R02*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = -y3*zt0;
        D_r3_1 = -x3*zt0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 1.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = -1.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = 0.0;
        D_e2_2 = zt1;
        D_e2_3 = 0.0;
        D_e2_4 = 0.0;
        D_e2_5 = y1_*zt2;
        D_e2_6 = 0.0;
        D_e2_7 = 0.0;
        D_e2_8 = -x1*zt2;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R10*s3 + R11*c3;
    const double zt4 = R20*s3 + R21*c3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = -zt4*zt5;
    const double zt8 = R11*zt7 + R21*zt6;
    const double zt9 = R10*zt7 + R20*zt6;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + s3*zt7;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt7;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 + s3*zt6;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt6;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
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
void att_euler_xzy_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles2);
    const double zt4 = att__cos_f64(angles1);
    const double zt5 = zt3*zt4;
    const double zt6 = zt0*zt3;
    const double zt7 = zt1*zt4;
    const double zt8 = att__cos_f64(angles0);
    const double zt9 = att__sin_f64(angles0);
    const double zt10 = zt2*zt9 - zt3*zt8;
    const double zt11 = zt1*zt9 - zt6*zt8;
    const double zt12 = -zt1*zt8 - zt6*zt9;
    const double zt13 = zt2*zt8 + zt3*zt9;
    J[0] = 0.0;
    J[1] = -zt2;
    J[2] = -zt5;
    J[3] = 0.0;
    J[4] = -zt4;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = -zt6;
    J[8] = zt7;
    J[9] = -zt10;
    J[10] = zt7*zt8;
    J[11] = zt11;
    J[12] = -zt4*zt9;
    J[13] = -zt0*zt8;
    J[14] = 0.0;
    J[15] = zt12;
    J[16] = zt5*zt8;
    J[17] = zt13;
    J[18] = zt13;
    J[19] = zt7*zt9;
    J[20] = zt12;
    J[21] = zt4*zt8;
    J[22] = -zt0*zt9;
    J[23] = 0.0;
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
void att_euler_xzy_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = zt1*zt3;
    const double zt5 = 0.5*angles2;
    const double zt6 = att__cos_f64(zt5);
    const double zt25 = 0.5*zt6;
    const double zt7 = zt25;
    const double zt8 = zt4*zt7;
    const double zt9 = 0.5*att__sin_f64(zt5);
    const double zt10 = att__cos_f64(zt2);
    const double zt26 = zt1*zt10;
    const double zt11 = att__sin_f64(zt0);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = zt8 - zt13;
    const double zt15 = zt4*zt9;
    const double zt16 = zt12*zt7;
    const double zt17 = zt11*zt3;
    const double zt18 = zt17*zt7;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = zt18 - zt20;
    const double zt22 = zt17*zt9;
    const double zt23 = zt19*zt7 + zt22;
    const double zt24 = -zt15 - zt16;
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
void att_quat_to_euler_xzy_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q3;
    const double zt0 = 2.0*p1;
    const double p2 = q1 - q2;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q3;
    const double zt2 = 2.0*m1;
    const double m2 = q1 + q2;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = zt1;
    const double D_sPr_2 = -zt1;
    const double D_sPr_3 = zt0;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = zt3;
    const double D_sMr_2 = zt3;
    const double D_sMr_3 = -zt2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u3;
        const double zt9 = u1 - u2;
        const double zt10 = u0 - u3;
        const double zt11 = u1 + u2;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_3;
    double D_P2_1;
    double D_P2_2;
    double D_M1_0;
    double D_M1_3;
    double D_M2_1;
    double D_M2_2;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_3 = 1.0;
        D_P2_1 = 1.0;
        D_P2_2 = -1.0;
        D_M1_0 = 1.0;
        D_M1_3 = -1.0;
        D_M2_1 = 1.0;
        D_M2_2 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u3;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u1;
        const double zt16 = 2.0*u2;
        const double zt17 = zt15 - zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 + zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = zt38*zt39;
        const double zt42 = M1*zt41 + M2*zt40;
        const double zt43 = P1*zt41 - P2*zt40;
        const double zt44 = P1*zt40 + P2*zt41;
        const double zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M1_3*zt33 + D_P1_3*zt34;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M2_1*zt44 + D_P2_1*zt45;
        D_r3_2 = D_M2_2*zt44 + D_P2_2*zt45;
        D_r3_3 = D_M1_3*zt43 + D_P1_3*zt42;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_xzy_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R02;
    const double x3 = R00;
    const double y1_ = R21;
    const double x1 = R11;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R01*R01 + n1*n1);
        const double zt2 = R01*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = -y3*zt0;
        D_r3_1 = 0.0;
        D_r3_2 = x3*zt0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 1.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 1.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = -zt1;
        D_e2_2 = 0.0;
        D_e2_3 = 0.0;
        D_e2_4 = x1*zt2;
        D_e2_5 = 0.0;
        D_e2_6 = 0.0;
        D_e2_7 = y1_*zt2;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R10*s3 - R12*c3;
    const double zt4 = R22*c3 - R20*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = -zt3;
    const double zt8 = R22*zt5*zt7 - R12*zt6;
    const double zt9 = zt5*zt7;
    const double zt10 = R10*zt6 - R20*zt9;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt10;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt10;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt10;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt10 + s3*zt6;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt10;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt10 - c3*zt6;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt10 - s3*zt9;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt10;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt10 + c3*zt9;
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
void att_euler_yxz_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = att__cos_f64(angles0);
    const double zt14 = zt4*zt5;
    const double zt6 = zt2 - zt14*zt3;
    const double zt7 = att__cos_f64(angles1);
    const double zt8 = zt0*zt4;
    const double zt9 = zt14;
    const double zt10 = zt2*zt3 - zt9;
    const double zt11 = zt1*zt5;
    const double zt12 = zt11*zt3 + zt8;
    const double zt13 = -zt11 - zt3*zt8;
    J[0] = -zt6;
    J[1] = zt7*zt8;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt7;
    J[5] = zt13;
    J[6] = zt5*zt7;
    J[7] = -zt0*zt3;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = -zt3*zt4;
    J[11] = zt1*zt7;
    J[12] = 0.0;
    J[13] = -zt1*zt3;
    J[14] = -zt4*zt7;
    J[15] = 0.0;
    J[16] = -zt7;
    J[17] = 0.0;
    J[18] = zt13;
    J[19] = zt7*zt9;
    J[20] = zt12;
    J[21] = -zt10;
    J[22] = zt11*zt7;
    J[23] = zt6;
    J[24] = -zt0*zt7;
    J[25] = -zt3*zt5;
    J[26] = 0.0;
}

/*
 * Jacobian of euler_yxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_yxz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_yxz_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = zt1*zt3;
    const double zt5 = 0.5*angles2;
    const double zt6 = att__cos_f64(zt5);
    const double zt25 = 0.5*zt6;
    const double zt7 = zt25;
    const double zt8 = zt4*zt7;
    const double zt9 = 0.5*att__sin_f64(zt5);
    const double zt10 = att__cos_f64(zt2);
    const double zt26 = zt1*zt10;
    const double zt11 = att__sin_f64(zt0);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = zt8 - zt13;
    const double zt15 = zt4*zt9;
    const double zt16 = zt12*zt7;
    const double zt17 = zt11*zt3;
    const double zt18 = zt17*zt7;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = zt18 - zt20;
    const double zt22 = zt17*zt9;
    const double zt23 = zt19*zt7 + zt22;
    const double zt24 = -zt15 - zt16;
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
void att_quat_to_euler_yxz_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q1;
    const double zt0 = 2.0*p1;
    const double p2 = q2 - q3;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q1;
    const double zt2 = 2.0*m1;
    const double m2 = q2 + q3;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = zt0;
    const double D_sPr_2 = zt1;
    const double D_sPr_3 = -zt1;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = -zt2;
    const double D_sMr_2 = zt3;
    const double D_sMr_3 = zt3;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u1;
        const double zt9 = u2 - u3;
        const double zt10 = u0 - u1;
        const double zt11 = u2 + u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_1;
    double D_P2_2;
    double D_P2_3;
    double D_M1_0;
    double D_M1_1;
    double D_M2_2;
    double D_M2_3;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_1 = 1.0;
        D_P2_2 = 1.0;
        D_P2_3 = -1.0;
        D_M1_0 = 1.0;
        D_M1_1 = -1.0;
        D_M2_2 = 1.0;
        D_M2_3 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u1;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u2;
        const double zt16 = 2.0*u3;
        const double zt17 = zt15 - zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 + zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = zt38*zt39;
        const double zt42 = M1*zt41 + M2*zt40;
        const double zt43 = P1*zt41 - P2*zt40;
        const double zt44 = P1*zt40 + P2*zt41;
        const double zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M1_1*zt33 + D_P1_1*zt34;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M1_1*zt43 + D_P1_1*zt42;
        D_r3_2 = D_M2_2*zt44 + D_P2_2*zt45;
        D_r3_3 = D_M2_3*zt44 + D_P2_3*zt45;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_yxz_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R10;
    const double x3 = R11;
    const double y1_ = R02;
    const double x1 = R22;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R12*R12 + n1*n1);
        const double zt2 = R12*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = x3*zt0;
        D_r3_4 = -y3*zt0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 1.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 1.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = 0.0;
        D_e2_2 = y1_*zt2;
        D_e2_3 = 0.0;
        D_e2_4 = 0.0;
        D_e2_5 = -zt1;
        D_e2_6 = 0.0;
        D_e2_7 = 0.0;
        D_e2_8 = x1*zt2;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R00*c3 - R01*s3;
    const double zt4 = R20*c3 - R21*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R00*zt6 - R20*zt7;
    const double zt9 = R21*zt3*zt5 - R01*zt6;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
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
void att_euler_yzx_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles1);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__cos_f64(angles0);
    const double zt5 = zt3*zt4;
    const double zt6 = att__sin_f64(angles2);
    const double zt7 = zt4*zt6;
    const double zt8 = att__cos_f64(angles2);
    const double zt9 = zt0*zt8;
    const double zt10 = zt3*zt9 + zt7;
    const double zt11 = zt5*zt6 + zt9;
    const double zt12 = zt0*zt6;
    const double zt13 = zt4*zt8 - zt12*zt3;
    const double zt14 = zt3*zt4*zt8 - zt12;
    J[0] = -zt2;
    J[1] = -zt5;
    J[2] = 0.0;
    J[3] = zt10;
    J[4] = -zt1*zt4*zt8;
    J[5] = zt11;
    J[6] = zt13;
    J[7] = zt1*zt7;
    J[8] = zt14;
    J[9] = 0.0;
    J[10] = zt1;
    J[11] = 0.0;
    J[12] = 0.0;
    J[13] = -zt3*zt8;
    J[14] = -zt1*zt6;
    J[15] = 0.0;
    J[16] = zt3*zt6;
    J[17] = -zt1*zt8;
    J[18] = -zt1*zt4;
    J[19] = zt0*zt3;
    J[20] = 0.0;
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
void att_euler_yzx_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles1;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = 0.5*att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt5);
    const double zt26 = zt10*zt4;
    const double zt11 = att__sin_f64(zt3);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = -zt13 - zt8;
    const double zt15 = zt7*zt9;
    const double zt16 = zt12*zt2;
    const double zt17 = zt11*zt6;
    const double zt18 = zt17*zt2;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = -zt18 - zt20;
    const double zt22 = zt16 - zt15;
    const double zt23 = zt17*zt9;
    const double zt24 = zt25*zt26 - zt23;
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
void att_quat_to_euler_yzx_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q3;
    const double zt0 = 2.0*p1;
    const double p2 = q1 + q2;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q3;
    const double zt2 = 2.0*m1;
    const double m2 = q2 - q1;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = zt1;
    const double D_sPr_2 = zt1;
    const double D_sPr_3 = zt0;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = -zt3;
    const double D_sMr_2 = zt3;
    const double D_sMr_3 = -zt2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u3;
        const double zt9 = u1 + u2;
        const double zt10 = u0 - u3;
        const double zt11 = u2 - u1;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_3;
    double D_P2_1;
    double D_P2_2;
    double D_M1_0;
    double D_M1_3;
    double D_M2_1;
    double D_M2_2;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_3 = 1.0;
        D_P2_1 = 1.0;
        D_P2_2 = 1.0;
        D_M1_0 = 1.0;
        D_M1_3 = -1.0;
        D_M2_1 = -1.0;
        D_M2_2 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u3;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u1;
        const double zt16 = 2.0*u2;
        const double zt17 = zt15 + zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 - zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = -zt38;
        const double zt42 = zt39*zt41;
        const double zt43 = P1*zt42 + P2*zt40;
        const double zt44 = M1*zt42 - M2*zt40;
        const double zt45 = M1*zt40 + M2*zt42;
        const double zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M1_3*zt33 + D_P1_3*zt34;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M2_1*zt46 + D_P2_1*zt45;
        D_r3_2 = D_M2_2*zt46 + D_P2_2*zt45;
        D_r3_3 = D_M1_3*zt43 + D_P1_3*zt44;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_yzx_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R12;
    const double x3 = R11;
    const double y1_ = -R20;
    const double x1 = R00;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R10*R10 + n1*n1);
        const double zt2 = R10*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = -y3*zt0;
        D_r3_5 = -x3*zt0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 1.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = -1.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = -x1*zt2;
        D_e2_1 = 0.0;
        D_e2_2 = 0.0;
        D_e2_3 = zt1;
        D_e2_4 = 0.0;
        D_e2_5 = 0.0;
        D_e2_6 = y1_*zt2;
        D_e2_7 = 0.0;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R01*s3 + R02*c3;
    const double zt4 = R21*s3 + R22*c3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = -zt3*zt5;
    const double zt8 = R02*zt6 + R22*zt7;
    const double zt9 = R01*zt6 + R21*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 + s3*zt6;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + s3*zt7;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7;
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
void att_euler_zxy_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = att__cos_f64(angles0);
    const double zt15 = zt1*zt5;
    const double zt6 = zt4*zt5;
    const double zt7 = zt2 + zt3*zt6;
    const double zt8 = att__cos_f64(angles1);
    const double zt9 = zt0*zt4;
    const double zt10 = zt2*zt3 + zt6;
    const double zt11 = zt5*zt8;
    const double zt12 = zt0*zt3;
    const double zt13 = zt15*zt3 - zt9;
    const double zt14 = zt15 - zt12*zt4;
    J[0] = -zt7;
    J[1] = -zt8*zt9;
    J[2] = -zt10;
    J[3] = -zt11;
    J[4] = zt12;
    J[5] = 0.0;
    J[6] = zt13;
    J[7] = zt2*zt8;
    J[8] = zt14;
    J[9] = zt14;
    J[10] = zt6*zt8;
    J[11] = zt13;
    J[12] = -zt0*zt8;
    J[13] = -zt3*zt5;
    J[14] = 0.0;
    J[15] = zt10;
    J[16] = -zt1*zt11;
    J[17] = zt7;
    J[18] = 0.0;
    J[19] = zt3*zt4;
    J[20] = -zt1*zt8;
    J[21] = 0.0;
    J[22] = zt8;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = -zt1*zt3;
    J[26] = -zt4*zt8;
}

/*
 * Jacobian of euler_zxy_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxy_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 3 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxy_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles1;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = 0.5*att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt5);
    const double zt26 = zt10*zt4;
    const double zt11 = att__sin_f64(zt3);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = -zt13 - zt8;
    const double zt15 = zt7*zt9;
    const double zt16 = zt12*zt2;
    const double zt17 = zt11*zt6;
    const double zt18 = zt17*zt2;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = -zt18 - zt20;
    const double zt22 = zt17*zt9;
    const double zt23 = zt16 - zt15;
    const double zt24 = zt25*zt26 - zt22;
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
void att_quat_to_euler_zxy_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q1;
    const double zt0 = 2.0*p1;
    const double p2 = q2 + q3;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q1;
    const double zt2 = 2.0*m1;
    const double m2 = q3 - q2;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = zt0;
    const double D_sPr_2 = zt1;
    const double D_sPr_3 = zt1;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = -zt2;
    const double D_sMr_2 = -zt3;
    const double D_sMr_3 = zt3;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u1;
        const double zt9 = u2 + u3;
        const double zt10 = u0 - u1;
        const double zt11 = u3 - u2;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_1;
    double D_P2_2;
    double D_P2_3;
    double D_M1_0;
    double D_M1_1;
    double D_M2_2;
    double D_M2_3;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_1 = 1.0;
        D_P2_2 = 1.0;
        D_P2_3 = 1.0;
        D_M1_0 = 1.0;
        D_M1_1 = -1.0;
        D_M2_2 = -1.0;
        D_M2_3 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u1;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u2;
        const double zt16 = 2.0*u3;
        const double zt17 = zt15 + zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 - zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = -zt38;
        const double zt42 = zt39*zt41;
        const double zt43 = P1*zt42 + P2*zt40;
        const double zt44 = M1*zt42 - M2*zt40;
        const double zt45 = M1*zt40 + M2*zt42;
        const double zt46 = P2*zt39*zt41 - P1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M1_1*zt33 + D_P1_1*zt34;
        D_r1_2 = D_M2_2*zt35 + D_P2_2*zt36;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt44;
        D_r3_1 = D_M1_1*zt43 + D_P1_1*zt44;
        D_r3_2 = D_M2_2*zt46 + D_P2_2*zt45;
        D_r3_3 = D_M2_3*zt46 + D_P2_3*zt45;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_zxy_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = -R20;
    const double x3 = R22;
    const double y1_ = -R01;
    const double x1 = R11;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R21*R21 + n1*n1);
        const double zt2 = R21*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = -x3*zt0;
        D_r3_7 = 0.0;
        D_r3_8 = -y3*zt0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 1.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = -1.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = y1_*zt2;
        D_e2_2 = 0.0;
        D_e2_3 = 0.0;
        D_e2_4 = -x1*zt2;
        D_e2_5 = 0.0;
        D_e2_6 = 0.0;
        D_e2_7 = zt1;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R00*c3 + R02*s3;
    const double zt4 = R10*c3 + R12*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = -zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R00*zt6 + R10*zt7;
    const double zt9 = R02*zt6 + R12*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 + s3*zt7;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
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
void att_euler_zyx_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles1);
    const double zt2 = zt0*zt1;
    const double zt3 = att__sin_f64(angles1);
    const double zt4 = att__cos_f64(angles0);
    const double zt5 = zt3*zt4;
    const double zt6 = att__cos_f64(angles2);
    const double zt7 = zt4*zt6;
    const double zt8 = att__sin_f64(angles2);
    const double zt15 = zt4*zt8;
    const double zt9 = zt0*zt8;
    const double zt10 = -zt3*zt9 - zt7;
    const double zt11 = zt5*zt6 + zt9;
    const double zt12 = zt0*zt6;
    const double zt13 = zt12*zt3 - zt15;
    const double zt14 = zt12 - zt5*zt8;
    J[0] = -zt2;
    J[1] = -zt5;
    J[2] = 0.0;
    J[3] = zt10;
    J[4] = zt1*zt15;
    J[5] = zt11;
    J[6] = -zt13;
    J[7] = zt1*zt7;
    J[8] = zt14;
    J[9] = zt1*zt4;
    J[10] = -zt0*zt3;
    J[11] = 0.0;
    J[12] = -zt14;
    J[13] = zt2*zt8;
    J[14] = zt13;
    J[15] = zt11;
    J[16] = zt2*zt6;
    J[17] = zt10;
    J[18] = 0.0;
    J[19] = -zt1;
    J[20] = 0.0;
    J[21] = 0.0;
    J[22] = -zt3*zt8;
    J[23] = zt1*zt6;
    J[24] = 0.0;
    J[25] = -zt3*zt6;
    J[26] = -zt1*zt8;
}

/*
 * Jacobian of euler_zyx_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyx_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 5 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyx_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = zt1*zt3;
    const double zt5 = 0.5*angles2;
    const double zt6 = att__cos_f64(zt5);
    const double zt25 = 0.5*zt6;
    const double zt7 = zt25;
    const double zt8 = zt4*zt7;
    const double zt9 = 0.5*att__sin_f64(zt5);
    const double zt10 = att__cos_f64(zt2);
    const double zt26 = zt1*zt10;
    const double zt11 = att__sin_f64(zt0);
    const double zt12 = zt10*zt11;
    const double zt13 = zt12*zt9;
    const double zt14 = zt8 - zt13;
    const double zt15 = zt4*zt9;
    const double zt16 = zt12*zt7;
    const double zt17 = zt11*zt3;
    const double zt18 = zt17*zt7;
    const double zt19 = zt26;
    const double zt20 = zt19*zt9;
    const double zt21 = zt18 - zt20;
    const double zt22 = -zt15 - zt16;
    const double zt23 = zt17*zt9;
    const double zt24 = zt19*zt7 + zt23;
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
void att_quat_to_euler_zyx_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0 + q2;
    const double zt0 = 2.0*p1;
    const double p2 = q3 - q1;
    const double zt1 = 2.0*p2;
    const double m1 = q0 - q2;
    const double zt2 = 2.0*m1;
    const double m2 = q1 + q3;
    const double zt3 = 2.0*m2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = zt0;
    const double D_sPr_1 = -zt1;
    const double D_sPr_2 = zt0;
    const double D_sPr_3 = zt1;
    const double D_sMr_0 = zt2;
    const double D_sMr_1 = zt3;
    const double D_sMr_2 = -zt2;
    const double D_sMr_3 = zt3;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt4 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt4;
        u1 = q1*zt4;
        u2 = q2*zt4;
        u3 = q3*zt4;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt5 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt5;
        u1 = q1*zt5;
        u2 = q2*zt5;
        u3 = q3*zt5;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt6 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt6;
        D_u1_1 = zt6;
        D_u2_2 = zt6;
        D_u3_3 = zt6;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt7 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt7;
        D_u1_1 = zt7;
        D_u2_2 = zt7;
        D_u3_3 = zt7;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        P1 = p1;
        P2 = p2;
        M1 = m1;
        M2 = m2;
        sP = sPr;
        sM = sMr;
    } else {  /* from the rescaled x */
        const double zt8 = u0 + u2;
        const double zt9 = u3 - u1;
        const double zt10 = u0 - u2;
        const double zt11 = u1 + u3;
        P1 = zt8;
        P2 = zt9;
        M1 = zt10;
        M2 = zt11;
        sP = zt8*zt8 + zt9*zt9;
        sM = zt10*zt10 + zt11*zt11;
    }
    double D_P1_0;
    double D_P1_2;
    double D_P2_1;
    double D_P2_3;
    double D_M1_0;
    double D_M1_2;
    double D_M2_1;
    double D_M2_3;
    double D_sP_0;
    double D_sP_1;
    double D_sP_2;
    double D_sP_3;
    double D_sM_0;
    double D_sM_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P1_2 = 1.0;
        D_P2_1 = -1.0;
        D_P2_3 = 1.0;
        D_M1_0 = 1.0;
        D_M1_2 = -1.0;
        D_M2_1 = 1.0;
        D_M2_3 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sP_2 = D_sPr_2;
        D_sP_3 = D_sPr_3;
        D_sM_0 = D_sMr_0;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        const double zt12 = 2.0*u0;
        const double zt13 = 2.0*u2;
        const double zt14 = zt12 + zt13;
        const double zt15 = 2.0*u1;
        const double zt16 = 2.0*u3;
        const double zt17 = zt15 - zt16;
        const double zt18 = zt12 - zt13;
        const double zt19 = zt15 + zt16;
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
    const double nP = sqrt(sP);
    const double zt20 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt21 = 0.5*nM/sM;
    const double zt22 = 1.0/(nM*nM + nP*nP);
    const double zt23 = 2.0*nP*zt22;
    const double D_nP_0 = D_sP_0*zt20;
    const double D_nP_1 = D_sP_1*zt20;
    const double D_nP_2 = D_sP_2*zt20;
    const double D_nP_3 = D_sP_3*zt20;
    const double D_nM_0 = D_sM_0*zt21;
    const double D_nM_1 = D_sM_1*zt21;
    const double D_nM_2 = D_sM_2*zt21;
    const double D_nM_3 = D_sM_3*zt21;
    const double D_e2_0 = 2.0*D_nP_0*nM*zt22 - D_nM_0*zt23;
    const double D_e2_1 = 2.0*D_nP_1*nM*zt22 - D_nM_1*zt23;
    const double D_e2_2 = 2.0*D_nP_2*nM*zt22 - D_nM_2*zt23;
    const double D_e2_3 = 2.0*D_nP_3*nM*zt22 - D_nM_3*zt23;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt24 = M1*P2;
        const double zt25 = M2*P1;
        const double zt26 = zt24 + zt25;
        const double zt27 = M1*P1;
        const double zt28 = M2*P2;
        const double zt29 = zt27 - zt28;
        const double zt30 = 1.0/(zt26*zt26 + zt29*zt29);
        const double zt31 = zt29*zt30;
        const double zt32 = -zt26*zt30;
        const double zt33 = P1*zt32 + P2*zt31;
        const double zt34 = M1*zt32 + M2*zt31;
        const double zt35 = P1*zt31 - P2*zt32;
        const double zt36 = M1*zt31 - M2*zt32;
        const double zt37 = zt27 + zt28;
        const double zt38 = zt24 - zt25;
        const double zt39 = 1.0/(zt37*zt37 + zt38*zt38);
        const double zt40 = zt37*zt39;
        const double zt41 = zt38*zt39;
        const double zt42 = M1*zt41 + M2*zt40;
        const double zt43 = P1*zt41 - P2*zt40;
        const double zt44 = P1*zt40 + P2*zt41;
        const double zt45 = M2*zt38*zt39 - M1*zt40;
        D_r1_0 = D_M1_0*zt33 + D_P1_0*zt34;
        D_r1_1 = D_M2_1*zt35 + D_P2_1*zt36;
        D_r1_2 = D_M1_2*zt33 + D_P1_2*zt34;
        D_r1_3 = D_M2_3*zt35 + D_P2_3*zt36;
        D_r3_0 = D_M1_0*zt43 + D_P1_0*zt42;
        D_r3_1 = D_M2_1*zt44 + D_P2_1*zt45;
        D_r3_2 = D_M1_2*zt43 + D_P1_2*zt42;
        D_r3_3 = D_M2_3*zt44 + D_P2_3*zt45;
        D_lock0 = 0.0;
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
void att_dcm_to_euler_zyx_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R21;
    const double x3 = R22;
    const double y1_ = R10;
    const double x1 = R00;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R20*R20 + n1*n1);
        const double zt2 = R20*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = x3*zt0;
        D_r3_8 = -y3*zt0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 1.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 1.0;
        D_s3_8 = 0.0;
        D_e2_0 = x1*zt2;
        D_e2_1 = 0.0;
        D_e2_2 = 0.0;
        D_e2_3 = y1_*zt2;
        D_e2_4 = 0.0;
        D_e2_5 = 0.0;
        D_e2_6 = -zt1;
        D_e2_7 = 0.0;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R01*c3 - R02*s3;
    const double zt4 = R11*c3 - R12*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = R11*zt3*zt5 - R01*zt6;
    const double zt8 = zt3*zt5;
    const double zt9 = R02*zt6 - R12*zt8;
    const double D_r1_0 = D_c3_0*zt7 + D_s3_0*zt9;
    const double D_r1_1 = D_c3_1*zt7 + D_s3_1*zt9 - c3*zt6;
    const double D_r1_2 = D_c3_2*zt7 + D_s3_2*zt9 + s3*zt6;
    const double D_r1_3 = D_c3_3*zt7 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt7 + D_s3_4*zt9 + c3*zt8;
    const double D_r1_5 = D_c3_5*zt7 + D_s3_5*zt9 - s3*zt8;
    const double D_r1_6 = D_c3_6*zt7 + D_s3_6*zt9;
    const double D_r1_7 = D_c3_7*zt7 + D_s3_7*zt9;
    const double D_r1_8 = D_c3_8*zt7 + D_s3_8*zt9;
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
void att_euler_xyx_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__sin_f64(angles2);
    const double zt2 = att__cos_f64(angles1);
    const double zt3 = zt1*zt2;
    const double zt4 = att__cos_f64(angles2);
    const double zt5 = zt0*zt4;
    const double zt6 = zt2*zt4;
    const double zt7 = zt0*zt1;
    const double zt8 = att__cos_f64(angles0);
    const double zt9 = att__sin_f64(angles0);
    const double zt10 = -zt3*zt8 - zt4*zt9;
    const double zt11 = -zt1*zt8 - zt6*zt9;
    const double zt12 = zt1*zt9 - zt6*zt8;
    const double zt13 = zt3*zt9 - zt4*zt8;
    J[0] = 0.0;
    J[1] = -zt0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = zt3;
    J[5] = zt5;
    J[6] = 0.0;
    J[7] = zt6;
    J[8] = -zt7;
    J[9] = zt0*zt8;
    J[10] = zt2*zt9;
    J[11] = 0.0;
    J[12] = zt10;
    J[13] = zt7*zt9;
    J[14] = zt11;
    J[15] = zt12;
    J[16] = zt5*zt9;
    J[17] = zt13;
    J[18] = zt0*zt9;
    J[19] = -zt2*zt8;
    J[20] = 0.0;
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
void att_euler_xyx_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles1;
    const double zt5 = att__cos_f64(zt4);
    const double zt25 = 0.5*zt5;
    const double zt6 = zt25;
    const double zt7 = zt3*zt6;
    const double zt8 = zt1*zt7;
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt2);
    const double zt11 = zt10*zt6;
    const double zt12 = zt11*zt9;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt4);
    const double zt15 = zt14*zt9;
    const double zt16 = zt15*zt3;
    const double zt17 = zt1*zt14;
    const double zt18 = zt10*zt17;
    const double zt19 = zt7*zt9;
    const double zt20 = zt1*zt10*zt25 - zt19;
    const double zt21 = zt17*zt3;
    const double zt22 = zt10*zt15;
    const double zt23 = zt21 - zt22;
    const double zt24 = zt16 + zt18;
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
void att_quat_to_euler_xyx_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q1;
    const double m1 = q2;
    const double m2 = q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_1 = 2.0*p2;
    const double D_sMr_2 = 2.0*m1;
    const double D_sMr_3 = 2.0*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_1;
    double D_M1_2;
    double D_M2_3;
    double D_sP_0;
    double D_sP_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_1 = 1.0;
        D_M1_2 = 1.0;
        D_M2_3 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_1 = D_u1_1;
        D_M1_2 = D_u2_2;
        D_M2_3 = D_u3_3;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_1 = 2.0*D_u1_1*u1;
        D_sM_2 = 2.0*D_u2_2*u2;
        D_sM_3 = 2.0*D_u3_3*u3;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_1 = D_sP_1*zt4;
    const double D_nM_2 = D_sM_2*zt5;
    const double D_nM_3 = D_sM_3*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = -D_nP_1*zt7;
    const double D_e2_2 = D_nM_2*zt8;
    const double D_e2_3 = D_nM_3*zt8;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P1;
        const double zt10 = M2*P2;
        const double zt11 = zt9 - zt10;
        const double zt12 = M1*P2;
        const double zt13 = M2*P1;
        const double zt14 = zt12 + zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = M2*zt15;
        const double zt17 = -zt14;
        const double zt18 = M1*zt15;
        const double zt19 = P2*zt15;
        const double zt20 = P1*zt15;
        const double zt21 = zt12 - zt13;
        const double zt22 = -zt21;
        const double zt23 = zt10 + zt9;
        const double zt24 = 1.0/(zt21*zt21 + zt23*zt23);
        const double zt25 = M1*zt24;
        const double zt26 = M2*zt24;
        const double zt27 = zt23*zt24;
        D_r1_0 = D_P1_0*(zt11*zt16 + zt17*zt18);
        D_r1_1 = D_P2_1*(zt11*zt18 - zt16*zt17);
        D_r1_2 = D_M1_2*(zt11*zt19 + zt17*zt20);
        D_r1_3 = D_M2_3*(zt11*zt20 - zt17*zt19);
        D_r3_0 = D_P1_0*(zt22*zt25 - zt23*zt26);
        D_r3_1 = D_P2_1*(zt22*zt26 + zt23*zt25);
        D_r3_2 = D_M1_2*(P1*zt22*zt24 + P2*zt27);
        D_r3_3 = D_M2_3*(P2*zt22*zt24 - P1*zt27);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_xyx_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R01;
    const double x3 = R02;
    const double y1_ = R10;
    const double x1 = -R20;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R00*R00 + n1*n1);
        const double zt2 = R00*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = x3*zt0;
        D_r3_2 = -y3*zt0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 1.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 1.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = -zt1;
        D_e2_1 = 0.0;
        D_e2_2 = 0.0;
        D_e2_3 = y1_*zt2;
        D_e2_4 = 0.0;
        D_e2_5 = 0.0;
        D_e2_6 = -x1*zt2;
        D_e2_7 = 0.0;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R11*c3 - R12*s3;
    const double zt4 = R21*c3 - R22*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = -zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R11*zt6 + R21*zt7;
    const double zt9 = -R12*zt6 - R22*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 + c3*zt6;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9 - s3*zt6;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9 + c3*zt7;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7;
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
void att_euler_xzx_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = zt1*zt2;
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = zt0*zt4;
    const double zt6 = zt1*zt4;
    const double zt7 = zt0*zt2;
    const double zt8 = att__sin_f64(angles0);
    const double zt9 = att__cos_f64(angles0);
    const double zt10 = -zt3*zt8 - zt4*zt9;
    const double zt11 = -zt2*zt8 - zt6*zt9;
    const double zt12 = zt6*zt8 - zt2*zt9;
    const double zt13 = zt4*zt8 - zt3*zt9;
    J[0] = 0.0;
    J[1] = -zt0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = -zt3;
    J[5] = zt5;
    J[6] = 0.0;
    J[7] = zt6;
    J[8] = zt7;
    J[9] = -zt0*zt8;
    J[10] = zt1*zt9;
    J[11] = 0.0;
    J[12] = zt10;
    J[13] = -zt7*zt9;
    J[14] = zt11;
    J[15] = zt12;
    J[16] = zt5*zt9;
    J[17] = zt13;
    J[18] = zt0*zt9;
    J[19] = zt1*zt8;
    J[20] = 0.0;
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
void att_euler_xzx_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles1;
    const double zt5 = att__cos_f64(zt4);
    const double zt25 = 0.5*zt5;
    const double zt6 = zt25;
    const double zt7 = zt3*zt6;
    const double zt8 = zt1*zt7;
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt2);
    const double zt11 = zt10*zt6;
    const double zt12 = zt11*zt9;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt4);
    const double zt15 = zt14*zt9;
    const double zt16 = zt15*zt3;
    const double zt17 = zt1*zt14;
    const double zt18 = zt10*zt17;
    const double zt19 = zt7*zt9;
    const double zt20 = zt1*zt10*zt25 - zt19;
    const double zt21 = zt17*zt3;
    const double zt22 = zt10*zt15;
    const double zt23 = zt16 + zt18;
    const double zt24 = zt21 - zt22;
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
void att_quat_to_euler_xzx_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q1;
    const double m1 = q3;
    const double m2 = -q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_1 = 2.0*p2;
    const double D_sMr_2 = -2.0*m2;
    const double D_sMr_3 = 2.0*m1;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_1;
    double D_M1_3;
    double D_M2_2;
    double D_sP_0;
    double D_sP_1;
    double D_sM_2;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_1 = 1.0;
        D_M1_3 = 1.0;
        D_M2_2 = -1.0;
        D_sP_0 = D_sPr_0;
        D_sP_1 = D_sPr_1;
        D_sM_2 = D_sMr_2;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_1 = D_u1_1;
        D_M1_3 = D_u3_3;
        D_M2_2 = -D_u2_2;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_1 = 2.0*D_u1_1*u1;
        D_sM_2 = 2.0*D_u2_2*u2;
        D_sM_3 = 2.0*D_u3_3*u3;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_1 = D_sP_1*zt4;
    const double D_nM_2 = D_sM_2*zt5;
    const double D_nM_3 = D_sM_3*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = -D_nP_1*zt7;
    const double D_e2_2 = D_nM_2*zt8;
    const double D_e2_3 = D_nM_3*zt8;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P1;
        const double zt10 = M2*P2;
        const double zt11 = zt9 - zt10;
        const double zt12 = M1*P2;
        const double zt13 = M2*P1;
        const double zt14 = zt12 + zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = M2*zt15;
        const double zt17 = -zt14;
        const double zt18 = M1*zt15;
        const double zt19 = P1*zt15;
        const double zt20 = P2*zt15;
        const double zt21 = zt12 - zt13;
        const double zt22 = -zt21;
        const double zt23 = zt10 + zt9;
        const double zt24 = 1.0/(zt21*zt21 + zt23*zt23);
        const double zt25 = M1*zt24;
        const double zt26 = M2*zt24;
        const double zt27 = zt23*zt24;
        D_r1_0 = D_P1_0*(zt11*zt16 + zt17*zt18);
        D_r1_1 = D_P2_1*(zt11*zt18 - zt16*zt17);
        D_r1_2 = D_M2_2*(zt11*zt19 - zt17*zt20);
        D_r1_3 = D_M1_3*(zt11*zt20 + zt17*zt19);
        D_r3_0 = D_P1_0*(zt22*zt25 - zt23*zt26);
        D_r3_1 = D_P2_1*(zt22*zt26 + zt23*zt25);
        D_r3_2 = D_M2_2*(P2*zt22*zt24 - P1*zt27);
        D_r3_3 = D_M1_3*(P1*zt22*zt24 + P2*zt27);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_xzx_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R02;
    const double x3 = -R01;
    const double y1_ = R20;
    const double x1 = R10;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R00*R00 + n1*n1);
        const double zt2 = R00*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = y3*zt0;
        D_r3_2 = x3*zt0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = -1.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 1.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = -zt1;
        D_e2_1 = 0.0;
        D_e2_2 = 0.0;
        D_e2_3 = x1*zt2;
        D_e2_4 = 0.0;
        D_e2_5 = 0.0;
        D_e2_6 = y1_*zt2;
        D_e2_7 = 0.0;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R21*s3 + R22*c3;
    const double zt4 = R11*s3 + R12*c3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = R22*zt4*zt5 - R12*zt6;
    const double zt8 = R21*zt4*zt5 - R11*zt6;
    const double zt9 = zt4*zt5;
    const double D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8;
    const double D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8;
    const double D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8;
    const double D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8;
    const double D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 - s3*zt6;
    const double D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8 - c3*zt6;
    const double D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8;
    const double D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8 + s3*zt9;
    const double D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8 + c3*zt9;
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
void att_euler_yxy_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles1);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = att__cos_f64(angles0);
    const double zt15 = zt1*zt5;
    const double zt6 = zt4*zt5;
    const double zt7 = -zt2 - zt3*zt6;
    const double zt8 = att__sin_f64(angles1);
    const double zt9 = zt0*zt4;
    const double zt10 = -zt2*zt3 - zt6;
    const double zt11 = zt5*zt8;
    const double zt12 = zt0*zt3;
    const double zt13 = zt9 - zt15*zt3;
    const double zt14 = zt12*zt4 - zt15;
    J[0] = zt7;
    J[1] = zt8*zt9;
    J[2] = zt10;
    J[3] = zt11;
    J[4] = zt12;
    J[5] = 0.0;
    J[6] = -zt13;
    J[7] = -zt2*zt8;
    J[8] = -zt14;
    J[9] = 0.0;
    J[10] = zt3*zt4;
    J[11] = zt1*zt8;
    J[12] = 0.0;
    J[13] = -zt8;
    J[14] = 0.0;
    J[15] = 0.0;
    J[16] = -zt1*zt3;
    J[17] = zt4*zt8;
    J[18] = zt14;
    J[19] = zt6*zt8;
    J[20] = zt13;
    J[21] = -zt0*zt8;
    J[22] = zt3*zt5;
    J[23] = 0.0;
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
void att_euler_yxy_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles2;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = att__cos_f64(zt5);
    const double zt26 = zt4*zt9;
    const double zt10 = att__sin_f64(zt3);
    const double zt11 = zt10*zt9;
    const double zt12 = zt11*zt2;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt0);
    const double zt15 = zt10*zt6;
    const double zt16 = zt14*zt15;
    const double zt17 = zt26;
    const double zt18 = zt14*zt17;
    const double zt19 = zt14*zt7;
    const double zt20 = zt11*zt14;
    const double zt21 = zt19 - zt20;
    const double zt22 = zt15*zt2;
    const double zt23 = zt25*zt26 - zt22;
    const double zt24 = zt16 + zt18;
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
void att_quat_to_euler_yxy_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q2;
    const double m1 = q1;
    const double m2 = -q3;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_2 = 2.0*p2;
    const double D_sMr_1 = 2.0*m1;
    const double D_sMr_3 = -2.0*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_2;
    double D_M1_1;
    double D_M2_3;
    double D_sP_0;
    double D_sP_2;
    double D_sM_1;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_2 = 1.0;
        D_M1_1 = 1.0;
        D_M2_3 = -1.0;
        D_sP_0 = D_sPr_0;
        D_sP_2 = D_sPr_2;
        D_sM_1 = D_sMr_1;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_2 = D_u2_2;
        D_M1_1 = D_u1_1;
        D_M2_3 = -D_u3_3;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_2 = 2.0*D_u2_2*u2;
        D_sM_1 = 2.0*D_u1_1*u1;
        D_sM_3 = 2.0*D_u3_3*u3;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_2 = D_sP_2*zt4;
    const double D_nM_1 = D_sM_1*zt5;
    const double D_nM_3 = D_sM_3*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = D_nM_1*zt8;
    const double D_e2_2 = -D_nP_2*zt7;
    const double D_e2_3 = D_nM_3*zt8;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P2;
        const double zt10 = M2*P1;
        const double zt11 = zt10 + zt9;
        const double zt12 = M1*P1;
        const double zt13 = M2*P2;
        const double zt14 = zt12 - zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = zt14*zt15;
        const double zt17 = -zt11*zt15;
        const double zt18 = zt12 + zt13;
        const double zt19 = zt9 - zt10;
        const double zt20 = 1.0/(zt18*zt18 + zt19*zt19);
        const double zt21 = -zt19;
        const double zt22 = zt20*zt21;
        const double zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M1_1*(P1*zt17 + P2*zt16);
        D_r1_2 = D_P2_2*(M1*zt16 - M2*zt17);
        D_r1_3 = D_M2_3*(P1*zt16 - P2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M1_1*(P1*zt22 + P2*zt23);
        D_r3_2 = D_P2_2*(M1*zt23 + M2*zt22);
        D_r3_3 = D_M2_3*(P2*zt20*zt21 - P1*zt23);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_yxy_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R10;
    const double x3 = -R12;
    const double y1_ = R01;
    const double x1 = R21;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R11*R11 + n1*n1);
        const double zt2 = R11*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = x3*zt0;
        D_r3_4 = 0.0;
        D_r3_5 = y3*zt0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = -1.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 1.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = y1_*zt2;
        D_e2_2 = 0.0;
        D_e2_3 = 0.0;
        D_e2_4 = -zt1;
        D_e2_5 = 0.0;
        D_e2_6 = 0.0;
        D_e2_7 = x1*zt2;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R00*c3 + R02*s3;
    const double zt4 = R20*c3 + R22*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R00*zt6 - R20*zt7;
    const double zt9 = R02*zt6 - R22*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + s3*zt6;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - c3*zt7;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 - s3*zt7;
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
void att_euler_yzy_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles2);
    const double zt1 = att__cos_f64(angles0);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles1);
    const double zt4 = att__sin_f64(angles0);
    const double zt5 = att__cos_f64(angles2);
    const double zt14 = zt1*zt5;
    const double zt6 = zt4*zt5;
    const double zt7 = -zt2 - zt3*zt6;
    const double zt8 = att__sin_f64(angles1);
    const double zt9 = -zt2*zt3 - zt6;
    const double zt10 = zt4*zt8;
    const double zt11 = zt0*zt4;
    const double zt12 = zt11*zt3 - zt14;
    const double zt13 = zt11 - zt14*zt3;
    J[0] = zt7;
    J[1] = -zt14*zt8;
    J[2] = zt9;
    J[3] = zt10;
    J[4] = -zt1*zt3;
    J[5] = 0.0;
    J[6] = -zt12;
    J[7] = -zt2*zt8;
    J[8] = -zt13;
    J[9] = 0.0;
    J[10] = zt3*zt5;
    J[11] = -zt0*zt8;
    J[12] = 0.0;
    J[13] = -zt8;
    J[14] = 0.0;
    J[15] = 0.0;
    J[16] = zt0*zt3;
    J[17] = zt5*zt8;
    J[18] = zt13;
    J[19] = zt6*zt8;
    J[20] = zt12;
    J[21] = zt1*zt8;
    J[22] = zt3*zt4;
    J[23] = 0.0;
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
void att_euler_yzy_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles2;
    const double zt1 = att__cos_f64(zt0);
    const double zt2 = 0.5*angles0;
    const double zt3 = att__sin_f64(zt2);
    const double zt4 = 0.5*angles1;
    const double zt5 = att__cos_f64(zt4);
    const double zt25 = 0.5*zt5;
    const double zt6 = zt25;
    const double zt7 = zt3*zt6;
    const double zt8 = zt1*zt7;
    const double zt9 = att__sin_f64(zt0);
    const double zt10 = att__cos_f64(zt2);
    const double zt11 = zt10*zt6;
    const double zt12 = zt11*zt9;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt4);
    const double zt15 = zt14*zt9;
    const double zt16 = zt15*zt3;
    const double zt17 = zt1*zt14;
    const double zt18 = zt10*zt17;
    const double zt19 = zt16 + zt18;
    const double zt20 = zt7*zt9;
    const double zt21 = zt1*zt10*zt25 - zt20;
    const double zt22 = zt17*zt3;
    const double zt23 = zt10*zt15;
    const double zt24 = zt22 - zt23;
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
void att_quat_to_euler_yzy_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q2;
    const double m1 = q3;
    const double m2 = q1;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_2 = 2.0*p2;
    const double D_sMr_1 = 2.0*m2;
    const double D_sMr_3 = 2.0*m1;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_2;
    double D_M1_3;
    double D_M2_1;
    double D_sP_0;
    double D_sP_2;
    double D_sM_1;
    double D_sM_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_2 = 1.0;
        D_M1_3 = 1.0;
        D_M2_1 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_2 = D_sPr_2;
        D_sM_1 = D_sMr_1;
        D_sM_3 = D_sMr_3;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_2 = D_u2_2;
        D_M1_3 = D_u3_3;
        D_M2_1 = D_u1_1;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_2 = 2.0*D_u2_2*u2;
        D_sM_1 = 2.0*D_u1_1*u1;
        D_sM_3 = 2.0*D_u3_3*u3;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_2 = D_sP_2*zt4;
    const double D_nM_1 = D_sM_1*zt5;
    const double D_nM_3 = D_sM_3*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = D_nM_1*zt8;
    const double D_e2_2 = -D_nP_2*zt7;
    const double D_e2_3 = D_nM_3*zt8;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P2;
        const double zt10 = M2*P1;
        const double zt11 = zt10 + zt9;
        const double zt12 = M1*P1;
        const double zt13 = M2*P2;
        const double zt14 = zt12 - zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = zt14*zt15;
        const double zt17 = -zt11*zt15;
        const double zt18 = zt12 + zt13;
        const double zt19 = zt9 - zt10;
        const double zt20 = 1.0/(zt18*zt18 + zt19*zt19);
        const double zt21 = -zt19;
        const double zt22 = zt20*zt21;
        const double zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M2_1*(P1*zt16 - P2*zt17);
        D_r1_2 = D_P2_2*(M1*zt16 - M2*zt17);
        D_r1_3 = D_M1_3*(P1*zt17 + P2*zt16);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M2_1*(P2*zt20*zt21 - P1*zt23);
        D_r3_2 = D_P2_2*(M1*zt23 + M2*zt22);
        D_r3_3 = D_M1_3*(P1*zt22 + P2*zt23);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_yzy_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R12;
    const double x3 = R10;
    const double y1_ = R21;
    const double x1 = -R01;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R11*R11 + n1*n1);
        const double zt2 = R11*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = -y3*zt0;
        D_r3_4 = 0.0;
        D_r3_5 = x3*zt0;
        D_r3_6 = 0.0;
        D_r3_7 = 0.0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 1.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 1.0;
        D_s3_6 = 0.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = -x1*zt2;
        D_e2_2 = 0.0;
        D_e2_3 = 0.0;
        D_e2_4 = -zt1;
        D_e2_5 = 0.0;
        D_e2_6 = 0.0;
        D_e2_7 = y1_*zt2;
        D_e2_8 = 0.0;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R00*s3 - R02*c3;
    const double zt4 = R22*c3 - R20*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R02*zt6 + R22*zt7;
    const double zt9 = -R00*zt6 - R20*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 - s3*zt6;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9 + c3*zt6;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9 - s3*zt7;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9 + c3*zt7;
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
void att_euler_zxz_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles0);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles1);
    const double zt4 = att__sin_f64(angles2);
    const double zt5 = att__cos_f64(angles0);
    const double zt6 = zt4*zt5;
    const double zt7 = -zt2 - zt3*zt6;
    const double zt8 = att__sin_f64(angles1);
    const double zt9 = zt0*zt4;
    const double zt10 = -zt2*zt3 - zt6;
    const double zt11 = zt1*zt5;
    const double zt12 = zt9 - zt11*zt3;
    const double zt13 = zt3*zt9 - zt11;
    J[0] = zt7;
    J[1] = zt8*zt9;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt8;
    J[5] = zt13;
    J[6] = zt5*zt8;
    J[7] = zt0*zt3;
    J[8] = 0.0;
    J[9] = -zt13;
    J[10] = -zt6*zt8;
    J[11] = -zt12;
    J[12] = zt10;
    J[13] = -zt11*zt8;
    J[14] = zt7;
    J[15] = zt0*zt8;
    J[16] = -zt3*zt5;
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = zt3*zt4;
    J[20] = zt1*zt8;
    J[21] = 0.0;
    J[22] = zt1*zt3;
    J[23] = -zt4*zt8;
    J[24] = 0.0;
    J[25] = -zt8;
    J[26] = 0.0;
}

/*
 * Jacobian of euler_zxz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zxz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zxz_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles2;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = att__cos_f64(zt5);
    const double zt26 = zt4*zt9;
    const double zt10 = att__sin_f64(zt3);
    const double zt11 = zt10*zt9;
    const double zt12 = zt11*zt2;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt0);
    const double zt15 = zt10*zt6;
    const double zt16 = zt14*zt15;
    const double zt17 = zt26;
    const double zt18 = zt14*zt17;
    const double zt19 = zt14*zt7;
    const double zt20 = zt11*zt14;
    const double zt21 = zt19 - zt20;
    const double zt22 = zt15*zt2;
    const double zt23 = zt16 + zt18;
    const double zt24 = zt25*zt26 - zt22;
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
void att_quat_to_euler_zxz_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q3;
    const double m1 = q1;
    const double m2 = q2;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_3 = 2.0*p2;
    const double D_sMr_1 = 2.0*m1;
    const double D_sMr_2 = 2.0*m2;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_3;
    double D_M1_1;
    double D_M2_2;
    double D_sP_0;
    double D_sP_3;
    double D_sM_1;
    double D_sM_2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_3 = 1.0;
        D_M1_1 = 1.0;
        D_M2_2 = 1.0;
        D_sP_0 = D_sPr_0;
        D_sP_3 = D_sPr_3;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_3 = D_u3_3;
        D_M1_1 = D_u1_1;
        D_M2_2 = D_u2_2;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_3 = 2.0*D_u3_3*u3;
        D_sM_1 = 2.0*D_u1_1*u1;
        D_sM_2 = 2.0*D_u2_2*u2;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_3 = D_sP_3*zt4;
    const double D_nM_1 = D_sM_1*zt5;
    const double D_nM_2 = D_sM_2*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = D_nM_1*zt8;
    const double D_e2_2 = D_nM_2*zt8;
    const double D_e2_3 = -D_nP_3*zt7;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P2;
        const double zt10 = M2*P1;
        const double zt11 = zt10 + zt9;
        const double zt12 = M1*P1;
        const double zt13 = M2*P2;
        const double zt14 = zt12 - zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = zt14*zt15;
        const double zt17 = -zt11*zt15;
        const double zt18 = zt12 + zt13;
        const double zt19 = zt9 - zt10;
        const double zt20 = 1.0/(zt18*zt18 + zt19*zt19);
        const double zt21 = -zt19;
        const double zt22 = zt20*zt21;
        const double zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M1_1*(P1*zt17 + P2*zt16);
        D_r1_2 = D_M2_2*(P1*zt16 - P2*zt17);
        D_r1_3 = D_P2_3*(M1*zt16 - M2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M1_1*(P1*zt22 + P2*zt23);
        D_r3_2 = D_M2_2*(P2*zt20*zt21 - P1*zt23);
        D_r3_3 = D_P2_3*(M1*zt23 + M2*zt22);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_zxz_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R20;
    const double x3 = R21;
    const double y1_ = R02;
    const double x1 = -R12;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R22*R22 + n1*n1);
        const double zt2 = R22*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = x3*zt0;
        D_r3_7 = -y3*zt0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = 0.0;
        D_c3_7 = 1.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 1.0;
        D_s3_7 = 0.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = 0.0;
        D_e2_2 = y1_*zt2;
        D_e2_3 = 0.0;
        D_e2_4 = 0.0;
        D_e2_5 = -x1*zt2;
        D_e2_6 = 0.0;
        D_e2_7 = 0.0;
        D_e2_8 = -zt1;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R00*c3 - R01*s3;
    const double zt4 = R10*c3 - R11*s3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = -zt4*zt5;
    const double zt7 = zt3*zt5;
    const double zt8 = R00*zt6 + R10*zt7;
    const double zt9 = -R01*zt6 - R11*zt7;
    const double D_r1_0 = D_c3_0*zt8 + D_s3_0*zt9 + c3*zt6;
    const double D_r1_1 = D_c3_1*zt8 + D_s3_1*zt9 - s3*zt6;
    const double D_r1_2 = D_c3_2*zt8 + D_s3_2*zt9;
    const double D_r1_3 = D_c3_3*zt8 + D_s3_3*zt9 + c3*zt7;
    const double D_r1_4 = D_c3_4*zt8 + D_s3_4*zt9 - s3*zt7;
    const double D_r1_5 = D_c3_5*zt8 + D_s3_5*zt9;
    const double D_r1_6 = D_c3_6*zt8 + D_s3_6*zt9;
    const double D_r1_7 = D_c3_7*zt8 + D_s3_7*zt9;
    const double D_r1_8 = D_c3_8*zt8 + D_s3_8*zt9;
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
void att_euler_zyz_to_dcm_jacobian_f64(const double angles[3], double J[27])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = att__sin_f64(angles2);
    const double zt1 = att__cos_f64(angles0);
    const double zt2 = zt0*zt1;
    const double zt3 = att__cos_f64(angles1);
    const double zt4 = att__sin_f64(angles0);
    const double zt5 = att__cos_f64(angles2);
    const double zt6 = zt4*zt5;
    const double zt7 = -zt2 - zt3*zt6;
    const double zt8 = att__sin_f64(angles1);
    const double zt9 = zt1*zt5;
    const double zt10 = -zt2*zt3 - zt6;
    const double zt11 = zt0*zt4;
    const double zt12 = zt11*zt3 - zt9;
    const double zt13 = zt11 - zt3*zt9;
    J[0] = zt7;
    J[1] = -zt8*zt9;
    J[2] = zt10;
    J[3] = zt12;
    J[4] = zt2*zt8;
    J[5] = zt13;
    J[6] = -zt4*zt8;
    J[7] = zt1*zt3;
    J[8] = 0.0;
    J[9] = -zt13;
    J[10] = -zt6*zt8;
    J[11] = -zt12;
    J[12] = zt10;
    J[13] = zt11*zt8;
    J[14] = zt7;
    J[15] = zt1*zt8;
    J[16] = zt3*zt4;
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = -zt3*zt5;
    J[20] = zt0*zt8;
    J[21] = 0.0;
    J[22] = zt0*zt3;
    J[23] = zt5*zt8;
    J[24] = 0.0;
    J[25] = -zt8;
    J[26] = 0.0;
}

/*
 * Jacobian of euler_zyz_to_quat with respect to angles: J[i, j] = d out_i / d angles_j, rows = q
 * (4) flattened row-major, columns = angles flattened row-major; d/dangles in R^3. Derived from
 * euler_zyz_to_quat's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 8 add, 4 neg, 6 trans (worst-case path, called functions included).
 */
void att_euler_zyz_to_quat_jacobian_f64(const double angles[3], double J[12])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double zt0 = 0.5*angles1;
    const double zt1 = att__cos_f64(zt0);
    const double zt25 = 0.5*zt1;
    const double zt2 = zt25;
    const double zt3 = 0.5*angles2;
    const double zt4 = att__cos_f64(zt3);
    const double zt5 = 0.5*angles0;
    const double zt6 = att__sin_f64(zt5);
    const double zt7 = zt4*zt6;
    const double zt8 = zt2*zt7;
    const double zt9 = att__cos_f64(zt5);
    const double zt26 = zt4*zt9;
    const double zt10 = att__sin_f64(zt3);
    const double zt11 = zt10*zt9;
    const double zt12 = zt11*zt2;
    const double zt13 = -zt12 - zt8;
    const double zt14 = 0.5*att__sin_f64(zt0);
    const double zt15 = zt10*zt6;
    const double zt16 = zt14*zt15;
    const double zt17 = zt26;
    const double zt18 = zt14*zt17;
    const double zt19 = zt16 + zt18;
    const double zt20 = zt14*zt7;
    const double zt21 = zt11*zt14;
    const double zt22 = zt20 - zt21;
    const double zt23 = zt15*zt2;
    const double zt24 = zt25*zt26 - zt23;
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
void att_quat_to_euler_zyz_jacobian_f64(const double q[4], double J[12])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double p1 = q0;
    const double p2 = q3;
    const double m1 = q2;
    const double m2 = -q1;
    const double sPr = p1*p1 + p2*p2;
    const double sMr = m1*m1 + m2*m2;
    const double D_sPr_0 = 2.0*p1;
    const double D_sPr_3 = 2.0*p2;
    const double D_sMr_1 = -2.0*m2;
    const double D_sMr_2 = 2.0*m1;
    const double n2r = sMr + sPr;
    double u0;
    double u1;
    double u2;
    double u3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        u0 = q0;
        u1 = q1;
        u2 = q2;
        u3 = q3;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt0 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        u0 = q0*zt0;
        u1 = q1*zt0;
        u2 = q2*zt0;
        u3 = q3*zt0;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt1 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        u0 = q0*zt1;
        u1 = q1*zt1;
        u2 = q2*zt1;
        u3 = q3*zt1;
    }
    double D_u0_0;
    double D_u1_1;
    double D_u2_2;
    double D_u3_3;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_u0_0 = 1.0;
        D_u1_1 = 1.0;
        D_u2_2 = 1.0;
        D_u3_3 = 1.0;
    } else if (n2r < ATT_SQ_LO_F64) {  /* tiny (also 0): x / (2^p m) */
        const double zt2 = 1.0/(2251799813685248.0*fabs(q0) + 2251799813685248.0*fabs(q1) + 2251799813685248.0*fabs(q2) + 2251799813685248.0*fabs(q3));
        D_u0_0 = zt2;
        D_u1_1 = zt2;
        D_u2_2 = zt2;
        D_u3_3 = zt2;
    } else {  /* huge (also NaN, inf): x / m */
        const double zt3 = 1.0/(0.25*fabs(q0) + 0.25*fabs(q1) + 0.25*fabs(q2) + 0.25*fabs(q3));
        D_u0_0 = zt3;
        D_u1_1 = zt3;
        D_u2_2 = zt3;
        D_u3_3 = zt3;
    }
    double P1;
    double P2;
    double M1;
    double M2;
    double sP;
    double sM;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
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
    double D_P1_0;
    double D_P2_3;
    double D_M1_2;
    double D_M2_1;
    double D_sP_0;
    double D_sP_3;
    double D_sM_1;
    double D_sM_2;
    if ((n2r >= ATT_SQ_LO_F64) && (n2r <= ATT_SQ_HI_F64)) {  /* |x|^2 in range */
        D_P1_0 = 1.0;
        D_P2_3 = 1.0;
        D_M1_2 = 1.0;
        D_M2_1 = -1.0;
        D_sP_0 = D_sPr_0;
        D_sP_3 = D_sPr_3;
        D_sM_1 = D_sMr_1;
        D_sM_2 = D_sMr_2;
    } else {  /* from the rescaled x */
        D_P1_0 = D_u0_0;
        D_P2_3 = D_u3_3;
        D_M1_2 = D_u2_2;
        D_M2_1 = -D_u1_1;
        D_sP_0 = 2.0*D_u0_0*u0;
        D_sP_3 = 2.0*D_u3_3*u3;
        D_sM_1 = 2.0*D_u1_1*u1;
        D_sM_2 = 2.0*D_u2_2*u2;
    }
    const double nP = sqrt(sP);
    const double zt4 = 0.5*nP/sP;
    const double nM = sqrt(sM);
    const double zt5 = 0.5*nM/sM;
    const double zt6 = 2.0/(nM*nM + nP*nP);
    const double zt7 = nM*zt6;
    const double zt8 = nP*zt6;
    const double D_nP_0 = D_sP_0*zt4;
    const double D_nP_3 = D_sP_3*zt4;
    const double D_nM_1 = D_sM_1*zt5;
    const double D_nM_2 = D_sM_2*zt5;
    const double D_e2_0 = -D_nP_0*zt7;
    const double D_e2_1 = D_nM_1*zt8;
    const double D_e2_2 = D_nM_2*zt8;
    const double D_e2_3 = -D_nP_3*zt7;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r1_3;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_lock0;
    if (nM <= nP*ATT_GIMBAL_LOCK_F64) {  /* lock: |M| = 0, first = 2 sigma, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (nP <= nM*ATT_GIMBAL_LOCK_F64) {  /* lock: |P| = 0, first = 2 delta, third 0 */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r1_3 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else {  /* regular */
        const double zt9 = M1*P2;
        const double zt10 = M2*P1;
        const double zt11 = zt10 + zt9;
        const double zt12 = M1*P1;
        const double zt13 = M2*P2;
        const double zt14 = zt12 - zt13;
        const double zt15 = 1.0/(zt11*zt11 + zt14*zt14);
        const double zt16 = zt14*zt15;
        const double zt17 = -zt11*zt15;
        const double zt18 = zt12 + zt13;
        const double zt19 = zt9 - zt10;
        const double zt20 = 1.0/(zt18*zt18 + zt19*zt19);
        const double zt21 = -zt19;
        const double zt22 = zt20*zt21;
        const double zt23 = zt18*zt20;
        D_r1_0 = D_P1_0*(M1*zt17 + M2*zt16);
        D_r1_1 = D_M2_1*(P1*zt16 - P2*zt17);
        D_r1_2 = D_M1_2*(P1*zt17 + P2*zt16);
        D_r1_3 = D_P2_3*(M1*zt16 - M2*zt17);
        D_r3_0 = D_P1_0*(M1*zt22 - M2*zt23);
        D_r3_1 = D_M2_1*(P2*zt20*zt21 - P1*zt23);
        D_r3_2 = D_M1_2*(P1*zt22 + P2*zt23);
        D_r3_3 = D_P2_3*(M1*zt23 + M2*zt22);
        D_lock0 = 0.0;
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
void att_dcm_to_euler_zyz_jacobian_f64(const double R[9], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double sum9 = R00 + R01 + R02 + R10 + R11 + R12 + R20 + R21 + R22;
    const double y3 = R21;
    const double x3 = -R20;
    const double y1_ = R12;
    const double x1 = R02;
    const double n1 = sqrt(x1*x1 + y1_*y1_);
    double c3;
    double s3;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        c3 = 1.0;
        s3 = 0.0;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        c3 = x3;
        s3 = y3;
    } else {  /* non-finite entry: NaN */
        c3 = (double)NAN;
        s3 = (double)NAN;
    }
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    double D_r3_3;
    double D_r3_4;
    double D_r3_5;
    double D_r3_6;
    double D_r3_7;
    double D_r3_8;
    double D_c3_0;
    double D_c3_1;
    double D_c3_2;
    double D_c3_3;
    double D_c3_4;
    double D_c3_5;
    double D_c3_6;
    double D_c3_7;
    double D_c3_8;
    double D_s3_0;
    double D_s3_1;
    double D_s3_2;
    double D_s3_3;
    double D_s3_4;
    double D_s3_5;
    double D_s3_6;
    double D_s3_7;
    double D_s3_8;
    double D_e2_0;
    double D_e2_1;
    double D_e2_2;
    double D_e2_3;
    double D_e2_4;
    double D_e2_5;
    double D_e2_6;
    double D_e2_7;
    double D_e2_8;
    double D_lock0;
    if ((fabs(sum9) <= 9.0) && (x3*x3 + y3*y3 <= ATT_GIMBAL_LOCK_SQ_F64)) {  /* lock: n = 0, third angle 0 */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if (fabs(sum9) <= 9.0) {  /* regular */
        const double zt0 = 1.0/(x3*x3 + y3*y3);
        const double zt1 = n1/(R22*R22 + n1*n1);
        const double zt2 = R22*zt1/(x1*x1 + y1_*y1_);
        D_r3_0 = 0.0;
        D_r3_1 = 0.0;
        D_r3_2 = 0.0;
        D_r3_3 = 0.0;
        D_r3_4 = 0.0;
        D_r3_5 = 0.0;
        D_r3_6 = y3*zt0;
        D_r3_7 = x3*zt0;
        D_r3_8 = 0.0;
        D_c3_0 = 0.0;
        D_c3_1 = 0.0;
        D_c3_2 = 0.0;
        D_c3_3 = 0.0;
        D_c3_4 = 0.0;
        D_c3_5 = 0.0;
        D_c3_6 = -1.0;
        D_c3_7 = 0.0;
        D_c3_8 = 0.0;
        D_s3_0 = 0.0;
        D_s3_1 = 0.0;
        D_s3_2 = 0.0;
        D_s3_3 = 0.0;
        D_s3_4 = 0.0;
        D_s3_5 = 0.0;
        D_s3_6 = 0.0;
        D_s3_7 = 1.0;
        D_s3_8 = 0.0;
        D_e2_0 = 0.0;
        D_e2_1 = 0.0;
        D_e2_2 = x1*zt2;
        D_e2_3 = 0.0;
        D_e2_4 = 0.0;
        D_e2_5 = y1_*zt2;
        D_e2_6 = 0.0;
        D_e2_7 = 0.0;
        D_e2_8 = -zt1;
        D_lock0 = 0.0;
    } else {  /* non-finite entry: NaN */
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
        D_r3_3 = (double)NAN;
        D_r3_4 = (double)NAN;
        D_r3_5 = (double)NAN;
        D_r3_6 = (double)NAN;
        D_r3_7 = (double)NAN;
        D_r3_8 = (double)NAN;
        D_c3_0 = (double)NAN;
        D_c3_1 = (double)NAN;
        D_c3_2 = (double)NAN;
        D_c3_3 = (double)NAN;
        D_c3_4 = (double)NAN;
        D_c3_5 = (double)NAN;
        D_c3_6 = (double)NAN;
        D_c3_7 = (double)NAN;
        D_c3_8 = (double)NAN;
        D_s3_0 = (double)NAN;
        D_s3_1 = (double)NAN;
        D_s3_2 = (double)NAN;
        D_s3_3 = (double)NAN;
        D_s3_4 = (double)NAN;
        D_s3_5 = (double)NAN;
        D_s3_6 = (double)NAN;
        D_s3_7 = (double)NAN;
        D_s3_8 = (double)NAN;
        D_e2_0 = (double)NAN;
        D_e2_1 = (double)NAN;
        D_e2_2 = (double)NAN;
        D_e2_3 = (double)NAN;
        D_e2_4 = (double)NAN;
        D_e2_5 = (double)NAN;
        D_e2_6 = (double)NAN;
        D_e2_7 = (double)NAN;
        D_e2_8 = (double)NAN;
        D_lock0 = 0.0;
    }
    const double zt3 = R10*s3 + R11*c3;
    const double zt4 = R00*s3 + R01*c3;
    const double zt5 = 1.0/(zt3*zt3 + zt4*zt4);
    const double zt6 = zt3*zt5;
    const double zt7 = R11*zt4*zt5 - R01*zt6;
    const double zt8 = R10*zt4*zt5 - R00*zt6;
    const double zt9 = zt4*zt5;
    const double D_r1_0 = D_c3_0*zt7 + D_s3_0*zt8 - s3*zt6;
    const double D_r1_1 = D_c3_1*zt7 + D_s3_1*zt8 - c3*zt6;
    const double D_r1_2 = D_c3_2*zt7 + D_s3_2*zt8;
    const double D_r1_3 = D_c3_3*zt7 + D_s3_3*zt8 + s3*zt9;
    const double D_r1_4 = D_c3_4*zt7 + D_s3_4*zt8 + c3*zt9;
    const double D_r1_5 = D_c3_5*zt7 + D_s3_5*zt8;
    const double D_r1_6 = D_c3_6*zt7 + D_s3_6*zt8;
    const double D_r1_7 = D_c3_7*zt7 + D_s3_7*zt8;
    const double D_r1_8 = D_c3_8*zt7 + D_s3_8*zt8;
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
void att_rpy_to_dcm_jacobian_f64(const double rpy[3], double J[27])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_J[27];
    att_euler_zyx_to_dcm_jacobian_f64(in_angles, out_J);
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
void att_rpy_to_quat_jacobian_f64(const double rpy[3], double J[12])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_J[12];
    att_euler_zyx_to_quat_jacobian_f64(in_angles, out_J);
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
void att_quat_to_rpy_jacobian_f64(const double q[4], double J[12])
{
    double out_J[12];
    att_quat_to_euler_zyx_jacobian_f64(q, out_J);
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
void att_dcm_to_rpy_jacobian_f64(const double R[9], double J[27])
{
    double out_J[27];
    att_dcm_to_euler_zyx_jacobian_f64(R, out_J);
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
void att_att_to_dcm_jacobian_f64(const double att[3], double J[27])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double in_angles[3] = {att2, att0, att1};
    double out_J[27];
    att_euler_zxy_to_dcm_jacobian_f64(in_angles, out_J);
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
void att_dcm_to_att_jacobian_f64(const double R[9], double J[27])
{
    double out_J[27];
    att_dcm_to_euler_zxy_jacobian_f64(R, out_J);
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
void att_quat_derivative_jacobian_q_f64(const double q[4], const double omega[3], double J[16])
{
    (void)q;
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double hx = 0.5*omega0;
    const double hy = 0.5*omega1;
    const double hz = 0.5*omega2;
    const double zt0 = -hx;
    const double zt1 = -hy;
    const double zt2 = -hz;
    J[0] = 0.0;
    J[1] = zt0;
    J[2] = zt1;
    J[3] = zt2;
    J[4] = hx;
    J[5] = 0.0;
    J[6] = hz;
    J[7] = zt1;
    J[8] = hy;
    J[9] = zt2;
    J[10] = 0.0;
    J[11] = hx;
    J[12] = hz;
    J[13] = hy;
    J[14] = zt0;
    J[15] = 0.0;
}

/*
 * Jacobian of quat_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = qdot
 * (4) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * quat_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 4 mul, 3 neg (worst-case path, called functions included).
 */
void att_quat_derivative_jacobian_omega_f64(const double q[4], const double omega[3], double J[12])
{
    (void)omega;
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    const double zt0 = 0.5*q1;
    const double zt1 = -zt0;
    const double zt2 = 0.5*q2;
    const double zt3 = -zt2;
    const double zt4 = 0.5*q3;
    const double zt5 = -zt4;
    const double zt6 = 0.5*q0;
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
void att_dcm_derivative_jacobian_R_f64(const double R[9], const double omega[3], double J[81])
{
    (void)R;
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double zt0 = -omega1;
    const double zt1 = -omega2;
    const double zt2 = -omega0;
    J[0] = 0.0;
    J[1] = omega2;
    J[2] = zt0;
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = 0.0;
    J[8] = 0.0;
    J[9] = zt1;
    J[10] = 0.0;
    J[11] = omega0;
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = 0.0;
    J[16] = 0.0;
    J[17] = 0.0;
    J[18] = omega1;
    J[19] = zt2;
    J[20] = 0.0;
    J[21] = 0.0;
    J[22] = 0.0;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 0.0;
    J[27] = 0.0;
    J[28] = 0.0;
    J[29] = 0.0;
    J[30] = 0.0;
    J[31] = omega2;
    J[32] = zt0;
    J[33] = 0.0;
    J[34] = 0.0;
    J[35] = 0.0;
    J[36] = 0.0;
    J[37] = 0.0;
    J[38] = 0.0;
    J[39] = zt1;
    J[40] = 0.0;
    J[41] = omega0;
    J[42] = 0.0;
    J[43] = 0.0;
    J[44] = 0.0;
    J[45] = 0.0;
    J[46] = 0.0;
    J[47] = 0.0;
    J[48] = omega1;
    J[49] = zt2;
    J[50] = 0.0;
    J[51] = 0.0;
    J[52] = 0.0;
    J[53] = 0.0;
    J[54] = 0.0;
    J[55] = 0.0;
    J[56] = 0.0;
    J[57] = 0.0;
    J[58] = 0.0;
    J[59] = 0.0;
    J[60] = 0.0;
    J[61] = omega2;
    J[62] = zt0;
    J[63] = 0.0;
    J[64] = 0.0;
    J[65] = 0.0;
    J[66] = 0.0;
    J[67] = 0.0;
    J[68] = 0.0;
    J[69] = zt1;
    J[70] = 0.0;
    J[71] = omega0;
    J[72] = 0.0;
    J[73] = 0.0;
    J[74] = 0.0;
    J[75] = 0.0;
    J[76] = 0.0;
    J[77] = 0.0;
    J[78] = omega1;
    J[79] = zt2;
    J[80] = 0.0;
}

/*
 * Jacobian of dcm_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows = Rdot
 * (9) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived from
 * dcm_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 9 neg (worst-case path, called functions included).
 */
void att_dcm_derivative_jacobian_omega_f64(const double R[9], const double omega[3], double J[27])
{
    (void)omega;
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    J[0] = 0.0;
    J[1] = -R02;
    J[2] = R01;
    J[3] = R02;
    J[4] = 0.0;
    J[5] = -R00;
    J[6] = -R01;
    J[7] = R00;
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = -R12;
    J[11] = R11;
    J[12] = R12;
    J[13] = 0.0;
    J[14] = -R10;
    J[15] = -R11;
    J[16] = R10;
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = -R22;
    J[20] = R21;
    J[21] = R22;
    J[22] = 0.0;
    J[23] = -R20;
    J[24] = -R21;
    J[25] = R20;
    J[26] = 0.0;
}

/*
 * Jacobian of quat_integrate with respect to q: J[i, j] = d out_i / d q_j, rows = q_next (4)
 * flattened row-major, columns = q flattened row-major; ambient: d/dq in R^4 of the evaluation
 * form extended off |q| = 1 as written (homogeneous of degree 0 in q). Derived from
 * quat_integrate's steps (same branches; Taylor arms with their own derived series).
 * Operations: 159 mul, 86 add, 7 neg, 6 div, 2 sqrt, 2 trans, 13 cmp, 9 branch, 4 call, 11 abs
 * (worst-case path, called functions included).
 */
void att_quat_integrate_jacobian_q_f64(const double q[4], const double omega[3], double dt, double J[16])
{
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    double out_r[4];
    att_quat_multiply_f64(q, out_q, out_r);
    double out_J[16];
    att_quat_multiply_jacobian_p_f64(q, out_q, out_J);
    double out_J2[16];
    att_quat_normalize_jacobian_f64(out_r, out_J2);
    const double D_qn0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const double D_qn0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const double D_qn0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const double D_qn0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const double D_qn1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const double D_qn1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const double D_qn1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const double D_qn1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const double D_qn2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const double D_qn2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const double D_qn2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const double D_qn2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
    const double D_qn3_0 = out_J[0]*out_J2[12] + out_J[4]*out_J2[13] + out_J[8]*out_J2[14] + out_J[12]*out_J2[15];
    const double D_qn3_1 = out_J[1]*out_J2[12] + out_J[5]*out_J2[13] + out_J[9]*out_J2[14] + out_J[13]*out_J2[15];
    const double D_qn3_2 = out_J[2]*out_J2[12] + out_J[6]*out_J2[13] + out_J[10]*out_J2[14] + out_J[14]*out_J2[15];
    const double D_qn3_3 = out_J[3]*out_J2[12] + out_J[7]*out_J2[13] + out_J[11]*out_J2[14] + out_J[15]*out_J2[15];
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
void att_quat_integrate_jacobian_omega_f64(const double q[4], const double omega[3], double dt, double J[12])
{
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    const double in_phi2[3] = {phi0, phi1, phi2};
    double out_J[12];
    att_rotvec_to_quat_jacobian_f64(in_phi2, out_J);
    const double D_d0_0 = out_J[0]*dt;
    const double D_d0_1 = out_J[1]*dt;
    const double D_d0_2 = out_J[2]*dt;
    const double D_d1_0 = out_J[3]*dt;
    const double D_d1_1 = out_J[4]*dt;
    const double D_d1_2 = out_J[5]*dt;
    const double D_d2_0 = out_J[6]*dt;
    const double D_d2_1 = out_J[7]*dt;
    const double D_d2_2 = out_J[8]*dt;
    const double D_d3_0 = out_J[9]*dt;
    const double D_d3_1 = out_J[10]*dt;
    const double D_d3_2 = out_J[11]*dt;
    double out_r[4];
    att_quat_multiply_f64(q, out_q, out_r);
    double out_J2[16];
    att_quat_multiply_jacobian_q_f64(q, out_q, out_J2);
    const double D_r0_0 = D_d0_0*out_J2[0] + D_d1_0*out_J2[1] + D_d2_0*out_J2[2] + D_d3_0*out_J2[3];
    const double D_r0_1 = D_d0_1*out_J2[0] + D_d1_1*out_J2[1] + D_d2_1*out_J2[2] + D_d3_1*out_J2[3];
    const double D_r0_2 = D_d0_2*out_J2[0] + D_d1_2*out_J2[1] + D_d2_2*out_J2[2] + D_d3_2*out_J2[3];
    const double D_r1_0 = D_d0_0*out_J2[4] + D_d1_0*out_J2[5] + D_d2_0*out_J2[6] + D_d3_0*out_J2[7];
    const double D_r1_1 = D_d0_1*out_J2[4] + D_d1_1*out_J2[5] + D_d2_1*out_J2[6] + D_d3_1*out_J2[7];
    const double D_r1_2 = D_d0_2*out_J2[4] + D_d1_2*out_J2[5] + D_d2_2*out_J2[6] + D_d3_2*out_J2[7];
    const double D_r2_0 = D_d0_0*out_J2[8] + D_d1_0*out_J2[9] + D_d2_0*out_J2[10] + D_d3_0*out_J2[11];
    const double D_r2_1 = D_d0_1*out_J2[8] + D_d1_1*out_J2[9] + D_d2_1*out_J2[10] + D_d3_1*out_J2[11];
    const double D_r2_2 = D_d0_2*out_J2[8] + D_d1_2*out_J2[9] + D_d2_2*out_J2[10] + D_d3_2*out_J2[11];
    const double D_r3_0 = D_d0_0*out_J2[12] + D_d1_0*out_J2[13] + D_d2_0*out_J2[14] + D_d3_0*out_J2[15];
    const double D_r3_1 = D_d0_1*out_J2[12] + D_d1_1*out_J2[13] + D_d2_1*out_J2[14] + D_d3_1*out_J2[15];
    const double D_r3_2 = D_d0_2*out_J2[12] + D_d1_2*out_J2[13] + D_d2_2*out_J2[14] + D_d3_2*out_J2[15];
    double out_J3[16];
    att_quat_normalize_jacobian_f64(out_r, out_J3);
    const double D_qn0_0 = D_r0_0*out_J3[0] + D_r1_0*out_J3[1] + D_r2_0*out_J3[2] + D_r3_0*out_J3[3];
    const double D_qn0_1 = D_r0_1*out_J3[0] + D_r1_1*out_J3[1] + D_r2_1*out_J3[2] + D_r3_1*out_J3[3];
    const double D_qn0_2 = D_r0_2*out_J3[0] + D_r1_2*out_J3[1] + D_r2_2*out_J3[2] + D_r3_2*out_J3[3];
    const double D_qn1_0 = D_r0_0*out_J3[4] + D_r1_0*out_J3[5] + D_r2_0*out_J3[6] + D_r3_0*out_J3[7];
    const double D_qn1_1 = D_r0_1*out_J3[4] + D_r1_1*out_J3[5] + D_r2_1*out_J3[6] + D_r3_1*out_J3[7];
    const double D_qn1_2 = D_r0_2*out_J3[4] + D_r1_2*out_J3[5] + D_r2_2*out_J3[6] + D_r3_2*out_J3[7];
    const double D_qn2_0 = D_r0_0*out_J3[8] + D_r1_0*out_J3[9] + D_r2_0*out_J3[10] + D_r3_0*out_J3[11];
    const double D_qn2_1 = D_r0_1*out_J3[8] + D_r1_1*out_J3[9] + D_r2_1*out_J3[10] + D_r3_1*out_J3[11];
    const double D_qn2_2 = D_r0_2*out_J3[8] + D_r1_2*out_J3[9] + D_r2_2*out_J3[10] + D_r3_2*out_J3[11];
    const double D_qn3_0 = D_r0_0*out_J3[12] + D_r1_0*out_J3[13] + D_r2_0*out_J3[14] + D_r3_0*out_J3[15];
    const double D_qn3_1 = D_r0_1*out_J3[12] + D_r1_1*out_J3[13] + D_r2_1*out_J3[14] + D_r3_1*out_J3[15];
    const double D_qn3_2 = D_r0_2*out_J3[12] + D_r1_2*out_J3[13] + D_r2_2*out_J3[14] + D_r3_2*out_J3[15];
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
void att_quat_integrate_jacobian_dt_f64(const double q[4], const double omega[3], double dt, double J[4])
{
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    const double in_phi2[3] = {phi0, phi1, phi2};
    double out_J[12];
    att_rotvec_to_quat_jacobian_f64(in_phi2, out_J);
    const double D_d0_0 = out_J[0]*omega0 + out_J[1]*omega1 + out_J[2]*omega2;
    const double D_d1_0 = out_J[3]*omega0 + out_J[4]*omega1 + out_J[5]*omega2;
    const double D_d2_0 = out_J[6]*omega0 + out_J[7]*omega1 + out_J[8]*omega2;
    const double D_d3_0 = out_J[9]*omega0 + out_J[10]*omega1 + out_J[11]*omega2;
    double out_r[4];
    att_quat_multiply_f64(q, out_q, out_r);
    double out_J2[16];
    att_quat_multiply_jacobian_q_f64(q, out_q, out_J2);
    const double D_r0_0 = D_d0_0*out_J2[0] + D_d1_0*out_J2[1] + D_d2_0*out_J2[2] + D_d3_0*out_J2[3];
    const double D_r1_0 = D_d0_0*out_J2[4] + D_d1_0*out_J2[5] + D_d2_0*out_J2[6] + D_d3_0*out_J2[7];
    const double D_r2_0 = D_d0_0*out_J2[8] + D_d1_0*out_J2[9] + D_d2_0*out_J2[10] + D_d3_0*out_J2[11];
    const double D_r3_0 = D_d0_0*out_J2[12] + D_d1_0*out_J2[13] + D_d2_0*out_J2[14] + D_d3_0*out_J2[15];
    double out_J3[16];
    att_quat_normalize_jacobian_f64(out_r, out_J3);
    const double D_qn0_0 = D_r0_0*out_J3[0] + D_r1_0*out_J3[1] + D_r2_0*out_J3[2] + D_r3_0*out_J3[3];
    const double D_qn1_0 = D_r0_0*out_J3[4] + D_r1_0*out_J3[5] + D_r2_0*out_J3[6] + D_r3_0*out_J3[7];
    const double D_qn2_0 = D_r0_0*out_J3[8] + D_r1_0*out_J3[9] + D_r2_0*out_J3[10] + D_r3_0*out_J3[11];
    const double D_qn3_0 = D_r0_0*out_J3[12] + D_r1_0*out_J3[13] + D_r2_0*out_J3[14] + D_r3_0*out_J3[15];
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
void att_dcm_integrate_jacobian_R_f64(const double R[9], const double omega[3], double dt, double J[81])
{
    (void)R;
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_R[9];
    att_rotvec_to_dcm_f64(in_phi, out_R);
    J[0] = out_R[0];
    J[1] = out_R[3];
    J[2] = out_R[6];
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = 0.0;
    J[8] = 0.0;
    J[9] = out_R[1];
    J[10] = out_R[4];
    J[11] = out_R[7];
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = 0.0;
    J[16] = 0.0;
    J[17] = 0.0;
    J[18] = out_R[2];
    J[19] = out_R[5];
    J[20] = out_R[8];
    J[21] = 0.0;
    J[22] = 0.0;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 0.0;
    J[27] = 0.0;
    J[28] = 0.0;
    J[29] = 0.0;
    J[30] = out_R[0];
    J[31] = out_R[3];
    J[32] = out_R[6];
    J[33] = 0.0;
    J[34] = 0.0;
    J[35] = 0.0;
    J[36] = 0.0;
    J[37] = 0.0;
    J[38] = 0.0;
    J[39] = out_R[1];
    J[40] = out_R[4];
    J[41] = out_R[7];
    J[42] = 0.0;
    J[43] = 0.0;
    J[44] = 0.0;
    J[45] = 0.0;
    J[46] = 0.0;
    J[47] = 0.0;
    J[48] = out_R[2];
    J[49] = out_R[5];
    J[50] = out_R[8];
    J[51] = 0.0;
    J[52] = 0.0;
    J[53] = 0.0;
    J[54] = 0.0;
    J[55] = 0.0;
    J[56] = 0.0;
    J[57] = 0.0;
    J[58] = 0.0;
    J[59] = 0.0;
    J[60] = out_R[0];
    J[61] = out_R[3];
    J[62] = out_R[6];
    J[63] = 0.0;
    J[64] = 0.0;
    J[65] = 0.0;
    J[66] = 0.0;
    J[67] = 0.0;
    J[68] = 0.0;
    J[69] = out_R[1];
    J[70] = out_R[4];
    J[71] = out_R[7];
    J[72] = 0.0;
    J[73] = 0.0;
    J[74] = 0.0;
    J[75] = 0.0;
    J[76] = 0.0;
    J[77] = 0.0;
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
void att_dcm_integrate_jacobian_omega_f64(const double R[9], const double omega[3], double dt, double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_J[27];
    att_rotvec_to_dcm_jacobian_f64(in_phi, out_J);
    const double D_D0_0 = out_J[0]*dt;
    const double D_D0_1 = out_J[1]*dt;
    const double D_D0_2 = out_J[2]*dt;
    const double D_D1_0 = out_J[3]*dt;
    const double D_D1_1 = out_J[4]*dt;
    const double D_D1_2 = out_J[5]*dt;
    const double D_D2_0 = out_J[6]*dt;
    const double D_D2_1 = out_J[7]*dt;
    const double D_D2_2 = out_J[8]*dt;
    const double D_D3_0 = out_J[9]*dt;
    const double D_D3_1 = out_J[10]*dt;
    const double D_D3_2 = out_J[11]*dt;
    const double D_D4_0 = out_J[12]*dt;
    const double D_D4_1 = out_J[13]*dt;
    const double D_D4_2 = out_J[14]*dt;
    const double D_D5_0 = out_J[15]*dt;
    const double D_D5_1 = out_J[16]*dt;
    const double D_D5_2 = out_J[17]*dt;
    const double D_D6_0 = out_J[18]*dt;
    const double D_D6_1 = out_J[19]*dt;
    const double D_D6_2 = out_J[20]*dt;
    const double D_D7_0 = out_J[21]*dt;
    const double D_D7_1 = out_J[22]*dt;
    const double D_D7_2 = out_J[23]*dt;
    const double D_D8_0 = out_J[24]*dt;
    const double D_D8_1 = out_J[25]*dt;
    const double D_D8_2 = out_J[26]*dt;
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
void att_dcm_integrate_jacobian_dt_f64(const double R[9], const double omega[3], double dt, double J[9])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double phi0 = dt*omega0;
    const double phi1 = dt*omega1;
    const double phi2 = dt*omega2;
    const double in_phi[3] = {phi0, phi1, phi2};
    double out_J[27];
    att_rotvec_to_dcm_jacobian_f64(in_phi, out_J);
    const double D_D0_0 = out_J[0]*omega0 + out_J[1]*omega1 + out_J[2]*omega2;
    const double D_D1_0 = out_J[3]*omega0 + out_J[4]*omega1 + out_J[5]*omega2;
    const double D_D2_0 = out_J[6]*omega0 + out_J[7]*omega1 + out_J[8]*omega2;
    const double D_D3_0 = out_J[9]*omega0 + out_J[10]*omega1 + out_J[11]*omega2;
    const double D_D4_0 = out_J[12]*omega0 + out_J[13]*omega1 + out_J[14]*omega2;
    const double D_D5_0 = out_J[15]*omega0 + out_J[16]*omega1 + out_J[17]*omega2;
    const double D_D6_0 = out_J[18]*omega0 + out_J[19]*omega1 + out_J[20]*omega2;
    const double D_D7_0 = out_J[21]*omega0 + out_J[22]*omega1 + out_J[23]*omega2;
    const double D_D8_0 = out_J[24]*omega0 + out_J[25]*omega1 + out_J[26]*omega2;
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
void att_euler_xyz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 + D_s3_2*rates1;
        D_w1_0 = 0.0;
        D_w1_1 = -s3*zt3;
        D_w1_2 = D_c3_2*rates1 - D_s3_2*zt4;
        D_w2_0 = 0.0;
        D_w2_1 = D_s2_1*rates0;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_xyz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c2*c3;
        D_w0_1 = s3;
        D_w0_2 = 0.0;
        D_w1_0 = -c2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0;
        D_w2_0 = s2;
        D_w2_1 = 0.0;
        D_w2_2 = 1.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_xyz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt9 = omega1*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt10 = zt4*zt9;
        const double zt5 = c3*omega0;
        const double zt6 = zt4*zt5;
        const double zt7 = 1.0/dj;
        const double zt11 = D_s3_2*omega1*zt7;
        const double zt8 = D_c3_2*omega0*zt7;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega1 + D_s3_2*omega0;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_xyz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = -zt2;
        D_r1_2 = 0.0;
        D_r2_0 = s3;
        D_r2_1 = c3;
        D_r2_2 = 0.0;
        D_r3_0 = -s2*zt1;
        D_r3_1 = s2*zt2;
        D_r3_2 = 1.0;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_xzy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w1_0 = 0.0;
        D_w1_1 = -D_s2_1*rates0;
        D_w1_2 = 0.0;
        D_w2_0 = 0.0;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_xzy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c2*c3;
        D_w0_1 = -s3;
        D_w0_2 = 0.0;
        D_w1_0 = -s2;
        D_w1_1 = 0.0;
        D_w1_2 = 1.0;
        D_w2_0 = c2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_xzy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega0;
        const double zt6 = zt4*zt5;
        const double zt7 = omega2*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega0*zt9;
        const double zt11 = D_s3_2*omega2*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega2 - D_s3_2*omega0;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_xzy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0;
        D_r1_2 = zt2;
        D_r2_0 = -s3;
        D_r2_1 = 0.0;
        D_r2_2 = c3;
        D_r3_0 = s2*zt1;
        D_r3_1 = 1.0;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_yxz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w2_0 = 0.0;
        D_w2_1 = -D_s2_1*rates0;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_yxz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0;
        D_w1_0 = c2*c3;
        D_w1_1 = -s3;
        D_w1_2 = 0.0;
        D_w2_0 = -s2;
        D_w2_1 = 0.0;
        D_w2_2 = 1.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_yxz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega1;
        const double zt6 = zt4*zt5;
        const double zt7 = omega0*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega1*zt9;
        const double zt11 = D_s3_2*omega0*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega0 - D_s3_2*omega1;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_yxz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0;
        D_r2_0 = c3;
        D_r2_1 = -s3;
        D_r2_2 = 0.0;
        D_r3_0 = s2*zt1;
        D_r3_1 = s2*zt2;
        D_r3_2 = 1.0;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_yzx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = D_s2_1*rates0;
        D_w0_2 = 0.0;
        D_w1_0 = 0.0;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 + D_s3_2*rates1;
        D_w2_0 = 0.0;
        D_w2_1 = -s3*zt3;
        D_w2_2 = D_c3_2*rates1 - D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_yzx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = s2;
        D_w0_1 = 0.0;
        D_w0_2 = 1.0;
        D_w1_0 = c2*c3;
        D_w1_1 = s3;
        D_w1_2 = 0.0;
        D_w2_0 = -c2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_yzx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt9 = omega2*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt10 = zt4*zt9;
        const double zt5 = c3*omega1;
        const double zt6 = zt4*zt5;
        const double zt7 = 1.0/dj;
        const double zt11 = D_s3_2*omega2*zt7;
        const double zt8 = D_c3_2*omega1*zt7;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega2 + D_s3_2*omega1;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_yzx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = 0.0;
        D_r1_1 = zt1;
        D_r1_2 = -zt2;
        D_r2_0 = 0.0;
        D_r2_1 = s3;
        D_r2_2 = c3;
        D_r3_0 = 1.0;
        D_r3_1 = -s2*zt1;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_zxy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = -s3*zt3;
        D_w0_2 = D_c3_2*rates1 - D_s3_2*zt4;
        D_w1_0 = 0.0;
        D_w1_1 = D_s2_1*rates0;
        D_w1_2 = 0.0;
        D_w2_0 = 0.0;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 + D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_zxy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = -c2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0;
        D_w1_0 = s2;
        D_w1_1 = 0.0;
        D_w1_2 = 1.0;
        D_w2_0 = c2*c3;
        D_w2_1 = s3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_zxy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt9 = omega0*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt10 = zt4*zt9;
        const double zt5 = c3*omega2;
        const double zt6 = zt4*zt5;
        const double zt7 = 1.0/dj;
        const double zt11 = D_s3_2*omega0*zt7;
        const double zt8 = D_c3_2*omega2*zt7;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(zt10 - zt6);
        D_r1_2 = zt8 - zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega0 + D_s3_2*omega2;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(s2*zt6 - s2*zt10) + D_s2_1*(zt7*zt9 - zt5*zt7);
        D_r3_2 = s2*zt11 - s2*zt8;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_zxy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = -zt1;
        D_r1_1 = 0.0;
        D_r1_2 = zt2;
        D_r2_0 = c3;
        D_r2_1 = 0.0;
        D_r2_2 = s3;
        D_r3_0 = s2*zt1;
        D_r3_1 = 1.0;
        D_r3_2 = -s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_zyx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -att__sin_f64(angles1);
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_c2_1*rates0;
        const double zt4 = c2*rates0;
        D_w0_0 = 0.0;
        D_w0_1 = -D_s2_1*rates0;
        D_w0_2 = 0.0;
        D_w1_0 = 0.0;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 - D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_zyx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = -s2;
        D_w0_1 = 0.0;
        D_w0_2 = 1.0;
        D_w1_0 = c2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0;
        D_w2_0 = c2*c3;
        D_w2_1 = -s3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_zyx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega2;
        const double zt6 = zt4*zt5;
        const double zt7 = omega1*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega2*zt9;
        const double zt11 = D_s3_2*omega1*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_c2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega1 - D_s3_2*omega2;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-s2*zt6 - s2*zt8) + D_s2_1*(zt5*zt9 + zt7*zt9);
        D_r3_2 = s2*zt10 + s2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_zyx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = c2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = 0.0;
        D_r1_1 = zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0;
        D_r2_1 = c3;
        D_r2_2 = -s3;
        D_r3_0 = 1.0;
        D_r3_1 = s2*zt1;
        D_r3_2 = s2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_xyx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = D_c2_1*rates0;
        D_w0_2 = 0.0;
        D_w1_0 = 0.0;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0;
        D_w2_1 = c3*zt3;
        D_w2_2 = D_c3_2*zt4 - D_s3_2*rates1;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_xyx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c2;
        D_w0_1 = 0.0;
        D_w0_2 = 1.0;
        D_w1_0 = s2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0;
        D_w2_0 = c3*s2;
        D_w2_1 = -s3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_xyx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega2;
        const double zt6 = zt4*zt5;
        const double zt7 = omega1*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega2*zt9;
        const double zt11 = D_s3_2*omega1*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega1 - D_s3_2*omega2;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_xyx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = 0.0;
        D_r1_1 = zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0;
        D_r2_1 = c3;
        D_r2_2 = -s3;
        D_r3_0 = 1.0;
        D_r3_1 = -c2*zt1;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_xzx_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = D_c2_1*rates0;
        D_w0_2 = 0.0;
        D_w1_0 = 0.0;
        D_w1_1 = -c3*zt3;
        D_w1_2 = D_s3_2*rates1 - D_c3_2*zt4;
        D_w2_0 = 0.0;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_xzx_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c2;
        D_w0_1 = 0.0;
        D_w0_2 = 1.0;
        D_w1_0 = -c3*s2;
        D_w1_1 = s3;
        D_w1_2 = 0.0;
        D_w2_0 = s2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_xzx_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt10 = omega2*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega1;
        const double zt6 = zt4*zt5;
        const double zt7 = zt10;
        const double zt8 = 1.0/dj;
        const double zt11 = D_s3_2*omega2*zt8;
        const double zt9 = D_c3_2*omega1*zt8;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega2 + D_s3_2*omega1;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_xzx_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = 0.0;
        D_r1_1 = -zt1;
        D_r1_2 = zt2;
        D_r2_0 = 0.0;
        D_r2_1 = s3;
        D_r2_2 = c3;
        D_r3_0 = 1.0;
        D_r3_1 = c2*zt1;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_yxy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0;
        D_w1_1 = D_c2_1*rates0;
        D_w1_2 = 0.0;
        D_w2_0 = 0.0;
        D_w2_1 = -c3*zt3;
        D_w2_2 = D_s3_2*rates1 - D_c3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_yxy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = s2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0;
        D_w1_0 = c2;
        D_w1_1 = 0.0;
        D_w1_2 = 1.0;
        D_w2_0 = -c3*s2;
        D_w2_1 = s3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_yxy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt10 = omega0*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega2;
        const double zt6 = zt4*zt5;
        const double zt7 = zt10;
        const double zt8 = 1.0/dj;
        const double zt11 = D_s3_2*omega0*zt8;
        const double zt9 = D_c3_2*omega2*zt8;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega0 + D_s3_2*omega2;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_yxy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0;
        D_r1_2 = -zt2;
        D_r2_0 = c3;
        D_r2_1 = 0.0;
        D_r2_2 = s3;
        D_r3_0 = -c2*zt1;
        D_r3_1 = 1.0;
        D_r3_2 = c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_yzy_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = c3*zt3;
        D_w0_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w1_0 = 0.0;
        D_w1_1 = D_c2_1*rates0;
        D_w1_2 = 0.0;
        D_w2_0 = 0.0;
        D_w2_1 = s3*zt3;
        D_w2_2 = D_c3_2*rates1 + D_s3_2*zt4;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_yzy_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = c3*s2;
        D_w0_1 = -s3;
        D_w0_2 = 0.0;
        D_w1_0 = c2;
        D_w1_1 = 0.0;
        D_w1_2 = 1.0;
        D_w2_0 = s2*s3;
        D_w2_1 = c3;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_yzy_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega2 = omega[2];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega0;
        const double zt6 = zt4*zt5;
        const double zt7 = omega2*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega0*zt9;
        const double zt11 = D_s3_2*omega2*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega2 - D_s3_2*omega0;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_yzy_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = 0.0;
        D_r1_2 = zt2;
        D_r2_0 = -s3;
        D_r2_1 = 0.0;
        D_r2_2 = c3;
        D_r3_0 = -c2*zt1;
        D_r3_1 = 1.0;
        D_r3_2 = -c2*zt2;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_zxz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = s3*zt3;
        D_w0_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w1_0 = 0.0;
        D_w1_1 = c3*zt3;
        D_w1_2 = D_c3_2*zt4 - D_s3_2*rates1;
        D_w2_0 = 0.0;
        D_w2_1 = D_c2_1*rates0;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_zxz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = s2*s3;
        D_w0_1 = c3;
        D_w0_2 = 0.0;
        D_w1_0 = c3*s2;
        D_w1_1 = -s3;
        D_w1_2 = 0.0;
        D_w2_0 = c2;
        D_w2_1 = 0.0;
        D_w2_2 = 1.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_zxz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega1;
        const double zt6 = zt4*zt5;
        const double zt7 = omega0*s3;
        const double zt8 = zt4*zt7;
        const double zt9 = 1.0/dj;
        const double zt10 = D_c3_2*omega1*zt9;
        const double zt11 = D_s3_2*omega0*zt9;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(-zt6 - zt8);
        D_r1_2 = zt10 + zt11;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega0 - D_s3_2*omega1;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(-zt5*zt9 - zt7*zt9) + D_s2_1*(c2*zt6 + c2*zt8);
        D_r3_2 = -c2*zt10 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_zxz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = s3*zt0;
        const double zt2 = c3*zt0;
        D_r1_0 = zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0;
        D_r2_0 = c3;
        D_r2_1 = -s3;
        D_r2_2 = 0.0;
        D_r3_0 = -c2*zt1;
        D_r3_1 = -c2*zt2;
        D_r3_2 = 1.0;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_euler_zyz_rates_to_omega_jacobian_angles_f64(const double angles[3], const double rates[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double rates0 = rates[0];
    const double rates1 = rates[1];
    const double zt0 = att__sin_f64(angles1);
    const double zt1 = att__cos_f64(angles2);
    const double zt2 = att__sin_f64(angles2);
    const double s2 = zt0;
    const double c3 = zt1;
    const double s3 = zt2;
    const double D_c2_1 = -zt0;
    const double D_s2_1 = att__cos_f64(angles1);
    const double D_c3_2 = -zt2;
    const double D_s3_2 = zt1;
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        const double zt3 = D_s2_1*rates0;
        const double zt4 = rates0*s2;
        D_w0_0 = 0.0;
        D_w0_1 = -c3*zt3;
        D_w0_2 = D_s3_2*rates1 - D_c3_2*zt4;
        D_w1_0 = 0.0;
        D_w1_1 = s3*zt3;
        D_w1_2 = D_c3_2*rates1 + D_s3_2*zt4;
        D_w2_0 = 0.0;
        D_w2_1 = D_c2_1*rates0;
        D_w2_2 = 0.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_euler_zyz_rates_to_omega_jacobian_rates_f64(const double angles[3], const double rates[3], double J[9])
{
    (void)rates;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    double D_w0_0;
    double D_w0_1;
    double D_w0_2;
    double D_w1_0;
    double D_w1_1;
    double D_w1_2;
    double D_w2_0;
    double D_w2_1;
    double D_w2_2;
    if (fabs(angles0) <= ATT_FINITE_F64) {  /* first angle finite */
        D_w0_0 = -c3*s2;
        D_w0_1 = s3;
        D_w0_2 = 0.0;
        D_w1_0 = s2*s3;
        D_w1_1 = c3;
        D_w1_2 = 0.0;
        D_w2_0 = c2;
        D_w2_1 = 0.0;
        D_w2_2 = 1.0;
    } else {  /* non-finite first angle: NaN */
        D_w0_0 = (double)NAN;
        D_w0_1 = (double)NAN;
        D_w0_2 = (double)NAN;
        D_w1_0 = (double)NAN;
        D_w1_1 = (double)NAN;
        D_w1_2 = (double)NAN;
        D_w2_0 = (double)NAN;
        D_w2_1 = (double)NAN;
        D_w2_2 = (double)NAN;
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
void att_omega_to_euler_zyz_rates_jacobian_angles_f64(const double angles[3], const double omega[3], double J[9])
{
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double zt0 = att__cos_f64(angles1);
    const double zt1 = att__sin_f64(angles1);
    const double zt2 = att__cos_f64(angles2);
    const double zt3 = att__sin_f64(angles2);
    const double c2 = zt0;
    const double s2 = zt1;
    const double c3 = zt2;
    const double s3 = zt3;
    const double D_c2_1 = -zt1;
    const double D_s2_1 = zt0;
    const double D_c3_2 = -zt3;
    const double D_s3_2 = zt2;
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt10 = omega1*s3;
        const double zt4 = 1.0/(dj*dj);
        const double zt5 = c3*omega0;
        const double zt6 = zt4*zt5;
        const double zt7 = zt10;
        const double zt8 = 1.0/dj;
        const double zt11 = D_s3_2*omega1*zt8;
        const double zt9 = D_c3_2*omega0*zt8;
        D_r1_0 = 0.0;
        D_r1_1 = D_s2_1*(zt6 - zt4*zt7);
        D_r1_2 = zt11 - zt9;
        D_r2_0 = 0.0;
        D_r2_1 = 0.0;
        D_r2_2 = D_c3_2*omega1 + D_s3_2*omega0;
        D_r3_0 = 0.0;
        D_r3_1 = D_c2_1*(zt5*zt8 - zt7*zt8) + D_s2_1*(c2*zt10*zt4 - c2*zt6);
        D_r3_2 = c2*zt9 - c2*zt11;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_omega_to_euler_zyz_rates_jacobian_omega_f64(const double angles[3], const double omega[3], double J[9])
{
    (void)omega;
    const double angles0 = angles[0];
    const double angles1 = angles[1];
    const double angles2 = angles[2];
    const double c2 = att__cos_f64(angles1);
    const double s2 = att__sin_f64(angles1);
    const double c3 = att__cos_f64(angles2);
    const double s3 = att__sin_f64(angles2);
    const double dj = s2;
    double D_r1_0;
    double D_r1_1;
    double D_r1_2;
    double D_r2_0;
    double D_r2_1;
    double D_r2_2;
    double D_r3_0;
    double D_r3_1;
    double D_r3_2;
    if ((fabs(angles0) <= ATT_FINITE_F64) && (fabs(dj) > ATT_RATE_LOCK_F64)) {  /* regular */
        const double zt0 = 1.0/dj;
        const double zt1 = c3*zt0;
        const double zt2 = s3*zt0;
        D_r1_0 = -zt1;
        D_r1_1 = zt2;
        D_r1_2 = 0.0;
        D_r2_0 = s3;
        D_r2_1 = c3;
        D_r2_2 = 0.0;
        D_r3_0 = c2*zt1;
        D_r3_1 = -c2*zt2;
        D_r3_2 = 1.0;
    } else {  /* gimbal lock (or non-finite input): NaN */
        D_r1_0 = (double)NAN;
        D_r1_1 = (double)NAN;
        D_r1_2 = (double)NAN;
        D_r2_0 = (double)NAN;
        D_r2_1 = (double)NAN;
        D_r2_2 = (double)NAN;
        D_r3_0 = (double)NAN;
        D_r3_1 = (double)NAN;
        D_r3_2 = (double)NAN;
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
void att_rpy_rates_to_omega_jacobian_rpy_f64(const double rpy[3], const double rpy_rates[3], double J[9])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double rpy_rates0 = rpy_rates[0];
    const double rpy_rates1 = rpy_rates[1];
    const double rpy_rates2 = rpy_rates[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    const double in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    double out_J[9];
    att_euler_zyx_rates_to_omega_jacobian_angles_f64(in_angles, in_rates, out_J);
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
void att_rpy_rates_to_omega_jacobian_rpy_rates_f64(const double rpy[3], const double rpy_rates[3], double J[9])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double rpy_rates0 = rpy_rates[0];
    const double rpy_rates1 = rpy_rates[1];
    const double rpy_rates2 = rpy_rates[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    const double in_rates[3] = {rpy_rates2, rpy_rates1, rpy_rates0};
    double out_J[9];
    att_euler_zyx_rates_to_omega_jacobian_rates_f64(in_angles, in_rates, out_J);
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
void att_omega_to_rpy_rates_jacobian_rpy_f64(const double rpy[3], const double omega[3], double J[9])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_J[9];
    att_omega_to_euler_zyx_rates_jacobian_angles_f64(in_angles, omega, out_J);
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
void att_omega_to_rpy_rates_jacobian_omega_f64(const double rpy[3], const double omega[3], double J[9])
{
    const double rpy0 = rpy[0];
    const double rpy1 = rpy[1];
    const double rpy2 = rpy[2];
    const double in_angles[3] = {rpy2, rpy1, rpy0};
    double out_J[9];
    att_omega_to_euler_zyx_rates_jacobian_omega_f64(in_angles, omega, out_J);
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
void att_att_rates_to_omega_jacobian_att_f64(const double att[3], const double att_rates[3], double J[9])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double att_rates0 = att_rates[0];
    const double att_rates1 = att_rates[1];
    const double att_rates2 = att_rates[2];
    const double in_angles[3] = {att2, att0, att1};
    const double in_rates[3] = {att_rates2, att_rates0, att_rates1};
    double out_J[9];
    att_euler_zxy_rates_to_omega_jacobian_angles_f64(in_angles, in_rates, out_J);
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
void att_att_rates_to_omega_jacobian_att_rates_f64(const double att[3], const double att_rates[3], double J[9])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double att_rates0 = att_rates[0];
    const double att_rates1 = att_rates[1];
    const double att_rates2 = att_rates[2];
    const double in_angles[3] = {att2, att0, att1};
    const double in_rates[3] = {att_rates2, att_rates0, att_rates1};
    double out_J[9];
    att_euler_zxy_rates_to_omega_jacobian_rates_f64(in_angles, in_rates, out_J);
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
void att_omega_to_att_rates_jacobian_att_f64(const double att[3], const double omega[3], double J[9])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double in_angles[3] = {att2, att0, att1};
    double out_J[9];
    att_omega_to_euler_zxy_rates_jacobian_angles_f64(in_angles, omega, out_J);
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
void att_omega_to_att_rates_jacobian_omega_f64(const double att[3], const double omega[3], double J[9])
{
    const double att0 = att[0];
    const double att1 = att[1];
    const double att2 = att[2];
    const double in_angles[3] = {att2, att0, att1};
    double out_J[9];
    att_omega_to_euler_zxy_rates_jacobian_omega_f64(in_angles, omega, out_J);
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
void att_rotvec_derivative_jacobian_phi_f64(const double phi[3], const double omega[3], double J[9])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double omega0 = omega[0];
    const double omega1 = omega[1];
    const double omega2 = omega[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double cx = omega2*phi1 - omega1*phi2;
    const double cy = omega0*phi2 - omega2*phi0;
    const double cz = omega1*phi0 - omega0*phi1;
    const double D_t2_0 = 2.0*phi0;
    const double D_t2_1 = 2.0*phi1;
    const double D_t2_2 = 2.0*phi2;
    const double D_cx_2 = -omega1;
    const double D_cy_0 = -omega2;
    const double D_cz_1 = -omega0;
    double dc;
    if (t2 < ATT_BORTZ_SMALL_F64) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.953517427037546e-23*t2 + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else {  /* closed form */
        const double zt0 = 0.5*sqrt(t2);
        dc = (1.0 - zt0/tan(zt0))/t2;
    }
    double D_dc_0;
    double D_dc_1;
    double D_dc_2;
    if (t2 < ATT_BORTZ_SMALL_F64) {  /* Taylor */
        const double zt1 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.266191399131027e-28*t2 + 2.328275960983784e-26) + 8.617186003308303e-25) + 3.1751334332727565e-23) + 1.163957265514881e-21) + 4.241648447555361e-20) + 1.5349911154393775e-18) + 5.5090028283602297e-17) + 1.9573818287022555e-15) + 6.868849645022276e-14) + 2.372776207425808e-12) + 8.029521918410807e-11) + 2.6420950693437467e-09) + 8.35070279514724e-08) + 2.48015873015873e-06) + 6.613756613756614e-05) + 0.001388888888888889;
        D_dc_0 = D_t2_0*zt1;
        D_dc_1 = D_t2_1*zt1;
        D_dc_2 = D_t2_2*zt1;
    } else {  /* closed form */
        const double zt2 = sqrt(t2);
        const double zt3 = 0.5*zt2;
        const double zt4 = tan(zt3);
        const double zt5 = 1.0/zt4;
        const double zt6 = zt4*zt4;
        const double zt7 = (0.125*(zt6 + 1.0)/zt6 - 0.25*zt5/zt2)/t2 - (1.0 - zt3*zt5)/(t2*t2);
        D_dc_0 = D_t2_0*zt7;
        D_dc_1 = D_t2_1*zt7;
        D_dc_2 = D_t2_2*zt7;
    }
    const double zt8 = dc*phi1;
    const double zt9 = dc*phi2;
    const double zt10 = cz*phi1 - cy*phi2;
    const double zt11 = cz*dc;
    const double zt12 = cy*dc;
    const double zt13 = dc*phi0;
    const double zt14 = cx*phi2 - cz*phi0;
    const double zt15 = cx*dc;
    const double zt16 = cy*phi0 - cx*phi1;
    J[0] = D_dc_0*zt10 + omega1*zt8 - D_cy_0*zt9;
    J[1] = D_cz_1*zt8 + D_dc_1*zt10 + 0.5*omega2 + zt11;
    J[2] = 0.5*D_cx_2 + D_dc_2*zt10 - omega0*zt9 - zt12;
    J[3] = 0.5*D_cy_0 + D_dc_0*zt14 - omega1*zt13 - zt11;
    J[4] = D_dc_1*zt14 + omega2*zt9 - D_cz_1*zt13;
    J[5] = D_cx_2*zt9 + D_dc_2*zt14 + 0.5*omega0 + zt15;
    J[6] = D_cy_0*zt13 + D_dc_0*zt16 + 0.5*omega1 + zt12;
    J[7] = 0.5*D_cz_1 + D_dc_1*zt16 - omega2*zt8 - zt15;
    J[8] = D_dc_2*zt16 + omega0*zt13 - D_cx_2*zt8;
}

/*
 * Jacobian of rotvec_derivative with respect to omega: J[i, j] = d out_i / d omega_j, rows =
 * phi_dot (3) flattened row-major, columns = omega flattened row-major; d/domega in R^3. Derived
 * from rotvec_derivative's steps (same branches; Taylor arms with their own derived series).
 * Operations: 40 mul, 27 add, 3 neg, 2 div, 1 sqrt, 1 trans, 1 cmp, 1 branch (worst-case path,
 * called functions included).
 */
void att_rotvec_derivative_jacobian_omega_f64(const double phi[3], const double omega[3], double J[9])
{
    (void)omega;
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double D_cx_1 = -phi2;
    const double D_cy_2 = -phi0;
    const double D_cz_0 = -phi1;
    double dc;
    if (t2 < ATT_BORTZ_SMALL_F64) {  /* Taylor */
        dc = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.953517427037546e-23*t2 + 3.534707039629467e-21) + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else {  /* closed form */
        const double zt0 = 0.5*sqrt(t2);
        dc = (1.0 - zt0/tan(zt0))/t2;
    }
    const double zt1 = dc*phi1;
    const double zt2 = dc*phi2;
    const double zt3 = dc*phi0;
    J[0] = D_cz_0*zt1 + 1.0 - dc*phi2*phi2;
    J[1] = 0.5*D_cx_1 + phi0*zt1;
    J[2] = 0.5*phi1 - D_cy_2*zt2;
    J[3] = 0.5*phi2 - D_cz_0*zt3;
    J[4] = D_cx_1*zt2 + 1.0 - dc*phi0*phi0;
    J[5] = 0.5*D_cy_2 + phi2*zt1;
    J[6] = 0.5*D_cz_0 + phi0*zt2;
    J[7] = 0.5*phi0 - D_cx_1*zt1;
    J[8] = D_cy_2*zt3 + 1.0 - dc*phi1*phi1;
}

/*
 * Jacobian of coning_rotvec_n1 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^3. Derived
 * from coning_rotvec_n1's steps (same branches; Taylor arms with their own derived series).
 * Operations: none (worst-case path, called functions included).
 */
void att_coning_rotvec_n1_jacobian_f64(const double dtheta[3], double J[9])
{
    (void)dtheta;
    J[0] = 1.0;
    J[1] = 0.0;
    J[2] = 0.0;
    J[3] = 0.0;
    J[4] = 1.0;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = 0.0;
    J[8] = 1.0;
}

/*
 * Jacobian of coning_rotvec_n2 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^6. Derived
 * from coning_rotvec_n2's steps (same branches; Taylor arms with their own derived series).
 * Operations: 6 mul, 6 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n2_jacobian_f64(const double dtheta[6], double J[18])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double cx = 0.6666666666666666*dtheta00;
    const double cy = 0.6666666666666666*dtheta01;
    const double cz = 0.6666666666666666*dtheta02;
    const double zt0 = 0.6666666666666666*dtheta12;
    const double zt1 = 0.6666666666666666*dtheta11;
    const double zt2 = 0.6666666666666666*dtheta10;
    J[0] = 1.0;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0;
    J[4] = -cz;
    J[5] = cy;
    J[6] = -zt0;
    J[7] = 1.0;
    J[8] = zt2;
    J[9] = cz;
    J[10] = 1.0;
    J[11] = -cx;
    J[12] = zt1;
    J[13] = -zt2;
    J[14] = 1.0;
    J[15] = -cy;
    J[16] = cx;
    J[17] = 1.0;
}

/*
 * Jacobian of coning_rotvec_n3 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^9. Derived
 * from coning_rotvec_n3's steps (same branches; Taylor arms with their own derived series).
 * Operations: 12 mul, 3 add, 9 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n3_jacobian_f64(const double dtheta[9], double J[27])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double cx = 0.45*dtheta00 + 1.35*dtheta10;
    const double cy = 0.45*dtheta01 + 1.35*dtheta11;
    const double cz = 0.45*dtheta02 + 1.35*dtheta12;
    const double zt0 = 0.45*dtheta22;
    const double zt1 = 0.45*dtheta21;
    const double zt2 = 1.35*dtheta22;
    const double zt3 = 1.35*dtheta21;
    const double zt4 = 0.45*dtheta20;
    const double zt5 = 1.35*dtheta20;
    J[0] = 1.0;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0;
    J[7] = -cz;
    J[8] = cy;
    J[9] = -zt0;
    J[10] = 1.0;
    J[11] = zt4;
    J[12] = -zt2;
    J[13] = 1.0;
    J[14] = zt5;
    J[15] = cz;
    J[16] = 1.0;
    J[17] = -cx;
    J[18] = zt1;
    J[19] = -zt4;
    J[20] = 1.0;
    J[21] = zt3;
    J[22] = -zt5;
    J[23] = 1.0;
    J[24] = -cy;
    J[25] = cx;
    J[26] = 1.0;
}

/*
 * Jacobian of coning_rotvec_n4 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^12. Derived
 * from coning_rotvec_n4's steps (same branches; Taylor arms with their own derived series).
 * Operations: 18 mul, 6 add, 12 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n4_jacobian_f64(const double dtheta[12], double J[36])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double cx = 0.5142857142857142*dtheta00 + 0.8761904761904762*dtheta10 + 2.038095238095238*dtheta20;
    const double cy = 0.5142857142857142*dtheta01 + 0.8761904761904762*dtheta11 + 2.038095238095238*dtheta21;
    const double cz = 0.5142857142857142*dtheta02 + 0.8761904761904762*dtheta12 + 2.038095238095238*dtheta22;
    const double zt0 = 0.5142857142857142*dtheta32;
    const double zt1 = 0.5142857142857142*dtheta31;
    const double zt2 = 0.8761904761904762*dtheta32;
    const double zt3 = 0.8761904761904762*dtheta31;
    const double zt4 = 2.038095238095238*dtheta32;
    const double zt5 = 2.038095238095238*dtheta31;
    const double zt6 = 0.5142857142857142*dtheta30;
    const double zt7 = 0.8761904761904762*dtheta30;
    const double zt8 = 2.038095238095238*dtheta30;
    J[0] = 1.0;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0;
    J[10] = -cz;
    J[11] = cy;
    J[12] = -zt0;
    J[13] = 1.0;
    J[14] = zt6;
    J[15] = -zt2;
    J[16] = 1.0;
    J[17] = zt7;
    J[18] = -zt4;
    J[19] = 1.0;
    J[20] = zt8;
    J[21] = cz;
    J[22] = 1.0;
    J[23] = -cx;
    J[24] = zt1;
    J[25] = -zt6;
    J[26] = 1.0;
    J[27] = zt3;
    J[28] = -zt7;
    J[29] = 1.0;
    J[30] = zt5;
    J[31] = -zt8;
    J[32] = 1.0;
    J[33] = -cy;
    J[34] = cx;
    J[35] = 1.0;
}

/*
 * Jacobian of coning_rotvec_n5 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^15. Derived
 * from coning_rotvec_n5's steps (same branches; Taylor arms with their own derived series).
 * Operations: 24 mul, 9 add, 15 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n5_jacobian_f64(const double dtheta[15], double J[45])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double dtheta40 = dtheta[12];
    const double dtheta41 = dtheta[13];
    const double dtheta42 = dtheta[14];
    const double cx = 0.49603174603174605*dtheta00 + 1.0416666666666667*dtheta10 + 1.2896825396825398*dtheta20 + 2.7281746031746033*dtheta30;
    const double cy = 0.49603174603174605*dtheta01 + 1.0416666666666667*dtheta11 + 1.2896825396825398*dtheta21 + 2.7281746031746033*dtheta31;
    const double cz = 0.49603174603174605*dtheta02 + 1.0416666666666667*dtheta12 + 1.2896825396825398*dtheta22 + 2.7281746031746033*dtheta32;
    const double zt0 = 0.49603174603174605*dtheta42;
    const double zt1 = 0.49603174603174605*dtheta41;
    const double zt2 = 1.0416666666666667*dtheta42;
    const double zt3 = 1.0416666666666667*dtheta41;
    const double zt4 = 1.2896825396825398*dtheta42;
    const double zt5 = 1.2896825396825398*dtheta41;
    const double zt6 = 2.7281746031746033*dtheta42;
    const double zt7 = 2.7281746031746033*dtheta41;
    const double zt8 = 0.49603174603174605*dtheta40;
    const double zt9 = 1.0416666666666667*dtheta40;
    const double zt10 = 1.2896825396825398*dtheta40;
    const double zt11 = 2.7281746031746033*dtheta40;
    J[0] = 1.0;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0;
    J[10] = zt6;
    J[11] = -zt7;
    J[12] = 1.0;
    J[13] = -cz;
    J[14] = cy;
    J[15] = -zt0;
    J[16] = 1.0;
    J[17] = zt8;
    J[18] = -zt2;
    J[19] = 1.0;
    J[20] = zt9;
    J[21] = -zt4;
    J[22] = 1.0;
    J[23] = zt10;
    J[24] = -zt6;
    J[25] = 1.0;
    J[26] = zt11;
    J[27] = cz;
    J[28] = 1.0;
    J[29] = -cx;
    J[30] = zt1;
    J[31] = -zt8;
    J[32] = 1.0;
    J[33] = zt3;
    J[34] = -zt9;
    J[35] = 1.0;
    J[36] = zt5;
    J[37] = -zt10;
    J[38] = 1.0;
    J[39] = zt7;
    J[40] = -zt11;
    J[41] = 1.0;
    J[42] = -cy;
    J[43] = cx;
    J[44] = 1.0;
}

/*
 * Jacobian of coning_rotvec_n6 with respect to dtheta: J[i, j] = d out_i / d dtheta_j, rows =
 * phi (3) flattened row-major, columns = dtheta flattened row-major; d/ddtheta in R^18. Derived
 * from coning_rotvec_n6's steps (same branches; Taylor arms with their own derived series).
 * Operations: 30 mul, 12 add, 18 neg (worst-case path, called functions included).
 */
void att_coning_rotvec_n6_jacobian_f64(const double dtheta[18], double J[54])
{
    const double dtheta00 = dtheta[0];
    const double dtheta01 = dtheta[1];
    const double dtheta02 = dtheta[2];
    const double dtheta10 = dtheta[3];
    const double dtheta11 = dtheta[4];
    const double dtheta12 = dtheta[5];
    const double dtheta20 = dtheta[6];
    const double dtheta21 = dtheta[7];
    const double dtheta22 = dtheta[8];
    const double dtheta30 = dtheta[9];
    const double dtheta31 = dtheta[10];
    const double dtheta32 = dtheta[11];
    const double dtheta40 = dtheta[12];
    const double dtheta41 = dtheta[13];
    const double dtheta42 = dtheta[14];
    const double dtheta50 = dtheta[15];
    const double dtheta51 = dtheta[16];
    const double dtheta52 = dtheta[17];
    const double cx = 0.5010822510822511*dtheta00 + 0.9865800865800866*dtheta10 + 1.5792207792207793*dtheta20 + 1.6956709956709957*dtheta30 + 3.4192640692640692*dtheta40;
    const double cy = 0.5010822510822511*dtheta01 + 0.9865800865800866*dtheta11 + 1.5792207792207793*dtheta21 + 1.6956709956709957*dtheta31 + 3.4192640692640692*dtheta41;
    const double cz = 0.5010822510822511*dtheta02 + 0.9865800865800866*dtheta12 + 1.5792207792207793*dtheta22 + 1.6956709956709957*dtheta32 + 3.4192640692640692*dtheta42;
    const double zt0 = 0.5010822510822511*dtheta52;
    const double zt1 = 0.5010822510822511*dtheta51;
    const double zt2 = 0.9865800865800866*dtheta52;
    const double zt3 = 0.9865800865800866*dtheta51;
    const double zt4 = 1.5792207792207793*dtheta52;
    const double zt5 = 1.5792207792207793*dtheta51;
    const double zt6 = 1.6956709956709957*dtheta52;
    const double zt7 = 1.6956709956709957*dtheta51;
    const double zt8 = 3.4192640692640692*dtheta52;
    const double zt9 = 3.4192640692640692*dtheta51;
    const double zt10 = 0.5010822510822511*dtheta50;
    const double zt11 = 0.9865800865800866*dtheta50;
    const double zt12 = 1.5792207792207793*dtheta50;
    const double zt13 = 1.6956709956709957*dtheta50;
    const double zt14 = 3.4192640692640692*dtheta50;
    J[0] = 1.0;
    J[1] = zt0;
    J[2] = -zt1;
    J[3] = 1.0;
    J[4] = zt2;
    J[5] = -zt3;
    J[6] = 1.0;
    J[7] = zt4;
    J[8] = -zt5;
    J[9] = 1.0;
    J[10] = zt6;
    J[11] = -zt7;
    J[12] = 1.0;
    J[13] = zt8;
    J[14] = -zt9;
    J[15] = 1.0;
    J[16] = -cz;
    J[17] = cy;
    J[18] = -zt0;
    J[19] = 1.0;
    J[20] = zt10;
    J[21] = -zt2;
    J[22] = 1.0;
    J[23] = zt11;
    J[24] = -zt4;
    J[25] = 1.0;
    J[26] = zt12;
    J[27] = -zt6;
    J[28] = 1.0;
    J[29] = zt13;
    J[30] = -zt8;
    J[31] = 1.0;
    J[32] = zt14;
    J[33] = cz;
    J[34] = 1.0;
    J[35] = -cx;
    J[36] = zt1;
    J[37] = -zt10;
    J[38] = 1.0;
    J[39] = zt3;
    J[40] = -zt11;
    J[41] = 1.0;
    J[42] = zt5;
    J[43] = -zt12;
    J[44] = 1.0;
    J[45] = zt7;
    J[46] = -zt13;
    J[47] = 1.0;
    J[48] = zt9;
    J[49] = -zt14;
    J[50] = 1.0;
    J[51] = -cy;
    J[52] = cx;
    J[53] = 1.0;
}

/*
 * Jacobian of so3_right_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jr (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_right_jacobian's steps (same branches; Taylor arms with their own derived series).
 * Operations: 96 mul, 69 add, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch (worst-case path, called
 * functions included).
 */
void att_so3_right_jacobian_jacobian_f64(const double phi[3], double J[27])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double D_t2_0 = 2.0*phi0;
    const double D_t2_1 = 2.0*phi1;
    const double D_t2_2 = 2.0*phi2;
    const double tn = sqrt(t2);
    double a;
    double b;
    if (t2 < ATT_JR_SMALL_F64) {  /* Taylor */
        a = t2*(0.001388888888888889*t2 - 0.041666666666666664) + 0.5;
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666;
    } else if (t2 < ATT_JR_SERIES_F64) {  /* closed form, Taylor */
        a = 2.0*att__sin_f64(0.5*tn)*att__sin_f64(0.5*tn)/(tn*tn);
        b = t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333) + 0.16666666666666666;
    } else {  /* closed form */
        a = 2.0*att__sin_f64(0.5*tn)*att__sin_f64(0.5*tn)/(tn*tn);
        b = (tn - att__sin_f64(tn))/(tn*tn*tn);
    }
    double D_s_0;
    double D_s_1;
    double D_s_2;
    double D_a_0;
    double D_a_1;
    double D_a_2;
    double D_b_0;
    double D_b_1;
    double D_b_2;
    if (t2 < ATT_JR_SMALL_F64) {  /* Taylor */
        const double zt0 = t2*(0.016666666666666666 - 0.0005952380952380953*t2) - 0.16666666666666666;
        const double zt1 = t2*(0.002777777777777778 - 7.440476190476191e-05*t2) - 0.041666666666666664;
        const double zt2 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.576508197299464e-17 - 1.7615646957052136e-19*t2) - 1.9680200780418645e-14) + 4.58829823909189e-12) - 8.029521918410807e-10) + 1.0020843354176688e-07) - 8.267195767195768e-06) + 0.0003968253968253968) - 0.008333333333333333;
        D_s_0 = D_t2_0*zt0;
        D_s_1 = D_t2_1*zt0;
        D_s_2 = D_t2_2*zt0;
        D_a_0 = D_t2_0*zt1;
        D_a_1 = D_t2_1*zt1;
        D_a_2 = D_t2_2*zt1;
        D_b_0 = D_t2_0*zt2;
        D_b_1 = D_t2_1*zt2;
        D_b_2 = D_t2_2*zt2;
    } else if (t2 < ATT_JR_SERIES_F64) {  /* closed form, Taylor */
        const double zt3 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(6.576508197299464e-17 - 1.7615646957052136e-19*t2) - 1.9680200780418645e-14) + 4.58829823909189e-12) - 8.029521918410807e-10) + 1.0020843354176688e-07) - 8.267195767195768e-06) + 0.0003968253968253968) - 0.008333333333333333;
        const double zt4 = -0.16666666666666666 - t2*zt3 - t2*(t2*(t2*(t2*(t2*(t2*(t2*(8.22063524662433e-18*t2 - 2.8114572543455206e-15) + 7.647163731819816e-13) - 1.6059043836821613e-10) + 2.505210838544172e-08) - 2.7557319223985893e-06) + 0.0001984126984126984) - 0.008333333333333333);
        const double zt5 = 0.5*tn;
        const double zt6 = att__sin_f64(zt5);
        const double zt7 = zt5*(2.0*zt6*att__cos_f64(zt5)/(tn*tn) - 4.0*zt6*zt6/(tn*tn*tn))/t2;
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
        const double zt8 = att__cos_f64(tn);
        const double zt9 = att__sin_f64(tn);
        const double zt10 = 1.0/(tn*tn);
        const double zt11 = 0.5*tn;
        const double zt12 = zt11/t2;
        const double zt13 = zt12*(zt8/tn - zt10*zt9);
        const double zt14 = 1.0/(tn*tn*tn);
        const double zt15 = att__sin_f64(zt11);
        const double zt16 = zt12*(2.0*zt10*zt15*att__cos_f64(zt11) - 4.0*zt14*zt15*zt15);
        const double zt17 = zt12*(zt14*(1.0 - zt8) - 3.0*(tn - zt9)/(tn*tn*tn*tn));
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
    const double zt42 = phi0*phi1;
    const double zt43 = phi0*phi2;
    const double zt44 = phi1*phi2;
    const double zt18 = b*phi0;
    const double zt19 = phi0*phi0;
    const double zt20 = D_a_0*phi2;
    const double zt21 = b*phi1;
    const double zt22 = zt42;
    const double zt23 = D_b_0*zt22 + zt21;
    const double zt24 = D_a_1*phi2;
    const double zt25 = D_b_1*zt22 + zt18;
    const double zt26 = D_a_2*phi2 + a;
    const double zt27 = D_a_0*phi1;
    const double zt28 = b*phi2;
    const double zt29 = zt43;
    const double zt30 = D_b_0*zt29 + zt28;
    const double zt31 = D_a_1*phi1 + a;
    const double zt32 = D_a_2*phi1;
    const double zt33 = D_b_2*zt29 + zt18;
    const double zt34 = phi1*phi1;
    const double zt35 = zt44;
    const double zt36 = D_a_0*phi0 + a;
    const double zt37 = D_a_1*phi0;
    const double zt38 = D_b_1*zt35 + zt28;
    const double zt39 = D_a_2*phi0;
    const double zt40 = D_b_2*zt35 + zt21;
    const double zt41 = phi2*phi2;
    J[0] = D_b_0*zt19 + D_s_0 + 2.0*zt18;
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
    J[13] = D_b_1*zt34 + D_s_1 + 2.0*zt21;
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
    J[26] = D_b_2*zt41 + D_s_2 + 2.0*zt28;
}

/*
 * Jacobian of so3_left_jacobian with respect to phi: J[i, j] = d out_i / d phi_j, rows = Jl (9)
 * flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian's steps (same branches; Taylor arms with their own derived series).
 * Operations: 96 mul, 69 add, 30 neg, 7 div, 1 sqrt, 7 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included).
 */
void att_so3_left_jacobian_jacobian_f64(const double phi[3], double J[27])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double in_phi[3] = {-phi0, -phi1, -phi2};
    double out_J[27];
    att_so3_right_jacobian_jacobian_f64(in_phi, out_J);
    const double D_j0_0 = -out_J[0];
    const double D_j0_1 = -out_J[1];
    const double D_j0_2 = -out_J[2];
    const double D_j1_0 = -out_J[3];
    const double D_j1_1 = -out_J[4];
    const double D_j1_2 = -out_J[5];
    const double D_j2_0 = -out_J[6];
    const double D_j2_1 = -out_J[7];
    const double D_j2_2 = -out_J[8];
    const double D_j3_0 = -out_J[9];
    const double D_j3_1 = -out_J[10];
    const double D_j3_2 = -out_J[11];
    const double D_j4_0 = -out_J[12];
    const double D_j4_1 = -out_J[13];
    const double D_j4_2 = -out_J[14];
    const double D_j5_0 = -out_J[15];
    const double D_j5_1 = -out_J[16];
    const double D_j5_2 = -out_J[17];
    const double D_j6_0 = -out_J[18];
    const double D_j6_1 = -out_J[19];
    const double D_j6_2 = -out_J[20];
    const double D_j7_0 = -out_J[21];
    const double D_j7_1 = -out_J[22];
    const double D_j7_2 = -out_J[23];
    const double D_j8_0 = -out_J[24];
    const double D_j8_1 = -out_J[25];
    const double D_j8_2 = -out_J[26];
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
void att_so3_right_jacobian_inv_jacobian_f64(const double phi[3], double J[27])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double t2 = phi0*phi0 + phi1*phi1 + phi2*phi2;
    const double D_t2_0 = 2.0*phi0;
    const double D_t2_1 = 2.0*phi1;
    const double D_t2_2 = 2.0*phi2;
    const double tn = sqrt(t2);
    double c;
    if (t2 < ATT_JRINV_SMALL_F64) {  /* Taylor */
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else if (t2 < ATT_JRINV_SERIES_F64) {  /* closed form, Taylor */
        c = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18) + 2.174868698558062e-16) + 8.586062056277845e-15) + 3.3896802963225827e-13) + 1.3382536530684679e-11) + 5.284190138687493e-10) + 2.08767569878681e-08) + 8.267195767195768e-07) + 3.306878306878307e-05) + 0.001388888888888889) + 0.08333333333333333;
    } else {  /* closed form */
        const double zt0 = 0.5*tn;
        c = (1.0 - zt0/tan(zt0))/(tn*tn);
    }
    double D_g_0;
    double D_g_1;
    double D_g_2;
    double D_c_0;
    double D_c_1;
    double D_c_2;
    if (t2 < ATT_JRINV_SMALL_F64) {  /* Taylor */
        const double zt1 = t2*(-0.002777777777777778 - 9.92063492063492e-05*t2) - 0.08333333333333333;
        const double zt2 = t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18;
        const double zt3 = t2*zt2 + 2.174868698558062e-16;
        const double zt4 = t2*zt3 + 8.586062056277845e-15;
        const double zt5 = t2*zt4 + 3.3896802963225827e-13;
        const double zt6 = t2*zt5 + 1.3382536530684679e-11;
        const double zt7 = t2*zt6 + 5.284190138687493e-10;
        const double zt8 = t2*zt7 + 2.08767569878681e-08;
        const double zt9 = t2*zt8 + 8.267195767195768e-07;
        const double zt10 = t2*zt9 + 3.306878306878307e-05;
        const double zt11 = t2*zt10 + t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(7.069414079258935e-21*t2 + 1.3954464685812522e-19) + zt2) + zt3) + zt4) + zt5) + zt6) + zt7) + zt8) + zt9) + zt10) + 0.001388888888888889;
        D_g_0 = D_t2_0*zt1;
        D_g_1 = D_t2_1*zt1;
        D_g_2 = D_t2_2*zt1;
        D_c_0 = D_t2_0*zt11;
        D_c_1 = D_t2_1*zt11;
        D_c_2 = D_t2_2*zt11;
    } else if (t2 < ATT_JRINV_SERIES_F64) {  /* closed form, Taylor */
        const double zt12 = t2*(3.534707039629467e-21*t2 + 1.3954464685812522e-19) + 5.5090028283602295e-18;
        const double zt13 = t2*zt12 + 2.174868698558062e-16;
        const double zt14 = t2*zt13 + 8.586062056277845e-15;
        const double zt15 = t2*zt14 + 3.3896802963225827e-13;
        const double zt16 = t2*zt15 + 1.3382536530684679e-11;
        const double zt17 = t2*zt16 + 5.284190138687493e-10;
        const double zt18 = t2*zt17 + 2.08767569878681e-08;
        const double zt19 = t2*zt18 + 8.267195767195768e-07;
        const double zt20 = t2*zt19 + 3.306878306878307e-05;
        const double zt21 = t2*zt20 + 0.001388888888888889;
        const double zt22 = t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(t2*(7.069414079258935e-21*t2 + 1.3954464685812522e-19) + zt12) + zt13) + zt14) + zt15) + zt16) + zt17) + zt18) + zt19) + zt20) + zt21;
        const double zt23 = -0.08333333333333333 - t2*zt21 - t2*zt22;
        D_g_0 = D_t2_0*zt23;
        D_g_1 = D_t2_1*zt23;
        D_g_2 = D_t2_2*zt23;
        D_c_0 = D_t2_0*zt22;
        D_c_1 = D_t2_1*zt22;
        D_c_2 = D_t2_2*zt22;
    } else {  /* closed form */
        const double zt24 = 0.5*tn;
        const double zt25 = tan(zt24);
        const double zt26 = 1.0/zt25;
        const double zt27 = zt25*zt25;
        const double zt28 = zt24*(-0.5 - 0.5*zt27)/zt27 + 0.5*zt26;
        const double zt29 = zt24/t2;
        const double zt30 = zt28*zt29;
        const double zt31 = zt29*(-zt28/(tn*tn) - 2.0*(1.0 - zt24*zt26)/(tn*tn*tn));
        D_g_0 = D_t2_0*zt30;
        D_g_1 = D_t2_1*zt30;
        D_g_2 = D_t2_2*zt30;
        D_c_0 = D_t2_0*zt31;
        D_c_1 = D_t2_1*zt31;
        D_c_2 = D_t2_2*zt31;
    }
    const double zt32 = c*phi0;
    const double zt33 = phi0*phi0;
    const double zt34 = c*phi1;
    const double zt35 = phi0*phi1;
    const double zt36 = D_c_0*zt35 + zt34;
    const double zt37 = D_c_1*zt35 + zt32;
    const double zt38 = D_c_2*zt35;
    const double zt39 = c*phi2;
    const double zt40 = phi0*phi2;
    const double zt41 = D_c_0*zt40 + zt39;
    const double zt42 = D_c_1*zt40;
    const double zt43 = D_c_2*zt40 + zt32;
    const double zt44 = phi1*phi1;
    const double zt45 = phi1*phi2;
    const double zt46 = D_c_0*zt45;
    const double zt47 = D_c_1*zt45 + zt39;
    const double zt48 = D_c_2*zt45 + zt34;
    const double zt49 = phi2*phi2;
    J[0] = D_c_0*zt33 + D_g_0 + 2.0*zt32;
    J[1] = D_c_1*zt33 + D_g_1;
    J[2] = D_c_2*zt33 + D_g_2;
    J[3] = zt36;
    J[4] = zt37;
    J[5] = zt38 - 0.5;
    J[6] = zt41;
    J[7] = zt42 + 0.5;
    J[8] = zt43;
    J[9] = zt36;
    J[10] = zt37;
    J[11] = zt38 + 0.5;
    J[12] = D_c_0*zt44 + D_g_0;
    J[13] = D_c_1*zt44 + D_g_1 + 2.0*zt34;
    J[14] = D_c_2*zt44 + D_g_2;
    J[15] = zt46 - 0.5;
    J[16] = zt47;
    J[17] = zt48;
    J[18] = zt41;
    J[19] = zt42 - 0.5;
    J[20] = zt43;
    J[21] = zt46 + 0.5;
    J[22] = zt47;
    J[23] = zt48;
    J[24] = D_c_0*zt49 + D_g_0;
    J[25] = D_c_1*zt49 + D_g_1;
    J[26] = D_c_2*zt49 + D_g_2 + 2.0*zt39;
}

/*
 * Jacobian of so3_left_jacobian_inv with respect to phi: J[i, j] = d out_i / d phi_j, rows =
 * Jl_inv (9) flattened row-major, columns = phi flattened row-major; d/dphi in R^3. Derived from
 * so3_left_jacobian_inv's steps (same branches; Taylor arms with their own derived series).
 * Operations: 78 mul, 62 add, 31 neg, 7 div, 1 sqrt, 2 trans, 4 cmp, 4 branch, 1 call
 * (worst-case path, called functions included).
 */
void att_so3_left_jacobian_inv_jacobian_f64(const double phi[3], double J[27])
{
    const double phi0 = phi[0];
    const double phi1 = phi[1];
    const double phi2 = phi[2];
    const double in_phi[3] = {-phi0, -phi1, -phi2};
    double out_J[27];
    att_so3_right_jacobian_inv_jacobian_f64(in_phi, out_J);
    const double D_j0_0 = -out_J[0];
    const double D_j0_1 = -out_J[1];
    const double D_j0_2 = -out_J[2];
    const double D_j1_0 = -out_J[3];
    const double D_j1_1 = -out_J[4];
    const double D_j1_2 = -out_J[5];
    const double D_j2_0 = -out_J[6];
    const double D_j2_1 = -out_J[7];
    const double D_j2_2 = -out_J[8];
    const double D_j3_0 = -out_J[9];
    const double D_j3_1 = -out_J[10];
    const double D_j3_2 = -out_J[11];
    const double D_j4_0 = -out_J[12];
    const double D_j4_1 = -out_J[13];
    const double D_j4_2 = -out_J[14];
    const double D_j5_0 = -out_J[15];
    const double D_j5_1 = -out_J[16];
    const double D_j5_2 = -out_J[17];
    const double D_j6_0 = -out_J[18];
    const double D_j6_1 = -out_J[19];
    const double D_j6_2 = -out_J[20];
    const double D_j7_0 = -out_J[21];
    const double D_j7_1 = -out_J[22];
    const double D_j7_2 = -out_J[23];
    const double D_j8_0 = -out_J[24];
    const double D_j8_1 = -out_J[25];
    const double D_j8_2 = -out_J[26];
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
void att_quat_boxplus_jacobian_q_f64(const double q[4], const double dtheta[3], double J[16])
{
    double out_q[4];
    att_rotvec_to_quat_f64(dtheta, out_q);
    double out_J[16];
    att_quat_multiply_jacobian_p_f64(q, out_q, out_J);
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
void att_quat_boxplus_jacobian_dtheta_f64(const double q[4], const double dtheta[3], double J[12])
{
    double out_q[4];
    att_rotvec_to_quat_f64(dtheta, out_q);
    double out_J[12];
    att_rotvec_to_quat_jacobian_f64(dtheta, out_J);
    double out_J2[16];
    att_quat_multiply_jacobian_q_f64(q, out_q, out_J2);
    const double D_r0_0 = out_J[0]*out_J2[0] + out_J[3]*out_J2[1] + out_J[6]*out_J2[2] + out_J[9]*out_J2[3];
    const double D_r0_1 = out_J[1]*out_J2[0] + out_J[4]*out_J2[1] + out_J[7]*out_J2[2] + out_J[10]*out_J2[3];
    const double D_r0_2 = out_J[2]*out_J2[0] + out_J[5]*out_J2[1] + out_J[8]*out_J2[2] + out_J[11]*out_J2[3];
    const double D_r1_0 = out_J[0]*out_J2[4] + out_J[3]*out_J2[5] + out_J[6]*out_J2[6] + out_J[9]*out_J2[7];
    const double D_r1_1 = out_J[1]*out_J2[4] + out_J[4]*out_J2[5] + out_J[7]*out_J2[6] + out_J[10]*out_J2[7];
    const double D_r1_2 = out_J[2]*out_J2[4] + out_J[5]*out_J2[5] + out_J[8]*out_J2[6] + out_J[11]*out_J2[7];
    const double D_r2_0 = out_J[0]*out_J2[8] + out_J[3]*out_J2[9] + out_J[6]*out_J2[10] + out_J[9]*out_J2[11];
    const double D_r2_1 = out_J[1]*out_J2[8] + out_J[4]*out_J2[9] + out_J[7]*out_J2[10] + out_J[10]*out_J2[11];
    const double D_r2_2 = out_J[2]*out_J2[8] + out_J[5]*out_J2[9] + out_J[8]*out_J2[10] + out_J[11]*out_J2[11];
    const double D_r3_0 = out_J[0]*out_J2[12] + out_J[3]*out_J2[13] + out_J[6]*out_J2[14] + out_J[9]*out_J2[15];
    const double D_r3_1 = out_J[1]*out_J2[12] + out_J[4]*out_J2[13] + out_J[7]*out_J2[14] + out_J[10]*out_J2[15];
    const double D_r3_2 = out_J[2]*out_J2[12] + out_J[5]*out_J2[13] + out_J[8]*out_J2[14] + out_J[11]*out_J2[15];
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
void att_dcm_boxplus_jacobian_R_f64(const double R[9], const double dtheta[3], double J[81])
{
    (void)R;
    double out_R[9];
    att_rotvec_to_dcm_f64(dtheta, out_R);
    J[0] = out_R[0];
    J[1] = out_R[3];
    J[2] = out_R[6];
    J[3] = 0.0;
    J[4] = 0.0;
    J[5] = 0.0;
    J[6] = 0.0;
    J[7] = 0.0;
    J[8] = 0.0;
    J[9] = out_R[1];
    J[10] = out_R[4];
    J[11] = out_R[7];
    J[12] = 0.0;
    J[13] = 0.0;
    J[14] = 0.0;
    J[15] = 0.0;
    J[16] = 0.0;
    J[17] = 0.0;
    J[18] = out_R[2];
    J[19] = out_R[5];
    J[20] = out_R[8];
    J[21] = 0.0;
    J[22] = 0.0;
    J[23] = 0.0;
    J[24] = 0.0;
    J[25] = 0.0;
    J[26] = 0.0;
    J[27] = 0.0;
    J[28] = 0.0;
    J[29] = 0.0;
    J[30] = out_R[0];
    J[31] = out_R[3];
    J[32] = out_R[6];
    J[33] = 0.0;
    J[34] = 0.0;
    J[35] = 0.0;
    J[36] = 0.0;
    J[37] = 0.0;
    J[38] = 0.0;
    J[39] = out_R[1];
    J[40] = out_R[4];
    J[41] = out_R[7];
    J[42] = 0.0;
    J[43] = 0.0;
    J[44] = 0.0;
    J[45] = 0.0;
    J[46] = 0.0;
    J[47] = 0.0;
    J[48] = out_R[2];
    J[49] = out_R[5];
    J[50] = out_R[8];
    J[51] = 0.0;
    J[52] = 0.0;
    J[53] = 0.0;
    J[54] = 0.0;
    J[55] = 0.0;
    J[56] = 0.0;
    J[57] = 0.0;
    J[58] = 0.0;
    J[59] = 0.0;
    J[60] = out_R[0];
    J[61] = out_R[3];
    J[62] = out_R[6];
    J[63] = 0.0;
    J[64] = 0.0;
    J[65] = 0.0;
    J[66] = 0.0;
    J[67] = 0.0;
    J[68] = 0.0;
    J[69] = out_R[1];
    J[70] = out_R[4];
    J[71] = out_R[7];
    J[72] = 0.0;
    J[73] = 0.0;
    J[74] = 0.0;
    J[75] = 0.0;
    J[76] = 0.0;
    J[77] = 0.0;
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
void att_dcm_boxplus_jacobian_dtheta_f64(const double R[9], const double dtheta[3], double J[27])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    double out_J[27];
    att_rotvec_to_dcm_jacobian_f64(dtheta, out_J);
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
void att_dcm_boxminus_jacobian_R1_f64(const double R1[9], const double R0[9], double J[27])
{
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_J[27];
    att_dcm_to_rotvec_jacobian_f64(in_R, out_J);
    const double D_p0_0 = out_J[0]*R000 + out_J[3]*R001 + out_J[6]*R002;
    const double D_p0_1 = out_J[1]*R000 + out_J[4]*R001 + out_J[7]*R002;
    const double D_p0_2 = out_J[2]*R000 + out_J[5]*R001 + out_J[8]*R002;
    const double D_p0_3 = out_J[0]*R010 + out_J[3]*R011 + out_J[6]*R012;
    const double D_p0_4 = out_J[1]*R010 + out_J[4]*R011 + out_J[7]*R012;
    const double D_p0_5 = out_J[2]*R010 + out_J[5]*R011 + out_J[8]*R012;
    const double D_p0_6 = out_J[0]*R020 + out_J[3]*R021 + out_J[6]*R022;
    const double D_p0_7 = out_J[1]*R020 + out_J[4]*R021 + out_J[7]*R022;
    const double D_p0_8 = out_J[2]*R020 + out_J[5]*R021 + out_J[8]*R022;
    const double D_p1_0 = out_J[9]*R000 + out_J[12]*R001 + out_J[15]*R002;
    const double D_p1_1 = out_J[10]*R000 + out_J[13]*R001 + out_J[16]*R002;
    const double D_p1_2 = out_J[11]*R000 + out_J[14]*R001 + out_J[17]*R002;
    const double D_p1_3 = out_J[9]*R010 + out_J[12]*R011 + out_J[15]*R012;
    const double D_p1_4 = out_J[10]*R010 + out_J[13]*R011 + out_J[16]*R012;
    const double D_p1_5 = out_J[11]*R010 + out_J[14]*R011 + out_J[17]*R012;
    const double D_p1_6 = out_J[9]*R020 + out_J[12]*R021 + out_J[15]*R022;
    const double D_p1_7 = out_J[10]*R020 + out_J[13]*R021 + out_J[16]*R022;
    const double D_p1_8 = out_J[11]*R020 + out_J[14]*R021 + out_J[17]*R022;
    const double D_p2_0 = out_J[18]*R000 + out_J[21]*R001 + out_J[24]*R002;
    const double D_p2_1 = out_J[19]*R000 + out_J[22]*R001 + out_J[25]*R002;
    const double D_p2_2 = out_J[20]*R000 + out_J[23]*R001 + out_J[26]*R002;
    const double D_p2_3 = out_J[18]*R010 + out_J[21]*R011 + out_J[24]*R012;
    const double D_p2_4 = out_J[19]*R010 + out_J[22]*R011 + out_J[25]*R012;
    const double D_p2_5 = out_J[20]*R010 + out_J[23]*R011 + out_J[26]*R012;
    const double D_p2_6 = out_J[18]*R020 + out_J[21]*R021 + out_J[24]*R022;
    const double D_p2_7 = out_J[19]*R020 + out_J[22]*R021 + out_J[25]*R022;
    const double D_p2_8 = out_J[20]*R020 + out_J[23]*R021 + out_J[26]*R022;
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
void att_dcm_boxminus_jacobian_R0_f64(const double R1[9], const double R0[9], double J[27])
{
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_J[27];
    att_dcm_to_rotvec_jacobian_f64(in_R, out_J);
    const double D_p0_0 = out_J[0]*R100 + out_J[1]*R101 + out_J[2]*R102;
    const double D_p0_1 = out_J[3]*R100 + out_J[4]*R101 + out_J[5]*R102;
    const double D_p0_2 = out_J[6]*R100 + out_J[7]*R101 + out_J[8]*R102;
    const double D_p0_3 = out_J[0]*R110 + out_J[1]*R111 + out_J[2]*R112;
    const double D_p0_4 = out_J[3]*R110 + out_J[4]*R111 + out_J[5]*R112;
    const double D_p0_5 = out_J[6]*R110 + out_J[7]*R111 + out_J[8]*R112;
    const double D_p0_6 = out_J[0]*R120 + out_J[1]*R121 + out_J[2]*R122;
    const double D_p0_7 = out_J[3]*R120 + out_J[4]*R121 + out_J[5]*R122;
    const double D_p0_8 = out_J[6]*R120 + out_J[7]*R121 + out_J[8]*R122;
    const double D_p1_0 = out_J[9]*R100 + out_J[10]*R101 + out_J[11]*R102;
    const double D_p1_1 = out_J[12]*R100 + out_J[13]*R101 + out_J[14]*R102;
    const double D_p1_2 = out_J[15]*R100 + out_J[16]*R101 + out_J[17]*R102;
    const double D_p1_3 = out_J[9]*R110 + out_J[10]*R111 + out_J[11]*R112;
    const double D_p1_4 = out_J[12]*R110 + out_J[13]*R111 + out_J[14]*R112;
    const double D_p1_5 = out_J[15]*R110 + out_J[16]*R111 + out_J[17]*R112;
    const double D_p1_6 = out_J[9]*R120 + out_J[10]*R121 + out_J[11]*R122;
    const double D_p1_7 = out_J[12]*R120 + out_J[13]*R121 + out_J[14]*R122;
    const double D_p1_8 = out_J[15]*R120 + out_J[16]*R121 + out_J[17]*R122;
    const double D_p2_0 = out_J[18]*R100 + out_J[19]*R101 + out_J[20]*R102;
    const double D_p2_1 = out_J[21]*R100 + out_J[22]*R101 + out_J[23]*R102;
    const double D_p2_2 = out_J[24]*R100 + out_J[25]*R101 + out_J[26]*R102;
    const double D_p2_3 = out_J[18]*R110 + out_J[19]*R111 + out_J[20]*R112;
    const double D_p2_4 = out_J[21]*R110 + out_J[22]*R111 + out_J[23]*R112;
    const double D_p2_5 = out_J[24]*R110 + out_J[25]*R111 + out_J[26]*R112;
    const double D_p2_6 = out_J[18]*R120 + out_J[19]*R121 + out_J[20]*R122;
    const double D_p2_7 = out_J[21]*R120 + out_J[22]*R121 + out_J[23]*R122;
    const double D_p2_8 = out_J[24]*R120 + out_J[25]*R121 + out_J[26]*R122;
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
void att_quat_inverse_rotate_jacobian_q_f64(const double q[4], const double v[3], double J[12])
{
    double out_qc[4];
    att_quat_conjugate_f64(q, out_qc);
    double out_J[16];
    att_quat_conjugate_jacobian_f64(q, out_J);
    double out_J2[12];
    att_quat_rotate_jacobian_q_f64(out_qc, v, out_J2);
    const double D_o0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const double D_o0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const double D_o0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const double D_o0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const double D_o1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const double D_o1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const double D_o1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const double D_o1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const double D_o2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const double D_o2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const double D_o2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const double D_o2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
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
void att_quat_inverse_rotate_jacobian_v_f64(const double q[4], const double v[3], double J[9])
{
    double out_qc[4];
    att_quat_conjugate_f64(q, out_qc);
    double out_J[9];
    att_quat_rotate_jacobian_v_f64(out_qc, v, out_J);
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
void att_quat_angle_jacobian_q0_f64(const double q0[4], const double q1[4], double J[4])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double q10 = q1[0];
    const double q11 = q1[1];
    const double q12 = q1[2];
    const double q13 = q1[3];
    const double sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13;
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    const double in_p2[4] = {q00, -q01, -q02, -q03};
    double out_J[16];
    att_quat_multiply_jacobian_p_f64(in_p2, q1, out_J);
    const double zt0 = 2.0*out_r[1];
    const double zt1 = 2.0*out_r[2];
    const double zt2 = 2.0*out_r[3];
    const double D_d0_1 = -out_J[1];
    const double D_d0_2 = -out_J[2];
    const double D_d0_3 = -out_J[3];
    const double D_d1_1 = -out_J[5];
    const double D_d1_2 = -out_J[6];
    const double D_d1_3 = -out_J[7];
    const double D_d2_1 = -out_J[9];
    const double D_d2_2 = -out_J[10];
    const double D_d2_3 = -out_J[11];
    const double D_d3_1 = -out_J[13];
    const double D_d3_2 = -out_J[14];
    const double D_d3_3 = -out_J[15];
    const double vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    const double D_vv_0 = out_J[4]*zt0 + out_J[8]*zt1 + out_J[12]*zt2;
    const double D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const double D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const double D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    double D_ang_0;
    double D_ang_1;
    double D_ang_2;
    double D_ang_3;
    double D_lock0;
    if ((vv <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((fabs(out_r[0]) <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((out_r[0] < 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        const double zt3 = sqrt(vv);
        const double zt4 = 1.0/(out_r[0]*out_r[0] + vv);
        const double zt5 = out_r[0]*zt4/zt3;
        const double zt6 = 2.0*zt3*zt4;
        D_ang_0 = 2.0*out_J[0]*zt3*zt4 - D_vv_0*zt5;
        D_ang_1 = D_d0_1*zt6 - D_vv_1*zt5;
        D_ang_2 = D_d0_2*zt6 - D_vv_2*zt5;
        D_ang_3 = D_d0_3*zt6 - D_vv_3*zt5;
        D_lock0 = 0.0;
    } else if (fabs(sum8) <= ATT_FINITE_F64) {  /* finite input */
        const double zt7 = sqrt(vv);
        const double zt8 = 1.0/(out_r[0]*out_r[0] + vv);
        const double zt9 = 2.0*zt7*zt8;
        const double zt10 = 1.0/zt7;
        D_ang_0 = D_vv_0*out_r[0]*zt10*zt8 - out_J[0]*zt9;
        D_ang_1 = D_vv_1*out_r[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_r[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_r[0]*zt10*zt8 - D_d0_3*zt9;
        D_lock0 = 0.0;
    } else {  /* non-finite input: NaN */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = 0.0;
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
void att_quat_angle_jacobian_q1_f64(const double q0[4], const double q1[4], double J[4])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double q10 = q1[0];
    const double q11 = q1[1];
    const double q12 = q1[2];
    const double q13 = q1[3];
    const double sum8 = q00 + q01 + q02 + q03 + q10 + q11 + q12 + q13;
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    const double in_p2[4] = {q00, -q01, -q02, -q03};
    double out_J[16];
    att_quat_multiply_jacobian_q_f64(in_p2, q1, out_J);
    const double zt0 = 2.0*out_r[1];
    const double zt1 = 2.0*out_r[2];
    const double zt2 = 2.0*out_r[3];
    const double vv = out_r[1]*out_r[1] + out_r[2]*out_r[2] + out_r[3]*out_r[3];
    const double D_vv_0 = out_J[4]*zt0 + out_J[8]*zt1 + out_J[12]*zt2;
    const double D_vv_1 = out_J[5]*zt0 + out_J[9]*zt1 + out_J[13]*zt2;
    const double D_vv_2 = out_J[6]*zt0 + out_J[10]*zt1 + out_J[14]*zt2;
    const double D_vv_3 = out_J[7]*zt0 + out_J[11]*zt1 + out_J[15]*zt2;
    double D_ang_0;
    double D_ang_1;
    double D_ang_2;
    double D_ang_3;
    double D_lock0;
    if ((vv <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((fabs(out_r[0]) <= 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((out_r[0] < 0.0) && (fabs(sum8) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        const double zt3 = sqrt(vv);
        const double zt4 = 1.0/(out_r[0]*out_r[0] + vv);
        const double zt5 = out_r[0]*zt4/zt3;
        D_ang_0 = 2.0*out_J[0]*zt3*zt4 - D_vv_0*zt5;
        D_ang_1 = 2.0*out_J[1]*zt3*zt4 - D_vv_1*zt5;
        D_ang_2 = 2.0*out_J[2]*zt3*zt4 - D_vv_2*zt5;
        D_ang_3 = 2.0*out_J[3]*zt3*zt4 - D_vv_3*zt5;
        D_lock0 = 0.0;
    } else if (fabs(sum8) <= ATT_FINITE_F64) {  /* finite input */
        const double zt6 = sqrt(vv);
        const double zt7 = 1.0/(out_r[0]*out_r[0] + vv);
        const double zt8 = 2.0*zt6*zt7;
        const double zt9 = out_r[0]*zt7/zt6;
        D_ang_0 = D_vv_0*zt9 - out_J[0]*zt8;
        D_ang_1 = D_vv_1*zt9 - out_J[1]*zt8;
        D_ang_2 = D_vv_2*zt9 - out_J[2]*zt8;
        D_ang_3 = D_vv_3*zt9 - out_J[3]*zt8;
        D_lock0 = 0.0;
    } else {  /* non-finite input: NaN */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_lock0 = 0.0;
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
void att_dcm_angle_jacobian_R0_f64(const double R0[9], const double R1[9], double J[9])
{
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122;
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_q[4];
    att_dcm_to_quat_f64(in_R, out_q);
    const double in_R2[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_J[36];
    att_dcm_to_quat_jacobian_f64(in_R2, out_J);
    const double zt0 = 2.0*out_q[1];
    const double zt1 = 2.0*out_q[2];
    const double zt2 = 2.0*out_q[3];
    const double D_d0_0 = out_J[0]*R100 + out_J[1]*R101 + out_J[2]*R102;
    const double D_d0_1 = out_J[3]*R100 + out_J[4]*R101 + out_J[5]*R102;
    const double D_d0_2 = out_J[6]*R100 + out_J[7]*R101 + out_J[8]*R102;
    const double D_d0_3 = out_J[0]*R110 + out_J[1]*R111 + out_J[2]*R112;
    const double D_d0_4 = out_J[3]*R110 + out_J[4]*R111 + out_J[5]*R112;
    const double D_d0_5 = out_J[6]*R110 + out_J[7]*R111 + out_J[8]*R112;
    const double D_d0_6 = out_J[0]*R120 + out_J[1]*R121 + out_J[2]*R122;
    const double D_d0_7 = out_J[3]*R120 + out_J[4]*R121 + out_J[5]*R122;
    const double D_d0_8 = out_J[6]*R120 + out_J[7]*R121 + out_J[8]*R122;
    const double D_d1_0 = out_J[9]*R100 + out_J[10]*R101 + out_J[11]*R102;
    const double D_d1_1 = out_J[12]*R100 + out_J[13]*R101 + out_J[14]*R102;
    const double D_d1_2 = out_J[15]*R100 + out_J[16]*R101 + out_J[17]*R102;
    const double D_d1_3 = out_J[9]*R110 + out_J[10]*R111 + out_J[11]*R112;
    const double D_d1_4 = out_J[12]*R110 + out_J[13]*R111 + out_J[14]*R112;
    const double D_d1_5 = out_J[15]*R110 + out_J[16]*R111 + out_J[17]*R112;
    const double D_d1_6 = out_J[9]*R120 + out_J[10]*R121 + out_J[11]*R122;
    const double D_d1_7 = out_J[12]*R120 + out_J[13]*R121 + out_J[14]*R122;
    const double D_d1_8 = out_J[15]*R120 + out_J[16]*R121 + out_J[17]*R122;
    const double D_d2_0 = out_J[18]*R100 + out_J[19]*R101 + out_J[20]*R102;
    const double D_d2_1 = out_J[21]*R100 + out_J[22]*R101 + out_J[23]*R102;
    const double D_d2_2 = out_J[24]*R100 + out_J[25]*R101 + out_J[26]*R102;
    const double D_d2_3 = out_J[18]*R110 + out_J[19]*R111 + out_J[20]*R112;
    const double D_d2_4 = out_J[21]*R110 + out_J[22]*R111 + out_J[23]*R112;
    const double D_d2_5 = out_J[24]*R110 + out_J[25]*R111 + out_J[26]*R112;
    const double D_d2_6 = out_J[18]*R120 + out_J[19]*R121 + out_J[20]*R122;
    const double D_d2_7 = out_J[21]*R120 + out_J[22]*R121 + out_J[23]*R122;
    const double D_d2_8 = out_J[24]*R120 + out_J[25]*R121 + out_J[26]*R122;
    const double D_d3_0 = out_J[27]*R100 + out_J[28]*R101 + out_J[29]*R102;
    const double D_d3_1 = out_J[30]*R100 + out_J[31]*R101 + out_J[32]*R102;
    const double D_d3_2 = out_J[33]*R100 + out_J[34]*R101 + out_J[35]*R102;
    const double D_d3_3 = out_J[27]*R110 + out_J[28]*R111 + out_J[29]*R112;
    const double D_d3_4 = out_J[30]*R110 + out_J[31]*R111 + out_J[32]*R112;
    const double D_d3_5 = out_J[33]*R110 + out_J[34]*R111 + out_J[35]*R112;
    const double D_d3_6 = out_J[27]*R120 + out_J[28]*R121 + out_J[29]*R122;
    const double D_d3_7 = out_J[30]*R120 + out_J[31]*R121 + out_J[32]*R122;
    const double D_d3_8 = out_J[33]*R120 + out_J[34]*R121 + out_J[35]*R122;
    const double vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    const double D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2;
    const double D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const double D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const double D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    const double D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2;
    const double D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2;
    const double D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2;
    const double D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2;
    const double D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2;
    double D_ang_0;
    double D_ang_1;
    double D_ang_2;
    double D_ang_3;
    double D_ang_4;
    double D_ang_5;
    double D_ang_6;
    double D_ang_7;
    double D_ang_8;
    double D_lock0;
    if ((vv <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((fabs(out_q[0]) <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((out_q[0] < 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        const double zt3 = sqrt(vv);
        const double zt4 = 1.0/(out_q[0]*out_q[0] + vv);
        const double zt5 = 2.0*zt3*zt4;
        const double zt6 = out_q[0]*zt4/zt3;
        D_ang_0 = D_d0_0*zt5 - D_vv_0*zt6;
        D_ang_1 = D_d0_1*zt5 - D_vv_1*zt6;
        D_ang_2 = D_d0_2*zt5 - D_vv_2*zt6;
        D_ang_3 = D_d0_3*zt5 - D_vv_3*zt6;
        D_ang_4 = D_d0_4*zt5 - D_vv_4*zt6;
        D_ang_5 = D_d0_5*zt5 - D_vv_5*zt6;
        D_ang_6 = D_d0_6*zt5 - D_vv_6*zt6;
        D_ang_7 = D_d0_7*zt5 - D_vv_7*zt6;
        D_ang_8 = D_d0_8*zt5 - D_vv_8*zt6;
        D_lock0 = 0.0;
    } else if (fabs(sum18) <= ATT_FINITE_F64) {  /* finite input */
        const double zt7 = sqrt(vv);
        const double zt8 = 1.0/(out_q[0]*out_q[0] + vv);
        const double zt9 = 2.0*zt7*zt8;
        const double zt10 = 1.0/zt7;
        D_ang_0 = D_vv_0*out_q[0]*zt10*zt8 - D_d0_0*zt9;
        D_ang_1 = D_vv_1*out_q[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_q[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_q[0]*zt10*zt8 - D_d0_3*zt9;
        D_ang_4 = D_vv_4*out_q[0]*zt10*zt8 - D_d0_4*zt9;
        D_ang_5 = D_vv_5*out_q[0]*zt10*zt8 - D_d0_5*zt9;
        D_ang_6 = D_vv_6*out_q[0]*zt10*zt8 - D_d0_6*zt9;
        D_ang_7 = D_vv_7*out_q[0]*zt10*zt8 - D_d0_7*zt9;
        D_ang_8 = D_vv_8*out_q[0]*zt10*zt8 - D_d0_8*zt9;
        D_lock0 = 0.0;
    } else {  /* non-finite input: NaN */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = 0.0;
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
void att_dcm_angle_jacobian_R1_f64(const double R0[9], const double R1[9], double J[9])
{
    const double R000 = R0[0];
    const double R001 = R0[1];
    const double R002 = R0[2];
    const double R010 = R0[3];
    const double R011 = R0[4];
    const double R012 = R0[5];
    const double R020 = R0[6];
    const double R021 = R0[7];
    const double R022 = R0[8];
    const double R100 = R1[0];
    const double R101 = R1[1];
    const double R102 = R1[2];
    const double R110 = R1[3];
    const double R111 = R1[4];
    const double R112 = R1[5];
    const double R120 = R1[6];
    const double R121 = R1[7];
    const double R122 = R1[8];
    const double sum18 = R000 + R001 + R002 + R010 + R011 + R012 + R020 + R021 + R022 + R100 + R101 + R102 + R110 + R111 + R112 + R120 + R121 + R122;
    const double m0 = R000*R100 + R010*R110 + R020*R120;
    const double m1 = R000*R101 + R010*R111 + R020*R121;
    const double m2 = R000*R102 + R010*R112 + R020*R122;
    const double m3 = R001*R100 + R011*R110 + R021*R120;
    const double m4 = R001*R101 + R011*R111 + R021*R121;
    const double m5 = R001*R102 + R011*R112 + R021*R122;
    const double m6 = R002*R100 + R012*R110 + R022*R120;
    const double m7 = R002*R101 + R012*R111 + R022*R121;
    const double m8 = R002*R102 + R012*R112 + R022*R122;
    const double in_R[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_q[4];
    att_dcm_to_quat_f64(in_R, out_q);
    const double in_R2[9] = {m0, m1, m2, m3, m4, m5, m6, m7, m8};
    double out_J[36];
    att_dcm_to_quat_jacobian_f64(in_R2, out_J);
    const double zt0 = 2.0*out_q[1];
    const double zt1 = 2.0*out_q[2];
    const double zt2 = 2.0*out_q[3];
    const double D_d0_0 = out_J[0]*R000 + out_J[3]*R001 + out_J[6]*R002;
    const double D_d0_1 = out_J[1]*R000 + out_J[4]*R001 + out_J[7]*R002;
    const double D_d0_2 = out_J[2]*R000 + out_J[5]*R001 + out_J[8]*R002;
    const double D_d0_3 = out_J[0]*R010 + out_J[3]*R011 + out_J[6]*R012;
    const double D_d0_4 = out_J[1]*R010 + out_J[4]*R011 + out_J[7]*R012;
    const double D_d0_5 = out_J[2]*R010 + out_J[5]*R011 + out_J[8]*R012;
    const double D_d0_6 = out_J[0]*R020 + out_J[3]*R021 + out_J[6]*R022;
    const double D_d0_7 = out_J[1]*R020 + out_J[4]*R021 + out_J[7]*R022;
    const double D_d0_8 = out_J[2]*R020 + out_J[5]*R021 + out_J[8]*R022;
    const double D_d1_0 = out_J[9]*R000 + out_J[12]*R001 + out_J[15]*R002;
    const double D_d1_1 = out_J[10]*R000 + out_J[13]*R001 + out_J[16]*R002;
    const double D_d1_2 = out_J[11]*R000 + out_J[14]*R001 + out_J[17]*R002;
    const double D_d1_3 = out_J[9]*R010 + out_J[12]*R011 + out_J[15]*R012;
    const double D_d1_4 = out_J[10]*R010 + out_J[13]*R011 + out_J[16]*R012;
    const double D_d1_5 = out_J[11]*R010 + out_J[14]*R011 + out_J[17]*R012;
    const double D_d1_6 = out_J[9]*R020 + out_J[12]*R021 + out_J[15]*R022;
    const double D_d1_7 = out_J[10]*R020 + out_J[13]*R021 + out_J[16]*R022;
    const double D_d1_8 = out_J[11]*R020 + out_J[14]*R021 + out_J[17]*R022;
    const double D_d2_0 = out_J[18]*R000 + out_J[21]*R001 + out_J[24]*R002;
    const double D_d2_1 = out_J[19]*R000 + out_J[22]*R001 + out_J[25]*R002;
    const double D_d2_2 = out_J[20]*R000 + out_J[23]*R001 + out_J[26]*R002;
    const double D_d2_3 = out_J[18]*R010 + out_J[21]*R011 + out_J[24]*R012;
    const double D_d2_4 = out_J[19]*R010 + out_J[22]*R011 + out_J[25]*R012;
    const double D_d2_5 = out_J[20]*R010 + out_J[23]*R011 + out_J[26]*R012;
    const double D_d2_6 = out_J[18]*R020 + out_J[21]*R021 + out_J[24]*R022;
    const double D_d2_7 = out_J[19]*R020 + out_J[22]*R021 + out_J[25]*R022;
    const double D_d2_8 = out_J[20]*R020 + out_J[23]*R021 + out_J[26]*R022;
    const double D_d3_0 = out_J[27]*R000 + out_J[30]*R001 + out_J[33]*R002;
    const double D_d3_1 = out_J[28]*R000 + out_J[31]*R001 + out_J[34]*R002;
    const double D_d3_2 = out_J[29]*R000 + out_J[32]*R001 + out_J[35]*R002;
    const double D_d3_3 = out_J[27]*R010 + out_J[30]*R011 + out_J[33]*R012;
    const double D_d3_4 = out_J[28]*R010 + out_J[31]*R011 + out_J[34]*R012;
    const double D_d3_5 = out_J[29]*R010 + out_J[32]*R011 + out_J[35]*R012;
    const double D_d3_6 = out_J[27]*R020 + out_J[30]*R021 + out_J[33]*R022;
    const double D_d3_7 = out_J[28]*R020 + out_J[31]*R021 + out_J[34]*R022;
    const double D_d3_8 = out_J[29]*R020 + out_J[32]*R021 + out_J[35]*R022;
    const double vv = out_q[1]*out_q[1] + out_q[2]*out_q[2] + out_q[3]*out_q[3];
    const double D_vv_0 = D_d1_0*zt0 + D_d2_0*zt1 + D_d3_0*zt2;
    const double D_vv_1 = D_d1_1*zt0 + D_d2_1*zt1 + D_d3_1*zt2;
    const double D_vv_2 = D_d1_2*zt0 + D_d2_2*zt1 + D_d3_2*zt2;
    const double D_vv_3 = D_d1_3*zt0 + D_d2_3*zt1 + D_d3_3*zt2;
    const double D_vv_4 = D_d1_4*zt0 + D_d2_4*zt1 + D_d3_4*zt2;
    const double D_vv_5 = D_d1_5*zt0 + D_d2_5*zt1 + D_d3_5*zt2;
    const double D_vv_6 = D_d1_6*zt0 + D_d2_6*zt1 + D_d3_6*zt2;
    const double D_vv_7 = D_d1_7*zt0 + D_d2_7*zt1 + D_d3_7*zt2;
    const double D_vv_8 = D_d1_8*zt0 + D_d2_8*zt1 + D_d3_8*zt2;
    double D_ang_0;
    double D_ang_1;
    double D_ang_2;
    double D_ang_3;
    double D_ang_4;
    double D_ang_5;
    double D_ang_6;
    double D_ang_7;
    double D_ang_8;
    double D_lock0;
    if ((vv <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle 0: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((fabs(out_q[0]) <= 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* angle pi: no derivative */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = (double)NAN;
    } else if ((out_q[0] < 0.0) && (fabs(sum18) <= ATT_FINITE_F64)) {  /* finite input, w < 0 */
        const double zt3 = sqrt(vv);
        const double zt4 = 1.0/(out_q[0]*out_q[0] + vv);
        const double zt5 = 2.0*zt3*zt4;
        const double zt6 = out_q[0]*zt4/zt3;
        D_ang_0 = D_d0_0*zt5 - D_vv_0*zt6;
        D_ang_1 = D_d0_1*zt5 - D_vv_1*zt6;
        D_ang_2 = D_d0_2*zt5 - D_vv_2*zt6;
        D_ang_3 = D_d0_3*zt5 - D_vv_3*zt6;
        D_ang_4 = D_d0_4*zt5 - D_vv_4*zt6;
        D_ang_5 = D_d0_5*zt5 - D_vv_5*zt6;
        D_ang_6 = D_d0_6*zt5 - D_vv_6*zt6;
        D_ang_7 = D_d0_7*zt5 - D_vv_7*zt6;
        D_ang_8 = D_d0_8*zt5 - D_vv_8*zt6;
        D_lock0 = 0.0;
    } else if (fabs(sum18) <= ATT_FINITE_F64) {  /* finite input */
        const double zt7 = sqrt(vv);
        const double zt8 = 1.0/(out_q[0]*out_q[0] + vv);
        const double zt9 = 2.0*zt7*zt8;
        const double zt10 = 1.0/zt7;
        D_ang_0 = D_vv_0*out_q[0]*zt10*zt8 - D_d0_0*zt9;
        D_ang_1 = D_vv_1*out_q[0]*zt10*zt8 - D_d0_1*zt9;
        D_ang_2 = D_vv_2*out_q[0]*zt10*zt8 - D_d0_2*zt9;
        D_ang_3 = D_vv_3*out_q[0]*zt10*zt8 - D_d0_3*zt9;
        D_ang_4 = D_vv_4*out_q[0]*zt10*zt8 - D_d0_4*zt9;
        D_ang_5 = D_vv_5*out_q[0]*zt10*zt8 - D_d0_5*zt9;
        D_ang_6 = D_vv_6*out_q[0]*zt10*zt8 - D_d0_6*zt9;
        D_ang_7 = D_vv_7*out_q[0]*zt10*zt8 - D_d0_7*zt9;
        D_ang_8 = D_vv_8*out_q[0]*zt10*zt8 - D_d0_8*zt9;
        D_lock0 = 0.0;
    } else {  /* non-finite input: NaN */
        D_ang_0 = (double)NAN;
        D_ang_1 = (double)NAN;
        D_ang_2 = (double)NAN;
        D_ang_3 = (double)NAN;
        D_ang_4 = (double)NAN;
        D_ang_5 = (double)NAN;
        D_ang_6 = (double)NAN;
        D_ang_7 = (double)NAN;
        D_ang_8 = (double)NAN;
        D_lock0 = 0.0;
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
void att_quat_slerp_jacobian_q0_f64(const double q0[4], const double q1[4], double t, double J[16])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    const double in_p2[4] = {q00, -q01, -q02, -q03};
    double out_J[16];
    att_quat_multiply_jacobian_p_f64(in_p2, q1, out_J);
    const double D_d0_1 = -out_J[1];
    const double D_d0_2 = -out_J[2];
    const double D_d0_3 = -out_J[3];
    const double D_d1_1 = -out_J[5];
    const double D_d1_2 = -out_J[6];
    const double D_d1_3 = -out_J[7];
    const double D_d2_1 = -out_J[9];
    const double D_d2_2 = -out_J[10];
    const double D_d2_3 = -out_J[11];
    const double D_d3_1 = -out_J[13];
    const double D_d3_2 = -out_J[14];
    const double D_d3_3 = -out_J[15];
    double out_phi[3];
    att_quat_to_rotvec_f64(out_r, out_phi);
    double out_J2[12];
    att_quat_to_rotvec_jacobian_f64(out_r, out_J2);
    const double D_p0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const double D_p0_1 = D_d0_1*out_J2[0] + D_d1_1*out_J2[1] + D_d2_1*out_J2[2] + D_d3_1*out_J2[3];
    const double D_p0_2 = D_d0_2*out_J2[0] + D_d1_2*out_J2[1] + D_d2_2*out_J2[2] + D_d3_2*out_J2[3];
    const double D_p0_3 = D_d0_3*out_J2[0] + D_d1_3*out_J2[1] + D_d2_3*out_J2[2] + D_d3_3*out_J2[3];
    const double D_p1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const double D_p1_1 = D_d0_1*out_J2[4] + D_d1_1*out_J2[5] + D_d2_1*out_J2[6] + D_d3_1*out_J2[7];
    const double D_p1_2 = D_d0_2*out_J2[4] + D_d1_2*out_J2[5] + D_d2_2*out_J2[6] + D_d3_2*out_J2[7];
    const double D_p1_3 = D_d0_3*out_J2[4] + D_d1_3*out_J2[5] + D_d2_3*out_J2[6] + D_d3_3*out_J2[7];
    const double D_p2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const double D_p2_1 = D_d0_1*out_J2[8] + D_d1_1*out_J2[9] + D_d2_1*out_J2[10] + D_d3_1*out_J2[11];
    const double D_p2_2 = D_d0_2*out_J2[8] + D_d1_2*out_J2[9] + D_d2_2*out_J2[10] + D_d3_2*out_J2[11];
    const double D_p2_3 = D_d0_3*out_J2[8] + D_d1_3*out_J2[9] + D_d2_3*out_J2[10] + D_d3_3*out_J2[11];
    const double in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    const double in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_J3[12];
    att_rotvec_to_quat_jacobian_f64(in_phi2, out_J3);
    const double zt0 = out_J3[0]*t;
    const double zt1 = out_J3[1]*t;
    const double zt2 = out_J3[2]*t;
    const double zt3 = out_J3[3]*t;
    const double zt4 = out_J3[4]*t;
    const double zt5 = out_J3[5]*t;
    const double zt6 = out_J3[6]*t;
    const double zt7 = out_J3[7]*t;
    const double zt8 = out_J3[8]*t;
    const double zt9 = out_J3[9]*t;
    const double zt10 = out_J3[10]*t;
    const double zt11 = out_J3[11]*t;
    const double D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2;
    const double D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2;
    const double D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2;
    const double D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2;
    const double D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5;
    const double D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5;
    const double D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5;
    const double D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5;
    const double D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8;
    const double D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8;
    const double D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8;
    const double D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8;
    const double D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11;
    const double D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11;
    const double D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11;
    const double D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11;
    double out_J4[16];
    att_quat_multiply_jacobian_p_f64(q0, out_q, out_J4);
    double out_J5[16];
    att_quat_multiply_jacobian_q_f64(q0, out_q, out_J5);
    const double D_r0_0 = D_e0_0*out_J5[0] + D_e1_0*out_J5[1] + D_e2_0*out_J5[2] + D_e3_0*out_J5[3] + out_J4[0];
    const double D_r0_1 = D_e0_1*out_J5[0] + D_e1_1*out_J5[1] + D_e2_1*out_J5[2] + D_e3_1*out_J5[3] + out_J4[1];
    const double D_r0_2 = D_e0_2*out_J5[0] + D_e1_2*out_J5[1] + D_e2_2*out_J5[2] + D_e3_2*out_J5[3] + out_J4[2];
    const double D_r0_3 = D_e0_3*out_J5[0] + D_e1_3*out_J5[1] + D_e2_3*out_J5[2] + D_e3_3*out_J5[3] + out_J4[3];
    const double D_r1_0 = D_e0_0*out_J5[4] + D_e1_0*out_J5[5] + D_e2_0*out_J5[6] + D_e3_0*out_J5[7] + out_J4[4];
    const double D_r1_1 = D_e0_1*out_J5[4] + D_e1_1*out_J5[5] + D_e2_1*out_J5[6] + D_e3_1*out_J5[7] + out_J4[5];
    const double D_r1_2 = D_e0_2*out_J5[4] + D_e1_2*out_J5[5] + D_e2_2*out_J5[6] + D_e3_2*out_J5[7] + out_J4[6];
    const double D_r1_3 = D_e0_3*out_J5[4] + D_e1_3*out_J5[5] + D_e2_3*out_J5[6] + D_e3_3*out_J5[7] + out_J4[7];
    const double D_r2_0 = D_e0_0*out_J5[8] + D_e1_0*out_J5[9] + D_e2_0*out_J5[10] + D_e3_0*out_J5[11] + out_J4[8];
    const double D_r2_1 = D_e0_1*out_J5[8] + D_e1_1*out_J5[9] + D_e2_1*out_J5[10] + D_e3_1*out_J5[11] + out_J4[9];
    const double D_r2_2 = D_e0_2*out_J5[8] + D_e1_2*out_J5[9] + D_e2_2*out_J5[10] + D_e3_2*out_J5[11] + out_J4[10];
    const double D_r2_3 = D_e0_3*out_J5[8] + D_e1_3*out_J5[9] + D_e2_3*out_J5[10] + D_e3_3*out_J5[11] + out_J4[11];
    const double D_r3_0 = D_e0_0*out_J5[12] + D_e1_0*out_J5[13] + D_e2_0*out_J5[14] + D_e3_0*out_J5[15] + out_J4[12];
    const double D_r3_1 = D_e0_1*out_J5[12] + D_e1_1*out_J5[13] + D_e2_1*out_J5[14] + D_e3_1*out_J5[15] + out_J4[13];
    const double D_r3_2 = D_e0_2*out_J5[12] + D_e1_2*out_J5[13] + D_e2_2*out_J5[14] + D_e3_2*out_J5[15] + out_J4[14];
    const double D_r3_3 = D_e0_3*out_J5[12] + D_e1_3*out_J5[13] + D_e2_3*out_J5[14] + D_e3_3*out_J5[15] + out_J4[15];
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
void att_quat_slerp_jacobian_q1_f64(const double q0[4], const double q1[4], double t, double J[16])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    const double in_p2[4] = {q00, -q01, -q02, -q03};
    double out_J[16];
    att_quat_multiply_jacobian_q_f64(in_p2, q1, out_J);
    double out_phi[3];
    att_quat_to_rotvec_f64(out_r, out_phi);
    double out_J2[12];
    att_quat_to_rotvec_jacobian_f64(out_r, out_J2);
    const double D_p0_0 = out_J[0]*out_J2[0] + out_J[4]*out_J2[1] + out_J[8]*out_J2[2] + out_J[12]*out_J2[3];
    const double D_p0_1 = out_J[1]*out_J2[0] + out_J[5]*out_J2[1] + out_J[9]*out_J2[2] + out_J[13]*out_J2[3];
    const double D_p0_2 = out_J[2]*out_J2[0] + out_J[6]*out_J2[1] + out_J[10]*out_J2[2] + out_J[14]*out_J2[3];
    const double D_p0_3 = out_J[3]*out_J2[0] + out_J[7]*out_J2[1] + out_J[11]*out_J2[2] + out_J[15]*out_J2[3];
    const double D_p1_0 = out_J[0]*out_J2[4] + out_J[4]*out_J2[5] + out_J[8]*out_J2[6] + out_J[12]*out_J2[7];
    const double D_p1_1 = out_J[1]*out_J2[4] + out_J[5]*out_J2[5] + out_J[9]*out_J2[6] + out_J[13]*out_J2[7];
    const double D_p1_2 = out_J[2]*out_J2[4] + out_J[6]*out_J2[5] + out_J[10]*out_J2[6] + out_J[14]*out_J2[7];
    const double D_p1_3 = out_J[3]*out_J2[4] + out_J[7]*out_J2[5] + out_J[11]*out_J2[6] + out_J[15]*out_J2[7];
    const double D_p2_0 = out_J[0]*out_J2[8] + out_J[4]*out_J2[9] + out_J[8]*out_J2[10] + out_J[12]*out_J2[11];
    const double D_p2_1 = out_J[1]*out_J2[8] + out_J[5]*out_J2[9] + out_J[9]*out_J2[10] + out_J[13]*out_J2[11];
    const double D_p2_2 = out_J[2]*out_J2[8] + out_J[6]*out_J2[9] + out_J[10]*out_J2[10] + out_J[14]*out_J2[11];
    const double D_p2_3 = out_J[3]*out_J2[8] + out_J[7]*out_J2[9] + out_J[11]*out_J2[10] + out_J[15]*out_J2[11];
    const double in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    const double in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_J3[12];
    att_rotvec_to_quat_jacobian_f64(in_phi2, out_J3);
    const double zt0 = out_J3[0]*t;
    const double zt1 = out_J3[1]*t;
    const double zt2 = out_J3[2]*t;
    const double zt3 = out_J3[3]*t;
    const double zt4 = out_J3[4]*t;
    const double zt5 = out_J3[5]*t;
    const double zt6 = out_J3[6]*t;
    const double zt7 = out_J3[7]*t;
    const double zt8 = out_J3[8]*t;
    const double zt9 = out_J3[9]*t;
    const double zt10 = out_J3[10]*t;
    const double zt11 = out_J3[11]*t;
    const double D_e0_0 = D_p0_0*zt0 + D_p1_0*zt1 + D_p2_0*zt2;
    const double D_e0_1 = D_p0_1*zt0 + D_p1_1*zt1 + D_p2_1*zt2;
    const double D_e0_2 = D_p0_2*zt0 + D_p1_2*zt1 + D_p2_2*zt2;
    const double D_e0_3 = D_p0_3*zt0 + D_p1_3*zt1 + D_p2_3*zt2;
    const double D_e1_0 = D_p0_0*zt3 + D_p1_0*zt4 + D_p2_0*zt5;
    const double D_e1_1 = D_p0_1*zt3 + D_p1_1*zt4 + D_p2_1*zt5;
    const double D_e1_2 = D_p0_2*zt3 + D_p1_2*zt4 + D_p2_2*zt5;
    const double D_e1_3 = D_p0_3*zt3 + D_p1_3*zt4 + D_p2_3*zt5;
    const double D_e2_0 = D_p0_0*zt6 + D_p1_0*zt7 + D_p2_0*zt8;
    const double D_e2_1 = D_p0_1*zt6 + D_p1_1*zt7 + D_p2_1*zt8;
    const double D_e2_2 = D_p0_2*zt6 + D_p1_2*zt7 + D_p2_2*zt8;
    const double D_e2_3 = D_p0_3*zt6 + D_p1_3*zt7 + D_p2_3*zt8;
    const double D_e3_0 = D_p0_0*zt9 + D_p1_0*zt10 + D_p2_0*zt11;
    const double D_e3_1 = D_p0_1*zt9 + D_p1_1*zt10 + D_p2_1*zt11;
    const double D_e3_2 = D_p0_2*zt9 + D_p1_2*zt10 + D_p2_2*zt11;
    const double D_e3_3 = D_p0_3*zt9 + D_p1_3*zt10 + D_p2_3*zt11;
    double out_J4[16];
    att_quat_multiply_jacobian_q_f64(q0, out_q, out_J4);
    const double D_r0_0 = D_e0_0*out_J4[0] + D_e1_0*out_J4[1] + D_e2_0*out_J4[2] + D_e3_0*out_J4[3];
    const double D_r0_1 = D_e0_1*out_J4[0] + D_e1_1*out_J4[1] + D_e2_1*out_J4[2] + D_e3_1*out_J4[3];
    const double D_r0_2 = D_e0_2*out_J4[0] + D_e1_2*out_J4[1] + D_e2_2*out_J4[2] + D_e3_2*out_J4[3];
    const double D_r0_3 = D_e0_3*out_J4[0] + D_e1_3*out_J4[1] + D_e2_3*out_J4[2] + D_e3_3*out_J4[3];
    const double D_r1_0 = D_e0_0*out_J4[4] + D_e1_0*out_J4[5] + D_e2_0*out_J4[6] + D_e3_0*out_J4[7];
    const double D_r1_1 = D_e0_1*out_J4[4] + D_e1_1*out_J4[5] + D_e2_1*out_J4[6] + D_e3_1*out_J4[7];
    const double D_r1_2 = D_e0_2*out_J4[4] + D_e1_2*out_J4[5] + D_e2_2*out_J4[6] + D_e3_2*out_J4[7];
    const double D_r1_3 = D_e0_3*out_J4[4] + D_e1_3*out_J4[5] + D_e2_3*out_J4[6] + D_e3_3*out_J4[7];
    const double D_r2_0 = D_e0_0*out_J4[8] + D_e1_0*out_J4[9] + D_e2_0*out_J4[10] + D_e3_0*out_J4[11];
    const double D_r2_1 = D_e0_1*out_J4[8] + D_e1_1*out_J4[9] + D_e2_1*out_J4[10] + D_e3_1*out_J4[11];
    const double D_r2_2 = D_e0_2*out_J4[8] + D_e1_2*out_J4[9] + D_e2_2*out_J4[10] + D_e3_2*out_J4[11];
    const double D_r2_3 = D_e0_3*out_J4[8] + D_e1_3*out_J4[9] + D_e2_3*out_J4[10] + D_e3_3*out_J4[11];
    const double D_r3_0 = D_e0_0*out_J4[12] + D_e1_0*out_J4[13] + D_e2_0*out_J4[14] + D_e3_0*out_J4[15];
    const double D_r3_1 = D_e0_1*out_J4[12] + D_e1_1*out_J4[13] + D_e2_1*out_J4[14] + D_e3_1*out_J4[15];
    const double D_r3_2 = D_e0_2*out_J4[12] + D_e1_2*out_J4[13] + D_e2_2*out_J4[14] + D_e3_2*out_J4[15];
    const double D_r3_3 = D_e0_3*out_J4[12] + D_e1_3*out_J4[13] + D_e2_3*out_J4[14] + D_e3_3*out_J4[15];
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
void att_quat_slerp_jacobian_t_f64(const double q0[4], const double q1[4], double t, double J[4])
{
    const double q00 = q0[0];
    const double q01 = q0[1];
    const double q02 = q0[2];
    const double q03 = q0[3];
    const double in_p[4] = {q00, -q01, -q02, -q03};
    double out_r[4];
    att_quat_multiply_f64(in_p, q1, out_r);
    double out_phi[3];
    att_quat_to_rotvec_f64(out_r, out_phi);
    const double in_phi[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_q[4];
    att_rotvec_to_quat_f64(in_phi, out_q);
    const double in_phi2[3] = {out_phi[0]*t, out_phi[1]*t, out_phi[2]*t};
    double out_J[12];
    att_rotvec_to_quat_jacobian_f64(in_phi2, out_J);
    const double D_e0_0 = out_J[0]*out_phi[0] + out_J[1]*out_phi[1] + out_J[2]*out_phi[2];
    const double D_e1_0 = out_J[3]*out_phi[0] + out_J[4]*out_phi[1] + out_J[5]*out_phi[2];
    const double D_e2_0 = out_J[6]*out_phi[0] + out_J[7]*out_phi[1] + out_J[8]*out_phi[2];
    const double D_e3_0 = out_J[9]*out_phi[0] + out_J[10]*out_phi[1] + out_J[11]*out_phi[2];
    double out_J2[16];
    att_quat_multiply_jacobian_q_f64(q0, out_q, out_J2);
    const double D_r0_0 = D_e0_0*out_J2[0] + D_e1_0*out_J2[1] + D_e2_0*out_J2[2] + D_e3_0*out_J2[3];
    const double D_r1_0 = D_e0_0*out_J2[4] + D_e1_0*out_J2[5] + D_e2_0*out_J2[6] + D_e3_0*out_J2[7];
    const double D_r2_0 = D_e0_0*out_J2[8] + D_e1_0*out_J2[9] + D_e2_0*out_J2[10] + D_e3_0*out_J2[11];
    const double D_r3_0 = D_e0_0*out_J2[12] + D_e1_0*out_J2[13] + D_e2_0*out_J2[14] + D_e3_0*out_J2[15];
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
void att_quat_from_two_vectors_jacobian_a_f64(const double a[3], const double b[3], double J[12])
{
    const double a0 = a[0];
    const double a1 = a[1];
    const double a2 = a[2];
    const double b0 = b[0];
    const double b1 = b[1];
    const double b2 = b[2];
    const double ma = 0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2);
    const double zt0 = 1.0/ma;
    const double mb = 0.25*fabs(b0) + 0.25*fabs(b1) + 0.25*fabs(b2);
    const double zt1 = 1.0/mb;
    const double sa0 = a0*zt0;
    const double sa1 = a1*zt0;
    const double sa2 = a2*zt0;
    const double zt2 = sa0*sa0 + sa1*sa1 + sa2*sa2;
    const double zt3 = 1.0/zt2;
    const double sb0 = b0*zt1;
    const double sb1 = b1*zt1;
    const double sb2 = b2*zt1;
    const double D_sa0_0 = zt0;
    const double D_sa1_1 = zt0;
    const double D_sa2_2 = zt0;
    const double ia = 1.0/sqrt(zt2);
    const double zt4 = ia*sa0;
    const double zt5 = ia*sa1;
    const double zt6 = ia*sa2;
    const double ib = 1.0/sqrt(sb0*sb0 + sb1*sb1 + sb2*sb2);
    const double D_ia_0 = -D_sa0_0*zt3*zt4;
    const double D_ia_1 = -D_sa1_1*zt3*zt5;
    const double D_ia_2 = -D_sa2_2*zt3*zt6;
    const double u0 = zt4;
    const double u1 = zt5;
    const double u2 = zt6;
    const double w0 = ib*sb0;
    const double w1 = ib*sb1;
    const double w2 = ib*sb2;
    const double D_u0_0 = D_ia_0*sa0 + D_sa0_0*ia;
    const double D_u0_1 = D_ia_1*sa0;
    const double D_u0_2 = D_ia_2*sa0;
    const double D_u1_0 = D_ia_0*sa1;
    const double D_u1_1 = D_ia_1*sa1 + D_sa1_1*ia;
    const double D_u1_2 = D_ia_2*sa1;
    const double D_u2_0 = D_ia_0*sa2;
    const double D_u2_1 = D_ia_1*sa2;
    const double D_u2_2 = D_ia_2*sa2 + D_sa2_2*ia;
    const double x0 = u1*w2 - u2*w1;
    const double zt7 = 2.0*x0;
    const double x1 = u2*w0 - u0*w2;
    const double zt8 = 2.0*x1;
    const double x2 = u0*w1 - u1*w0;
    const double zt9 = 2.0*x2;
    const double c = u0*w0 + u1*w1 + u2*w2;
    const double D_x0_0 = D_u1_0*w2 - D_u2_0*w1;
    const double D_x0_1 = D_u1_1*w2 - D_u2_1*w1;
    const double D_x0_2 = D_u1_2*w2 - D_u2_2*w1;
    const double D_x1_0 = D_u2_0*w0 - D_u0_0*w2;
    const double D_x1_1 = D_u2_1*w0 - D_u0_1*w2;
    const double D_x1_2 = D_u2_2*w0 - D_u0_2*w2;
    const double D_x2_0 = D_u0_0*w1 - D_u1_0*w0;
    const double D_x2_1 = D_u0_1*w1 - D_u1_1*w0;
    const double D_x2_2 = D_u0_2*w1 - D_u1_2*w0;
    const double D_c_0 = D_u0_0*w0 + D_u1_0*w1 + D_u2_0*w2;
    const double D_c_1 = D_u0_1*w0 + D_u1_1*w1 + D_u2_1*w2;
    const double D_c_2 = D_u0_2*w0 + D_u1_2*w1 + D_u2_2*w2;
    const double s2 = x0*x0 + x1*x1 + x2*x2;
    const double D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9;
    const double D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9;
    const double D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9;
    double n0;
    double n1;
    double n2;
    if ((fabs(u0) <= fabs(u1)) && (fabs(u0) <= fabs(u2))) {  /* x smallest */
        n0 = 0.0;
        n1 = u2;
        n2 = -u1;
    } else if (fabs(u1) <= fabs(u2)) {  /* y smallest */
        n0 = -u2;
        n1 = 0.0;
        n2 = u0;
    } else {  /* z smallest */
        n0 = u1;
        n1 = -u0;
        n2 = 0.0;
    }
    double D_n0_0;
    double D_n0_1;
    double D_n0_2;
    double D_n1_0;
    double D_n1_1;
    double D_n1_2;
    double D_n2_0;
    double D_n2_1;
    double D_n2_2;
    if ((fabs(u0) <= fabs(u1)) && (fabs(u0) <= fabs(u2))) {  /* x smallest */
        D_n0_0 = 0.0;
        D_n0_1 = 0.0;
        D_n0_2 = 0.0;
        D_n1_0 = D_u2_0;
        D_n1_1 = D_u2_1;
        D_n1_2 = D_u2_2;
        D_n2_0 = -D_u1_0;
        D_n2_1 = -D_u1_1;
        D_n2_2 = -D_u1_2;
    } else if (fabs(u1) <= fabs(u2)) {  /* y smallest */
        D_n0_0 = -D_u2_0;
        D_n0_1 = -D_u2_1;
        D_n0_2 = -D_u2_2;
        D_n1_0 = 0.0;
        D_n1_1 = 0.0;
        D_n1_2 = 0.0;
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
        D_n2_0 = 0.0;
        D_n2_1 = 0.0;
        D_n2_2 = 0.0;
    }
    const double pn = 1.0/sqrt(n0*n0 + n1*n1 + n2*n2);
    double qw;
    double D_root0;
    if (c >= 0.0) {  /* angle <= 90 degrees */
        qw = sqrt(0.5*c + 0.5);
        D_root0 = 1.0;
    } else {  /* angle > 90 degrees */
        const double zt10 = sqrt(2.0 - 2.0*c);
        qw = sqrt(s2)/zt10;
        D_root0 = zt10;
    }
    double D_qw_0;
    double D_qw_1;
    double D_qw_2;
    if (c >= 0.0) {  /* angle <= 90 degrees */
        const double zt11 = 0.25*qw/(0.5*c + 0.5);
        D_qw_0 = D_c_0*zt11;
        D_qw_1 = D_c_1*zt11;
        D_qw_2 = D_c_2*zt11;
    } else {  /* angle > 90 degrees */
        const double zt12 = sqrt(s2);
        const double zt13 = zt12/(D_root0*D_root0*D_root0);
        const double zt14 = 0.5/(D_root0*zt12);
        D_qw_0 = D_c_0*zt13 + D_s2_0*zt14;
        D_qw_1 = D_c_1*zt13 + D_s2_1*zt14;
        D_qw_2 = D_c_2*zt13 + D_s2_2*zt14;
    }
    double D_qa0_0;
    double D_qa0_1;
    double D_qa0_2;
    double D_qa1_0;
    double D_qa1_1;
    double D_qa1_2;
    double D_qa2_0;
    double D_qa2_1;
    double D_qa2_2;
    double D_qa3_0;
    double D_qa3_1;
    double D_qa3_2;
    if ((c < 0.0) && (s2 < ATT_ANTIPARALLEL_F64)) {  /* antiparallel */
        const double zt15 = 2.0*n0;
        const double zt16 = 2.0*n1;
        const double zt17 = 2.0*n2;
        const double zt18 = D_n0_0*zt15 + D_n1_0*zt16 + D_n2_0*zt17;
        const double zt19 = 0.5*pn/(n0*n0 + n1*n1 + n2*n2);
        const double zt20 = n0*zt19;
        const double zt21 = D_n0_1*zt15 + D_n1_1*zt16 + D_n2_1*zt17;
        const double zt22 = D_n0_2*zt15 + D_n1_2*zt16 + D_n2_2*zt17;
        const double zt23 = n1*zt19;
        const double zt24 = n2*zt19;
        D_qa0_0 = 0.0;
        D_qa0_1 = 0.0;
        D_qa0_2 = 0.0;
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
        const double zt25 = 1.0/qw;
        const double zt26 = 0.5/(qw*qw);
        const double zt27 = x0*zt26;
        const double zt28 = x1*zt26;
        const double zt29 = x2*zt26;
        D_qa0_0 = D_qw_0;
        D_qa0_1 = D_qw_1;
        D_qa0_2 = D_qw_2;
        D_qa1_0 = 0.5*D_x0_0*zt25 - D_qw_0*zt27;
        D_qa1_1 = 0.5*D_x0_1*zt25 - D_qw_1*zt27;
        D_qa1_2 = 0.5*D_x0_2*zt25 - D_qw_2*zt27;
        D_qa2_0 = 0.5*D_x1_0*zt25 - D_qw_0*zt28;
        D_qa2_1 = 0.5*D_x1_1*zt25 - D_qw_1*zt28;
        D_qa2_2 = 0.5*D_x1_2*zt25 - D_qw_2*zt28;
        D_qa3_0 = 0.5*D_x2_0*zt25 - D_qw_0*zt29;
        D_qa3_1 = 0.5*D_x2_1*zt25 - D_qw_1*zt29;
        D_qa3_2 = 0.5*D_x2_2*zt25 - D_qw_2*zt29;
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
void att_quat_from_two_vectors_jacobian_b_f64(const double a[3], const double b[3], double J[12])
{
    const double a0 = a[0];
    const double a1 = a[1];
    const double a2 = a[2];
    const double b0 = b[0];
    const double b1 = b[1];
    const double b2 = b[2];
    const double ma = 0.25*fabs(a0) + 0.25*fabs(a1) + 0.25*fabs(a2);
    const double zt0 = 1.0/ma;
    const double mb = 0.25*fabs(b0) + 0.25*fabs(b1) + 0.25*fabs(b2);
    const double zt1 = 1.0/mb;
    const double sa0 = a0*zt0;
    const double sa1 = a1*zt0;
    const double sa2 = a2*zt0;
    const double sb0 = b0*zt1;
    const double sb1 = b1*zt1;
    const double sb2 = b2*zt1;
    const double zt2 = sb0*sb0 + sb1*sb1 + sb2*sb2;
    const double zt3 = 1.0/zt2;
    const double D_sb0_0 = zt1;
    const double D_sb1_1 = zt1;
    const double D_sb2_2 = zt1;
    const double ia = 1.0/sqrt(sa0*sa0 + sa1*sa1 + sa2*sa2);
    const double ib = 1.0/sqrt(zt2);
    const double zt4 = ib*sb0;
    const double zt5 = ib*sb1;
    const double zt6 = ib*sb2;
    const double D_ib_0 = -D_sb0_0*zt3*zt4;
    const double D_ib_1 = -D_sb1_1*zt3*zt5;
    const double D_ib_2 = -D_sb2_2*zt3*zt6;
    const double u0 = ia*sa0;
    const double u1 = ia*sa1;
    const double u2 = ia*sa2;
    const double w0 = zt4;
    const double w1 = zt5;
    const double w2 = zt6;
    const double D_w0_0 = D_ib_0*sb0 + D_sb0_0*ib;
    const double D_w0_1 = D_ib_1*sb0;
    const double D_w0_2 = D_ib_2*sb0;
    const double D_w1_0 = D_ib_0*sb1;
    const double D_w1_1 = D_ib_1*sb1 + D_sb1_1*ib;
    const double D_w1_2 = D_ib_2*sb1;
    const double D_w2_0 = D_ib_0*sb2;
    const double D_w2_1 = D_ib_1*sb2;
    const double D_w2_2 = D_ib_2*sb2 + D_sb2_2*ib;
    const double x0 = u1*w2 - u2*w1;
    const double zt7 = 2.0*x0;
    const double x1 = u2*w0 - u0*w2;
    const double zt8 = 2.0*x1;
    const double x2 = u0*w1 - u1*w0;
    const double zt9 = 2.0*x2;
    const double c = u0*w0 + u1*w1 + u2*w2;
    const double D_x0_0 = D_w2_0*u1 - D_w1_0*u2;
    const double D_x0_1 = D_w2_1*u1 - D_w1_1*u2;
    const double D_x0_2 = D_w2_2*u1 - D_w1_2*u2;
    const double D_x1_0 = D_w0_0*u2 - D_w2_0*u0;
    const double D_x1_1 = D_w0_1*u2 - D_w2_1*u0;
    const double D_x1_2 = D_w0_2*u2 - D_w2_2*u0;
    const double D_x2_0 = D_w1_0*u0 - D_w0_0*u1;
    const double D_x2_1 = D_w1_1*u0 - D_w0_1*u1;
    const double D_x2_2 = D_w1_2*u0 - D_w0_2*u1;
    const double D_c_0 = D_w0_0*u0 + D_w1_0*u1 + D_w2_0*u2;
    const double D_c_1 = D_w0_1*u0 + D_w1_1*u1 + D_w2_1*u2;
    const double D_c_2 = D_w0_2*u0 + D_w1_2*u1 + D_w2_2*u2;
    const double s2 = x0*x0 + x1*x1 + x2*x2;
    const double D_s2_0 = D_x0_0*zt7 + D_x1_0*zt8 + D_x2_0*zt9;
    const double D_s2_1 = D_x0_1*zt7 + D_x1_1*zt8 + D_x2_1*zt9;
    const double D_s2_2 = D_x0_2*zt7 + D_x1_2*zt8 + D_x2_2*zt9;
    double qw;
    double D_root0;
    if (c >= 0.0) {  /* angle <= 90 degrees */
        qw = sqrt(0.5*c + 0.5);
        D_root0 = 1.0;
    } else {  /* angle > 90 degrees */
        const double zt10 = sqrt(2.0 - 2.0*c);
        qw = sqrt(s2)/zt10;
        D_root0 = zt10;
    }
    double D_qw_0;
    double D_qw_1;
    double D_qw_2;
    if (c >= 0.0) {  /* angle <= 90 degrees */
        const double zt11 = 0.25*qw/(0.5*c + 0.5);
        D_qw_0 = D_c_0*zt11;
        D_qw_1 = D_c_1*zt11;
        D_qw_2 = D_c_2*zt11;
    } else {  /* angle > 90 degrees */
        const double zt12 = sqrt(s2);
        const double zt13 = zt12/(D_root0*D_root0*D_root0);
        const double zt14 = 0.5/(D_root0*zt12);
        D_qw_0 = D_c_0*zt13 + D_s2_0*zt14;
        D_qw_1 = D_c_1*zt13 + D_s2_1*zt14;
        D_qw_2 = D_c_2*zt13 + D_s2_2*zt14;
    }
    double D_qa0_0;
    double D_qa0_1;
    double D_qa0_2;
    double D_qa1_0;
    double D_qa1_1;
    double D_qa1_2;
    double D_qa2_0;
    double D_qa2_1;
    double D_qa2_2;
    double D_qa3_0;
    double D_qa3_1;
    double D_qa3_2;
    if ((c < 0.0) && (s2 < ATT_ANTIPARALLEL_F64)) {  /* antiparallel */
        D_qa0_0 = 0.0;
        D_qa0_1 = 0.0;
        D_qa0_2 = 0.0;
        D_qa1_0 = 0.0;
        D_qa1_1 = 0.0;
        D_qa1_2 = 0.0;
        D_qa2_0 = 0.0;
        D_qa2_1 = 0.0;
        D_qa2_2 = 0.0;
        D_qa3_0 = 0.0;
        D_qa3_1 = 0.0;
        D_qa3_2 = 0.0;
    } else {  /* general */
        const double zt15 = 1.0/qw;
        const double zt16 = 0.5/(qw*qw);
        const double zt17 = x0*zt16;
        const double zt18 = x1*zt16;
        const double zt19 = x2*zt16;
        D_qa0_0 = D_qw_0;
        D_qa0_1 = D_qw_1;
        D_qa0_2 = D_qw_2;
        D_qa1_0 = 0.5*D_x0_0*zt15 - D_qw_0*zt17;
        D_qa1_1 = 0.5*D_x0_1*zt15 - D_qw_1*zt17;
        D_qa1_2 = 0.5*D_x0_2*zt15 - D_qw_2*zt17;
        D_qa2_0 = 0.5*D_x1_0*zt15 - D_qw_0*zt18;
        D_qa2_1 = 0.5*D_x1_1*zt15 - D_qw_1*zt18;
        D_qa2_2 = 0.5*D_x1_2*zt15 - D_qw_2*zt18;
        D_qa3_0 = 0.5*D_x2_0*zt15 - D_qw_0*zt19;
        D_qa3_1 = 0.5*D_x2_1*zt15 - D_qw_1*zt19;
        D_qa3_2 = 0.5*D_x2_2*zt15 - D_qw_2*zt19;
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
void att_dcm_orthonormalize_jacobian_f64(const double R[9], double J[81])
{
    const double R00 = R[0];
    const double R01 = R[1];
    const double R02 = R[2];
    const double R10 = R[3];
    const double R11 = R[4];
    const double R12 = R[5];
    const double R20 = R[6];
    const double R21 = R[7];
    const double R22 = R[8];
    const double nf2 = R00*R00 + R01*R01 + R02*R02 + R10*R10 + R11*R11 + R12*R12 + R20*R20 + R21*R21 + R22*R22;
    const double zt0 = 1.7320508075688772*sqrt(1.0/nf2);
    const double D_nf2_0 = 2.0*R00;
    const double D_nf2_1 = 2.0*R01;
    const double D_nf2_2 = 2.0*R02;
    const double D_nf2_3 = 2.0*R10;
    const double D_nf2_4 = 2.0*R11;
    const double D_nf2_5 = 2.0*R12;
    const double D_nf2_6 = 2.0*R20;
    const double D_nf2_7 = 2.0*R21;
    const double D_nf2_8 = 2.0*R22;
    const double xr0 = R00*zt0;
    const double xr1 = R01*zt0;
    const double xr2 = R02*zt0;
    const double xr3 = R10*zt0;
    const double xr4 = R11*zt0;
    const double xr5 = R12*zt0;
    const double xr6 = R20*zt0;
    const double xr7 = R21*zt0;
    const double xr8 = R22*zt0;
    const double det0 = xr0*(xr4*xr8 - xr5*xr7) + xr1*(xr5*xr6 - xr3*xr8) + xr2*(xr3*xr7 - xr4*xr6);
    double x0_0;
    double x0_1;
    double x0_2;
    double x0_3;
    double x0_4;
    double x0_5;
    double x0_6;
    double x0_7;
    double x0_8;
    if (det0 > 0.0) {  /* det R > 0 */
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
        x0_0 = (double)NAN;
        x0_1 = (double)NAN;
        x0_2 = (double)NAN;
        x0_3 = (double)NAN;
        x0_4 = (double)NAN;
        x0_5 = (double)NAN;
        x0_6 = (double)NAN;
        x0_7 = (double)NAN;
        x0_8 = (double)NAN;
    }
    double D_x0_0_0;
    double D_x0_0_1;
    double D_x0_0_2;
    double D_x0_0_3;
    double D_x0_0_4;
    double D_x0_0_5;
    double D_x0_0_6;
    double D_x0_0_7;
    double D_x0_0_8;
    double D_x0_1_0;
    double D_x0_1_1;
    double D_x0_1_2;
    double D_x0_1_3;
    double D_x0_1_4;
    double D_x0_1_5;
    double D_x0_1_6;
    double D_x0_1_7;
    double D_x0_1_8;
    double D_x0_2_0;
    double D_x0_2_1;
    double D_x0_2_2;
    double D_x0_2_3;
    double D_x0_2_4;
    double D_x0_2_5;
    double D_x0_2_6;
    double D_x0_2_7;
    double D_x0_2_8;
    double D_x0_3_0;
    double D_x0_3_1;
    double D_x0_3_2;
    double D_x0_3_3;
    double D_x0_3_4;
    double D_x0_3_5;
    double D_x0_3_6;
    double D_x0_3_7;
    double D_x0_3_8;
    double D_x0_4_0;
    double D_x0_4_1;
    double D_x0_4_2;
    double D_x0_4_3;
    double D_x0_4_4;
    double D_x0_4_5;
    double D_x0_4_6;
    double D_x0_4_7;
    double D_x0_4_8;
    double D_x0_5_0;
    double D_x0_5_1;
    double D_x0_5_2;
    double D_x0_5_3;
    double D_x0_5_4;
    double D_x0_5_5;
    double D_x0_5_6;
    double D_x0_5_7;
    double D_x0_5_8;
    double D_x0_6_0;
    double D_x0_6_1;
    double D_x0_6_2;
    double D_x0_6_3;
    double D_x0_6_4;
    double D_x0_6_5;
    double D_x0_6_6;
    double D_x0_6_7;
    double D_x0_6_8;
    double D_x0_7_0;
    double D_x0_7_1;
    double D_x0_7_2;
    double D_x0_7_3;
    double D_x0_7_4;
    double D_x0_7_5;
    double D_x0_7_6;
    double D_x0_7_7;
    double D_x0_7_8;
    double D_x0_8_0;
    double D_x0_8_1;
    double D_x0_8_2;
    double D_x0_8_3;
    double D_x0_8_4;
    double D_x0_8_5;
    double D_x0_8_6;
    double D_x0_8_7;
    double D_x0_8_8;
    if (det0 > 0.0) {  /* det R > 0 */
        const double zt1 = 1.7320508075688772;
        const double zt2 = 1.0/nf2;
        const double zt3 = sqrt(zt2);
        const double zt15 = zt1*zt3;
        const double zt4 = -zt15;
        const double zt5 = 0.5*zt15*zt2;
        const double zt6 = R00*zt5;
        const double zt7 = R01*zt5;
        const double zt8 = R02*zt5;
        const double zt9 = R10*zt5;
        const double zt10 = R11*zt5;
        const double zt11 = R12*zt5;
        const double zt12 = R20*zt5;
        const double zt13 = R21*zt5;
        const double zt14 = R22*zt5;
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
        D_x0_0_0 = (double)NAN;
        D_x0_0_1 = (double)NAN;
        D_x0_0_2 = (double)NAN;
        D_x0_0_3 = (double)NAN;
        D_x0_0_4 = (double)NAN;
        D_x0_0_5 = (double)NAN;
        D_x0_0_6 = (double)NAN;
        D_x0_0_7 = (double)NAN;
        D_x0_0_8 = (double)NAN;
        D_x0_1_0 = (double)NAN;
        D_x0_1_1 = (double)NAN;
        D_x0_1_2 = (double)NAN;
        D_x0_1_3 = (double)NAN;
        D_x0_1_4 = (double)NAN;
        D_x0_1_5 = (double)NAN;
        D_x0_1_6 = (double)NAN;
        D_x0_1_7 = (double)NAN;
        D_x0_1_8 = (double)NAN;
        D_x0_2_0 = (double)NAN;
        D_x0_2_1 = (double)NAN;
        D_x0_2_2 = (double)NAN;
        D_x0_2_3 = (double)NAN;
        D_x0_2_4 = (double)NAN;
        D_x0_2_5 = (double)NAN;
        D_x0_2_6 = (double)NAN;
        D_x0_2_7 = (double)NAN;
        D_x0_2_8 = (double)NAN;
        D_x0_3_0 = (double)NAN;
        D_x0_3_1 = (double)NAN;
        D_x0_3_2 = (double)NAN;
        D_x0_3_3 = (double)NAN;
        D_x0_3_4 = (double)NAN;
        D_x0_3_5 = (double)NAN;
        D_x0_3_6 = (double)NAN;
        D_x0_3_7 = (double)NAN;
        D_x0_3_8 = (double)NAN;
        D_x0_4_0 = (double)NAN;
        D_x0_4_1 = (double)NAN;
        D_x0_4_2 = (double)NAN;
        D_x0_4_3 = (double)NAN;
        D_x0_4_4 = (double)NAN;
        D_x0_4_5 = (double)NAN;
        D_x0_4_6 = (double)NAN;
        D_x0_4_7 = (double)NAN;
        D_x0_4_8 = (double)NAN;
        D_x0_5_0 = (double)NAN;
        D_x0_5_1 = (double)NAN;
        D_x0_5_2 = (double)NAN;
        D_x0_5_3 = (double)NAN;
        D_x0_5_4 = (double)NAN;
        D_x0_5_5 = (double)NAN;
        D_x0_5_6 = (double)NAN;
        D_x0_5_7 = (double)NAN;
        D_x0_5_8 = (double)NAN;
        D_x0_6_0 = (double)NAN;
        D_x0_6_1 = (double)NAN;
        D_x0_6_2 = (double)NAN;
        D_x0_6_3 = (double)NAN;
        D_x0_6_4 = (double)NAN;
        D_x0_6_5 = (double)NAN;
        D_x0_6_6 = (double)NAN;
        D_x0_6_7 = (double)NAN;
        D_x0_6_8 = (double)NAN;
        D_x0_7_0 = (double)NAN;
        D_x0_7_1 = (double)NAN;
        D_x0_7_2 = (double)NAN;
        D_x0_7_3 = (double)NAN;
        D_x0_7_4 = (double)NAN;
        D_x0_7_5 = (double)NAN;
        D_x0_7_6 = (double)NAN;
        D_x0_7_7 = (double)NAN;
        D_x0_7_8 = (double)NAN;
        D_x0_8_0 = (double)NAN;
        D_x0_8_1 = (double)NAN;
        D_x0_8_2 = (double)NAN;
        D_x0_8_3 = (double)NAN;
        D_x0_8_4 = (double)NAN;
        D_x0_8_5 = (double)NAN;
        D_x0_8_6 = (double)NAN;
        D_x0_8_7 = (double)NAN;
        D_x0_8_8 = (double)NAN;
    }
    const double c0_0 = x0_4*x0_8 - x0_5*x0_7;
    const double c0_1 = x0_5*x0_6 - x0_3*x0_8;
    const double c0_2 = x0_3*x0_7 - x0_4*x0_6;
    const double c0_3 = x0_2*x0_7 - x0_1*x0_8;
    const double c0_4 = x0_0*x0_8 - x0_2*x0_6;
    const double c0_5 = x0_1*x0_6 - x0_0*x0_7;
    const double c0_6 = x0_1*x0_5 - x0_2*x0_4;
    const double c0_7 = x0_2*x0_3 - x0_0*x0_5;
    const double c0_8 = x0_0*x0_4 - x0_1*x0_3;
    const double D_c0_0_0 = D_x0_4_0*x0_8 + D_x0_8_0*x0_4 - D_x0_5_0*x0_7 - D_x0_7_0*x0_5;
    const double D_c0_0_1 = D_x0_4_1*x0_8 + D_x0_8_1*x0_4 - D_x0_5_1*x0_7 - D_x0_7_1*x0_5;
    const double D_c0_0_2 = D_x0_4_2*x0_8 + D_x0_8_2*x0_4 - D_x0_5_2*x0_7 - D_x0_7_2*x0_5;
    const double D_c0_0_3 = D_x0_4_3*x0_8 + D_x0_8_3*x0_4 - D_x0_5_3*x0_7 - D_x0_7_3*x0_5;
    const double D_c0_0_4 = D_x0_4_4*x0_8 + D_x0_8_4*x0_4 - D_x0_5_4*x0_7 - D_x0_7_4*x0_5;
    const double D_c0_0_5 = D_x0_4_5*x0_8 + D_x0_8_5*x0_4 - D_x0_5_5*x0_7 - D_x0_7_5*x0_5;
    const double D_c0_0_6 = D_x0_4_6*x0_8 + D_x0_8_6*x0_4 - D_x0_5_6*x0_7 - D_x0_7_6*x0_5;
    const double D_c0_0_7 = D_x0_4_7*x0_8 + D_x0_8_7*x0_4 - D_x0_5_7*x0_7 - D_x0_7_7*x0_5;
    const double D_c0_0_8 = D_x0_4_8*x0_8 + D_x0_8_8*x0_4 - D_x0_5_8*x0_7 - D_x0_7_8*x0_5;
    const double D_c0_1_0 = D_x0_5_0*x0_6 + D_x0_6_0*x0_5 - D_x0_3_0*x0_8 - D_x0_8_0*x0_3;
    const double D_c0_1_1 = D_x0_5_1*x0_6 + D_x0_6_1*x0_5 - D_x0_3_1*x0_8 - D_x0_8_1*x0_3;
    const double D_c0_1_2 = D_x0_5_2*x0_6 + D_x0_6_2*x0_5 - D_x0_3_2*x0_8 - D_x0_8_2*x0_3;
    const double D_c0_1_3 = D_x0_5_3*x0_6 + D_x0_6_3*x0_5 - D_x0_3_3*x0_8 - D_x0_8_3*x0_3;
    const double D_c0_1_4 = D_x0_5_4*x0_6 + D_x0_6_4*x0_5 - D_x0_3_4*x0_8 - D_x0_8_4*x0_3;
    const double D_c0_1_5 = D_x0_5_5*x0_6 + D_x0_6_5*x0_5 - D_x0_3_5*x0_8 - D_x0_8_5*x0_3;
    const double D_c0_1_6 = D_x0_5_6*x0_6 + D_x0_6_6*x0_5 - D_x0_3_6*x0_8 - D_x0_8_6*x0_3;
    const double D_c0_1_7 = D_x0_5_7*x0_6 + D_x0_6_7*x0_5 - D_x0_3_7*x0_8 - D_x0_8_7*x0_3;
    const double D_c0_1_8 = D_x0_5_8*x0_6 + D_x0_6_8*x0_5 - D_x0_3_8*x0_8 - D_x0_8_8*x0_3;
    const double D_c0_2_0 = D_x0_3_0*x0_7 + D_x0_7_0*x0_3 - D_x0_4_0*x0_6 - D_x0_6_0*x0_4;
    const double D_c0_2_1 = D_x0_3_1*x0_7 + D_x0_7_1*x0_3 - D_x0_4_1*x0_6 - D_x0_6_1*x0_4;
    const double D_c0_2_2 = D_x0_3_2*x0_7 + D_x0_7_2*x0_3 - D_x0_4_2*x0_6 - D_x0_6_2*x0_4;
    const double D_c0_2_3 = D_x0_3_3*x0_7 + D_x0_7_3*x0_3 - D_x0_4_3*x0_6 - D_x0_6_3*x0_4;
    const double D_c0_2_4 = D_x0_3_4*x0_7 + D_x0_7_4*x0_3 - D_x0_4_4*x0_6 - D_x0_6_4*x0_4;
    const double D_c0_2_5 = D_x0_3_5*x0_7 + D_x0_7_5*x0_3 - D_x0_4_5*x0_6 - D_x0_6_5*x0_4;
    const double D_c0_2_6 = D_x0_3_6*x0_7 + D_x0_7_6*x0_3 - D_x0_4_6*x0_6 - D_x0_6_6*x0_4;
    const double D_c0_2_7 = D_x0_3_7*x0_7 + D_x0_7_7*x0_3 - D_x0_4_7*x0_6 - D_x0_6_7*x0_4;
    const double D_c0_2_8 = D_x0_3_8*x0_7 + D_x0_7_8*x0_3 - D_x0_4_8*x0_6 - D_x0_6_8*x0_4;
    const double D_c0_3_0 = D_x0_2_0*x0_7 + D_x0_7_0*x0_2 - D_x0_1_0*x0_8 - D_x0_8_0*x0_1;
    const double D_c0_3_1 = D_x0_2_1*x0_7 + D_x0_7_1*x0_2 - D_x0_1_1*x0_8 - D_x0_8_1*x0_1;
    const double D_c0_3_2 = D_x0_2_2*x0_7 + D_x0_7_2*x0_2 - D_x0_1_2*x0_8 - D_x0_8_2*x0_1;
    const double D_c0_3_3 = D_x0_2_3*x0_7 + D_x0_7_3*x0_2 - D_x0_1_3*x0_8 - D_x0_8_3*x0_1;
    const double D_c0_3_4 = D_x0_2_4*x0_7 + D_x0_7_4*x0_2 - D_x0_1_4*x0_8 - D_x0_8_4*x0_1;
    const double D_c0_3_5 = D_x0_2_5*x0_7 + D_x0_7_5*x0_2 - D_x0_1_5*x0_8 - D_x0_8_5*x0_1;
    const double D_c0_3_6 = D_x0_2_6*x0_7 + D_x0_7_6*x0_2 - D_x0_1_6*x0_8 - D_x0_8_6*x0_1;
    const double D_c0_3_7 = D_x0_2_7*x0_7 + D_x0_7_7*x0_2 - D_x0_1_7*x0_8 - D_x0_8_7*x0_1;
    const double D_c0_3_8 = D_x0_2_8*x0_7 + D_x0_7_8*x0_2 - D_x0_1_8*x0_8 - D_x0_8_8*x0_1;
    const double D_c0_4_0 = D_x0_0_0*x0_8 + D_x0_8_0*x0_0 - D_x0_2_0*x0_6 - D_x0_6_0*x0_2;
    const double D_c0_4_1 = D_x0_0_1*x0_8 + D_x0_8_1*x0_0 - D_x0_2_1*x0_6 - D_x0_6_1*x0_2;
    const double D_c0_4_2 = D_x0_0_2*x0_8 + D_x0_8_2*x0_0 - D_x0_2_2*x0_6 - D_x0_6_2*x0_2;
    const double D_c0_4_3 = D_x0_0_3*x0_8 + D_x0_8_3*x0_0 - D_x0_2_3*x0_6 - D_x0_6_3*x0_2;
    const double D_c0_4_4 = D_x0_0_4*x0_8 + D_x0_8_4*x0_0 - D_x0_2_4*x0_6 - D_x0_6_4*x0_2;
    const double D_c0_4_5 = D_x0_0_5*x0_8 + D_x0_8_5*x0_0 - D_x0_2_5*x0_6 - D_x0_6_5*x0_2;
    const double D_c0_4_6 = D_x0_0_6*x0_8 + D_x0_8_6*x0_0 - D_x0_2_6*x0_6 - D_x0_6_6*x0_2;
    const double D_c0_4_7 = D_x0_0_7*x0_8 + D_x0_8_7*x0_0 - D_x0_2_7*x0_6 - D_x0_6_7*x0_2;
    const double D_c0_4_8 = D_x0_0_8*x0_8 + D_x0_8_8*x0_0 - D_x0_2_8*x0_6 - D_x0_6_8*x0_2;
    const double D_c0_5_0 = D_x0_1_0*x0_6 + D_x0_6_0*x0_1 - D_x0_0_0*x0_7 - D_x0_7_0*x0_0;
    const double D_c0_5_1 = D_x0_1_1*x0_6 + D_x0_6_1*x0_1 - D_x0_0_1*x0_7 - D_x0_7_1*x0_0;
    const double D_c0_5_2 = D_x0_1_2*x0_6 + D_x0_6_2*x0_1 - D_x0_0_2*x0_7 - D_x0_7_2*x0_0;
    const double D_c0_5_3 = D_x0_1_3*x0_6 + D_x0_6_3*x0_1 - D_x0_0_3*x0_7 - D_x0_7_3*x0_0;
    const double D_c0_5_4 = D_x0_1_4*x0_6 + D_x0_6_4*x0_1 - D_x0_0_4*x0_7 - D_x0_7_4*x0_0;
    const double D_c0_5_5 = D_x0_1_5*x0_6 + D_x0_6_5*x0_1 - D_x0_0_5*x0_7 - D_x0_7_5*x0_0;
    const double D_c0_5_6 = D_x0_1_6*x0_6 + D_x0_6_6*x0_1 - D_x0_0_6*x0_7 - D_x0_7_6*x0_0;
    const double D_c0_5_7 = D_x0_1_7*x0_6 + D_x0_6_7*x0_1 - D_x0_0_7*x0_7 - D_x0_7_7*x0_0;
    const double D_c0_5_8 = D_x0_1_8*x0_6 + D_x0_6_8*x0_1 - D_x0_0_8*x0_7 - D_x0_7_8*x0_0;
    const double D_c0_6_0 = D_x0_1_0*x0_5 + D_x0_5_0*x0_1 - D_x0_2_0*x0_4 - D_x0_4_0*x0_2;
    const double D_c0_6_1 = D_x0_1_1*x0_5 + D_x0_5_1*x0_1 - D_x0_2_1*x0_4 - D_x0_4_1*x0_2;
    const double D_c0_6_2 = D_x0_1_2*x0_5 + D_x0_5_2*x0_1 - D_x0_2_2*x0_4 - D_x0_4_2*x0_2;
    const double D_c0_6_3 = D_x0_1_3*x0_5 + D_x0_5_3*x0_1 - D_x0_2_3*x0_4 - D_x0_4_3*x0_2;
    const double D_c0_6_4 = D_x0_1_4*x0_5 + D_x0_5_4*x0_1 - D_x0_2_4*x0_4 - D_x0_4_4*x0_2;
    const double D_c0_6_5 = D_x0_1_5*x0_5 + D_x0_5_5*x0_1 - D_x0_2_5*x0_4 - D_x0_4_5*x0_2;
    const double D_c0_6_6 = D_x0_1_6*x0_5 + D_x0_5_6*x0_1 - D_x0_2_6*x0_4 - D_x0_4_6*x0_2;
    const double D_c0_6_7 = D_x0_1_7*x0_5 + D_x0_5_7*x0_1 - D_x0_2_7*x0_4 - D_x0_4_7*x0_2;
    const double D_c0_6_8 = D_x0_1_8*x0_5 + D_x0_5_8*x0_1 - D_x0_2_8*x0_4 - D_x0_4_8*x0_2;
    const double D_c0_7_0 = D_x0_2_0*x0_3 + D_x0_3_0*x0_2 - D_x0_0_0*x0_5 - D_x0_5_0*x0_0;
    const double D_c0_7_1 = D_x0_2_1*x0_3 + D_x0_3_1*x0_2 - D_x0_0_1*x0_5 - D_x0_5_1*x0_0;
    const double D_c0_7_2 = D_x0_2_2*x0_3 + D_x0_3_2*x0_2 - D_x0_0_2*x0_5 - D_x0_5_2*x0_0;
    const double D_c0_7_3 = D_x0_2_3*x0_3 + D_x0_3_3*x0_2 - D_x0_0_3*x0_5 - D_x0_5_3*x0_0;
    const double D_c0_7_4 = D_x0_2_4*x0_3 + D_x0_3_4*x0_2 - D_x0_0_4*x0_5 - D_x0_5_4*x0_0;
    const double D_c0_7_5 = D_x0_2_5*x0_3 + D_x0_3_5*x0_2 - D_x0_0_5*x0_5 - D_x0_5_5*x0_0;
    const double D_c0_7_6 = D_x0_2_6*x0_3 + D_x0_3_6*x0_2 - D_x0_0_6*x0_5 - D_x0_5_6*x0_0;
    const double D_c0_7_7 = D_x0_2_7*x0_3 + D_x0_3_7*x0_2 - D_x0_0_7*x0_5 - D_x0_5_7*x0_0;
    const double D_c0_7_8 = D_x0_2_8*x0_3 + D_x0_3_8*x0_2 - D_x0_0_8*x0_5 - D_x0_5_8*x0_0;
    const double D_c0_8_0 = D_x0_0_0*x0_4 + D_x0_4_0*x0_0 - D_x0_1_0*x0_3 - D_x0_3_0*x0_1;
    const double D_c0_8_1 = D_x0_0_1*x0_4 + D_x0_4_1*x0_0 - D_x0_1_1*x0_3 - D_x0_3_1*x0_1;
    const double D_c0_8_2 = D_x0_0_2*x0_4 + D_x0_4_2*x0_0 - D_x0_1_2*x0_3 - D_x0_3_2*x0_1;
    const double D_c0_8_3 = D_x0_0_3*x0_4 + D_x0_4_3*x0_0 - D_x0_1_3*x0_3 - D_x0_3_3*x0_1;
    const double D_c0_8_4 = D_x0_0_4*x0_4 + D_x0_4_4*x0_0 - D_x0_1_4*x0_3 - D_x0_3_4*x0_1;
    const double D_c0_8_5 = D_x0_0_5*x0_4 + D_x0_4_5*x0_0 - D_x0_1_5*x0_3 - D_x0_3_5*x0_1;
    const double D_c0_8_6 = D_x0_0_6*x0_4 + D_x0_4_6*x0_0 - D_x0_1_6*x0_3 - D_x0_3_6*x0_1;
    const double D_c0_8_7 = D_x0_0_7*x0_4 + D_x0_4_7*x0_0 - D_x0_1_7*x0_3 - D_x0_3_7*x0_1;
    const double D_c0_8_8 = D_x0_0_8*x0_4 + D_x0_4_8*x0_0 - D_x0_1_8*x0_3 - D_x0_3_8*x0_1;
    const double d0 = c0_0*x0_0 + c0_1*x0_1 + c0_2*x0_2;
    const double zt16 = 0.5/d0;
    const double zt17 = 0.5/(d0*d0);
    const double zt18 = c0_0*zt17;
    const double zt19 = c0_1*zt17;
    const double zt20 = c0_2*zt17;
    const double zt21 = c0_3*zt17;
    const double zt22 = c0_4*zt17;
    const double zt23 = c0_5*zt17;
    const double zt24 = c0_6*zt17;
    const double zt25 = c0_7*zt17;
    const double zt26 = c0_8*zt17;
    const double D_d0_0 = D_c0_0_0*x0_0 + D_c0_1_0*x0_1 + D_c0_2_0*x0_2 + D_x0_0_0*c0_0 + D_x0_1_0*c0_1 + D_x0_2_0*c0_2;
    const double D_d0_1 = D_c0_0_1*x0_0 + D_c0_1_1*x0_1 + D_c0_2_1*x0_2 + D_x0_0_1*c0_0 + D_x0_1_1*c0_1 + D_x0_2_1*c0_2;
    const double D_d0_2 = D_c0_0_2*x0_0 + D_c0_1_2*x0_1 + D_c0_2_2*x0_2 + D_x0_0_2*c0_0 + D_x0_1_2*c0_1 + D_x0_2_2*c0_2;
    const double D_d0_3 = D_c0_0_3*x0_0 + D_c0_1_3*x0_1 + D_c0_2_3*x0_2 + D_x0_0_3*c0_0 + D_x0_1_3*c0_1 + D_x0_2_3*c0_2;
    const double D_d0_4 = D_c0_0_4*x0_0 + D_c0_1_4*x0_1 + D_c0_2_4*x0_2 + D_x0_0_4*c0_0 + D_x0_1_4*c0_1 + D_x0_2_4*c0_2;
    const double D_d0_5 = D_c0_0_5*x0_0 + D_c0_1_5*x0_1 + D_c0_2_5*x0_2 + D_x0_0_5*c0_0 + D_x0_1_5*c0_1 + D_x0_2_5*c0_2;
    const double D_d0_6 = D_c0_0_6*x0_0 + D_c0_1_6*x0_1 + D_c0_2_6*x0_2 + D_x0_0_6*c0_0 + D_x0_1_6*c0_1 + D_x0_2_6*c0_2;
    const double D_d0_7 = D_c0_0_7*x0_0 + D_c0_1_7*x0_1 + D_c0_2_7*x0_2 + D_x0_0_7*c0_0 + D_x0_1_7*c0_1 + D_x0_2_7*c0_2;
    const double D_d0_8 = D_c0_0_8*x0_0 + D_c0_1_8*x0_1 + D_c0_2_8*x0_2 + D_x0_0_8*c0_0 + D_x0_1_8*c0_1 + D_x0_2_8*c0_2;
    const double x1_0 = c0_0*zt16 + 0.5*x0_0;
    const double x1_1 = c0_1*zt16 + 0.5*x0_1;
    const double x1_2 = c0_2*zt16 + 0.5*x0_2;
    const double x1_3 = c0_3*zt16 + 0.5*x0_3;
    const double x1_4 = c0_4*zt16 + 0.5*x0_4;
    const double x1_5 = c0_5*zt16 + 0.5*x0_5;
    const double x1_6 = c0_6*zt16 + 0.5*x0_6;
    const double x1_7 = c0_7*zt16 + 0.5*x0_7;
    const double x1_8 = c0_8*zt16 + 0.5*x0_8;
    const double D_x1_0_0 = D_c0_0_0*zt16 + 0.5*D_x0_0_0 - D_d0_0*zt18;
    const double D_x1_0_1 = D_c0_0_1*zt16 + 0.5*D_x0_0_1 - D_d0_1*zt18;
    const double D_x1_0_2 = D_c0_0_2*zt16 + 0.5*D_x0_0_2 - D_d0_2*zt18;
    const double D_x1_0_3 = D_c0_0_3*zt16 + 0.5*D_x0_0_3 - D_d0_3*zt18;
    const double D_x1_0_4 = D_c0_0_4*zt16 + 0.5*D_x0_0_4 - D_d0_4*zt18;
    const double D_x1_0_5 = D_c0_0_5*zt16 + 0.5*D_x0_0_5 - D_d0_5*zt18;
    const double D_x1_0_6 = D_c0_0_6*zt16 + 0.5*D_x0_0_6 - D_d0_6*zt18;
    const double D_x1_0_7 = D_c0_0_7*zt16 + 0.5*D_x0_0_7 - D_d0_7*zt18;
    const double D_x1_0_8 = D_c0_0_8*zt16 + 0.5*D_x0_0_8 - D_d0_8*zt18;
    const double D_x1_1_0 = D_c0_1_0*zt16 + 0.5*D_x0_1_0 - D_d0_0*zt19;
    const double D_x1_1_1 = D_c0_1_1*zt16 + 0.5*D_x0_1_1 - D_d0_1*zt19;
    const double D_x1_1_2 = D_c0_1_2*zt16 + 0.5*D_x0_1_2 - D_d0_2*zt19;
    const double D_x1_1_3 = D_c0_1_3*zt16 + 0.5*D_x0_1_3 - D_d0_3*zt19;
    const double D_x1_1_4 = D_c0_1_4*zt16 + 0.5*D_x0_1_4 - D_d0_4*zt19;
    const double D_x1_1_5 = D_c0_1_5*zt16 + 0.5*D_x0_1_5 - D_d0_5*zt19;
    const double D_x1_1_6 = D_c0_1_6*zt16 + 0.5*D_x0_1_6 - D_d0_6*zt19;
    const double D_x1_1_7 = D_c0_1_7*zt16 + 0.5*D_x0_1_7 - D_d0_7*zt19;
    const double D_x1_1_8 = D_c0_1_8*zt16 + 0.5*D_x0_1_8 - D_d0_8*zt19;
    const double D_x1_2_0 = D_c0_2_0*zt16 + 0.5*D_x0_2_0 - D_d0_0*zt20;
    const double D_x1_2_1 = D_c0_2_1*zt16 + 0.5*D_x0_2_1 - D_d0_1*zt20;
    const double D_x1_2_2 = D_c0_2_2*zt16 + 0.5*D_x0_2_2 - D_d0_2*zt20;
    const double D_x1_2_3 = D_c0_2_3*zt16 + 0.5*D_x0_2_3 - D_d0_3*zt20;
    const double D_x1_2_4 = D_c0_2_4*zt16 + 0.5*D_x0_2_4 - D_d0_4*zt20;
    const double D_x1_2_5 = D_c0_2_5*zt16 + 0.5*D_x0_2_5 - D_d0_5*zt20;
    const double D_x1_2_6 = D_c0_2_6*zt16 + 0.5*D_x0_2_6 - D_d0_6*zt20;
    const double D_x1_2_7 = D_c0_2_7*zt16 + 0.5*D_x0_2_7 - D_d0_7*zt20;
    const double D_x1_2_8 = D_c0_2_8*zt16 + 0.5*D_x0_2_8 - D_d0_8*zt20;
    const double D_x1_3_0 = D_c0_3_0*zt16 + 0.5*D_x0_3_0 - D_d0_0*zt21;
    const double D_x1_3_1 = D_c0_3_1*zt16 + 0.5*D_x0_3_1 - D_d0_1*zt21;
    const double D_x1_3_2 = D_c0_3_2*zt16 + 0.5*D_x0_3_2 - D_d0_2*zt21;
    const double D_x1_3_3 = D_c0_3_3*zt16 + 0.5*D_x0_3_3 - D_d0_3*zt21;
    const double D_x1_3_4 = D_c0_3_4*zt16 + 0.5*D_x0_3_4 - D_d0_4*zt21;
    const double D_x1_3_5 = D_c0_3_5*zt16 + 0.5*D_x0_3_5 - D_d0_5*zt21;
    const double D_x1_3_6 = D_c0_3_6*zt16 + 0.5*D_x0_3_6 - D_d0_6*zt21;
    const double D_x1_3_7 = D_c0_3_7*zt16 + 0.5*D_x0_3_7 - D_d0_7*zt21;
    const double D_x1_3_8 = D_c0_3_8*zt16 + 0.5*D_x0_3_8 - D_d0_8*zt21;
    const double D_x1_4_0 = D_c0_4_0*zt16 + 0.5*D_x0_4_0 - D_d0_0*zt22;
    const double D_x1_4_1 = D_c0_4_1*zt16 + 0.5*D_x0_4_1 - D_d0_1*zt22;
    const double D_x1_4_2 = D_c0_4_2*zt16 + 0.5*D_x0_4_2 - D_d0_2*zt22;
    const double D_x1_4_3 = D_c0_4_3*zt16 + 0.5*D_x0_4_3 - D_d0_3*zt22;
    const double D_x1_4_4 = D_c0_4_4*zt16 + 0.5*D_x0_4_4 - D_d0_4*zt22;
    const double D_x1_4_5 = D_c0_4_5*zt16 + 0.5*D_x0_4_5 - D_d0_5*zt22;
    const double D_x1_4_6 = D_c0_4_6*zt16 + 0.5*D_x0_4_6 - D_d0_6*zt22;
    const double D_x1_4_7 = D_c0_4_7*zt16 + 0.5*D_x0_4_7 - D_d0_7*zt22;
    const double D_x1_4_8 = D_c0_4_8*zt16 + 0.5*D_x0_4_8 - D_d0_8*zt22;
    const double D_x1_5_0 = D_c0_5_0*zt16 + 0.5*D_x0_5_0 - D_d0_0*zt23;
    const double D_x1_5_1 = D_c0_5_1*zt16 + 0.5*D_x0_5_1 - D_d0_1*zt23;
    const double D_x1_5_2 = D_c0_5_2*zt16 + 0.5*D_x0_5_2 - D_d0_2*zt23;
    const double D_x1_5_3 = D_c0_5_3*zt16 + 0.5*D_x0_5_3 - D_d0_3*zt23;
    const double D_x1_5_4 = D_c0_5_4*zt16 + 0.5*D_x0_5_4 - D_d0_4*zt23;
    const double D_x1_5_5 = D_c0_5_5*zt16 + 0.5*D_x0_5_5 - D_d0_5*zt23;
    const double D_x1_5_6 = D_c0_5_6*zt16 + 0.5*D_x0_5_6 - D_d0_6*zt23;
    const double D_x1_5_7 = D_c0_5_7*zt16 + 0.5*D_x0_5_7 - D_d0_7*zt23;
    const double D_x1_5_8 = D_c0_5_8*zt16 + 0.5*D_x0_5_8 - D_d0_8*zt23;
    const double D_x1_6_0 = D_c0_6_0*zt16 + 0.5*D_x0_6_0 - D_d0_0*zt24;
    const double D_x1_6_1 = D_c0_6_1*zt16 + 0.5*D_x0_6_1 - D_d0_1*zt24;
    const double D_x1_6_2 = D_c0_6_2*zt16 + 0.5*D_x0_6_2 - D_d0_2*zt24;
    const double D_x1_6_3 = D_c0_6_3*zt16 + 0.5*D_x0_6_3 - D_d0_3*zt24;
    const double D_x1_6_4 = D_c0_6_4*zt16 + 0.5*D_x0_6_4 - D_d0_4*zt24;
    const double D_x1_6_5 = D_c0_6_5*zt16 + 0.5*D_x0_6_5 - D_d0_5*zt24;
    const double D_x1_6_6 = D_c0_6_6*zt16 + 0.5*D_x0_6_6 - D_d0_6*zt24;
    const double D_x1_6_7 = D_c0_6_7*zt16 + 0.5*D_x0_6_7 - D_d0_7*zt24;
    const double D_x1_6_8 = D_c0_6_8*zt16 + 0.5*D_x0_6_8 - D_d0_8*zt24;
    const double D_x1_7_0 = D_c0_7_0*zt16 + 0.5*D_x0_7_0 - D_d0_0*zt25;
    const double D_x1_7_1 = D_c0_7_1*zt16 + 0.5*D_x0_7_1 - D_d0_1*zt25;
    const double D_x1_7_2 = D_c0_7_2*zt16 + 0.5*D_x0_7_2 - D_d0_2*zt25;
    const double D_x1_7_3 = D_c0_7_3*zt16 + 0.5*D_x0_7_3 - D_d0_3*zt25;
    const double D_x1_7_4 = D_c0_7_4*zt16 + 0.5*D_x0_7_4 - D_d0_4*zt25;
    const double D_x1_7_5 = D_c0_7_5*zt16 + 0.5*D_x0_7_5 - D_d0_5*zt25;
    const double D_x1_7_6 = D_c0_7_6*zt16 + 0.5*D_x0_7_6 - D_d0_6*zt25;
    const double D_x1_7_7 = D_c0_7_7*zt16 + 0.5*D_x0_7_7 - D_d0_7*zt25;
    const double D_x1_7_8 = D_c0_7_8*zt16 + 0.5*D_x0_7_8 - D_d0_8*zt25;
    const double D_x1_8_0 = D_c0_8_0*zt16 + 0.5*D_x0_8_0 - D_d0_0*zt26;
    const double D_x1_8_1 = D_c0_8_1*zt16 + 0.5*D_x0_8_1 - D_d0_1*zt26;
    const double D_x1_8_2 = D_c0_8_2*zt16 + 0.5*D_x0_8_2 - D_d0_2*zt26;
    const double D_x1_8_3 = D_c0_8_3*zt16 + 0.5*D_x0_8_3 - D_d0_3*zt26;
    const double D_x1_8_4 = D_c0_8_4*zt16 + 0.5*D_x0_8_4 - D_d0_4*zt26;
    const double D_x1_8_5 = D_c0_8_5*zt16 + 0.5*D_x0_8_5 - D_d0_5*zt26;
    const double D_x1_8_6 = D_c0_8_6*zt16 + 0.5*D_x0_8_6 - D_d0_6*zt26;
    const double D_x1_8_7 = D_c0_8_7*zt16 + 0.5*D_x0_8_7 - D_d0_7*zt26;
    const double D_x1_8_8 = D_c0_8_8*zt16 + 0.5*D_x0_8_8 - D_d0_8*zt26;
    const double c1_0 = x1_4*x1_8 - x1_5*x1_7;
    const double c1_1 = x1_5*x1_6 - x1_3*x1_8;
    const double c1_2 = x1_3*x1_7 - x1_4*x1_6;
    const double c1_3 = x1_2*x1_7 - x1_1*x1_8;
    const double c1_4 = x1_0*x1_8 - x1_2*x1_6;
    const double c1_5 = x1_1*x1_6 - x1_0*x1_7;
    const double c1_6 = x1_1*x1_5 - x1_2*x1_4;
    const double c1_7 = x1_2*x1_3 - x1_0*x1_5;
    const double c1_8 = x1_0*x1_4 - x1_1*x1_3;
    const double D_c1_0_0 = D_x1_4_0*x1_8 + D_x1_8_0*x1_4 - D_x1_5_0*x1_7 - D_x1_7_0*x1_5;
    const double D_c1_0_1 = D_x1_4_1*x1_8 + D_x1_8_1*x1_4 - D_x1_5_1*x1_7 - D_x1_7_1*x1_5;
    const double D_c1_0_2 = D_x1_4_2*x1_8 + D_x1_8_2*x1_4 - D_x1_5_2*x1_7 - D_x1_7_2*x1_5;
    const double D_c1_0_3 = D_x1_4_3*x1_8 + D_x1_8_3*x1_4 - D_x1_5_3*x1_7 - D_x1_7_3*x1_5;
    const double D_c1_0_4 = D_x1_4_4*x1_8 + D_x1_8_4*x1_4 - D_x1_5_4*x1_7 - D_x1_7_4*x1_5;
    const double D_c1_0_5 = D_x1_4_5*x1_8 + D_x1_8_5*x1_4 - D_x1_5_5*x1_7 - D_x1_7_5*x1_5;
    const double D_c1_0_6 = D_x1_4_6*x1_8 + D_x1_8_6*x1_4 - D_x1_5_6*x1_7 - D_x1_7_6*x1_5;
    const double D_c1_0_7 = D_x1_4_7*x1_8 + D_x1_8_7*x1_4 - D_x1_5_7*x1_7 - D_x1_7_7*x1_5;
    const double D_c1_0_8 = D_x1_4_8*x1_8 + D_x1_8_8*x1_4 - D_x1_5_8*x1_7 - D_x1_7_8*x1_5;
    const double D_c1_1_0 = D_x1_5_0*x1_6 + D_x1_6_0*x1_5 - D_x1_3_0*x1_8 - D_x1_8_0*x1_3;
    const double D_c1_1_1 = D_x1_5_1*x1_6 + D_x1_6_1*x1_5 - D_x1_3_1*x1_8 - D_x1_8_1*x1_3;
    const double D_c1_1_2 = D_x1_5_2*x1_6 + D_x1_6_2*x1_5 - D_x1_3_2*x1_8 - D_x1_8_2*x1_3;
    const double D_c1_1_3 = D_x1_5_3*x1_6 + D_x1_6_3*x1_5 - D_x1_3_3*x1_8 - D_x1_8_3*x1_3;
    const double D_c1_1_4 = D_x1_5_4*x1_6 + D_x1_6_4*x1_5 - D_x1_3_4*x1_8 - D_x1_8_4*x1_3;
    const double D_c1_1_5 = D_x1_5_5*x1_6 + D_x1_6_5*x1_5 - D_x1_3_5*x1_8 - D_x1_8_5*x1_3;
    const double D_c1_1_6 = D_x1_5_6*x1_6 + D_x1_6_6*x1_5 - D_x1_3_6*x1_8 - D_x1_8_6*x1_3;
    const double D_c1_1_7 = D_x1_5_7*x1_6 + D_x1_6_7*x1_5 - D_x1_3_7*x1_8 - D_x1_8_7*x1_3;
    const double D_c1_1_8 = D_x1_5_8*x1_6 + D_x1_6_8*x1_5 - D_x1_3_8*x1_8 - D_x1_8_8*x1_3;
    const double D_c1_2_0 = D_x1_3_0*x1_7 + D_x1_7_0*x1_3 - D_x1_4_0*x1_6 - D_x1_6_0*x1_4;
    const double D_c1_2_1 = D_x1_3_1*x1_7 + D_x1_7_1*x1_3 - D_x1_4_1*x1_6 - D_x1_6_1*x1_4;
    const double D_c1_2_2 = D_x1_3_2*x1_7 + D_x1_7_2*x1_3 - D_x1_4_2*x1_6 - D_x1_6_2*x1_4;
    const double D_c1_2_3 = D_x1_3_3*x1_7 + D_x1_7_3*x1_3 - D_x1_4_3*x1_6 - D_x1_6_3*x1_4;
    const double D_c1_2_4 = D_x1_3_4*x1_7 + D_x1_7_4*x1_3 - D_x1_4_4*x1_6 - D_x1_6_4*x1_4;
    const double D_c1_2_5 = D_x1_3_5*x1_7 + D_x1_7_5*x1_3 - D_x1_4_5*x1_6 - D_x1_6_5*x1_4;
    const double D_c1_2_6 = D_x1_3_6*x1_7 + D_x1_7_6*x1_3 - D_x1_4_6*x1_6 - D_x1_6_6*x1_4;
    const double D_c1_2_7 = D_x1_3_7*x1_7 + D_x1_7_7*x1_3 - D_x1_4_7*x1_6 - D_x1_6_7*x1_4;
    const double D_c1_2_8 = D_x1_3_8*x1_7 + D_x1_7_8*x1_3 - D_x1_4_8*x1_6 - D_x1_6_8*x1_4;
    const double D_c1_3_0 = D_x1_2_0*x1_7 + D_x1_7_0*x1_2 - D_x1_1_0*x1_8 - D_x1_8_0*x1_1;
    const double D_c1_3_1 = D_x1_2_1*x1_7 + D_x1_7_1*x1_2 - D_x1_1_1*x1_8 - D_x1_8_1*x1_1;
    const double D_c1_3_2 = D_x1_2_2*x1_7 + D_x1_7_2*x1_2 - D_x1_1_2*x1_8 - D_x1_8_2*x1_1;
    const double D_c1_3_3 = D_x1_2_3*x1_7 + D_x1_7_3*x1_2 - D_x1_1_3*x1_8 - D_x1_8_3*x1_1;
    const double D_c1_3_4 = D_x1_2_4*x1_7 + D_x1_7_4*x1_2 - D_x1_1_4*x1_8 - D_x1_8_4*x1_1;
    const double D_c1_3_5 = D_x1_2_5*x1_7 + D_x1_7_5*x1_2 - D_x1_1_5*x1_8 - D_x1_8_5*x1_1;
    const double D_c1_3_6 = D_x1_2_6*x1_7 + D_x1_7_6*x1_2 - D_x1_1_6*x1_8 - D_x1_8_6*x1_1;
    const double D_c1_3_7 = D_x1_2_7*x1_7 + D_x1_7_7*x1_2 - D_x1_1_7*x1_8 - D_x1_8_7*x1_1;
    const double D_c1_3_8 = D_x1_2_8*x1_7 + D_x1_7_8*x1_2 - D_x1_1_8*x1_8 - D_x1_8_8*x1_1;
    const double D_c1_4_0 = D_x1_0_0*x1_8 + D_x1_8_0*x1_0 - D_x1_2_0*x1_6 - D_x1_6_0*x1_2;
    const double D_c1_4_1 = D_x1_0_1*x1_8 + D_x1_8_1*x1_0 - D_x1_2_1*x1_6 - D_x1_6_1*x1_2;
    const double D_c1_4_2 = D_x1_0_2*x1_8 + D_x1_8_2*x1_0 - D_x1_2_2*x1_6 - D_x1_6_2*x1_2;
    const double D_c1_4_3 = D_x1_0_3*x1_8 + D_x1_8_3*x1_0 - D_x1_2_3*x1_6 - D_x1_6_3*x1_2;
    const double D_c1_4_4 = D_x1_0_4*x1_8 + D_x1_8_4*x1_0 - D_x1_2_4*x1_6 - D_x1_6_4*x1_2;
    const double D_c1_4_5 = D_x1_0_5*x1_8 + D_x1_8_5*x1_0 - D_x1_2_5*x1_6 - D_x1_6_5*x1_2;
    const double D_c1_4_6 = D_x1_0_6*x1_8 + D_x1_8_6*x1_0 - D_x1_2_6*x1_6 - D_x1_6_6*x1_2;
    const double D_c1_4_7 = D_x1_0_7*x1_8 + D_x1_8_7*x1_0 - D_x1_2_7*x1_6 - D_x1_6_7*x1_2;
    const double D_c1_4_8 = D_x1_0_8*x1_8 + D_x1_8_8*x1_0 - D_x1_2_8*x1_6 - D_x1_6_8*x1_2;
    const double D_c1_5_0 = D_x1_1_0*x1_6 + D_x1_6_0*x1_1 - D_x1_0_0*x1_7 - D_x1_7_0*x1_0;
    const double D_c1_5_1 = D_x1_1_1*x1_6 + D_x1_6_1*x1_1 - D_x1_0_1*x1_7 - D_x1_7_1*x1_0;
    const double D_c1_5_2 = D_x1_1_2*x1_6 + D_x1_6_2*x1_1 - D_x1_0_2*x1_7 - D_x1_7_2*x1_0;
    const double D_c1_5_3 = D_x1_1_3*x1_6 + D_x1_6_3*x1_1 - D_x1_0_3*x1_7 - D_x1_7_3*x1_0;
    const double D_c1_5_4 = D_x1_1_4*x1_6 + D_x1_6_4*x1_1 - D_x1_0_4*x1_7 - D_x1_7_4*x1_0;
    const double D_c1_5_5 = D_x1_1_5*x1_6 + D_x1_6_5*x1_1 - D_x1_0_5*x1_7 - D_x1_7_5*x1_0;
    const double D_c1_5_6 = D_x1_1_6*x1_6 + D_x1_6_6*x1_1 - D_x1_0_6*x1_7 - D_x1_7_6*x1_0;
    const double D_c1_5_7 = D_x1_1_7*x1_6 + D_x1_6_7*x1_1 - D_x1_0_7*x1_7 - D_x1_7_7*x1_0;
    const double D_c1_5_8 = D_x1_1_8*x1_6 + D_x1_6_8*x1_1 - D_x1_0_8*x1_7 - D_x1_7_8*x1_0;
    const double D_c1_6_0 = D_x1_1_0*x1_5 + D_x1_5_0*x1_1 - D_x1_2_0*x1_4 - D_x1_4_0*x1_2;
    const double D_c1_6_1 = D_x1_1_1*x1_5 + D_x1_5_1*x1_1 - D_x1_2_1*x1_4 - D_x1_4_1*x1_2;
    const double D_c1_6_2 = D_x1_1_2*x1_5 + D_x1_5_2*x1_1 - D_x1_2_2*x1_4 - D_x1_4_2*x1_2;
    const double D_c1_6_3 = D_x1_1_3*x1_5 + D_x1_5_3*x1_1 - D_x1_2_3*x1_4 - D_x1_4_3*x1_2;
    const double D_c1_6_4 = D_x1_1_4*x1_5 + D_x1_5_4*x1_1 - D_x1_2_4*x1_4 - D_x1_4_4*x1_2;
    const double D_c1_6_5 = D_x1_1_5*x1_5 + D_x1_5_5*x1_1 - D_x1_2_5*x1_4 - D_x1_4_5*x1_2;
    const double D_c1_6_6 = D_x1_1_6*x1_5 + D_x1_5_6*x1_1 - D_x1_2_6*x1_4 - D_x1_4_6*x1_2;
    const double D_c1_6_7 = D_x1_1_7*x1_5 + D_x1_5_7*x1_1 - D_x1_2_7*x1_4 - D_x1_4_7*x1_2;
    const double D_c1_6_8 = D_x1_1_8*x1_5 + D_x1_5_8*x1_1 - D_x1_2_8*x1_4 - D_x1_4_8*x1_2;
    const double D_c1_7_0 = D_x1_2_0*x1_3 + D_x1_3_0*x1_2 - D_x1_0_0*x1_5 - D_x1_5_0*x1_0;
    const double D_c1_7_1 = D_x1_2_1*x1_3 + D_x1_3_1*x1_2 - D_x1_0_1*x1_5 - D_x1_5_1*x1_0;
    const double D_c1_7_2 = D_x1_2_2*x1_3 + D_x1_3_2*x1_2 - D_x1_0_2*x1_5 - D_x1_5_2*x1_0;
    const double D_c1_7_3 = D_x1_2_3*x1_3 + D_x1_3_3*x1_2 - D_x1_0_3*x1_5 - D_x1_5_3*x1_0;
    const double D_c1_7_4 = D_x1_2_4*x1_3 + D_x1_3_4*x1_2 - D_x1_0_4*x1_5 - D_x1_5_4*x1_0;
    const double D_c1_7_5 = D_x1_2_5*x1_3 + D_x1_3_5*x1_2 - D_x1_0_5*x1_5 - D_x1_5_5*x1_0;
    const double D_c1_7_6 = D_x1_2_6*x1_3 + D_x1_3_6*x1_2 - D_x1_0_6*x1_5 - D_x1_5_6*x1_0;
    const double D_c1_7_7 = D_x1_2_7*x1_3 + D_x1_3_7*x1_2 - D_x1_0_7*x1_5 - D_x1_5_7*x1_0;
    const double D_c1_7_8 = D_x1_2_8*x1_3 + D_x1_3_8*x1_2 - D_x1_0_8*x1_5 - D_x1_5_8*x1_0;
    const double D_c1_8_0 = D_x1_0_0*x1_4 + D_x1_4_0*x1_0 - D_x1_1_0*x1_3 - D_x1_3_0*x1_1;
    const double D_c1_8_1 = D_x1_0_1*x1_4 + D_x1_4_1*x1_0 - D_x1_1_1*x1_3 - D_x1_3_1*x1_1;
    const double D_c1_8_2 = D_x1_0_2*x1_4 + D_x1_4_2*x1_0 - D_x1_1_2*x1_3 - D_x1_3_2*x1_1;
    const double D_c1_8_3 = D_x1_0_3*x1_4 + D_x1_4_3*x1_0 - D_x1_1_3*x1_3 - D_x1_3_3*x1_1;
    const double D_c1_8_4 = D_x1_0_4*x1_4 + D_x1_4_4*x1_0 - D_x1_1_4*x1_3 - D_x1_3_4*x1_1;
    const double D_c1_8_5 = D_x1_0_5*x1_4 + D_x1_4_5*x1_0 - D_x1_1_5*x1_3 - D_x1_3_5*x1_1;
    const double D_c1_8_6 = D_x1_0_6*x1_4 + D_x1_4_6*x1_0 - D_x1_1_6*x1_3 - D_x1_3_6*x1_1;
    const double D_c1_8_7 = D_x1_0_7*x1_4 + D_x1_4_7*x1_0 - D_x1_1_7*x1_3 - D_x1_3_7*x1_1;
    const double D_c1_8_8 = D_x1_0_8*x1_4 + D_x1_4_8*x1_0 - D_x1_1_8*x1_3 - D_x1_3_8*x1_1;
    const double d1 = c1_0*x1_0 + c1_1*x1_1 + c1_2*x1_2;
    const double zt27 = 0.5/d1;
    const double zt28 = 0.5/(d1*d1);
    const double zt29 = c1_0*zt28;
    const double zt30 = c1_1*zt28;
    const double zt31 = c1_2*zt28;
    const double zt32 = c1_3*zt28;
    const double zt33 = c1_4*zt28;
    const double zt34 = c1_5*zt28;
    const double zt35 = c1_6*zt28;
    const double zt36 = c1_7*zt28;
    const double zt37 = c1_8*zt28;
    const double D_d1_0 = D_c1_0_0*x1_0 + D_c1_1_0*x1_1 + D_c1_2_0*x1_2 + D_x1_0_0*c1_0 + D_x1_1_0*c1_1 + D_x1_2_0*c1_2;
    const double D_d1_1 = D_c1_0_1*x1_0 + D_c1_1_1*x1_1 + D_c1_2_1*x1_2 + D_x1_0_1*c1_0 + D_x1_1_1*c1_1 + D_x1_2_1*c1_2;
    const double D_d1_2 = D_c1_0_2*x1_0 + D_c1_1_2*x1_1 + D_c1_2_2*x1_2 + D_x1_0_2*c1_0 + D_x1_1_2*c1_1 + D_x1_2_2*c1_2;
    const double D_d1_3 = D_c1_0_3*x1_0 + D_c1_1_3*x1_1 + D_c1_2_3*x1_2 + D_x1_0_3*c1_0 + D_x1_1_3*c1_1 + D_x1_2_3*c1_2;
    const double D_d1_4 = D_c1_0_4*x1_0 + D_c1_1_4*x1_1 + D_c1_2_4*x1_2 + D_x1_0_4*c1_0 + D_x1_1_4*c1_1 + D_x1_2_4*c1_2;
    const double D_d1_5 = D_c1_0_5*x1_0 + D_c1_1_5*x1_1 + D_c1_2_5*x1_2 + D_x1_0_5*c1_0 + D_x1_1_5*c1_1 + D_x1_2_5*c1_2;
    const double D_d1_6 = D_c1_0_6*x1_0 + D_c1_1_6*x1_1 + D_c1_2_6*x1_2 + D_x1_0_6*c1_0 + D_x1_1_6*c1_1 + D_x1_2_6*c1_2;
    const double D_d1_7 = D_c1_0_7*x1_0 + D_c1_1_7*x1_1 + D_c1_2_7*x1_2 + D_x1_0_7*c1_0 + D_x1_1_7*c1_1 + D_x1_2_7*c1_2;
    const double D_d1_8 = D_c1_0_8*x1_0 + D_c1_1_8*x1_1 + D_c1_2_8*x1_2 + D_x1_0_8*c1_0 + D_x1_1_8*c1_1 + D_x1_2_8*c1_2;
    const double x2_0 = c1_0*zt27 + 0.5*x1_0;
    const double x2_1 = c1_1*zt27 + 0.5*x1_1;
    const double x2_2 = c1_2*zt27 + 0.5*x1_2;
    const double x2_3 = c1_3*zt27 + 0.5*x1_3;
    const double x2_4 = c1_4*zt27 + 0.5*x1_4;
    const double x2_5 = c1_5*zt27 + 0.5*x1_5;
    const double x2_6 = c1_6*zt27 + 0.5*x1_6;
    const double x2_7 = c1_7*zt27 + 0.5*x1_7;
    const double x2_8 = c1_8*zt27 + 0.5*x1_8;
    const double D_x2_0_0 = D_c1_0_0*zt27 + 0.5*D_x1_0_0 - D_d1_0*zt29;
    const double D_x2_0_1 = D_c1_0_1*zt27 + 0.5*D_x1_0_1 - D_d1_1*zt29;
    const double D_x2_0_2 = D_c1_0_2*zt27 + 0.5*D_x1_0_2 - D_d1_2*zt29;
    const double D_x2_0_3 = D_c1_0_3*zt27 + 0.5*D_x1_0_3 - D_d1_3*zt29;
    const double D_x2_0_4 = D_c1_0_4*zt27 + 0.5*D_x1_0_4 - D_d1_4*zt29;
    const double D_x2_0_5 = D_c1_0_5*zt27 + 0.5*D_x1_0_5 - D_d1_5*zt29;
    const double D_x2_0_6 = D_c1_0_6*zt27 + 0.5*D_x1_0_6 - D_d1_6*zt29;
    const double D_x2_0_7 = D_c1_0_7*zt27 + 0.5*D_x1_0_7 - D_d1_7*zt29;
    const double D_x2_0_8 = D_c1_0_8*zt27 + 0.5*D_x1_0_8 - D_d1_8*zt29;
    const double D_x2_1_0 = D_c1_1_0*zt27 + 0.5*D_x1_1_0 - D_d1_0*zt30;
    const double D_x2_1_1 = D_c1_1_1*zt27 + 0.5*D_x1_1_1 - D_d1_1*zt30;
    const double D_x2_1_2 = D_c1_1_2*zt27 + 0.5*D_x1_1_2 - D_d1_2*zt30;
    const double D_x2_1_3 = D_c1_1_3*zt27 + 0.5*D_x1_1_3 - D_d1_3*zt30;
    const double D_x2_1_4 = D_c1_1_4*zt27 + 0.5*D_x1_1_4 - D_d1_4*zt30;
    const double D_x2_1_5 = D_c1_1_5*zt27 + 0.5*D_x1_1_5 - D_d1_5*zt30;
    const double D_x2_1_6 = D_c1_1_6*zt27 + 0.5*D_x1_1_6 - D_d1_6*zt30;
    const double D_x2_1_7 = D_c1_1_7*zt27 + 0.5*D_x1_1_7 - D_d1_7*zt30;
    const double D_x2_1_8 = D_c1_1_8*zt27 + 0.5*D_x1_1_8 - D_d1_8*zt30;
    const double D_x2_2_0 = D_c1_2_0*zt27 + 0.5*D_x1_2_0 - D_d1_0*zt31;
    const double D_x2_2_1 = D_c1_2_1*zt27 + 0.5*D_x1_2_1 - D_d1_1*zt31;
    const double D_x2_2_2 = D_c1_2_2*zt27 + 0.5*D_x1_2_2 - D_d1_2*zt31;
    const double D_x2_2_3 = D_c1_2_3*zt27 + 0.5*D_x1_2_3 - D_d1_3*zt31;
    const double D_x2_2_4 = D_c1_2_4*zt27 + 0.5*D_x1_2_4 - D_d1_4*zt31;
    const double D_x2_2_5 = D_c1_2_5*zt27 + 0.5*D_x1_2_5 - D_d1_5*zt31;
    const double D_x2_2_6 = D_c1_2_6*zt27 + 0.5*D_x1_2_6 - D_d1_6*zt31;
    const double D_x2_2_7 = D_c1_2_7*zt27 + 0.5*D_x1_2_7 - D_d1_7*zt31;
    const double D_x2_2_8 = D_c1_2_8*zt27 + 0.5*D_x1_2_8 - D_d1_8*zt31;
    const double D_x2_3_0 = D_c1_3_0*zt27 + 0.5*D_x1_3_0 - D_d1_0*zt32;
    const double D_x2_3_1 = D_c1_3_1*zt27 + 0.5*D_x1_3_1 - D_d1_1*zt32;
    const double D_x2_3_2 = D_c1_3_2*zt27 + 0.5*D_x1_3_2 - D_d1_2*zt32;
    const double D_x2_3_3 = D_c1_3_3*zt27 + 0.5*D_x1_3_3 - D_d1_3*zt32;
    const double D_x2_3_4 = D_c1_3_4*zt27 + 0.5*D_x1_3_4 - D_d1_4*zt32;
    const double D_x2_3_5 = D_c1_3_5*zt27 + 0.5*D_x1_3_5 - D_d1_5*zt32;
    const double D_x2_3_6 = D_c1_3_6*zt27 + 0.5*D_x1_3_6 - D_d1_6*zt32;
    const double D_x2_3_7 = D_c1_3_7*zt27 + 0.5*D_x1_3_7 - D_d1_7*zt32;
    const double D_x2_3_8 = D_c1_3_8*zt27 + 0.5*D_x1_3_8 - D_d1_8*zt32;
    const double D_x2_4_0 = D_c1_4_0*zt27 + 0.5*D_x1_4_0 - D_d1_0*zt33;
    const double D_x2_4_1 = D_c1_4_1*zt27 + 0.5*D_x1_4_1 - D_d1_1*zt33;
    const double D_x2_4_2 = D_c1_4_2*zt27 + 0.5*D_x1_4_2 - D_d1_2*zt33;
    const double D_x2_4_3 = D_c1_4_3*zt27 + 0.5*D_x1_4_3 - D_d1_3*zt33;
    const double D_x2_4_4 = D_c1_4_4*zt27 + 0.5*D_x1_4_4 - D_d1_4*zt33;
    const double D_x2_4_5 = D_c1_4_5*zt27 + 0.5*D_x1_4_5 - D_d1_5*zt33;
    const double D_x2_4_6 = D_c1_4_6*zt27 + 0.5*D_x1_4_6 - D_d1_6*zt33;
    const double D_x2_4_7 = D_c1_4_7*zt27 + 0.5*D_x1_4_7 - D_d1_7*zt33;
    const double D_x2_4_8 = D_c1_4_8*zt27 + 0.5*D_x1_4_8 - D_d1_8*zt33;
    const double D_x2_5_0 = D_c1_5_0*zt27 + 0.5*D_x1_5_0 - D_d1_0*zt34;
    const double D_x2_5_1 = D_c1_5_1*zt27 + 0.5*D_x1_5_1 - D_d1_1*zt34;
    const double D_x2_5_2 = D_c1_5_2*zt27 + 0.5*D_x1_5_2 - D_d1_2*zt34;
    const double D_x2_5_3 = D_c1_5_3*zt27 + 0.5*D_x1_5_3 - D_d1_3*zt34;
    const double D_x2_5_4 = D_c1_5_4*zt27 + 0.5*D_x1_5_4 - D_d1_4*zt34;
    const double D_x2_5_5 = D_c1_5_5*zt27 + 0.5*D_x1_5_5 - D_d1_5*zt34;
    const double D_x2_5_6 = D_c1_5_6*zt27 + 0.5*D_x1_5_6 - D_d1_6*zt34;
    const double D_x2_5_7 = D_c1_5_7*zt27 + 0.5*D_x1_5_7 - D_d1_7*zt34;
    const double D_x2_5_8 = D_c1_5_8*zt27 + 0.5*D_x1_5_8 - D_d1_8*zt34;
    const double D_x2_6_0 = D_c1_6_0*zt27 + 0.5*D_x1_6_0 - D_d1_0*zt35;
    const double D_x2_6_1 = D_c1_6_1*zt27 + 0.5*D_x1_6_1 - D_d1_1*zt35;
    const double D_x2_6_2 = D_c1_6_2*zt27 + 0.5*D_x1_6_2 - D_d1_2*zt35;
    const double D_x2_6_3 = D_c1_6_3*zt27 + 0.5*D_x1_6_3 - D_d1_3*zt35;
    const double D_x2_6_4 = D_c1_6_4*zt27 + 0.5*D_x1_6_4 - D_d1_4*zt35;
    const double D_x2_6_5 = D_c1_6_5*zt27 + 0.5*D_x1_6_5 - D_d1_5*zt35;
    const double D_x2_6_6 = D_c1_6_6*zt27 + 0.5*D_x1_6_6 - D_d1_6*zt35;
    const double D_x2_6_7 = D_c1_6_7*zt27 + 0.5*D_x1_6_7 - D_d1_7*zt35;
    const double D_x2_6_8 = D_c1_6_8*zt27 + 0.5*D_x1_6_8 - D_d1_8*zt35;
    const double D_x2_7_0 = D_c1_7_0*zt27 + 0.5*D_x1_7_0 - D_d1_0*zt36;
    const double D_x2_7_1 = D_c1_7_1*zt27 + 0.5*D_x1_7_1 - D_d1_1*zt36;
    const double D_x2_7_2 = D_c1_7_2*zt27 + 0.5*D_x1_7_2 - D_d1_2*zt36;
    const double D_x2_7_3 = D_c1_7_3*zt27 + 0.5*D_x1_7_3 - D_d1_3*zt36;
    const double D_x2_7_4 = D_c1_7_4*zt27 + 0.5*D_x1_7_4 - D_d1_4*zt36;
    const double D_x2_7_5 = D_c1_7_5*zt27 + 0.5*D_x1_7_5 - D_d1_5*zt36;
    const double D_x2_7_6 = D_c1_7_6*zt27 + 0.5*D_x1_7_6 - D_d1_6*zt36;
    const double D_x2_7_7 = D_c1_7_7*zt27 + 0.5*D_x1_7_7 - D_d1_7*zt36;
    const double D_x2_7_8 = D_c1_7_8*zt27 + 0.5*D_x1_7_8 - D_d1_8*zt36;
    const double D_x2_8_0 = D_c1_8_0*zt27 + 0.5*D_x1_8_0 - D_d1_0*zt37;
    const double D_x2_8_1 = D_c1_8_1*zt27 + 0.5*D_x1_8_1 - D_d1_1*zt37;
    const double D_x2_8_2 = D_c1_8_2*zt27 + 0.5*D_x1_8_2 - D_d1_2*zt37;
    const double D_x2_8_3 = D_c1_8_3*zt27 + 0.5*D_x1_8_3 - D_d1_3*zt37;
    const double D_x2_8_4 = D_c1_8_4*zt27 + 0.5*D_x1_8_4 - D_d1_4*zt37;
    const double D_x2_8_5 = D_c1_8_5*zt27 + 0.5*D_x1_8_5 - D_d1_5*zt37;
    const double D_x2_8_6 = D_c1_8_6*zt27 + 0.5*D_x1_8_6 - D_d1_6*zt37;
    const double D_x2_8_7 = D_c1_8_7*zt27 + 0.5*D_x1_8_7 - D_d1_7*zt37;
    const double D_x2_8_8 = D_c1_8_8*zt27 + 0.5*D_x1_8_8 - D_d1_8*zt37;
    const double c2_0 = x2_4*x2_8 - x2_5*x2_7;
    const double c2_1 = x2_5*x2_6 - x2_3*x2_8;
    const double c2_2 = x2_3*x2_7 - x2_4*x2_6;
    const double c2_3 = x2_2*x2_7 - x2_1*x2_8;
    const double c2_4 = x2_0*x2_8 - x2_2*x2_6;
    const double c2_5 = x2_1*x2_6 - x2_0*x2_7;
    const double c2_6 = x2_1*x2_5 - x2_2*x2_4;
    const double c2_7 = x2_2*x2_3 - x2_0*x2_5;
    const double c2_8 = x2_0*x2_4 - x2_1*x2_3;
    const double D_c2_0_0 = D_x2_4_0*x2_8 + D_x2_8_0*x2_4 - D_x2_5_0*x2_7 - D_x2_7_0*x2_5;
    const double D_c2_0_1 = D_x2_4_1*x2_8 + D_x2_8_1*x2_4 - D_x2_5_1*x2_7 - D_x2_7_1*x2_5;
    const double D_c2_0_2 = D_x2_4_2*x2_8 + D_x2_8_2*x2_4 - D_x2_5_2*x2_7 - D_x2_7_2*x2_5;
    const double D_c2_0_3 = D_x2_4_3*x2_8 + D_x2_8_3*x2_4 - D_x2_5_3*x2_7 - D_x2_7_3*x2_5;
    const double D_c2_0_4 = D_x2_4_4*x2_8 + D_x2_8_4*x2_4 - D_x2_5_4*x2_7 - D_x2_7_4*x2_5;
    const double D_c2_0_5 = D_x2_4_5*x2_8 + D_x2_8_5*x2_4 - D_x2_5_5*x2_7 - D_x2_7_5*x2_5;
    const double D_c2_0_6 = D_x2_4_6*x2_8 + D_x2_8_6*x2_4 - D_x2_5_6*x2_7 - D_x2_7_6*x2_5;
    const double D_c2_0_7 = D_x2_4_7*x2_8 + D_x2_8_7*x2_4 - D_x2_5_7*x2_7 - D_x2_7_7*x2_5;
    const double D_c2_0_8 = D_x2_4_8*x2_8 + D_x2_8_8*x2_4 - D_x2_5_8*x2_7 - D_x2_7_8*x2_5;
    const double D_c2_1_0 = D_x2_5_0*x2_6 + D_x2_6_0*x2_5 - D_x2_3_0*x2_8 - D_x2_8_0*x2_3;
    const double D_c2_1_1 = D_x2_5_1*x2_6 + D_x2_6_1*x2_5 - D_x2_3_1*x2_8 - D_x2_8_1*x2_3;
    const double D_c2_1_2 = D_x2_5_2*x2_6 + D_x2_6_2*x2_5 - D_x2_3_2*x2_8 - D_x2_8_2*x2_3;
    const double D_c2_1_3 = D_x2_5_3*x2_6 + D_x2_6_3*x2_5 - D_x2_3_3*x2_8 - D_x2_8_3*x2_3;
    const double D_c2_1_4 = D_x2_5_4*x2_6 + D_x2_6_4*x2_5 - D_x2_3_4*x2_8 - D_x2_8_4*x2_3;
    const double D_c2_1_5 = D_x2_5_5*x2_6 + D_x2_6_5*x2_5 - D_x2_3_5*x2_8 - D_x2_8_5*x2_3;
    const double D_c2_1_6 = D_x2_5_6*x2_6 + D_x2_6_6*x2_5 - D_x2_3_6*x2_8 - D_x2_8_6*x2_3;
    const double D_c2_1_7 = D_x2_5_7*x2_6 + D_x2_6_7*x2_5 - D_x2_3_7*x2_8 - D_x2_8_7*x2_3;
    const double D_c2_1_8 = D_x2_5_8*x2_6 + D_x2_6_8*x2_5 - D_x2_3_8*x2_8 - D_x2_8_8*x2_3;
    const double D_c2_2_0 = D_x2_3_0*x2_7 + D_x2_7_0*x2_3 - D_x2_4_0*x2_6 - D_x2_6_0*x2_4;
    const double D_c2_2_1 = D_x2_3_1*x2_7 + D_x2_7_1*x2_3 - D_x2_4_1*x2_6 - D_x2_6_1*x2_4;
    const double D_c2_2_2 = D_x2_3_2*x2_7 + D_x2_7_2*x2_3 - D_x2_4_2*x2_6 - D_x2_6_2*x2_4;
    const double D_c2_2_3 = D_x2_3_3*x2_7 + D_x2_7_3*x2_3 - D_x2_4_3*x2_6 - D_x2_6_3*x2_4;
    const double D_c2_2_4 = D_x2_3_4*x2_7 + D_x2_7_4*x2_3 - D_x2_4_4*x2_6 - D_x2_6_4*x2_4;
    const double D_c2_2_5 = D_x2_3_5*x2_7 + D_x2_7_5*x2_3 - D_x2_4_5*x2_6 - D_x2_6_5*x2_4;
    const double D_c2_2_6 = D_x2_3_6*x2_7 + D_x2_7_6*x2_3 - D_x2_4_6*x2_6 - D_x2_6_6*x2_4;
    const double D_c2_2_7 = D_x2_3_7*x2_7 + D_x2_7_7*x2_3 - D_x2_4_7*x2_6 - D_x2_6_7*x2_4;
    const double D_c2_2_8 = D_x2_3_8*x2_7 + D_x2_7_8*x2_3 - D_x2_4_8*x2_6 - D_x2_6_8*x2_4;
    const double D_c2_3_0 = D_x2_2_0*x2_7 + D_x2_7_0*x2_2 - D_x2_1_0*x2_8 - D_x2_8_0*x2_1;
    const double D_c2_3_1 = D_x2_2_1*x2_7 + D_x2_7_1*x2_2 - D_x2_1_1*x2_8 - D_x2_8_1*x2_1;
    const double D_c2_3_2 = D_x2_2_2*x2_7 + D_x2_7_2*x2_2 - D_x2_1_2*x2_8 - D_x2_8_2*x2_1;
    const double D_c2_3_3 = D_x2_2_3*x2_7 + D_x2_7_3*x2_2 - D_x2_1_3*x2_8 - D_x2_8_3*x2_1;
    const double D_c2_3_4 = D_x2_2_4*x2_7 + D_x2_7_4*x2_2 - D_x2_1_4*x2_8 - D_x2_8_4*x2_1;
    const double D_c2_3_5 = D_x2_2_5*x2_7 + D_x2_7_5*x2_2 - D_x2_1_5*x2_8 - D_x2_8_5*x2_1;
    const double D_c2_3_6 = D_x2_2_6*x2_7 + D_x2_7_6*x2_2 - D_x2_1_6*x2_8 - D_x2_8_6*x2_1;
    const double D_c2_3_7 = D_x2_2_7*x2_7 + D_x2_7_7*x2_2 - D_x2_1_7*x2_8 - D_x2_8_7*x2_1;
    const double D_c2_3_8 = D_x2_2_8*x2_7 + D_x2_7_8*x2_2 - D_x2_1_8*x2_8 - D_x2_8_8*x2_1;
    const double D_c2_4_0 = D_x2_0_0*x2_8 + D_x2_8_0*x2_0 - D_x2_2_0*x2_6 - D_x2_6_0*x2_2;
    const double D_c2_4_1 = D_x2_0_1*x2_8 + D_x2_8_1*x2_0 - D_x2_2_1*x2_6 - D_x2_6_1*x2_2;
    const double D_c2_4_2 = D_x2_0_2*x2_8 + D_x2_8_2*x2_0 - D_x2_2_2*x2_6 - D_x2_6_2*x2_2;
    const double D_c2_4_3 = D_x2_0_3*x2_8 + D_x2_8_3*x2_0 - D_x2_2_3*x2_6 - D_x2_6_3*x2_2;
    const double D_c2_4_4 = D_x2_0_4*x2_8 + D_x2_8_4*x2_0 - D_x2_2_4*x2_6 - D_x2_6_4*x2_2;
    const double D_c2_4_5 = D_x2_0_5*x2_8 + D_x2_8_5*x2_0 - D_x2_2_5*x2_6 - D_x2_6_5*x2_2;
    const double D_c2_4_6 = D_x2_0_6*x2_8 + D_x2_8_6*x2_0 - D_x2_2_6*x2_6 - D_x2_6_6*x2_2;
    const double D_c2_4_7 = D_x2_0_7*x2_8 + D_x2_8_7*x2_0 - D_x2_2_7*x2_6 - D_x2_6_7*x2_2;
    const double D_c2_4_8 = D_x2_0_8*x2_8 + D_x2_8_8*x2_0 - D_x2_2_8*x2_6 - D_x2_6_8*x2_2;
    const double D_c2_5_0 = D_x2_1_0*x2_6 + D_x2_6_0*x2_1 - D_x2_0_0*x2_7 - D_x2_7_0*x2_0;
    const double D_c2_5_1 = D_x2_1_1*x2_6 + D_x2_6_1*x2_1 - D_x2_0_1*x2_7 - D_x2_7_1*x2_0;
    const double D_c2_5_2 = D_x2_1_2*x2_6 + D_x2_6_2*x2_1 - D_x2_0_2*x2_7 - D_x2_7_2*x2_0;
    const double D_c2_5_3 = D_x2_1_3*x2_6 + D_x2_6_3*x2_1 - D_x2_0_3*x2_7 - D_x2_7_3*x2_0;
    const double D_c2_5_4 = D_x2_1_4*x2_6 + D_x2_6_4*x2_1 - D_x2_0_4*x2_7 - D_x2_7_4*x2_0;
    const double D_c2_5_5 = D_x2_1_5*x2_6 + D_x2_6_5*x2_1 - D_x2_0_5*x2_7 - D_x2_7_5*x2_0;
    const double D_c2_5_6 = D_x2_1_6*x2_6 + D_x2_6_6*x2_1 - D_x2_0_6*x2_7 - D_x2_7_6*x2_0;
    const double D_c2_5_7 = D_x2_1_7*x2_6 + D_x2_6_7*x2_1 - D_x2_0_7*x2_7 - D_x2_7_7*x2_0;
    const double D_c2_5_8 = D_x2_1_8*x2_6 + D_x2_6_8*x2_1 - D_x2_0_8*x2_7 - D_x2_7_8*x2_0;
    const double D_c2_6_0 = D_x2_1_0*x2_5 + D_x2_5_0*x2_1 - D_x2_2_0*x2_4 - D_x2_4_0*x2_2;
    const double D_c2_6_1 = D_x2_1_1*x2_5 + D_x2_5_1*x2_1 - D_x2_2_1*x2_4 - D_x2_4_1*x2_2;
    const double D_c2_6_2 = D_x2_1_2*x2_5 + D_x2_5_2*x2_1 - D_x2_2_2*x2_4 - D_x2_4_2*x2_2;
    const double D_c2_6_3 = D_x2_1_3*x2_5 + D_x2_5_3*x2_1 - D_x2_2_3*x2_4 - D_x2_4_3*x2_2;
    const double D_c2_6_4 = D_x2_1_4*x2_5 + D_x2_5_4*x2_1 - D_x2_2_4*x2_4 - D_x2_4_4*x2_2;
    const double D_c2_6_5 = D_x2_1_5*x2_5 + D_x2_5_5*x2_1 - D_x2_2_5*x2_4 - D_x2_4_5*x2_2;
    const double D_c2_6_6 = D_x2_1_6*x2_5 + D_x2_5_6*x2_1 - D_x2_2_6*x2_4 - D_x2_4_6*x2_2;
    const double D_c2_6_7 = D_x2_1_7*x2_5 + D_x2_5_7*x2_1 - D_x2_2_7*x2_4 - D_x2_4_7*x2_2;
    const double D_c2_6_8 = D_x2_1_8*x2_5 + D_x2_5_8*x2_1 - D_x2_2_8*x2_4 - D_x2_4_8*x2_2;
    const double D_c2_7_0 = D_x2_2_0*x2_3 + D_x2_3_0*x2_2 - D_x2_0_0*x2_5 - D_x2_5_0*x2_0;
    const double D_c2_7_1 = D_x2_2_1*x2_3 + D_x2_3_1*x2_2 - D_x2_0_1*x2_5 - D_x2_5_1*x2_0;
    const double D_c2_7_2 = D_x2_2_2*x2_3 + D_x2_3_2*x2_2 - D_x2_0_2*x2_5 - D_x2_5_2*x2_0;
    const double D_c2_7_3 = D_x2_2_3*x2_3 + D_x2_3_3*x2_2 - D_x2_0_3*x2_5 - D_x2_5_3*x2_0;
    const double D_c2_7_4 = D_x2_2_4*x2_3 + D_x2_3_4*x2_2 - D_x2_0_4*x2_5 - D_x2_5_4*x2_0;
    const double D_c2_7_5 = D_x2_2_5*x2_3 + D_x2_3_5*x2_2 - D_x2_0_5*x2_5 - D_x2_5_5*x2_0;
    const double D_c2_7_6 = D_x2_2_6*x2_3 + D_x2_3_6*x2_2 - D_x2_0_6*x2_5 - D_x2_5_6*x2_0;
    const double D_c2_7_7 = D_x2_2_7*x2_3 + D_x2_3_7*x2_2 - D_x2_0_7*x2_5 - D_x2_5_7*x2_0;
    const double D_c2_7_8 = D_x2_2_8*x2_3 + D_x2_3_8*x2_2 - D_x2_0_8*x2_5 - D_x2_5_8*x2_0;
    const double D_c2_8_0 = D_x2_0_0*x2_4 + D_x2_4_0*x2_0 - D_x2_1_0*x2_3 - D_x2_3_0*x2_1;
    const double D_c2_8_1 = D_x2_0_1*x2_4 + D_x2_4_1*x2_0 - D_x2_1_1*x2_3 - D_x2_3_1*x2_1;
    const double D_c2_8_2 = D_x2_0_2*x2_4 + D_x2_4_2*x2_0 - D_x2_1_2*x2_3 - D_x2_3_2*x2_1;
    const double D_c2_8_3 = D_x2_0_3*x2_4 + D_x2_4_3*x2_0 - D_x2_1_3*x2_3 - D_x2_3_3*x2_1;
    const double D_c2_8_4 = D_x2_0_4*x2_4 + D_x2_4_4*x2_0 - D_x2_1_4*x2_3 - D_x2_3_4*x2_1;
    const double D_c2_8_5 = D_x2_0_5*x2_4 + D_x2_4_5*x2_0 - D_x2_1_5*x2_3 - D_x2_3_5*x2_1;
    const double D_c2_8_6 = D_x2_0_6*x2_4 + D_x2_4_6*x2_0 - D_x2_1_6*x2_3 - D_x2_3_6*x2_1;
    const double D_c2_8_7 = D_x2_0_7*x2_4 + D_x2_4_7*x2_0 - D_x2_1_7*x2_3 - D_x2_3_7*x2_1;
    const double D_c2_8_8 = D_x2_0_8*x2_4 + D_x2_4_8*x2_0 - D_x2_1_8*x2_3 - D_x2_3_8*x2_1;
    const double d2 = c2_0*x2_0 + c2_1*x2_1 + c2_2*x2_2;
    const double zt38 = 0.5/d2;
    const double zt39 = 0.5/(d2*d2);
    const double zt40 = c2_0*zt39;
    const double zt41 = c2_1*zt39;
    const double zt42 = c2_2*zt39;
    const double zt43 = c2_3*zt39;
    const double zt44 = c2_4*zt39;
    const double zt45 = c2_5*zt39;
    const double zt46 = c2_6*zt39;
    const double zt47 = c2_7*zt39;
    const double zt48 = c2_8*zt39;
    const double D_d2_0 = D_c2_0_0*x2_0 + D_c2_1_0*x2_1 + D_c2_2_0*x2_2 + D_x2_0_0*c2_0 + D_x2_1_0*c2_1 + D_x2_2_0*c2_2;
    const double D_d2_1 = D_c2_0_1*x2_0 + D_c2_1_1*x2_1 + D_c2_2_1*x2_2 + D_x2_0_1*c2_0 + D_x2_1_1*c2_1 + D_x2_2_1*c2_2;
    const double D_d2_2 = D_c2_0_2*x2_0 + D_c2_1_2*x2_1 + D_c2_2_2*x2_2 + D_x2_0_2*c2_0 + D_x2_1_2*c2_1 + D_x2_2_2*c2_2;
    const double D_d2_3 = D_c2_0_3*x2_0 + D_c2_1_3*x2_1 + D_c2_2_3*x2_2 + D_x2_0_3*c2_0 + D_x2_1_3*c2_1 + D_x2_2_3*c2_2;
    const double D_d2_4 = D_c2_0_4*x2_0 + D_c2_1_4*x2_1 + D_c2_2_4*x2_2 + D_x2_0_4*c2_0 + D_x2_1_4*c2_1 + D_x2_2_4*c2_2;
    const double D_d2_5 = D_c2_0_5*x2_0 + D_c2_1_5*x2_1 + D_c2_2_5*x2_2 + D_x2_0_5*c2_0 + D_x2_1_5*c2_1 + D_x2_2_5*c2_2;
    const double D_d2_6 = D_c2_0_6*x2_0 + D_c2_1_6*x2_1 + D_c2_2_6*x2_2 + D_x2_0_6*c2_0 + D_x2_1_6*c2_1 + D_x2_2_6*c2_2;
    const double D_d2_7 = D_c2_0_7*x2_0 + D_c2_1_7*x2_1 + D_c2_2_7*x2_2 + D_x2_0_7*c2_0 + D_x2_1_7*c2_1 + D_x2_2_7*c2_2;
    const double D_d2_8 = D_c2_0_8*x2_0 + D_c2_1_8*x2_1 + D_c2_2_8*x2_2 + D_x2_0_8*c2_0 + D_x2_1_8*c2_1 + D_x2_2_8*c2_2;
    const double x3_0 = c2_0*zt38 + 0.5*x2_0;
    const double x3_1 = c2_1*zt38 + 0.5*x2_1;
    const double x3_2 = c2_2*zt38 + 0.5*x2_2;
    const double x3_3 = c2_3*zt38 + 0.5*x2_3;
    const double x3_4 = c2_4*zt38 + 0.5*x2_4;
    const double x3_5 = c2_5*zt38 + 0.5*x2_5;
    const double x3_6 = c2_6*zt38 + 0.5*x2_6;
    const double x3_7 = c2_7*zt38 + 0.5*x2_7;
    const double x3_8 = c2_8*zt38 + 0.5*x2_8;
    const double D_x3_0_0 = D_c2_0_0*zt38 + 0.5*D_x2_0_0 - D_d2_0*zt40;
    const double D_x3_0_1 = D_c2_0_1*zt38 + 0.5*D_x2_0_1 - D_d2_1*zt40;
    const double D_x3_0_2 = D_c2_0_2*zt38 + 0.5*D_x2_0_2 - D_d2_2*zt40;
    const double D_x3_0_3 = D_c2_0_3*zt38 + 0.5*D_x2_0_3 - D_d2_3*zt40;
    const double D_x3_0_4 = D_c2_0_4*zt38 + 0.5*D_x2_0_4 - D_d2_4*zt40;
    const double D_x3_0_5 = D_c2_0_5*zt38 + 0.5*D_x2_0_5 - D_d2_5*zt40;
    const double D_x3_0_6 = D_c2_0_6*zt38 + 0.5*D_x2_0_6 - D_d2_6*zt40;
    const double D_x3_0_7 = D_c2_0_7*zt38 + 0.5*D_x2_0_7 - D_d2_7*zt40;
    const double D_x3_0_8 = D_c2_0_8*zt38 + 0.5*D_x2_0_8 - D_d2_8*zt40;
    const double D_x3_1_0 = D_c2_1_0*zt38 + 0.5*D_x2_1_0 - D_d2_0*zt41;
    const double D_x3_1_1 = D_c2_1_1*zt38 + 0.5*D_x2_1_1 - D_d2_1*zt41;
    const double D_x3_1_2 = D_c2_1_2*zt38 + 0.5*D_x2_1_2 - D_d2_2*zt41;
    const double D_x3_1_3 = D_c2_1_3*zt38 + 0.5*D_x2_1_3 - D_d2_3*zt41;
    const double D_x3_1_4 = D_c2_1_4*zt38 + 0.5*D_x2_1_4 - D_d2_4*zt41;
    const double D_x3_1_5 = D_c2_1_5*zt38 + 0.5*D_x2_1_5 - D_d2_5*zt41;
    const double D_x3_1_6 = D_c2_1_6*zt38 + 0.5*D_x2_1_6 - D_d2_6*zt41;
    const double D_x3_1_7 = D_c2_1_7*zt38 + 0.5*D_x2_1_7 - D_d2_7*zt41;
    const double D_x3_1_8 = D_c2_1_8*zt38 + 0.5*D_x2_1_8 - D_d2_8*zt41;
    const double D_x3_2_0 = D_c2_2_0*zt38 + 0.5*D_x2_2_0 - D_d2_0*zt42;
    const double D_x3_2_1 = D_c2_2_1*zt38 + 0.5*D_x2_2_1 - D_d2_1*zt42;
    const double D_x3_2_2 = D_c2_2_2*zt38 + 0.5*D_x2_2_2 - D_d2_2*zt42;
    const double D_x3_2_3 = D_c2_2_3*zt38 + 0.5*D_x2_2_3 - D_d2_3*zt42;
    const double D_x3_2_4 = D_c2_2_4*zt38 + 0.5*D_x2_2_4 - D_d2_4*zt42;
    const double D_x3_2_5 = D_c2_2_5*zt38 + 0.5*D_x2_2_5 - D_d2_5*zt42;
    const double D_x3_2_6 = D_c2_2_6*zt38 + 0.5*D_x2_2_6 - D_d2_6*zt42;
    const double D_x3_2_7 = D_c2_2_7*zt38 + 0.5*D_x2_2_7 - D_d2_7*zt42;
    const double D_x3_2_8 = D_c2_2_8*zt38 + 0.5*D_x2_2_8 - D_d2_8*zt42;
    const double D_x3_3_0 = D_c2_3_0*zt38 + 0.5*D_x2_3_0 - D_d2_0*zt43;
    const double D_x3_3_1 = D_c2_3_1*zt38 + 0.5*D_x2_3_1 - D_d2_1*zt43;
    const double D_x3_3_2 = D_c2_3_2*zt38 + 0.5*D_x2_3_2 - D_d2_2*zt43;
    const double D_x3_3_3 = D_c2_3_3*zt38 + 0.5*D_x2_3_3 - D_d2_3*zt43;
    const double D_x3_3_4 = D_c2_3_4*zt38 + 0.5*D_x2_3_4 - D_d2_4*zt43;
    const double D_x3_3_5 = D_c2_3_5*zt38 + 0.5*D_x2_3_5 - D_d2_5*zt43;
    const double D_x3_3_6 = D_c2_3_6*zt38 + 0.5*D_x2_3_6 - D_d2_6*zt43;
    const double D_x3_3_7 = D_c2_3_7*zt38 + 0.5*D_x2_3_7 - D_d2_7*zt43;
    const double D_x3_3_8 = D_c2_3_8*zt38 + 0.5*D_x2_3_8 - D_d2_8*zt43;
    const double D_x3_4_0 = D_c2_4_0*zt38 + 0.5*D_x2_4_0 - D_d2_0*zt44;
    const double D_x3_4_1 = D_c2_4_1*zt38 + 0.5*D_x2_4_1 - D_d2_1*zt44;
    const double D_x3_4_2 = D_c2_4_2*zt38 + 0.5*D_x2_4_2 - D_d2_2*zt44;
    const double D_x3_4_3 = D_c2_4_3*zt38 + 0.5*D_x2_4_3 - D_d2_3*zt44;
    const double D_x3_4_4 = D_c2_4_4*zt38 + 0.5*D_x2_4_4 - D_d2_4*zt44;
    const double D_x3_4_5 = D_c2_4_5*zt38 + 0.5*D_x2_4_5 - D_d2_5*zt44;
    const double D_x3_4_6 = D_c2_4_6*zt38 + 0.5*D_x2_4_6 - D_d2_6*zt44;
    const double D_x3_4_7 = D_c2_4_7*zt38 + 0.5*D_x2_4_7 - D_d2_7*zt44;
    const double D_x3_4_8 = D_c2_4_8*zt38 + 0.5*D_x2_4_8 - D_d2_8*zt44;
    const double D_x3_5_0 = D_c2_5_0*zt38 + 0.5*D_x2_5_0 - D_d2_0*zt45;
    const double D_x3_5_1 = D_c2_5_1*zt38 + 0.5*D_x2_5_1 - D_d2_1*zt45;
    const double D_x3_5_2 = D_c2_5_2*zt38 + 0.5*D_x2_5_2 - D_d2_2*zt45;
    const double D_x3_5_3 = D_c2_5_3*zt38 + 0.5*D_x2_5_3 - D_d2_3*zt45;
    const double D_x3_5_4 = D_c2_5_4*zt38 + 0.5*D_x2_5_4 - D_d2_4*zt45;
    const double D_x3_5_5 = D_c2_5_5*zt38 + 0.5*D_x2_5_5 - D_d2_5*zt45;
    const double D_x3_5_6 = D_c2_5_6*zt38 + 0.5*D_x2_5_6 - D_d2_6*zt45;
    const double D_x3_5_7 = D_c2_5_7*zt38 + 0.5*D_x2_5_7 - D_d2_7*zt45;
    const double D_x3_5_8 = D_c2_5_8*zt38 + 0.5*D_x2_5_8 - D_d2_8*zt45;
    const double D_x3_6_0 = D_c2_6_0*zt38 + 0.5*D_x2_6_0 - D_d2_0*zt46;
    const double D_x3_6_1 = D_c2_6_1*zt38 + 0.5*D_x2_6_1 - D_d2_1*zt46;
    const double D_x3_6_2 = D_c2_6_2*zt38 + 0.5*D_x2_6_2 - D_d2_2*zt46;
    const double D_x3_6_3 = D_c2_6_3*zt38 + 0.5*D_x2_6_3 - D_d2_3*zt46;
    const double D_x3_6_4 = D_c2_6_4*zt38 + 0.5*D_x2_6_4 - D_d2_4*zt46;
    const double D_x3_6_5 = D_c2_6_5*zt38 + 0.5*D_x2_6_5 - D_d2_5*zt46;
    const double D_x3_6_6 = D_c2_6_6*zt38 + 0.5*D_x2_6_6 - D_d2_6*zt46;
    const double D_x3_6_7 = D_c2_6_7*zt38 + 0.5*D_x2_6_7 - D_d2_7*zt46;
    const double D_x3_6_8 = D_c2_6_8*zt38 + 0.5*D_x2_6_8 - D_d2_8*zt46;
    const double D_x3_7_0 = D_c2_7_0*zt38 + 0.5*D_x2_7_0 - D_d2_0*zt47;
    const double D_x3_7_1 = D_c2_7_1*zt38 + 0.5*D_x2_7_1 - D_d2_1*zt47;
    const double D_x3_7_2 = D_c2_7_2*zt38 + 0.5*D_x2_7_2 - D_d2_2*zt47;
    const double D_x3_7_3 = D_c2_7_3*zt38 + 0.5*D_x2_7_3 - D_d2_3*zt47;
    const double D_x3_7_4 = D_c2_7_4*zt38 + 0.5*D_x2_7_4 - D_d2_4*zt47;
    const double D_x3_7_5 = D_c2_7_5*zt38 + 0.5*D_x2_7_5 - D_d2_5*zt47;
    const double D_x3_7_6 = D_c2_7_6*zt38 + 0.5*D_x2_7_6 - D_d2_6*zt47;
    const double D_x3_7_7 = D_c2_7_7*zt38 + 0.5*D_x2_7_7 - D_d2_7*zt47;
    const double D_x3_7_8 = D_c2_7_8*zt38 + 0.5*D_x2_7_8 - D_d2_8*zt47;
    const double D_x3_8_0 = D_c2_8_0*zt38 + 0.5*D_x2_8_0 - D_d2_0*zt48;
    const double D_x3_8_1 = D_c2_8_1*zt38 + 0.5*D_x2_8_1 - D_d2_1*zt48;
    const double D_x3_8_2 = D_c2_8_2*zt38 + 0.5*D_x2_8_2 - D_d2_2*zt48;
    const double D_x3_8_3 = D_c2_8_3*zt38 + 0.5*D_x2_8_3 - D_d2_3*zt48;
    const double D_x3_8_4 = D_c2_8_4*zt38 + 0.5*D_x2_8_4 - D_d2_4*zt48;
    const double D_x3_8_5 = D_c2_8_5*zt38 + 0.5*D_x2_8_5 - D_d2_5*zt48;
    const double D_x3_8_6 = D_c2_8_6*zt38 + 0.5*D_x2_8_6 - D_d2_6*zt48;
    const double D_x3_8_7 = D_c2_8_7*zt38 + 0.5*D_x2_8_7 - D_d2_7*zt48;
    const double D_x3_8_8 = D_c2_8_8*zt38 + 0.5*D_x2_8_8 - D_d2_8*zt48;
    const double c3_0 = x3_4*x3_8 - x3_5*x3_7;
    const double c3_1 = x3_5*x3_6 - x3_3*x3_8;
    const double c3_2 = x3_3*x3_7 - x3_4*x3_6;
    const double c3_3 = x3_2*x3_7 - x3_1*x3_8;
    const double c3_4 = x3_0*x3_8 - x3_2*x3_6;
    const double c3_5 = x3_1*x3_6 - x3_0*x3_7;
    const double c3_6 = x3_1*x3_5 - x3_2*x3_4;
    const double c3_7 = x3_2*x3_3 - x3_0*x3_5;
    const double c3_8 = x3_0*x3_4 - x3_1*x3_3;
    const double D_c3_0_0 = D_x3_4_0*x3_8 + D_x3_8_0*x3_4 - D_x3_5_0*x3_7 - D_x3_7_0*x3_5;
    const double D_c3_0_1 = D_x3_4_1*x3_8 + D_x3_8_1*x3_4 - D_x3_5_1*x3_7 - D_x3_7_1*x3_5;
    const double D_c3_0_2 = D_x3_4_2*x3_8 + D_x3_8_2*x3_4 - D_x3_5_2*x3_7 - D_x3_7_2*x3_5;
    const double D_c3_0_3 = D_x3_4_3*x3_8 + D_x3_8_3*x3_4 - D_x3_5_3*x3_7 - D_x3_7_3*x3_5;
    const double D_c3_0_4 = D_x3_4_4*x3_8 + D_x3_8_4*x3_4 - D_x3_5_4*x3_7 - D_x3_7_4*x3_5;
    const double D_c3_0_5 = D_x3_4_5*x3_8 + D_x3_8_5*x3_4 - D_x3_5_5*x3_7 - D_x3_7_5*x3_5;
    const double D_c3_0_6 = D_x3_4_6*x3_8 + D_x3_8_6*x3_4 - D_x3_5_6*x3_7 - D_x3_7_6*x3_5;
    const double D_c3_0_7 = D_x3_4_7*x3_8 + D_x3_8_7*x3_4 - D_x3_5_7*x3_7 - D_x3_7_7*x3_5;
    const double D_c3_0_8 = D_x3_4_8*x3_8 + D_x3_8_8*x3_4 - D_x3_5_8*x3_7 - D_x3_7_8*x3_5;
    const double D_c3_1_0 = D_x3_5_0*x3_6 + D_x3_6_0*x3_5 - D_x3_3_0*x3_8 - D_x3_8_0*x3_3;
    const double D_c3_1_1 = D_x3_5_1*x3_6 + D_x3_6_1*x3_5 - D_x3_3_1*x3_8 - D_x3_8_1*x3_3;
    const double D_c3_1_2 = D_x3_5_2*x3_6 + D_x3_6_2*x3_5 - D_x3_3_2*x3_8 - D_x3_8_2*x3_3;
    const double D_c3_1_3 = D_x3_5_3*x3_6 + D_x3_6_3*x3_5 - D_x3_3_3*x3_8 - D_x3_8_3*x3_3;
    const double D_c3_1_4 = D_x3_5_4*x3_6 + D_x3_6_4*x3_5 - D_x3_3_4*x3_8 - D_x3_8_4*x3_3;
    const double D_c3_1_5 = D_x3_5_5*x3_6 + D_x3_6_5*x3_5 - D_x3_3_5*x3_8 - D_x3_8_5*x3_3;
    const double D_c3_1_6 = D_x3_5_6*x3_6 + D_x3_6_6*x3_5 - D_x3_3_6*x3_8 - D_x3_8_6*x3_3;
    const double D_c3_1_7 = D_x3_5_7*x3_6 + D_x3_6_7*x3_5 - D_x3_3_7*x3_8 - D_x3_8_7*x3_3;
    const double D_c3_1_8 = D_x3_5_8*x3_6 + D_x3_6_8*x3_5 - D_x3_3_8*x3_8 - D_x3_8_8*x3_3;
    const double D_c3_2_0 = D_x3_3_0*x3_7 + D_x3_7_0*x3_3 - D_x3_4_0*x3_6 - D_x3_6_0*x3_4;
    const double D_c3_2_1 = D_x3_3_1*x3_7 + D_x3_7_1*x3_3 - D_x3_4_1*x3_6 - D_x3_6_1*x3_4;
    const double D_c3_2_2 = D_x3_3_2*x3_7 + D_x3_7_2*x3_3 - D_x3_4_2*x3_6 - D_x3_6_2*x3_4;
    const double D_c3_2_3 = D_x3_3_3*x3_7 + D_x3_7_3*x3_3 - D_x3_4_3*x3_6 - D_x3_6_3*x3_4;
    const double D_c3_2_4 = D_x3_3_4*x3_7 + D_x3_7_4*x3_3 - D_x3_4_4*x3_6 - D_x3_6_4*x3_4;
    const double D_c3_2_5 = D_x3_3_5*x3_7 + D_x3_7_5*x3_3 - D_x3_4_5*x3_6 - D_x3_6_5*x3_4;
    const double D_c3_2_6 = D_x3_3_6*x3_7 + D_x3_7_6*x3_3 - D_x3_4_6*x3_6 - D_x3_6_6*x3_4;
    const double D_c3_2_7 = D_x3_3_7*x3_7 + D_x3_7_7*x3_3 - D_x3_4_7*x3_6 - D_x3_6_7*x3_4;
    const double D_c3_2_8 = D_x3_3_8*x3_7 + D_x3_7_8*x3_3 - D_x3_4_8*x3_6 - D_x3_6_8*x3_4;
    const double D_c3_3_0 = D_x3_2_0*x3_7 + D_x3_7_0*x3_2 - D_x3_1_0*x3_8 - D_x3_8_0*x3_1;
    const double D_c3_3_1 = D_x3_2_1*x3_7 + D_x3_7_1*x3_2 - D_x3_1_1*x3_8 - D_x3_8_1*x3_1;
    const double D_c3_3_2 = D_x3_2_2*x3_7 + D_x3_7_2*x3_2 - D_x3_1_2*x3_8 - D_x3_8_2*x3_1;
    const double D_c3_3_3 = D_x3_2_3*x3_7 + D_x3_7_3*x3_2 - D_x3_1_3*x3_8 - D_x3_8_3*x3_1;
    const double D_c3_3_4 = D_x3_2_4*x3_7 + D_x3_7_4*x3_2 - D_x3_1_4*x3_8 - D_x3_8_4*x3_1;
    const double D_c3_3_5 = D_x3_2_5*x3_7 + D_x3_7_5*x3_2 - D_x3_1_5*x3_8 - D_x3_8_5*x3_1;
    const double D_c3_3_6 = D_x3_2_6*x3_7 + D_x3_7_6*x3_2 - D_x3_1_6*x3_8 - D_x3_8_6*x3_1;
    const double D_c3_3_7 = D_x3_2_7*x3_7 + D_x3_7_7*x3_2 - D_x3_1_7*x3_8 - D_x3_8_7*x3_1;
    const double D_c3_3_8 = D_x3_2_8*x3_7 + D_x3_7_8*x3_2 - D_x3_1_8*x3_8 - D_x3_8_8*x3_1;
    const double D_c3_4_0 = D_x3_0_0*x3_8 + D_x3_8_0*x3_0 - D_x3_2_0*x3_6 - D_x3_6_0*x3_2;
    const double D_c3_4_1 = D_x3_0_1*x3_8 + D_x3_8_1*x3_0 - D_x3_2_1*x3_6 - D_x3_6_1*x3_2;
    const double D_c3_4_2 = D_x3_0_2*x3_8 + D_x3_8_2*x3_0 - D_x3_2_2*x3_6 - D_x3_6_2*x3_2;
    const double D_c3_4_3 = D_x3_0_3*x3_8 + D_x3_8_3*x3_0 - D_x3_2_3*x3_6 - D_x3_6_3*x3_2;
    const double D_c3_4_4 = D_x3_0_4*x3_8 + D_x3_8_4*x3_0 - D_x3_2_4*x3_6 - D_x3_6_4*x3_2;
    const double D_c3_4_5 = D_x3_0_5*x3_8 + D_x3_8_5*x3_0 - D_x3_2_5*x3_6 - D_x3_6_5*x3_2;
    const double D_c3_4_6 = D_x3_0_6*x3_8 + D_x3_8_6*x3_0 - D_x3_2_6*x3_6 - D_x3_6_6*x3_2;
    const double D_c3_4_7 = D_x3_0_7*x3_8 + D_x3_8_7*x3_0 - D_x3_2_7*x3_6 - D_x3_6_7*x3_2;
    const double D_c3_4_8 = D_x3_0_8*x3_8 + D_x3_8_8*x3_0 - D_x3_2_8*x3_6 - D_x3_6_8*x3_2;
    const double D_c3_5_0 = D_x3_1_0*x3_6 + D_x3_6_0*x3_1 - D_x3_0_0*x3_7 - D_x3_7_0*x3_0;
    const double D_c3_5_1 = D_x3_1_1*x3_6 + D_x3_6_1*x3_1 - D_x3_0_1*x3_7 - D_x3_7_1*x3_0;
    const double D_c3_5_2 = D_x3_1_2*x3_6 + D_x3_6_2*x3_1 - D_x3_0_2*x3_7 - D_x3_7_2*x3_0;
    const double D_c3_5_3 = D_x3_1_3*x3_6 + D_x3_6_3*x3_1 - D_x3_0_3*x3_7 - D_x3_7_3*x3_0;
    const double D_c3_5_4 = D_x3_1_4*x3_6 + D_x3_6_4*x3_1 - D_x3_0_4*x3_7 - D_x3_7_4*x3_0;
    const double D_c3_5_5 = D_x3_1_5*x3_6 + D_x3_6_5*x3_1 - D_x3_0_5*x3_7 - D_x3_7_5*x3_0;
    const double D_c3_5_6 = D_x3_1_6*x3_6 + D_x3_6_6*x3_1 - D_x3_0_6*x3_7 - D_x3_7_6*x3_0;
    const double D_c3_5_7 = D_x3_1_7*x3_6 + D_x3_6_7*x3_1 - D_x3_0_7*x3_7 - D_x3_7_7*x3_0;
    const double D_c3_5_8 = D_x3_1_8*x3_6 + D_x3_6_8*x3_1 - D_x3_0_8*x3_7 - D_x3_7_8*x3_0;
    const double D_c3_6_0 = D_x3_1_0*x3_5 + D_x3_5_0*x3_1 - D_x3_2_0*x3_4 - D_x3_4_0*x3_2;
    const double D_c3_6_1 = D_x3_1_1*x3_5 + D_x3_5_1*x3_1 - D_x3_2_1*x3_4 - D_x3_4_1*x3_2;
    const double D_c3_6_2 = D_x3_1_2*x3_5 + D_x3_5_2*x3_1 - D_x3_2_2*x3_4 - D_x3_4_2*x3_2;
    const double D_c3_6_3 = D_x3_1_3*x3_5 + D_x3_5_3*x3_1 - D_x3_2_3*x3_4 - D_x3_4_3*x3_2;
    const double D_c3_6_4 = D_x3_1_4*x3_5 + D_x3_5_4*x3_1 - D_x3_2_4*x3_4 - D_x3_4_4*x3_2;
    const double D_c3_6_5 = D_x3_1_5*x3_5 + D_x3_5_5*x3_1 - D_x3_2_5*x3_4 - D_x3_4_5*x3_2;
    const double D_c3_6_6 = D_x3_1_6*x3_5 + D_x3_5_6*x3_1 - D_x3_2_6*x3_4 - D_x3_4_6*x3_2;
    const double D_c3_6_7 = D_x3_1_7*x3_5 + D_x3_5_7*x3_1 - D_x3_2_7*x3_4 - D_x3_4_7*x3_2;
    const double D_c3_6_8 = D_x3_1_8*x3_5 + D_x3_5_8*x3_1 - D_x3_2_8*x3_4 - D_x3_4_8*x3_2;
    const double D_c3_7_0 = D_x3_2_0*x3_3 + D_x3_3_0*x3_2 - D_x3_0_0*x3_5 - D_x3_5_0*x3_0;
    const double D_c3_7_1 = D_x3_2_1*x3_3 + D_x3_3_1*x3_2 - D_x3_0_1*x3_5 - D_x3_5_1*x3_0;
    const double D_c3_7_2 = D_x3_2_2*x3_3 + D_x3_3_2*x3_2 - D_x3_0_2*x3_5 - D_x3_5_2*x3_0;
    const double D_c3_7_3 = D_x3_2_3*x3_3 + D_x3_3_3*x3_2 - D_x3_0_3*x3_5 - D_x3_5_3*x3_0;
    const double D_c3_7_4 = D_x3_2_4*x3_3 + D_x3_3_4*x3_2 - D_x3_0_4*x3_5 - D_x3_5_4*x3_0;
    const double D_c3_7_5 = D_x3_2_5*x3_3 + D_x3_3_5*x3_2 - D_x3_0_5*x3_5 - D_x3_5_5*x3_0;
    const double D_c3_7_6 = D_x3_2_6*x3_3 + D_x3_3_6*x3_2 - D_x3_0_6*x3_5 - D_x3_5_6*x3_0;
    const double D_c3_7_7 = D_x3_2_7*x3_3 + D_x3_3_7*x3_2 - D_x3_0_7*x3_5 - D_x3_5_7*x3_0;
    const double D_c3_7_8 = D_x3_2_8*x3_3 + D_x3_3_8*x3_2 - D_x3_0_8*x3_5 - D_x3_5_8*x3_0;
    const double D_c3_8_0 = D_x3_0_0*x3_4 + D_x3_4_0*x3_0 - D_x3_1_0*x3_3 - D_x3_3_0*x3_1;
    const double D_c3_8_1 = D_x3_0_1*x3_4 + D_x3_4_1*x3_0 - D_x3_1_1*x3_3 - D_x3_3_1*x3_1;
    const double D_c3_8_2 = D_x3_0_2*x3_4 + D_x3_4_2*x3_0 - D_x3_1_2*x3_3 - D_x3_3_2*x3_1;
    const double D_c3_8_3 = D_x3_0_3*x3_4 + D_x3_4_3*x3_0 - D_x3_1_3*x3_3 - D_x3_3_3*x3_1;
    const double D_c3_8_4 = D_x3_0_4*x3_4 + D_x3_4_4*x3_0 - D_x3_1_4*x3_3 - D_x3_3_4*x3_1;
    const double D_c3_8_5 = D_x3_0_5*x3_4 + D_x3_4_5*x3_0 - D_x3_1_5*x3_3 - D_x3_3_5*x3_1;
    const double D_c3_8_6 = D_x3_0_6*x3_4 + D_x3_4_6*x3_0 - D_x3_1_6*x3_3 - D_x3_3_6*x3_1;
    const double D_c3_8_7 = D_x3_0_7*x3_4 + D_x3_4_7*x3_0 - D_x3_1_7*x3_3 - D_x3_3_7*x3_1;
    const double D_c3_8_8 = D_x3_0_8*x3_4 + D_x3_4_8*x3_0 - D_x3_1_8*x3_3 - D_x3_3_8*x3_1;
    const double d3 = c3_0*x3_0 + c3_1*x3_1 + c3_2*x3_2;
    const double zt49 = 0.5/d3;
    const double zt50 = 0.5/(d3*d3);
    const double zt51 = c3_0*zt50;
    const double zt52 = c3_1*zt50;
    const double zt53 = c3_2*zt50;
    const double zt54 = c3_3*zt50;
    const double zt55 = c3_4*zt50;
    const double zt56 = c3_5*zt50;
    const double zt57 = c3_6*zt50;
    const double zt58 = c3_7*zt50;
    const double zt59 = c3_8*zt50;
    const double D_d3_0 = D_c3_0_0*x3_0 + D_c3_1_0*x3_1 + D_c3_2_0*x3_2 + D_x3_0_0*c3_0 + D_x3_1_0*c3_1 + D_x3_2_0*c3_2;
    const double D_d3_1 = D_c3_0_1*x3_0 + D_c3_1_1*x3_1 + D_c3_2_1*x3_2 + D_x3_0_1*c3_0 + D_x3_1_1*c3_1 + D_x3_2_1*c3_2;
    const double D_d3_2 = D_c3_0_2*x3_0 + D_c3_1_2*x3_1 + D_c3_2_2*x3_2 + D_x3_0_2*c3_0 + D_x3_1_2*c3_1 + D_x3_2_2*c3_2;
    const double D_d3_3 = D_c3_0_3*x3_0 + D_c3_1_3*x3_1 + D_c3_2_3*x3_2 + D_x3_0_3*c3_0 + D_x3_1_3*c3_1 + D_x3_2_3*c3_2;
    const double D_d3_4 = D_c3_0_4*x3_0 + D_c3_1_4*x3_1 + D_c3_2_4*x3_2 + D_x3_0_4*c3_0 + D_x3_1_4*c3_1 + D_x3_2_4*c3_2;
    const double D_d3_5 = D_c3_0_5*x3_0 + D_c3_1_5*x3_1 + D_c3_2_5*x3_2 + D_x3_0_5*c3_0 + D_x3_1_5*c3_1 + D_x3_2_5*c3_2;
    const double D_d3_6 = D_c3_0_6*x3_0 + D_c3_1_6*x3_1 + D_c3_2_6*x3_2 + D_x3_0_6*c3_0 + D_x3_1_6*c3_1 + D_x3_2_6*c3_2;
    const double D_d3_7 = D_c3_0_7*x3_0 + D_c3_1_7*x3_1 + D_c3_2_7*x3_2 + D_x3_0_7*c3_0 + D_x3_1_7*c3_1 + D_x3_2_7*c3_2;
    const double D_d3_8 = D_c3_0_8*x3_0 + D_c3_1_8*x3_1 + D_c3_2_8*x3_2 + D_x3_0_8*c3_0 + D_x3_1_8*c3_1 + D_x3_2_8*c3_2;
    const double x4_0 = c3_0*zt49 + 0.5*x3_0;
    const double x4_1 = c3_1*zt49 + 0.5*x3_1;
    const double x4_2 = c3_2*zt49 + 0.5*x3_2;
    const double x4_3 = c3_3*zt49 + 0.5*x3_3;
    const double x4_4 = c3_4*zt49 + 0.5*x3_4;
    const double x4_5 = c3_5*zt49 + 0.5*x3_5;
    const double x4_6 = c3_6*zt49 + 0.5*x3_6;
    const double x4_7 = c3_7*zt49 + 0.5*x3_7;
    const double x4_8 = c3_8*zt49 + 0.5*x3_8;
    const double D_x4_0_0 = D_c3_0_0*zt49 + 0.5*D_x3_0_0 - D_d3_0*zt51;
    const double D_x4_0_1 = D_c3_0_1*zt49 + 0.5*D_x3_0_1 - D_d3_1*zt51;
    const double D_x4_0_2 = D_c3_0_2*zt49 + 0.5*D_x3_0_2 - D_d3_2*zt51;
    const double D_x4_0_3 = D_c3_0_3*zt49 + 0.5*D_x3_0_3 - D_d3_3*zt51;
    const double D_x4_0_4 = D_c3_0_4*zt49 + 0.5*D_x3_0_4 - D_d3_4*zt51;
    const double D_x4_0_5 = D_c3_0_5*zt49 + 0.5*D_x3_0_5 - D_d3_5*zt51;
    const double D_x4_0_6 = D_c3_0_6*zt49 + 0.5*D_x3_0_6 - D_d3_6*zt51;
    const double D_x4_0_7 = D_c3_0_7*zt49 + 0.5*D_x3_0_7 - D_d3_7*zt51;
    const double D_x4_0_8 = D_c3_0_8*zt49 + 0.5*D_x3_0_8 - D_d3_8*zt51;
    const double D_x4_1_0 = D_c3_1_0*zt49 + 0.5*D_x3_1_0 - D_d3_0*zt52;
    const double D_x4_1_1 = D_c3_1_1*zt49 + 0.5*D_x3_1_1 - D_d3_1*zt52;
    const double D_x4_1_2 = D_c3_1_2*zt49 + 0.5*D_x3_1_2 - D_d3_2*zt52;
    const double D_x4_1_3 = D_c3_1_3*zt49 + 0.5*D_x3_1_3 - D_d3_3*zt52;
    const double D_x4_1_4 = D_c3_1_4*zt49 + 0.5*D_x3_1_4 - D_d3_4*zt52;
    const double D_x4_1_5 = D_c3_1_5*zt49 + 0.5*D_x3_1_5 - D_d3_5*zt52;
    const double D_x4_1_6 = D_c3_1_6*zt49 + 0.5*D_x3_1_6 - D_d3_6*zt52;
    const double D_x4_1_7 = D_c3_1_7*zt49 + 0.5*D_x3_1_7 - D_d3_7*zt52;
    const double D_x4_1_8 = D_c3_1_8*zt49 + 0.5*D_x3_1_8 - D_d3_8*zt52;
    const double D_x4_2_0 = D_c3_2_0*zt49 + 0.5*D_x3_2_0 - D_d3_0*zt53;
    const double D_x4_2_1 = D_c3_2_1*zt49 + 0.5*D_x3_2_1 - D_d3_1*zt53;
    const double D_x4_2_2 = D_c3_2_2*zt49 + 0.5*D_x3_2_2 - D_d3_2*zt53;
    const double D_x4_2_3 = D_c3_2_3*zt49 + 0.5*D_x3_2_3 - D_d3_3*zt53;
    const double D_x4_2_4 = D_c3_2_4*zt49 + 0.5*D_x3_2_4 - D_d3_4*zt53;
    const double D_x4_2_5 = D_c3_2_5*zt49 + 0.5*D_x3_2_5 - D_d3_5*zt53;
    const double D_x4_2_6 = D_c3_2_6*zt49 + 0.5*D_x3_2_6 - D_d3_6*zt53;
    const double D_x4_2_7 = D_c3_2_7*zt49 + 0.5*D_x3_2_7 - D_d3_7*zt53;
    const double D_x4_2_8 = D_c3_2_8*zt49 + 0.5*D_x3_2_8 - D_d3_8*zt53;
    const double D_x4_3_0 = D_c3_3_0*zt49 + 0.5*D_x3_3_0 - D_d3_0*zt54;
    const double D_x4_3_1 = D_c3_3_1*zt49 + 0.5*D_x3_3_1 - D_d3_1*zt54;
    const double D_x4_3_2 = D_c3_3_2*zt49 + 0.5*D_x3_3_2 - D_d3_2*zt54;
    const double D_x4_3_3 = D_c3_3_3*zt49 + 0.5*D_x3_3_3 - D_d3_3*zt54;
    const double D_x4_3_4 = D_c3_3_4*zt49 + 0.5*D_x3_3_4 - D_d3_4*zt54;
    const double D_x4_3_5 = D_c3_3_5*zt49 + 0.5*D_x3_3_5 - D_d3_5*zt54;
    const double D_x4_3_6 = D_c3_3_6*zt49 + 0.5*D_x3_3_6 - D_d3_6*zt54;
    const double D_x4_3_7 = D_c3_3_7*zt49 + 0.5*D_x3_3_7 - D_d3_7*zt54;
    const double D_x4_3_8 = D_c3_3_8*zt49 + 0.5*D_x3_3_8 - D_d3_8*zt54;
    const double D_x4_4_0 = D_c3_4_0*zt49 + 0.5*D_x3_4_0 - D_d3_0*zt55;
    const double D_x4_4_1 = D_c3_4_1*zt49 + 0.5*D_x3_4_1 - D_d3_1*zt55;
    const double D_x4_4_2 = D_c3_4_2*zt49 + 0.5*D_x3_4_2 - D_d3_2*zt55;
    const double D_x4_4_3 = D_c3_4_3*zt49 + 0.5*D_x3_4_3 - D_d3_3*zt55;
    const double D_x4_4_4 = D_c3_4_4*zt49 + 0.5*D_x3_4_4 - D_d3_4*zt55;
    const double D_x4_4_5 = D_c3_4_5*zt49 + 0.5*D_x3_4_5 - D_d3_5*zt55;
    const double D_x4_4_6 = D_c3_4_6*zt49 + 0.5*D_x3_4_6 - D_d3_6*zt55;
    const double D_x4_4_7 = D_c3_4_7*zt49 + 0.5*D_x3_4_7 - D_d3_7*zt55;
    const double D_x4_4_8 = D_c3_4_8*zt49 + 0.5*D_x3_4_8 - D_d3_8*zt55;
    const double D_x4_5_0 = D_c3_5_0*zt49 + 0.5*D_x3_5_0 - D_d3_0*zt56;
    const double D_x4_5_1 = D_c3_5_1*zt49 + 0.5*D_x3_5_1 - D_d3_1*zt56;
    const double D_x4_5_2 = D_c3_5_2*zt49 + 0.5*D_x3_5_2 - D_d3_2*zt56;
    const double D_x4_5_3 = D_c3_5_3*zt49 + 0.5*D_x3_5_3 - D_d3_3*zt56;
    const double D_x4_5_4 = D_c3_5_4*zt49 + 0.5*D_x3_5_4 - D_d3_4*zt56;
    const double D_x4_5_5 = D_c3_5_5*zt49 + 0.5*D_x3_5_5 - D_d3_5*zt56;
    const double D_x4_5_6 = D_c3_5_6*zt49 + 0.5*D_x3_5_6 - D_d3_6*zt56;
    const double D_x4_5_7 = D_c3_5_7*zt49 + 0.5*D_x3_5_7 - D_d3_7*zt56;
    const double D_x4_5_8 = D_c3_5_8*zt49 + 0.5*D_x3_5_8 - D_d3_8*zt56;
    const double D_x4_6_0 = D_c3_6_0*zt49 + 0.5*D_x3_6_0 - D_d3_0*zt57;
    const double D_x4_6_1 = D_c3_6_1*zt49 + 0.5*D_x3_6_1 - D_d3_1*zt57;
    const double D_x4_6_2 = D_c3_6_2*zt49 + 0.5*D_x3_6_2 - D_d3_2*zt57;
    const double D_x4_6_3 = D_c3_6_3*zt49 + 0.5*D_x3_6_3 - D_d3_3*zt57;
    const double D_x4_6_4 = D_c3_6_4*zt49 + 0.5*D_x3_6_4 - D_d3_4*zt57;
    const double D_x4_6_5 = D_c3_6_5*zt49 + 0.5*D_x3_6_5 - D_d3_5*zt57;
    const double D_x4_6_6 = D_c3_6_6*zt49 + 0.5*D_x3_6_6 - D_d3_6*zt57;
    const double D_x4_6_7 = D_c3_6_7*zt49 + 0.5*D_x3_6_7 - D_d3_7*zt57;
    const double D_x4_6_8 = D_c3_6_8*zt49 + 0.5*D_x3_6_8 - D_d3_8*zt57;
    const double D_x4_7_0 = D_c3_7_0*zt49 + 0.5*D_x3_7_0 - D_d3_0*zt58;
    const double D_x4_7_1 = D_c3_7_1*zt49 + 0.5*D_x3_7_1 - D_d3_1*zt58;
    const double D_x4_7_2 = D_c3_7_2*zt49 + 0.5*D_x3_7_2 - D_d3_2*zt58;
    const double D_x4_7_3 = D_c3_7_3*zt49 + 0.5*D_x3_7_3 - D_d3_3*zt58;
    const double D_x4_7_4 = D_c3_7_4*zt49 + 0.5*D_x3_7_4 - D_d3_4*zt58;
    const double D_x4_7_5 = D_c3_7_5*zt49 + 0.5*D_x3_7_5 - D_d3_5*zt58;
    const double D_x4_7_6 = D_c3_7_6*zt49 + 0.5*D_x3_7_6 - D_d3_6*zt58;
    const double D_x4_7_7 = D_c3_7_7*zt49 + 0.5*D_x3_7_7 - D_d3_7*zt58;
    const double D_x4_7_8 = D_c3_7_8*zt49 + 0.5*D_x3_7_8 - D_d3_8*zt58;
    const double D_x4_8_0 = D_c3_8_0*zt49 + 0.5*D_x3_8_0 - D_d3_0*zt59;
    const double D_x4_8_1 = D_c3_8_1*zt49 + 0.5*D_x3_8_1 - D_d3_1*zt59;
    const double D_x4_8_2 = D_c3_8_2*zt49 + 0.5*D_x3_8_2 - D_d3_2*zt59;
    const double D_x4_8_3 = D_c3_8_3*zt49 + 0.5*D_x3_8_3 - D_d3_3*zt59;
    const double D_x4_8_4 = D_c3_8_4*zt49 + 0.5*D_x3_8_4 - D_d3_4*zt59;
    const double D_x4_8_5 = D_c3_8_5*zt49 + 0.5*D_x3_8_5 - D_d3_5*zt59;
    const double D_x4_8_6 = D_c3_8_6*zt49 + 0.5*D_x3_8_6 - D_d3_6*zt59;
    const double D_x4_8_7 = D_c3_8_7*zt49 + 0.5*D_x3_8_7 - D_d3_7*zt59;
    const double D_x4_8_8 = D_c3_8_8*zt49 + 0.5*D_x3_8_8 - D_d3_8*zt59;
    const double c4_0 = x4_4*x4_8 - x4_5*x4_7;
    const double c4_1 = x4_5*x4_6 - x4_3*x4_8;
    const double c4_2 = x4_3*x4_7 - x4_4*x4_6;
    const double c4_3 = x4_2*x4_7 - x4_1*x4_8;
    const double c4_4 = x4_0*x4_8 - x4_2*x4_6;
    const double c4_5 = x4_1*x4_6 - x4_0*x4_7;
    const double c4_6 = x4_1*x4_5 - x4_2*x4_4;
    const double c4_7 = x4_2*x4_3 - x4_0*x4_5;
    const double c4_8 = x4_0*x4_4 - x4_1*x4_3;
    const double D_c4_0_0 = D_x4_4_0*x4_8 + D_x4_8_0*x4_4 - D_x4_5_0*x4_7 - D_x4_7_0*x4_5;
    const double D_c4_0_1 = D_x4_4_1*x4_8 + D_x4_8_1*x4_4 - D_x4_5_1*x4_7 - D_x4_7_1*x4_5;
    const double D_c4_0_2 = D_x4_4_2*x4_8 + D_x4_8_2*x4_4 - D_x4_5_2*x4_7 - D_x4_7_2*x4_5;
    const double D_c4_0_3 = D_x4_4_3*x4_8 + D_x4_8_3*x4_4 - D_x4_5_3*x4_7 - D_x4_7_3*x4_5;
    const double D_c4_0_4 = D_x4_4_4*x4_8 + D_x4_8_4*x4_4 - D_x4_5_4*x4_7 - D_x4_7_4*x4_5;
    const double D_c4_0_5 = D_x4_4_5*x4_8 + D_x4_8_5*x4_4 - D_x4_5_5*x4_7 - D_x4_7_5*x4_5;
    const double D_c4_0_6 = D_x4_4_6*x4_8 + D_x4_8_6*x4_4 - D_x4_5_6*x4_7 - D_x4_7_6*x4_5;
    const double D_c4_0_7 = D_x4_4_7*x4_8 + D_x4_8_7*x4_4 - D_x4_5_7*x4_7 - D_x4_7_7*x4_5;
    const double D_c4_0_8 = D_x4_4_8*x4_8 + D_x4_8_8*x4_4 - D_x4_5_8*x4_7 - D_x4_7_8*x4_5;
    const double D_c4_1_0 = D_x4_5_0*x4_6 + D_x4_6_0*x4_5 - D_x4_3_0*x4_8 - D_x4_8_0*x4_3;
    const double D_c4_1_1 = D_x4_5_1*x4_6 + D_x4_6_1*x4_5 - D_x4_3_1*x4_8 - D_x4_8_1*x4_3;
    const double D_c4_1_2 = D_x4_5_2*x4_6 + D_x4_6_2*x4_5 - D_x4_3_2*x4_8 - D_x4_8_2*x4_3;
    const double D_c4_1_3 = D_x4_5_3*x4_6 + D_x4_6_3*x4_5 - D_x4_3_3*x4_8 - D_x4_8_3*x4_3;
    const double D_c4_1_4 = D_x4_5_4*x4_6 + D_x4_6_4*x4_5 - D_x4_3_4*x4_8 - D_x4_8_4*x4_3;
    const double D_c4_1_5 = D_x4_5_5*x4_6 + D_x4_6_5*x4_5 - D_x4_3_5*x4_8 - D_x4_8_5*x4_3;
    const double D_c4_1_6 = D_x4_5_6*x4_6 + D_x4_6_6*x4_5 - D_x4_3_6*x4_8 - D_x4_8_6*x4_3;
    const double D_c4_1_7 = D_x4_5_7*x4_6 + D_x4_6_7*x4_5 - D_x4_3_7*x4_8 - D_x4_8_7*x4_3;
    const double D_c4_1_8 = D_x4_5_8*x4_6 + D_x4_6_8*x4_5 - D_x4_3_8*x4_8 - D_x4_8_8*x4_3;
    const double D_c4_2_0 = D_x4_3_0*x4_7 + D_x4_7_0*x4_3 - D_x4_4_0*x4_6 - D_x4_6_0*x4_4;
    const double D_c4_2_1 = D_x4_3_1*x4_7 + D_x4_7_1*x4_3 - D_x4_4_1*x4_6 - D_x4_6_1*x4_4;
    const double D_c4_2_2 = D_x4_3_2*x4_7 + D_x4_7_2*x4_3 - D_x4_4_2*x4_6 - D_x4_6_2*x4_4;
    const double D_c4_2_3 = D_x4_3_3*x4_7 + D_x4_7_3*x4_3 - D_x4_4_3*x4_6 - D_x4_6_3*x4_4;
    const double D_c4_2_4 = D_x4_3_4*x4_7 + D_x4_7_4*x4_3 - D_x4_4_4*x4_6 - D_x4_6_4*x4_4;
    const double D_c4_2_5 = D_x4_3_5*x4_7 + D_x4_7_5*x4_3 - D_x4_4_5*x4_6 - D_x4_6_5*x4_4;
    const double D_c4_2_6 = D_x4_3_6*x4_7 + D_x4_7_6*x4_3 - D_x4_4_6*x4_6 - D_x4_6_6*x4_4;
    const double D_c4_2_7 = D_x4_3_7*x4_7 + D_x4_7_7*x4_3 - D_x4_4_7*x4_6 - D_x4_6_7*x4_4;
    const double D_c4_2_8 = D_x4_3_8*x4_7 + D_x4_7_8*x4_3 - D_x4_4_8*x4_6 - D_x4_6_8*x4_4;
    const double D_c4_3_0 = D_x4_2_0*x4_7 + D_x4_7_0*x4_2 - D_x4_1_0*x4_8 - D_x4_8_0*x4_1;
    const double D_c4_3_1 = D_x4_2_1*x4_7 + D_x4_7_1*x4_2 - D_x4_1_1*x4_8 - D_x4_8_1*x4_1;
    const double D_c4_3_2 = D_x4_2_2*x4_7 + D_x4_7_2*x4_2 - D_x4_1_2*x4_8 - D_x4_8_2*x4_1;
    const double D_c4_3_3 = D_x4_2_3*x4_7 + D_x4_7_3*x4_2 - D_x4_1_3*x4_8 - D_x4_8_3*x4_1;
    const double D_c4_3_4 = D_x4_2_4*x4_7 + D_x4_7_4*x4_2 - D_x4_1_4*x4_8 - D_x4_8_4*x4_1;
    const double D_c4_3_5 = D_x4_2_5*x4_7 + D_x4_7_5*x4_2 - D_x4_1_5*x4_8 - D_x4_8_5*x4_1;
    const double D_c4_3_6 = D_x4_2_6*x4_7 + D_x4_7_6*x4_2 - D_x4_1_6*x4_8 - D_x4_8_6*x4_1;
    const double D_c4_3_7 = D_x4_2_7*x4_7 + D_x4_7_7*x4_2 - D_x4_1_7*x4_8 - D_x4_8_7*x4_1;
    const double D_c4_3_8 = D_x4_2_8*x4_7 + D_x4_7_8*x4_2 - D_x4_1_8*x4_8 - D_x4_8_8*x4_1;
    const double D_c4_4_0 = D_x4_0_0*x4_8 + D_x4_8_0*x4_0 - D_x4_2_0*x4_6 - D_x4_6_0*x4_2;
    const double D_c4_4_1 = D_x4_0_1*x4_8 + D_x4_8_1*x4_0 - D_x4_2_1*x4_6 - D_x4_6_1*x4_2;
    const double D_c4_4_2 = D_x4_0_2*x4_8 + D_x4_8_2*x4_0 - D_x4_2_2*x4_6 - D_x4_6_2*x4_2;
    const double D_c4_4_3 = D_x4_0_3*x4_8 + D_x4_8_3*x4_0 - D_x4_2_3*x4_6 - D_x4_6_3*x4_2;
    const double D_c4_4_4 = D_x4_0_4*x4_8 + D_x4_8_4*x4_0 - D_x4_2_4*x4_6 - D_x4_6_4*x4_2;
    const double D_c4_4_5 = D_x4_0_5*x4_8 + D_x4_8_5*x4_0 - D_x4_2_5*x4_6 - D_x4_6_5*x4_2;
    const double D_c4_4_6 = D_x4_0_6*x4_8 + D_x4_8_6*x4_0 - D_x4_2_6*x4_6 - D_x4_6_6*x4_2;
    const double D_c4_4_7 = D_x4_0_7*x4_8 + D_x4_8_7*x4_0 - D_x4_2_7*x4_6 - D_x4_6_7*x4_2;
    const double D_c4_4_8 = D_x4_0_8*x4_8 + D_x4_8_8*x4_0 - D_x4_2_8*x4_6 - D_x4_6_8*x4_2;
    const double D_c4_5_0 = D_x4_1_0*x4_6 + D_x4_6_0*x4_1 - D_x4_0_0*x4_7 - D_x4_7_0*x4_0;
    const double D_c4_5_1 = D_x4_1_1*x4_6 + D_x4_6_1*x4_1 - D_x4_0_1*x4_7 - D_x4_7_1*x4_0;
    const double D_c4_5_2 = D_x4_1_2*x4_6 + D_x4_6_2*x4_1 - D_x4_0_2*x4_7 - D_x4_7_2*x4_0;
    const double D_c4_5_3 = D_x4_1_3*x4_6 + D_x4_6_3*x4_1 - D_x4_0_3*x4_7 - D_x4_7_3*x4_0;
    const double D_c4_5_4 = D_x4_1_4*x4_6 + D_x4_6_4*x4_1 - D_x4_0_4*x4_7 - D_x4_7_4*x4_0;
    const double D_c4_5_5 = D_x4_1_5*x4_6 + D_x4_6_5*x4_1 - D_x4_0_5*x4_7 - D_x4_7_5*x4_0;
    const double D_c4_5_6 = D_x4_1_6*x4_6 + D_x4_6_6*x4_1 - D_x4_0_6*x4_7 - D_x4_7_6*x4_0;
    const double D_c4_5_7 = D_x4_1_7*x4_6 + D_x4_6_7*x4_1 - D_x4_0_7*x4_7 - D_x4_7_7*x4_0;
    const double D_c4_5_8 = D_x4_1_8*x4_6 + D_x4_6_8*x4_1 - D_x4_0_8*x4_7 - D_x4_7_8*x4_0;
    const double D_c4_6_0 = D_x4_1_0*x4_5 + D_x4_5_0*x4_1 - D_x4_2_0*x4_4 - D_x4_4_0*x4_2;
    const double D_c4_6_1 = D_x4_1_1*x4_5 + D_x4_5_1*x4_1 - D_x4_2_1*x4_4 - D_x4_4_1*x4_2;
    const double D_c4_6_2 = D_x4_1_2*x4_5 + D_x4_5_2*x4_1 - D_x4_2_2*x4_4 - D_x4_4_2*x4_2;
    const double D_c4_6_3 = D_x4_1_3*x4_5 + D_x4_5_3*x4_1 - D_x4_2_3*x4_4 - D_x4_4_3*x4_2;
    const double D_c4_6_4 = D_x4_1_4*x4_5 + D_x4_5_4*x4_1 - D_x4_2_4*x4_4 - D_x4_4_4*x4_2;
    const double D_c4_6_5 = D_x4_1_5*x4_5 + D_x4_5_5*x4_1 - D_x4_2_5*x4_4 - D_x4_4_5*x4_2;
    const double D_c4_6_6 = D_x4_1_6*x4_5 + D_x4_5_6*x4_1 - D_x4_2_6*x4_4 - D_x4_4_6*x4_2;
    const double D_c4_6_7 = D_x4_1_7*x4_5 + D_x4_5_7*x4_1 - D_x4_2_7*x4_4 - D_x4_4_7*x4_2;
    const double D_c4_6_8 = D_x4_1_8*x4_5 + D_x4_5_8*x4_1 - D_x4_2_8*x4_4 - D_x4_4_8*x4_2;
    const double D_c4_7_0 = D_x4_2_0*x4_3 + D_x4_3_0*x4_2 - D_x4_0_0*x4_5 - D_x4_5_0*x4_0;
    const double D_c4_7_1 = D_x4_2_1*x4_3 + D_x4_3_1*x4_2 - D_x4_0_1*x4_5 - D_x4_5_1*x4_0;
    const double D_c4_7_2 = D_x4_2_2*x4_3 + D_x4_3_2*x4_2 - D_x4_0_2*x4_5 - D_x4_5_2*x4_0;
    const double D_c4_7_3 = D_x4_2_3*x4_3 + D_x4_3_3*x4_2 - D_x4_0_3*x4_5 - D_x4_5_3*x4_0;
    const double D_c4_7_4 = D_x4_2_4*x4_3 + D_x4_3_4*x4_2 - D_x4_0_4*x4_5 - D_x4_5_4*x4_0;
    const double D_c4_7_5 = D_x4_2_5*x4_3 + D_x4_3_5*x4_2 - D_x4_0_5*x4_5 - D_x4_5_5*x4_0;
    const double D_c4_7_6 = D_x4_2_6*x4_3 + D_x4_3_6*x4_2 - D_x4_0_6*x4_5 - D_x4_5_6*x4_0;
    const double D_c4_7_7 = D_x4_2_7*x4_3 + D_x4_3_7*x4_2 - D_x4_0_7*x4_5 - D_x4_5_7*x4_0;
    const double D_c4_7_8 = D_x4_2_8*x4_3 + D_x4_3_8*x4_2 - D_x4_0_8*x4_5 - D_x4_5_8*x4_0;
    const double D_c4_8_0 = D_x4_0_0*x4_4 + D_x4_4_0*x4_0 - D_x4_1_0*x4_3 - D_x4_3_0*x4_1;
    const double D_c4_8_1 = D_x4_0_1*x4_4 + D_x4_4_1*x4_0 - D_x4_1_1*x4_3 - D_x4_3_1*x4_1;
    const double D_c4_8_2 = D_x4_0_2*x4_4 + D_x4_4_2*x4_0 - D_x4_1_2*x4_3 - D_x4_3_2*x4_1;
    const double D_c4_8_3 = D_x4_0_3*x4_4 + D_x4_4_3*x4_0 - D_x4_1_3*x4_3 - D_x4_3_3*x4_1;
    const double D_c4_8_4 = D_x4_0_4*x4_4 + D_x4_4_4*x4_0 - D_x4_1_4*x4_3 - D_x4_3_4*x4_1;
    const double D_c4_8_5 = D_x4_0_5*x4_4 + D_x4_4_5*x4_0 - D_x4_1_5*x4_3 - D_x4_3_5*x4_1;
    const double D_c4_8_6 = D_x4_0_6*x4_4 + D_x4_4_6*x4_0 - D_x4_1_6*x4_3 - D_x4_3_6*x4_1;
    const double D_c4_8_7 = D_x4_0_7*x4_4 + D_x4_4_7*x4_0 - D_x4_1_7*x4_3 - D_x4_3_7*x4_1;
    const double D_c4_8_8 = D_x4_0_8*x4_4 + D_x4_4_8*x4_0 - D_x4_1_8*x4_3 - D_x4_3_8*x4_1;
    const double d4 = c4_0*x4_0 + c4_1*x4_1 + c4_2*x4_2;
    const double zt60 = 0.5/d4;
    const double zt61 = 0.5/(d4*d4);
    const double zt62 = c4_0*zt61;
    const double zt63 = c4_1*zt61;
    const double zt64 = c4_2*zt61;
    const double zt65 = c4_3*zt61;
    const double zt66 = c4_4*zt61;
    const double zt67 = c4_5*zt61;
    const double zt68 = c4_6*zt61;
    const double zt69 = c4_7*zt61;
    const double zt70 = c4_8*zt61;
    const double D_d4_0 = D_c4_0_0*x4_0 + D_c4_1_0*x4_1 + D_c4_2_0*x4_2 + D_x4_0_0*c4_0 + D_x4_1_0*c4_1 + D_x4_2_0*c4_2;
    const double D_d4_1 = D_c4_0_1*x4_0 + D_c4_1_1*x4_1 + D_c4_2_1*x4_2 + D_x4_0_1*c4_0 + D_x4_1_1*c4_1 + D_x4_2_1*c4_2;
    const double D_d4_2 = D_c4_0_2*x4_0 + D_c4_1_2*x4_1 + D_c4_2_2*x4_2 + D_x4_0_2*c4_0 + D_x4_1_2*c4_1 + D_x4_2_2*c4_2;
    const double D_d4_3 = D_c4_0_3*x4_0 + D_c4_1_3*x4_1 + D_c4_2_3*x4_2 + D_x4_0_3*c4_0 + D_x4_1_3*c4_1 + D_x4_2_3*c4_2;
    const double D_d4_4 = D_c4_0_4*x4_0 + D_c4_1_4*x4_1 + D_c4_2_4*x4_2 + D_x4_0_4*c4_0 + D_x4_1_4*c4_1 + D_x4_2_4*c4_2;
    const double D_d4_5 = D_c4_0_5*x4_0 + D_c4_1_5*x4_1 + D_c4_2_5*x4_2 + D_x4_0_5*c4_0 + D_x4_1_5*c4_1 + D_x4_2_5*c4_2;
    const double D_d4_6 = D_c4_0_6*x4_0 + D_c4_1_6*x4_1 + D_c4_2_6*x4_2 + D_x4_0_6*c4_0 + D_x4_1_6*c4_1 + D_x4_2_6*c4_2;
    const double D_d4_7 = D_c4_0_7*x4_0 + D_c4_1_7*x4_1 + D_c4_2_7*x4_2 + D_x4_0_7*c4_0 + D_x4_1_7*c4_1 + D_x4_2_7*c4_2;
    const double D_d4_8 = D_c4_0_8*x4_0 + D_c4_1_8*x4_1 + D_c4_2_8*x4_2 + D_x4_0_8*c4_0 + D_x4_1_8*c4_1 + D_x4_2_8*c4_2;
    const double x5_0 = c4_0*zt60 + 0.5*x4_0;
    const double x5_1 = c4_1*zt60 + 0.5*x4_1;
    const double x5_2 = c4_2*zt60 + 0.5*x4_2;
    const double x5_3 = c4_3*zt60 + 0.5*x4_3;
    const double x5_4 = c4_4*zt60 + 0.5*x4_4;
    const double x5_5 = c4_5*zt60 + 0.5*x4_5;
    const double x5_6 = c4_6*zt60 + 0.5*x4_6;
    const double x5_7 = c4_7*zt60 + 0.5*x4_7;
    const double x5_8 = c4_8*zt60 + 0.5*x4_8;
    const double D_x5_0_0 = D_c4_0_0*zt60 + 0.5*D_x4_0_0 - D_d4_0*zt62;
    const double D_x5_0_1 = D_c4_0_1*zt60 + 0.5*D_x4_0_1 - D_d4_1*zt62;
    const double D_x5_0_2 = D_c4_0_2*zt60 + 0.5*D_x4_0_2 - D_d4_2*zt62;
    const double D_x5_0_3 = D_c4_0_3*zt60 + 0.5*D_x4_0_3 - D_d4_3*zt62;
    const double D_x5_0_4 = D_c4_0_4*zt60 + 0.5*D_x4_0_4 - D_d4_4*zt62;
    const double D_x5_0_5 = D_c4_0_5*zt60 + 0.5*D_x4_0_5 - D_d4_5*zt62;
    const double D_x5_0_6 = D_c4_0_6*zt60 + 0.5*D_x4_0_6 - D_d4_6*zt62;
    const double D_x5_0_7 = D_c4_0_7*zt60 + 0.5*D_x4_0_7 - D_d4_7*zt62;
    const double D_x5_0_8 = D_c4_0_8*zt60 + 0.5*D_x4_0_8 - D_d4_8*zt62;
    const double D_x5_1_0 = D_c4_1_0*zt60 + 0.5*D_x4_1_0 - D_d4_0*zt63;
    const double D_x5_1_1 = D_c4_1_1*zt60 + 0.5*D_x4_1_1 - D_d4_1*zt63;
    const double D_x5_1_2 = D_c4_1_2*zt60 + 0.5*D_x4_1_2 - D_d4_2*zt63;
    const double D_x5_1_3 = D_c4_1_3*zt60 + 0.5*D_x4_1_3 - D_d4_3*zt63;
    const double D_x5_1_4 = D_c4_1_4*zt60 + 0.5*D_x4_1_4 - D_d4_4*zt63;
    const double D_x5_1_5 = D_c4_1_5*zt60 + 0.5*D_x4_1_5 - D_d4_5*zt63;
    const double D_x5_1_6 = D_c4_1_6*zt60 + 0.5*D_x4_1_6 - D_d4_6*zt63;
    const double D_x5_1_7 = D_c4_1_7*zt60 + 0.5*D_x4_1_7 - D_d4_7*zt63;
    const double D_x5_1_8 = D_c4_1_8*zt60 + 0.5*D_x4_1_8 - D_d4_8*zt63;
    const double D_x5_2_0 = D_c4_2_0*zt60 + 0.5*D_x4_2_0 - D_d4_0*zt64;
    const double D_x5_2_1 = D_c4_2_1*zt60 + 0.5*D_x4_2_1 - D_d4_1*zt64;
    const double D_x5_2_2 = D_c4_2_2*zt60 + 0.5*D_x4_2_2 - D_d4_2*zt64;
    const double D_x5_2_3 = D_c4_2_3*zt60 + 0.5*D_x4_2_3 - D_d4_3*zt64;
    const double D_x5_2_4 = D_c4_2_4*zt60 + 0.5*D_x4_2_4 - D_d4_4*zt64;
    const double D_x5_2_5 = D_c4_2_5*zt60 + 0.5*D_x4_2_5 - D_d4_5*zt64;
    const double D_x5_2_6 = D_c4_2_6*zt60 + 0.5*D_x4_2_6 - D_d4_6*zt64;
    const double D_x5_2_7 = D_c4_2_7*zt60 + 0.5*D_x4_2_7 - D_d4_7*zt64;
    const double D_x5_2_8 = D_c4_2_8*zt60 + 0.5*D_x4_2_8 - D_d4_8*zt64;
    const double D_x5_3_0 = D_c4_3_0*zt60 + 0.5*D_x4_3_0 - D_d4_0*zt65;
    const double D_x5_3_1 = D_c4_3_1*zt60 + 0.5*D_x4_3_1 - D_d4_1*zt65;
    const double D_x5_3_2 = D_c4_3_2*zt60 + 0.5*D_x4_3_2 - D_d4_2*zt65;
    const double D_x5_3_3 = D_c4_3_3*zt60 + 0.5*D_x4_3_3 - D_d4_3*zt65;
    const double D_x5_3_4 = D_c4_3_4*zt60 + 0.5*D_x4_3_4 - D_d4_4*zt65;
    const double D_x5_3_5 = D_c4_3_5*zt60 + 0.5*D_x4_3_5 - D_d4_5*zt65;
    const double D_x5_3_6 = D_c4_3_6*zt60 + 0.5*D_x4_3_6 - D_d4_6*zt65;
    const double D_x5_3_7 = D_c4_3_7*zt60 + 0.5*D_x4_3_7 - D_d4_7*zt65;
    const double D_x5_3_8 = D_c4_3_8*zt60 + 0.5*D_x4_3_8 - D_d4_8*zt65;
    const double D_x5_4_0 = D_c4_4_0*zt60 + 0.5*D_x4_4_0 - D_d4_0*zt66;
    const double D_x5_4_1 = D_c4_4_1*zt60 + 0.5*D_x4_4_1 - D_d4_1*zt66;
    const double D_x5_4_2 = D_c4_4_2*zt60 + 0.5*D_x4_4_2 - D_d4_2*zt66;
    const double D_x5_4_3 = D_c4_4_3*zt60 + 0.5*D_x4_4_3 - D_d4_3*zt66;
    const double D_x5_4_4 = D_c4_4_4*zt60 + 0.5*D_x4_4_4 - D_d4_4*zt66;
    const double D_x5_4_5 = D_c4_4_5*zt60 + 0.5*D_x4_4_5 - D_d4_5*zt66;
    const double D_x5_4_6 = D_c4_4_6*zt60 + 0.5*D_x4_4_6 - D_d4_6*zt66;
    const double D_x5_4_7 = D_c4_4_7*zt60 + 0.5*D_x4_4_7 - D_d4_7*zt66;
    const double D_x5_4_8 = D_c4_4_8*zt60 + 0.5*D_x4_4_8 - D_d4_8*zt66;
    const double D_x5_5_0 = D_c4_5_0*zt60 + 0.5*D_x4_5_0 - D_d4_0*zt67;
    const double D_x5_5_1 = D_c4_5_1*zt60 + 0.5*D_x4_5_1 - D_d4_1*zt67;
    const double D_x5_5_2 = D_c4_5_2*zt60 + 0.5*D_x4_5_2 - D_d4_2*zt67;
    const double D_x5_5_3 = D_c4_5_3*zt60 + 0.5*D_x4_5_3 - D_d4_3*zt67;
    const double D_x5_5_4 = D_c4_5_4*zt60 + 0.5*D_x4_5_4 - D_d4_4*zt67;
    const double D_x5_5_5 = D_c4_5_5*zt60 + 0.5*D_x4_5_5 - D_d4_5*zt67;
    const double D_x5_5_6 = D_c4_5_6*zt60 + 0.5*D_x4_5_6 - D_d4_6*zt67;
    const double D_x5_5_7 = D_c4_5_7*zt60 + 0.5*D_x4_5_7 - D_d4_7*zt67;
    const double D_x5_5_8 = D_c4_5_8*zt60 + 0.5*D_x4_5_8 - D_d4_8*zt67;
    const double D_x5_6_0 = D_c4_6_0*zt60 + 0.5*D_x4_6_0 - D_d4_0*zt68;
    const double D_x5_6_1 = D_c4_6_1*zt60 + 0.5*D_x4_6_1 - D_d4_1*zt68;
    const double D_x5_6_2 = D_c4_6_2*zt60 + 0.5*D_x4_6_2 - D_d4_2*zt68;
    const double D_x5_6_3 = D_c4_6_3*zt60 + 0.5*D_x4_6_3 - D_d4_3*zt68;
    const double D_x5_6_4 = D_c4_6_4*zt60 + 0.5*D_x4_6_4 - D_d4_4*zt68;
    const double D_x5_6_5 = D_c4_6_5*zt60 + 0.5*D_x4_6_5 - D_d4_5*zt68;
    const double D_x5_6_6 = D_c4_6_6*zt60 + 0.5*D_x4_6_6 - D_d4_6*zt68;
    const double D_x5_6_7 = D_c4_6_7*zt60 + 0.5*D_x4_6_7 - D_d4_7*zt68;
    const double D_x5_6_8 = D_c4_6_8*zt60 + 0.5*D_x4_6_8 - D_d4_8*zt68;
    const double D_x5_7_0 = D_c4_7_0*zt60 + 0.5*D_x4_7_0 - D_d4_0*zt69;
    const double D_x5_7_1 = D_c4_7_1*zt60 + 0.5*D_x4_7_1 - D_d4_1*zt69;
    const double D_x5_7_2 = D_c4_7_2*zt60 + 0.5*D_x4_7_2 - D_d4_2*zt69;
    const double D_x5_7_3 = D_c4_7_3*zt60 + 0.5*D_x4_7_3 - D_d4_3*zt69;
    const double D_x5_7_4 = D_c4_7_4*zt60 + 0.5*D_x4_7_4 - D_d4_4*zt69;
    const double D_x5_7_5 = D_c4_7_5*zt60 + 0.5*D_x4_7_5 - D_d4_5*zt69;
    const double D_x5_7_6 = D_c4_7_6*zt60 + 0.5*D_x4_7_6 - D_d4_6*zt69;
    const double D_x5_7_7 = D_c4_7_7*zt60 + 0.5*D_x4_7_7 - D_d4_7*zt69;
    const double D_x5_7_8 = D_c4_7_8*zt60 + 0.5*D_x4_7_8 - D_d4_8*zt69;
    const double D_x5_8_0 = D_c4_8_0*zt60 + 0.5*D_x4_8_0 - D_d4_0*zt70;
    const double D_x5_8_1 = D_c4_8_1*zt60 + 0.5*D_x4_8_1 - D_d4_1*zt70;
    const double D_x5_8_2 = D_c4_8_2*zt60 + 0.5*D_x4_8_2 - D_d4_2*zt70;
    const double D_x5_8_3 = D_c4_8_3*zt60 + 0.5*D_x4_8_3 - D_d4_3*zt70;
    const double D_x5_8_4 = D_c4_8_4*zt60 + 0.5*D_x4_8_4 - D_d4_4*zt70;
    const double D_x5_8_5 = D_c4_8_5*zt60 + 0.5*D_x4_8_5 - D_d4_5*zt70;
    const double D_x5_8_6 = D_c4_8_6*zt60 + 0.5*D_x4_8_6 - D_d4_6*zt70;
    const double D_x5_8_7 = D_c4_8_7*zt60 + 0.5*D_x4_8_7 - D_d4_7*zt70;
    const double D_x5_8_8 = D_c4_8_8*zt60 + 0.5*D_x4_8_8 - D_d4_8*zt70;
    const double c5_0 = x5_4*x5_8 - x5_5*x5_7;
    const double c5_1 = x5_5*x5_6 - x5_3*x5_8;
    const double c5_2 = x5_3*x5_7 - x5_4*x5_6;
    const double c5_3 = x5_2*x5_7 - x5_1*x5_8;
    const double c5_4 = x5_0*x5_8 - x5_2*x5_6;
    const double c5_5 = x5_1*x5_6 - x5_0*x5_7;
    const double c5_6 = x5_1*x5_5 - x5_2*x5_4;
    const double c5_7 = x5_2*x5_3 - x5_0*x5_5;
    const double c5_8 = x5_0*x5_4 - x5_1*x5_3;
    const double D_c5_0_0 = D_x5_4_0*x5_8 + D_x5_8_0*x5_4 - D_x5_5_0*x5_7 - D_x5_7_0*x5_5;
    const double D_c5_0_1 = D_x5_4_1*x5_8 + D_x5_8_1*x5_4 - D_x5_5_1*x5_7 - D_x5_7_1*x5_5;
    const double D_c5_0_2 = D_x5_4_2*x5_8 + D_x5_8_2*x5_4 - D_x5_5_2*x5_7 - D_x5_7_2*x5_5;
    const double D_c5_0_3 = D_x5_4_3*x5_8 + D_x5_8_3*x5_4 - D_x5_5_3*x5_7 - D_x5_7_3*x5_5;
    const double D_c5_0_4 = D_x5_4_4*x5_8 + D_x5_8_4*x5_4 - D_x5_5_4*x5_7 - D_x5_7_4*x5_5;
    const double D_c5_0_5 = D_x5_4_5*x5_8 + D_x5_8_5*x5_4 - D_x5_5_5*x5_7 - D_x5_7_5*x5_5;
    const double D_c5_0_6 = D_x5_4_6*x5_8 + D_x5_8_6*x5_4 - D_x5_5_6*x5_7 - D_x5_7_6*x5_5;
    const double D_c5_0_7 = D_x5_4_7*x5_8 + D_x5_8_7*x5_4 - D_x5_5_7*x5_7 - D_x5_7_7*x5_5;
    const double D_c5_0_8 = D_x5_4_8*x5_8 + D_x5_8_8*x5_4 - D_x5_5_8*x5_7 - D_x5_7_8*x5_5;
    const double D_c5_1_0 = D_x5_5_0*x5_6 + D_x5_6_0*x5_5 - D_x5_3_0*x5_8 - D_x5_8_0*x5_3;
    const double D_c5_1_1 = D_x5_5_1*x5_6 + D_x5_6_1*x5_5 - D_x5_3_1*x5_8 - D_x5_8_1*x5_3;
    const double D_c5_1_2 = D_x5_5_2*x5_6 + D_x5_6_2*x5_5 - D_x5_3_2*x5_8 - D_x5_8_2*x5_3;
    const double D_c5_1_3 = D_x5_5_3*x5_6 + D_x5_6_3*x5_5 - D_x5_3_3*x5_8 - D_x5_8_3*x5_3;
    const double D_c5_1_4 = D_x5_5_4*x5_6 + D_x5_6_4*x5_5 - D_x5_3_4*x5_8 - D_x5_8_4*x5_3;
    const double D_c5_1_5 = D_x5_5_5*x5_6 + D_x5_6_5*x5_5 - D_x5_3_5*x5_8 - D_x5_8_5*x5_3;
    const double D_c5_1_6 = D_x5_5_6*x5_6 + D_x5_6_6*x5_5 - D_x5_3_6*x5_8 - D_x5_8_6*x5_3;
    const double D_c5_1_7 = D_x5_5_7*x5_6 + D_x5_6_7*x5_5 - D_x5_3_7*x5_8 - D_x5_8_7*x5_3;
    const double D_c5_1_8 = D_x5_5_8*x5_6 + D_x5_6_8*x5_5 - D_x5_3_8*x5_8 - D_x5_8_8*x5_3;
    const double D_c5_2_0 = D_x5_3_0*x5_7 + D_x5_7_0*x5_3 - D_x5_4_0*x5_6 - D_x5_6_0*x5_4;
    const double D_c5_2_1 = D_x5_3_1*x5_7 + D_x5_7_1*x5_3 - D_x5_4_1*x5_6 - D_x5_6_1*x5_4;
    const double D_c5_2_2 = D_x5_3_2*x5_7 + D_x5_7_2*x5_3 - D_x5_4_2*x5_6 - D_x5_6_2*x5_4;
    const double D_c5_2_3 = D_x5_3_3*x5_7 + D_x5_7_3*x5_3 - D_x5_4_3*x5_6 - D_x5_6_3*x5_4;
    const double D_c5_2_4 = D_x5_3_4*x5_7 + D_x5_7_4*x5_3 - D_x5_4_4*x5_6 - D_x5_6_4*x5_4;
    const double D_c5_2_5 = D_x5_3_5*x5_7 + D_x5_7_5*x5_3 - D_x5_4_5*x5_6 - D_x5_6_5*x5_4;
    const double D_c5_2_6 = D_x5_3_6*x5_7 + D_x5_7_6*x5_3 - D_x5_4_6*x5_6 - D_x5_6_6*x5_4;
    const double D_c5_2_7 = D_x5_3_7*x5_7 + D_x5_7_7*x5_3 - D_x5_4_7*x5_6 - D_x5_6_7*x5_4;
    const double D_c5_2_8 = D_x5_3_8*x5_7 + D_x5_7_8*x5_3 - D_x5_4_8*x5_6 - D_x5_6_8*x5_4;
    const double D_c5_3_0 = D_x5_2_0*x5_7 + D_x5_7_0*x5_2 - D_x5_1_0*x5_8 - D_x5_8_0*x5_1;
    const double D_c5_3_1 = D_x5_2_1*x5_7 + D_x5_7_1*x5_2 - D_x5_1_1*x5_8 - D_x5_8_1*x5_1;
    const double D_c5_3_2 = D_x5_2_2*x5_7 + D_x5_7_2*x5_2 - D_x5_1_2*x5_8 - D_x5_8_2*x5_1;
    const double D_c5_3_3 = D_x5_2_3*x5_7 + D_x5_7_3*x5_2 - D_x5_1_3*x5_8 - D_x5_8_3*x5_1;
    const double D_c5_3_4 = D_x5_2_4*x5_7 + D_x5_7_4*x5_2 - D_x5_1_4*x5_8 - D_x5_8_4*x5_1;
    const double D_c5_3_5 = D_x5_2_5*x5_7 + D_x5_7_5*x5_2 - D_x5_1_5*x5_8 - D_x5_8_5*x5_1;
    const double D_c5_3_6 = D_x5_2_6*x5_7 + D_x5_7_6*x5_2 - D_x5_1_6*x5_8 - D_x5_8_6*x5_1;
    const double D_c5_3_7 = D_x5_2_7*x5_7 + D_x5_7_7*x5_2 - D_x5_1_7*x5_8 - D_x5_8_7*x5_1;
    const double D_c5_3_8 = D_x5_2_8*x5_7 + D_x5_7_8*x5_2 - D_x5_1_8*x5_8 - D_x5_8_8*x5_1;
    const double D_c5_4_0 = D_x5_0_0*x5_8 + D_x5_8_0*x5_0 - D_x5_2_0*x5_6 - D_x5_6_0*x5_2;
    const double D_c5_4_1 = D_x5_0_1*x5_8 + D_x5_8_1*x5_0 - D_x5_2_1*x5_6 - D_x5_6_1*x5_2;
    const double D_c5_4_2 = D_x5_0_2*x5_8 + D_x5_8_2*x5_0 - D_x5_2_2*x5_6 - D_x5_6_2*x5_2;
    const double D_c5_4_3 = D_x5_0_3*x5_8 + D_x5_8_3*x5_0 - D_x5_2_3*x5_6 - D_x5_6_3*x5_2;
    const double D_c5_4_4 = D_x5_0_4*x5_8 + D_x5_8_4*x5_0 - D_x5_2_4*x5_6 - D_x5_6_4*x5_2;
    const double D_c5_4_5 = D_x5_0_5*x5_8 + D_x5_8_5*x5_0 - D_x5_2_5*x5_6 - D_x5_6_5*x5_2;
    const double D_c5_4_6 = D_x5_0_6*x5_8 + D_x5_8_6*x5_0 - D_x5_2_6*x5_6 - D_x5_6_6*x5_2;
    const double D_c5_4_7 = D_x5_0_7*x5_8 + D_x5_8_7*x5_0 - D_x5_2_7*x5_6 - D_x5_6_7*x5_2;
    const double D_c5_4_8 = D_x5_0_8*x5_8 + D_x5_8_8*x5_0 - D_x5_2_8*x5_6 - D_x5_6_8*x5_2;
    const double D_c5_5_0 = D_x5_1_0*x5_6 + D_x5_6_0*x5_1 - D_x5_0_0*x5_7 - D_x5_7_0*x5_0;
    const double D_c5_5_1 = D_x5_1_1*x5_6 + D_x5_6_1*x5_1 - D_x5_0_1*x5_7 - D_x5_7_1*x5_0;
    const double D_c5_5_2 = D_x5_1_2*x5_6 + D_x5_6_2*x5_1 - D_x5_0_2*x5_7 - D_x5_7_2*x5_0;
    const double D_c5_5_3 = D_x5_1_3*x5_6 + D_x5_6_3*x5_1 - D_x5_0_3*x5_7 - D_x5_7_3*x5_0;
    const double D_c5_5_4 = D_x5_1_4*x5_6 + D_x5_6_4*x5_1 - D_x5_0_4*x5_7 - D_x5_7_4*x5_0;
    const double D_c5_5_5 = D_x5_1_5*x5_6 + D_x5_6_5*x5_1 - D_x5_0_5*x5_7 - D_x5_7_5*x5_0;
    const double D_c5_5_6 = D_x5_1_6*x5_6 + D_x5_6_6*x5_1 - D_x5_0_6*x5_7 - D_x5_7_6*x5_0;
    const double D_c5_5_7 = D_x5_1_7*x5_6 + D_x5_6_7*x5_1 - D_x5_0_7*x5_7 - D_x5_7_7*x5_0;
    const double D_c5_5_8 = D_x5_1_8*x5_6 + D_x5_6_8*x5_1 - D_x5_0_8*x5_7 - D_x5_7_8*x5_0;
    const double D_c5_6_0 = D_x5_1_0*x5_5 + D_x5_5_0*x5_1 - D_x5_2_0*x5_4 - D_x5_4_0*x5_2;
    const double D_c5_6_1 = D_x5_1_1*x5_5 + D_x5_5_1*x5_1 - D_x5_2_1*x5_4 - D_x5_4_1*x5_2;
    const double D_c5_6_2 = D_x5_1_2*x5_5 + D_x5_5_2*x5_1 - D_x5_2_2*x5_4 - D_x5_4_2*x5_2;
    const double D_c5_6_3 = D_x5_1_3*x5_5 + D_x5_5_3*x5_1 - D_x5_2_3*x5_4 - D_x5_4_3*x5_2;
    const double D_c5_6_4 = D_x5_1_4*x5_5 + D_x5_5_4*x5_1 - D_x5_2_4*x5_4 - D_x5_4_4*x5_2;
    const double D_c5_6_5 = D_x5_1_5*x5_5 + D_x5_5_5*x5_1 - D_x5_2_5*x5_4 - D_x5_4_5*x5_2;
    const double D_c5_6_6 = D_x5_1_6*x5_5 + D_x5_5_6*x5_1 - D_x5_2_6*x5_4 - D_x5_4_6*x5_2;
    const double D_c5_6_7 = D_x5_1_7*x5_5 + D_x5_5_7*x5_1 - D_x5_2_7*x5_4 - D_x5_4_7*x5_2;
    const double D_c5_6_8 = D_x5_1_8*x5_5 + D_x5_5_8*x5_1 - D_x5_2_8*x5_4 - D_x5_4_8*x5_2;
    const double D_c5_7_0 = D_x5_2_0*x5_3 + D_x5_3_0*x5_2 - D_x5_0_0*x5_5 - D_x5_5_0*x5_0;
    const double D_c5_7_1 = D_x5_2_1*x5_3 + D_x5_3_1*x5_2 - D_x5_0_1*x5_5 - D_x5_5_1*x5_0;
    const double D_c5_7_2 = D_x5_2_2*x5_3 + D_x5_3_2*x5_2 - D_x5_0_2*x5_5 - D_x5_5_2*x5_0;
    const double D_c5_7_3 = D_x5_2_3*x5_3 + D_x5_3_3*x5_2 - D_x5_0_3*x5_5 - D_x5_5_3*x5_0;
    const double D_c5_7_4 = D_x5_2_4*x5_3 + D_x5_3_4*x5_2 - D_x5_0_4*x5_5 - D_x5_5_4*x5_0;
    const double D_c5_7_5 = D_x5_2_5*x5_3 + D_x5_3_5*x5_2 - D_x5_0_5*x5_5 - D_x5_5_5*x5_0;
    const double D_c5_7_6 = D_x5_2_6*x5_3 + D_x5_3_6*x5_2 - D_x5_0_6*x5_5 - D_x5_5_6*x5_0;
    const double D_c5_7_7 = D_x5_2_7*x5_3 + D_x5_3_7*x5_2 - D_x5_0_7*x5_5 - D_x5_5_7*x5_0;
    const double D_c5_7_8 = D_x5_2_8*x5_3 + D_x5_3_8*x5_2 - D_x5_0_8*x5_5 - D_x5_5_8*x5_0;
    const double D_c5_8_0 = D_x5_0_0*x5_4 + D_x5_4_0*x5_0 - D_x5_1_0*x5_3 - D_x5_3_0*x5_1;
    const double D_c5_8_1 = D_x5_0_1*x5_4 + D_x5_4_1*x5_0 - D_x5_1_1*x5_3 - D_x5_3_1*x5_1;
    const double D_c5_8_2 = D_x5_0_2*x5_4 + D_x5_4_2*x5_0 - D_x5_1_2*x5_3 - D_x5_3_2*x5_1;
    const double D_c5_8_3 = D_x5_0_3*x5_4 + D_x5_4_3*x5_0 - D_x5_1_3*x5_3 - D_x5_3_3*x5_1;
    const double D_c5_8_4 = D_x5_0_4*x5_4 + D_x5_4_4*x5_0 - D_x5_1_4*x5_3 - D_x5_3_4*x5_1;
    const double D_c5_8_5 = D_x5_0_5*x5_4 + D_x5_4_5*x5_0 - D_x5_1_5*x5_3 - D_x5_3_5*x5_1;
    const double D_c5_8_6 = D_x5_0_6*x5_4 + D_x5_4_6*x5_0 - D_x5_1_6*x5_3 - D_x5_3_6*x5_1;
    const double D_c5_8_7 = D_x5_0_7*x5_4 + D_x5_4_7*x5_0 - D_x5_1_7*x5_3 - D_x5_3_7*x5_1;
    const double D_c5_8_8 = D_x5_0_8*x5_4 + D_x5_4_8*x5_0 - D_x5_1_8*x5_3 - D_x5_3_8*x5_1;
    const double d5 = c5_0*x5_0 + c5_1*x5_1 + c5_2*x5_2;
    const double zt71 = 0.5/d5;
    const double zt72 = 0.5/(d5*d5);
    const double zt73 = c5_0*zt72;
    const double zt74 = c5_1*zt72;
    const double zt75 = c5_2*zt72;
    const double zt76 = c5_3*zt72;
    const double zt77 = c5_4*zt72;
    const double zt78 = c5_5*zt72;
    const double zt79 = c5_6*zt72;
    const double zt80 = c5_7*zt72;
    const double zt81 = c5_8*zt72;
    const double D_d5_0 = D_c5_0_0*x5_0 + D_c5_1_0*x5_1 + D_c5_2_0*x5_2 + D_x5_0_0*c5_0 + D_x5_1_0*c5_1 + D_x5_2_0*c5_2;
    const double D_d5_1 = D_c5_0_1*x5_0 + D_c5_1_1*x5_1 + D_c5_2_1*x5_2 + D_x5_0_1*c5_0 + D_x5_1_1*c5_1 + D_x5_2_1*c5_2;
    const double D_d5_2 = D_c5_0_2*x5_0 + D_c5_1_2*x5_1 + D_c5_2_2*x5_2 + D_x5_0_2*c5_0 + D_x5_1_2*c5_1 + D_x5_2_2*c5_2;
    const double D_d5_3 = D_c5_0_3*x5_0 + D_c5_1_3*x5_1 + D_c5_2_3*x5_2 + D_x5_0_3*c5_0 + D_x5_1_3*c5_1 + D_x5_2_3*c5_2;
    const double D_d5_4 = D_c5_0_4*x5_0 + D_c5_1_4*x5_1 + D_c5_2_4*x5_2 + D_x5_0_4*c5_0 + D_x5_1_4*c5_1 + D_x5_2_4*c5_2;
    const double D_d5_5 = D_c5_0_5*x5_0 + D_c5_1_5*x5_1 + D_c5_2_5*x5_2 + D_x5_0_5*c5_0 + D_x5_1_5*c5_1 + D_x5_2_5*c5_2;
    const double D_d5_6 = D_c5_0_6*x5_0 + D_c5_1_6*x5_1 + D_c5_2_6*x5_2 + D_x5_0_6*c5_0 + D_x5_1_6*c5_1 + D_x5_2_6*c5_2;
    const double D_d5_7 = D_c5_0_7*x5_0 + D_c5_1_7*x5_1 + D_c5_2_7*x5_2 + D_x5_0_7*c5_0 + D_x5_1_7*c5_1 + D_x5_2_7*c5_2;
    const double D_d5_8 = D_c5_0_8*x5_0 + D_c5_1_8*x5_1 + D_c5_2_8*x5_2 + D_x5_0_8*c5_0 + D_x5_1_8*c5_1 + D_x5_2_8*c5_2;
    const double x6_0 = c5_0*zt71 + 0.5*x5_0;
    const double x6_1 = c5_1*zt71 + 0.5*x5_1;
    const double x6_2 = c5_2*zt71 + 0.5*x5_2;
    const double x6_3 = c5_3*zt71 + 0.5*x5_3;
    const double x6_4 = c5_4*zt71 + 0.5*x5_4;
    const double x6_5 = c5_5*zt71 + 0.5*x5_5;
    const double x6_6 = c5_6*zt71 + 0.5*x5_6;
    const double x6_7 = c5_7*zt71 + 0.5*x5_7;
    const double x6_8 = c5_8*zt71 + 0.5*x5_8;
    const double D_x6_0_0 = D_c5_0_0*zt71 + 0.5*D_x5_0_0 - D_d5_0*zt73;
    const double D_x6_0_1 = D_c5_0_1*zt71 + 0.5*D_x5_0_1 - D_d5_1*zt73;
    const double D_x6_0_2 = D_c5_0_2*zt71 + 0.5*D_x5_0_2 - D_d5_2*zt73;
    const double D_x6_0_3 = D_c5_0_3*zt71 + 0.5*D_x5_0_3 - D_d5_3*zt73;
    const double D_x6_0_4 = D_c5_0_4*zt71 + 0.5*D_x5_0_4 - D_d5_4*zt73;
    const double D_x6_0_5 = D_c5_0_5*zt71 + 0.5*D_x5_0_5 - D_d5_5*zt73;
    const double D_x6_0_6 = D_c5_0_6*zt71 + 0.5*D_x5_0_6 - D_d5_6*zt73;
    const double D_x6_0_7 = D_c5_0_7*zt71 + 0.5*D_x5_0_7 - D_d5_7*zt73;
    const double D_x6_0_8 = D_c5_0_8*zt71 + 0.5*D_x5_0_8 - D_d5_8*zt73;
    const double D_x6_1_0 = D_c5_1_0*zt71 + 0.5*D_x5_1_0 - D_d5_0*zt74;
    const double D_x6_1_1 = D_c5_1_1*zt71 + 0.5*D_x5_1_1 - D_d5_1*zt74;
    const double D_x6_1_2 = D_c5_1_2*zt71 + 0.5*D_x5_1_2 - D_d5_2*zt74;
    const double D_x6_1_3 = D_c5_1_3*zt71 + 0.5*D_x5_1_3 - D_d5_3*zt74;
    const double D_x6_1_4 = D_c5_1_4*zt71 + 0.5*D_x5_1_4 - D_d5_4*zt74;
    const double D_x6_1_5 = D_c5_1_5*zt71 + 0.5*D_x5_1_5 - D_d5_5*zt74;
    const double D_x6_1_6 = D_c5_1_6*zt71 + 0.5*D_x5_1_6 - D_d5_6*zt74;
    const double D_x6_1_7 = D_c5_1_7*zt71 + 0.5*D_x5_1_7 - D_d5_7*zt74;
    const double D_x6_1_8 = D_c5_1_8*zt71 + 0.5*D_x5_1_8 - D_d5_8*zt74;
    const double D_x6_2_0 = D_c5_2_0*zt71 + 0.5*D_x5_2_0 - D_d5_0*zt75;
    const double D_x6_2_1 = D_c5_2_1*zt71 + 0.5*D_x5_2_1 - D_d5_1*zt75;
    const double D_x6_2_2 = D_c5_2_2*zt71 + 0.5*D_x5_2_2 - D_d5_2*zt75;
    const double D_x6_2_3 = D_c5_2_3*zt71 + 0.5*D_x5_2_3 - D_d5_3*zt75;
    const double D_x6_2_4 = D_c5_2_4*zt71 + 0.5*D_x5_2_4 - D_d5_4*zt75;
    const double D_x6_2_5 = D_c5_2_5*zt71 + 0.5*D_x5_2_5 - D_d5_5*zt75;
    const double D_x6_2_6 = D_c5_2_6*zt71 + 0.5*D_x5_2_6 - D_d5_6*zt75;
    const double D_x6_2_7 = D_c5_2_7*zt71 + 0.5*D_x5_2_7 - D_d5_7*zt75;
    const double D_x6_2_8 = D_c5_2_8*zt71 + 0.5*D_x5_2_8 - D_d5_8*zt75;
    const double D_x6_3_0 = D_c5_3_0*zt71 + 0.5*D_x5_3_0 - D_d5_0*zt76;
    const double D_x6_3_1 = D_c5_3_1*zt71 + 0.5*D_x5_3_1 - D_d5_1*zt76;
    const double D_x6_3_2 = D_c5_3_2*zt71 + 0.5*D_x5_3_2 - D_d5_2*zt76;
    const double D_x6_3_3 = D_c5_3_3*zt71 + 0.5*D_x5_3_3 - D_d5_3*zt76;
    const double D_x6_3_4 = D_c5_3_4*zt71 + 0.5*D_x5_3_4 - D_d5_4*zt76;
    const double D_x6_3_5 = D_c5_3_5*zt71 + 0.5*D_x5_3_5 - D_d5_5*zt76;
    const double D_x6_3_6 = D_c5_3_6*zt71 + 0.5*D_x5_3_6 - D_d5_6*zt76;
    const double D_x6_3_7 = D_c5_3_7*zt71 + 0.5*D_x5_3_7 - D_d5_7*zt76;
    const double D_x6_3_8 = D_c5_3_8*zt71 + 0.5*D_x5_3_8 - D_d5_8*zt76;
    const double D_x6_4_0 = D_c5_4_0*zt71 + 0.5*D_x5_4_0 - D_d5_0*zt77;
    const double D_x6_4_1 = D_c5_4_1*zt71 + 0.5*D_x5_4_1 - D_d5_1*zt77;
    const double D_x6_4_2 = D_c5_4_2*zt71 + 0.5*D_x5_4_2 - D_d5_2*zt77;
    const double D_x6_4_3 = D_c5_4_3*zt71 + 0.5*D_x5_4_3 - D_d5_3*zt77;
    const double D_x6_4_4 = D_c5_4_4*zt71 + 0.5*D_x5_4_4 - D_d5_4*zt77;
    const double D_x6_4_5 = D_c5_4_5*zt71 + 0.5*D_x5_4_5 - D_d5_5*zt77;
    const double D_x6_4_6 = D_c5_4_6*zt71 + 0.5*D_x5_4_6 - D_d5_6*zt77;
    const double D_x6_4_7 = D_c5_4_7*zt71 + 0.5*D_x5_4_7 - D_d5_7*zt77;
    const double D_x6_4_8 = D_c5_4_8*zt71 + 0.5*D_x5_4_8 - D_d5_8*zt77;
    const double D_x6_5_0 = D_c5_5_0*zt71 + 0.5*D_x5_5_0 - D_d5_0*zt78;
    const double D_x6_5_1 = D_c5_5_1*zt71 + 0.5*D_x5_5_1 - D_d5_1*zt78;
    const double D_x6_5_2 = D_c5_5_2*zt71 + 0.5*D_x5_5_2 - D_d5_2*zt78;
    const double D_x6_5_3 = D_c5_5_3*zt71 + 0.5*D_x5_5_3 - D_d5_3*zt78;
    const double D_x6_5_4 = D_c5_5_4*zt71 + 0.5*D_x5_5_4 - D_d5_4*zt78;
    const double D_x6_5_5 = D_c5_5_5*zt71 + 0.5*D_x5_5_5 - D_d5_5*zt78;
    const double D_x6_5_6 = D_c5_5_6*zt71 + 0.5*D_x5_5_6 - D_d5_6*zt78;
    const double D_x6_5_7 = D_c5_5_7*zt71 + 0.5*D_x5_5_7 - D_d5_7*zt78;
    const double D_x6_5_8 = D_c5_5_8*zt71 + 0.5*D_x5_5_8 - D_d5_8*zt78;
    const double D_x6_6_0 = D_c5_6_0*zt71 + 0.5*D_x5_6_0 - D_d5_0*zt79;
    const double D_x6_6_1 = D_c5_6_1*zt71 + 0.5*D_x5_6_1 - D_d5_1*zt79;
    const double D_x6_6_2 = D_c5_6_2*zt71 + 0.5*D_x5_6_2 - D_d5_2*zt79;
    const double D_x6_6_3 = D_c5_6_3*zt71 + 0.5*D_x5_6_3 - D_d5_3*zt79;
    const double D_x6_6_4 = D_c5_6_4*zt71 + 0.5*D_x5_6_4 - D_d5_4*zt79;
    const double D_x6_6_5 = D_c5_6_5*zt71 + 0.5*D_x5_6_5 - D_d5_5*zt79;
    const double D_x6_6_6 = D_c5_6_6*zt71 + 0.5*D_x5_6_6 - D_d5_6*zt79;
    const double D_x6_6_7 = D_c5_6_7*zt71 + 0.5*D_x5_6_7 - D_d5_7*zt79;
    const double D_x6_6_8 = D_c5_6_8*zt71 + 0.5*D_x5_6_8 - D_d5_8*zt79;
    const double D_x6_7_0 = D_c5_7_0*zt71 + 0.5*D_x5_7_0 - D_d5_0*zt80;
    const double D_x6_7_1 = D_c5_7_1*zt71 + 0.5*D_x5_7_1 - D_d5_1*zt80;
    const double D_x6_7_2 = D_c5_7_2*zt71 + 0.5*D_x5_7_2 - D_d5_2*zt80;
    const double D_x6_7_3 = D_c5_7_3*zt71 + 0.5*D_x5_7_3 - D_d5_3*zt80;
    const double D_x6_7_4 = D_c5_7_4*zt71 + 0.5*D_x5_7_4 - D_d5_4*zt80;
    const double D_x6_7_5 = D_c5_7_5*zt71 + 0.5*D_x5_7_5 - D_d5_5*zt80;
    const double D_x6_7_6 = D_c5_7_6*zt71 + 0.5*D_x5_7_6 - D_d5_6*zt80;
    const double D_x6_7_7 = D_c5_7_7*zt71 + 0.5*D_x5_7_7 - D_d5_7*zt80;
    const double D_x6_7_8 = D_c5_7_8*zt71 + 0.5*D_x5_7_8 - D_d5_8*zt80;
    const double D_x6_8_0 = D_c5_8_0*zt71 + 0.5*D_x5_8_0 - D_d5_0*zt81;
    const double D_x6_8_1 = D_c5_8_1*zt71 + 0.5*D_x5_8_1 - D_d5_1*zt81;
    const double D_x6_8_2 = D_c5_8_2*zt71 + 0.5*D_x5_8_2 - D_d5_2*zt81;
    const double D_x6_8_3 = D_c5_8_3*zt71 + 0.5*D_x5_8_3 - D_d5_3*zt81;
    const double D_x6_8_4 = D_c5_8_4*zt71 + 0.5*D_x5_8_4 - D_d5_4*zt81;
    const double D_x6_8_5 = D_c5_8_5*zt71 + 0.5*D_x5_8_5 - D_d5_5*zt81;
    const double D_x6_8_6 = D_c5_8_6*zt71 + 0.5*D_x5_8_6 - D_d5_6*zt81;
    const double D_x6_8_7 = D_c5_8_7*zt71 + 0.5*D_x5_8_7 - D_d5_7*zt81;
    const double D_x6_8_8 = D_c5_8_8*zt71 + 0.5*D_x5_8_8 - D_d5_8*zt81;
    const double c6_0 = x6_4*x6_8 - x6_5*x6_7;
    const double c6_1 = x6_5*x6_6 - x6_3*x6_8;
    const double c6_2 = x6_3*x6_7 - x6_4*x6_6;
    const double c6_3 = x6_2*x6_7 - x6_1*x6_8;
    const double c6_4 = x6_0*x6_8 - x6_2*x6_6;
    const double c6_5 = x6_1*x6_6 - x6_0*x6_7;
    const double c6_6 = x6_1*x6_5 - x6_2*x6_4;
    const double c6_7 = x6_2*x6_3 - x6_0*x6_5;
    const double c6_8 = x6_0*x6_4 - x6_1*x6_3;
    const double D_c6_0_0 = D_x6_4_0*x6_8 + D_x6_8_0*x6_4 - D_x6_5_0*x6_7 - D_x6_7_0*x6_5;
    const double D_c6_0_1 = D_x6_4_1*x6_8 + D_x6_8_1*x6_4 - D_x6_5_1*x6_7 - D_x6_7_1*x6_5;
    const double D_c6_0_2 = D_x6_4_2*x6_8 + D_x6_8_2*x6_4 - D_x6_5_2*x6_7 - D_x6_7_2*x6_5;
    const double D_c6_0_3 = D_x6_4_3*x6_8 + D_x6_8_3*x6_4 - D_x6_5_3*x6_7 - D_x6_7_3*x6_5;
    const double D_c6_0_4 = D_x6_4_4*x6_8 + D_x6_8_4*x6_4 - D_x6_5_4*x6_7 - D_x6_7_4*x6_5;
    const double D_c6_0_5 = D_x6_4_5*x6_8 + D_x6_8_5*x6_4 - D_x6_5_5*x6_7 - D_x6_7_5*x6_5;
    const double D_c6_0_6 = D_x6_4_6*x6_8 + D_x6_8_6*x6_4 - D_x6_5_6*x6_7 - D_x6_7_6*x6_5;
    const double D_c6_0_7 = D_x6_4_7*x6_8 + D_x6_8_7*x6_4 - D_x6_5_7*x6_7 - D_x6_7_7*x6_5;
    const double D_c6_0_8 = D_x6_4_8*x6_8 + D_x6_8_8*x6_4 - D_x6_5_8*x6_7 - D_x6_7_8*x6_5;
    const double D_c6_1_0 = D_x6_5_0*x6_6 + D_x6_6_0*x6_5 - D_x6_3_0*x6_8 - D_x6_8_0*x6_3;
    const double D_c6_1_1 = D_x6_5_1*x6_6 + D_x6_6_1*x6_5 - D_x6_3_1*x6_8 - D_x6_8_1*x6_3;
    const double D_c6_1_2 = D_x6_5_2*x6_6 + D_x6_6_2*x6_5 - D_x6_3_2*x6_8 - D_x6_8_2*x6_3;
    const double D_c6_1_3 = D_x6_5_3*x6_6 + D_x6_6_3*x6_5 - D_x6_3_3*x6_8 - D_x6_8_3*x6_3;
    const double D_c6_1_4 = D_x6_5_4*x6_6 + D_x6_6_4*x6_5 - D_x6_3_4*x6_8 - D_x6_8_4*x6_3;
    const double D_c6_1_5 = D_x6_5_5*x6_6 + D_x6_6_5*x6_5 - D_x6_3_5*x6_8 - D_x6_8_5*x6_3;
    const double D_c6_1_6 = D_x6_5_6*x6_6 + D_x6_6_6*x6_5 - D_x6_3_6*x6_8 - D_x6_8_6*x6_3;
    const double D_c6_1_7 = D_x6_5_7*x6_6 + D_x6_6_7*x6_5 - D_x6_3_7*x6_8 - D_x6_8_7*x6_3;
    const double D_c6_1_8 = D_x6_5_8*x6_6 + D_x6_6_8*x6_5 - D_x6_3_8*x6_8 - D_x6_8_8*x6_3;
    const double D_c6_2_0 = D_x6_3_0*x6_7 + D_x6_7_0*x6_3 - D_x6_4_0*x6_6 - D_x6_6_0*x6_4;
    const double D_c6_2_1 = D_x6_3_1*x6_7 + D_x6_7_1*x6_3 - D_x6_4_1*x6_6 - D_x6_6_1*x6_4;
    const double D_c6_2_2 = D_x6_3_2*x6_7 + D_x6_7_2*x6_3 - D_x6_4_2*x6_6 - D_x6_6_2*x6_4;
    const double D_c6_2_3 = D_x6_3_3*x6_7 + D_x6_7_3*x6_3 - D_x6_4_3*x6_6 - D_x6_6_3*x6_4;
    const double D_c6_2_4 = D_x6_3_4*x6_7 + D_x6_7_4*x6_3 - D_x6_4_4*x6_6 - D_x6_6_4*x6_4;
    const double D_c6_2_5 = D_x6_3_5*x6_7 + D_x6_7_5*x6_3 - D_x6_4_5*x6_6 - D_x6_6_5*x6_4;
    const double D_c6_2_6 = D_x6_3_6*x6_7 + D_x6_7_6*x6_3 - D_x6_4_6*x6_6 - D_x6_6_6*x6_4;
    const double D_c6_2_7 = D_x6_3_7*x6_7 + D_x6_7_7*x6_3 - D_x6_4_7*x6_6 - D_x6_6_7*x6_4;
    const double D_c6_2_8 = D_x6_3_8*x6_7 + D_x6_7_8*x6_3 - D_x6_4_8*x6_6 - D_x6_6_8*x6_4;
    const double D_c6_3_0 = D_x6_2_0*x6_7 + D_x6_7_0*x6_2 - D_x6_1_0*x6_8 - D_x6_8_0*x6_1;
    const double D_c6_3_1 = D_x6_2_1*x6_7 + D_x6_7_1*x6_2 - D_x6_1_1*x6_8 - D_x6_8_1*x6_1;
    const double D_c6_3_2 = D_x6_2_2*x6_7 + D_x6_7_2*x6_2 - D_x6_1_2*x6_8 - D_x6_8_2*x6_1;
    const double D_c6_3_3 = D_x6_2_3*x6_7 + D_x6_7_3*x6_2 - D_x6_1_3*x6_8 - D_x6_8_3*x6_1;
    const double D_c6_3_4 = D_x6_2_4*x6_7 + D_x6_7_4*x6_2 - D_x6_1_4*x6_8 - D_x6_8_4*x6_1;
    const double D_c6_3_5 = D_x6_2_5*x6_7 + D_x6_7_5*x6_2 - D_x6_1_5*x6_8 - D_x6_8_5*x6_1;
    const double D_c6_3_6 = D_x6_2_6*x6_7 + D_x6_7_6*x6_2 - D_x6_1_6*x6_8 - D_x6_8_6*x6_1;
    const double D_c6_3_7 = D_x6_2_7*x6_7 + D_x6_7_7*x6_2 - D_x6_1_7*x6_8 - D_x6_8_7*x6_1;
    const double D_c6_3_8 = D_x6_2_8*x6_7 + D_x6_7_8*x6_2 - D_x6_1_8*x6_8 - D_x6_8_8*x6_1;
    const double D_c6_4_0 = D_x6_0_0*x6_8 + D_x6_8_0*x6_0 - D_x6_2_0*x6_6 - D_x6_6_0*x6_2;
    const double D_c6_4_1 = D_x6_0_1*x6_8 + D_x6_8_1*x6_0 - D_x6_2_1*x6_6 - D_x6_6_1*x6_2;
    const double D_c6_4_2 = D_x6_0_2*x6_8 + D_x6_8_2*x6_0 - D_x6_2_2*x6_6 - D_x6_6_2*x6_2;
    const double D_c6_4_3 = D_x6_0_3*x6_8 + D_x6_8_3*x6_0 - D_x6_2_3*x6_6 - D_x6_6_3*x6_2;
    const double D_c6_4_4 = D_x6_0_4*x6_8 + D_x6_8_4*x6_0 - D_x6_2_4*x6_6 - D_x6_6_4*x6_2;
    const double D_c6_4_5 = D_x6_0_5*x6_8 + D_x6_8_5*x6_0 - D_x6_2_5*x6_6 - D_x6_6_5*x6_2;
    const double D_c6_4_6 = D_x6_0_6*x6_8 + D_x6_8_6*x6_0 - D_x6_2_6*x6_6 - D_x6_6_6*x6_2;
    const double D_c6_4_7 = D_x6_0_7*x6_8 + D_x6_8_7*x6_0 - D_x6_2_7*x6_6 - D_x6_6_7*x6_2;
    const double D_c6_4_8 = D_x6_0_8*x6_8 + D_x6_8_8*x6_0 - D_x6_2_8*x6_6 - D_x6_6_8*x6_2;
    const double D_c6_5_0 = D_x6_1_0*x6_6 + D_x6_6_0*x6_1 - D_x6_0_0*x6_7 - D_x6_7_0*x6_0;
    const double D_c6_5_1 = D_x6_1_1*x6_6 + D_x6_6_1*x6_1 - D_x6_0_1*x6_7 - D_x6_7_1*x6_0;
    const double D_c6_5_2 = D_x6_1_2*x6_6 + D_x6_6_2*x6_1 - D_x6_0_2*x6_7 - D_x6_7_2*x6_0;
    const double D_c6_5_3 = D_x6_1_3*x6_6 + D_x6_6_3*x6_1 - D_x6_0_3*x6_7 - D_x6_7_3*x6_0;
    const double D_c6_5_4 = D_x6_1_4*x6_6 + D_x6_6_4*x6_1 - D_x6_0_4*x6_7 - D_x6_7_4*x6_0;
    const double D_c6_5_5 = D_x6_1_5*x6_6 + D_x6_6_5*x6_1 - D_x6_0_5*x6_7 - D_x6_7_5*x6_0;
    const double D_c6_5_6 = D_x6_1_6*x6_6 + D_x6_6_6*x6_1 - D_x6_0_6*x6_7 - D_x6_7_6*x6_0;
    const double D_c6_5_7 = D_x6_1_7*x6_6 + D_x6_6_7*x6_1 - D_x6_0_7*x6_7 - D_x6_7_7*x6_0;
    const double D_c6_5_8 = D_x6_1_8*x6_6 + D_x6_6_8*x6_1 - D_x6_0_8*x6_7 - D_x6_7_8*x6_0;
    const double D_c6_6_0 = D_x6_1_0*x6_5 + D_x6_5_0*x6_1 - D_x6_2_0*x6_4 - D_x6_4_0*x6_2;
    const double D_c6_6_1 = D_x6_1_1*x6_5 + D_x6_5_1*x6_1 - D_x6_2_1*x6_4 - D_x6_4_1*x6_2;
    const double D_c6_6_2 = D_x6_1_2*x6_5 + D_x6_5_2*x6_1 - D_x6_2_2*x6_4 - D_x6_4_2*x6_2;
    const double D_c6_6_3 = D_x6_1_3*x6_5 + D_x6_5_3*x6_1 - D_x6_2_3*x6_4 - D_x6_4_3*x6_2;
    const double D_c6_6_4 = D_x6_1_4*x6_5 + D_x6_5_4*x6_1 - D_x6_2_4*x6_4 - D_x6_4_4*x6_2;
    const double D_c6_6_5 = D_x6_1_5*x6_5 + D_x6_5_5*x6_1 - D_x6_2_5*x6_4 - D_x6_4_5*x6_2;
    const double D_c6_6_6 = D_x6_1_6*x6_5 + D_x6_5_6*x6_1 - D_x6_2_6*x6_4 - D_x6_4_6*x6_2;
    const double D_c6_6_7 = D_x6_1_7*x6_5 + D_x6_5_7*x6_1 - D_x6_2_7*x6_4 - D_x6_4_7*x6_2;
    const double D_c6_6_8 = D_x6_1_8*x6_5 + D_x6_5_8*x6_1 - D_x6_2_8*x6_4 - D_x6_4_8*x6_2;
    const double D_c6_7_0 = D_x6_2_0*x6_3 + D_x6_3_0*x6_2 - D_x6_0_0*x6_5 - D_x6_5_0*x6_0;
    const double D_c6_7_1 = D_x6_2_1*x6_3 + D_x6_3_1*x6_2 - D_x6_0_1*x6_5 - D_x6_5_1*x6_0;
    const double D_c6_7_2 = D_x6_2_2*x6_3 + D_x6_3_2*x6_2 - D_x6_0_2*x6_5 - D_x6_5_2*x6_0;
    const double D_c6_7_3 = D_x6_2_3*x6_3 + D_x6_3_3*x6_2 - D_x6_0_3*x6_5 - D_x6_5_3*x6_0;
    const double D_c6_7_4 = D_x6_2_4*x6_3 + D_x6_3_4*x6_2 - D_x6_0_4*x6_5 - D_x6_5_4*x6_0;
    const double D_c6_7_5 = D_x6_2_5*x6_3 + D_x6_3_5*x6_2 - D_x6_0_5*x6_5 - D_x6_5_5*x6_0;
    const double D_c6_7_6 = D_x6_2_6*x6_3 + D_x6_3_6*x6_2 - D_x6_0_6*x6_5 - D_x6_5_6*x6_0;
    const double D_c6_7_7 = D_x6_2_7*x6_3 + D_x6_3_7*x6_2 - D_x6_0_7*x6_5 - D_x6_5_7*x6_0;
    const double D_c6_7_8 = D_x6_2_8*x6_3 + D_x6_3_8*x6_2 - D_x6_0_8*x6_5 - D_x6_5_8*x6_0;
    const double D_c6_8_0 = D_x6_0_0*x6_4 + D_x6_4_0*x6_0 - D_x6_1_0*x6_3 - D_x6_3_0*x6_1;
    const double D_c6_8_1 = D_x6_0_1*x6_4 + D_x6_4_1*x6_0 - D_x6_1_1*x6_3 - D_x6_3_1*x6_1;
    const double D_c6_8_2 = D_x6_0_2*x6_4 + D_x6_4_2*x6_0 - D_x6_1_2*x6_3 - D_x6_3_2*x6_1;
    const double D_c6_8_3 = D_x6_0_3*x6_4 + D_x6_4_3*x6_0 - D_x6_1_3*x6_3 - D_x6_3_3*x6_1;
    const double D_c6_8_4 = D_x6_0_4*x6_4 + D_x6_4_4*x6_0 - D_x6_1_4*x6_3 - D_x6_3_4*x6_1;
    const double D_c6_8_5 = D_x6_0_5*x6_4 + D_x6_4_5*x6_0 - D_x6_1_5*x6_3 - D_x6_3_5*x6_1;
    const double D_c6_8_6 = D_x6_0_6*x6_4 + D_x6_4_6*x6_0 - D_x6_1_6*x6_3 - D_x6_3_6*x6_1;
    const double D_c6_8_7 = D_x6_0_7*x6_4 + D_x6_4_7*x6_0 - D_x6_1_7*x6_3 - D_x6_3_7*x6_1;
    const double D_c6_8_8 = D_x6_0_8*x6_4 + D_x6_4_8*x6_0 - D_x6_1_8*x6_3 - D_x6_3_8*x6_1;
    const double d6 = c6_0*x6_0 + c6_1*x6_1 + c6_2*x6_2;
    const double zt82 = 0.5/d6;
    const double zt83 = 0.5/(d6*d6);
    const double zt84 = c6_0*zt83;
    const double zt85 = c6_1*zt83;
    const double zt86 = c6_2*zt83;
    const double zt87 = c6_3*zt83;
    const double zt88 = c6_4*zt83;
    const double zt89 = c6_5*zt83;
    const double zt90 = c6_6*zt83;
    const double zt91 = c6_7*zt83;
    const double zt92 = c6_8*zt83;
    const double D_d6_0 = D_c6_0_0*x6_0 + D_c6_1_0*x6_1 + D_c6_2_0*x6_2 + D_x6_0_0*c6_0 + D_x6_1_0*c6_1 + D_x6_2_0*c6_2;
    const double D_d6_1 = D_c6_0_1*x6_0 + D_c6_1_1*x6_1 + D_c6_2_1*x6_2 + D_x6_0_1*c6_0 + D_x6_1_1*c6_1 + D_x6_2_1*c6_2;
    const double D_d6_2 = D_c6_0_2*x6_0 + D_c6_1_2*x6_1 + D_c6_2_2*x6_2 + D_x6_0_2*c6_0 + D_x6_1_2*c6_1 + D_x6_2_2*c6_2;
    const double D_d6_3 = D_c6_0_3*x6_0 + D_c6_1_3*x6_1 + D_c6_2_3*x6_2 + D_x6_0_3*c6_0 + D_x6_1_3*c6_1 + D_x6_2_3*c6_2;
    const double D_d6_4 = D_c6_0_4*x6_0 + D_c6_1_4*x6_1 + D_c6_2_4*x6_2 + D_x6_0_4*c6_0 + D_x6_1_4*c6_1 + D_x6_2_4*c6_2;
    const double D_d6_5 = D_c6_0_5*x6_0 + D_c6_1_5*x6_1 + D_c6_2_5*x6_2 + D_x6_0_5*c6_0 + D_x6_1_5*c6_1 + D_x6_2_5*c6_2;
    const double D_d6_6 = D_c6_0_6*x6_0 + D_c6_1_6*x6_1 + D_c6_2_6*x6_2 + D_x6_0_6*c6_0 + D_x6_1_6*c6_1 + D_x6_2_6*c6_2;
    const double D_d6_7 = D_c6_0_7*x6_0 + D_c6_1_7*x6_1 + D_c6_2_7*x6_2 + D_x6_0_7*c6_0 + D_x6_1_7*c6_1 + D_x6_2_7*c6_2;
    const double D_d6_8 = D_c6_0_8*x6_0 + D_c6_1_8*x6_1 + D_c6_2_8*x6_2 + D_x6_0_8*c6_0 + D_x6_1_8*c6_1 + D_x6_2_8*c6_2;
    const double x7_0 = c6_0*zt82 + 0.5*x6_0;
    const double x7_1 = c6_1*zt82 + 0.5*x6_1;
    const double x7_2 = c6_2*zt82 + 0.5*x6_2;
    const double x7_3 = c6_3*zt82 + 0.5*x6_3;
    const double x7_4 = c6_4*zt82 + 0.5*x6_4;
    const double x7_5 = c6_5*zt82 + 0.5*x6_5;
    const double x7_6 = c6_6*zt82 + 0.5*x6_6;
    const double x7_7 = c6_7*zt82 + 0.5*x6_7;
    const double x7_8 = c6_8*zt82 + 0.5*x6_8;
    const double D_x7_0_0 = D_c6_0_0*zt82 + 0.5*D_x6_0_0 - D_d6_0*zt84;
    const double D_x7_0_1 = D_c6_0_1*zt82 + 0.5*D_x6_0_1 - D_d6_1*zt84;
    const double D_x7_0_2 = D_c6_0_2*zt82 + 0.5*D_x6_0_2 - D_d6_2*zt84;
    const double D_x7_0_3 = D_c6_0_3*zt82 + 0.5*D_x6_0_3 - D_d6_3*zt84;
    const double D_x7_0_4 = D_c6_0_4*zt82 + 0.5*D_x6_0_4 - D_d6_4*zt84;
    const double D_x7_0_5 = D_c6_0_5*zt82 + 0.5*D_x6_0_5 - D_d6_5*zt84;
    const double D_x7_0_6 = D_c6_0_6*zt82 + 0.5*D_x6_0_6 - D_d6_6*zt84;
    const double D_x7_0_7 = D_c6_0_7*zt82 + 0.5*D_x6_0_7 - D_d6_7*zt84;
    const double D_x7_0_8 = D_c6_0_8*zt82 + 0.5*D_x6_0_8 - D_d6_8*zt84;
    const double D_x7_1_0 = D_c6_1_0*zt82 + 0.5*D_x6_1_0 - D_d6_0*zt85;
    const double D_x7_1_1 = D_c6_1_1*zt82 + 0.5*D_x6_1_1 - D_d6_1*zt85;
    const double D_x7_1_2 = D_c6_1_2*zt82 + 0.5*D_x6_1_2 - D_d6_2*zt85;
    const double D_x7_1_3 = D_c6_1_3*zt82 + 0.5*D_x6_1_3 - D_d6_3*zt85;
    const double D_x7_1_4 = D_c6_1_4*zt82 + 0.5*D_x6_1_4 - D_d6_4*zt85;
    const double D_x7_1_5 = D_c6_1_5*zt82 + 0.5*D_x6_1_5 - D_d6_5*zt85;
    const double D_x7_1_6 = D_c6_1_6*zt82 + 0.5*D_x6_1_6 - D_d6_6*zt85;
    const double D_x7_1_7 = D_c6_1_7*zt82 + 0.5*D_x6_1_7 - D_d6_7*zt85;
    const double D_x7_1_8 = D_c6_1_8*zt82 + 0.5*D_x6_1_8 - D_d6_8*zt85;
    const double D_x7_2_0 = D_c6_2_0*zt82 + 0.5*D_x6_2_0 - D_d6_0*zt86;
    const double D_x7_2_1 = D_c6_2_1*zt82 + 0.5*D_x6_2_1 - D_d6_1*zt86;
    const double D_x7_2_2 = D_c6_2_2*zt82 + 0.5*D_x6_2_2 - D_d6_2*zt86;
    const double D_x7_2_3 = D_c6_2_3*zt82 + 0.5*D_x6_2_3 - D_d6_3*zt86;
    const double D_x7_2_4 = D_c6_2_4*zt82 + 0.5*D_x6_2_4 - D_d6_4*zt86;
    const double D_x7_2_5 = D_c6_2_5*zt82 + 0.5*D_x6_2_5 - D_d6_5*zt86;
    const double D_x7_2_6 = D_c6_2_6*zt82 + 0.5*D_x6_2_6 - D_d6_6*zt86;
    const double D_x7_2_7 = D_c6_2_7*zt82 + 0.5*D_x6_2_7 - D_d6_7*zt86;
    const double D_x7_2_8 = D_c6_2_8*zt82 + 0.5*D_x6_2_8 - D_d6_8*zt86;
    const double D_x7_3_0 = D_c6_3_0*zt82 + 0.5*D_x6_3_0 - D_d6_0*zt87;
    const double D_x7_3_1 = D_c6_3_1*zt82 + 0.5*D_x6_3_1 - D_d6_1*zt87;
    const double D_x7_3_2 = D_c6_3_2*zt82 + 0.5*D_x6_3_2 - D_d6_2*zt87;
    const double D_x7_3_3 = D_c6_3_3*zt82 + 0.5*D_x6_3_3 - D_d6_3*zt87;
    const double D_x7_3_4 = D_c6_3_4*zt82 + 0.5*D_x6_3_4 - D_d6_4*zt87;
    const double D_x7_3_5 = D_c6_3_5*zt82 + 0.5*D_x6_3_5 - D_d6_5*zt87;
    const double D_x7_3_6 = D_c6_3_6*zt82 + 0.5*D_x6_3_6 - D_d6_6*zt87;
    const double D_x7_3_7 = D_c6_3_7*zt82 + 0.5*D_x6_3_7 - D_d6_7*zt87;
    const double D_x7_3_8 = D_c6_3_8*zt82 + 0.5*D_x6_3_8 - D_d6_8*zt87;
    const double D_x7_4_0 = D_c6_4_0*zt82 + 0.5*D_x6_4_0 - D_d6_0*zt88;
    const double D_x7_4_1 = D_c6_4_1*zt82 + 0.5*D_x6_4_1 - D_d6_1*zt88;
    const double D_x7_4_2 = D_c6_4_2*zt82 + 0.5*D_x6_4_2 - D_d6_2*zt88;
    const double D_x7_4_3 = D_c6_4_3*zt82 + 0.5*D_x6_4_3 - D_d6_3*zt88;
    const double D_x7_4_4 = D_c6_4_4*zt82 + 0.5*D_x6_4_4 - D_d6_4*zt88;
    const double D_x7_4_5 = D_c6_4_5*zt82 + 0.5*D_x6_4_5 - D_d6_5*zt88;
    const double D_x7_4_6 = D_c6_4_6*zt82 + 0.5*D_x6_4_6 - D_d6_6*zt88;
    const double D_x7_4_7 = D_c6_4_7*zt82 + 0.5*D_x6_4_7 - D_d6_7*zt88;
    const double D_x7_4_8 = D_c6_4_8*zt82 + 0.5*D_x6_4_8 - D_d6_8*zt88;
    const double D_x7_5_0 = D_c6_5_0*zt82 + 0.5*D_x6_5_0 - D_d6_0*zt89;
    const double D_x7_5_1 = D_c6_5_1*zt82 + 0.5*D_x6_5_1 - D_d6_1*zt89;
    const double D_x7_5_2 = D_c6_5_2*zt82 + 0.5*D_x6_5_2 - D_d6_2*zt89;
    const double D_x7_5_3 = D_c6_5_3*zt82 + 0.5*D_x6_5_3 - D_d6_3*zt89;
    const double D_x7_5_4 = D_c6_5_4*zt82 + 0.5*D_x6_5_4 - D_d6_4*zt89;
    const double D_x7_5_5 = D_c6_5_5*zt82 + 0.5*D_x6_5_5 - D_d6_5*zt89;
    const double D_x7_5_6 = D_c6_5_6*zt82 + 0.5*D_x6_5_6 - D_d6_6*zt89;
    const double D_x7_5_7 = D_c6_5_7*zt82 + 0.5*D_x6_5_7 - D_d6_7*zt89;
    const double D_x7_5_8 = D_c6_5_8*zt82 + 0.5*D_x6_5_8 - D_d6_8*zt89;
    const double D_x7_6_0 = D_c6_6_0*zt82 + 0.5*D_x6_6_0 - D_d6_0*zt90;
    const double D_x7_6_1 = D_c6_6_1*zt82 + 0.5*D_x6_6_1 - D_d6_1*zt90;
    const double D_x7_6_2 = D_c6_6_2*zt82 + 0.5*D_x6_6_2 - D_d6_2*zt90;
    const double D_x7_6_3 = D_c6_6_3*zt82 + 0.5*D_x6_6_3 - D_d6_3*zt90;
    const double D_x7_6_4 = D_c6_6_4*zt82 + 0.5*D_x6_6_4 - D_d6_4*zt90;
    const double D_x7_6_5 = D_c6_6_5*zt82 + 0.5*D_x6_6_5 - D_d6_5*zt90;
    const double D_x7_6_6 = D_c6_6_6*zt82 + 0.5*D_x6_6_6 - D_d6_6*zt90;
    const double D_x7_6_7 = D_c6_6_7*zt82 + 0.5*D_x6_6_7 - D_d6_7*zt90;
    const double D_x7_6_8 = D_c6_6_8*zt82 + 0.5*D_x6_6_8 - D_d6_8*zt90;
    const double D_x7_7_0 = D_c6_7_0*zt82 + 0.5*D_x6_7_0 - D_d6_0*zt91;
    const double D_x7_7_1 = D_c6_7_1*zt82 + 0.5*D_x6_7_1 - D_d6_1*zt91;
    const double D_x7_7_2 = D_c6_7_2*zt82 + 0.5*D_x6_7_2 - D_d6_2*zt91;
    const double D_x7_7_3 = D_c6_7_3*zt82 + 0.5*D_x6_7_3 - D_d6_3*zt91;
    const double D_x7_7_4 = D_c6_7_4*zt82 + 0.5*D_x6_7_4 - D_d6_4*zt91;
    const double D_x7_7_5 = D_c6_7_5*zt82 + 0.5*D_x6_7_5 - D_d6_5*zt91;
    const double D_x7_7_6 = D_c6_7_6*zt82 + 0.5*D_x6_7_6 - D_d6_6*zt91;
    const double D_x7_7_7 = D_c6_7_7*zt82 + 0.5*D_x6_7_7 - D_d6_7*zt91;
    const double D_x7_7_8 = D_c6_7_8*zt82 + 0.5*D_x6_7_8 - D_d6_8*zt91;
    const double D_x7_8_0 = D_c6_8_0*zt82 + 0.5*D_x6_8_0 - D_d6_0*zt92;
    const double D_x7_8_1 = D_c6_8_1*zt82 + 0.5*D_x6_8_1 - D_d6_1*zt92;
    const double D_x7_8_2 = D_c6_8_2*zt82 + 0.5*D_x6_8_2 - D_d6_2*zt92;
    const double D_x7_8_3 = D_c6_8_3*zt82 + 0.5*D_x6_8_3 - D_d6_3*zt92;
    const double D_x7_8_4 = D_c6_8_4*zt82 + 0.5*D_x6_8_4 - D_d6_4*zt92;
    const double D_x7_8_5 = D_c6_8_5*zt82 + 0.5*D_x6_8_5 - D_d6_5*zt92;
    const double D_x7_8_6 = D_c6_8_6*zt82 + 0.5*D_x6_8_6 - D_d6_6*zt92;
    const double D_x7_8_7 = D_c6_8_7*zt82 + 0.5*D_x6_8_7 - D_d6_7*zt92;
    const double D_x7_8_8 = D_c6_8_8*zt82 + 0.5*D_x6_8_8 - D_d6_8*zt92;
    const double c7_0 = x7_4*x7_8 - x7_5*x7_7;
    const double c7_1 = x7_5*x7_6 - x7_3*x7_8;
    const double c7_2 = x7_3*x7_7 - x7_4*x7_6;
    const double c7_3 = x7_2*x7_7 - x7_1*x7_8;
    const double c7_4 = x7_0*x7_8 - x7_2*x7_6;
    const double c7_5 = x7_1*x7_6 - x7_0*x7_7;
    const double c7_6 = x7_1*x7_5 - x7_2*x7_4;
    const double c7_7 = x7_2*x7_3 - x7_0*x7_5;
    const double c7_8 = x7_0*x7_4 - x7_1*x7_3;
    const double D_c7_0_0 = D_x7_4_0*x7_8 + D_x7_8_0*x7_4 - D_x7_5_0*x7_7 - D_x7_7_0*x7_5;
    const double D_c7_0_1 = D_x7_4_1*x7_8 + D_x7_8_1*x7_4 - D_x7_5_1*x7_7 - D_x7_7_1*x7_5;
    const double D_c7_0_2 = D_x7_4_2*x7_8 + D_x7_8_2*x7_4 - D_x7_5_2*x7_7 - D_x7_7_2*x7_5;
    const double D_c7_0_3 = D_x7_4_3*x7_8 + D_x7_8_3*x7_4 - D_x7_5_3*x7_7 - D_x7_7_3*x7_5;
    const double D_c7_0_4 = D_x7_4_4*x7_8 + D_x7_8_4*x7_4 - D_x7_5_4*x7_7 - D_x7_7_4*x7_5;
    const double D_c7_0_5 = D_x7_4_5*x7_8 + D_x7_8_5*x7_4 - D_x7_5_5*x7_7 - D_x7_7_5*x7_5;
    const double D_c7_0_6 = D_x7_4_6*x7_8 + D_x7_8_6*x7_4 - D_x7_5_6*x7_7 - D_x7_7_6*x7_5;
    const double D_c7_0_7 = D_x7_4_7*x7_8 + D_x7_8_7*x7_4 - D_x7_5_7*x7_7 - D_x7_7_7*x7_5;
    const double D_c7_0_8 = D_x7_4_8*x7_8 + D_x7_8_8*x7_4 - D_x7_5_8*x7_7 - D_x7_7_8*x7_5;
    const double D_c7_1_0 = D_x7_5_0*x7_6 + D_x7_6_0*x7_5 - D_x7_3_0*x7_8 - D_x7_8_0*x7_3;
    const double D_c7_1_1 = D_x7_5_1*x7_6 + D_x7_6_1*x7_5 - D_x7_3_1*x7_8 - D_x7_8_1*x7_3;
    const double D_c7_1_2 = D_x7_5_2*x7_6 + D_x7_6_2*x7_5 - D_x7_3_2*x7_8 - D_x7_8_2*x7_3;
    const double D_c7_1_3 = D_x7_5_3*x7_6 + D_x7_6_3*x7_5 - D_x7_3_3*x7_8 - D_x7_8_3*x7_3;
    const double D_c7_1_4 = D_x7_5_4*x7_6 + D_x7_6_4*x7_5 - D_x7_3_4*x7_8 - D_x7_8_4*x7_3;
    const double D_c7_1_5 = D_x7_5_5*x7_6 + D_x7_6_5*x7_5 - D_x7_3_5*x7_8 - D_x7_8_5*x7_3;
    const double D_c7_1_6 = D_x7_5_6*x7_6 + D_x7_6_6*x7_5 - D_x7_3_6*x7_8 - D_x7_8_6*x7_3;
    const double D_c7_1_7 = D_x7_5_7*x7_6 + D_x7_6_7*x7_5 - D_x7_3_7*x7_8 - D_x7_8_7*x7_3;
    const double D_c7_1_8 = D_x7_5_8*x7_6 + D_x7_6_8*x7_5 - D_x7_3_8*x7_8 - D_x7_8_8*x7_3;
    const double D_c7_2_0 = D_x7_3_0*x7_7 + D_x7_7_0*x7_3 - D_x7_4_0*x7_6 - D_x7_6_0*x7_4;
    const double D_c7_2_1 = D_x7_3_1*x7_7 + D_x7_7_1*x7_3 - D_x7_4_1*x7_6 - D_x7_6_1*x7_4;
    const double D_c7_2_2 = D_x7_3_2*x7_7 + D_x7_7_2*x7_3 - D_x7_4_2*x7_6 - D_x7_6_2*x7_4;
    const double D_c7_2_3 = D_x7_3_3*x7_7 + D_x7_7_3*x7_3 - D_x7_4_3*x7_6 - D_x7_6_3*x7_4;
    const double D_c7_2_4 = D_x7_3_4*x7_7 + D_x7_7_4*x7_3 - D_x7_4_4*x7_6 - D_x7_6_4*x7_4;
    const double D_c7_2_5 = D_x7_3_5*x7_7 + D_x7_7_5*x7_3 - D_x7_4_5*x7_6 - D_x7_6_5*x7_4;
    const double D_c7_2_6 = D_x7_3_6*x7_7 + D_x7_7_6*x7_3 - D_x7_4_6*x7_6 - D_x7_6_6*x7_4;
    const double D_c7_2_7 = D_x7_3_7*x7_7 + D_x7_7_7*x7_3 - D_x7_4_7*x7_6 - D_x7_6_7*x7_4;
    const double D_c7_2_8 = D_x7_3_8*x7_7 + D_x7_7_8*x7_3 - D_x7_4_8*x7_6 - D_x7_6_8*x7_4;
    const double D_c7_3_0 = D_x7_2_0*x7_7 + D_x7_7_0*x7_2 - D_x7_1_0*x7_8 - D_x7_8_0*x7_1;
    const double D_c7_3_1 = D_x7_2_1*x7_7 + D_x7_7_1*x7_2 - D_x7_1_1*x7_8 - D_x7_8_1*x7_1;
    const double D_c7_3_2 = D_x7_2_2*x7_7 + D_x7_7_2*x7_2 - D_x7_1_2*x7_8 - D_x7_8_2*x7_1;
    const double D_c7_3_3 = D_x7_2_3*x7_7 + D_x7_7_3*x7_2 - D_x7_1_3*x7_8 - D_x7_8_3*x7_1;
    const double D_c7_3_4 = D_x7_2_4*x7_7 + D_x7_7_4*x7_2 - D_x7_1_4*x7_8 - D_x7_8_4*x7_1;
    const double D_c7_3_5 = D_x7_2_5*x7_7 + D_x7_7_5*x7_2 - D_x7_1_5*x7_8 - D_x7_8_5*x7_1;
    const double D_c7_3_6 = D_x7_2_6*x7_7 + D_x7_7_6*x7_2 - D_x7_1_6*x7_8 - D_x7_8_6*x7_1;
    const double D_c7_3_7 = D_x7_2_7*x7_7 + D_x7_7_7*x7_2 - D_x7_1_7*x7_8 - D_x7_8_7*x7_1;
    const double D_c7_3_8 = D_x7_2_8*x7_7 + D_x7_7_8*x7_2 - D_x7_1_8*x7_8 - D_x7_8_8*x7_1;
    const double D_c7_4_0 = D_x7_0_0*x7_8 + D_x7_8_0*x7_0 - D_x7_2_0*x7_6 - D_x7_6_0*x7_2;
    const double D_c7_4_1 = D_x7_0_1*x7_8 + D_x7_8_1*x7_0 - D_x7_2_1*x7_6 - D_x7_6_1*x7_2;
    const double D_c7_4_2 = D_x7_0_2*x7_8 + D_x7_8_2*x7_0 - D_x7_2_2*x7_6 - D_x7_6_2*x7_2;
    const double D_c7_4_3 = D_x7_0_3*x7_8 + D_x7_8_3*x7_0 - D_x7_2_3*x7_6 - D_x7_6_3*x7_2;
    const double D_c7_4_4 = D_x7_0_4*x7_8 + D_x7_8_4*x7_0 - D_x7_2_4*x7_6 - D_x7_6_4*x7_2;
    const double D_c7_4_5 = D_x7_0_5*x7_8 + D_x7_8_5*x7_0 - D_x7_2_5*x7_6 - D_x7_6_5*x7_2;
    const double D_c7_4_6 = D_x7_0_6*x7_8 + D_x7_8_6*x7_0 - D_x7_2_6*x7_6 - D_x7_6_6*x7_2;
    const double D_c7_4_7 = D_x7_0_7*x7_8 + D_x7_8_7*x7_0 - D_x7_2_7*x7_6 - D_x7_6_7*x7_2;
    const double D_c7_4_8 = D_x7_0_8*x7_8 + D_x7_8_8*x7_0 - D_x7_2_8*x7_6 - D_x7_6_8*x7_2;
    const double D_c7_5_0 = D_x7_1_0*x7_6 + D_x7_6_0*x7_1 - D_x7_0_0*x7_7 - D_x7_7_0*x7_0;
    const double D_c7_5_1 = D_x7_1_1*x7_6 + D_x7_6_1*x7_1 - D_x7_0_1*x7_7 - D_x7_7_1*x7_0;
    const double D_c7_5_2 = D_x7_1_2*x7_6 + D_x7_6_2*x7_1 - D_x7_0_2*x7_7 - D_x7_7_2*x7_0;
    const double D_c7_5_3 = D_x7_1_3*x7_6 + D_x7_6_3*x7_1 - D_x7_0_3*x7_7 - D_x7_7_3*x7_0;
    const double D_c7_5_4 = D_x7_1_4*x7_6 + D_x7_6_4*x7_1 - D_x7_0_4*x7_7 - D_x7_7_4*x7_0;
    const double D_c7_5_5 = D_x7_1_5*x7_6 + D_x7_6_5*x7_1 - D_x7_0_5*x7_7 - D_x7_7_5*x7_0;
    const double D_c7_5_6 = D_x7_1_6*x7_6 + D_x7_6_6*x7_1 - D_x7_0_6*x7_7 - D_x7_7_6*x7_0;
    const double D_c7_5_7 = D_x7_1_7*x7_6 + D_x7_6_7*x7_1 - D_x7_0_7*x7_7 - D_x7_7_7*x7_0;
    const double D_c7_5_8 = D_x7_1_8*x7_6 + D_x7_6_8*x7_1 - D_x7_0_8*x7_7 - D_x7_7_8*x7_0;
    const double D_c7_6_0 = D_x7_1_0*x7_5 + D_x7_5_0*x7_1 - D_x7_2_0*x7_4 - D_x7_4_0*x7_2;
    const double D_c7_6_1 = D_x7_1_1*x7_5 + D_x7_5_1*x7_1 - D_x7_2_1*x7_4 - D_x7_4_1*x7_2;
    const double D_c7_6_2 = D_x7_1_2*x7_5 + D_x7_5_2*x7_1 - D_x7_2_2*x7_4 - D_x7_4_2*x7_2;
    const double D_c7_6_3 = D_x7_1_3*x7_5 + D_x7_5_3*x7_1 - D_x7_2_3*x7_4 - D_x7_4_3*x7_2;
    const double D_c7_6_4 = D_x7_1_4*x7_5 + D_x7_5_4*x7_1 - D_x7_2_4*x7_4 - D_x7_4_4*x7_2;
    const double D_c7_6_5 = D_x7_1_5*x7_5 + D_x7_5_5*x7_1 - D_x7_2_5*x7_4 - D_x7_4_5*x7_2;
    const double D_c7_6_6 = D_x7_1_6*x7_5 + D_x7_5_6*x7_1 - D_x7_2_6*x7_4 - D_x7_4_6*x7_2;
    const double D_c7_6_7 = D_x7_1_7*x7_5 + D_x7_5_7*x7_1 - D_x7_2_7*x7_4 - D_x7_4_7*x7_2;
    const double D_c7_6_8 = D_x7_1_8*x7_5 + D_x7_5_8*x7_1 - D_x7_2_8*x7_4 - D_x7_4_8*x7_2;
    const double D_c7_7_0 = D_x7_2_0*x7_3 + D_x7_3_0*x7_2 - D_x7_0_0*x7_5 - D_x7_5_0*x7_0;
    const double D_c7_7_1 = D_x7_2_1*x7_3 + D_x7_3_1*x7_2 - D_x7_0_1*x7_5 - D_x7_5_1*x7_0;
    const double D_c7_7_2 = D_x7_2_2*x7_3 + D_x7_3_2*x7_2 - D_x7_0_2*x7_5 - D_x7_5_2*x7_0;
    const double D_c7_7_3 = D_x7_2_3*x7_3 + D_x7_3_3*x7_2 - D_x7_0_3*x7_5 - D_x7_5_3*x7_0;
    const double D_c7_7_4 = D_x7_2_4*x7_3 + D_x7_3_4*x7_2 - D_x7_0_4*x7_5 - D_x7_5_4*x7_0;
    const double D_c7_7_5 = D_x7_2_5*x7_3 + D_x7_3_5*x7_2 - D_x7_0_5*x7_5 - D_x7_5_5*x7_0;
    const double D_c7_7_6 = D_x7_2_6*x7_3 + D_x7_3_6*x7_2 - D_x7_0_6*x7_5 - D_x7_5_6*x7_0;
    const double D_c7_7_7 = D_x7_2_7*x7_3 + D_x7_3_7*x7_2 - D_x7_0_7*x7_5 - D_x7_5_7*x7_0;
    const double D_c7_7_8 = D_x7_2_8*x7_3 + D_x7_3_8*x7_2 - D_x7_0_8*x7_5 - D_x7_5_8*x7_0;
    const double D_c7_8_0 = D_x7_0_0*x7_4 + D_x7_4_0*x7_0 - D_x7_1_0*x7_3 - D_x7_3_0*x7_1;
    const double D_c7_8_1 = D_x7_0_1*x7_4 + D_x7_4_1*x7_0 - D_x7_1_1*x7_3 - D_x7_3_1*x7_1;
    const double D_c7_8_2 = D_x7_0_2*x7_4 + D_x7_4_2*x7_0 - D_x7_1_2*x7_3 - D_x7_3_2*x7_1;
    const double D_c7_8_3 = D_x7_0_3*x7_4 + D_x7_4_3*x7_0 - D_x7_1_3*x7_3 - D_x7_3_3*x7_1;
    const double D_c7_8_4 = D_x7_0_4*x7_4 + D_x7_4_4*x7_0 - D_x7_1_4*x7_3 - D_x7_3_4*x7_1;
    const double D_c7_8_5 = D_x7_0_5*x7_4 + D_x7_4_5*x7_0 - D_x7_1_5*x7_3 - D_x7_3_5*x7_1;
    const double D_c7_8_6 = D_x7_0_6*x7_4 + D_x7_4_6*x7_0 - D_x7_1_6*x7_3 - D_x7_3_6*x7_1;
    const double D_c7_8_7 = D_x7_0_7*x7_4 + D_x7_4_7*x7_0 - D_x7_1_7*x7_3 - D_x7_3_7*x7_1;
    const double D_c7_8_8 = D_x7_0_8*x7_4 + D_x7_4_8*x7_0 - D_x7_1_8*x7_3 - D_x7_3_8*x7_1;
    const double d7 = c7_0*x7_0 + c7_1*x7_1 + c7_2*x7_2;
    const double zt93 = 0.5/d7;
    const double zt94 = 0.5/(d7*d7);
    const double zt95 = c7_0*zt94;
    const double zt96 = c7_1*zt94;
    const double zt97 = c7_2*zt94;
    const double zt98 = c7_3*zt94;
    const double zt99 = c7_4*zt94;
    const double zt100 = c7_5*zt94;
    const double zt101 = c7_6*zt94;
    const double zt102 = c7_7*zt94;
    const double zt103 = c7_8*zt94;
    const double D_d7_0 = D_c7_0_0*x7_0 + D_c7_1_0*x7_1 + D_c7_2_0*x7_2 + D_x7_0_0*c7_0 + D_x7_1_0*c7_1 + D_x7_2_0*c7_2;
    const double D_d7_1 = D_c7_0_1*x7_0 + D_c7_1_1*x7_1 + D_c7_2_1*x7_2 + D_x7_0_1*c7_0 + D_x7_1_1*c7_1 + D_x7_2_1*c7_2;
    const double D_d7_2 = D_c7_0_2*x7_0 + D_c7_1_2*x7_1 + D_c7_2_2*x7_2 + D_x7_0_2*c7_0 + D_x7_1_2*c7_1 + D_x7_2_2*c7_2;
    const double D_d7_3 = D_c7_0_3*x7_0 + D_c7_1_3*x7_1 + D_c7_2_3*x7_2 + D_x7_0_3*c7_0 + D_x7_1_3*c7_1 + D_x7_2_3*c7_2;
    const double D_d7_4 = D_c7_0_4*x7_0 + D_c7_1_4*x7_1 + D_c7_2_4*x7_2 + D_x7_0_4*c7_0 + D_x7_1_4*c7_1 + D_x7_2_4*c7_2;
    const double D_d7_5 = D_c7_0_5*x7_0 + D_c7_1_5*x7_1 + D_c7_2_5*x7_2 + D_x7_0_5*c7_0 + D_x7_1_5*c7_1 + D_x7_2_5*c7_2;
    const double D_d7_6 = D_c7_0_6*x7_0 + D_c7_1_6*x7_1 + D_c7_2_6*x7_2 + D_x7_0_6*c7_0 + D_x7_1_6*c7_1 + D_x7_2_6*c7_2;
    const double D_d7_7 = D_c7_0_7*x7_0 + D_c7_1_7*x7_1 + D_c7_2_7*x7_2 + D_x7_0_7*c7_0 + D_x7_1_7*c7_1 + D_x7_2_7*c7_2;
    const double D_d7_8 = D_c7_0_8*x7_0 + D_c7_1_8*x7_1 + D_c7_2_8*x7_2 + D_x7_0_8*c7_0 + D_x7_1_8*c7_1 + D_x7_2_8*c7_2;
    const double D_x8_0_0 = D_c7_0_0*zt93 + 0.5*D_x7_0_0 - D_d7_0*zt95;
    const double D_x8_0_1 = D_c7_0_1*zt93 + 0.5*D_x7_0_1 - D_d7_1*zt95;
    const double D_x8_0_2 = D_c7_0_2*zt93 + 0.5*D_x7_0_2 - D_d7_2*zt95;
    const double D_x8_0_3 = D_c7_0_3*zt93 + 0.5*D_x7_0_3 - D_d7_3*zt95;
    const double D_x8_0_4 = D_c7_0_4*zt93 + 0.5*D_x7_0_4 - D_d7_4*zt95;
    const double D_x8_0_5 = D_c7_0_5*zt93 + 0.5*D_x7_0_5 - D_d7_5*zt95;
    const double D_x8_0_6 = D_c7_0_6*zt93 + 0.5*D_x7_0_6 - D_d7_6*zt95;
    const double D_x8_0_7 = D_c7_0_7*zt93 + 0.5*D_x7_0_7 - D_d7_7*zt95;
    const double D_x8_0_8 = D_c7_0_8*zt93 + 0.5*D_x7_0_8 - D_d7_8*zt95;
    const double D_x8_1_0 = D_c7_1_0*zt93 + 0.5*D_x7_1_0 - D_d7_0*zt96;
    const double D_x8_1_1 = D_c7_1_1*zt93 + 0.5*D_x7_1_1 - D_d7_1*zt96;
    const double D_x8_1_2 = D_c7_1_2*zt93 + 0.5*D_x7_1_2 - D_d7_2*zt96;
    const double D_x8_1_3 = D_c7_1_3*zt93 + 0.5*D_x7_1_3 - D_d7_3*zt96;
    const double D_x8_1_4 = D_c7_1_4*zt93 + 0.5*D_x7_1_4 - D_d7_4*zt96;
    const double D_x8_1_5 = D_c7_1_5*zt93 + 0.5*D_x7_1_5 - D_d7_5*zt96;
    const double D_x8_1_6 = D_c7_1_6*zt93 + 0.5*D_x7_1_6 - D_d7_6*zt96;
    const double D_x8_1_7 = D_c7_1_7*zt93 + 0.5*D_x7_1_7 - D_d7_7*zt96;
    const double D_x8_1_8 = D_c7_1_8*zt93 + 0.5*D_x7_1_8 - D_d7_8*zt96;
    const double D_x8_2_0 = D_c7_2_0*zt93 + 0.5*D_x7_2_0 - D_d7_0*zt97;
    const double D_x8_2_1 = D_c7_2_1*zt93 + 0.5*D_x7_2_1 - D_d7_1*zt97;
    const double D_x8_2_2 = D_c7_2_2*zt93 + 0.5*D_x7_2_2 - D_d7_2*zt97;
    const double D_x8_2_3 = D_c7_2_3*zt93 + 0.5*D_x7_2_3 - D_d7_3*zt97;
    const double D_x8_2_4 = D_c7_2_4*zt93 + 0.5*D_x7_2_4 - D_d7_4*zt97;
    const double D_x8_2_5 = D_c7_2_5*zt93 + 0.5*D_x7_2_5 - D_d7_5*zt97;
    const double D_x8_2_6 = D_c7_2_6*zt93 + 0.5*D_x7_2_6 - D_d7_6*zt97;
    const double D_x8_2_7 = D_c7_2_7*zt93 + 0.5*D_x7_2_7 - D_d7_7*zt97;
    const double D_x8_2_8 = D_c7_2_8*zt93 + 0.5*D_x7_2_8 - D_d7_8*zt97;
    const double D_x8_3_0 = D_c7_3_0*zt93 + 0.5*D_x7_3_0 - D_d7_0*zt98;
    const double D_x8_3_1 = D_c7_3_1*zt93 + 0.5*D_x7_3_1 - D_d7_1*zt98;
    const double D_x8_3_2 = D_c7_3_2*zt93 + 0.5*D_x7_3_2 - D_d7_2*zt98;
    const double D_x8_3_3 = D_c7_3_3*zt93 + 0.5*D_x7_3_3 - D_d7_3*zt98;
    const double D_x8_3_4 = D_c7_3_4*zt93 + 0.5*D_x7_3_4 - D_d7_4*zt98;
    const double D_x8_3_5 = D_c7_3_5*zt93 + 0.5*D_x7_3_5 - D_d7_5*zt98;
    const double D_x8_3_6 = D_c7_3_6*zt93 + 0.5*D_x7_3_6 - D_d7_6*zt98;
    const double D_x8_3_7 = D_c7_3_7*zt93 + 0.5*D_x7_3_7 - D_d7_7*zt98;
    const double D_x8_3_8 = D_c7_3_8*zt93 + 0.5*D_x7_3_8 - D_d7_8*zt98;
    const double D_x8_4_0 = D_c7_4_0*zt93 + 0.5*D_x7_4_0 - D_d7_0*zt99;
    const double D_x8_4_1 = D_c7_4_1*zt93 + 0.5*D_x7_4_1 - D_d7_1*zt99;
    const double D_x8_4_2 = D_c7_4_2*zt93 + 0.5*D_x7_4_2 - D_d7_2*zt99;
    const double D_x8_4_3 = D_c7_4_3*zt93 + 0.5*D_x7_4_3 - D_d7_3*zt99;
    const double D_x8_4_4 = D_c7_4_4*zt93 + 0.5*D_x7_4_4 - D_d7_4*zt99;
    const double D_x8_4_5 = D_c7_4_5*zt93 + 0.5*D_x7_4_5 - D_d7_5*zt99;
    const double D_x8_4_6 = D_c7_4_6*zt93 + 0.5*D_x7_4_6 - D_d7_6*zt99;
    const double D_x8_4_7 = D_c7_4_7*zt93 + 0.5*D_x7_4_7 - D_d7_7*zt99;
    const double D_x8_4_8 = D_c7_4_8*zt93 + 0.5*D_x7_4_8 - D_d7_8*zt99;
    const double D_x8_5_0 = D_c7_5_0*zt93 + 0.5*D_x7_5_0 - D_d7_0*zt100;
    const double D_x8_5_1 = D_c7_5_1*zt93 + 0.5*D_x7_5_1 - D_d7_1*zt100;
    const double D_x8_5_2 = D_c7_5_2*zt93 + 0.5*D_x7_5_2 - D_d7_2*zt100;
    const double D_x8_5_3 = D_c7_5_3*zt93 + 0.5*D_x7_5_3 - D_d7_3*zt100;
    const double D_x8_5_4 = D_c7_5_4*zt93 + 0.5*D_x7_5_4 - D_d7_4*zt100;
    const double D_x8_5_5 = D_c7_5_5*zt93 + 0.5*D_x7_5_5 - D_d7_5*zt100;
    const double D_x8_5_6 = D_c7_5_6*zt93 + 0.5*D_x7_5_6 - D_d7_6*zt100;
    const double D_x8_5_7 = D_c7_5_7*zt93 + 0.5*D_x7_5_7 - D_d7_7*zt100;
    const double D_x8_5_8 = D_c7_5_8*zt93 + 0.5*D_x7_5_8 - D_d7_8*zt100;
    const double D_x8_6_0 = D_c7_6_0*zt93 + 0.5*D_x7_6_0 - D_d7_0*zt101;
    const double D_x8_6_1 = D_c7_6_1*zt93 + 0.5*D_x7_6_1 - D_d7_1*zt101;
    const double D_x8_6_2 = D_c7_6_2*zt93 + 0.5*D_x7_6_2 - D_d7_2*zt101;
    const double D_x8_6_3 = D_c7_6_3*zt93 + 0.5*D_x7_6_3 - D_d7_3*zt101;
    const double D_x8_6_4 = D_c7_6_4*zt93 + 0.5*D_x7_6_4 - D_d7_4*zt101;
    const double D_x8_6_5 = D_c7_6_5*zt93 + 0.5*D_x7_6_5 - D_d7_5*zt101;
    const double D_x8_6_6 = D_c7_6_6*zt93 + 0.5*D_x7_6_6 - D_d7_6*zt101;
    const double D_x8_6_7 = D_c7_6_7*zt93 + 0.5*D_x7_6_7 - D_d7_7*zt101;
    const double D_x8_6_8 = D_c7_6_8*zt93 + 0.5*D_x7_6_8 - D_d7_8*zt101;
    const double D_x8_7_0 = D_c7_7_0*zt93 + 0.5*D_x7_7_0 - D_d7_0*zt102;
    const double D_x8_7_1 = D_c7_7_1*zt93 + 0.5*D_x7_7_1 - D_d7_1*zt102;
    const double D_x8_7_2 = D_c7_7_2*zt93 + 0.5*D_x7_7_2 - D_d7_2*zt102;
    const double D_x8_7_3 = D_c7_7_3*zt93 + 0.5*D_x7_7_3 - D_d7_3*zt102;
    const double D_x8_7_4 = D_c7_7_4*zt93 + 0.5*D_x7_7_4 - D_d7_4*zt102;
    const double D_x8_7_5 = D_c7_7_5*zt93 + 0.5*D_x7_7_5 - D_d7_5*zt102;
    const double D_x8_7_6 = D_c7_7_6*zt93 + 0.5*D_x7_7_6 - D_d7_6*zt102;
    const double D_x8_7_7 = D_c7_7_7*zt93 + 0.5*D_x7_7_7 - D_d7_7*zt102;
    const double D_x8_7_8 = D_c7_7_8*zt93 + 0.5*D_x7_7_8 - D_d7_8*zt102;
    const double D_x8_8_0 = D_c7_8_0*zt93 + 0.5*D_x7_8_0 - D_d7_0*zt103;
    const double D_x8_8_1 = D_c7_8_1*zt93 + 0.5*D_x7_8_1 - D_d7_1*zt103;
    const double D_x8_8_2 = D_c7_8_2*zt93 + 0.5*D_x7_8_2 - D_d7_2*zt103;
    const double D_x8_8_3 = D_c7_8_3*zt93 + 0.5*D_x7_8_3 - D_d7_3*zt103;
    const double D_x8_8_4 = D_c7_8_4*zt93 + 0.5*D_x7_8_4 - D_d7_4*zt103;
    const double D_x8_8_5 = D_c7_8_5*zt93 + 0.5*D_x7_8_5 - D_d7_5*zt103;
    const double D_x8_8_6 = D_c7_8_6*zt93 + 0.5*D_x7_8_6 - D_d7_6*zt103;
    const double D_x8_8_7 = D_c7_8_7*zt93 + 0.5*D_x7_8_7 - D_d7_7*zt103;
    const double D_x8_8_8 = D_c7_8_8*zt93 + 0.5*D_x7_8_8 - D_d7_8*zt103;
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
void att_quat_to_dcm_tangent_jacobian_f64(const double q[4], double J[27])
{
    double out_R[9];
    att_quat_to_dcm_f64(q, out_R);
    J[0] = 0.0;
    J[1] = -out_R[2];
    J[2] = out_R[1];
    J[3] = out_R[2];
    J[4] = 0.0;
    J[5] = -out_R[0];
    J[6] = -out_R[1];
    J[7] = out_R[0];
    J[8] = 0.0;
    J[9] = 0.0;
    J[10] = -out_R[5];
    J[11] = out_R[4];
    J[12] = out_R[5];
    J[13] = 0.0;
    J[14] = -out_R[3];
    J[15] = -out_R[4];
    J[16] = out_R[3];
    J[17] = 0.0;
    J[18] = 0.0;
    J[19] = -out_R[8];
    J[20] = out_R[7];
    J[21] = out_R[8];
    J[22] = 0.0;
    J[23] = -out_R[6];
    J[24] = -out_R[7];
    J[25] = out_R[6];
    J[26] = 0.0;
}

/*
 * Tangent (attitude-error) Jacobian of quat_rotate: J[i, j] = d out_i / d dtheta_j at dtheta = 0
 * of quat_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation vector (right
 * perturbation); rows = v_rot (3) flattened row-major. Evaluated from quat_to_dcm's outputs (a
 * linear combination found and proven equal to J_q E on |q| = 1).
 * Operations: 30 mul, 20 add, 2 neg, 1 call (worst-case path, called functions included).
 */
void att_quat_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9])
{
    const double v0 = v[0];
    const double v1 = v[1];
    const double v2 = v[2];
    double out_R[9];
    att_quat_to_dcm_f64(q, out_R);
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
void att_quat_to_rotvec_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_rotvec_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_xyz_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_xyz_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_xzy_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_xzy_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_yxz_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_yxz_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_yzx_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_yzx_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_zxy_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_zxy_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_zyx_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_zyx_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_xyx_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_xyx_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_xzx_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_xzx_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_yxy_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_yxy_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_yzy_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_yzy_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_zxz_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_zxz_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_euler_zyz_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_euler_zyz_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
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
void att_quat_to_rpy_tangent_jacobian_f64(const double q[4], double J[9])
{
    const double q0 = q[0];
    const double q1 = q[1];
    const double q2 = q[2];
    const double q3 = q[3];
    double out_J[12];
    att_quat_to_rpy_jacobian_f64(q, out_J);
    const double zt0 = 0.5*q1;
    const double zt1 = 0.5*q2;
    const double zt2 = 0.5*q3;
    const double zt3 = 0.5*q0;
    J[0] = 0.5*out_J[1]*q0 + 0.5*out_J[2]*q3 - out_J[0]*zt0 - out_J[3]*zt1;
    J[1] = 0.5*out_J[2]*q0 + 0.5*out_J[3]*q1 - out_J[0]*zt1 - out_J[1]*zt2;
    J[2] = 0.5*out_J[1]*q2 + 0.5*out_J[3]*q0 - out_J[0]*zt2 - out_J[2]*zt0;
    J[3] = 0.5*out_J[5]*q0 + 0.5*out_J[6]*q3 - out_J[4]*zt0 - out_J[7]*zt1;
    J[4] = 0.5*out_J[6]*q0 + 0.5*out_J[7]*q1 - out_J[4]*zt1 - out_J[5]*zt2;
    J[5] = 0.5*out_J[5]*q2 + 0.5*out_J[7]*q0 - out_J[4]*zt2 - out_J[6]*zt0;
    J[6] = out_J[10]*zt2 + out_J[9]*zt3 - out_J[11]*zt1 - out_J[8]*zt0;
    J[7] = out_J[10]*zt3 + out_J[11]*zt0 - out_J[8]*zt1 - out_J[9]*zt2;
    J[8] = 0.5*out_J[11]*q0 + 0.5*out_J[9]*q2 - out_J[10]*zt0 - out_J[8]*zt2;
}

/*
 * Tangent (attitude-error) Jacobian of quat_inverse_rotate: J[i, j] = d out_i / d dtheta_j at
 * dtheta = 0 of quat_inverse_rotate(q (x) exp(dtheta/2), ...), dtheta a body-frame rotation
 * vector (right perturbation); rows = v_rot (3) flattened row-major. Evaluated from
 * quat_inverse_rotate's outputs (a linear combination found and proven equal to J_q E on |q| =
 * 1).
 * Operations: 18 mul, 15 add, 6 neg, 3 call (worst-case path, called functions included).
 */
void att_quat_inverse_rotate_tangent_jacobian_q_f64(const double q[4], const double v[3], double J[9])
{
    double out_v_rot[3];
    att_quat_inverse_rotate_f64(q, v, out_v_rot);
    J[0] = 0.0;
    J[1] = -out_v_rot[2];
    J[2] = out_v_rot[1];
    J[3] = out_v_rot[2];
    J[4] = 0.0;
    J[5] = -out_v_rot[0];
    J[6] = -out_v_rot[1];
    J[7] = out_v_rot[0];
    J[8] = 0.0;
}
