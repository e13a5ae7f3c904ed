/*
 * test_geom.h - what the host tests of general bodies and of the full
 * dynamics share: a seeded xorshift generator, random rotations, quaternion
 * algebra (scalar first, body -> OXYZ), the angle between two directions, and
 * a row buffer for full_run's callback. Double precision, test code only.
 */
#ifndef LVEC_TEST_GEOM_H
#define LVEC_TEST_GEOM_H

#include <math.h>
#include <stdint.h>
#include <string.h>

/* xorshift64: the seed is the state */
static inline double tg_urand(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) * 0x1p-53;
}

/* a random unit quaternion (not uniform on SO(3): enough for sampling axes) */
static inline void tg_rand_quat(uint64_t *s, double q[4])
{
    double n = 0.0;
    for (int i = 0; i < 4; i++) {
        q[i] = tg_urand(s) - 0.5;
        n += q[i] * q[i];
    }
    n = sqrt(n);
    for (int i = 0; i < 4; i++) q[i] /= n;
}

/* the rotation matrix of a unit quaternion: v' = R v = q v q* */
static inline void tg_quat_mat(const double q[4], double R[3][3])
{
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0][0] = 1 - 2 * (y * y + z * z);
    R[0][1] = 2 * (x * y - w * z);
    R[0][2] = 2 * (x * z + w * y);
    R[1][0] = 2 * (x * y + w * z);
    R[1][1] = 1 - 2 * (x * x + z * z);
    R[1][2] = 2 * (y * z - w * x);
    R[2][0] = 2 * (x * z - w * y);
    R[2][1] = 2 * (y * z + w * x);
    R[2][2] = 1 - 2 * (x * x + y * y);
}

/* r = a b */
static inline void tg_qmul(const double a[4], const double b[4], double r[4])
{
    r[0] = a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3];
    r[1] = a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2];
    r[2] = a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1];
    r[3] = a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0];
}

/* the angle between two directions (atan2 of |a x b| and a.b: accurate at 0 and pi) */
static inline double tg_angle(const double a[3], const double b[3])
{
    const double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2], z = a[0] * b[1] - a[1] * b[0];
    return atan2(sqrt(x * x + y * y + z * z), a[0] * b[0] + a[1] * b[1] + a[2] * b[2]);
}

/* l_O rows of a run, by index */
#define TG_ROWS_MAX 2048
typedef struct {
    double l[TG_ROWS_MAX][3];
    long k;
} tg_rows;

/* full_run's row callback into a tg_rows */
static inline void tg_keep_row(double t, double nu, const double l[3], void *ctx)
{
    tg_rows *r = ctx;
    (void)t;
    (void)nu;
    if (r->k < TG_ROWS_MAX) {
        memcpy(r->l[r->k], l, sizeof r->l[0]);
        r->k++;
    }
}

#endif
