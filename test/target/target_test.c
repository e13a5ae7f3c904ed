/*
 * target_test.c - the flight module on the target against the host.
 *
 * Runs every operation of build/tv/tv_vectors.h (generated on the host by
 * test/target/gen_vectors.c from the host's float and double builds)
 * through tv_exec (tv_exec.c, this build's precision) and compares:
 *   - the status, exactly, with the host build of the same precision; on
 *     any error the objects passed in must be byte-for-byte unchanged;
 *   - integers (rev, regime, flags, mismatch, t0, the checkpoint's length)
 *     exactly, with the host build of the same precision, and the CRC-32
 *     of the state's bytes after every call that writes or reports it, and
 *     of the bytes of every checkpoint: the same bytes as on the host;
 *   - reals: bit-for-bit with the host build of the same precision. The
 *     fsw build uses no FMA contraction (-std=c99 implies -ffp-contract=off
 *     and the flags say so explicitly), every operation is IEEE-754
 *     round-to-nearest on both sides (FPU, libgcc soft-float, x86-64
 *     SSE2), and integer-to-float conversions round the same, so the
 *     results agree to the bit;
 *   - float build only: reals also within a tolerance of the host's double
 *     results (below, from measurement);
 *   - the port's double sqrt: bit-for-bit with the host's sqrtsd, in both
 *     precisions' images.
 * Prints "target-test <t> <p>: N passed, M failed" and returns 1 if M > 0.
 *
 * Float-vs-double tolerances, per category of case (tv.h: the generator
 * marks each operation nominal, stressed or not compared) and result
 * class. Azimuths (sigma, chi) are compared as displacements on the
 * sphere (error x sin rho), since they are undefined at the poles.
 * Measured maxima over these vectors (host f32 vs host f64; printed by
 * gen_vectors on stderr, and by this program as "max dev"), and the bound:
 *   nominal  outputs: unit 2.6e-5 -> 5e-5, angle 3.3e-5 -> 7e-5 rad,
 *                     nu 1.9e-5 -> 4e-5 rad, R 1.8e-6 -> 4e-6 relative
 *   nominal  state:   unit 1.5e-6 -> 1e-5, nu0 4.0e-6 -> 1e-5 rad,
 *                     dimensional 4.3e-7 -> 3e-6 relative
 *   stressed outputs: unit 8.3e-4 -> 2e-3, angle 8.3e-4 -> 2e-3 rad,
 *                     nu 2.7e-4 -> 6e-4 rad, R 1.4e-3 -> 3e-3 relative
 *   stressed state:   unit 4.0e-5 -> 1e-4, nu0 1.4e-6 -> 1e-5 rad,
 *                     dimensional 5.6e-7 -> 1e-5 relative
 * ("state" is the telemetry of lvec_*_diag: F, G, kappa0, kappa1, l0_O,
 * cos_lk unit; L, D, period_nu dimensional.)
 * k2, sep and t_nut are never compared with double (they inherit the
 * conditioning of D - I2), only bit-for-bit with the host float build.
 */
#include "lvec_short.h"
#include "tgt.h"
#include "tv.h"
#include "tv_vectors.h"

double sqrt(double x); /* port/common/tgt_sqrt.c */

/* [category][state?][class: unit, angle, nu, relative] */
static const double tol[2][2][4] = {
    {{5e-5, 7e-5, 4e-5, 4e-6}, {1e-5, 1e-5, 1e-5, 3e-6}},
    {{2e-3, 2e-3, 6e-4, 3e-3}, {1e-4, 1e-5, 1e-5, 1e-5}},
};
static double maxdev[2][2][4];

typedef union {
    double d;
    uint64_t u;
} bits;

static int is_nan(double x) { return x != x; }

static int same_bits(double a, double b)
{
    bits x, y;
    x.d = a;
    y.d = b;
    return x.u == y.u || (is_nan(a) && is_nan(b));
}

static unsigned nfail_lines;
static int fail(unsigned i, const char *what, unsigned k)
{
    if (nfail_lines < 40u) {
        tgt_puts("target-test: op ");
        tgt_put_u64(i);
        tgt_puts(" (type ");
        tgt_put_u64(tv_ins[i].op);
        tgt_puts("): ");
        tgt_puts(what);
        tgt_puts(" slot ");
        tgt_put_u64(k);
        tgt_puts("\n");
    }
    nfail_lines++;
    return 1;
}

static int check(unsigned i, const tv_res *r)
{
#if LVEC_DOUBLE
    const tv_res *x = &tv_x64[i];
#else
    const tv_res *x = &tv_x32[i];
#endif
    const tv_res *xd = &tv_x64[i];
    unsigned op = tv_ins[i].op;
    int st = tv_state_op(op);
    int bad = 0;
    if (r->status != x->status) {
        return fail(i, "status", (unsigned)r->status);
    }
    if (r->status != 0) {
        return r->unchanged ? 0 : fail(i, "objects changed on error", 0);
    }
    if (r->crc != x->crc) {
        bad |= fail(i, st ? "state bytes differ from the host (CRC)"
                          : "checkpoint bytes differ from the host (CRC)", 0);
    }
    if (r->rev != x->rev || r->regime != x->regime || r->flags != x->flags ||
        r->mismatch != x->mismatch || r->t0 != x->t0 || r->used != x->used || r->nr != x->nr) {
        return fail(i, "integer result", 0);
    }
    for (unsigned k = 0; k < r->nr; k++) {
        if (op == TV_SQRT) {
            if (!same_bits(r->r[k], xd->r[k])) {
                bad |= fail(i, "sqrt not bit-exact", k);
            }
            continue;
        }
        if (!same_bits(r->r[k], x->r[k])) {
            bad |= fail(i, "not bit-for-bit with the host", k);
        }
        if (!LVEC_DOUBLE && xd->status == 0 && xd->nr == r->nr && tv_ins[i].cat != TV_CAT_NONE &&
            tv_class(op, k) != TV_C_NONE) {
            int c = tv_class(op, k);
            unsigned g = tv_ins[i].cat;
            double d = tv_dev(op, k, r->r[k], xd->r[k]);
            if (op == TV_PREDICT_ANGLES && (k == TV_O_SIGMA || k == TV_O_CHI)) {
                const double *l = &xd->r[TV_O_L]; /* sin rho = |l x Y| */
                d *= sqrt(l[0] * l[0] + l[2] * l[2]);
            }
            if (d > maxdev[g][st][c]) {
                maxdev[g][st][c] = d;
            }
            if (!(d <= tol[g][st][c])) {
                bad |= fail(i, "float vs double beyond tolerance", k);
            }
        }
    }
    return bad;
}

static void put_sci(double x)
{
    /* x as m.mmm e-NN for 0 < x < 1 (enough for deviations) */
    int ex = 0;
    if (!(x > 0.0)) {
        tgt_puts("0");
        return;
    }
    while (x < 1.0 && ex > -30) {
        x *= 10.0;
        ex--;
    }
    tgt_put_fix((float)x, 2);
    tgt_puts("e");
    tgt_put_i64(ex);
}

int main(void)
{
    unsigned pass = 0, nfail = 0;
    static tv_res r;
    for (unsigned i = 0; i < TV_NOPS_TOTAL; i++) {
        (void)tv_exec(&tv_ins[i], tv_cfgs, &r);
        if (check(i, &r) == 0) {
            pass++;
        } else {
            nfail++;
        }
    }
    if (!LVEC_DOUBLE) {
        static const char *const cn[4] = {"unit", "angle", "nu", "rel"};
        for (int g = 0; g < 2; g++) {
            for (int s = 0; s < 2; s++) {
                tgt_puts("target-test: max dev vs double, ");
                tgt_puts(g ? "stressed " : "nominal ");
                tgt_puts(s ? "state: " : "outputs: ");
                for (int c = 0; c < 4; c++) {
                    tgt_puts(cn[c]);
                    tgt_puts(" ");
                    put_sci(maxdev[g][s][c]);
                    tgt_puts(c < 3 ? ", " : "\n");
                }
            }
        }
    }
    tgt_puts("target-test " TGT_NAME " ");
    tgt_puts(LVEC_DOUBLE ? "f64" : "f32");
    tgt_puts(": ");
    tgt_put_u64(pass);
    tgt_puts(" passed, ");
    tgt_put_u64(nfail);
    tgt_puts(" failed\n");
    return nfail == 0u ? 0 : 1;
}
