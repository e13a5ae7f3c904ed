/*
 * main.c - lvec-sim, the host CLI.
 *   lvec-sim [--model averaged|full|compare] [--precision double|float] [--csv FILE] SCENARIO
 * Writes CSV (header first; first five columns t,nu,lx,ly,lz) to stdout or FILE.
 * Exit codes: 0 success, 2 bad scenario or usage (one line on stderr, no CSV).
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "avg_run.h"
#include "scenario.h"

static void usage(void)
{
    fprintf(stderr, "usage: lvec-sim [--model averaged|full|compare] [--precision double|float] "
                    "[--csv FILE] SCENARIO\n");
}

/* Output opened at the first row: the run validates everything (init and
 * both ends of the grid) before it emits a row, so a rejected scenario
 * writes no CSV at all, not even a header or an empty file. */
typedef struct {
    FILE *f;
    const char *path;
} out_ctx;

static int print_avg(const avg_row_t *r, void *vctx)
{
    out_ctx *c = vctx;
    int n;
    if (c->f == NULL) {
        c->f = (c->path != NULL) ? fopen(c->path, "w") : stdout;
        if (c->f == NULL) {
            fprintf(stderr, "lvec-sim: --csv %s: cannot open for writing\n", c->path);
            return 1;
        }
        fprintf(c->f, "%s\n", AVG_HEADER);
    }
    n = fprintf(c->f, "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%ld\n", r->t,
                    r->nu, r->l_O[0], r->l_O[1], r->l_O[2], r->rho, r->sigma, r->chi, r->eps_L,
                    r->R, r->rev);
    return n < 0;
}

int main(int argc, char **argv)
{
    const char *model = "averaged", *prec = "double", *csv = NULL, *path = NULL;
    scenario_t sc;
    char err[512];
    out_ctx ctx;
    avg_info_t info;
    int i, rc;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--model") == 0 && i + 1 < argc) {
            model = argv[++i];
        } else if (strcmp(argv[i], "--precision") == 0 && i + 1 < argc) {
            prec = argv[++i];
        } else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
            csv = argv[++i];
        } else if (strcmp(argv[i], "-h") == 0 || strcmp(argv[i], "--help") == 0) {
            usage();
            return 0;
        } else if (argv[i][0] == '-' && argv[i][1] != '\0') {
            fprintf(stderr, "lvec-sim: unknown option %s\n", argv[i]);
            usage();
            return 2;
        } else if (path == NULL) {
            path = argv[i];
        } else {
            fprintf(stderr, "lvec-sim: more than one scenario given\n");
            return 2;
        }
    }
    if (path == NULL) {
        usage();
        return 2;
    }
    if (strcmp(prec, "double") != 0 && strcmp(prec, "float") != 0) {
        fprintf(stderr, "lvec-sim: --precision must be double or float\n");
        return 2;
    }
    if (strcmp(model, "averaged") != 0) {
        fprintf(stderr, "lvec-sim: --model must be averaged (full and compare: not built yet)\n");
        return 2;
    }
    if (scenario_load(path, &sc, err, sizeof err) != 0) {
        fprintf(stderr, "lvec-sim: %s\n", err);
        return 2;
    }
    {
        int (*run)(const scenario_t *, avg_row_fn, void *, avg_info_t *, char *, size_t) =
            (strcmp(prec, "float") == 0) ? avg_run_f32 : avg_run_f64;
        ctx.f = NULL;
        ctx.path = csv;
        rc = run(&sc, print_avg, &ctx, &info, err, sizeof err);
        if (ctx.f != NULL && ctx.f != stdout) {
            fclose(ctx.f);
        }
        if (rc != 0) {
            fprintf(stderr, "lvec-sim: %s\n", err);
            return 2;
        }
        fprintf(stderr, "lvec-sim: %ld rows, %s model, %s precision; F=%.9g G=%.9g kappa0=%.9g k2=%.9g regime=%u flags=0x%x\n",
                scenario_rows(&sc), model, prec, info.F, info.G, info.kappa0, info.k2, info.regime,
                info.flags);
    }
    return 0;
}
