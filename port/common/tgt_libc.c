/*
 * tgt_libc.c - the four memory functions a freestanding C compiler may call
 * even when the source never does (structure copies, large initialisers).
 * memcpy and memset move 32-bit words when both pointers (and for memset
 * the destination) are word-aligned, four words per loop turn, then the
 * tail bytes; otherwise bytes. memmove and memcmp are byte loops (size over
 * speed: the flight module never calls them). This file must be compiled with
 * -fno-tree-loop-distribute-patterns, or gcc turns the loops back into
 * calls of the very functions they implement.
 */
#include <stddef.h>
#include <stdint.h>

void *memcpy(void *restrict dst, const void *restrict src, size_t n);
void *memmove(void *dst, const void *src, size_t n);
void *memset(void *dst, int c, size_t n);
int memcmp(const void *a, const void *b, size_t n);

/* Word access through a may_alias type: memcpy may copy objects of any type. */
typedef uint32_t __attribute__((__may_alias__)) tgt_word;

void *memcpy(void *restrict dst, const void *restrict src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if ((((uintptr_t)d | (uintptr_t)s) & 3u) == 0u) {
        tgt_word *dw = (tgt_word *)(void *)d;
        const tgt_word *sw = (const tgt_word *)(const void *)s;
        for (; n >= 16u; n -= 16u) {
            dw[0] = sw[0];
            dw[1] = sw[1];
            dw[2] = sw[2];
            dw[3] = sw[3];
            dw += 4;
            sw += 4;
        }
        for (; n >= 4u; n -= 4u) {
            *dw++ = *sw++;
        }
        d = (unsigned char *)dw;
        s = (const unsigned char *)sw;
    }
    while (n-- > 0u) {
        *d++ = *s++;
    }
    return dst;
}

void *memmove(void *dst, const void *src, size_t n)
{
    unsigned char *d = dst;
    const unsigned char *s = src;
    if (d < s) {
        while (n-- > 0u) {
            *d++ = *s++;
        }
    } else {
        while (n-- > 0u) {
            d[n] = s[n];
        }
    }
    return dst;
}

void *memset(void *dst, int c, size_t n)
{
    unsigned char *d = dst;
    if (((uintptr_t)d & 3u) == 0u) {
        const tgt_word w = 0x01010101u * (uint32_t)(unsigned char)c;
        tgt_word *dw = (tgt_word *)(void *)d;
        for (; n >= 16u; n -= 16u) {
            dw[0] = w;
            dw[1] = w;
            dw[2] = w;
            dw[3] = w;
            dw += 4;
        }
        for (; n >= 4u; n -= 4u) {
            *dw++ = w;
        }
        d = (unsigned char *)dw;
    }
    while (n-- > 0u) {
        *d++ = (unsigned char)c;
    }
    return dst;
}

int memcmp(const void *a, const void *b, size_t n)
{
    const unsigned char *x = a;
    const unsigned char *y = b;
    for (size_t i = 0; i < n; i++) {
        if (x[i] != y[i]) {
            return x[i] < y[i] ? -1 : 1;
        }
    }
    return 0;
}

#if defined(__ARM_EABI__)
/*
 * The ARM run-time ABI's memory helpers (RTABI 4.3.4), which clang calls for
 * structure copies and clears where GCC calls memcpy/memset. The 4 and 8
 * variants may assume that alignment of both pointers; here they share the
 * general functions (which test alignment anyway). Note the argument order
 * of __aeabi_memset: (dst, n, c). `make target-example` links a clang-built
 * flight module against them and runs it.
 */
void __aeabi_memcpy(void *dst, const void *src, size_t n);
void __aeabi_memcpy4(void *dst, const void *src, size_t n);
void __aeabi_memcpy8(void *dst, const void *src, size_t n);
void __aeabi_memmove(void *dst, const void *src, size_t n);
void __aeabi_memset(void *dst, size_t n, int c);
void __aeabi_memclr(void *dst, size_t n);
void __aeabi_memclr4(void *dst, size_t n);
void __aeabi_memclr8(void *dst, size_t n);

void __aeabi_memcpy(void *dst, const void *src, size_t n) { (void)memcpy(dst, src, n); }
void __aeabi_memcpy4(void *dst, const void *src, size_t n) { (void)memcpy(dst, src, n); }
void __aeabi_memcpy8(void *dst, const void *src, size_t n) { (void)memcpy(dst, src, n); }
void __aeabi_memmove(void *dst, const void *src, size_t n) { (void)memmove(dst, src, n); }
void __aeabi_memset(void *dst, size_t n, int c) { (void)memset(dst, c, n); }
void __aeabi_memclr(void *dst, size_t n) { (void)memset(dst, 0, n); }
void __aeabi_memclr4(void *dst, size_t n) { (void)memset(dst, 0, n); }
void __aeabi_memclr8(void *dst, size_t n) { (void)memset(dst, 0, n); }
#endif
