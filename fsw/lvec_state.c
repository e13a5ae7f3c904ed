/*
 * lvec_state.c - is a state usable? Identity and integrity of lvec_state.
 *
 * Identity: magic 'LVEC', the layout version and the precision of the build
 * (a state of the float build handed to the double build, or of an older
 * layout, is refused with LVEC_E_STATE before anything else is read, so a
 * shorter foreign state is never read past its header).
 *
 * Integrity: check = 2 S - A over the N = sizeof(lvec_state)/4 - 1 words
 * w_j of the state other than check itself (little-endian assembly of the
 * bytes), with A = A0 + sum w_j and S = S0 + sum of the running A, i.e.
 * check = const + sum (2 (N - j) - 1) w_j  (mod 2^32).
 * Every weight is odd, so changing any one word by any d != 0 (mod 2^32)
 * changes check: every single-bit flip, and every corruption confined to one
 * 32-bit word, is detected; the weights depend on the position, so most
 * swaps of unequal words are too. It is a Fletcher-style sum with plain
 * 32-bit wrap-around: two adds per word, no table, no multiply.
 * Why not CRC-32 here: lvec_predict verifies the state on every call, and a
 * CRC-32 of the 200-byte float state costs ~10x the whole prediction on
 * Cortex-M4F (measured: docs/robustness.md); the checkpoint, which leaves the
 * processor, carries a real CRC-32 (lvec_ckpt.c).
 * Loop bound: LVEC_STATE_WORDS (50 in the float build, 86 in double), fixed.
 *
 * The layout must be padding-free for the check (and byte comparison) to
 * be meaningful: the compile-time assertions below fail the build if a field
 * is added or moved so that a gap or tail padding appears.
 */
#include "lvec_internal.h"

/* Compile-time assertion (C99): a negative array size fails the build. */
#define LVEC_STATIC_ASSERT(name, cond) typedef char lvec_assert_##name[(cond) ? 1 : -1]

/* The state is a sequence of runs of equal scalars with no gaps:
 * header (7 x 32-bit), t_peri .. rate_lo (3 x 64-bit), e .. sun_unit_tol
 * (26 reals), t0 (64-bit), nu0 .. cC (10 reals). lvec_ckpt.c relies on it. */
#define OFF(f) offsetof(lvec_state, f)
#define RS sizeof(lvec_real)
LVEC_STATIC_ASSERT(hdr, OFF(version) == 4u && OFF(precision) == 6u && OFF(check) == 8u &&
                            OFF(regime) == 12u && OFF(flags) == 16u && OFF(rev0) == 20u);
LVEC_STATIC_ASSERT(i64, OFF(t_peri) == 24u && OFF(rate_hi) == 32u && OFF(rate_lo) == 40u);
LVEC_STATIC_ASSERT(run1, OFF(e) == 48u && OFF(sun_unit_tol) == 48u + 25u * RS);
LVEC_STATIC_ASSERT(t0, OFF(t0) == 48u + 26u * RS);
LVEC_STATIC_ASSERT(run2, OFF(nu0) == 56u + 26u * RS && OFF(cC) == 56u + 33u * RS);
LVEC_STATIC_ASSERT(size, sizeof(lvec_state) == 56u + 36u * RS);
LVEC_STATIC_ASSERT(words, (sizeof(lvec_state) % 4u) == 0u);

#define LVEC_STATE_WORDS (sizeof(lvec_state) / 4u)
#define CHECK_WORD 2u /* offsetof(check) / 4 */

static uint32_t word_le(const uint8_t *b)
{
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) |
           ((uint32_t)b[3] << 24);
}

uint32_t lvec_state_sum(const lvec_state *st)
{
    const uint8_t *b = (const uint8_t *)st;
    uint32_t a = 0x4C564543u; /* A0, S0: any constants; non-zero so an all-zero */
    uint32_t s = 0x53544154u; /* state does not have check 0 */
    uint32_t i;
    a += word_le(&b[0]);
    s += a;
    a += word_le(&b[4]);
    s += a;
    for (i = CHECK_WORD + 1u; i < LVEC_STATE_WORDS; i++) { /* bound: LVEC_STATE_WORDS - 3 */
        a += word_le(&b[4u * i]);
        s += a;
    }
    return (2u * s) - a;
}

void lvec_state_seal(lvec_state *st)
{
    st->magic = LVEC_STATE_MAGIC;
    st->version = (uint16_t)LVEC_STATE_VERSION;
    st->precision = (uint16_t)LVEC_PRECISION_ID;
    st->check = lvec_state_sum(st);
}

lvec_status lvec_state_check(const lvec_state *st)
{
    if (st == NULL) {
        return LVEC_E_NULL;
    }
    if (st->magic != LVEC_STATE_MAGIC || st->version != (uint16_t)LVEC_STATE_VERSION ||
        st->precision != (uint16_t)LVEC_PRECISION_ID) {
        return LVEC_E_STATE;
    }
    if (st->check != lvec_state_sum(st)) {
        return LVEC_E_CORRUPT;
    }
    return LVEC_OK;
}
