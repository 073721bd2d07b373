/* Reset entry: global, stack and thread pointers, .tbss and .bss zeroed (the image holds
   everything else in place), main(), then its return value to the result port's exit
   register.

   Interrupt entry at SYS_IRQ_VECTOR (PicoRV32's PROGADDR_IRQ): PicoRV32 saves only the
   return address (q0) and the pending lines (q1), so the entry saves the registers a C
   function may change on the interrupted code's stack (no red zone in the RISC-V ABI),
   calls irq_handler(pending), restores them and returns with retirq. irq_handler is weak
   here: a program that never unmasks an interrupt needs none. The CPU's custom
   instructions are written with .insn (opcode 0x0B, funct7 selects: 0 getq, 2 retirq). */
#include "memmap.h"

    .section .text.start, "ax"
    .globl _start
_start:
    j       reset

    .org    SYS_IRQ_VECTOR - SYS_RAM_BASE
irq_entry:
    addi    sp, sp, -64
    sw      ra, 0(sp)
    sw      t0, 4(sp)
    sw      t1, 8(sp)
    sw      t2, 12(sp)
    sw      a0, 16(sp)
    sw      a1, 20(sp)
    sw      a2, 24(sp)
    sw      a3, 28(sp)
    sw      a4, 32(sp)
    sw      a5, 36(sp)
    sw      a6, 40(sp)
    sw      a7, 44(sp)
    sw      t3, 48(sp)
    sw      t4, 52(sp)
    sw      t5, 56(sp)
    sw      t6, 60(sp)
    .insn   r 0x0B, 4, 0, a0, x1, x0        /* getq a0, q1: the pending lines */
    call    irq_handler
    lw      ra, 0(sp)
    lw      t0, 4(sp)
    lw      t1, 8(sp)
    lw      t2, 12(sp)
    lw      a0, 16(sp)
    lw      a1, 20(sp)
    lw      a2, 24(sp)
    lw      a3, 28(sp)
    lw      a4, 32(sp)
    lw      a5, 36(sp)
    lw      a6, 40(sp)
    lw      a7, 44(sp)
    lw      t3, 48(sp)
    lw      t4, 52(sp)
    lw      t5, 56(sp)
    lw      t6, 60(sp)
    addi    sp, sp, 64
    .insn   r 0x0B, 0, 2, x0, x0, x0        /* retirq: back to q0 */

    .weak   irq_handler
irq_handler:
    ret

reset:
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
