/*
 * validity_lab.h - research modes of lvec-validity (see validity_lab.c).
 */
#ifndef LVEC_VALIDITY_LAB_H
#define LVEC_VALIDITY_LAB_H

int lab_dump(long n, unsigned long long seed, int dist);
int lab_family(const char *which);
int lab_sample(int dist, unsigned long long seed, long idx, int argc, char **argv);
int lab_fitfg(int dist, unsigned long long seed, long idx);
int lab_dwob(long n, unsigned long long seed, int dist);
int lab_vr_stdin(void);

/* fastspec against an integrated torque-free motion (nb bodies, max |k - reconstruction|
 * over 20 polhode periods), vr_eval's omega_p against the spectral one (largest relative
 * difference over nwp random bodies), iterations of vr_mean_inv down to 1 - k^2 = 1e-12. */
int lab_spec_check(int nb, double *worst_k, double *worst_wp, int *max_iter, long *nwp);

/* Calibration samples 0..n-1 of seed: the exact-spectrum wobble and vr_eval's W, and the
 * measured excursion of D over one orbit with vr_eval's estimate (d_meas may be NULL). */
int lab_wobble_check(long n, unsigned long long seed, double *w_exact, double *w_cheap, double *d_meas, double *d_est);

#endif
