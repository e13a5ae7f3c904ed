/*
 * lvec_common.c - the calls without a precision: status names and the
 * CRC-32 of the checkpoint. Compile it once beside fsw/lvec_f32.c and/or
 * fsw/lvec_f64.c.
 */
#include "lvec.h"

/* The names, from the same list as the enum: one entry per status. */
#define LVEC_STATUS_NAME_ITEM(name, doc) #name,
static const char *const lvec_status_names[] = {LVEC_STATUS_LIST(LVEC_STATUS_NAME_ITEM)};
typedef char lvec_assert_status_names[(sizeof lvec_status_names / sizeof lvec_status_names[0] ==
                                       (size_t)LVEC_STATUS_COUNT)
                                          ? 1
                                          : -1];

const char *lvec_status_name(lvec_status s)
{
    const unsigned i = (unsigned)s;
    return (i < (unsigned)LVEC_STATUS_COUNT) ? lvec_status_names[i] : "LVEC_E_UNKNOWN";
}

/* Bitwise, 8 fixed steps per byte, no table. Bound: n (the checkpoint's
 * length at every call site in the module). */
uint32_t lvec_crc32(const uint8_t *buf, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    size_t i;
    uint32_t k;
    if (buf == NULL) {
        return 0u;
    }
    for (i = 0u; i < n; i++) { /* bound: n */
        crc ^= (uint32_t)buf[i];
        for (k = 0u; k < 8u; k++) { /* bound: 8 */
            const uint32_t mask = (uint32_t)0u - (crc & 1u);
            crc = (crc >> 1) ^ (0xEDB88320u & mask);
        }
    }
    return crc ^ 0xFFFFFFFFu;
}
