/*
 * scenario.c - parse and check an lvec-sim scenario file (see scenario.h).
 */
#include "scenario.h"

#include <float.h>

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>

#include "full_model.h"
#include "module_domain.h"

typedef struct {
    const char *key;
    int n;          /* number of values */
    size_t off;     /* offset of the first double in scenario_t */
    int required;
    int real;       /* passed to the flight module as lvec_real (times go as int64 ms) */
} key_t_;

#define OFF(f) offsetof(scenario_t, f)
static const key_t_ keys[] = {
    {"inertia", 3, OFF(inertia_B), 1, 1}, {"omega", 3, OFF(omega_B), 1, 1},
    {"q_BO", 4, OFF(q_BO), 1, 1},         {"a0", 1, OFF(a0), 1, 1},
    {"a1", 1, OFF(a1), 0, 1},             {"r0", 1, OFF(r0), 1, 1},
    {"mu", 1, OFF(mu), 1, 1},             {"p", 1, OFF(p), 1, 1},
    {"e", 1, OFF(e), 1, 1},               {"t_peri", 1, OFF(t_peri), 1, 0},
    {"t_start", 1, OFF(t_start), 1, 0},   {"t_end", 1, OFF(t_end), 1, 0},
    {"dt", 1, OFF(dt), 1, 0},
};
#define NKEYS (sizeof keys / sizeof keys[0])
#define MAX_ROWS 10000000L

static char *trim(char *s)
{
    char *e;
    while (*s != '\0' && isspace((unsigned char)*s)) {
        s++;
    }
    e = s + strlen(s);
    while (e > s && isspace((unsigned char)e[-1])) {
        *--e = '\0';
    }
    return s;
}

static int fail(char *err, size_t len, const char *key, const char *why)
{
    snprintf(err, len, "%s: %s", key, why);
    return 2;
}

/* "KEY: V is outside the module's range [LO, HI] UNIT" */
static int range_fail(char *err, size_t len, const char *key, double v, double lo, double hi,
                      const char *unit)
{
    snprintf(err, len, "%s: %.6g is outside the module's range [%g, %g] %s", key, v, lo, hi, unit);
    return 2;
}

/* "KEY: V is outside the module's range |NAME| <= MAX UNIT" */
static int abs_fail(char *err, size_t len, const char *key, const char *name, double v, double max,
                    const char *unit)
{
    snprintf(err, len, "%s: %.6g is outside the module's range |%s| <= %g %s", key, v, name, max, unit);
    return 2;
}

static int in_range(double v, double lo, double hi)
{
    return v >= lo && v <= hi;
}

/* The physical checks, and the flight module's domain (module_domain.h), each
 * by its key; q_BO need not be unit (it is normalised after). */
static int check_physical(const scenario_t *sc, char *err, size_t len)
{
    const double *I = sc->inertia_B, *q = sc->q_BO, *w = sc->omega_B;
    double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    for (i = 0; i < 3; i++) {
        if (!in_range(I[i], DOM_INERTIA_MIN, DOM_INERTIA_MAX)) {
            return range_fail(err, len, "inertia", I[i], DOM_INERTIA_MIN, DOM_INERTIA_MAX, "kg m^2");
        }
    }
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1]) {
        return fail(err, len, "inertia", "moments violate the triangle inequality");
    }
    for (i = 0; i < 3; i++) {
        if (!(fabs(w[i]) <= DOM_OMEGA_MAX)) {
            return abs_fail(err, len, "omega", "omega_i", w[i], DOM_OMEGA_MAX, "rad/s");
        }
    }
    if (w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0) {
        return fail(err, len, "omega", "zero rate: the angular momentum is zero");
    }
    if (!(qn > 1e-6)) {
        return fail(err, len, "q_BO", "zero quaternion");
    }
    {
        /* L in OXYZ, as the module forms it from omega, the moments and q_BO */
        double L_B[3], L_O[3], L, qu[4];
        for (i = 0; i < 3; i++) {
            L_B[i] = I[i] * w[i];
        }
        for (i = 0; i < 4; i++) {
            qu[i] = q[i] / qn;
        }
        full_quat_rotate(qu, L_B, L_O);
        L = sqrt(L_B[0] * L_B[0] + L_B[1] * L_B[1] + L_B[2] * L_B[2]);
        for (i = 0; i < 3; i++) {
            if (!(fabs(L_O[i]) <= DOM_LCOMP_MAX)) {
                snprintf(err, len, "omega: L = I omega has a component %.6g in OXYZ, beyond the module's "
                                   "%g kg m^2/s", L_O[i], DOM_LCOMP_MAX);
                return 2;
            }
        }
        if (!(L >= DOM_L_MIN)) {
            snprintf(err, len, "omega: |L| = %.6g kg m^2/s is below the module's %g", L, DOM_L_MIN);
            return 2;
        }
    }
    if (!in_range(sc->r0, DOM_DIST_MIN, DOM_DIST_MAX)) {
        return range_fail(err, len, "r0", sc->r0, DOM_DIST_MIN, DOM_DIST_MAX, "m");
    }
    if (!in_range(sc->mu, DOM_MU_MIN, DOM_MU_MAX)) {
        return range_fail(err, len, "mu", sc->mu, DOM_MU_MIN, DOM_MU_MAX, "m^3/s^2");
    }
    if (!in_range(sc->p, DOM_DIST_MIN, DOM_DIST_MAX)) {
        return range_fail(err, len, "p", sc->p, DOM_DIST_MIN, DOM_DIST_MAX, "m");
    }
    if (!(sc->e >= 0.0 && sc->e < 1.0)) {
        return fail(err, len, "e", "must be in [0, 1)");
    }
    if (!(fabs(sc->a0) <= DOM_TORQUE_MAX)) {
        return abs_fail(err, len, "a0", "a0", sc->a0, DOM_TORQUE_MAX, "N m");
    }
    if (!(fabs(sc->a1) <= DOM_TORQUE_MAX)) {
        return abs_fail(err, len, "a1", "a1", sc->a1, DOM_TORQUE_MAX, "N m");
    }
    {
        double n = sqrt(sc->mu / (sc->p * sc->p * sc->p)) * pow(1.0 - sc->e * sc->e, 1.5);
        double P = 2.0 * M_PI / n;
        if (!(P >= DOM_PERIOD_MIN)) {
            snprintf(err, len, "p: orbital period %.6g s (from mu, p, e) is below the module's 1 ms", P);
            return 2;
        }
    }
    if (!(sc->dt > 0.0)) {
        return fail(err, len, "dt", "must be > 0");
    }
    if (!(sc->t_end >= sc->t_start)) {
        return fail(err, len, "t_end", "must be >= t_start");
    }
    if ((sc->t_end - sc->t_start) / sc->dt >= (double)MAX_ROWS) {
        return fail(err, len, "dt", "too many output rows (limit 1e7)");
    }
    {
        const double tmax = 9.0e15; /* [s] keeps t in ms well inside int64 */
        const char *bad = fabs(sc->t_peri) > tmax ? "t_peri" : fabs(sc->t_start) > tmax ? "t_start"
                          : fabs(sc->t_end) > tmax ? "t_end" : NULL;
        if (bad != NULL) {
            return fail(err, len, bad, "time out of range (|t| <= 9e15 s)");
        }
    }
    return 0;
}

/* Open path for reading; a directory or an unreadable file is refused by name. */
static FILE *open_scenario(const char *path, char *err, size_t errlen)
{
    struct stat st;
    FILE *f = fopen(path, "r");
    if (f == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    if (fstat(fileno(f), &st) == 0 && S_ISDIR(st.st_mode)) {
        fclose(f);
        snprintf(err, errlen, "%s: is a directory, not a scenario file", path);
        return NULL;
    }
    return f;
}

/* One "key = value" line (comment already cut off): 0, or 2 with err set. */
static int parse_line(char *line, int lineno, scenario_t *s, int *seen, char *err, size_t errlen)
{
    char *eq, *key, *val, *p, *end;
    size_t k;
    int i;
    key = trim(line);
    if (*key == '\0') {
        return 0;
    }
    eq = strchr(key, '=');
    if (eq == NULL) {
        snprintf(err, errlen, "line %d: expected 'key = value'", lineno);
        return 2;
    }
    *eq = '\0';
    val = trim(eq + 1);
    key = trim(key);
    for (k = 0; k < NKEYS; k++) {
        if (strcmp(key, keys[k].key) == 0) {
            break;
        }
    }
    if (k == NKEYS) {
        return fail(err, errlen, key, "unknown key");
    }
    if (seen[k]) {
        return fail(err, errlen, key, "given twice");
    }
    seen[k] = 1;
    p = val;
    for (i = 0; i < keys[k].n; i++) {
        double v;
        errno = 0;
        v = strtod(p, &end);
        if (end == p || errno == ERANGE || !isfinite(v) ||
            (*end != '\0' && !isspace((unsigned char)*end))) {
            return fail(err, errlen, key, keys[k].n == 1 ? "malformed number"
                                                        : "malformed number (expected numbers separated by spaces)");
        }
        ((double *)(void *)((char *)s + keys[k].off))[i] = v;
        p = end;
    }
    if (*trim(p) != '\0') {
        return fail(err, errlen, key, "too many values");
    }
    return 0;
}

/* Every value the flight module receives as a float must be finite there. */
static int check_float(const scenario_t *s, const int *seen, char *err, size_t len)
{
    size_t k;
    int i;
    for (k = 0; k < NKEYS; k++) {
        const double *v = (const double *)(const void *)((const char *)s + keys[k].off);
        for (i = 0; seen[k] && keys[k].real && i < keys[k].n; i++) {
            if (fabs(v[i]) > (double)FLT_MAX) {
                snprintf(err, len, "%s: %.6g overflows float (largest %.8g)", keys[k].key, v[i],
                         (double)FLT_MAX);
                return 2;
            }
        }
    }
    return 0;
}

int scenario_load(const char *path, scenario_t *sc, char *err, size_t errlen)
{
    return scenario_load_prec(path, SCENARIO_DOUBLE, sc, err, errlen);
}

int scenario_load_prec(const char *path, int prec, scenario_t *sc, char *err, size_t errlen)
{
    FILE *f;
    char *line = NULL;
    size_t cap = 0;
    ssize_t len;
    int seen[NKEYS] = {0};
    int lineno = 0, rc = 0;
    size_t k;
    scenario_t s;
    memset(&s, 0, sizeof s);
    f = open_scenario(path, err, errlen);
    if (f == NULL) {
        return 2;
    }
    /* getline: a line of any length is read whole */
    while (rc == 0 && (len = getline(&line, &cap, f)) >= 0) {
        char *text = line, *hash;
        lineno++;
        if ((size_t)len != strlen(line)) {
            snprintf(err, errlen, "line %d: contains a NUL byte", lineno);
            rc = 2;
            break;
        }
        if (lineno == 1 && strncmp(text, "\xEF\xBB\xBF", 3) == 0) {
            text += 3; /* UTF-8 byte-order mark */
        }
        hash = strchr(text, '#');
        if (hash != NULL) {
            *hash = '\0';
        }
        rc = parse_line(text, lineno, &s, seen, err, errlen);
    }
    if (rc == 0 && ferror(f)) {
        snprintf(err, errlen, "%s: read error: %s", path, strerror(errno));
        rc = 2;
    }
    free(line);
    fclose(f);
    if (rc != 0) {
        return rc;
    }
    for (k = 0; k < NKEYS; k++) {
        if (keys[k].required && !seen[k]) {
            return fail(err, errlen, keys[k].key, "missing key");
        }
    }
    {
        double qn = sqrt(s.q_BO[0] * s.q_BO[0] + s.q_BO[1] * s.q_BO[1] + s.q_BO[2] * s.q_BO[2] +
                         s.q_BO[3] * s.q_BO[3]);
        rc = (prec == SCENARIO_FLOAT) ? check_float(&s, seen, err, errlen) : 0;
        if (rc == 0) {
            rc = check_physical(&s, err, errlen);
        }
        if (rc != 0) {
            return rc;
        }
        for (k = 0; k < 4; k++) {
            s.q_BO[k] /= qn;
        }
        s.q_norm = qn;
    }
    *sc = s;
    return 0;
}

long scenario_rows(const scenario_t *sc)
{
    double k;
    if (!(sc->dt > 0.0) || !(sc->t_end >= sc->t_start) || !isfinite(sc->t_end - sc->t_start)) {
        return 0;
    }
    k = floor((sc->t_end - sc->t_start) / sc->dt + 1e-9);
    return (k > 1e12) ? 0 : (long)k + 1;
}
