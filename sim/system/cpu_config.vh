// PicoRV32's configuration, the one definition for both systems (system_top.v with
// picorv32, system_axil_top.v with picorv32_axi), so that they run the same CPU: RV32IM with
// barrel shifter, single-cycle multiplier and divider, cycle counter, no compressed ISA.
// The co-processor's irq is level-high until the handler clears it: its line IKC_IRQ is not
// latched, so that it is pending exactly while the pin is high. Uses the including module's
// RAM_BASE, RAM_BYTES, IRQ_VECTOR and IKC_IRQ parameters.
`define SYSTEM_CPU_CONFIG \
    .ENABLE_COUNTERS(1), .ENABLE_COUNTERS64(1), .BARREL_SHIFTER(1), \
    .ENABLE_FAST_MUL(1), .ENABLE_DIV(1), .COMPRESSED_ISA(0), \
    .CATCH_MISALIGN(1), .CATCH_ILLINSN(1), \
    .ENABLE_IRQ(1), .ENABLE_IRQ_QREGS(1), .ENABLE_IRQ_TIMER(0), \
    .LATCHED_IRQ(~(32'd1 << IKC_IRQ)), .PROGADDR_IRQ(IRQ_VECTOR), \
    .PROGADDR_RESET(RAM_BASE), .STACKADDR(RAM_BASE + RAM_BYTES)
