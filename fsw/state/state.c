/*
 * state/state.c - the state's blocks: where they are in the caller's storage,
 * their identity and their integrity check.
 *
 * Identity: each block's first word is LVEC_BLOCK_ID (state/layout.h): the
 * block's letter, the layout version and the precision. A state of another
 * layout, or storage never initialised, is refused with LVEC_E_STATE before
 * anything else is read.
 *
 * Integrity: check = C + the sum, mod 2^32, of the block's 32-bit words
 * other than check itself (the id included), C a non-zero constant (an
 * all-zero block does not check). A single-bit flip anywhere in the block
 * changes one word by +-2^k, so the sum by +-2^k != 0 mod 2^32: every
 * single-bit flip, and every corruption confined to one 32-bit word, is
 * caught (as are most others). A flip in the check word itself makes it
 * disagree with the sum. The words are read as 32-bit loads of the block
 * (the blocks are 8-byte aligned, may_alias: state/layout.h).
 * Cost: one load and one add per word but the first two (the first is the
 * id the caller has just compared, so C + id is a constant): the 112-byte
 * float core takes 26 of each (gcc -O2 for the M4F forms one LDR per word,
 * seldom an LDRD; docs/footprint.md gives the measured count). The
 * checkpoint, which leaves the processor, carries a real CRC-32.
 * Loop bound: the block's size / 16 (8 for the float core).
 */

#if LVEC_DOUBLE
#define LVEC_STATE_PUBLIC_SIZE LVEC_F64_STATE_SIZE
#else
#define LVEC_STATE_PUBLIC_SIZE LVEC_F32_STATE_SIZE
#endif
LVEC_STATIC_ASSERT(state_size, sizeof(lvec_state_impl) == LVEC_STATE_PUBLIC_SIZE);
LVEC_STATIC_ASSERT(state_storage, sizeof(lvec_state_impl) == sizeof(lvec_state));

/* No padding in any block: the size is the sum of the fields' sizes. */
#define LVEC_FIELD_BYTES(type, name, count, ...) + sizeof(type) * (size_t)(count)
LVEC_STATIC_ASSERT(core_no_pad, sizeof(lvec_core) == 0u LVEC_CORE_FIELDS(LVEC_FIELD_BYTES, lvec_real));
#if LVEC_WITH_A1
LVEC_STATIC_ASSERT(a1_no_pad, sizeof(lvec_a1blk) == 0u LVEC_A1_FIELDS(LVEC_FIELD_BYTES, lvec_real));
#endif
#if LVEC_WITH_ATTITUDE
LVEC_STATIC_ASSERT(illum_no_pad, sizeof(lvec_illumblk) == 0u LVEC_ILLUM_FIELDS(LVEC_FIELD_BYTES, lvec_real));
LVEC_STATIC_ASSERT(att_no_pad, sizeof(lvec_attblk) == 0u LVEC_ATT_FIELDS(LVEC_FIELD_BYTES, lvec_real));
LVEC_STATIC_ASSERT(att_words, (sizeof(lvec_illumblk) % 8u) == 0u && (sizeof(lvec_attblk) % 8u) == 0u);
#endif
LVEC_STATIC_ASSERT(prim_no_pad, sizeof(lvec_prim) == 0u LVEC_PRIM_INT_FIELDS(LVEC_FIELD_BYTES)
                                                         LVEC_PRIM_REAL_FIELDS(LVEC_FIELD_BYTES, lvec_real));
LVEC_STATIC_ASSERT(model_no_pad,
                   sizeof(lvec_model) == 8u + sizeof(lvec_prim) + sizeof(lvec_cfg)
                                             LVEC_MODEL_DERIVED_FIELDS(LVEC_FIELD_BYTES, lvec_real));
/* the only padding the state holds: the end of the float lvec_cfg */
LVEC_STATIC_ASSERT(cfg_pad, sizeof(lvec_cfg) - (0u LVEC_CFG_INT_FIELDS(LVEC_FIELD_BYTES)
                                                LVEC_CFG_REAL_FIELDS(LVEC_FIELD_BYTES, lvec_real)) ==
                                (LVEC_DOUBLE ? 0u : 4u));
LVEC_STATIC_ASSERT(blocks_words, (sizeof(lvec_core) % 8u) == 0u && (sizeof(lvec_model) % 8u) == 0u);
#if LVEC_WITH_A1
LVEC_STATIC_ASSERT(a1_words, (sizeof(lvec_a1blk) % 8u) == 0u);
#endif
LVEC_STATIC_ASSERT(orbit_no_pad, sizeof(lvec_orbit) == 0u LVEC_ORBIT_FIELDS(LVEC_FIELD_BYTES, lvec_real));
/* the id and check words open every block */
LVEC_STATIC_ASSERT(core_hdr, offsetof(lvec_core, id) == 0u && offsetof(lvec_core, check) == 4u);
LVEC_STATIC_ASSERT(model_hdr, offsetof(lvec_model, id) == 0u && offsetof(lvec_model, check) == 4u);

/* The blocks behind the caller's storage (docs/misra-deviations.md, 11.3). */
static lvec_state_impl *lvec_impl(lvec_state *st) { return (lvec_state_impl *)(void *)st; }
static const lvec_state_impl *lvec_cimpl(const lvec_state *st)
{
    return (const lvec_state_impl *)(const void *)st;
}

/* Inline and unrolled where the build optimises for speed (the size is then a
 * constant at every call), a plain loop where it optimises for size (-Os). */
/* C + the sum of the block's 32-bit words but the check (the second),
 * mod 2^32, with id, the block's identity, for its first word (the value
 * that word has or is about to have: the callers know it, so C + id is a
 * constant); bytes % 8 == 0 (blocks are whole 64-bit words), so the words
 * after the first two are 4k or 4k + 2. Four
 * words per step; inline at every call, so the size is a constant and the
 * loop unrolls completely. */
static LVEC_HOT uint32_t lvec_block_sum(const void *blk, size_t bytes, uint32_t id)
{
    const uint32_t *w = (const uint32_t *)__builtin_assume_aligned(blk, 8);
    uint32_t s = 0x4C564543u + id; /* C: "LVEC" */
    size_t i = 2u;
    if ((bytes & 8u) == 0u) { /* words 2.. are not a multiple of four: two first */
        s += w[2] + w[3];
        i = 4u;
    }
#ifndef __OPTIMIZE_SIZE__
#pragma GCC unroll 16
#endif
    for (; i < bytes / 4u; i += 4u) { /* bound: bytes / 16 (<= 28, the double a1 block) */
        s += (w[i] + w[i + 1u]) + (w[i + 2u] + w[i + 3u]);
    }
    return s;
}

/* Set a block's id and check (after every write of it). blk points to the
 * block, whose first two words are id and check. Inline where a caller
 * wants the sum unrolled on its constant size (the estimator's update);
 * lvec_block_seal is the one copy for the others. */
static LVEC_HOT void lvec_block_seal_inline(void *blk, size_t bytes, uint32_t id)
{
    uint8_t *b = (uint8_t *)blk;
    uint32_t chk;
    __builtin_memcpy(b, &id, sizeof id);
    chk = lvec_block_sum(blk, bytes, id);
    __builtin_memcpy(&b[4], &chk, sizeof chk);
}
static void lvec_block_seal(void *blk, size_t bytes, uint32_t id) { lvec_block_seal_inline(blk, bytes, id); }

/* LVEC_OK if the block has this id and its check holds. (Inline: the size
 * is a constant at every call, so the sum unrolls completely.) */
static LVEC_HOT lvec_status lvec_block_check(const void *blk, size_t bytes, uint32_t id)
{
    const uint8_t *b = (const uint8_t *)blk;
    uint32_t have, chk;
    __builtin_memcpy(&have, b, sizeof have);
    __builtin_memcpy(&chk, &b[4], sizeof chk);
    if (have != id) {
        return LVEC_E_STATE;
    }
    return (chk == lvec_block_sum(blk, bytes, id)) ? LVEC_OK : LVEC_E_CORRUPT;
}

#define LVEC_CORE_ID LVEC_BLOCK_ID('C')
#define LVEC_A1_ID LVEC_BLOCK_ID('A')
#define LVEC_MODEL_ID LVEC_BLOCK_ID('M')
#define LVEC_ILLUM_ID LVEC_BLOCK_ID('I')
#define LVEC_ATT_ID LVEC_BLOCK_ID('T')

/* The blocks a prediction reads: the core, and the a1 block when in use. */
static LVEC_HOT lvec_status lvec_check_predict(const lvec_state_impl *s)
{
    lvec_status rc = lvec_block_check(&s->core, sizeof s->core, LVEC_CORE_ID);
#if LVEC_WITH_A1
    if (rc == LVEC_OK && (s->core.flags & LVEC_FLAG_A1) != 0u) {
        rc = lvec_block_check(&s->a1, sizeof s->a1, LVEC_A1_ID);
    }
#endif
    return rc;
}

#if LVEC_WITH_ATTITUDE
/* The blocks lvec_*_illum reads: a prediction's and the illumination block. */
static LVEC_HOT lvec_status lvec_check_illum(const lvec_state_impl *s)
{
    lvec_status rc = lvec_check_predict(s);
    if (rc == LVEC_OK) {
        rc = lvec_block_check(&s->illum, sizeof s->illum, LVEC_ILLUM_ID);
    }
    return rc;
}

/* The blocks lvec_*_predict_attitude reads: a prediction's and the attitude block. */
static LVEC_HOT lvec_status lvec_check_att(const lvec_state_impl *s)
{
    lvec_status rc = lvec_check_predict(s);
    if (rc == LVEC_OK) {
        rc = lvec_block_check(&s->att, sizeof s->att, LVEC_ATT_ID);
    }
    return rc;
}
#endif

/* The blocks a prediction reads and the model block: what the derivatives
 * (lvec_*_predict_jac) and the estimator's set-up (lvec_*_est_init) read,
 * not the attitude's blocks. */
static lvec_status lvec_check_model(const lvec_state_impl *s)
{
    const lvec_status rc = lvec_check_predict(s);
    return (rc == LVEC_OK) ? lvec_block_check(&s->model, sizeof s->model, LVEC_MODEL_ID) : rc;
}

/* Every block in use (re-anchoring, checkpoint, telemetry). */
static lvec_status lvec_check_all(const lvec_state_impl *s)
{
    lvec_status rc = lvec_check_model(s);
#if LVEC_WITH_ATTITUDE
    if (rc == LVEC_OK) {
        rc = lvec_block_check(&s->illum, sizeof s->illum, LVEC_ILLUM_ID);
    }
    if (rc == LVEC_OK) {
        rc = lvec_block_check(&s->att, sizeof s->att, LVEC_ATT_ID);
    }
#endif
    return rc;
}
