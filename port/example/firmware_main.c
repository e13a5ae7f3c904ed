/*
 * firmware_main.c - example flight-software main for the QEMU ports:
 * the module initialised once, then driven by lvec_app_step() from a
 * periodic loop paced by the HAL's clock, with the sun sensor played back
 * through the HAL. The application step is the float module (hal/lvec_app.h),
 * so this is a float image: make target-example builds it against the float
 * library and runs it on both targets. What a real OBC would do differently
 * is marked "flight:".
 */
#include "lvec_app.h"
#include "lvec_port.h"
#include "tgt.h"

#define PERIOD_MS 5     /* control cycle [ms] */
#define N_CYCLES 20     /* cycles to run before exiting (flight: for ever) */
#define EPOCH_MS ((lvec_time_t)5 * 31557600000LL) /* mission time at start: 5 years */

/* The demo body and orbit of sim_host/scenarios/demo.scn. flight: from the
 * parameter table uplinked by ground. */
static void demo_cfg(lvec_f32_cfg *cfg)
{
    (void)lvec_f32_cfg_defaults(cfg);
    cfg->inertia_B[0] = 2000.0f;
    cfg->inertia_B[1] = 1500.0f;
    cfg->inertia_B[2] = 1000.0f;
    cfg->a0 = 2.3e-5f;
    cfg->r0 = 1.495978707e11f;
    cfg->mu = 1.32712440018e20f;
    cfg->p = 1.4915e11f;
    cfg->e = 0.0167f;
    cfg->t_peri = 0;
}

/* sin and cos of x in [-pi, pi] for the simulated sensor (harness code, not
 * the module's): their series in double, 12 terms (error below 1e-10). */
static void sim_sincos(float x, float *s, float *c)
{
    const double xd = (double)x, x2 = xd * xd;
    double ts = xd, tc = 1.0, ss = 0.0, sc = 0.0;
    int k;
    for (k = 1; k <= 24; k += 2) { /* bound: 12 terms */
        ss += ts;
        sc += tc;
        ts *= -x2 / (double)((k + 1) * (k + 2));
        tc *= -x2 / (double)(k * (k + 1));
    }
    *s = (float)ss;
    *c = (float)sc;
}

static lvec_app app;                               /* the caller owns the state */
static lvec_port_sun_sample sun_table[N_CYCLES / 4]; /* flight: the sun-sensor driver's FIFO */

int main(void)
{
    static const float omega_B[3] = {0.05f, 0.04f, 0.95f};
    static const float q_BO[4] = {0.9f, 0.3f, 0.2f, 0.1f};
    lvec_f32_cfg cfg;
    float q[4];
    lvec_time_t t_next;
    lvec_status rc;
    int i, k, fails = 0;
    float qn = 0.0f;

    for (i = 0; i < 4; i++) {
        qn += q_BO[i] * q_BO[i];
    }
    qn = __builtin_sqrtf(qn); /* the FPU's square root (-fno-math-errno) */
    for (i = 0; i < 4; i++) {
        q[i] = q_BO[i] / qn;
    }
    demo_cfg(&cfg);
    lvec_port_set_time(EPOCH_MS);
    rc = lvec_f32_init_omega(&app.st, &cfg, omega_B, q, EPOCH_MS);
    if (rc != LVEC_OK) {
        tgt_puts("example: init failed ");
        tgt_puts(lvec_status_name(rc));
        tgt_puts("\n");
        return 1;
    }
    /* A perfect sun sensor sampled every 4 cycles (flight: real measurements).
     * Its direction is the Kepler one, so the consistency check must pass. */
    for (k = 0; k < N_CYCLES / 4; k++) {
        lvec_f32_out o;
        float s, c;
        lvec_time_t ts = EPOCH_MS + (lvec_time_t)(4 * k + 1) * PERIOD_MS;
        if (lvec_f32_predict(&app.st, ts, &o) != LVEC_OK) {
            return 2;
        }
        sim_sincos(o.nu_frac, &s, &c); /* e_r = (sin nu, 0, cos nu); the sensor sees -e_r */
        sun_table[k].t_ms = ts;
        sun_table[k].s_O[0] = -s;
        sun_table[k].s_O[1] = 0.0f;
        sun_table[k].s_O[2] = -c;
    }
    lvec_port_set_sun_table(sun_table, N_CYCLES / 4);

    /* the periodic loop */
    (void)lvec_hal_time(&t_next);
    for (k = 0; k < N_CYCLES; k++) { /* bound: N_CYCLES (flight: for (;;)) */
        lvec_time_t now;
        t_next += PERIOD_MS;
        do { /* flight: sleep until the next tick interrupt */
            (void)lvec_hal_time(&now);
        } while (now < t_next);
        rc = lvec_app_step(&app);
        if (rc != LVEC_OK) {
            fails++;
            continue;
        }
        if (k % 5 == 0) {
            lvec_f32_out o;
            lvec_f32_angles ang; /* angles on request, for the log */
            if (lvec_f32_predict_angles(&app.st, app.t_last, &o, &ang) != LVEC_OK) {
                fails++;
                continue;
            }
            tgt_puts("example: t=");
            tgt_put_i64(app.t_last);
            tgt_puts(" ms  l_O=(");
            tgt_put_fix(app.out.l_O[0], 6);
            tgt_puts(", ");
            tgt_put_fix(app.out.l_O[1], 6);
            tgt_puts(", ");
            tgt_put_fix(app.out.l_O[2], 6);
            tgt_puts(")  eps_L=");
            tgt_put_fix(ang.eps_L, 6);
            tgt_puts(app.from_sun ? "  [sun]\n" : "  [kepler]\n");
        }
    }
    tgt_put_kv("example: steps", app.steps);
    tgt_put_kv("example: sun_used", app.sun_used);
    tgt_put_kv("example: sun_rejected", app.sun_rejected);
    if (fails != 0 || app.steps != N_CYCLES || app.sun_rejected != 0u) {
        tgt_puts("example: FAIL\n");
        return 3;
    }
    tgt_puts("example: PASS\n");
    return 0;
}
