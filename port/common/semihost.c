/*
 * semihost.c - console output and exit through semihosting, on top of the
 * port's semihost_call().
 */
#include "semihost.h"

void semihost_write(const char *s, size_t n)
{
    char buf[65];
    while (n > 0u) {
        size_t k = n < sizeof buf - 1u ? n : sizeof buf - 1u;
        for (size_t i = 0; i < k; i++) {
            buf[i] = s[i];
        }
        buf[k] = '\0';
        (void)semihost_call(SEMIHOST_SYS_WRITE0, buf);
        s += k;
        n -= k;
    }
}

void semihost_exit(int code)
{
    const uintptr_t block[2] = {SEMIHOST_ADP_APP_EXIT, (uintptr_t)(uint32_t)code};
    for (;;) {
        (void)semihost_call(SEMIHOST_SYS_EXIT_EXTENDED, block);
    }
}
