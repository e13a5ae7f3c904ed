/*
 * lvec_f32.c - the float flight module (lvec_f32_*): compile this file for it.
 */
#define LVEC_DOUBLE 0
#include "lvec_module.c"
