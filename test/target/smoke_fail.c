/*
 * smoke_fail.c - the deliberate failure path: prints one line and returns
 * 3 from main. `make target-smoke` requires tools/qemu-run.sh to exit
 * with exactly 3, i.e. that a failing target test fails the build.
 */
#include "tgt.h"

int main(void)
{
    tgt_puts("smoke_fail: returning 3 on purpose\n");
    return 3;
}
