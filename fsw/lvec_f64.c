/*
 * lvec_f64.c - the double flight module (lvec_f64_*): compile this file for it.
 */
#define LVEC_DOUBLE 1
#include "lvec_module.c"
