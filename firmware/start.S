/* Reset entry: global, stack and thread pointers, .tbss and .bss zeroed (the image holds
   everything else in place), main(), then its return value to the result port's exit
   register. */
#include "memmap.h"

    .section .text.start, "ax"
    .globl _start
_start:
    .option push
    .option norelax
    la      gp, __global_pointer$
    .option pop
    la      sp, __stack_top
    la      tp, __tls_base
    la      t0, __bss_start
    la      t1, __bss_end
1:  bgeu    t0, t1, 2f
    sw      zero, 0(t0)
    addi    t0, t0, 4
    j       1b
2:  call    main
    li      t0, SYS_RESULT_BASE
    sw      a0, 8(t0)
3:  j       3b
