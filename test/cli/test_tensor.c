/*
 * test_tensor.c - the full model of a general body (inertia tensor J with
 * products of inertia, torque axis k_B off body z), built and run by
 * test_cli.sh against build/host/f64/libsim.a.
 *   1. principal moments of J = R diag(I) R^T are I (scenario_principal);
 *   2. the right-hand side for the rotated body is the rotated right-hand side
 *      of the diagonal body: dL_B = R dL_P, dq_B = dq_P conj(q_R), same dnu;
 *      energy equal (a0, a1 != 0, arbitrary states);
 *   3. torque-free, integrated over many spin periods: T, |L| and L_O conserved.
 * Prints the measured figures; exit 0 when every bound holds.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dop853.h"
#include "full_model.h"
#include "scenario.h"

static int failures;

static void check_le(const char *what, double value, double bound)
{
    int ok = value <= bound;
    printf("  measured: %-58s %.3e (bound %.1e)%s\n", what, value, bound, ok ? "" : "  FAIL");
    failures += !ok;
}

static void quat_mul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* R of the unit quaternion q (v_B = R v_P = q v_P q*) */
static void quat_matrix(const double q[4], double R[3][3])
{
    for (int j = 0; j < 3; j++) {
        double e[3] = {0.0, 0.0, 0.0}, c[3];
        e[j] = 1.0;
        full_quat_rotate(q, e, c);
        for (int i = 0; i < 3; i++) R[i][j] = c[i];
    }
}

static void matvec(double R[3][3], const double v[3], double r[3])
{
    for (int i = 0; i < 3; i++) r[i] = R[i][0] * v[0] + R[i][1] * v[1] + R[i][2] * v[2];
}

static double norm(const double *v, int n)
{
    double s = 0.0;
    for (int i = 0; i < n; i++) s += v[i] * v[i];
    return sqrt(s);
}

static void unit4(double q[4])
{
    double n = norm(q, 4);
    for (int i = 0; i < 4; i++) q[i] /= n;
}

/* The diagonal body P and the same body in axes rotated by q_R. */
static void bodies(scenario_t *sp, scenario_t *sb, double R[3][3], double q_R[4])
{
    const double I[3] = {3.0, 2.0, 1.5};
    double J[3][3], z[3] = {0.0, 0.0, 1.0}, k[3];
    memset(sp, 0, sizeof *sp);
    for (int i = 0; i < 3; i++) sp->inertia_B[i] = I[i];
    sp->omega_B[0] = 0.1;
    sp->omega_B[1] = 0.05;
    sp->omega_B[2] = 0.3;
    sp->q_BO[0] = 1.0;
    sp->a0 = 1e-3;
    sp->a1 = -4e-4;
    sp->r0 = 1e7;
    sp->mu = 1e10;
    sp->p = 1e7;
    sp->e = 0.1;
    sp->dt = 1.0;
    sp->t_end = 1.0;
    quat_matrix(q_R, R);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
            J[i][j] = 0.0;
            for (int m = 0; m < 3; m++) J[i][j] += R[i][m] * I[m] * R[j][m];
        }
    *sb = *sp;
    sb->J_B[0] = J[0][0];
    sb->J_B[1] = J[1][1];
    sb->J_B[2] = J[2][2];
    sb->J_B[3] = J[0][1];
    sb->J_B[4] = J[0][2];
    sb->J_B[5] = J[1][2];
    for (int i = 0; i < 3; i++) sb->inertia_B[i] = J[i][i];
    matvec(R, z, k);
    for (int i = 0; i < 3; i++) sb->k_B[i] = k[i];
    matvec(R, sp->omega_B, sb->omega_B);
}

static void test_principal(const scenario_t *sb)
{
    double I[3];
    scenario_principal(sb, I);
    check_le("principal moments of R diag(1.5,2,3) R^T, rel error",
             fmax(fabs(I[0] - 1.5) / 1.5, fmax(fabs(I[1] - 2.0) / 2.0, fabs(I[2] - 3.0) / 3.0)), 1e-15);
}

static void test_rhs(const scenario_t *sp, const scenario_t *sb, double R[3][3], const double q_R[4])
{
    full_model_t mp, mb;
    const double qc[4] = {q_R[0], -q_R[1], -q_R[2], -q_R[3]};
    double worst = 0.0, worst_T = 0.0;
    full_model_init(&mp, sp, 0.7);
    full_model_init(&mb, sb, 0.7);
    for (int s = 0; s < 50; s++) {
        double yp[FULL_N], yb[FULL_N], dp[FULL_N], db[FULL_N], dL[3], dq[4];
        double q[4] = {cos(0.3 * s), sin(0.7 * s), cos(1.1 * s + 0.2), sin(0.5 * s + 1.0)};
        unit4(q);
        yp[0] = sin(0.9 * s + 0.1);
        yp[1] = cos(0.4 * s);
        yp[2] = 0.5 + sin(1.3 * s);
        for (int i = 0; i < 4; i++) yp[3 + i] = q[i];
        yp[7] = 0.37 * s;
        matvec(R, yp, yb);
        quat_mul(q, qc, yb + 3);
        yb[7] = yp[7];
        full_model_rhs(0.0, yp, dp, &mp);
        full_model_rhs(0.0, yb, db, &mb);
        matvec(R, dp, dL);
        quat_mul(dp + 3, qc, dq);
        double e = 0.0, sc = norm(dp, FULL_N);
        for (int i = 0; i < 3; i++) e = fmax(e, fabs(db[i] - dL[i]));
        for (int i = 0; i < 4; i++) e = fmax(e, fabs(db[3 + i] - dq[i]));
        e = fmax(e, fabs(db[7] - dp[7]));
        worst = fmax(worst, e / sc);
        double Tp = full_model_energy(&mp, yp), Tb = full_model_energy(&mb, yb);
        worst_T = fmax(worst_T, fabs(Tb - Tp) / Tp);
    }
    check_le("rhs of the rotated body vs rotated rhs, 50 states, rel", worst, 1e-14);
    check_le("energy of the rotated body vs the diagonal body, rel", worst_T, 1e-14);
}

static void rhs(double t, const double *y, double *dy, void *ctx) { full_model_rhs(t, y, dy, ctx); }
static void proj(double t, double *y, void *ctx) { full_model_project(t, y, ctx); }

static void test_torque_free(const scenario_t *sb0)
{
    scenario_t sb = *sb0;
    full_model_t m;
    double y[FULL_N], L0[3], L1[3], T0, T1, LB[3];
    sb.a0 = sb.a1 = 0.0;
    for (int i = 0; i < 3; i++) {
        double J[3][3];
        scenario_J(&sb, J);
        LB[i] = J[i][0] * sb.omega_B[0] + J[i][1] * sb.omega_B[1] + J[i][2] * sb.omega_B[2];
    }
    full_model_init(&m, &sb, norm(LB, 3));
    full_model_state(&m, sb.omega_B, sb.q_BO, 0.0, y);
    full_model_L_O(&m, y, L0);
    T0 = full_model_energy(&m, y);
    double period = 2.0 * M_PI / norm(sb.omega_B, 3);
    dop853_opts o = dop853_default_opts();
    o.rtol = o.atol = 1e-13;
    o.hmax = period / 100.0;
    o.max_steps = 100000000L;
    o.proj = proj;
    dop853_grid g = {NULL, 1000.0 * period, 1.0, 1};
    int rc = dop853_run(rhs, &m, FULL_N, 0.0, y, &g, &o, NULL, NULL);
    check_le("torque-free tensor run, dop853 status", (double)rc, 0.0);
    full_model_L_O(&m, y, L1);
    T1 = full_model_energy(&m, y);
    double dL[3] = {L1[0] - L0[0], L1[1] - L0[1], L1[2] - L0[2]};
    check_le("torque-free tensor body, 1000 periods: |T - T0| / T0", fabs(T1 - T0) / T0, 1e-11);
    check_le("torque-free tensor body, 1000 periods: |L| drift, rel", fabs(norm(L1, 3) - norm(L0, 3)) / norm(L0, 3), 1e-11);
    check_le("torque-free tensor body, 1000 periods: |L_O - L_O0| / |L|", norm(dL, 3) / norm(L0, 3), 1e-11);
}

int main(void)
{
    scenario_t sp, sb;
    double R[3][3], q_R[4] = {0.8, 0.3, -0.4, 0.2};
    unit4(q_R);
    bodies(&sp, &sb, R, q_R);
    test_principal(&sb);
    test_rhs(&sp, &sb, R, q_R);
    test_torque_free(&sb);
    printf("  test_tensor: %s\n", failures == 0 ? "passed" : "FAILED");
    return failures != 0;
}
