/*
 * api/cfg.c - configuration defaults and validation, both generated from the
 * configuration table (lvec_fields.h): lvec_*_cfg_defaults sets each field's
 * default; lvec_cfg_check tests every real, in table order, for finiteness
 * and its range, with its status (state/fields.c); then the relations
 * between fields.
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

/* Every field in its range and the relations between fields (the period's
 * agreement with mu, p, e is checked where the mean motion is formed, and
 * the principal moments of a tensor where it is diagonalised, state/
 * build.c). cfg is not NULL. */
static lvec_status lvec_cfg_check(const lvec_cfg *cfg)
{
    const lvec_real *I = cfg->inertia_B;
    const lvec_status rc = lvec_fields_check(cfg, lvec_cfg_fields, LVEC_NFIELDS(lvec_cfg_fields));
    if (rc != LVEC_OK) {
        return rc;
    }
    /* the diagonal of any physical inertia tensor obeys it, in any axes */
    if (I[0] > I[1] + I[2] || I[1] > I[0] + I[2] || I[2] > I[0] + I[1]) {
        return LVEC_E_TRIANGLE;
    }
    {
        const lvec_real n2 = lvec_dot3(cfg->k_B, cfg->k_B);
        if (n2 != LVEC_R(0.0) && !(lvec_abs(lvec_sqrt(n2) - LVEC_R(1.0)) <= LVEC_DOM(LVEC_AXIS_UNIT_TOL))) {
            return LVEC_E_AXIS;
        }
    }
#if !LVEC_WITH_A1
    if (cfg->a1 != LVEC_R(0.0)) {
        return LVEC_E_UNSUPPORTED;
    }
#endif
    return LVEC_OK;
}
