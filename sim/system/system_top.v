// The host side for real (issue 15): PicoRV32 (RV32IM) with on-chip RAM, the co-processor
// behind ikc_bridge (the paper's bus, WAIT_STATES wait states) and a result port, all on the
// CPU's native memory interface, one clock (taken as 48 MHz, the paper's). The
// co-processor's irq pin is the CPU's interrupt line IKC_IRQ (PicoRV32's ENABLE_IRQ, its
// entry at IRQ_VECTOR); every line is masked from reset until the firmware unmasks it.
//
// Memory map: parameters from firmware/memmap.h (ikcordic.rtlsim.host_system passes them).
//   RAM_BASE..+RAM_BYTES   code, data, stack and the job; loaded by $readmemh from the
//                          +firmware=FILE and +job=FILE plusargs (hex files of 32-bit words)
//   IKC_BASE + 4 a         co-processor register a (ikc_bridge)
//   RESULT_BASE + 0/4/8    result port: data / mark / exit, write-only, no wait state; the
//                          testbench logs each write with the clock it happened on
// Anything else, and anything but a word store to the result port, is `fault` (the access
// is acknowledged so that the CPU does not hang; the testbench stops with the address).
// COPROC = 0 leaves the co-processor out: the host alone, for programs that never use it.
`include "system.vh"

module system_top #(
    parameter [31:0] RAM_BASE = 32'h0000_0000,
    parameter integer RAM_BYTES = 262144,
    parameter [31:0] IKC_BASE = 32'h1000_0000,
    parameter [31:0] RESULT_BASE = 32'h2000_0000,
    parameter [31:0] IRQ_VECTOR = 32'h0000_0010,
    parameter integer IKC_IRQ = 3,
    // the co-processor's host bus (gen/regmap.json's addr_bits and bus_width; passed by
    // ikcordic.rtlsim.host_system)
    parameter integer IKC_ADDR_BITS = 9,
    parameter integer IKC_DATA_BITS = 16,
    parameter integer IKC_WIDE_BASE = 512,
    parameter integer WAIT_STATES = 3,
    parameter integer COPROC = 1
) (
    input  wire        clk,
    input  wire        rst,
    // result port
    output wire        result_valid,
    output wire [1:0]  result_reg,      // 0 data, 1 mark, 2 exit
    output wire [31:0] result_data,
    // for the testbench's monitor: the CPU's side of the co-processor access and the bus
    output wire        ikc_valid,
    output wire        ikc_ready,
    output wire        ikc_cs,
    output wire        ikc_rd,
    output wire        ikc_wr,
    output wire        ikc_hold,
    output wire [IKC_ADDR_BITS-1:0] ikc_gab,
    output wire [IKC_DATA_BITS-1:0] ikc_gdb_w,
    output wire [IKC_DATA_BITS-1:0] ikc_gdb_r,
    output wire        ikc_done,
    output wire        ikc_err,
    output wire        ikc_irq,
    output wire        bridge_misuse,
    output reg         fault,
    output reg  [31:0] fault_addr,
    output wire        trap
);
    localparam integer RAM_WORDS = RAM_BYTES / 4;
    localparam [31:0] IKC_SPAN = 32'd4 << IKC_ADDR_BITS;      // a register per word
    localparam [31:0] RESULT_SPAN = 32'd12;     // data, mark, exit

    wire        mem_valid, mem_instr;
    wire [31:0] mem_addr, mem_wdata;
    wire [3:0]  mem_wstrb;
    reg         mem_ready;
    reg  [31:0] mem_rdata;

    picorv32 #(`SYSTEM_CPU_CONFIG) cpu (
        .clk(clk), .resetn(!rst), .trap(trap),
        .mem_valid(mem_valid), .mem_instr(mem_instr), .mem_ready(mem_ready),
        .mem_addr(mem_addr), .mem_wdata(mem_wdata), .mem_wstrb(mem_wstrb),
        .mem_rdata(mem_rdata),
        .mem_la_read(), .mem_la_write(), .mem_la_addr(), .mem_la_wdata(), .mem_la_wstrb(),
        .pcpi_valid(), .pcpi_insn(), .pcpi_rs1(), .pcpi_rs2(),
        .pcpi_wr(1'b0), .pcpi_rd(32'd0), .pcpi_wait(1'b0), .pcpi_ready(1'b0),
        .irq({31'd0, ikc_irq} << IKC_IRQ), .eoi(), .trace_valid(), .trace_data()
    );

    wire ram_sel = mem_addr - RAM_BASE < RAM_BYTES;
    wire ikc_sel = mem_addr - IKC_BASE < IKC_SPAN;
    wire result_sel = mem_addr - RESULT_BASE < RESULT_SPAN;

    // RAM: one clock per access (a synchronous block RAM).
    reg [31:0] ram [0:RAM_WORDS-1];
    `SYSTEM_RAM_IMAGE(ram, RAM_WORDS)
    wire [31:0] ram_index = (mem_addr - RAM_BASE) >> 2;
    reg         ram_ready;
    reg  [31:0] ram_rdata;
    always @(posedge clk) begin
        ram_ready <= 1'b0;
        if (mem_valid && ram_sel && !ram_ready) begin
            ram_rdata <= ram[ram_index];
            if (mem_wstrb[0]) ram[ram_index][7:0] <= mem_wdata[7:0];
            if (mem_wstrb[1]) ram[ram_index][15:8] <= mem_wdata[15:8];
            if (mem_wstrb[2]) ram[ram_index][23:16] <= mem_wdata[23:16];
            if (mem_wstrb[3]) ram[ram_index][31:24] <= mem_wdata[31:24];
            ram_ready <= 1'b1;
        end
    end

    // The co-processor behind the bridge. Its start pin is unused: ikc_solve() starts it
    // by CONTROL.START, as the README's host sequence does.
    wire        bridge_ready;
    wire [31:0] bridge_rdata;
    ikc_bridge #(.WAIT_STATES(WAIT_STATES), .ADDR_BITS(IKC_ADDR_BITS),
                 .DATA_BITS(IKC_DATA_BITS), .WIDE_BASE(IKC_WIDE_BASE)) bridge (
        .clk(clk), .rst(rst),
        .valid(mem_valid && ikc_sel && !bridge_ready), .addr(mem_addr - IKC_BASE),
        .wdata(mem_wdata), .wstrb(mem_wstrb), .ready(bridge_ready), .rdata(bridge_rdata),
        .gab(ikc_gab), .gdb_w(ikc_gdb_w), .gdb_r(ikc_gdb_r),
        .cs(ikc_cs), .rd(ikc_rd), .wr(ikc_wr), .hold(ikc_hold), .misuse(bridge_misuse)
    );
    generate
        if (COPROC) begin : with_coproc
            ikcordic_top coproc (
                .clk(clk), .rst(rst), .gab(ikc_gab), .gdb_w(ikc_gdb_w), .gdb_r(ikc_gdb_r),
                .cs(ikc_cs), .rd(ikc_rd), .wr(ikc_wr), .hold(ikc_hold),
                .start(1'b0), .done(ikc_done), .err(ikc_err), .irq(ikc_irq)
            );
        end else begin : without_coproc
            assign ikc_gdb_r = {IKC_DATA_BITS{1'b0}};
            assign ikc_hold = 1'b0;
            assign ikc_done = 1'b0;
            assign ikc_err = 1'b0;
            assign ikc_irq = 1'b0;
        end
    endgenerate
    assign ikc_valid = mem_valid && ikc_sel;
    assign ikc_ready = bridge_ready;

    // Result port and unmapped addresses: acknowledged at once.
    assign result_valid = mem_valid && result_sel && mem_wstrb == 4'b1111 && !mem_ready;
    assign result_reg = mem_addr[3:2];
    assign result_data = mem_wdata;
    wire other_ready = mem_valid && !ram_sel && !ikc_sel && !mem_ready;
    always @(posedge clk) begin
        if (rst) begin
            fault <= 1'b0;
            fault_addr <= 32'd0;
        end else if (other_ready && !(result_sel && mem_wstrb == 4'b1111) && !fault) begin
            fault <= 1'b1;
            fault_addr <= mem_addr;
        end
    end

    reg other_ack;
    always @(posedge clk) other_ack <= other_ready;
    always @(*) begin
        mem_ready = ram_ready || bridge_ready || other_ack;
        mem_rdata = ram_ready ? ram_rdata : bridge_ready ? bridge_rdata : 32'd0;
    end
endmodule
