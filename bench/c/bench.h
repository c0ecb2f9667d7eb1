/* Shared declarations of the C timing driver (speed_main.c) and the case
 * table that bench/cspeed.py generates into the build directory (cases.c). */
#ifndef BENCH_H
#define BENCH_H

#define BENCH_POOL 1024                 /* precomputed valid inputs per kind */
#define BENCH_MASK (BENCH_POOL - 1)

/* input pools, filled by speed_main.c: unit quaternions, their DCMs, rotation
 * vectors (|phi| < pi), Euler angles, unit axes, angles, vectors */
extern double Q64[4 * BENCH_POOL], R64[9 * BENCH_POOL], PHI64[3 * BENCH_POOL], ANG64[3 * BENCH_POOL];
extern double K64[3 * BENCH_POOL], TH64[BENCH_POOL], V64[3 * BENCH_POOL];
extern float Q32[4 * BENCH_POOL], R32[9 * BENCH_POOL], PHI32[3 * BENCH_POOL], ANG32[3 * BENCH_POOL];
extern float K32[3 * BENCH_POOL], TH32[BENCH_POOL], V32[3 * BENCH_POOL];
extern double OUT64[16];
extern float OUT32[16];

struct bench_case {
    const char *name;       /* kernel name, e.g. quat_to_dcm */
    const char *prec;       /* f64 / f32 */
    const char *impl;       /* ours / eigen / textbook / empty */
    const char *sig;        /* signature id (for the empty-call baseline) */
    void (*loop)(int n);    /* n calls over the pools; the callee lives in another TU */
};

extern const struct bench_case BENCH_CASES[];
extern const int BENCH_NCASES;

#endif
