/*
 * tgt_sqrt.c - double-precision square root for targets without a double
 * FPU (Cortex-M4F, RV32IMF), in integer arithmetic.
 *
 * Why it is here: the flight module takes square roots with
 * __builtin_sqrt (lvec_sqrt, fsw/lvec_internal.h). With a single-precision
 * FPU, gcc lowers the double build's __builtin_sqrt to a call of `sqrt`.
 * libgcc has the soft-float arithmetic but no sqrt, and the ports link no
 * libm, so the port supplies it (like memcpy/memset in tgt_libc.c). The
 * float build never calls it (vsqrt.f32 / fsqrt.s).
 *
 * Method: x = m 2^e with an integer m in [2^52, 2^54) and e even (one
 * shift left when the exponent is odd; subnormals are normalised first,
 * at most 52 shifts). Then sqrt(x) = sqrt(m 2^54) 2^((e - 54)/2), and
 * Q = floor(sqrt(m 2^54)) in [2^53, 2^54) is formed by the restoring
 * digit-by-digit method, one result bit per step, 54 steps: shift two bits
 * of the radicand into the remainder (the top 27 pairs come from m, the
 * rest are zero), subtract 4 root + 1 if it fits. The remainder stays
 * below 2 Q + 1 < 2^55, so everything fits in uint64_t. Q has one bit
 * more than the result: rounding to nearest is (Q + 1) >> 1, because a tie
 * is impossible (it would need m 2^54 = Q^2 with Q odd, but m 2^54 is
 * even). A carry out of the 53 bits moves into the exponent field.
 *
 * Special values as IEEE 754: sqrt(+-0) = +-0, sqrt(+Inf) = +Inf,
 * sqrt(NaN) = NaN, sqrt(x < 0) = NaN. The floating-point exception flags
 * are not raised (the ports do not use them).
 *
 * Error: correctly rounded (0 ulp). Measured by `make target-test`
 * (test/target/target_test.c): bit-for-bit equal to the host's sqrtsd on
 * every vector of test/target/gen_vectors.c (random exponents over the
 * whole range, subnormals, powers of 4 and 2, near-square values and the
 * special values), on m4f and rv32.
 * Cost: about 54 loop passes of 64-bit shifts and compares; instruction
 * counts are in docs/footprint.md.
 */
#include <stdint.h>

double sqrt(double x);

typedef union {
    double d;
    uint64_t u;
} sqrt_bits;

double sqrt(double x)
{
    sqrt_bits v;
    uint64_t m, rem = 0u, root = 0u;
    int32_t ex, e;
    int i;

    v.d = x;
    ex = (int32_t)((v.u >> 52) & 0x7FFu);
    m = v.u & 0x000FFFFFFFFFFFFFu;
    if (ex == 0x7FF) {
        if (m != 0u || (v.u >> 63) == 0u) {
            return x + x; /* NaN (quietened), +Inf */
        }
        return (x - x) / (x - x); /* -Inf: NaN */
    }
    if ((v.u << 1) == 0u) {
        return x; /* +-0 */
    }
    if ((v.u >> 63) != 0u) {
        return (x - x) / (x - x); /* x < 0: NaN */
    }
    if (ex == 0) { /* subnormal: normalise, at most 52 shifts */
        ex = 1;
        while ((m & 0x0010000000000000u) == 0u) {
            m <<= 1;
            ex--;
        }
    } else {
        m |= 0x0010000000000000u;
    }
    e = ex - 1075; /* x = m 2^e */
    if ((e & 1) != 0) {
        m <<= 1;
        e -= 1;
    }
    /* Q = floor(sqrt(m 2^54)): 54 radicand bit pairs, the top 27 from m. */
    for (i = 0; i < 54; i++) { /* bound: 54 result bits */
        uint64_t pair = (i < 27) ? (m >> (52 - 2 * i)) & 3u : 0u;
        uint64_t trial;
        rem = (rem << 2) | pair;
        trial = (root << 2) | 1u;
        if (rem >= trial) {
            rem -= trial;
            root = (root << 1) | 1u;
        } else {
            root <<= 1;
        }
    }
    /* result = r 2^re, r = round(Q / 2) in [2^52, 2^53]; biased exponent re + 52 + 1023 */
    {
        uint64_t r = (root + 1u) >> 1;
        int32_t re = (e - 54) / 2 + 1;
        v.u = ((uint64_t)(uint32_t)(re + 52 + 1023 - 1) << 52) + r;
    }
    return v.d;
}
