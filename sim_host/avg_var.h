/*
 * avg_var.h - the averaged equation with its variational equations, integrated
 * numerically (host, double, DOP853): the reference for the derivatives of the
 * prediction (lvec_*_predict_jac, fsw/model/jac.c) and of the estimator's
 * propagation. Shares no code with fsw/, and works in OXYZ (fsw works in the
 * frame turning with the Sun line):
 *   l'  = k e_r x l,  k = kappa0 + kappa1 (e_r . l),  e_r = (sin nu, 0, cos nu)
 *   v'  = k e_r x v + kappa1 (e_r . v) e_r x l                      v = dl/dx (x = l0 along a direction)
 *   z0' = k e_r x z0 + kappa1 (e_r . z0) e_r x l + e_r x l           z0 = dl/dkappa0
 *   z1' = k e_r x z1 + kappa1 (e_r . z1) e_r x l + (e_r . l) e_r x l z1 = dl/dkappa1
 * (' = d/dnu), with v(nu0) = the given tangent directions, z0(nu0) = z1(nu0) = 0.
 */
#ifndef LVEC_AVG_VAR_H
#define LVEC_AVG_VAR_H

/*
 * From l0 (unit, OXYZ) at the continuous anomaly nu0 to nu1 >= nu0:
 * l1 and J[0], J[1] = dl1/d(l0 moved along u0, u1), J[2] = dl1/dkappa0,
 * J[3] = dl1/dkappa1. rtol: DOP853 tolerance (e.g. 1e-12). Returns 0, or the
 * DOP853 error code.
 */
int avgvar_run(double kappa0, double kappa1, const double l0[3], const double u0[3],
               const double u1[3], double nu0, double nu1, double rtol, double l1[3], double J[4][3]);

#endif
