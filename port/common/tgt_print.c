/*
 * tgt_print.c - console output without stdio: strings, integers, fixed
 * point. Everything goes through the port's tgt_write().
 */
#include "tgt.h"

void tgt_puts(const char *s)
{
    size_t n = 0;
    while (s[n] != '\0') {
        n++;
    }
    tgt_write(s, n);
}

void tgt_put_u64(uint64_t v)
{
    char buf[21]; /* 2^64 - 1 has 20 digits */
    size_t i = sizeof buf;
    do {
        buf[--i] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v != 0u && i > 0u);
    tgt_write(buf + i, sizeof buf - i);
}

void tgt_put_i64(int64_t v)
{
    if (v < 0) {
        tgt_write("-", 1);
        tgt_put_u64((uint64_t)0 - (uint64_t)v);
    } else {
        tgt_put_u64((uint64_t)v);
    }
}

void tgt_put_hex32(uint32_t v)
{
    static const char hex[] = "0123456789abcdef";
    char buf[10];
    buf[0] = '0';
    buf[1] = 'x';
    for (unsigned i = 0; i < 8u; i++) {
        buf[2u + i] = hex[(v >> (28u - 4u * i)) & 0xFu];
    }
    tgt_write(buf, sizeof buf);
}

void tgt_put_fix(float x, unsigned ndec)
{
    uint64_t scale = 1u;
    if (x != x) {
        tgt_puts("nan");
        return;
    }
    if (ndec > 9u) {
        ndec = 9u;
    }
    for (unsigned i = 0; i < ndec; i++) {
        scale *= 10u;
    }
    if (x < 0.0f) {
        tgt_write("-", 1);
        x = -x;
    }
    if (x >= 9.2e18f / (float)scale) {
        tgt_puts("big");
        return;
    }
    uint64_t v = (uint64_t)(x * (float)scale + 0.5f);
    tgt_put_u64(v / scale);
    if (ndec > 0u) {
        char buf[10];
        uint64_t f = v % scale;
        buf[0] = '.';
        for (unsigned i = ndec; i > 0u; i--) {
            buf[i] = (char)('0' + (int)(f % 10u));
            f /= 10u;
        }
        tgt_write(buf, ndec + 1u);
    }
}

void tgt_put_kv(const char *name, uint64_t v)
{
    tgt_puts(name);
    tgt_write("=", 1);
    tgt_put_u64(v);
    tgt_write("\n", 1);
}
