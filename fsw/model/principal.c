/*
 * model/principal.c - the principal frame of a configuration: the principal
 * moments I_P, the principal axes V (columns, in the body frame) and the unit
 * torque axis on them, k_P = V^T k_B.
 *
 * The configuration gives the inertia tensor J in the body frame (diagonal
 * inertia_B, off-diagonal inertia_off_B, L_B = J omega_B) and the torque axis
 * k_B (zero: body z). With inertia_off_B zero the body axes are principal:
 * I_P = inertia_B, V = identity and k_P = k_B / |k_B| with no arithmetic on
 * the moments, so the paper's form (three moments, k = body z) is the same
 * computation as before the tensor was accepted, bit for bit. Otherwise J is
 * diagonalised by cyclic Jacobi sweeps (math/eigsym3.c); eigenvalues that
 * agree to LVEC_EIG_TIE (relative to the largest, a rounding allowance of the
 * sweeps) are set equal, so that an axisymmetric tensor given in rotated axes
 * is axisymmetric here as well; then each principal moment must lie in the
 * moment domain (LVEC_E_INERTIA: also a tensor that is not positive
 * definite) and the three must satisfy the triangle inequality
 * (LVEC_E_TRIANGLE).
 *
 * The averages depend on k_P only through the circulation axis's component
 * and the sums of squares in the planes of equal moments (docs/theory.md),
 * so the arbitrary choice of V inside a plane of equal moments does not
 * change F or G.
 */

/* Eigenvalues within this (relative to the largest) are one moment. */
#define LVEC_EIG_TIE (LVEC_R(32.0) * LVEC_EPS)

typedef struct {
    lvec_real I[3];    /* [kg m^2] principal moments, in V's column order */
    lvec_real k[3];    /* [-] unit torque axis on the principal axes */
    lvec_real V[3][3]; /* [-] V[r][i]: body component r of principal axis i */
} lvec_principal;

/* True if the configuration leaves the torque axis to its default, body z:
 * every component exactly zero (+-0). A non-zero k_B, however small, is a
 * vector to check (lvec_cfg_check: unit within LVEC_AXIS_UNIT_TOL). */
static bool lvec_axis_default(const lvec_cfg *cfg)
{
    return cfg->k_B[0] == LVEC_R(0.0) && cfg->k_B[1] == LVEC_R(0.0) && cfg->k_B[2] == LVEC_R(0.0);
}

/* k_B / |k_B|, or body z for k_B = 0 (cfg checked: zero or unit within
 * LVEC_AXIS_UNIT_TOL). */
static void lvec_torque_axis_B(const lvec_cfg *cfg, lvec_real k[3])
{
    const lvec_real n2 = lvec_dot3(cfg->k_B, cfg->k_B);
    if (lvec_axis_default(cfg)) {
        k[0] = LVEC_R(0.0);
        k[1] = LVEC_R(0.0);
        k[2] = LVEC_R(1.0);
    } else {
        const lvec_real n = lvec_sqrt(n2);
        k[0] = cfg->k_B[0] / n;
        k[1] = cfg->k_B[1] / n;
        k[2] = cfg->k_B[2] / n;
    }
}

/* True if the body axes are principal (no off-diagonal entry). */
static bool lvec_body_principal(const lvec_cfg *cfg)
{
    return cfg->inertia_off_B[0] == LVEC_R(0.0) && cfg->inertia_off_B[1] == LVEC_R(0.0) &&
           cfg->inertia_off_B[2] == LVEC_R(0.0);
}

/* True if the unit k lies on a body axis (two components zero). */
static bool lvec_on_body_axis(const lvec_real k[3])
{
    const bool z0 = (k[0] == LVEC_R(0.0)), z1 = (k[1] == LVEC_R(0.0)), z2 = (k[2] == LVEC_R(0.0));
    return (z0 && z1) || (z0 && z2) || (z1 && z2);
}

#if !LVEC_WITH_TENSOR
/* True if the configuration is of the form every build takes (principal
 * body axes, k along a body axis): LVEC_WITH_TENSOR 0 takes no other. */
static bool lvec_body_form(const lvec_cfg *cfg)
{
    lvec_real kb[3];
    lvec_torque_axis_B(cfg, kb);
    return lvec_body_principal(cfg) && lvec_on_body_axis(kb);
}
#endif

#if LVEC_WITH_TENSOR
/* Equal eigenvalues to rounding: each close pair set to its mean. */
static void lvec_eig_ties(lvec_real w[3])
{
    static const int pa[3] = {0, 0, 1}, pb[3] = {1, 2, 2};
    const lvec_real wmax = (w[0] > w[1]) ? ((w[0] > w[2]) ? w[0] : w[2]) : ((w[1] > w[2]) ? w[1] : w[2]);
    int k;
    for (k = 0; k < 3; k++) { /* bound: 3 pairs */
        const int a = pa[k], b = pb[k];
        if (lvec_abs(w[a] - w[b]) <= LVEC_EIG_TIE * wmax) {
            const lvec_real m = LVEC_R(0.5) * (w[a] + w[b]);
            w[a] = m;
            w[b] = m;
        }
    }
}

#endif

/* The principal frame of a checked configuration into I, k and, unless V is
 * NULL (a build needs the moments and the axis only), V: LVEC_OK,
 * LVEC_E_INERTIA or LVEC_E_TRIANGLE (nothing written unless LVEC_OK). */
static LVEC_COLD lvec_status lvec_principal_of(const lvec_cfg *cfg, lvec_real I[3], lvec_real k[3],
                                               lvec_real (*V)[3])
{
    lvec_real kb[3];
    int i, j;
#if LVEC_WITH_TENSOR
    lvec_real a[3][3], w[3], v[3][3];
#endif
    lvec_torque_axis_B(cfg, kb);
#if LVEC_WITH_TENSOR
    if (lvec_body_principal(cfg))
#endif
    {
        for (i = 0; i < 3; i++) { /* bound: 3 */
            I[i] = cfg->inertia_B[i];
            k[i] = kb[i];
            if (V != NULL) {
                for (j = 0; j < 3; j++) { /* bound: 3 */
                    V[i][j] = (i == j) ? LVEC_R(1.0) : LVEC_R(0.0);
                }
            }
        }
        return LVEC_OK;
    }
#if LVEC_WITH_TENSOR
    for (i = 0; i < 3; i++) { /* bound: 3 */
        a[i][i] = cfg->inertia_B[i];
    }
    a[0][1] = cfg->inertia_off_B[0];
    a[0][2] = cfg->inertia_off_B[1];
    a[1][2] = cfg->inertia_off_B[2];
    a[1][0] = a[0][1];
    a[2][0] = a[0][2];
    a[2][1] = a[1][2];
    lvec_eigsym3(a, w, v);
    lvec_eig_ties(w);
    for (i = 0; i < 3; i++) { /* bound: 3 */
        if (!(w[i] >= LVEC_DOM(LVEC_INERTIA_MIN)) || !(w[i] <= LVEC_DOM(LVEC_INERTIA_MAX))) {
            return LVEC_E_INERTIA;
        }
    }
    if (w[0] > w[1] + w[2] || w[1] > w[0] + w[2] || w[2] > w[0] + w[1]) {
        return LVEC_E_TRIANGLE;
    }
    for (i = 0; i < 3; i++) { /* bound: 3 */
        I[i] = w[i];
        k[i] = v[0][i] * kb[0] + v[1][i] * kb[1] + v[2][i] * kb[2];
        if (V != NULL) {
            for (j = 0; j < 3; j++) { /* bound: 3 */
                V[i][j] = v[i][j];
            }
        }
    }
    return LVEC_OK;
#endif
}
