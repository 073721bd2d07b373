/* RAM image for the system simulation (firmware/memmap.h): code and data from SYS_RAM_BASE,
   the stack below SYS_JOB_BASE, the job above it. Preprocessed by the C preprocessor. */
#include "memmap.h"

OUTPUT_ARCH(riscv)
ENTRY(_start)

MEMORY
{
    ram (rwx) : ORIGIN = SYS_RAM_BASE, LENGTH = SYS_JOB_BASE - SYS_RAM_BASE
}

SECTIONS
{
    .text : {
        KEEP(*(.text.start))
        *(.text .text.*)
    } > ram
    .rodata : { *(.rodata .rodata.* .srodata .srodata.*) } > ram
    .data : {
        *(.data .data.*)
        __global_pointer$ = . + 0x800;
        *(.sdata .sdata.*)
    } > ram
    /* One thread: its TLS block (picolibc keeps errno there) is .tdata and .tbss in place.
       The linker gives .tbss no space of its own, hence .tbss_space (as picolibc.ld does). */
    .tdata : ALIGN(8) { *(.tdata .tdata.*) } > ram
    __tls_base = ADDR(.tdata);
    .tbss (NOLOAD) : { *(.tbss .tbss.*) } > ram
    .tbss_space (NOLOAD) : { . = ADDR(.tbss); . = . + SIZEOF(.tbss); } > ram
    .bss (NOLOAD) : ALIGN(8) {
        *(.sbss .sbss.* .bss .bss.* COMMON)
        . = ALIGN(8);
    } > ram
    __bss_start = ADDR(.tbss);              /* zeroed by start.S: .tbss and .bss */
    __bss_end = ADDR(.bss) + SIZEOF(.bss);
    __stack_top = SYS_JOB_BASE;
    ASSERT(__bss_end + 0x4000 <= __stack_top, "firmware too large: less than 16 KiB of stack")
    /DISCARD/ : { *(.comment) *(.riscv.attributes) *(.note*) }
}
