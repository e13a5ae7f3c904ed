/*
 * scenario.c - parse and check an lvec-sim scenario file (see scenario.h).
 */
#include "scenario.h"

#include <ctype.h>
#include <errno.h>
#include <float.h>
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
    {"inertia", 3, OFF(inertia_B), 0, 1}, /* or inertia_tensor: one of the two is required */
    {"inertia_tensor", 6, OFF(J_B), 0, 1}, {"k_B", 3, OFF(k_B), 0, 1},
    {"omega", 3, OFF(omega_B), 1, 1},     {"q_BO", 4, OFF(q_BO), 1, 1},
    {"a0", 1, OFF(a0), 1, 1},             {"a1", 1, OFF(a1), 0, 1},
    {"r0", 1, OFF(r0), 1, 1},             {"mu", 1, OFF(mu), 1, 1},
    {"p", 1, OFF(p), 1, 1},               {"e", 1, OFF(e), 1, 1},
    {"t_peri", 1, OFF(t_peri), 1, 0},     {"t_start", 1, OFF(t_start), 1, 0},
    {"t_end", 1, OFF(t_end), 1, 0},       {"dt", 1, OFF(dt), 1, 0},
};
enum { K_INERTIA = 0, K_TENSOR = 1, K_KB = 2 }; /* their places in keys[] */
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

/* The moments: as given (inertia), or the principal moments of the tensor. */
static int check_inertia(const scenario_t *sc, int tensor, char *err, size_t len)
{
    double P[3];
    const double *I = sc->inertia_B;
    const char *key = tensor ? "inertia_tensor" : "inertia";
    int i;
    if (tensor) {
        scenario_principal(sc, P);
        I = P;
        if (!(P[0] > 0.0)) {
            snprintf(err, len, "inertia_tensor: not positive definite (principal moments %.6g %.6g %.6g)",
                     P[0], P[1], P[2]);
            return 2;
        }
    }
    for (i = 0; i < 3; i++) {
        if (!in_range(I[i], DOM_INERTIA_MIN, DOM_INERTIA_MAX)) {
            if (tensor) {
                snprintf(err, len, "inertia_tensor: principal moment %.6g is outside the module's range "
                                   "[%g, %g] kg m^2", I[i], DOM_INERTIA_MIN, DOM_INERTIA_MAX);
                return 2;
            }
            return range_fail(err, len, key, I[i], DOM_INERTIA_MIN, DOM_INERTIA_MAX, "kg m^2");
        }
    }
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1]) {
        return fail(err, len, key, tensor ? "principal moments violate the triangle inequality"
                                          : "moments violate the triangle inequality");
    }
    return 0;
}

/* The physical checks, and the flight module's domain (module_domain.h), each
 * by its key; q_BO need not be unit (it is normalised after). */
static int check_physical(const scenario_t *sc, int tensor, char *err, size_t len)
{
    const double *q = sc->q_BO, *w = sc->omega_B;
    double qn = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    int i;
    if (check_inertia(sc, tensor, err, len) != 0) {
        return 2;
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
        scenario_L_B(sc, L_B);
        for (i = 0; i < 4; i++) {
            qu[i] = q[i] / qn;
        }
        full_quat_rotate(qu, L_B, L_O);
        L = sqrt(L_B[0] * L_B[0] + L_B[1] * L_B[1] + L_B[2] * L_B[2]);
        for (i = 0; i < 3; i++) {
            if (!(fabs(L_O[i]) <= DOM_LCOMP_MAX)) {
                snprintf(err, len, "omega: L = J omega has a component %.6g in OXYZ, beyond the module's "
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
        if (end != p && errno == ERANGE && (*end == '\0' || isspace((unsigned char)*end))) {
            snprintf(err, errlen, "%s: %.*s is beyond the range of a double", key, (int)(end - p < 40 ? end - p : 40), p);
            return 2;
        }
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

/* inertia or inertia_tensor (one of them), k_B: the defaults filled in, J_B
 * always set, k_B checked unit and normalised. */
static int body_keys(scenario_t *s, const int *seen, char *err, size_t len)
{
    double n;
    int i;
    if (seen[K_INERTIA] && seen[K_TENSOR]) {
        return fail(err, len, "inertia_tensor", "give inertia or inertia_tensor, not both");
    }
    if (!seen[K_INERTIA] && !seen[K_TENSOR]) {
        return fail(err, len, "inertia", "missing key (inertia, or inertia_tensor)");
    }
    for (i = 0; i < 3; i++) {
        if (seen[K_INERTIA]) {
            s->J_B[i] = s->inertia_B[i];
            s->J_B[3 + i] = 0.0;
        } else {
            s->inertia_B[i] = s->J_B[i];
        }
    }
    if (!seen[K_KB]) {
        s->k_B[0] = s->k_B[1] = 0.0;
        s->k_B[2] = 1.0;
        return 0;
    }
    n = sqrt(s->k_B[0] * s->k_B[0] + s->k_B[1] * s->k_B[1] + s->k_B[2] * s->k_B[2]);
    if (!(fabs(n - 1.0) <= 1e-6)) {
        snprintf(err, len, "k_B: not a unit vector: |k_B| = %.9g (must be 1 within 1e-6)", n);
        return 2;
    }
    for (i = 0; i < 3; i++) {
        s->k_B[i] /= n;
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
    rc = body_keys(&s, seen, err, errlen);
    if (rc != 0) {
        return rc;
    }
    {
        double qn = sqrt(s.q_BO[0] * s.q_BO[0] + s.q_BO[1] * s.q_BO[1] + s.q_BO[2] * s.q_BO[2] +
                         s.q_BO[3] * s.q_BO[3]);
        rc = (prec == SCENARIO_FLOAT) ? check_float(&s, seen, err, errlen) : 0;
        if (rc == 0) {
            rc = check_physical(&s, seen[K_TENSOR], err, errlen);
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

void scenario_J(const scenario_t *sc, double J[3][3])
{
    const double *j = sc->J_B;
    int i, zero = 1;
    for (i = 0; i < 6; i++) {
        zero = zero && j[i] == 0.0;
    }
    if (zero) {
        memset(J, 0, 9 * sizeof J[0][0]);
        for (i = 0; i < 3; i++) {
            J[i][i] = sc->inertia_B[i];
        }
        return;
    }
    J[0][0] = j[0];
    J[1][1] = j[1];
    J[2][2] = j[2];
    J[0][1] = J[1][0] = j[3];
    J[0][2] = J[2][0] = j[4];
    J[1][2] = J[2][1] = j[5];
}

void scenario_k(const scenario_t *sc, double k[3])
{
    const double *v = sc->k_B;
    double n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    int i;
    if (n == 0.0) {
        k[0] = k[1] = 0.0;
        k[2] = 1.0;
        return;
    }
    for (i = 0; i < 3; i++) {
        k[i] = (n == 1.0) ? v[i] : v[i] / n;
    }
}

void scenario_L_B(const scenario_t *sc, double L_B[3])
{
    double J[3][3];
    int i;
    scenario_J(sc, J);
    for (i = 0; i < 3; i++) {
        L_B[i] = J[i][0] * sc->omega_B[0] + J[i][1] * sc->omega_B[1] + J[i][2] * sc->omega_B[2];
    }
}

void scenario_principal_axes(const scenario_t *sc, double I[3], double V[3][3])
{
    double a[3][3], t;
    int sweep, p, q, r;
    scenario_J(sc, a);
    for (p = 0; p < 3; p++) {
        for (q = 0; q < 3; q++) {
            V[p][q] = (p == q) ? 1.0 : 0.0;
        }
    }
    /* cyclic Jacobi: each rotation zeroes a[p][q]; converges quadratically, a few sweeps */
    for (sweep = 0; sweep < 50; sweep++) { /* bound: 50 sweeps (3x3 needs < 10) */
        double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        double dia = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (!(off > 1e-36 * dia)) {
            break;
        }
        for (p = 0; p < 2; p++) {
            for (q = p + 1; q < 3; q++) {
                double apq = a[p][q], th, c, s, app = a[p][p], aqq = a[q][q];
                if (apq == 0.0) {
                    continue;
                }
                th = (aqq - app) / (2.0 * apq);
                t = (fabs(th) > 1e150) ? 0.5 / th : ((th >= 0.0) ? 1.0 : -1.0) / (fabs(th) + sqrt(th * th + 1.0));
                c = 1.0 / sqrt(t * t + 1.0);
                s = t * c;
                a[p][p] = app - t * apq;
                a[q][q] = aqq + t * apq;
                a[p][q] = a[q][p] = 0.0;
                for (r = 0; r < 3; r++) {
                    double vrp = V[r][p], vrq = V[r][q];
                    V[r][p] = c * vrp - s * vrq;
                    V[r][q] = s * vrp + c * vrq;
                    if (r != p && r != q) {
                        double arp = a[r][p], arq = a[r][q];
                        a[r][p] = a[p][r] = c * arp - s * arq;
                        a[r][q] = a[q][r] = s * arp + c * arq;
                    }
                }
            }
        }
    }
    I[0] = a[0][0];
    I[1] = a[1][1];
    I[2] = a[2][2];
}

void scenario_principal(const scenario_t *sc, double I[3])
{
    double V[3][3], t;
    int p, q;
    scenario_principal_axes(sc, I, V);
    for (p = 0; p < 2; p++) { /* ascending */
        for (q = p + 1; q < 3; q++) {
            if (I[q] < I[p]) {
                t = I[p];
                I[p] = I[q];
                I[q] = t;
            }
        }
    }
}

int scenario_principal_z(const scenario_t *sc)
{
    double J[3][3], k[3];
    scenario_J(sc, J);
    scenario_k(sc, k);
    return J[0][1] == 0.0 && J[0][2] == 0.0 && J[1][2] == 0.0 && k[0] == 0.0 && k[1] == 0.0 && k[2] == 1.0;
}
