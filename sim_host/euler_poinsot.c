/*
 * euler_poinsot.c - analytic torque-free solution (see euler_poinsot.h).
 *
 * Jacobi functions: descending Landen transformation (arithmetic-geometric
 * mean, A&S 16.4.3): a_0 = 1, b_0 = sqrt(1-m), c_0 = sqrt(m), iterate the AGM
 * until c_N < 1e-17; phi_N = 2^N a_N u, phi_{j-1} = (phi_j + asin(c_j sin phi_j / a_j)) / 2;
 * sn = sin phi_0, cn = cos phi_0, and dn = sqrt((1-m) + m cn^2) (no cancellation,
 * unlike cos phi_0 / cos(phi_1 - phi_0) near u = K). The argument is first
 * reduced modulo 4K. Measured (test_full, against mpmath values): |error|
 * <= 1.8e-15 for |u| <= 40, m <= 0.99; sn^2+cn^2 = 1 and dn^2 + m sn^2 = 1
 * hold to 2.3e-16. K(m) (AGM) and F(phi|m) (Carlson R_F, duplication to a
 * relative spread < 1e-3): relative error <= 3.7e-16.
 *
 * Torque-free motion (Landau-Lifshitz Sec. 37), moments sorted I1 <= I2 <= I3,
 * D = |L|^2 / (2T):
 *   D > I2 (about I3): L1 = A1 cn, L2 = s A2 sn, L3 = s A3 dn, s = sign L3,
 *     beta = sqrt((I3-I2)(L^2 - 2T I1) / (I1 I2 I3)), m = (I2-I1)(I3-D) / ((I3-I2)(D-I1));
 *   D < I2 (about I1): 1 and 3 swapped, L3 = A3 cn, L2 = s A2 sn, L1 = s A1 dn,
 *     s = sign L1, beta = sqrt((I2-I1)(2T I3 - L^2) / (I1 I2 I3)), m the reciprocal form.
 * The signs follow from Euler's equations in the right-handed sorted frame
 * (an odd sorting permutation flips the middle axis). tau0 = F(phi0 | m) with
 * phi0 the amplitude of the initial (cn, sn) pair.
 */
#include "euler_poinsot.h"

#include <math.h>
#include <stddef.h>

#define PI_D 3.14159265358979323846

void ep_jacobi(double u, double m, double *sn, double *cn, double *dn)
{
    double a[40], c[40];
    int N = 0;
    a[0] = 1.0;
    double b = sqrt(1.0 - m);
    c[0] = sqrt(m);
    /* bound: the AGM converges quadratically; 39 steps is far beyond need for m < 1 - 1e-300 */
    while (N < 39 && fabs(c[N]) > 1e-17) {
        double an = 0.5 * (a[N] + b);
        c[N + 1] = 0.5 * (a[N] - b);
        b = sqrt(a[N] * b);
        a[N + 1] = an;
        N++;
    }
    /* reduce u modulo 4K, K = pi / (2 a_N) */
    const double K4 = 2.0 * PI_D / a[N];
    double ur = u - K4 * floor(u / K4 + 0.5);
    double phi = ldexp(a[N] * ur, N);
    for (int j = N; j > 0; j--) phi = 0.5 * (phi + asin(c[j] * sin(phi) / a[j]));
    double s = sin(phi), co = cos(phi);
    if (sn != NULL) *sn = s;
    if (cn != NULL) *cn = co;
    if (dn != NULL) *dn = sqrt((1.0 - m) + m * co * co);
}

double ep_ellip_k(double m)
{
    double a = 1.0, b = sqrt(1.0 - m);
    for (int i = 0; i < 40 && fabs(a - b) > 1e-16 * a; i++) { /* bound: 40 */
        double an = 0.5 * (a + b);
        b = sqrt(a * b);
        a = an;
    }
    return PI_D / (a + b);
}

double ep_carlson_rf(double x, double y, double z)
{
    /* duplication until the relative spread is < 1e-3: truncation error ~ 1e-3^6 / 4 */
    double A = (x + y + z) / 3.0;
    for (int i = 0; i < 60; i++) { /* bound: 60; each step shrinks the spread by 4 */
        double dx = fabs(1.0 - x / A), dy = fabs(1.0 - y / A), dz = fabs(1.0 - z / A);
        if (fmax(dx, fmax(dy, dz)) < 1e-3) break;
        double sx = sqrt(x), sy = sqrt(y), sz = sqrt(z);
        double lam = sx * sy + sy * sz + sz * sx;
        x = 0.25 * (x + lam);
        y = 0.25 * (y + lam);
        z = 0.25 * (z + lam);
        A = (x + y + z) / 3.0;
    }
    double X = 1.0 - x / A, Y = 1.0 - y / A, Z = -(X + Y);
    double E2 = X * Y - Z * Z, E3 = X * Y * Z;
    return (1.0 - E2 / 10.0 + E3 / 14.0 + E2 * E2 / 24.0 - 3.0 * E2 * E3 / 44.0) / sqrt(A);
}

double ep_ellip_f(double phi, double m)
{
    double j = floor(phi / PI_D + 0.5);
    double pr = phi - j * PI_D; /* [-pi/2, pi/2] */
    double s = sin(pr), c = cos(pr);
    double f = s * ep_carlson_rf(c * c, 1.0 - m * s * s, 1.0);
    return f + 2.0 * j * ep_ellip_k(m);
}

int ep_init(ep_solution_t *s, const double inertia_B[3], const double L0_B[3])
{
    int p[3] = {0, 1, 2};
    for (int i = 0; i < 3; i++) {
        if (!(inertia_B[i] > 0.0)) return -1;
        s->L0_B[i] = L0_B[i];
    }
    /* sort slots by moment (3 elements, insertion), track parity */
    int odd = 0;
    for (int i = 1; i < 3; i++)
        for (int j = i; j > 0 && inertia_B[p[j - 1]] > inertia_B[p[j]]; j--) {
            int tmp = p[j];
            p[j] = p[j - 1];
            p[j - 1] = tmp;
            odd ^= 1;
        }
    double I[3], L[3];
    for (int i = 0; i < 3; i++) {
        s->perm[i] = p[i];
        s->sgn[i] = (odd && i == 1) ? -1.0 : 1.0;
        I[i] = inertia_B[p[i]];
        L[i] = s->sgn[i] * L0_B[p[i]];
    }
    double L2 = L[0] * L[0] + L[1] * L[1] + L[2] * L[2];
    if (!(L2 > 0.0)) return -1;
    double T2 = L[0] * L[0] / I[0] + L[1] * L[1] / I[1] + L[2] * L[2] / I[2]; /* 2T */
    double D = L2 / T2;
    if (D < I[0]) D = I[0];
    if (D > I[2]) D = I[2];
    s->regime = EP_STILL;
    s->m = 0.0;
    s->beta = 0.0;
    s->tau0 = 0.0;
    for (int i = 0; i < 3; i++) s->amp[i] = 0.0;
    double tiny = 1e-12 * I[2];
    if (I[2] - I[0] <= tiny || I[2] - D <= 1e-15 * I[2] || D - I[0] <= 1e-15 * I[2])
        return 0; /* sphere, or a pure spin about the largest / smallest axis */
    if (fabs(D - I[1]) <= tiny) {
        /* pure spin about the middle axis of an axisymmetric body is still; otherwise separatrix */
        if (I[1] - I[0] <= tiny || I[2] - I[1] <= tiny) return 0;
        return -2;
    }
    double Ls = sqrt(L2);
    double a1 = Ls * sqrt(I[0] * (I[2] - D) / (D * (I[2] - I[0])));
    double a3 = Ls * sqrt(I[2] * (D - I[0]) / (D * (I[2] - I[0])));
    double a2, phi0;
    if (D > I[1]) {
        s->regime = EP_ABOUT_IMAX;
        a2 = Ls * sqrt(I[1] * (I[2] - D) / (D * (I[2] - I[1])));
        s->m = (I[1] - I[0]) * (I[2] - D) / ((I[2] - I[1]) * (D - I[0]));
        s->beta = sqrt((I[2] - I[1]) * (L2 - T2 * I[0]) / (I[0] * I[1] * I[2]));
        double sg = L[2] >= 0.0 ? 1.0 : -1.0;
        s->amp[0] = a1;
        s->amp[1] = sg * a2;
        s->amp[2] = sg * a3;
        phi0 = atan2(L[1] / s->amp[1], L[0] / s->amp[0]);
    } else {
        s->regime = EP_ABOUT_IMIN;
        a2 = Ls * sqrt(I[1] * (D - I[0]) / (D * (I[1] - I[0])));
        s->m = (I[2] - I[1]) * (D - I[0]) / ((I[1] - I[0]) * (I[2] - D));
        s->beta = sqrt((I[1] - I[0]) * (T2 * I[2] - L2) / (I[0] * I[1] * I[2]));
        double sg = L[0] >= 0.0 ? 1.0 : -1.0;
        s->amp[2] = a3;
        s->amp[1] = sg * a2;
        s->amp[0] = sg * a1;
        phi0 = atan2(L[1] / s->amp[1], L[2] / s->amp[2]);
    }
    if (s->m > 1.0 - 1e-12) return -2;
    s->tau0 = ep_ellip_f(phi0, s->m);
    return 0;
}

void ep_eval(const ep_solution_t *s, double t, double L_B[3])
{
    if (s->regime == EP_STILL) {
        for (int i = 0; i < 3; i++) L_B[i] = s->L0_B[i];
        return;
    }
    double sn, cn, dn, L[3];
    ep_jacobi(s->beta * t + s->tau0, s->m, &sn, &cn, &dn);
    if (s->regime == EP_ABOUT_IMAX) {
        L[0] = s->amp[0] * cn;
        L[1] = s->amp[1] * sn;
        L[2] = s->amp[2] * dn;
    } else {
        L[2] = s->amp[2] * cn;
        L[1] = s->amp[1] * sn;
        L[0] = s->amp[0] * dn;
    }
    for (int i = 0; i < 3; i++) L_B[s->perm[i]] = s->sgn[i] * L[i];
}
