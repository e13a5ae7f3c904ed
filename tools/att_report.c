/*
 * att_report.c - the measured parts of docs/attitude.md and its figures
 * (make attitude-report, mk/attitude.mk). The page's prose is written by
 * hand; between each pair of markers
 *     <!-- attitude: begin NAME -->  ...  <!-- attitude: end -->
 * this tool writes section NAME from the output of test/test_attitude.c run
 * with ATT_STUDY=1 in double and in float (the same runs assert the bounds),
 * and it draws the figures of docs/fig/att from the error curves those runs print.
 * Nothing here computes a figure of its own: every number is a test's.
 * Usage: att-report --doc docs/attitude.md --fig DIR --test64 FILE --test32 FILE
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "svg.h"

#define MAXL 4096 /* lines of one test output */
#define LINE 4096 /* characters of one line */

typedef struct {
    char *l[MAXL];
    int n;
} text;

static text T64, T32;

static int load(const char *path, text *t)
{
    FILE *f = fopen(path, "r");
    char buf[LINE];
    if (f == NULL) {
        return -1;
    }
    t->n = 0;
    while (t->n < MAXL && fgets(buf, sizeof buf, f) != NULL) {
        buf[strcspn(buf, "\n")] = '\0';
        t->l[t->n] = malloc(strlen(buf) + 1);
        if (t->l[t->n] == NULL) {
            fclose(f);
            return -1;
        }
        strcpy(t->l[t->n], buf);
        t->n++;
    }
    fclose(f);
    return 0;
}

/* s without its leading blanks */
static const char *skip(const char *s)
{
    while (*s == ' ') {
        s++;
    }
    return s;
}

/* field k (0-based) of a '|'-separated line into out, blanks trimmed */
static void field(const char *line, int k, char *out, size_t len)
{
    const char *p = line;
    size_t n;
    for (int i = 0; i < k && p != NULL; i++) {
        p = strchr(p, '|');
        if (p != NULL) {
            p++;
        }
    }
    out[0] = '\0';
    if (p == NULL) {
        return;
    }
    p = skip(p);
    n = strcspn(p, "|");
    while (n > 0 && p[n - 1] == ' ') {
        n--;
    }
    if (n >= len) {
        n = len - 1;
    }
    memcpy(out, p, n);
    out[n] = '\0';
}

/* the line of t that starts (after blanks) with prefix and whose field 1 is key (NULL: any) */
static const char *find(const text *t, const char *prefix, const char *key)
{
    for (int i = 0; i < t->n; i++) {
        char f1[256];
        if (strncmp(skip(t->l[i]), prefix, strlen(prefix)) != 0) {
            continue;
        }
        field(t->l[i], 1, f1, sizeof f1);
        if (key == NULL || strcmp(f1, key) == 0) {
            return t->l[i];
        }
    }
    return NULL;
}

/* the number after word in s ("attitude 4.05e-11 rad": word "attitude"), NAN if none */
static double num_after(const char *s, const char *word)
{
    const char *p = (s != NULL) ? strstr(s, word) : NULL;
    return (p != NULL) ? strtod(p + strlen(word), NULL) : (double)NAN;
}

static void cell(FILE *o, double v)
{
    if (isnan(v)) {
        fputs(" - |", o);
    } else {
        fprintf(o, " %.1e |", v);
    }
}

/* ---- the sections ---------------------------------------------------------- */

/* every "tf GROUP" row of both runs, merged by name */
static void sec_torque_free(FILE *o, const char *group)
{
    char pre[64];
    snprintf(pre, sizeof pre, "tf %s |", group);
    fputs("| case | flags (binary64) | binary64 attitude [rad] | binary64 rate (rel.) | binary32 attitude [rad] | "
          "binary32 rate (rel.) |\n|---|---|---|---|---|---|\n",
          o);
    for (int i = 0; i < T64.n; i++) {
        char name[256], fl[64];
        const char *l32;
        if (strncmp(skip(T64.l[i]), pre, strlen(pre)) != 0) {
            continue;
        }
        field(T64.l[i], 1, name, sizeof name);
        field(T64.l[i], 2, fl, sizeof fl);
        l32 = find(&T32, pre, name);
        fprintf(o, "| %s | %s |", name, fl + strlen("flags "));
        cell(o, num_after(T64.l[i], "attitude "));
        cell(o, num_after(T64.l[i], "rate "));
        cell(o, num_after(l32, "attitude "));
        cell(o, num_after(l32, "rate "));
        fputs("\n", o);
    }
}

/* the "measured" lines of one test (cmocka's test name) of a run */
static void measured_of(FILE *o, const text *t, const char *test)
{
    int in = 0;
    char run[128];
    snprintf(run, sizeof run, "[ RUN      ] %s", test);
    for (int i = 0; i < t->n; i++) {
        if (strncmp(t->l[i], "[ RUN", 5) == 0) {
            in = strcmp(t->l[i], run) == 0;
        } else if (in && strncmp(skip(t->l[i]), "measured ", 9) == 0) {
            fprintf(o, "%s\n", skip(t->l[i]) + 9);
        }
    }
}

static void sec_measured(FILE *o, const char *test)
{
    fputs("```\nbinary64\n", o);
    measured_of(o, &T64, test);
    fputs("binary32\n", o);
    measured_of(o, &T32, test);
    fputs("```\n", o);
}

/* lines starting with prefix, verbatim (without the leading blanks), of one run */
static void sec_lines(FILE *o, const text *t, const char *prefix)
{
    fputs("```\n", o);
    for (int i = 0; i < t->n; i++) {
        if (strncmp(skip(t->l[i]), prefix, strlen(prefix)) == 0) {
            fprintf(o, "%s\n", skip(t->l[i]));
        }
    }
    fputs("```\n", o);
}

/* the four numbers after word in a "tq" line */
static void four(const char *line, const char *word, double v[4])
{
    const char *p = strstr(line, word);
    char *e;
    for (int i = 0; i < 4; i++) {
        v[i] = NAN;
    }
    if (p == NULL) {
        return;
    }
    p += strlen(word);
    for (int i = 0; i < 4; i++) {
        v[i] = strtod(p, &e);
        p = e;
    }
}

/* the "tq" line of scenario name at eps/k of run t */
static const char *tq_line(const text *t, const char *name, int k)
{
    char key[64], pre[64];
    snprintf(pre, sizeof pre, "tq %s ", name);
    snprintf(key, sizeof key, "eps/%d", k);
    for (int i = 0; i < t->n; i++) {
        char f1[64];
        if (strncmp(skip(t->l[i]), pre, strlen(pre)) != 0) {
            continue;
        }
        field(t->l[i], 1, f1, sizeof f1);
        if (strcmp(f1, key) == 0) {
            return t->l[i];
        }
    }
    return NULL;
}

static const char *const SCN[] = {"zmin_e0", "zmax_e0_neg", "axisym_e0", "zmin_e03_neg",
                                  "zmax_e09", "axisym_e09_neg", "zmid_e03"};
#define NSCN 7

static void sec_torque(FILE *o)
{
    fputs("Largest attitude error [rad] of the module (binary64) in each part of the run, at the "
          "scenario's eps; \"bare\": the torque-free motion in the anchor's frame; \"l\": lvec's own "
          "error in l; \"budget\": the torque's term of the error budget (section 7) at the part's end.\n\n"
          "| scenario | eps_torque | orbits | 0 - 1/8 | 1/8 - 1/4 | 1/4 - 1/2 | 1/2 - 1 | bare, 1/2 - 1 | "
          "l, 1/2 - 1 | budget at 1 |\n|---|---|---|---|---|---|---|---|---|---|\n",
          o);
    for (int s = 0; s < NSCN; s++) {
        const char *l = tq_line(&T64, SCN[s], 1);
        double a[4], b[4], lv[4], es[4];
        if (l == NULL) {
            continue;
        }
        four(l, "attitude ", a);
        four(l, "bare ", b);
        four(l, "| l ", lv);
        four(l, "estimate ", es);
        fprintf(o, "| %s | %.1e | %.2f |", SCN[s], num_after(l, "eps_torque "), num_after(l, "orbits "));
        for (int i = 0; i < 4; i++) {
            cell(o, a[i]);
        }
        cell(o, b[3]);
        cell(o, lv[3]);
        cell(o, es[3]);
        fputs("\n", o);
    }
    fputs("\nThe same runs with omega and a0 scaled by k (eps / k, kappa0 and the orbit unchanged): the "
          "largest error over the second half of the run [rad], and its ratio to the error at eps.\n\n"
          "| scenario | binary64 eps | eps/2 | eps/4 | ratio eps/2 | ratio eps/4 | binary32 eps | eps/2 | eps/4 |\n"
          "|---|---|---|---|---|---|---|---|---|\n",
          o);
    for (int s = 0; s < NSCN; s++) {
        double e64[3], e32[3], v[4];
        for (int j = 0; j < 3; j++) {
            const char *l64 = tq_line(&T64, SCN[s], 1 << j), *l32 = tq_line(&T32, SCN[s], 1 << j);
            e64[j] = e32[j] = NAN;
            if (l64 != NULL) {
                four(l64, "attitude ", v);
                e64[j] = v[3];
            }
            if (l32 != NULL) {
                four(l32, "attitude ", v);
                e32[j] = v[3];
            }
        }
        fprintf(o, "| %s |", SCN[s]);
        cell(o, e64[0]);
        cell(o, e64[1]);
        cell(o, e64[2]);
        fprintf(o, " %.3f | %.3f |", e64[1] / e64[0], e64[2] / e64[0]);
        cell(o, e32[0]);
        cell(o, e32[1]);
        cell(o, e32[2]);
        fputs("\n", o);
    }
}

static void sec_illum(FILE *o)
{
    fputs("| motion (binary64) | l . e_r | mean cos eps: sampled / predicted | mean cos^2 eps | least cos eps | "
          "largest cos eps | a sample beyond the band by |\n|---|---|---|---|---|---|---|\n",
          o);
    for (int i = 0; i < T64.n; i++) {
        const char *s = skip(T64.l[i]);
        char f0[128], f[5][64];
        if (strncmp(s, "illum ", 6) != 0) {
            continue;
        }
        field(s, 0, f0, sizeof f0);
        for (int k = 0; k < 5; k++) {
            field(s, k + 1, f[k], sizeof f[k]);
        }
        {
            const char *z = strstr(f0, " z ");
            const char *w = strstr(f0, " window ");
            char name[96];
            size_t n = (size_t)((z != NULL ? z : (w != NULL ? w : f0 + strlen(f0))) - (f0 + 6));
            if (n >= sizeof name) {
                n = sizeof name - 1;
            }
            memcpy(name, f0 + 6, n);
            name[n] = '\0';
            while (n > 0 && name[n - 1] == ' ') {
                name[--n] = '\0';
            }
            fprintf(o, "| %s%s%s | %s | %s | %s | %s | %s | %s |\n", name, w != NULL ? ", window at " : "",
                    w != NULL ? skip(w + 8) : "", z != NULL ? skip(z + 3) : "(moves)", f[0] + 5, f[1] + 6,
                    f[2] + 4, f[3] + 4, f[4] + 8);
        }
    }
}

static void sec_reanchor(FILE *o)
{
    fputs("| horizon [spin periods] | binary64: error from the first anchor | its budget | error after the "
          "re-anchor | binary32: from the first anchor | after the re-anchor |\n|---|---|---|---|---|---|\n",
          o);
    for (int i = 0; i < T64.n; i++) {
        const char *s = skip(T64.l[i]);
        char f1[64], k2[80];
        const char *a64, *a32, *f32;
        if (strncmp(s, "reanchor from ", 14) != 0) {
            continue;
        }
        field(s, 1, f1, sizeof f1);
        snprintf(k2, sizeof k2, "%s", f1);
        a64 = find(&T64, "reanchor after", k2);
        f32 = find(&T32, "reanchor from ", k2);
        a32 = find(&T32, "reanchor after", k2);
        fprintf(o, "| %.0f |", strtod(f1, NULL));
        cell(o, num_after(s, "error "));
        cell(o, num_after(s, "estimate "));
        cell(o, num_after(a64, "error "));
        cell(o, num_after(f32, "error "));
        cell(o, num_after(a32, "error "));
        fputs("\n", o);
    }
}

/* ---- figures ------------------------------------------------------------------- */

#define NC 48
/* the curve (prefix "curve", "lcurve", "ecurve") of scenario name at eps/k: orbits and NC values */
static int curve(const text *t, const char *prefix, const char *name, int k, double *orbits, double v[NC])
{
    char pre[96];
    snprintf(pre, sizeof pre, "%s %s %d ", prefix, name, k);
    for (int i = 0; i < t->n; i++) {
        const char *s = skip(t->l[i]);
        char *e;
        if (strncmp(s, pre, strlen(pre)) != 0) {
            continue;
        }
        s += strlen(pre);
        *orbits = strtod(s, &e);
        for (int j = 0; j < NC; j++) {
            s = e;
            v[j] = strtod(s, &e);
        }
        return 0;
    }
    return -1;
}

static const char *const COL[NSCN] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#17becf"};

/* a legend to the right of panel A */
static void legend_right(svg_doc *d, const svg_panel *A, int n, const char *const *labs, const char *const *cols,
                         const char *const *dash)
{
    svg_panel L = *A;
    L.x = A->x + A->w + 10;
    L.w = 200;
    svg_legend(d, &L, 0, n, labs, cols, dash, NULL);
}

static int fig_horizon(const char *path)
{
    svg_doc d;
    svg_panel A = {90, 60, 700, 420, 0.0, 2.0, 1e-5, 1.0, 0, 1};
    const char *labs[NSCN + 1];
    const char *cols[NSCN + 1], *dash[NSCN + 1];
    if (svg_begin(&d, path, 1000, 540) != 0) {
        return -1;
    }
    svg_text(&d, 500, 26, 15, "middle", "#000",
             "Attitude error against the full dynamics, by horizon (binary64, the scenarios' eps)");
    svg_axes(&d, &A, NULL, "orbits from the anchor", "largest attitude error in 1/48 of the run [rad]");
    for (int s = 0; s < NSCN; s++) {
        double orb, v[NC], ev[NC], x[NC];
        if (curve(&T64, "curve", SCN[s], 1, &orb, v) != 0 || curve(&T64, "ecurve", SCN[s], 1, &orb, ev) != 0) {
            continue;
        }
        for (int j = 0; j < NC; j++) {
            x[j] = orb * (double)(j + 1) / NC;
        }
        svg_line(&d, &A, x, v, NC, COL[s], 1.8, NULL);
        svg_line(&d, &A, x, ev, NC, COL[s], 1.0, "5,4");
        labs[s] = SCN[s];
        cols[s] = COL[s];
        dash[s] = NULL;
    }
    labs[NSCN] = "budget: the torque's term (dashed)";
    cols[NSCN] = "#555";
    dash[NSCN] = "5,4";
    legend_right(&d, &A, NSCN + 1, labs, cols, dash);
    svg_text(&d, 90, 520, 12, "start", "#000",
             "test/test_attitude.c, ATT_STUDY=1: sim_host/scenarios/validate/*.scn (a0 only), DOP853 rtol 1e-12.");
    return svg_end(&d);
}

static int fig_eps(const char *path)
{
    static const int pick[3] = {0, 2, 6};
    static const char *const dsh[3] = {NULL, "6,3", "2,3"};
    svg_doc d;
    svg_panel A = {90, 60, 700, 420, 0.0, 2.0, 0.1, 100.0, 0, 1};
    const char *labs[6], *cols[6], *dash[6];
    int nl = 0;
    if (svg_begin(&d, path, 1000, 540) != 0) {
        return -1;
    }
    svg_text(&d, 500, 26, 15, "middle", "#000",
             "Attitude error / eps_torque at eps, eps/2 and eps/4 (binary64): the curves coincide");
    svg_axes(&d, &A, NULL, "orbits from the anchor", "error / eps_torque");
    for (int p = 0; p < 3; p++) {
        const int s = pick[p];
        for (int j = 0; j < 3; j++) {
            double orb, v[NC], x[NC];
            const char *l = tq_line(&T64, SCN[s], 1 << j);
            const double eps = num_after(l, "eps_torque ");
            if (l == NULL || curve(&T64, "curve", SCN[s], 1 << j, &orb, v) != 0) {
                continue;
            }
            for (int i = 0; i < NC; i++) {
                x[i] = orb * (double)(i + 1) / NC;
                v[i] /= eps;
            }
            svg_line(&d, &A, x, v, NC, COL[s], 1.6, dsh[j]);
        }
        labs[nl] = SCN[s];
        cols[nl] = COL[s];
        dash[nl] = NULL;
        nl++;
    }
    for (int j = 0; j < 3; j++) {
        static const char *const kn[3] = {"eps", "eps/2", "eps/4"};
        labs[nl] = kn[j];
        cols[nl] = "#555";
        dash[nl] = dsh[j];
        nl++;
    }
    legend_right(&d, &A, nl, labs, cols, dash);
    svg_text(&d, 90, 520, 12, "start", "#000",
             "eps/k: omega and a0 times k, kappa0 and the orbit unchanged (test/test_attitude.c, ATT_STUDY=1).");
    return svg_end(&d);
}

/* the value of the "measured" line of t whose label starts with label (NAN if none) */
static double mval(const text *t, const char *label)
{
    for (int i = 0; i < t->n; i++) {
        const char *l = skip(t->l[i]), *b;
        if (strncmp(l, "measured ", 9) != 0 || strncmp(skip(l + 9), label, strlen(label)) != 0) {
            continue;
        }
        b = strstr(l, " (bound");
        if (b == NULL) {
            continue;
        }
        while (b > l && b[-1] != ' ') {
            b--;
        }
        return strtod(b, NULL);
    }
    return NAN;
}

static void sec_summary(FILE *o)
{
    double lo = 1e30, hi = 0.0, rlo = 1e30, rhi = 0.0, elo = 1e30, ehi = 0.0;
    for (int s = 0; s < NSCN; s++) {
        const char *l1 = tq_line(&T64, SCN[s], 1), *l2 = tq_line(&T64, SCN[s], 2);
        double a[4], b[4];
        for (int j = 0; j < 3; j++) {
            const double e = num_after(tq_line(&T64, SCN[s], 1 << j), "eps_torque ");
            if (!isnan(e)) {
                elo = fmin(elo, e);
                ehi = fmax(ehi, e);
            }
        }
        if (l1 == NULL || l2 == NULL) {
            continue;
        }
        four(l1, "attitude ", a);
        four(l2, "attitude ", b);
        lo = fmin(lo, a[3]);
        hi = fmax(hi, a[3]);
        rlo = fmin(rlo, b[3] / a[3]);
        rhi = fmax(rhi, b[3] / a[3]);
    }
    fprintf(o,
            "- **Torque-free**, 1000 spin periods against DOP853: every ordering and both regimes %.1e rad in "
            "binary64 (the bar, test/test_attitude.c: 1e-9) and %.1e rad in binary32; the special bodies (axisymmetric, pure "
            "spins, sphere, a spin in the equal pair, flat, needle, tensors in rotated axes) %.1e and %.1e; "
            "m = 0.99 %.1e and %.1e.\n",
            mval(&T64, "torque-free, 6 orderings x 2 regimes, 1000 periods"),
            mval(&T32, "torque-free, 6 orderings x 2 regimes, 1000 periods"),
            mval(&T64, "torque-free, special bodies"), mval(&T32, "torque-free, special bodies"),
            mval(&T64, "torque-free, m = 0.99, 1000"), mval(&T32, "torque-free, m = 0.99, 1000"));
    fprintf(o,
            "- **With the torque** (seven scaled scenarios, eps_torque %.1e .. %.1e, two orbits): %.1e .. %.1e "
            "rad over the second orbit at the scenarios' eps (binary64); halving eps scales it by %.3f .. "
            "%.3f (first order); the error is at most %.2f of the torque's term of the error budget.\n",
            elo, ehi, lo, hi, rlo, rhi, mval(&T64, "... error / the estimate"));
    fprintf(o,
            "- **Illumination**: torque-free, the mean of cos eps within %.1e and of cos^2 eps within %.1e of "
            "the samples; with the torque, within %.1e and %.1e over 40-period windows.\n",
            mval(&T64, "illum, torque-free, 1000 periods"), mval(&T64, "illum, torque-free: |mean of cos^2"),
            mval(&T64, "illum with torque, 40-period"), mval(&T64, "illum with torque: |mean of cos^2"));
    fprintf(o,
            "- **Re-anchoring** with the moments off by 1e-3: the error is %.2f .. %.2f times the inertia term "
            "of the budget while below 0.3 rad.\n",
            1.0 / mval(&T64, "re-anchor: estimate / error"), mval(&T64, "re-anchor: error / estimate"));
}

/* ---- the page ------------------------------------------------------------------ */

static int section(FILE *o, const char *name)
{
    if (strcmp(name, "summary") == 0) {
        sec_summary(o);
    } else if (strcmp(name, "torque-free") == 0) {
        sec_torque_free(o, "orderings");
        fputs("\n", o);
        sec_torque_free(o, "special");
        fputs("\n", o);
        sec_measured(o, "test_torque_free_orderings");
        sec_measured(o, "test_torque_free_special");
    } else if (strcmp(name, "separatrix") == 0) {
        sec_torque_free(o, "sep");
        fputs("\n", o);
        sec_lines(o, &T64, "D = I2");
        fputs("\nbinary64:\n\n", o);
        sec_lines(o, &T64, "sep scan");
        fputs("\nbinary32:\n\n", o);
        sec_lines(o, &T32, "sep scan");
        fputs("\n", o);
        sec_measured(o, "test_separatrix");
    } else if (strcmp(name, "torque") == 0) {
        sec_torque(o);
        fputs("\n", o);
        sec_measured(o, "test_torque_scenarios");
    } else if (strcmp(name, "illum") == 0) {
        sec_illum(o);
        fputs("\n", o);
        sec_measured(o, "test_illum_torque_free");
        sec_measured(o, "test_illum_torque");
    } else if (strcmp(name, "reanchor") == 0) {
        sec_reanchor(o);
        fputs("\n", o);
        sec_measured(o, "test_reanchor_estimate");
    } else if (strcmp(name, "statuses") == 0) {
        fputs("binary64:\n\n", o);
        sec_lines(o, &T64, "corrupt:");
        fputs("\nbinary32:\n\n", o);
        sec_lines(o, &T32, "corrupt:");
        fputs("\n", o);
        sec_measured(o, "test_statuses");
        sec_measured(o, "test_carry");
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *doc = NULL, *fig = NULL, *t64 = NULL, *t32 = NULL;
    char tmp[512], path[512], line[LINE];
    FILE *in, *out;
    int skipping = 0, nsec = 0;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (strcmp(argv[i], "--doc") == 0) doc = argv[i + 1];
        else if (strcmp(argv[i], "--fig") == 0) fig = argv[i + 1];
        else if (strcmp(argv[i], "--test64") == 0) t64 = argv[i + 1];
        else if (strcmp(argv[i], "--test32") == 0) t32 = argv[i + 1];
    }
    if (doc == NULL || fig == NULL || t64 == NULL || t32 == NULL) {
        fprintf(stderr, "usage: att-report --doc F --fig DIR --test64 F --test32 F\n");
        return 2;
    }
    if (load(t64, &T64) != 0 || load(t32, &T32) != 0) {
        fprintf(stderr, "att-report: cannot read the test outputs\n");
        return 1;
    }
    if (find(&T64, "curve", NULL) == NULL) {
        fprintf(stderr, "att-report: %s has no curves: run the test with ATT_STUDY=1\n", t64);
        return 1;
    }
    snprintf(path, sizeof path, "%s/error_horizon.svg", fig);
    if (fig_horizon(path) != 0) {
        return 1;
    }
    snprintf(path, sizeof path, "%s/error_eps.svg", fig);
    if (fig_eps(path) != 0) {
        return 1;
    }
    snprintf(tmp, sizeof tmp, "%s.tmp", doc);
    in = fopen(doc, "r");
    out = fopen(tmp, "w");
    if (in == NULL || out == NULL) {
        fprintf(stderr, "att-report: cannot open %s or %s\n", doc, tmp);
        return 1;
    }
    while (fgets(line, sizeof line, in) != NULL) {
        static const char begin[] = "<!-- attitude: begin ";
        if (strncmp(line, begin, strlen(begin)) == 0) {
            char name[64];
            fputs(line, out);
            if (sscanf(line + strlen(begin), "%63s", name) != 1 || section(out, name) != 0) {
                fprintf(stderr, "att-report: unknown section in %s", line);
                return 1;
            }
            skipping = 1;
            nsec++;
        } else if (strncmp(line, "<!-- attitude: end -->", 22) == 0) {
            fputs(line, out);
            skipping = 0;
        } else if (!skipping) {
            fputs(line, out);
        }
    }
    fclose(in);
    if (fclose(out) != 0 || skipping || rename(tmp, doc) != 0) {
        fprintf(stderr, "att-report: could not write %s\n", doc);
        return 1;
    }
    printf("att-report: %d sections of %s, %s/error_horizon.svg, %s/error_eps.svg\n", nsec, doc, fig, fig);
    return 0;
}
