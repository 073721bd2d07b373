// What both systems (system_top.v, system_axil_top.v) share, defined once.
//
// SYSTEM_CPU_CONFIG: PicoRV32's parameters (picorv32 on the native system, picorv32_axi on
// the AXI4-Lite one), so that they run the same CPU: RV32IM with
// barrel shifter, single-cycle multiplier and divider, cycle counter, no compressed ISA.
// The co-processor's irq is level-high until the handler clears it: its line IKC_IRQ is not
// latched, so that it is pending exactly while the pin is high. Uses the including module's
// RAM_BASE, RAM_BYTES, IRQ_VECTOR and IKC_IRQ parameters.
`ifndef SYSTEM_VH
`define SYSTEM_VH
`define SYSTEM_CPU_CONFIG \
    .ENABLE_COUNTERS(1), .ENABLE_COUNTERS64(1), .BARREL_SHIFTER(1), \
    .ENABLE_FAST_MUL(1), .ENABLE_DIV(1), .COMPRESSED_ISA(0), \
    .CATCH_MISALIGN(1), .CATCH_ILLINSN(1), \
    .ENABLE_IRQ(1), .ENABLE_IRQ_QREGS(1), .ENABLE_IRQ_TIMER(0), \
    .LATCHED_IRQ(~(32'd1 << IKC_IRQ)), .PROGADDR_IRQ(IRQ_VECTOR), \
    .PROGADDR_RESET(RAM_BASE), .STACKADDR(RAM_BASE + RAM_BYTES)

// SYSTEM_RAM_IMAGE(MEM, WORDS): the RAM's contents at time 0, zeros, then the +firmware=FILE
// and +job=FILE plusargs' $readmemh images (hex files of 32-bit words, with @ addresses).
`define SYSTEM_RAM_IMAGE(MEM, WORDS) \
    reg [1023:0] image; \
    integer i; \
    initial begin \
        for (i = 0; i < WORDS; i = i + 1) MEM[i] = 32'd0; \
        if ($value$plusargs("firmware=%s", image)) $readmemh(image, MEM); \
        if ($value$plusargs("job=%s", image)) $readmemh(image, MEM); \
    end

`endif
