/*
 * lvec_state.c - is a state usable? Identity and integrity of lvec_state.
 *
 * Identity: magic 'LVEC', the layout version and the precision of the build
 * (a state of the float build handed to the double build, or of an older
 * layout, is refused with LVEC_E_STATE before anything else is read, so a
 * shorter foreign state is never read past its header).
 *
 * Integrity: check = 2 S - A over the words w_j of the state other than
 * check itself (32-bit, little-endian assembly of the bytes): A = A0 +
 * sum w_j, and S = S0 + the running A sampled after every group of (up to)
 * four words, so check = const + sum (2 k_j - 1) w_j (mod 2^32) where k_j
 * counts the groups from w_j's to the last. Every weight is odd, so changing
 * any one word by any d != 0 (mod 2^32) changes check: every single-bit
 * flip, and every corruption confined to one 32-bit word, is detected; the
 * weights fall with the group, so swaps of unequal words across groups are
 * too. A Fletcher-style sum with plain 32-bit wrap-around: 1.25 adds per
 * word, no table, no multiply.
 * Why not CRC-32 here: lvec_predict verifies the state on every call, and a
 * CRC-32 of the 200-byte float state costs ~10x the whole prediction on
 * Cortex-M4F (measured: docs/robustness.md); the checkpoint, which leaves the
 * processor, carries a real CRC-32 (lvec_ckpt.c).
 * Loop bounds: (LVEC_STATE_WORDS - 3) / 4 groups (24 float, 51 double) and
 * a tail of at most 3 words; LVEC_STATE_WORDS = 100 (float), 206 (double).
 *
 * The layout must be padding-free for the check (and byte comparison) to
 * be meaningful: the compile-time assertions below fail the build if a field
 * is added or moved so that a gap or tail padding appears.
 */
#include "lvec_internal.h"

/* Compile-time assertion (C99): a negative array size fails the build. */
#define LVEC_STATIC_ASSERT(name, cond) typedef char lvec_assert_##name[(cond) ? 1 : -1]

/* The state is a sequence of runs of equal scalars with no gaps:
 * header (6 x 32-bit), t_peri .. rate_lo (3 x 64-bit), e .. spare
 * (28 reals), t0 (64-bit), nu0 .. cC (10 reals), then sol_a1: magic, flags
 * (2 x 32-bit), k0 .. turn_per_nu (18 reals), frac_orbit (64-bit), jp
 * (3 LVEC_JACOBI_ITER + 2 reals). lvec_ckpt.c relies on it. */
#define OFF(f) offsetof(lvec_state, f)
#define RS sizeof(lvec_real)
LVEC_STATIC_ASSERT(hdr, OFF(version) == 4u && OFF(precision) == 6u && OFF(check) == 8u &&
                            OFF(regime) == 12u && OFF(flags) == 16u && OFF(rev0) == 20u);
LVEC_STATIC_ASSERT(i64, OFF(t_peri) == 24u && OFF(rate_hi) == 32u && OFF(rate_lo) == 40u);
LVEC_STATIC_ASSERT(run1, OFF(e) == 48u && OFF(spare) == 48u + 27u * RS);
LVEC_STATIC_ASSERT(t0, OFF(t0) == 48u + 28u * RS);
LVEC_STATIC_ASSERT(run2, OFF(nu0) == 56u + 28u * RS && OFF(cC) == 56u + 35u * RS);
#define A1 (56u + 38u * RS) /* offset of sol_a1 */
#define NJP (3u * (uint32_t)LVEC_JACOBI_ITER + 2u)
LVEC_STATIC_ASSERT(a1, OFF(sol_a1) == A1 && OFF(sol_a1.k0) == A1 + 8u &&
                           OFF(sol_a1.turn_per_nu) == A1 + 8u + 17u * RS &&
                           OFF(sol_a1.frac_orbit) == A1 + 8u + 18u * RS &&
                           OFF(sol_a1.jp) == A1 + 16u + 18u * RS &&
                           sizeof(lvec_jacobi_prep) == NJP * RS);
LVEC_STATIC_ASSERT(size, sizeof(lvec_state) == A1 + 16u + (18u + NJP) * RS);
LVEC_STATIC_ASSERT(words, (sizeof(lvec_state) % 4u) == 0u);

#define LVEC_STATE_WORDS (sizeof(lvec_state) / 4u)
#define CHECK_WORD ((size_t)2u) /* offsetof(check) / 4 */

static uint32_t word_le(const uint8_t *b)
{
    return (uint32_t)b[0] | ((uint32_t)b[1] << 8) | ((uint32_t)b[2] << 16) |
           ((uint32_t)b[3] << 24);
}

uint32_t lvec_state_sum(const lvec_state *st)
{
    /* the state is 8-byte aligned (int64 members): saying so lets GCC read
     * each little-endian group of four bytes with one word load on targets
     * without misaligned loads (RV32) */
    const uint8_t *b = (const uint8_t *)__builtin_assume_aligned(st, 4);
    /* A0, S0: any constants; non-zero so an all-zero state does not have check 0 */
    uint32_t a = 0x4C564543u + word_le(&b[0]) + word_le(&b[4]);
    uint32_t s = 0x53544154u + a;
    size_t i = CHECK_WORD + 1u;
    /* four words per step, then the rest; fully unrolled where the compiler
     * knows the pragma (the count is a constant): ~1/3 fewer instructions */
#pragma GCC unroll 32
    for (; (i + 4u) <= LVEC_STATE_WORDS; i += 4u) { /* bound: (LVEC_STATE_WORDS - 3) / 4 */
        a += word_le(&b[4u * i]);
        a += word_le(&b[4u * (i + 1u)]);
        a += word_le(&b[4u * (i + 2u)]);
        a += word_le(&b[4u * (i + 3u)]);
        s += a;
    }
    for (; i < LVEC_STATE_WORDS; i++) { /* bound: 3 */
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
