/*
 * firmware_main.c - example flight-software main for the QEMU ports:
 * the module initialised once, then driven by lvec_app_step() from a
 * periodic loop paced by the HAL's clock, with the sun sensor played back
 * through the HAL. Build and run: make target-example (both targets, both
 * precisions). What a real OBC would do differently is marked "flight:".
 */
#include "lvec_app.h"
#include "lvec_math.h" /* the module's own sqrt and sincos, for the simulated sensor */
#include "lvec_port.h"
#include "tgt.h"

#define PERIOD_MS 5     /* control cycle [ms] */
#define N_CYCLES 20     /* cycles to run before exiting (flight: for ever) */
#define EPOCH_MS ((lvec_time_t)5 * 31557600000LL) /* mission time at start: 5 years */

/* The demo body and orbit of sim_host/scenarios/demo.scn. flight: from the
 * parameter table uplinked by ground. */
static void demo_cfg(lvec_cfg *cfg)
{
    (void)lvec_cfg_defaults(cfg);
    cfg->inertia_B[0] = LVEC_R(2000.0);
    cfg->inertia_B[1] = LVEC_R(1500.0);
    cfg->inertia_B[2] = LVEC_R(1000.0);
    cfg->a0 = LVEC_R(2.3e-5);
    cfg->r0 = LVEC_R(1.495978707e11);
    cfg->mu = LVEC_R(1.32712440018e20);
    cfg->p = LVEC_R(1.4915e11);
    cfg->e = LVEC_R(0.0167);
    cfg->t_peri = 0;
}

static lvec_app app;                               /* the caller owns the state */
static lvec_port_sun_sample sun_table[N_CYCLES / 4]; /* flight: the sun-sensor driver's FIFO */

int main(void)
{
    static const lvec_real omega_B[3] = {LVEC_R(0.05), LVEC_R(0.04), LVEC_R(0.95)};
    static const lvec_real q_BO[4] = {LVEC_R(0.9), LVEC_R(0.3), LVEC_R(0.2), LVEC_R(0.1)};
    lvec_cfg cfg;
    lvec_real q[4];
    lvec_time_t t_next;
    lvec_status rc;
    int i, k, fails = 0;
    lvec_real qn = LVEC_R(0.0);

    for (i = 0; i < 4; i++) {
        qn += q_BO[i] * q_BO[i];
    }
    qn = lvec_sqrt(qn);
    for (i = 0; i < 4; i++) {
        q[i] = q_BO[i] / qn;
    }
    demo_cfg(&cfg);
    lvec_port_set_time(EPOCH_MS);
    rc = lvec_init_omega(&app.st, &cfg, omega_B, q, EPOCH_MS);
    if (rc != LVEC_OK) {
        tgt_puts("example: init failed ");
        tgt_puts(lvec_status_name(rc));
        tgt_puts("\n");
        return 1;
    }
    /* A perfect sun sensor sampled every 4 cycles (flight: real measurements).
     * Its direction is the Kepler one, so the consistency check must pass. */
    for (k = 0; k < N_CYCLES / 4; k++) {
        lvec_out o;
        lvec_real s, c;
        lvec_time_t ts = EPOCH_MS + (lvec_time_t)(4 * k + 1) * PERIOD_MS;
        if (lvec_predict(&app.st, ts, &o) != LVEC_OK) {
            return 2;
        }
        lvec_sincos(o.nu_frac, &s, &c); /* e_r = (sin nu, 0, cos nu); the sensor sees -e_r */
        sun_table[k].t_ms = ts;
        sun_table[k].s_O[0] = -s;
        sun_table[k].s_O[1] = LVEC_R(0.0);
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
            tgt_puts("example: t=");
            tgt_put_i64(app.t_last);
            tgt_puts(" ms  l_O=(");
            tgt_put_fix((float)app.out.l_O[0], 6);
            tgt_puts(", ");
            tgt_put_fix((float)app.out.l_O[1], 6);
            tgt_puts(", ");
            tgt_put_fix((float)app.out.l_O[2], 6);
            tgt_puts(")  eps_L=");
            tgt_put_fix((float)app.out.eps_L, 6);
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
