/*
 * avg_var.c - the averaged equation with its variational equations (see avg_var.h).
 */
#include "avg_var.h"

#include <math.h>
#include <stddef.h>

#include "dop853.h"

typedef struct {
    double k0, k1;
} var_ctx;

static void cross(const double a[3], const double b[3], double r[3])
{
    r[0] = a[1] * b[2] - a[2] * b[1];
    r[1] = a[2] * b[0] - a[0] * b[2];
    r[2] = a[0] * b[1] - a[1] * b[0];
}

/* y = (l, v1, v2, z0, z1), 15 components */
static void rhs(double nu, const double *y, double *dy, void *vc)
{
    const var_ctx *c = vc;
    const double er[3] = {sin(nu), 0.0, cos(nu)};
    const double z = er[0] * y[0] + er[2] * y[2];
    const double k = c->k0 + c->k1 * z;
    double erl[3];
    int j, i;
    cross(er, y, erl);
    for (i = 0; i < 3; i++) {
        dy[i] = k * erl[i];
    }
    for (j = 1; j < 5; j++) {
        const double *v = y + 3 * j;
        double erv[3], f = c->k1 * (er[0] * v[0] + er[2] * v[2]);
        cross(er, v, erv);
        if (j == 3) {
            f += 1.0;
        } else if (j == 4) {
            f += z;
        }
        for (i = 0; i < 3; i++) {
            dy[3 * j + i] = k * erv[i] + f * erl[i];
        }
    }
}

int avgvar_run(double kappa0, double kappa1, const double l0[3], const double u0[3],
               const double u1[3], double nu0, double nu1, double rtol, double l1[3], double J[4][3])
{
    var_ctx c;
    double y[15] = {0.0};
    dop853_opts opt = dop853_default_opts();
    dop853_grid grid;
    int i, j, rc;
    if (!(nu1 >= nu0)) {
        return DOP853_E_ARG;
    }
    c.k0 = kappa0;
    c.k1 = kappa1;
    for (i = 0; i < 3; i++) {
        y[i] = l0[i];
        y[3 + i] = u0[i];
        y[6 + i] = u1[i];
    }
    if (nu1 > nu0) {
        grid.t = &nu1;
        grid.t_first = 0.0;
        grid.dt = 0.0;
        grid.n = 1;
        opt.rtol = rtol;
        opt.atol = rtol;
        opt.hmax = 0.05 / (1.0 + fabs(kappa0) + fabs(kappa1)); /* resolve e_r(nu) */
        opt.max_steps = 100000000L;
        rc = dop853_run(rhs, &c, 15, nu0, y, &grid, &opt, NULL, NULL);
        if (rc != DOP853_OK) {
            return rc;
        }
    }
    for (i = 0; i < 3; i++) {
        l1[i] = y[i];
        for (j = 0; j < 4; j++) {
            J[j][i] = y[3 * (j + 1) + i];
        }
    }
    return 0;
}
