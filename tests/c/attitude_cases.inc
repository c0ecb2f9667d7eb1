/*
 * attitude_cases.inc - the checks of test_attitude.c for one precision.
 *
 * Included once per precision with REAL (double / float), SFX (_f64 / _f32),
 * PREC ("f64" / "f32"), EPS (machine epsilon of REAL, as double), TINY and the
 * tolerances TOL_* (in units of EPS) defined. Inputs are built in double,
 * rounded to REAL once, and the expected values are computed in double from
 * exactly those rounded inputs, so an error measures the library only.
 */
#define FN(name) XCAT(XCAT(att_, name), SFX)
#define T(name) XCAT(name, SFX)

typedef void (*T(map_fn))(const REAL *in, REAL *out);

static void T(load)(const double *src, REAL *dst, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        dst[i] = (REAL)src[i];
    }
}

static void T(widen)(const REAL *src, double *dst, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        dst[i] = (double)src[i];
    }
}

/* got (REAL) against want (double) within tol_eps * EPS. */
static void T(expect)(const char *what, const REAL *got, const double *want, int n, double tol_eps)
{
    double g[9];
    T(widen)(got, g, n);
    check_close(PREC, what, g, want, n, tol_eps * EPS, EPS);
}

static void T(expect_quat)(const char *what, const REAL *got, const double *want, double tol_eps)
{
    double g[4];
    T(widen)(got, g, 4);
    check_quat_sign(PREC, what, g, want, tol_eps * EPS, EPS);
}

/* ------------------------------------------------------------- quaternions */

static void T(test_quaternions)(void)
{
    const double h = sqrt(0.5);
    const double q90z[4] = {h, 0.0, 0.0, h};
    const double q90x[4] = {h, h, 0.0, 0.0};
    const double q_i[4] = {0.0, 1.0, 0.0, 0.0};
    const double q_j[4] = {0.0, 0.0, 1.0, 0.0};
    const double q_k[4] = {0.0, 0.0, 0.0, 1.0};
    const double q_half[4] = {0.5, 0.5, 0.5, 0.5};  /* 120 deg about (1,1,1) */
    const double p_int[4] = {1.0, 2.0, 3.0, 4.0};
    const double q_int[4] = {5.0, 6.0, 7.0, 8.0};
    /* by hand: w = 5 - (12 + 21 + 32); v = 1*(6,7,8) + 5*(2,3,4) + (2,3,4)x(6,7,8) */
    const double pq_int[4] = {-60.0, 12.0, 30.0, 24.0};
    const double R90z[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    const double R180x[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    const double R_half[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};  /* R_z(90) R_x(90) */
    const double k_pos[4] = {0.0, 0.0, 0.0, 1.0};
    const double k_neg[4] = {0.0, 0.0, 0.0, -1.0};
    const double minus_one[4] = {-1.0, 0.0, 0.0, 0.0};
    const double conj_int[4] = {1.0, -2.0, -3.0, -4.0};
    const double ones[4] = {1.0, 1.0, 1.0, 1.0};
    const double q34[4] = {3.0, 0.0, 4.0, 0.0};
    const double q34_unit[4] = {0.6, 0.0, 0.8, 0.0};
    const double ex[3] = {1.0, 0.0, 0.0};
    const double ey[3] = {0.0, 1.0, 0.0};
    const double v123[3] = {1.0, 2.0, 3.0};
    const double v312[3] = {3.0, 1.0, 2.0};  /* R_half (1, 2, 3) */
    const double S123[9] = {0, -3, 2, 3, 0, -1, -2, 1, 0};
    REAL a[4], b[4], v[3], out[9];

    T(load)(q90z, a, 4);
    FN(quat_to_dcm)(a, out);
    T(expect)("quat_to_dcm 90 deg about z", out, R90z, 9, TOL_ALG);
    T(load)(q_i, a, 4);
    FN(quat_to_dcm)(a, out);
    T(expect)("quat_to_dcm 180 deg about x (exact)", out, R180x, 9, 0);
    T(load)(q_half, a, 4);
    FN(quat_to_dcm)(a, out);
    T(expect)("quat_to_dcm 120 deg about (1,1,1) (exact)", out, R_half, 9, 0);

    T(load)(q_i, a, 4);
    T(load)(q_j, b, 4);
    FN(quat_multiply)(a, b, out);
    T(expect)("quat_multiply i j = k (exact)", out, k_pos, 4, 0);
    FN(quat_multiply)(b, a, out);
    T(expect)("quat_multiply j i = -k (exact)", out, k_neg, 4, 0);
    T(load)(q_k, a, 4);
    FN(quat_multiply)(a, a, out);
    T(expect)("quat_multiply k k = -1 (exact)", out, minus_one, 4, 0);
    T(load)(p_int, a, 4);
    T(load)(q_int, b, 4);
    FN(quat_multiply)(a, b, out);
    T(expect)("quat_multiply integer quaternions (exact)", out, pq_int, 4, 0);
    T(load)(q90z, a, 4);
    T(load)(q90x, b, 4);
    FN(quat_multiply)(a, b, out);
    T(expect)("quat_multiply q_z(90) q_x(90)", out, q_half, 4, TOL_ALG);

    T(load)(p_int, a, 4);
    FN(quat_conjugate)(a, out);
    T(expect)("quat_conjugate (exact)", out, conj_int, 4, 0);
    T(load)(ones, a, 4);
    FN(quat_normalize)(a, out);
    T(expect)("quat_normalize [1,1,1,1] (exact)", out, q_half, 4, 0);
    T(load)(q34, a, 4);
    FN(quat_normalize)(a, out);
    T(expect)("quat_normalize [3,0,4,0]", out, q34_unit, 4, TOL_ALG);

    T(load)(q90z, a, 4);
    T(load)(ex, v, 3);
    FN(quat_rotate)(a, v, out);
    T(expect)("quat_rotate x by 90 deg about z", out, ey, 3, TOL_ALG);
    T(load)(q_half, a, 4);
    T(load)(v123, v, 3);
    FN(quat_rotate)(a, v, out);
    T(expect)("quat_rotate by 120 deg about (1,1,1)", out, v312, 3, TOL_ALG);
    FN(skew)(v, out);
    T(expect)("skew (exact)", out, S123, 9, 0);
}

/* ------------------------------------------------------------- axis-angle */

static void T(test_axis_angle)(void)
{
    const double h = sqrt(0.5);
    const double ez[3] = {0.0, 0.0, 1.0};
    const double ex[3] = {1.0, 0.0, 0.0};
    const double ey[3] = {0.0, 1.0, 0.0};
    const double q90z[4] = {h, 0.0, 0.0, h};
    const double R90z[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    const double R180x[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    REAL k[3], v[3], out[9];
    const REAL quarter = (REAL)(0.5 * PI);

    T(load)(ez, k, 3);
    T(load)(ex, v, 3);
    FN(rodrigues_rotate)(k, quarter, v, out);
    T(expect)("rodrigues_rotate x by 90 deg about z", out, ey, 3, TOL_ALG);
    FN(axis_angle_to_dcm)(k, quarter, out);
    T(expect)("axis_angle_to_dcm 90 deg about z", out, R90z, 9, TOL_ALG);
    FN(axis_angle_to_quat)(k, quarter, out);
    T(expect)("axis_angle_to_quat 90 deg about z", out, q90z, 4, TOL_ALG);
    T(load)(ex, k, 3);
    FN(axis_angle_to_dcm)(k, (REAL)PI, out);
    T(expect)("axis_angle_to_dcm 180 deg about x", out, R180x, 9, TOL_ALG);
}

/* --------------------------------------------------------- rotation vectors */

static void T(test_rotvec)(void)
{
    const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double zero3[3] = {0.0, 0.0, 0.0};
    const double unit_q[4] = {1.0, 0.0, 0.0, 0.0};
    const double tiny_x[3] = {TINY, 0.0, 0.0};
    const double R_tiny_x[9] = {1, 0, 0, 0, 1, -TINY, 0, TINY, 1};  /* I + [phi]x */
    const double tiny_y[3] = {0.0, TINY, 0.0};
    const double q_tiny_y[4] = {1.0, 0.0, 0.5 * TINY, 0.0};
    const double quarter_z[3] = {0.0, 0.0, 0.5 * PI};
    const double R90z[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    const double half_x[3] = {PI, 0.0, 0.0};
    const double R180x[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    const double phi_small[3] = {0.1, 0.2, 0.3};
    const double h = sqrt(0.5);
    const double q_i[4] = {0.0, 1.0, 0.0, 0.0};
    const double q_k[4] = {0.0, 0.0, 0.0, 1.0};
    const double q90z_neg[4] = {-h, 0.0, 0.0, -h};  /* = q_z(90) with w < 0 */
    const double R180y[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
    const double pi_y[4] = {0.0, PI, 0.0, 0.0};
    double w[9], got[4];
    REAL phi[3], q[4], out[9];

    T(load)(zero3, phi, 3);
    FN(rotvec_to_dcm)(phi, out);
    T(expect)("rotvec_to_dcm phi = 0 is I (exact)", out, I3, 9, 0);
    FN(rotvec_to_quat)(phi, out);
    T(expect)("rotvec_to_quat phi = 0 (exact)", out, unit_q, 4, 0);
    T(load)(tiny_x, phi, 3);
    FN(rotvec_to_dcm)(phi, out);
    T(expect)("rotvec_to_dcm |phi| = TINY is I + [phi]x", out, R_tiny_x, 9, 2.0 * TINY);
    T(load)(tiny_y, phi, 3);
    FN(rotvec_to_quat)(phi, out);
    T(expect)("rotvec_to_quat |phi| = TINY", out, q_tiny_y, 4, 2.0 * TINY);
    T(load)(quarter_z, phi, 3);
    FN(rotvec_to_dcm)(phi, out);
    T(expect)("rotvec_to_dcm 90 deg about z", out, R90z, 9, TOL_ALG);
    T(load)(half_x, phi, 3);
    FN(rotvec_to_dcm)(phi, out);
    T(expect)("rotvec_to_dcm 180 deg about x", out, R180x, 9, TOL_ALG);

    T(load)(phi_small, phi, 3);
    FN(rotvec_to_dcm_small)(phi, out);
    T(widen)(phi, w, 3);
    {
        const double want[9] = {1.0, -w[2], w[1], w[2], 1.0, -w[0], -w[1], w[0], 1.0};
        T(expect)("rotvec_to_dcm_small is I + [phi]x (exact)", out, want, 9, 0);
    }

    T(load)(q_i, q, 4);
    FN(quat_to_rotvec)(q, out);
    T(expect)("quat_to_rotvec 180 deg about x", out, half_x, 3, TOL_ALG);
    T(load)(q_k, q, 4);
    FN(quat_to_rotvec)(q, out);
    {
        const double want[3] = {0.0, 0.0, PI};
        T(expect)("quat_to_rotvec 180 deg about z", out, want, 3, TOL_ALG);
    }
    T(load)(q90z_neg, q, 4);
    FN(quat_to_rotvec)(q, out);
    T(expect)("quat_to_rotvec of -q_z(90) (w < 0)", out, quarter_z, 3, TOL_ALG);
    T(load)(unit_q, q, 4);
    FN(quat_to_rotvec)(q, out);
    T(expect)("quat_to_rotvec identity (exact)", out, zero3, 3, 0);

    T(load)(R180y, out, 9);
    FN(dcm_to_rotvec)(out, q);
    T(widen)(q, got, 3);
    got[3] = 0.0;  /* phi and -phi are the same rotation at 180 deg: compare up to sign */
    check_quat_sign(PREC, "dcm_to_rotvec 180 deg about y", got, pi_y, TOL_ALG * EPS, EPS);
}

/* ---------------------------------------------------- DCM to quaternion */

static void T(test_dcm_to_quat)(void)
{
    const double I3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    const double Rx[9] = {1, 0, 0, 0, -1, 0, 0, 0, -1};
    const double Ry[9] = {-1, 0, 0, 0, 1, 0, 0, 0, -1};
    const double Rz[9] = {-1, 0, 0, 0, -1, 0, 0, 0, 1};
    const double R90z[9] = {0, -1, 0, 1, 0, 0, 0, 0, 1};
    const double R_half[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    const double q1[4] = {1, 0, 0, 0};
    const double qx[4] = {0, 1, 0, 0};
    const double qy[4] = {0, 0, 1, 0};
    const double qz[4] = {0, 0, 0, 1};
    const double h = sqrt(0.5);
    const double q90z[4] = {h, 0.0, 0.0, h};
    const double q_half[4] = {0.5, 0.5, 0.5, 0.5};
    REAL R[9], q[4];

    T(load)(I3, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect)("dcm_to_quat I (exact)", q, q1, 4, 0);
    T(load)(Rx, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect_quat)("dcm_to_quat diag(1,-1,-1) = [0,1,0,0] (exact)", q, qx, 0);
    T(load)(Ry, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect_quat)("dcm_to_quat diag(-1,1,-1) = [0,0,1,0] (exact)", q, qy, 0);
    T(load)(Rz, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect_quat)("dcm_to_quat diag(-1,-1,1) = [0,0,0,1] (exact)", q, qz, 0);
    T(load)(R90z, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect)("dcm_to_quat 90 deg about z (w >= 0)", q, q90z, 4, TOL_ALG);
    T(load)(R_half, R, 9);
    FN(dcm_to_quat)(R, q);
    T(expect)("dcm_to_quat 120 deg about (1,1,1) (w >= 0)", q, q_half, 4, TOL_ALG);
}

/* ------------------------------------------------------------ round trips */

static void T(test_round_trips)(void)
{
    /* one quaternion per branch of Shepperd's method (largest |w|, |x|, |y|, |z|) */
    static const double quats[5][4] = {
        {0.9, 0.1, -0.3, 0.2}, {0.1, 0.9, 0.3, -0.2}, {-0.2, 0.3, 0.9, 0.1},
        {0.1, -0.2, 0.3, 0.9}, {0.5, 0.5, -0.5, 0.5},
    };
    static const double rotvecs[5][3] = {
        {0.1, -0.2, 0.3}, {1.0, 2.0, -0.5}, {3.0, 0.1, -0.2}, {-0.05, 0.0, 3.1}, {1e-8, 2e-8, -1e-8},
    };
    char what[96];
    int k;
    for (k = 0; k < 5; k++) {
        const double n = sqrt(quats[k][0] * quats[k][0] + quats[k][1] * quats[k][1]
                              + quats[k][2] * quats[k][2] + quats[k][3] * quats[k][3]);
        double qd[4], wq[4], wR[9];
        REAL q[4], R[9], back[4];
        int i;
        for (i = 0; i < 4; i++) {
            qd[i] = quats[k][i] / n;
        }
        T(load)(qd, q, 4);
        T(widen)(q, wq, 4);
        sandwich_dcm(wq, wR);
        FN(quat_to_dcm)(q, R);
        snprintf(what, sizeof what, "quat_to_dcm = sandwich product #%d", k);
        T(expect)(what, R, wR, 9, TOL_ALG);
        FN(dcm_to_quat)(R, back);
        snprintf(what, sizeof what, "q -> R -> q up to sign #%d", k);
        T(expect_quat)(what, back, wq, TOL_ALG);
    }
    for (k = 0; k < 5; k++) {
        double wphi[3], wR[9], S[9], S2[9];
        REAL phi[3], q[4], R[9], back[3];
        double t, a, b;
        int i;
        T(load)(rotvecs[k], phi, 3);
        T(widen)(phi, wphi, 3);
        t = norm3(wphi);
        FN(rotvec_to_quat)(phi, q);
        FN(quat_to_rotvec)(q, back);
        snprintf(what, sizeof what, "rotvec -> q -> rotvec #%d (relative)", k);
        T(expect)(what, back, wphi, 3, TOL_ALG * t);
        FN(rotvec_to_dcm)(phi, R);
        FN(dcm_to_rotvec)(R, back);
        snprintf(what, sizeof what, "rotvec -> R -> rotvec #%d (relative)", k);
        T(expect)(what, back, wphi, 3, TOL_ANG * t);
        if (t < 0.1) {
            continue;
        }
        /* R = I + sin t / t [phi]x + (1 - cos t) / t^2 [phi]x^2 (well conditioned for t >= 0.1) */
        memset(S, 0, sizeof S);
        S[1] = -wphi[2], S[2] = wphi[1], S[3] = wphi[2];
        S[5] = -wphi[0], S[6] = -wphi[1], S[7] = wphi[0];
        matmul3(S, S, S2);
        a = sin(t) / t;
        b = (1.0 - cos(t)) / (t * t);
        for (i = 0; i < 9; i++) {
            wR[i] = (i % 4 == 0 ? 1.0 : 0.0) + a * S[i] + b * S2[i];
        }
        snprintf(what, sizeof what, "rotvec_to_dcm = exp([phi]x) #%d", k);
        T(expect)(what, R, wR, 9, TOL_DCM);
    }
}

/* ------------------------------------------------------------ Euler angles */

struct T(sequence) {
    const char *name;
    int axes[3];
    T(map_fn) to_dcm, to_quat, from_quat, from_dcm;
};

#define SEQUENCE(s, a1, a2, a3)                                                             \
    {                                                                                       \
        #s, {a1, a2, a3}, FN(euler_##s##_to_dcm), FN(euler_##s##_to_quat),                  \
            FN(quat_to_euler_##s), FN(dcm_to_euler_##s)                                     \
    }

static const struct T(sequence) T(sequences)[12] = {
    SEQUENCE(xyz, 0, 1, 2), SEQUENCE(xzy, 0, 2, 1), SEQUENCE(yxz, 1, 0, 2),
    SEQUENCE(yzx, 1, 2, 0), SEQUENCE(zxy, 2, 0, 1), SEQUENCE(zyx, 2, 1, 0),
    SEQUENCE(xyx, 0, 1, 0), SEQUENCE(xzx, 0, 2, 0), SEQUENCE(yxy, 1, 0, 1),
    SEQUENCE(yzy, 1, 2, 1), SEQUENCE(zxz, 2, 0, 2), SEQUENCE(zyz, 2, 1, 2),
};

static void T(test_euler_regular)(const struct T(sequence) *s, const double angles[3], int k)
{
    char what[96];
    double wa[3], wR[9], wq[4];
    REAL a[3], R[9], q[4], got[9], back[3];
    T(load)(angles, a, 3);
    T(widen)(a, wa, 3);
    sequence_dcm(s->axes, wa, wR);
    sequence_quat(s->axes, wa, wq);

    s->to_dcm(a, got);
    snprintf(what, sizeof what, "euler_%s_to_dcm = product of elementary DCMs #%d", s->name, k);
    T(expect)(what, got, wR, 9, TOL_DCM);
    s->to_quat(a, got);
    snprintf(what, sizeof what, "euler_%s_to_quat = product of elementary quaternions #%d", s->name, k);
    T(expect_quat)(what, got, wq, TOL_ALG);

    T(load)(wR, R, 9);
    T(widen)(R, wR, 9);
    s->from_dcm(R, back);
    snprintf(what, sizeof what, "dcm_to_euler_%s angles #%d", s->name, k);
    T(expect)(what, back, wa, 3, TOL_ANG);
    s->to_dcm(back, got);
    snprintf(what, sizeof what, "R -> %s angles -> R #%d", s->name, k);
    T(expect)(what, got, wR, 9, TOL_DCM);

    T(load)(wq, q, 4);
    T(widen)(q, wq, 4);
    s->from_quat(q, back);
    snprintf(what, sizeof what, "quat_to_euler_%s angles #%d", s->name, k);
    T(expect)(what, back, wa, 3, TOL_ANG);
    s->to_quat(back, got);
    snprintf(what, sizeof what, "q -> %s angles -> q #%d", s->name, k);
    T(expect_quat)(what, got, wq, TOL_DCM);
}

/* At gimbal lock only a1 +- a3 is determined: third angle exactly 0, middle
 * angle at its lock value, and the angles describe the same rotation. */
static void T(test_euler_lock)(const struct T(sequence) *s, double c2, double s2, int k)
{
    const double t1 = 0.4, t3 = 0.3;
    const double mid = atan2(s2, c2);
    const double lock_angles[3] = {t1, mid, t3};
    char what[96];
    double wR[9], wq[4], first;
    REAL R[9], q[4], got[9], back[3];

    lock_dcm(s->axes, t1, c2, s2, t3, wR);
    T(load)(wR, R, 9);
    T(widen)(R, wR, 9);
    s->from_dcm(R, back);
    snprintf(what, sizeof what, "dcm_to_euler_%s at lock #%d: third angle exactly 0", s->name, k);
    check_true(PREC, what, back[2] == 0);
    snprintf(what, sizeof what, "dcm_to_euler_%s at lock #%d: middle angle", s->name, k);
    T(expect)(what, &back[1], &mid, 1, TOL_ANG);
    first = (double)back[0];
    snprintf(what, sizeof what, "dcm_to_euler_%s at lock #%d: first angle = a1 +- a3", s->name, k);
    check_true(PREC, what, fabs(wrap_pi(first - (t1 + t3))) <= TOL_ANG * EPS
                               || fabs(wrap_pi(first - (t1 - t3))) <= TOL_ANG * EPS);
    s->to_dcm(back, got);
    snprintf(what, sizeof what, "R -> %s angles -> R at lock #%d", s->name, k);
    T(expect)(what, got, wR, 9, TOL_DCM);

    sequence_quat(s->axes, lock_angles, wq);
    T(load)(wq, q, 4);
    T(widen)(q, wq, 4);
    s->from_quat(q, back);
    snprintf(what, sizeof what, "quat_to_euler_%s at lock #%d: third angle exactly 0", s->name, k);
    check_true(PREC, what, back[2] == 0);
    s->to_quat(back, got);
    snprintf(what, sizeof what, "q -> %s angles -> q at lock #%d", s->name, k);
    T(expect_quat)(what, got, wq, TOL_DCM);
}

static void T(test_euler)(void)
{
    int i, k;
    for (i = 0; i < 12; i++) {
        const struct T(sequence) *s = &T(sequences)[i];
        const int proper = s->axes[0] == s->axes[2];
        for (k = 0; k < 3; k++) {
            T(test_euler_regular)(s, proper ? proper_angles[k] : tait_bryan_angles[k], k);
        }
        if (proper) {
            T(test_euler_lock)(s, 1.0, 0.0, 0);   /* middle 0 */
            T(test_euler_lock)(s, -1.0, 0.0, 1);  /* middle pi */
        } else {
            T(test_euler_lock)(s, 0.0, 1.0, 0);   /* middle +pi/2 */
            T(test_euler_lock)(s, 0.0, -1.0, 1);  /* middle -pi/2 */
        }
    }
}

/* ----------------------------------------------- rpy (zyx) and att (zxy) */

static void T(test_rpy_att)(void)
{
    const int zyx[3] = {2, 1, 0};
    const int zxy[3] = {2, 0, 1};
    const double rpy_in[3] = {0.1, -0.2, 0.3};  /* roll, pitch, yaw */
    const double att_in[3] = {0.2, -0.1, 0.3};  /* pitch (x), roll (y), yaw */
    const double single[3] = {0.5, 0.0, 0.0};
    double w[3], seq[3], wR[9], wq[4];
    REAL a[3], R[9], q[4], got[9], back[3];

    T(load)(rpy_in, a, 3);
    T(widen)(a, w, 3);
    seq[0] = w[2], seq[1] = w[1], seq[2] = w[0];  /* R = R_z(yaw) R_y(pitch) R_x(roll) */
    sequence_dcm(zyx, seq, wR);
    sequence_quat(zyx, seq, wq);
    FN(rpy_to_dcm)(a, got);
    T(expect)("rpy_to_dcm = R_z(yaw) R_y(pitch) R_x(roll)", got, wR, 9, TOL_DCM);
    FN(rpy_to_quat)(a, got);
    T(expect_quat)("rpy_to_quat = q_z(yaw) q_y(pitch) q_x(roll)", got, wq, TOL_ALG);
    T(load)(wR, R, 9);
    FN(dcm_to_rpy)(R, back);
    T(expect)("dcm_to_rpy", back, w, 3, TOL_ANG);
    T(load)(wq, q, 4);
    FN(quat_to_rpy)(q, back);
    T(expect)("quat_to_rpy", back, w, 3, TOL_ANG);

    T(load)(att_in, a, 3);
    T(widen)(a, w, 3);
    seq[0] = w[2], seq[1] = w[0], seq[2] = w[1];  /* R = R_z(yaw) R_x(pitch) R_y(roll) */
    sequence_dcm(zxy, seq, wR);
    FN(att_to_dcm)(a, got);
    T(expect)("att_to_dcm = R_z(yaw) R_x(pitch) R_y(roll)", got, wR, 9, TOL_DCM);
    T(load)(wR, R, 9);
    FN(dcm_to_att)(R, back);
    T(expect)("dcm_to_att", back, w, 3, TOL_ANG);

    T(load)(single, a, 3);
    FN(rpy_to_dcm)(a, R);
    T(widen)(R, wR, 9);
    FN(att_to_dcm)(a, got);
    T(expect)("rpy [0.5,0,0] and att [0.5,0,0] are both 0.5 rad about x", got, wR, 9, TOL_ALG);
}

/* ------------------------------------------- outputs may alias inputs */

static void T(test_aliasing)(void)
{
    const double pd[4] = {0.5, -0.5, 0.5, 0.5};
    const double qd[4] = {0.9, 0.1, -0.3, 0.2};
    const double vd[3] = {1.0, -2.0, 0.5};
    const double Rd[9] = {0, 0, 1, 1, 0, 0, 0, 1, 0};
    REAL p[4], q[4], v[3], buf[9], ref[9];
    double want[9];

    T(load)(pd, p, 4);
    T(load)(qd, q, 4);
    T(load)(vd, v, 3);
    FN(quat_multiply)(p, q, ref);
    T(widen)(ref, want, 4);
    memcpy(buf, p, sizeof p);
    FN(quat_multiply)(buf, q, buf);
    T(expect)("quat_multiply(p, q, p) in place", buf, want, 4, 0);
    memcpy(buf, q, sizeof q);
    FN(quat_multiply)(p, buf, buf);
    T(expect)("quat_multiply(p, q, q) in place", buf, want, 4, 0);
    memcpy(buf, q, sizeof q);
    FN(quat_multiply)(buf, buf, buf);
    FN(quat_multiply)(q, q, ref);
    T(widen)(ref, want, 4);
    T(expect)("quat_multiply(q, q, q) in place", buf, want, 4, 0);

    FN(quat_rotate)(q, v, ref);
    T(widen)(ref, want, 3);
    memcpy(buf, v, sizeof v);
    FN(quat_rotate)(q, buf, buf);
    T(expect)("quat_rotate(q, v, v) in place", buf, want, 3, 0);

    FN(quat_to_rotvec)(q, ref);
    T(widen)(ref, want, 3);
    memcpy(buf, q, sizeof q);
    FN(quat_to_rotvec)(buf, buf);
    T(expect)("quat_to_rotvec(q, q) in place", buf, want, 3, 0);

    memcpy(buf, v, sizeof v);
    buf[3] = 0;
    FN(rotvec_to_quat)(v, ref);
    T(widen)(ref, want, 4);
    FN(rotvec_to_quat)(buf, buf);
    T(expect)("rotvec_to_quat(phi, phi) in place", buf, want, 4, 0);

    T(load)(Rd, buf, 9);
    FN(dcm_to_quat)(buf, ref);
    T(widen)(ref, want, 4);
    FN(dcm_to_quat)(buf, buf);
    T(expect)("dcm_to_quat(R, R) in place", buf, want, 4, 0);

    T(load)(Rd, buf, 9);
    FN(dcm_to_euler_zyx)(buf, ref);
    T(widen)(ref, want, 3);
    FN(dcm_to_euler_zyx)(buf, buf);
    T(expect)("dcm_to_euler_zyx(R, R) in place", buf, want, 3, 0);

    memcpy(buf, q, sizeof q);
    FN(quat_to_dcm)(q, ref);
    T(widen)(ref, want, 9);
    FN(quat_to_dcm)(buf, buf);
    T(expect)("quat_to_dcm(q, q) in place", buf, want, 9, 0);
}

static void T(run_all)(void)
{
    T(test_quaternions)();
    T(test_axis_angle)();
    T(test_rotvec)();
    T(test_dcm_to_quat)();
    T(test_round_trips)();
    T(test_euler)();
    T(test_rpy_att)();
    T(test_aliasing)();
}

#undef SEQUENCE
#undef FN
#undef T
