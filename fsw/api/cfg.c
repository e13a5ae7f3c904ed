/*
 * api/cfg.c - configuration defaults and validation, both generated from the
 * configuration table (lvec_fields.h): lvec_*_cfg_defaults sets each field's
 * default; lvec_cfg_check tests every real, in table order, for finiteness
 * and its range, with its status (code generated from the table rows); then
 * the relations between fields.
 * Restore runs the same check on a checkpoint's configuration (ckpt/ckpt.c),
 * so an init that succeeds writes a checkpoint that restores.
 */

#define LVEC_CFG_SET_DEFAULT(type, name, count, lo, hi, st, def, unit, doc)                       \
    for (i = 0; i < (count); i++) { /* bound: count <= 3 */                                       \
        LVEC_FIRST(cfg->name, count)[i] = (type)(def);                                             \
    }
lvec_status LVEC_API(cfg_defaults)(lvec_cfg *cfg)
{
    int i;
    if (cfg == NULL) {
        return LVEC_E_NULL;
    }
    LVEC_CFG_INT_FIELDS(LVEC_CFG_SET_DEFAULT)
    LVEC_CFG_REAL_FIELDS(LVEC_CFG_SET_DEFAULT, lvec_real)
    return LVEC_OK;
}

#ifndef __OPTIMIZE_SIZE__
/* The elements of one real field: the first that is not finite gives
 * LVEC_E_NONFINITE (from its bits, before any comparison), the first out of
 * [lo, hi] the field's status. Where the build optimises for speed it is
 * inline, and each row of the table below becomes straight code with its
 * range as constants (the table walk of state/fields.c costs about twice as
 * many instructions at init); at -Os the walk is used, which is smaller.
 * Both come from the same table rows, in the same order, with the same
 * statuses. */
static LVEC_HOT lvec_status lvec_reals_check(const lvec_real *v, int n, lvec_real lo, lvec_real hi,
                                             lvec_status st)
{
    int i;
    for (i = 0; i < n; i++) { /* bound: n <= 3 (a field's elements) */
        if (!lvec_finite(v[i])) {
            return LVEC_E_NONFINITE;
        }
        if (!(v[i] >= lo) || !(v[i] <= hi)) {
            return st;
        }
    }
    return LVEC_OK;
}

/* One row of the configuration's real fields (lvec_fields.h), in table order:
 * the same fields, ranges and statuses as the descriptors of state/fields.c,
 * from the same table. */
#define LVEC_CFG_CHECK_ROW(type, name, count, lo, hi, st, ...)                                    \
    if (rc == LVEC_OK) {                                                                           \
        rc = lvec_reals_check(LVEC_FIRST(cfg->name, count), (count), LVEC_DOM(lo), LVEC_DOM(hi),  \
                              (st));                                                               \
    }

#endif

/* Every field in its range and the relations between fields (the period's
 * agreement with mu, p, e is checked where the mean motion is formed, and
 * the principal moments of a tensor where it is diagonalised, state/
 * build.c). cfg is not NULL. */
static lvec_status lvec_cfg_check(const lvec_cfg *cfg)
{
    const lvec_real *I = cfg->inertia_B;
#ifdef __OPTIMIZE_SIZE__
    /* -Os: the descriptor walk of state/fields.c (one loop, the ranges in
     * the table: about 400 B smaller than the rows as code) */
    const lvec_status rc = lvec_fields_check(cfg, lvec_cfg_fields, LVEC_NFIELDS(lvec_cfg_fields));
#else
    lvec_status rc = LVEC_OK;
    LVEC_CFG_REAL_FIELDS(LVEC_CFG_CHECK_ROW, lvec_real)
#endif
    if (rc != LVEC_OK) {
        return rc;
    }
    /* the diagonal of any physical inertia tensor obeys it, in any axes */
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1]) {
        return LVEC_E_TRIANGLE;
    }
    {
        const lvec_real n2 = lvec_dot3(cfg->k_B, cfg->k_B);
        if (!lvec_axis_default(cfg) && !(lvec_abs(lvec_sqrt(n2) - LVEC_R(1.0)) <= LVEC_DOM(LVEC_AXIS_UNIT_TOL))) {
            return LVEC_E_AXIS;
        }
    }
#if !LVEC_WITH_A1
    if (cfg->a1 != LVEC_R(0.0)) {
        return LVEC_E_UNSUPPORTED;
    }
#endif
#if !LVEC_WITH_TENSOR
    if (!lvec_body_form(cfg)) {
        return LVEC_E_UNSUPPORTED; /* a tensor or an oblique axis: LVEC_WITH_TENSOR 1 */
    }
#endif
    return LVEC_OK;
}
