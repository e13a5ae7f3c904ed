/*
 * full_model.c - full rigid-body + SRP model (see full_model.h).
 * Method: direct evaluation of Euler's equations, quaternion kinematics and
 * the Kepler rate; the torque is formed in the body frame. No approximation
 * beyond the model itself; accuracy is set by the integrator.
 */
#include "full_model.h"

#include <float.h>
#include <math.h>

/* The inverse of the symmetric positive-definite J (adjugate over the determinant). */
static void inverse3(double J[3][3], double X[3][3])
{
    X[0][0] = J[1][1] * J[2][2] - J[1][2] * J[2][1];
    X[0][1] = J[0][2] * J[2][1] - J[0][1] * J[2][2];
    X[0][2] = J[0][1] * J[1][2] - J[0][2] * J[1][1];
    X[1][0] = J[1][2] * J[2][0] - J[1][0] * J[2][2];
    X[1][1] = J[0][0] * J[2][2] - J[0][2] * J[2][0];
    X[1][2] = J[0][2] * J[1][0] - J[0][0] * J[1][2];
    X[2][0] = J[1][0] * J[2][1] - J[1][1] * J[2][0];
    X[2][1] = J[0][1] * J[2][0] - J[0][0] * J[2][1];
    X[2][2] = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    const double det = J[0][0] * X[0][0] + J[0][1] * X[1][0] + J[0][2] * X[2][0];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) X[i][j] /= det;
}

void full_model_init(full_model_t *m, const scenario_t *sc, double l_scale)
{
    scenario_J(sc, m->J);
    scenario_k(sc, m->k_B);
    m->diag = m->J[0][1] == 0.0 && m->J[0][2] == 0.0 && m->J[1][2] == 0.0;
    if (m->diag) /* omega_of divides by the moments: no inverse is formed */
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < 3; j++) m->Jinv[i][j] = 0.0;
    else
        inverse3(m->J, m->Jinv);
    for (int i = 0; i < 3; i++) m->inertia_B[i] = m->J[i][i];
    m->a0 = sc->a0;
    m->a1 = sc->a1;
    m->r0 = sc->r0;
    m->mu = sc->mu;
    m->p = sc->p;
    m->e = sc->e;
    m->l_scale = l_scale;
    m->sqrt_mu_p = sqrt(sc->mu * sc->p);
}

/* r = a (x) b, scalar first */
static void quat_mul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

void full_quat_rotate(const double q[4], const double v_B[3], double v_O[3])
{
    /* v_O = v + 2 w (u x v) + 2 u x (u x v), u = vector part, w = scalar part */
    const double w = q[0], ux = q[1], uy = q[2], uz = q[3];
    double cx = uy * v_B[2] - uz * v_B[1];
    double cy = uz * v_B[0] - ux * v_B[2];
    double cz = ux * v_B[1] - uy * v_B[0];
    double dx = uy * cz - uz * cy;
    double dy = uz * cx - ux * cz;
    double dz = ux * cy - uy * cx;
    v_O[0] = v_B[0] + 2.0 * (w * cx + dx);
    v_O[1] = v_B[1] + 2.0 * (w * cy + dy);
    v_O[2] = v_B[2] + 2.0 * (w * cz + dz);
}

/* Torque in the body frame for given sin nu, cos nu (one trigonometric pair per call). */
static void torque_B(const full_model_t *m, const double *y, double snu, double cnu, double M_B[3])
{
    if (m->a0 == 0.0 && m->a1 == 0.0) { /* exact: the torque is identically zero */
        M_B[0] = M_B[1] = M_B[2] = 0.0;
        return;
    }
    /* e_r in the body frame: rotate e_r_O by the conjugate of q */
    const double qc[4] = {y[3], -y[4], -y[5], -y[6]};
    const double e_O[3] = {snu, 0.0, cnu};
    double e_B[3];
    full_quat_rotate(qc, e_O, e_B);
    const double rr = m->r0 * (1.0 + m->e * cnu) / m->p; /* r0 / R */
    const double *k = m->k_B;
    const double s = (m->a0 + m->a1 * (e_B[0] * k[0] + e_B[1] * k[1] + e_B[2] * k[2])) * rr * rr;
    /* e_r x k; for k = (0,0,1) this is (e_y, -e_x, 0) exactly */
    M_B[0] = s * (e_B[1] * k[2] - e_B[2] * k[1]);
    M_B[1] = s * (e_B[2] * k[0] - e_B[0] * k[2]);
    M_B[2] = s * (e_B[0] * k[1] - e_B[1] * k[0]);
}

/* omega_B [rad/s] of the scaled state */
static void omega_of(const full_model_t *m, const double *y, double w[3])
{
    if (m->diag) {
        for (int i = 0; i < 3; i++) w[i] = m->l_scale * y[i] / m->inertia_B[i];
        return;
    }
    for (int i = 0; i < 3; i++)
        w[i] = m->l_scale * (m->Jinv[i][0] * y[0] + m->Jinv[i][1] * y[1] + m->Jinv[i][2] * y[2]);
}

void full_model_omega_B(const full_model_t *m, const double *y, double omega_B[3])
{
    omega_of(m, y, omega_B);
}

void full_model_torque_B(const full_model_t *m, const double *y, double M_B[3])
{
    torque_B(m, y, sin(y[7]), cos(y[7]), M_B);
}

void full_model_rhs(double t, const double *y, double *dy, void *ctx)
{
    const full_model_t *m = (const full_model_t *)ctx;
    double w[3], M_B[3];
    (void)t;
    const double cnu = cos(y[7]);
    omega_of(m, y, w); /* [rad/s] */
    torque_B(m, y, sin(y[7]), cnu, M_B);
    dy[0] = y[1] * w[2] - y[2] * w[1] + M_B[0] / m->l_scale;
    dy[1] = y[2] * w[0] - y[0] * w[2] + M_B[1] / m->l_scale;
    dy[2] = y[0] * w[1] - y[1] * w[0] + M_B[2] / m->l_scale;
    const double wq[4] = {0.0, w[0], w[1], w[2]};
    double qd[4];
    quat_mul(y + 3, wq, qd);
    for (int i = 0; i < 4; i++) dy[3 + i] = 0.5 * qd[i];
    const double g = 1.0 + m->e * cnu;
    dy[7] = m->sqrt_mu_p * g * g / (m->p * m->p);
}

void full_model_project(double t, double *y, void *ctx)
{
    (void)t;
    (void)ctx;
    /* Skip the division when |q| is already 1 to a few ulp: dividing by such an s
     * would only add rounding noise (and cancel the integrator's compensated summation). */
    double s = sqrt(y[3] * y[3] + y[4] * y[4] + y[5] * y[5] + y[6] * y[6]);
    if (s > 0.0 && fabs(s - 1.0) > 4.0 * DBL_EPSILON)
        for (int i = 3; i < 7; i++) y[i] /= s;
}

void full_model_state(const full_model_t *m, const double omega_B[3], const double q_BO[4],
                      double nu, double y[FULL_N])
{
    for (int i = 0; i < 3; i++)
        y[i] = (m->J[i][0] * omega_B[0] + m->J[i][1] * omega_B[1] + m->J[i][2] * omega_B[2]) / m->l_scale;
    for (int i = 0; i < 4; i++) y[3 + i] = q_BO[i];
    full_model_project(0.0, y, NULL);
    y[7] = nu;
}

void full_model_L_O(const full_model_t *m, const double *y, double L_O[3])
{
    const double L_B[3] = {m->l_scale * y[0], m->l_scale * y[1], m->l_scale * y[2]};
    full_quat_rotate(y + 3, L_B, L_O);
}

double full_model_energy(const full_model_t *m, const double *y)
{
    double T = 0.0;
    if (m->diag) {
        for (int i = 0; i < 3; i++) {
            double L = m->l_scale * y[i];
            T += 0.5 * L * L / m->inertia_B[i];
        }
        return T;
    }
    double w[3];
    omega_of(m, y, w);
    for (int i = 0; i < 3; i++) T += 0.5 * m->l_scale * y[i] * w[i];
    return T;
}

double full_kepler_nu(double mu, double p, double e, double dt_peri)
{
    const long double pi = 3.141592653589793238462643383279502884L;
    const long double el = (long double)e;
    const long double a = (long double)p / (1.0L - el * el);
    const long double n = sqrtl((long double)mu / (a * a * a));
    const long double M = n * (long double)dt_peri;
    const long double rev = floorl((M + pi) / (2.0L * pi));
    long double Mr = M - 2.0L * pi * rev; /* [-pi, pi) up to rounding */
    if (Mr < -pi) Mr = -pi;
    if (Mr > pi) Mr = pi;
    /* f(E) = E - e sin E - Mr is increasing, f(-pi) <= 0 <= f(pi): Newton kept in the bracket */
    long double lo = -pi, hi = pi;
    long double E = el < 0.8L ? Mr + el * sinl(Mr) : (Mr >= 0.0L ? pi : -pi) * 0.5L + 0.5L * Mr;
    for (int it = 0; it < 200; it++) { /* bound: 200; quadratic convergence needs < 10 */
        long double fE = E - el * sinl(E) - Mr;
        if (fE > 0.0L) hi = E; else lo = E;
        long double d = fE / (1.0L - el * cosl(E));
        long double En = E - d;
        if (!(En > lo && En < hi)) En = 0.5L * (lo + hi); /* bisection fallback */
        if (fabsl(En - E) <= 4.0L * LDBL_EPSILON * (1.0L + fabsl(E))) { E = En; break; }
        E = En;
    }
    long double nu = 2.0L * atan2l(sqrtl(1.0L + el) * sinl(0.5L * E), sqrtl(1.0L - el) * cosl(0.5L * E));
    return (double)(nu + 2.0L * pi * rev);
}
