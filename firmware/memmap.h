/* The system's memory map, the one definition: the firmware and its linker script include
   it, and ikcordic.rtlsim.host_system reads it to set sim/system/system_top.v's parameters and
   to place the job. Plain "#define NAME 0xHEX" lines only. */
#ifndef MEMMAP_H
#define MEMMAP_H

#define SYS_RAM_BASE    0x00000000  /* on-chip RAM: code, data, stack ... */
#define SYS_RAM_BYTES   0x00040000  /* 256 KiB */
#define SYS_JOB_BASE    0x00020000  /* ... and, from here to the end, the job (poses) */
#define SYS_IKC_BASE    0x10000000  /* co-processor: register a at SYS_IKC_BASE + 4 a ... */
#define SYS_IKC_STRIDE  0x4         /* ... one register per 32-bit word (README's IKC_REG_STRIDE) */
#define SYS_IKC_IRQ     0x3         /* its irq pin on the CPU's irq line 3 (0-2: PicoRV32's own) */
#define SYS_IRQ_VECTOR  0x00000010  /* PicoRV32's PROGADDR_IRQ: the handler's entry (start.S) */
#define SYS_RESULT_BASE 0x20000000  /* result port: +0 data, +4 mark, +8 exit */

#endif
