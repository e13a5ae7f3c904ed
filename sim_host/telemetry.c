/*
 * telemetry.c - the telemetry file of lvec-sim --fit (see telemetry.h).
 */
#include "telemetry.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The next comma-separated number of *p into *v: 0, or -1 (not a number). */
static int field(char **p, double *v)
{
    char *end;
    while (**p == ' ' || **p == '\t') {
        (*p)++;
    }
    errno = 0;
    *v = strtod(*p, &end);
    if (end == *p || errno == ERANGE) {
        return -1;
    }
    while (*end == ' ' || *end == '\t') {
        end++;
    }
    if (*end != ',' && *end != '\0') {
        return -1;
    }
    *p = (*end == ',') ? end + 1 : end;
    return 0;
}

/* "PATH: row K (line L): " and the reason into err. */
static void row_err(char *err, size_t errlen, const char *path, long k, long lineno, const char *fmt, ...)
{
    va_list ap;
    int o = snprintf(err, errlen, "%s: row %ld (line %ld): ", path, k, lineno);
    if (o < 0 || (size_t)o >= errlen) {
        return;
    }
    va_start(ap, fmt);
    vsnprintf(err + o, errlen - (size_t)o, fmt, ap);
    va_end(ap);
}

/* The line without its end (\n, \r\n). */
static void chomp(char *s)
{
    size_t n = strlen(s);
    while (n > 0 && (s[n - 1] == '\n' || s[n - 1] == '\r')) {
        s[--n] = '\0';
    }
}

int telem_read(const char *path, double sigma_default, double t_min, telem_row_t **rows, long *n,
               char *err, size_t errlen)
{
    FILE *f = fopen(path, "r");
    char line[4096];
    telem_row_t *r = NULL;
    long cap = 0, k = 0, lineno = 1;
    int ncol;
    *rows = NULL;
    *n = 0;
    if (f == NULL) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        return 2;
    }
/* a bad row: the reason, then the end of the read */
#define FAIL(...)                                                                                  \
    do {                                                                                           \
        row_err(err, errlen, path, k + 1, lineno, __VA_ARGS__);                                   \
        goto fail;                                                                                 \
    } while (0)
    if (fgets(line, sizeof line, f) == NULL) {
        snprintf(err, errlen, "%s: empty (the header t,lx,ly,lz[,sigma] is missing)", path);
        fclose(f);
        return 2;
    }
    chomp(line);
    if (strcmp(line, "t,lx,ly,lz") == 0) {
        ncol = 4;
    } else if (strcmp(line, "t,lx,ly,lz,sigma") == 0) {
        ncol = 5;
    } else {
        snprintf(err, errlen, "%s: line 1: the header must be t,lx,ly,lz or t,lx,ly,lz,sigma", path);
        fclose(f);
        return 2;
    }
    while (fgets(line, sizeof line, f) != NULL) {
        double v[5], nl;
        char *p = line;
        int i;
        lineno++;
        if (strchr(line, '\n') == NULL && !feof(f)) {
            FAIL("line longer than %zu bytes", sizeof line - 2u);
        }
        chomp(line);
        if (line[strspn(line, " \t")] == '\0') {
            continue;
        }
        for (i = 0; i < ncol; i++) {
            if (*p == '\0' || field(&p, &v[i]) != 0) {
                FAIL("column %d is not a number (want %d numbers)", i + 1, ncol);
            }
            if (!isfinite(v[i])) {
                FAIL("column %d is not finite", i + 1);
            }
        }
        if (*p != '\0') {
            FAIL("more than %d columns", ncol);
        }
        if (k > 0 && !(v[0] > r[k - 1].t)) {
            FAIL("time %.17g s is not after the row before (%.17g s)", v[0], r[k - 1].t);
        }
        if (!(v[0] >= t_min)) {
            FAIL("time %.17g s is before the scenario's t_start (%.17g s)", v[0], t_min);
        }
        nl = sqrt(v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
        if (!(fabs(nl - 1.0) <= TELEM_UNIT_TOL)) {
            FAIL("|l| = %.9g is not unit within %g", nl, TELEM_UNIT_TOL);
        }
        if (ncol == 5 && !(v[4] >= TELEM_SIGMA_MIN && v[4] <= TELEM_SIGMA_MAX)) {
            FAIL("sigma = %.9g is outside [%g, %g] rad", v[4], TELEM_SIGMA_MIN, TELEM_SIGMA_MAX);
        }
        if (k == cap) {
            telem_row_t *nr;
            cap = cap ? 2 * cap : 1024;
            nr = realloc(r, (size_t)cap * sizeof *r);
            if (nr == NULL) {
                FAIL("out of memory");
            }
            r = nr;
        }
        r[k].t = v[0];
        for (i = 0; i < 3; i++) {
            r[k].l[i] = v[i + 1];
        }
        r[k].sigma = (ncol == 5) ? v[4] : sigma_default;
        k++;
    }
#undef FAIL
    if (ferror(f)) {
        snprintf(err, errlen, "%s: read error", path);
        goto fail;
    }
    fclose(f);
    if (k == 0) {
        snprintf(err, errlen, "%s: no rows after the header", path);
        free(r);
        return 2;
    }
    *rows = r;
    *n = k;
    return 0;
fail:
    free(r);
    fclose(f);
    return 2;
}
