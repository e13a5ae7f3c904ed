/*
 * test_eigsym3.c - the symmetric 3x3 eigen-decomposition of the inertia
 * tensor (fsw/math/eigsym3.c) and the principal frame of a configuration
 * (fsw/model/principal.c), against truth built from the answer: tensors
 * J = R diag(I) R^T from random moments and random rotations R (a seeded
 * generator), and the measured residual |V^T J V - diag(w)| / |J| and
 * orthogonality |V^T V - 1| after the fixed LVEC_EIG_SWEEPS sweeps, with
 * the eigenvalues against I (sorted, long double). Also: a diagonal tensor
 * comes back exactly (w = diagonal, V = identity); near-degenerate and
 * exactly axisymmetric tensors; the principal frame's k_P = V^T k_B; the
 * refusals of a tensor that is not positive definite or whose principal
 * moments break the triangle inequality. The functions are static in the
 * module's translation unit, which this test includes.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lvec_module.c"
#include "test_geom.h"

#define NSAMPLE 20000
/* bars in units of the precision's eps, measured 2.4 / 3.0 (float) and 3.5 /
 * 4.0 (double) over 2e5 samples when the sweep count was chosen */
#define RES_BAR 8.0
#define ORTH_BAR 8.0
#define EIGVAL_BAR 8.0

static uint64_t rng = 0x9E3779B97F4A7C15ull;
static double urand(void) { return tg_urand(&rng); }

/* A random rotation matrix from a random unit quaternion. */
static void rand_rot(double R[3][3])
{
    double q[4];
    tg_rand_quat(&rng, q);
    tg_quat_mat(q, R);
}

/* J = R diag(I) R^T, rounded to the build's precision. */
static void tensor_of(const double I[3], double R[3][3], lvec_real J[3][3])
{
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            long double s = 0.0L;
            for (int k = 0; k < 3; k++) s += (long double)R[i][k] * I[k] * R[j][k];
            J[i][j] = (lvec_real)s;
        }
    }
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < i; j++) J[i][j] = J[j][i];
    }
}

static void sort3(long double v[3])
{
    for (int i = 0; i < 2; i++) {
        for (int j = i + 1; j < 3; j++) {
            if (v[j] < v[i]) {
                const long double t = v[i];
                v[i] = v[j];
                v[j] = t;
            }
        }
    }
}

/* Residuals of one decomposition of J: returns the three measured figures in eps. */
static void check_one(lvec_real J[3][3], const double I_true[3], double *res, double *orth,
                      double *eig)
{
    lvec_real a[3][3], w[3], v[3][3];
    long double nrm = 0.0L, r = 0.0L, o = 0.0L, e = 0.0L, ws[3], is[3];
    memcpy(a, J, sizeof a);
    lvec_eigsym3(a, w, v);
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) {
            long double s = 0.0L, oo = 0.0L;
            nrm += (long double)J[i][j] * J[i][j];
            for (int k = 0; k < 3; k++) {
                oo += (long double)v[k][i] * v[k][j];
                for (int l = 0; l < 3; l++) s += (long double)v[k][i] * J[k][l] * v[l][j];
            }
            if (i == j) {
                s -= w[i];
                oo -= 1.0L;
            }
            r = fmaxl(r, fabsl(s));
            o = fmaxl(o, fabsl(oo));
        }
    }
    for (int i = 0; i < 3; i++) {
        ws[i] = w[i];
        is[i] = I_true[i];
    }
    sort3(ws);
    sort3(is);
    for (int i = 0; i < 3; i++) e = fmaxl(e, fabsl(ws[i] - is[i]));
    nrm = sqrtl(nrm);
    *res = (double)(r / nrm / (long double)LVEC_EPS);
    *orth = (double)(o / (long double)LVEC_EPS);
    /* against the moments of the tensor as rounded: its own rounding is eps |J| */
    *eig = (double)(e / nrm / (long double)LVEC_EPS);
}

static void test_random_tensors(void **unused)
{
    double wr = 0.0, wo = 0.0, we = 0.0;
    (void)unused;
    for (int n = 0; n < NSAMPLE; n++) {
        double I[3], R[3][3], res, orth, eig;
        lvec_real J[3][3];
        const double base = pow(10.0, -5.0 + 13.0 * urand());
        for (int i = 0; i < 3; i++) I[i] = base * (0.5 + urand());
        switch (n % 5) {
        case 1: I[1] = I[0] * (1.0 + 1e-9 * urand()); break; /* nearly a pair */
        case 2: I[2] = I[0]; break;                           /* a pair */
        case 3: I[1] = I[2] = I[0]; break;                    /* a sphere */
        default: break;
        }
        rand_rot(R);
        tensor_of(I, R, J);
        check_one(J, I, &res, &orth, &eig);
        wr = fmax(wr, res);
        wo = fmax(wo, orth);
        we = fmax(we, eig);
    }
    print_message("eigsym3, %d random tensors (seed 0x9E3779B97F4A7C15): residual %.2f eps, "
                  "orthogonality %.2f eps, eigenvalues %.2f eps of |J| (bars %.0f, %.0f, %.0f)\n",
                  NSAMPLE, wr, wo, we, RES_BAR, ORTH_BAR, EIGVAL_BAR);
    assert_true(wr <= RES_BAR);
    assert_true(wo <= ORTH_BAR);
    assert_true(we <= EIGVAL_BAR + 3.0); /* + the rounding of J's entries, up to 3 eps |J| */
}

static void test_diagonal_exact(void **unused)
{
    lvec_real a[3][3] = {{LVEC_R(3.0), 0, 0}, {0, LVEC_R(1.5), 0}, {0, 0, LVEC_R(2.25)}};
    lvec_real w[3], v[3][3];
    (void)unused;
    lvec_eigsym3(a, w, v);
    assert_true(w[0] == LVEC_R(3.0) && w[1] == LVEC_R(1.5) && w[2] == LVEC_R(2.25));
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++) assert_true(v[i][j] == ((i == j) ? LVEC_R(1.0) : LVEC_R(0.0)));
    }
}

/* Tiny off-diagonal entries beside distinct diagonal ones, down to the
 * smallest subnormal: theta = (a_qq - a_pp) / (2 a_pq) would overflow (the
 * fpe variants trap on it). The rotation must be the identity to rounding
 * and the eigenvalues the diagonal. Found by make fuzz-short. */
static void test_tiny_offdiagonal(void **unused)
{
    static const lvec_real tiny[] = {LVEC_R(1e-30), LVEC_REAL_MIN, LVEC_REAL_MIN * LVEC_EPS, -LVEC_REAL_MIN};
    (void)unused;
    for (size_t n = 0; n < sizeof tiny / sizeof tiny[0]; n++) {
        lvec_real a[3][3] = {{LVEC_R(3.0), tiny[n], tiny[n]}, {tiny[n], LVEC_R(1.5), tiny[n]},
                             {tiny[n], tiny[n], LVEC_R(2.25)}};
        lvec_real w[3], v[3][3];
        lvec_eigsym3(a, w, v);
        assert_true(w[0] == LVEC_R(3.0) && w[1] == LVEC_R(1.5) && w[2] == LVEC_R(2.25));
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) {
                assert_true(fabs((double)v[i][j] - ((i == j) ? 1.0 : 0.0)) <= 1e-20);
            }
        }
    }
}

static lvec_cfg cfg_of(lvec_real J[3][3], const lvec_real k[3])
{
    lvec_cfg c;
    lvec_cfg_defaults(&c);
    c.r0 = LVEC_R(1.496e11); /* a valid orbit: cfg_check passes but for the body */
    c.mu = LVEC_R(1.327e20);
    c.p = LVEC_R(1.496e11);
    c.inertia_B[0] = J[0][0];
    c.inertia_B[1] = J[1][1];
    c.inertia_B[2] = J[2][2];
    c.inertia_off_B[0] = J[0][1];
    c.inertia_off_B[1] = J[0][2];
    c.inertia_off_B[2] = J[1][2];
    for (int i = 0; i < 3; i++) c.k_B[i] = k[i];
    return c;
}

/* The principal frame: moments, k_P = R^T k_B against the construction, the
 * tie of a rotated axisymmetric tensor, and the refusals. */
static void test_principal_frame(void **unused)
{
    double worst_k = 0.0;
    (void)unused;
    for (int n = 0; n < 2000; n++) {
        double I[3] = {1.0 + 0.3 * urand(), 1.6 + 0.3 * urand(), 2.2 + 0.3 * urand()}, R[3][3];
        lvec_real J[3][3], kb[3];
        lvec_principal pf;
        double kd[3] = {urand() - 0.5, urand() - 0.5, urand() - 0.5}, kn;
        kn = sqrt(kd[0] * kd[0] + kd[1] * kd[1] + kd[2] * kd[2]);
        for (int i = 0; i < 3; i++) kb[i] = (lvec_real)(kd[i] / kn);
        rand_rot(R);
        tensor_of(I, R, J);
        lvec_cfg c = cfg_of(J, kb);
        assert_int_equal(lvec_principal_of(&c, pf.I, pf.k, pf.V), LVEC_OK);
        /* each principal axis i is +-R's column j with I[j] = pf.I[i]; k_P[i] = +-(R^T k)_j */
        for (int i = 0; i < 3; i++) {
            int j = 0;
            for (int m = 1; m < 3; m++) {
                if (fabs(I[m] - (double)pf.I[i]) < fabs(I[j] - (double)pf.I[i])) j = m;
            }
            const double kt = R[0][j] * (double)kb[0] + R[1][j] * (double)kb[1] + R[2][j] * (double)kb[2];
            const double vdot = R[0][j] * (double)pf.V[0][i] + R[1][j] * (double)pf.V[1][i] +
                                R[2][j] * (double)pf.V[2][i];
            worst_k = fmax(worst_k, fabs((double)pf.k[i] - (vdot < 0.0 ? -kt : kt)));
        }
    }
    print_message("principal frame: k_P against R^T k_B, 2000 bodies: %.2e (bar %.1e)\n", worst_k,
                  1e3 * (double)LVEC_EPS);
    assert_true(worst_k <= 1e3 * (double)LVEC_EPS); /* eigenvectors of moments ~1 apart: well conditioned */
    {
        /* axisymmetric in rotated axes: two moments come out equal */
        const double I[3] = {2.0, 2.0, 3.0};
        double R[3][3];
        lvec_real J[3][3], kz[3] = {0, 0, 0};
        lvec_principal pf;
        rand_rot(R);
        tensor_of(I, R, J);
        lvec_cfg c = cfg_of(J, kz);
        assert_int_equal(lvec_principal_of(&c, pf.I, pf.k, pf.V), LVEC_OK);
        const int eq = (pf.I[0] == pf.I[1]) + (pf.I[0] == pf.I[2]) + (pf.I[1] == pf.I[2]);
        assert_int_equal(eq, 1);
    }
    {
        /* not positive definite: a negative principal moment */
        const double I[3] = {2.0, 2.5, -0.1};
        double R[3][3];
        lvec_real J[3][3], kz[3] = {0, 0, 0};
        lvec_principal pf;
        memset(&pf, 0x5A, sizeof pf);
        const lvec_principal before = pf;
        rand_rot(R);
        tensor_of(I, R, J);
        lvec_cfg c = cfg_of(J, kz);
        assert_int_equal(lvec_principal_of(&c, pf.I, pf.k, pf.V), LVEC_E_INERTIA);
        assert_memory_equal(&pf, &before, sizeof pf);
        /* principal moments that break the triangle inequality (diagonal ones may not) */
        const double It[3] = {1.0, 1.0, 2.5};
        tensor_of(It, R, J);
        c = cfg_of(J, kz);
        if (lvec_cfg_check(&c) == LVEC_OK) {
            assert_int_equal(lvec_principal_of(&c, pf.I, pf.k, pf.V), LVEC_E_TRIANGLE);
        } else {
            assert_int_equal(lvec_cfg_check(&c), LVEC_E_TRIANGLE);
        }
    }
    {
        /* principal body axes: exactly the given moments, k_B, identity */
        lvec_real J[3][3] = {{LVEC_R(3.0), 0, 0}, {0, LVEC_R(2.0), 0}, {0, 0, LVEC_R(1.5)}};
        lvec_real kz[3] = {0, 0, 0};
        lvec_principal pf;
        lvec_cfg c = cfg_of(J, kz);
        assert_int_equal(lvec_principal_of(&c, pf.I, pf.k, pf.V), LVEC_OK);
        assert_true(pf.I[0] == LVEC_R(3.0) && pf.I[1] == LVEC_R(2.0) && pf.I[2] == LVEC_R(1.5));
        assert_true(pf.k[0] == LVEC_R(0.0) && pf.k[1] == LVEC_R(0.0) && pf.k[2] == LVEC_R(1.0));
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_tiny_offdiagonal), /* first: traps are on until a test traps */
        cmocka_unit_test(test_random_tensors),
        cmocka_unit_test(test_diagonal_exact),
        cmocka_unit_test(test_principal_frame),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
