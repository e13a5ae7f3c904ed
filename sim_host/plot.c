/*
 * plot.c - lvec-plot: the track figure (track_plot.h) of an lvec-sim CSV.
 *   lvec-plot [--title TEXT] CSV SVG
 * The CSV is lvec-sim's (--model averaged or compare): columns nu, lx, ly, lz,
 * and, from compare, lx_full, ly_full, lz_full. The cone axis is fitted to the
 * averaged track. Exit codes: 0, 2 usage or unreadable CSV.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "track_plot.h"

#define MAXCOL 32

static int split(char *line, char **f)
{
    int n = 0;
    char *s = line;
    while (n < MAXCOL) {
        f[n++] = s;
        s = strchr(s, ',');
        if (s == NULL) break;
        *s++ = '\0';
    }
    return n;
}

int main(int argc, char **argv)
{
    const char *title = "track of l = L/|L|", *in = NULL, *outp = NULL;
    static char line[4096];
    char *f[MAXCOL];
    int col[7] = {-1, -1, -1, -1, -1, -1, -1}, i, nf;
    static const char *names[7] = {"nu", "lx", "ly", "lz", "lx_full", "ly_full", "lz_full"};
    double *nu = NULL, *la = NULL, *lf = NULL;
    long n = 0, cap = 0;
    FILE *fp;
    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--title") == 0 && i + 1 < argc) {
            title = argv[++i];
        } else if (in == NULL) {
            in = argv[i];
        } else if (outp == NULL) {
            outp = argv[i];
        } else {
            in = NULL;
            break;
        }
    }
    if (in == NULL || outp == NULL) {
        fprintf(stderr, "usage: lvec-plot [--title TEXT] CSV SVG\n");
        return 2;
    }
    fp = fopen(in, "r");
    if (fp == NULL || fgets(line, sizeof line, fp) == NULL) {
        fprintf(stderr, "lvec-plot: %s: cannot read\n", in);
        return 2;
    }
    line[strcspn(line, "\r\n")] = '\0';
    nf = split(line, f);
    for (i = 0; i < nf; i++)
        for (int j = 0; j < 7; j++)
            if (strcmp(f[i], names[j]) == 0) col[j] = i;
    if (col[0] < 0 || col[1] < 0 || col[2] < 0 || col[3] < 0) {
        fprintf(stderr, "lvec-plot: %s: need columns nu, lx, ly, lz\n", in);
        return 2;
    }
    int full = col[4] >= 0 && col[5] >= 0 && col[6] >= 0;
    while (fgets(line, sizeof line, fp) != NULL) {
        if (n == cap) {
            cap = cap ? 2 * cap : 4096;
            nu = realloc(nu, (size_t)cap * sizeof *nu);
            la = realloc(la, (size_t)cap * 3 * sizeof *la);
            lf = realloc(lf, (size_t)cap * 3 * sizeof *lf);
            if (nu == NULL || la == NULL || lf == NULL) {
                fprintf(stderr, "lvec-plot: out of memory\n");
                return 2;
            }
        }
        nf = split(line, f);
        if (nf <= col[3] || (full && nf <= col[6])) {
            fprintf(stderr, "lvec-plot: %s: short row %ld\n", in, n + 2);
            return 2;
        }
        nu[n] = strtod(f[col[0]], NULL);
        for (i = 0; i < 3; i++) {
            la[3 * n + i] = strtod(f[col[1 + i]], NULL);
            lf[3 * n + i] = full ? strtod(f[col[4 + i]], NULL) : 0.0;
        }
        n++;
    }
    fclose(fp);
    {
        char note[256];
        track_plot_t tp = {n, nu, la, full ? lf : NULL, {0, 0, 0}, title, note};
        snprintf(note, sizeof note, "%s: %ld rows; the cone axis is fitted to the averaged track.", in, n);
        if (track_plot_svg(outp, &tp) != 0) {
            fprintf(stderr, "lvec-plot: %s: cannot write the figure\n", outp);
            return 2;
        }
    }
    free(nu);
    free(la);
    free(lf);
    return 0;
}
